#include "openmeshsoupbuilder.h"

#include "ms3dnames.h"
#include "openmeshtriangulation.h"

#include "model/documentcontent.h"
#include "model/meshbuilder.h"
#include "model/meshproperties.h"

#include <QCoreApplication>
#include <QHash>
#include <QSet>

#include <array>
#include <cmath>

namespace marionette {
namespace {

bool isFinite(const OpenMesh::Vec3f &v)
{
    return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}

bool isFinite(const OpenMesh::Vec2f &v)
{
    return std::isfinite(v[0]) && std::isfinite(v[1]);
}

// Unit normal, or false when the vector has no usable direction.
bool unitNormal(OpenMesh::Vec3f n, OpenMesh::Vec3f *out)
{
    if (!isFinite(n))
        return false;
    const float length = n.norm();
    if (!(length > 1e-20f))
        return false;
    *out = n / length;
    return true;
}

bool cancelled(const std::atomic<bool> *cancel)
{
    return cancel && cancel->load(std::memory_order_relaxed);
}

// The soup's parts as MS3D groups (one per part: MS3D gives each group one material) and their
// materials; one group named after the file and one default material without parts.
void addGroups(const OpenMeshPolygonSoup &soup, const QString &fileName,
               const std::vector<int> &trianglePolygon, DocumentContent *out,
               OpenMeshSoupBuilder::Report *report)
{
    const int triangleCount = static_cast<int>(trianglePolygon.size());
    auto faceGroup = meshprops::faceGroup(out->mesh);
    const QString defaultMaterial = QStringLiteral("default");
    if (soup.parts.empty()) {
        std::fill(faceGroup.begin(), faceGroup.end(), 0);
        MeshGroup group;
        group.name = fileName;
        group.materialIndex = 0;
        group.triangleOrder.resize(triangleCount);
        for (int t = 0; t < triangleCount; ++t)
            group.triangleOrder[t] = t;
        Material material;
        material.name = defaultMaterial;
        if (!soup.textures.isEmpty())
            material.texture = soup.textures.front();
        out->groups.push_back(std::move(group));
        out->materials.push_back(std::move(material));
    } else {
        // Materials in order of first use; a part's group name alone unless that group is drawn
        // with several materials (then each piece is "group_material").
        QHash<QString, int> materialIndex;
        QHash<QString, QSet<QString>> materialsOfGroup;
        for (const OpenMeshPolygonSoup::Part &part : soup.parts)
            materialsOfGroup[part.group].insert(part.material);
        for (const OpenMeshPolygonSoup::Part &part : soup.parts) {
            const QString name = part.material.isEmpty() ? defaultMaterial : part.material;
            if (!materialIndex.contains(name)) {
                materialIndex.insert(name, static_cast<int>(out->materials.size()));
                Material material;
                material.name = name;
                for (const Material &described : soup.materials) {
                    if (described.name == name) {
                        material = described;
                        break;
                    }
                }
                out->materials.push_back(std::move(material));
            }
            MeshGroup group;
            group.name = part.group.isEmpty() ? fileName : part.group;
            if (materialsOfGroup[part.group].size() > 1)
                group.name = QStringLiteral("%1_%2").arg(group.name, name);
            group.materialIndex = materialIndex.value(name);
            out->groups.push_back(std::move(group));
        }
        for (int t = 0; t < triangleCount; ++t) {
            const int part = soup.polygonPart[trianglePolygon[t]];
            faceGroup[t] = part;
            out->groups[part].triangleOrder.push_back(t);
        }
    }
    QStringList names;
    for (const MeshGroup &group : out->groups)
        names << group.name;
    // MS3D refers to groups by index, so equal names could stay; unique ones are kinder to
    // whoever picks a group from a list.
    names = Ms3dNames::fixed(names, true, &report->renamedGroups);
    for (size_t g = 0; g < out->groups.size(); ++g)
        out->groups[g].name = names[static_cast<qsizetype>(g)];
    names.clear();
    for (const Material &material : out->materials)
        names << material.name;
    names = Ms3dNames::fixed(names, true, &report->renamedMaterials);
    for (size_t m = 0; m < out->materials.size(); ++m)
        out->materials[m].name = names[static_cast<qsizetype>(m)];
}

} // namespace

bool OpenMeshSoupBuilder::build(const OpenMeshPolygonSoup &soup, const QString &groupName,
                                int indexBase, const std::atomic<bool> *cancel,
                                const std::function<void(int)> &progress, DocumentContent *out,
                                Report *report, QString *reason)
{
    *report = {};
    const int vertexCount = soup.vertexCount();
    for (int v = 0; v < vertexCount; ++v) {
        const OpenMesh::Vec3f &p = soup.positions[v];
        if (!isFinite(p)) {
            *reason = QCoreApplication::translate(
                          "OpenMeshFormat",
                          "vertex %1 has a coordinate that is not a finite number (%2, %3, %4)")
                          .arg(static_cast<qint64>(v) + indexBase)
                          .arg(p[0])
                          .arg(p[1])
                          .arg(p[2]);
            return false;
        }
    }
    if (soup.polygonCount() == 0) {
        *reason = QCoreApplication::translate(
            "OpenMeshFormat", "the file has no faces with three or more distinct corners");
        return false;
    }

    // Triangles as corner indices into the soup (so corner data stays reachable) + polygon.
    std::vector<std::array<int, 3>> triangles;
    std::vector<int> trianglePolygon;
    triangles.reserve(soup.cornerVertex.size() - 2 * static_cast<size_t>(soup.polygonCount()));
    trianglePolygon.reserve(triangles.capacity());
    std::vector<std::array<int, 3>> local;
    std::vector<OpenMesh::Vec3f> ring;
    for (int p = 0; p < soup.polygonCount(); ++p) {
        const int first = soup.polygonStart[p];
        const int n = soup.polygonStart[p + 1] - first;
        if (n == 3) {
            triangles.push_back({first, first + 1, first + 2});
            trianglePolygon.push_back(p);
            continue;
        }
        if ((report->polygonsSplit & 0xffff) == 0xffff && cancelled(cancel)) {
            *reason = QCoreApplication::translate("OpenMeshFormat", "cancelled");
            return false;
        }
        ring.clear();
        for (int k = 0; k < n; ++k)
            ring.push_back(soup.positions[soup.cornerVertex[first + k]]);
        local.clear();
        const Triangulation how = triangulatePolygon(ring, local, cancel);
        if (how == Triangulation::Cancelled) {
            *reason = QCoreApplication::translate("OpenMeshFormat", "cancelled");
            return false;
        }
        if (how == Triangulation::Fanned)
            ++report->fannedPolygons;
        for (const auto &t : local) {
            triangles.push_back({first + t[0], first + t[1], first + t[2]});
            trianglePolygon.push_back(p);
        }
        ++report->polygonsSplit;
        report->trianglesFromPolygons += static_cast<qint64>(local.size());
    }
    if (triangles.size() > static_cast<size_t>(std::numeric_limits<int>::max() / 3)) {
        *reason = QCoreApplication::translate("OpenMeshFormat", "the mesh has too many triangles");
        return false;
    }

    // Corner data, in order of preference: the file's corner value, its vertex value, the
    // face's normal (STL facets); otherwise MeshBuilder computes normals.
    // `invalid` (may be null) counts the file's normals that could not be used.
    auto cornerNormal = [&](int corner, int polygon, OpenMesh::Vec3f *n, qint64 *invalid) {
        const int v = soup.cornerVertex[corner];
        qint64 ignored = 0;
        qint64 &bad = invalid ? *invalid : ignored;
        if (!soup.cornerNormalIndex.empty() && soup.cornerNormalIndex[corner] >= 0) {
            if (unitNormal(soup.normalPool[soup.cornerNormalIndex[corner]], n))
                return true;
            ++bad;
        }
        if (!soup.hasCornerNormal.empty() && soup.hasCornerNormal[corner]) {
            if (unitNormal(soup.cornerNormals[corner], n))
                return true;
            ++bad;
        }
        if (!soup.hasVertexNormal.empty() && soup.hasVertexNormal[v]) {
            if (unitNormal(soup.vertexNormals[v], n))
                return true;
            ++bad;
        }
        if (!soup.hasPolygonNormal.empty() && soup.hasPolygonNormal[polygon])
            return unitNormal(soup.polygonNormals[polygon], n);
        return false;
    };
    auto cornerUv = [&](int corner, OpenMesh::Vec2f *uv) {
        const int v = soup.cornerVertex[corner];
        if (!soup.cornerUvIndex.empty() && soup.cornerUvIndex[corner] >= 0) {
            *uv = soup.uvPool[soup.cornerUvIndex[corner]]; // finite: the parser checked it
            return true;
        }
        if (!soup.hasCornerUv.empty() && soup.hasCornerUv[corner]) {
            if (isFinite(soup.cornerUvs[corner])) {
                *uv = soup.cornerUvs[corner];
                return true;
            }
            ++report->invalidUvs;
        }
        if (!soup.hasVertexUv.empty() && soup.hasVertexUv[v]) {
            if (isFinite(soup.vertexUvs[v])) {
                *uv = soup.vertexUvs[v];
                return true;
            }
            ++report->invalidUvs;
        }
        return false;
    };

    const int triangleCount = static_cast<int>(triangles.size());

    // Vertex normals per file vertex (duplicates get their source's): the file's own vertex
    // normal, else the mean of the file's corner normals there, else area-weighted face normals
    // over every face using the vertex. Worked out on the soup, before the mesh exists, so that
    // every corner reaches MeshBuilder with its final normal (no second pass over the mesh).
    std::vector<std::uint8_t> fileNormals(triangleCount, 0);
    std::vector<OpenMesh::Vec3f> vertexNormal(vertexCount, OpenMesh::Vec3f(0, 0, 0));
    {
        std::vector<OpenMesh::Vec3f> cornerSum(vertexCount, OpenMesh::Vec3f(0, 0, 0));
        std::vector<OpenMesh::Vec3f> areaSum(vertexCount, OpenMesh::Vec3f(0, 0, 0));
        for (int t = 0; t < triangleCount; ++t) {
            const auto &c = triangles[t];
            std::array<OpenMesh::Vec3f, 3> normals;
            bool allNormals = true;
            for (int k = 0; k < 3; ++k)
                allNormals =
                    cornerNormal(c[k], trianglePolygon[t], &normals[k], &report->invalidNormals) &&
                    allNormals;
            fileNormals[t] = allNormals;
            const int v[3] = {soup.cornerVertex[c[0]], soup.cornerVertex[c[1]],
                              soup.cornerVertex[c[2]]};
            const OpenMesh::Vec3f &p0 = soup.positions[v[0]];
            const OpenMesh::Vec3f area = (soup.positions[v[1]] - p0) % (soup.positions[v[2]] - p0);
            for (int k = 0; k < 3; ++k) {
                if (allNormals)
                    cornerSum[v[k]] += normals[k];
                areaSum[v[k]] += area; // |area| = 2 × triangle area
            }
        }
        for (int v = 0; v < vertexCount; ++v) {
            OpenMesh::Vec3f n;
            if (!soup.hasVertexNormal.empty() && soup.hasVertexNormal[v] &&
                unitNormal(soup.vertexNormals[v], &n))
                vertexNormal[v] = n;
            else if (unitNormal(cornerSum[v], &n) || unitNormal(areaSum[v], &n))
                vertexNormal[v] = n;
        }
    }
    if (cancelled(cancel)) {
        *reason = QCoreApplication::translate("OpenMeshFormat", "cancelled");
        return false;
    }

    MeshBuilder builder(vertexCount, triangleCount);
    for (int v = 0; v < vertexCount; ++v)
        builder.addVertex(soup.positions[v]);
    for (int t = 0; t < triangleCount; ++t) {
        if ((t & 0xffff) == 0) {
            if (cancelled(cancel)) {
                *reason = QCoreApplication::translate("OpenMeshFormat", "cancelled");
                return false;
            }
            if (progress)
                progress(static_cast<int>(80.0 * t / triangleCount));
        }
        const auto &c = triangles[t];
        std::array<OpenMesh::Vec3f, 3> normals;
        std::array<OpenMesh::Vec2f, 3> uvs{OpenMesh::Vec2f(0, 0), OpenMesh::Vec2f(0, 0),
                                           OpenMesh::Vec2f(0, 0)};
        bool anyUv = false;
        for (int k = 0; k < 3; ++k) {
            if (!fileNormals[t] || !cornerNormal(c[k], trianglePolygon[t], &normals[k], nullptr))
                normals[k] = vertexNormal[soup.cornerVertex[c[k]]];
            anyUv = cornerUv(c[k], &uvs[k]) || anyUv;
        }
        builder.addTriangle(soup.cornerVertex[c[0]], soup.cornerVertex[c[1]],
                            soup.cornerVertex[c[2]], &normals, anyUv ? &uvs : nullptr);
    }
    report->duplicatedTriangles = builder.duplicatedTriangles();
    // Nothing below can fail: build straight into *out (OpenMesh meshes cannot be moved, only
    // copied, so building elsewhere and moving would copy every array).
    *out = DocumentContent();
    builder.finish(&out->mesh);
    Mesh &mesh = out->mesh;
    const auto source = meshprops::sourceVertex(mesh);
    auto &normalsOfVertices = mesh.property(mesh.vertex_normals_pph()).data_vector();
    for (size_t v = 0; v < normalsOfVertices.size(); ++v)
        normalsOfVertices[v] = vertexNormal[source[v]];
    if (progress)
        progress(95);

    addGroups(soup, groupName, trianglePolygon, out, report);
    return true;
}

} // namespace marionette
