#include "meshsoup.h"

#include "ms3dnames.h"
#include "smoothingnormals.h"

#include "model/documentcontent.h"
#include "model/io/ms3dfile.h"
#include "model/meshbuilder.h"
#include "model/meshproperties.h"

#include <QCoreApplication>

#include <algorithm>
#include <cmath>

namespace marionette {

namespace {

bool finite(const OpenMesh::Vec3f &v)
{
    return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}

bool finite(const OpenMesh::Vec2f &v)
{
    return std::isfinite(v[0]) && std::isfinite(v[1]);
}

} // namespace

MeshSoup::MeshSoup(const DocumentContent &content)
    : groups(content.groups), materials(content.materials)
{
    read(content.mesh);
}

MeshSoup::MeshSoup(const Mesh &mesh, const std::vector<MeshGroup> &groups,
                   const std::vector<Material> &materials)
    : groups(groups), materials(materials)
{
    read(mesh);
}

void MeshSoup::read(const Mesh &mesh)
{
    const auto source = meshprops::sourceVertex(mesh);
    const auto weights = meshprops::weights(mesh);
    const auto vflags = meshprops::vertexFlags(mesh);
    const auto faceGroup = meshprops::faceGroup(mesh);
    const auto fflags = meshprops::faceFlags(mesh);
    const auto smoothing = meshprops::smoothingGroup(mesh);
    m_hasWeights = !weights.empty();
    const int vertexCount = static_cast<int>(mesh.n_vertices());
    const bool vertexStatus = mesh.has_vertex_status();
    const bool faceStatus = mesh.has_face_status();
    auto deleted = [&](OpenMesh::VertexHandle v) {
        return vertexStatus && mesh.status(v).deleted();
    };

    // Source vertices first, in order, so that a canonical mesh keeps its vertex numbering.
    m_vertexOfMesh.assign(vertexCount, -1);
    auto sourceOf = [&](int v) { return v < static_cast<int>(source.size()) ? source[v] : v; };
    for (int v = 0; v < vertexCount; ++v) {
        const OpenMesh::VertexHandle vh(v);
        if (deleted(vh) || sourceOf(v) != v)
            continue;
        SoupVertex vertex;
        vertex.position = mesh.point(vh);
        if (v < static_cast<int>(weights.size()))
            vertex.weights = weights[v];
        if (v < static_cast<int>(vflags.size()))
            vertex.flags = vflags[v];
        m_vertexOfMesh[v] = static_cast<int>(vertices.size());
        vertices.push_back(vertex);
    }
    for (int v = 0; v < vertexCount; ++v) {
        const int s = sourceOf(v);
        if (s != v && s >= 0 && s < vertexCount && !deleted(OpenMesh::VertexHandle(v)))
            m_vertexOfMesh[v] = m_vertexOfMesh[s];
    }

    m_triangleOfFace.assign(mesh.n_faces(), -1);
    triangles.reserve(mesh.n_faces());
    m_sourceWasDegenerate.assign(mesh.n_faces(), 0);
    for (auto f : mesh.all_faces()) {
        if (faceStatus && mesh.status(f).deleted())
            continue;
        SoupTriangle t;
        t.sourceFace = f.idx();
        int k = 0;
        bool valid = true;
        // Corners in the order the MS3D writer stores them: from the face's halfedge on.
        for (auto h : mesh.fh_range(f)) {
            if (k == 3)
                break;
            SoupCorner &c = t.corners[k++];
            c.vertex = m_vertexOfMesh[mesh.to_vertex_handle(h).idx()];
            c.normal = mesh.normal(h);
            c.uv = mesh.texcoord2D(h);
            valid = valid && c.vertex >= 0;
        }
        if (k != 3 || !valid)
            continue;
        const size_t fi = static_cast<size_t>(f.idx());
        t.group = fi < faceGroup.size() ? faceGroup[fi] : 0;
        t.flags = fi < fflags.size() ? fflags[fi] : 0;
        t.smoothing = fi < smoothing.size() ? smoothing[fi] : 1;
        const SoupCorner *c = t.corners.data();
        m_sourceWasDegenerate[fi] =
            c[0].vertex == c[1].vertex || c[1].vertex == c[2].vertex ||
            c[0].vertex == c[2].vertex ||
            isDegenerateTriangle(vertices[c[0].vertex].position, vertices[c[1].vertex].position,
                                 vertices[c[2].vertex].position);
        m_triangleOfFace[fi] = static_cast<int>(triangles.size());
        triangles.push_back(t);
    }
    m_recompute.assign(vertices.size(), 0);
}

void MeshSoup::judgeAgainst(const Mesh &original, std::span<const int> originalFace)
{
    const auto source = meshprops::sourceVertex(original);
    auto sourceOf = [&](int v) { return v < static_cast<int>(source.size()) ? source[v] : v; };
    const int originalFaces = static_cast<int>(original.n_faces());
    std::vector<std::uint8_t> degenerate(originalFaces, 0);
    for (int f = 0; f < originalFaces; ++f) {
        int v[3], k = 0;
        for (auto vh : original.fv_range(OpenMesh::FaceHandle(f))) {
            if (k < 3)
                v[k++] = vh.idx();
        }
        if (k != 3)
            continue;
        degenerate[f] = sourceOf(v[0]) == sourceOf(v[1]) || sourceOf(v[1]) == sourceOf(v[2]) ||
                        sourceOf(v[0]) == sourceOf(v[2]) ||
                        isDegenerateTriangle(original.point(OpenMesh::VertexHandle(v[0])),
                                             original.point(OpenMesh::VertexHandle(v[1])),
                                             original.point(OpenMesh::VertexHandle(v[2])));
    }
    for (size_t f = 0; f < m_sourceWasDegenerate.size(); ++f) {
        const int o = originalFace.empty()      ? static_cast<int>(f)
                      : f < originalFace.size() ? originalFace[f]
                                                : -1;
        m_sourceWasDegenerate[f] = o >= 0 && o < originalFaces && degenerate[o];
    }
}

int MeshSoup::vertexOf(int meshVertex) const
{
    if (meshVertex < 0 || meshVertex >= static_cast<int>(m_vertexOfMesh.size()))
        return -1;
    return m_vertexOfMesh[meshVertex];
}

int MeshSoup::triangleOf(int face) const
{
    if (face < 0 || face >= static_cast<int>(m_triangleOfFace.size()))
        return -1;
    return m_triangleOfFace[face];
}

std::vector<int> MeshSoup::vertexSelection(std::span<const int> meshVertices) const
{
    std::vector<int> out;
    out.reserve(meshVertices.size());
    for (int v : meshVertices) {
        const int s = vertexOf(v);
        if (s >= 0 && !vertices[s].removed)
            out.push_back(s);
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
}

std::vector<int> MeshSoup::triangleSelection(std::span<const int> faces) const
{
    std::vector<int> out;
    out.reserve(faces.size());
    for (int f : faces) {
        const int t = triangleOf(f);
        if (t >= 0 && !triangles[t].removed)
            out.push_back(t);
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
}

int MeshSoup::addGroup(const QString &baseName, int materialIndex)
{
    QStringList taken;
    for (const MeshGroup &g : groups)
        taken.push_back(g.name);
    MeshGroup group;
    group.name = uniqueMs3dName(taken, baseName);
    group.materialIndex = materialIndex;
    groups.push_back(group);
    return static_cast<int>(groups.size()) - 1;
}

int MeshSoup::addVertex(const SoupVertex &vertex)
{
    vertices.push_back(vertex);
    m_recompute.push_back(0);
    return static_cast<int>(vertices.size()) - 1;
}

int MeshSoup::addTriangle(const SoupTriangle &triangle)
{
    triangles.push_back(triangle);
    return static_cast<int>(triangles.size()) - 1;
}

int MeshSoup::liveVertexCount() const
{
    return static_cast<int>(std::count_if(vertices.begin(), vertices.end(),
                                          [](const SoupVertex &v) { return !v.removed; }));
}

int MeshSoup::liveTriangleCount() const
{
    return static_cast<int>(std::count_if(triangles.begin(), triangles.end(),
                                          [](const SoupTriangle &t) { return !t.removed; }));
}

void MeshSoup::recomputeNormalsAt(int vertex)
{
    if (m_recompute.size() < vertices.size())
        m_recompute.resize(vertices.size(), 0);
    m_recompute[vertex] = 1;
}

void MeshSoup::recomputeNormalsOf(int triangle)
{
    for (const SoupCorner &c : triangles[triangle].corners)
        recomputeNormalsAt(c.vertex);
}

void MeshSoup::removeUnusedVertices(std::span<const int> candidates)
{
    std::vector<std::uint8_t> used(vertices.size(), 0);
    for (const SoupTriangle &t : triangles) {
        if (!t.removed)
            for (const SoupCorner &c : t.corners)
                used[c.vertex] = 1;
    }
    for (int v : candidates) {
        if (v >= 0 && v < static_cast<int>(vertices.size()) && !used[v])
            vertices[v].removed = true;
    }
}

QString MeshSoup::checkTriangles(const std::vector<int> &liveTriangles) const
{
    int collapsed = 0;
    int first = -1;
    for (size_t i = 0; i < liveTriangles.size(); ++i) {
        const SoupTriangle &t = triangles[liveTriangles[i]];
        const int a = t.corners[0].vertex, b = t.corners[1].vertex, c = t.corners[2].vertex;
        const bool degenerate =
            a == b || b == c || a == c ||
            isDegenerateTriangle(vertices[a].position, vertices[b].position, vertices[c].position);
        const bool wasDegenerate = t.sourceFace >= 0 &&
                                   t.sourceFace < static_cast<int>(m_sourceWasDegenerate.size()) &&
                                   m_sourceWasDegenerate[t.sourceFace];
        if (degenerate && !wasDegenerate) {
            if (collapsed++ == 0)
                first = static_cast<int>(i);
        }
    }
    if (collapsed == 0)
        return {};
    return QCoreApplication::translate(
               "Modelling",
               "%n triangle(s) would collapse into a line or a point (the first would be triangle "
               "%1). Move their corners apart, or delete those triangles first.",
               nullptr, collapsed)
        .arg(first);
}

MeshEditResult MeshSoup::finish(const QString &text, std::span<const int> selectVertices,
                                std::span<const int> selectTriangles)
{
    auto refuse = [](const QString &reason) { return MeshEditResult::refused(reason); };
    // New indices of what remains.
    std::vector<int> vertexIndex(vertices.size(), -1);
    int vertexCount = 0;
    for (size_t v = 0; v < vertices.size(); ++v) {
        if (!vertices[v].removed)
            vertexIndex[v] = vertexCount++;
    }
    std::vector<int> live;
    live.reserve(triangles.size());
    for (size_t t = 0; t < triangles.size(); ++t) {
        if (triangles[t].removed)
            continue;
        for (const SoupCorner &c : triangles[t].corners) {
            if (c.vertex < 0 || c.vertex >= static_cast<int>(vertices.size()) ||
                vertices[c.vertex].removed)
                return refuse(QCoreApplication::translate(
                    "Modelling", "A triangle would use a vertex that does not exist."));
        }
        live.push_back(static_cast<int>(t));
    }
    if (vertexCount > Ms3dLimits::MaxVertices)
        return refuse(QCoreApplication::translate(
                          "Modelling", "The model would have %1 vertices; MS3D files hold at most "
                                       "%2. Delete or weld vertices first.")
                          .arg(vertexCount)
                          .arg(Ms3dLimits::MaxVertices));
    if (static_cast<int>(live.size()) > Ms3dLimits::MaxTriangles)
        return refuse(QCoreApplication::translate(
                          "Modelling", "The model would have %1 triangles; MS3D files hold at "
                                       "most %2. Delete triangles first.")
                          .arg(live.size())
                          .arg(Ms3dLimits::MaxTriangles));
    if (static_cast<int>(groups.size()) > Ms3dLimits::MaxGroups)
        return refuse(QCoreApplication::translate(
                          "Modelling",
                          "The model would have %1 groups; MS3D files hold at most %2. Delete "
                          "or merge groups first.")
                          .arg(groups.size())
                          .arg(Ms3dLimits::MaxGroups));
    if (static_cast<int>(materials.size()) > Ms3dLimits::MaxMaterials)
        return refuse(QCoreApplication::translate(
                          "Modelling",
                          "The model would have %1 materials; MS3D files hold at most %2. "
                          "Delete materials first.")
                          .arg(materials.size())
                          .arg(Ms3dLimits::MaxMaterials));
    for (const SoupVertex &v : vertices) {
        if (!v.removed && !finite(v.position))
            return refuse(QCoreApplication::translate(
                "Modelling", "A vertex would be moved beyond the range of coordinates a model "
                             "can hold."));
    }
    if (const QString problem = checkTriangles(live); !problem.isEmpty())
        return refuse(problem);

    // What the MS3D writer would do with a model without groups, a face outside every group or
    // a group pointing at a missing material, done here so that what is saved is what the
    // document holds.
    if (groups.empty()) {
        MeshGroup group;
        group.name = QStringLiteral("mesh");
        groups.push_back(group);
    }
    const int groupCount = static_cast<int>(groups.size());
    for (int t : live) {
        if (triangles[t].group < 0 || triangles[t].group >= groupCount)
            triangles[t].group = 0;
    }
    for (MeshGroup &g : groups) {
        if (g.materialIndex < -1 || g.materialIndex >= static_cast<int>(materials.size()))
            g.materialIndex = -1;
    }
    if (static_cast<int>(live.size()) > 0) {
        std::vector<int> perGroup(groupCount, 0);
        for (int t : live)
            ++perGroup[triangles[t].group];
        for (int g = 0; g < groupCount; ++g) {
            if (perGroup[g] > Ms3dLimits::MaxGroupTriangles)
                return refuse(QCoreApplication::translate(
                                  "Modelling", "Group '%1' would have %2 triangles; MS3D groups "
                                               "hold at most %3. Split the group first.")
                                  .arg(groups[g].name)
                                  .arg(perGroup[g])
                                  .arg(Ms3dLimits::MaxGroupTriangles));
        }
    }

    // Corner normals from the smoothing groups where the operation asked for them.
    if (std::any_of(m_recompute.begin(), m_recompute.end(), [](std::uint8_t r) { return r; })) {
        std::vector<std::array<int, 3>> corners(live.size());
        std::vector<std::uint8_t> smoothing(live.size());
        std::vector<std::array<OpenMesh::Vec3f, 3>> normals(live.size());
        std::vector<OpenMesh::Vec3f> positions(vertices.size());
        for (size_t v = 0; v < vertices.size(); ++v)
            positions[v] = vertices[v].position;
        for (size_t i = 0; i < live.size(); ++i) {
            const SoupTriangle &t = triangles[live[i]];
            for (int k = 0; k < 3; ++k) {
                corners[i][k] = t.corners[k].vertex;
                normals[i][k] = t.corners[k].normal;
            }
            smoothing[i] = t.smoothing;
        }
        m_recompute.resize(vertices.size(), 0);
        smoothedCornerNormals(corners, smoothing, positions, m_recompute, normals);
        for (size_t i = 0; i < live.size(); ++i) {
            for (int k = 0; k < 3; ++k)
                triangles[live[i]].corners[k].normal = normals[i][k];
        }
    }
    for (int t : live) {
        for (const SoupCorner &c : triangles[t].corners) {
            if (!finite(c.normal) || !finite(c.uv))
                return refuse(QCoreApplication::translate(
                    "Modelling", "A normal or texture coordinate would not be a finite number."));
        }
    }

    MeshEditResult result;
    result.text = text;
    result.part = std::make_unique<MeshPart>();
    MeshPart &part = *result.part;
    MeshBuilder builder(vertexCount, static_cast<int>(live.size()));
    for (const SoupVertex &v : vertices) {
        if (!v.removed)
            builder.addVertex(v.position);
    }
    for (int t : live) {
        const SoupTriangle &tri = triangles[t];
        std::array<OpenMesh::Vec3f, 3> normals;
        std::array<OpenMesh::Vec2f, 3> uvs;
        int v[3];
        for (int k = 0; k < 3; ++k) {
            v[k] = vertexIndex[tri.corners[k].vertex];
            normals[k] = tri.corners[k].normal;
            uvs[k] = tri.corners[k].uv;
        }
        builder.addTriangle(v[0], v[1], v[2], &normals, &uvs);
    }
    builder.finish(&part.mesh);
    Mesh &mesh = part.mesh;
    const auto source = meshprops::sourceVertex(mesh);
    auto vflags = meshprops::vertexFlags(mesh);
    const bool weighted =
        m_hasWeights || std::any_of(vertices.begin(), vertices.end(), [](const SoupVertex &v) {
            return !v.removed && !v.weights.isEmpty();
        });
    std::span<SkinInfluences> weights;
    if (weighted)
        weights = meshprops::weights(mesh);
    for (size_t v = 0, out = 0; v < vertices.size(); ++v) {
        if (vertices[v].removed)
            continue;
        vflags[out] = vertices[v].flags;
        if (weighted)
            weights[out] = vertices[v].weights;
        ++out;
    }
    for (size_t v = vertexCount; v < mesh.n_vertices(); ++v) {
        vflags[v] = vflags[source[v]];
        if (weighted)
            weights[v] = weights[source[v]];
    }
    auto faceGroup = meshprops::faceGroup(mesh);
    auto fflags = meshprops::faceFlags(mesh);
    auto smoothing = meshprops::smoothingGroup(mesh);
    std::vector<int> triangleIndex(triangles.size(), -1);
    for (size_t i = 0; i < live.size(); ++i) {
        const SoupTriangle &t = triangles[live[i]];
        faceGroup[i] = t.group;
        fflags[i] = t.flags;
        smoothing[i] = t.smoothing;
        triangleIndex[live[i]] = static_cast<int>(i);
    }

    // Group lists: the listed order of what remains (by input face), then the rest in order.
    std::vector<int> newOfSourceFace(m_triangleOfFace.size(), -1);
    for (size_t i = 0; i < live.size(); ++i) {
        const int f = triangles[live[i]].sourceFace;
        if (f >= 0 && f < static_cast<int>(newOfSourceFace.size()) && newOfSourceFace[f] < 0)
            newOfSourceFace[f] = static_cast<int>(i);
    }
    std::vector<std::uint8_t> listed(live.size(), 0);
    std::vector<std::vector<int>> order(groupCount);
    for (int g = 0; g < groupCount; ++g) {
        for (int f : groups[g].triangleOrder) {
            const int n =
                f >= 0 && f < static_cast<int>(newOfSourceFace.size()) ? newOfSourceFace[f] : -1;
            if (n >= 0 && faceGroup[n] == g && !listed[n]) {
                listed[n] = 1;
                order[g].push_back(n);
            }
        }
    }
    for (size_t i = 0; i < live.size(); ++i) {
        if (!listed[i])
            order[faceGroup[i]].push_back(static_cast<int>(i));
    }
    for (int g = 0; g < groupCount; ++g)
        groups[g].triangleOrder = std::move(order[g]);
    part.groups = std::move(groups);
    part.materials = std::move(materials);

    for (int v : selectVertices) {
        if (v >= 0 && v < static_cast<int>(vertexIndex.size()) && vertexIndex[v] >= 0)
            result.vertices.push_back(vertexIndex[v]);
    }
    for (int t : selectTriangles) {
        if (t >= 0 && t < static_cast<int>(triangleIndex.size()) && triangleIndex[t] >= 0)
            result.faces.push_back(triangleIndex[t]);
    }
    std::sort(result.vertices.begin(), result.vertices.end());
    result.vertices.erase(std::unique(result.vertices.begin(), result.vertices.end()),
                          result.vertices.end());
    std::sort(result.faces.begin(), result.faces.end());
    result.faces.erase(std::unique(result.faces.begin(), result.faces.end()), result.faces.end());
    return result;
}

} // namespace marionette
