#include "materialoperations.h"

#include "groupoperations.h"
#include "modellingtr.h"
#include "ms3dnames.h"
#include "texturelookup.h"

#include "model/documentcontent.h"
#include "model/io/ms3dfile.h"

#include <QCoreApplication>

#include <cmath>

namespace marionette {

namespace {

bool validMaterial(const DocumentContent &content, int material)
{
    return material >= 0 && material < static_cast<int>(content.materials.size());
}

QString noSuchMaterial()
{
    return Modelling::tr("The material does not exist.");
}

bool inRange(float value, float lo, float hi)
{
    return std::isfinite(value) && value >= lo && value <= hi;
}

QString pathProblem(const QString &path, bool alphaMap)
{
    for (QChar c : path) {
        if (c.unicode() > 0xff || c.unicode() == 0)
            return (alphaMap ? Modelling::tr(
                                   "The alpha map path '%1' contains '%2', which MS3D files "
                                   "cannot store (Latin-1 only). Rename the file or its folder.")
                             : Modelling::tr(
                                   "The texture path '%1' contains '%2', which MS3D files cannot "
                                   "store (Latin-1 only). Rename the file or its folder."))
                .arg(path, c);
    }
    if (path.size() > kMaxMs3dTexturePathLength)
        return (alphaMap
                    ? Modelling::tr("The alpha map path '%1' has %2 characters; MS3D files hold at "
                                    "most %3. Put the image next to the project or in its textures "
                                    "folder.")
                    : Modelling::tr(
                          "The texture path '%1' has %2 characters; MS3D files hold at most "
                          "%3. Put the image next to the project or in its textures "
                          "folder."))
            .arg(path)
            .arg(path.size())
            .arg(kMaxMs3dTexturePathLength);
    return {};
}

} // namespace

QString materialProblem(const Material &m, const Material *old)
{
    // With `old`, only what changes is judged: an odd value a file brought in stays editable
    // around it.
    auto changed = [&m, old](auto member) { return !old || m.*member != old->*member; };
    if (changed(&Material::name)) {
        if (const QString p = ms3dNameProblem(m.name, Ms3dNameKind::Material); !p.isEmpty())
            return p;
    }
    const struct
    {
        std::array<float, 4> Material::*colour;
        const char *what;
    } colours[] = {{&Material::ambient, QT_TRANSLATE_NOOP("Modelling", "The ambient colour")},
                   {&Material::diffuse, QT_TRANSLATE_NOOP("Modelling", "The diffuse colour")},
                   {&Material::specular, QT_TRANSLATE_NOOP("Modelling", "The specular colour")},
                   {&Material::emissive, QT_TRANSLATE_NOOP("Modelling", "The emissive colour")}};
    for (const auto &c : colours) {
        if (!changed(c.colour))
            continue;
        for (float x : m.*c.colour) {
            if (!inRange(x, 0.0f, 1.0f))
                return QCoreApplication::translate("Modelling",
                                                   "%1 has a component outside 0 to 1.")
                    .arg(Modelling::tr(c.what));
        }
    }
    if (changed(&Material::shininess) && !inRange(m.shininess, 0.0f, 128.0f))
        return Modelling::tr("The shininess must be between 0 and 128.");
    if (changed(&Material::transparency) && !inRange(m.transparency, 0.0f, 1.0f))
        return Modelling::tr("The transparency (opacity, 1 = opaque) must be between 0 and 1.");
    if (changed(&Material::texture)) {
        if (const QString p = pathProblem(m.texture, false); !p.isEmpty())
            return p;
    }
    if (changed(&Material::alphaMap)) {
        if (const QString p = pathProblem(m.alphaMap, true); !p.isEmpty())
            return p;
    }
    return changed(&Material::comment) ? ms3dCommentProblem(m.comment) : QString();
}

MeshEditResult addMaterial(const DocumentContent &content, const QString &name)
{
    if (static_cast<int>(content.materials.size()) >= Ms3dLimits::MaxMaterials)
        return MeshEditResult::refused(
            QCoreApplication::translate("Modelling", "MS3D files hold at most %1 materials.")
                .arg(Ms3dLimits::MaxMaterials));
    Material material;
    if (name.isEmpty()) {
        QStringList taken;
        for (const Material &m : content.materials)
            taken.push_back(m.name);
        material.name = uniqueMs3dName(taken, Modelling::tr("Material"));
    } else {
        if (const QString p = ms3dNameProblem(name, Ms3dNameKind::Material); !p.isEmpty())
            return MeshEditResult::refused(p);
        material.name = name;
    }
    MeshEditResult result = MeshEditResult::copyOf(
        content, QCoreApplication::translate("Modelling", "Add material %1").arg(material.name));
    result.part->materials.push_back(material);
    result.material = static_cast<int>(result.part->materials.size()) - 1;
    return result;
}

MeshEditResult renameMaterial(const DocumentContent &content, int material, const QString &name)
{
    if (!validMaterial(content, material))
        return MeshEditResult::refused(noSuchMaterial());
    Material renamed = content.materials[material];
    renamed.name = name;
    return setMaterial(content, material, renamed);
}

MeshEditResult deleteMaterial(const DocumentContent &content, int material)
{
    if (!validMaterial(content, material))
        return MeshEditResult::refused(noSuchMaterial());
    MeshEditResult result = MeshEditResult::copyOf(
        content, QCoreApplication::translate("Modelling", "Delete material %1")
                     .arg(content.materials[material].name));
    result.part->materials.erase(result.part->materials.begin() + material);
    for (MeshGroup &g : result.part->groups) {
        if (g.materialIndex == material)
            g.materialIndex = -1;
        else if (g.materialIndex > material)
            --g.materialIndex;
    }
    return result;
}

MeshEditResult setMaterial(const DocumentContent &content, int material, const Material &values)
{
    if (!validMaterial(content, material))
        return MeshEditResult::refused(noSuchMaterial());
    const Material &old = content.materials[material];
    if (values == old)
        return {};
    if (const QString p = materialProblem(values, &old); !p.isEmpty())
        return MeshEditResult::refused(p);
    const QString text =
        values.name != old.name
            ? QCoreApplication::translate("Modelling", "Rename material %1 to %2")
                  .arg(old.name, values.name)
            : QCoreApplication::translate("Modelling", "Edit material %1").arg(old.name);
    MeshEditResult result = MeshEditResult::copyOf(content, text);
    result.part->materials[material] = values;
    result.material = material;
    return result;
}

MeshEditResult setMaterialTexture(const DocumentContent &content, int material, TextureSlot slot,
                                  const QString &imageFile, const QString &projectPath)
{
    if (!validMaterial(content, material))
        return MeshEditResult::refused(noSuchMaterial());
    Material values = content.materials[material];
    const QString stored =
        imageFile.isEmpty() ? QString() : storedTexturePath(imageFile, projectPath);
    (slot == TextureSlot::Texture ? values.texture : values.alphaMap) = stored;
    return setMaterial(content, material, values);
}

} // namespace marionette
