#include "surfacedata.h"

#include "model/document.h"
#include "model/meshproperties.h"
#include "model/modelling/groupoperations.h"
#include "model/modelling/texturecache.h"

#include <algorithm>

namespace marionette {

namespace {

// The solid mode's clay, for faces outside every group.
const QColor kClay(206, 201, 192);

bool groupHidden(const DocumentContent &content, int g)
{
    return g >= 0 && g < int(content.groups.size()) && (content.groups[g].flags & kGroupHidden);
}

/// A material's texture, with its alpha map as alpha when it has one; null when missing.
QImage materialImage(const Material &material, const QString &projectPath, TextureCache &textures)
{
    if (material.texture.isEmpty())
        return {};
    const TextureLoad &load = textures.texture(material.texture, projectPath);
    if (!load.ok())
        return {};
    QImage image = load.image;
    if (!material.alphaMap.isEmpty()) {
        const TextureLoad &alpha = textures.texture(material.alphaMap, projectPath);
        if (alpha.ok()) {
            image = image.convertToFormat(QImage::Format_ARGB32);
            image.setAlphaChannel(
                alpha.image.scaled(image.size()).convertToFormat(QImage::Format_Grayscale8));
        }
    }
    return image;
}

} // namespace

std::vector<std::uint8_t> hiddenFaces(const DocumentContent &content)
{
    const Mesh &mesh = content.mesh;
    const std::span<const int> faceGroup = meshprops::faceGroup(mesh);
    std::vector<std::uint8_t> hidden;
    bool any = false;
    for (const auto fh : mesh.faces()) {
        if (mesh.status(fh).deleted())
            continue;
        const bool h =
            groupHidden(content, fh.idx() < int(faceGroup.size()) ? faceGroup[fh.idx()] : -1);
        hidden.push_back(h);
        any = any || h;
    }
    if (!any)
        hidden.clear();
    return hidden;
}

SurfaceData buildSurfaceData(const DocumentContent &content, const QString &projectPath,
                             TextureCache &textures)
{
    SurfaceData data;
    const Mesh &mesh = content.mesh;
    const bool hasUvs = mesh.has_halfedge_texcoords2D();
    data.uvs.reserve(6 * mesh.n_faces());
    std::vector<int> faceOfTriangle; // soup triangle order = the drawn face order
    for (const auto fh : mesh.faces()) {
        if (mesh.status(fh).deleted())
            continue;
        faceOfTriangle.push_back(fh.idx());
        for (const auto heh : mesh.fh_range(fh)) {
            const OpenMesh::Vec2f t = hasUvs ? mesh.texcoord2D(heh) : OpenMesh::Vec2f(0, 0);
            data.uvs.push_back(t[0]);
            data.uvs.push_back(t[1]);
        }
    }
    data.faces = faceOfTriangle.size();

    for (const Material &material : content.materials)
        data.images.push_back(materialImage(material, projectPath, textures));

    // One draw per group; faces outside every group draw in clay; hidden groups are left out.
    const std::span<const int> faceGroup = meshprops::faceGroup(mesh);
    const int groupCount = int(content.groups.size());
    data.parts.resize(groupCount + 1);
    for (int g = 0; g < groupCount; ++g) {
        const int m = content.groups[g].materialIndex;
        if (m < 0 || m >= int(content.materials.size()))
            continue;
        const Material &material = content.materials[m];
        SurfacePart &part = data.parts[g];
        // A textured material shows its texture as painted, lit (MilkShape's look); without
        // one (or when it is missing) the diffuse colour shows.
        part.texture = data.images[m].isNull() ? -1 : m;
        part.color = part.texture >= 0
                         ? QColor(Qt::white)
                         : QColor::fromRgbF(std::clamp(material.diffuse[0], 0.0f, 1.0f),
                                            std::clamp(material.diffuse[1], 0.0f, 1.0f),
                                            std::clamp(material.diffuse[2], 0.0f, 1.0f));
        part.alpha = std::clamp(material.transparency, 0.0f, 1.0f);
    }
    data.parts[groupCount].color = kClay;
    for (size_t t = 0; t < faceOfTriangle.size(); ++t) {
        const int f = faceOfTriangle[t];
        int g = f < int(faceGroup.size()) ? faceGroup[f] : -1;
        if (g < 0 || g >= groupCount)
            g = groupCount;
        else if (groupHidden(content, g))
            continue;
        for (int k = 0; k < 3; ++k)
            data.parts[g].corners.push_back(std::uint32_t(3 * t + k));
    }
    return data;
}

} // namespace marionette
