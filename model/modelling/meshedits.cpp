#include "meshedits.h"

#include "meshsoup.h"
#include "modellingtr.h"
#include "smoothingnormals.h"

#include "model/documentcontent.h"
#include "model/meshproperties.h"

#include <QCoreApplication>

#include <cmath>
#include <map>

namespace marionette {

namespace {

OpenMesh::Vec3f toVec(const Eigen::Vector3d &v)
{
    return OpenMesh::Vec3f(float(v.x()), float(v.y()), float(v.z()));
}

/// Directed edges of the selected triangles that border the selection: an edge is inside it
/// when exactly two selected triangles share it, in opposite directions; every other use of an
/// edge (one triangle, or a non-manifold fan) is a border. Pairs of (triangle, corner k): the
/// edge from corner k to corner k + 1.
std::vector<std::pair<int, int>> borderEdges(const MeshSoup &soup, const std::vector<int> &selected)
{
    std::map<std::pair<int, int>, std::vector<std::pair<int, int>>> uses;
    for (int t : selected) {
        for (int k = 0; k < 3; ++k) {
            const int a = soup.triangles[t].corners[k].vertex;
            const int b = soup.triangles[t].corners[(k + 1) % 3].vertex;
            uses[std::minmax(a, b)].push_back({t, k});
        }
    }
    std::vector<std::pair<int, int>> border;
    for (const auto &[edge, list] : uses) {
        if (list.size() == 2) {
            const auto &[t0, k0] = list[0];
            const auto &[t1, k1] = list[1];
            const int from0 = soup.triangles[t0].corners[k0].vertex;
            const int from1 = soup.triangles[t1].corners[k1].vertex;
            if (from0 != from1)
                continue; // shared both ways: inside the selection
        }
        border.insert(border.end(), list.begin(), list.end());
    }
    std::sort(border.begin(), border.end());
    return border;
}

} // namespace

MeshEditResult extrudeFaces(const DocumentContent &content, std::span<const int> faces,
                            const ExtrudeOptions &options)
{
    MeshSoup soup(content);
    const std::vector<int> selected = soup.triangleSelection(faces);
    if (selected.empty())
        return MeshEditResult::refused(Modelling::tr("Select the faces to extrude first."));
    if (!std::isfinite(options.distance) || options.distance == 0.0)
        return MeshEditResult::refused(
            Modelling::tr("The extrusion distance must be a number other than zero."));
    Eigen::Vector3d fixed = Eigen::Vector3d::Zero();
    if (options.mode == ExtrudeDirection::Fixed) {
        if (!options.direction.allFinite() || options.direction.isZero(0.0))
            return MeshEditResult::refused(
                Modelling::tr("The extrusion direction is not a valid direction."));
        fixed = options.direction.normalized() * options.distance;
    }

    // Which vertices the selection uses, and which must stay behind as well.
    const int vertexCount = static_cast<int>(soup.vertices.size());
    std::vector<std::uint8_t> inRegion(vertexCount, 0), staysBehind(vertexCount, 0);
    std::vector<std::uint8_t> isSelected(soup.triangles.size(), 0);
    std::vector<OpenMesh::Vec3f> normalSum(vertexCount, OpenMesh::Vec3f(0, 0, 0));
    for (int t : selected) {
        isSelected[t] = 1;
        const SoupTriangle &tri = soup.triangles[t];
        const OpenMesh::Vec3f n = triangleNormal(soup.vertices[tri.corners[0].vertex].position,
                                                 soup.vertices[tri.corners[1].vertex].position,
                                                 soup.vertices[tri.corners[2].vertex].position);
        for (const SoupCorner &c : tri.corners) {
            inRegion[c.vertex] = 1;
            normalSum[c.vertex] += n;
        }
    }
    for (size_t t = 0; t < soup.triangles.size(); ++t) {
        if (!isSelected[t] && !soup.triangles[t].removed)
            for (const SoupCorner &c : soup.triangles[t].corners)
                staysBehind[c.vertex] = 1;
    }
    const std::vector<std::pair<int, int>> border = borderEdges(soup, selected);
    for (const auto &[t, k] : border) {
        staysBehind[soup.triangles[t].corners[k].vertex] = 1;
        staysBehind[soup.triangles[t].corners[(k + 1) % 3].vertex] = 1;
    }

    // Where each region vertex goes: a copy when something stays behind, else itself.
    std::vector<int> moved(vertexCount, -1);
    std::vector<int> selectVertices;
    for (int v = 0; v < vertexCount; ++v) {
        if (!inRegion[v])
            continue;
        OpenMesh::Vec3f offset = toVec(fixed);
        if (options.mode == ExtrudeDirection::FaceNormals) {
            const float length = normalSum[v].norm();
            if (!(length > 1e-6f))
                return MeshEditResult::refused(
                    Modelling::tr(
                        "The selected faces point in opposite directions at vertex %1; extrude "
                        "them along a direction instead.")
                        .arg(v));
            offset = normalSum[v] * float(options.distance / length);
        }
        SoupVertex vertex = soup.vertices[v];
        vertex.position += offset;
        if (staysBehind[v]) {
            vertex.flags = 0;
            moved[v] = soup.addVertex(vertex);
        } else {
            soup.vertices[v].position = vertex.position;
            moved[v] = v;
        }
        selectVertices.push_back(moved[v]);
    }
    // Walls first (they read the corners before the faces move), then the faces.
    for (const auto &[t, k] : border) {
        const SoupTriangle &face = soup.triangles[t];
        const SoupCorner a = face.corners[k], b = face.corners[(k + 1) % 3];
        SoupCorner a2 = a, b2 = b;
        a2.vertex = moved[a.vertex];
        b2.vertex = moved[b.vertex];
        SoupTriangle wall;
        wall.group = face.group;
        wall.smoothing = face.smoothing;
        wall.corners = {a, b, b2};
        soup.recomputeNormalsOf(soup.addTriangle(wall));
        wall.corners = {a, b2, a2};
        soup.recomputeNormalsOf(soup.addTriangle(wall));
    }
    for (int t : selected) {
        for (SoupCorner &c : soup.triangles[t].corners)
            c.vertex = moved[c.vertex];
        soup.recomputeNormalsOf(t);
    }
    for (int v = 0; v < vertexCount; ++v) {
        if (inRegion[v])
            soup.recomputeNormalsAt(v);
    }
    return soup.finish(
        Modelling::tr("Extrude %n face(s)", nullptr, static_cast<int>(selected.size())),
        selectVertices, selected);
}

MeshEditResult duplicateFaces(const DocumentContent &content, std::span<const int> faces,
                              const Eigen::Vector3d &offset)
{
    MeshSoup soup(content);
    const std::vector<int> selected = soup.triangleSelection(faces);
    if (selected.empty())
        return MeshEditResult::refused(Modelling::tr("Select the faces to duplicate first."));
    if (!offset.allFinite())
        return MeshEditResult::refused(Modelling::tr("The offset is not a finite number."));
    std::vector<int> copy(soup.vertices.size(), -1);
    std::vector<int> newVertices, newTriangles;
    for (int t : selected) {
        SoupTriangle tri = soup.triangles[t];
        tri.sourceFace = -1;
        for (SoupCorner &c : tri.corners) {
            if (copy[c.vertex] < 0) {
                SoupVertex vertex = soup.vertices[c.vertex];
                vertex.position += toVec(offset);
                copy[c.vertex] = soup.addVertex(vertex);
                newVertices.push_back(copy[c.vertex]);
            }
            c.vertex = copy[c.vertex];
        }
        newTriangles.push_back(soup.addTriangle(tri));
    }
    return soup.finish(
        Modelling::tr("Duplicate %n face(s)", nullptr, static_cast<int>(selected.size())),
        newVertices, newTriangles);
}

MeshEditResult deleteFaces(const DocumentContent &content, std::span<const int> faces,
                           bool keepVertices)
{
    MeshSoup soup(content);
    const std::vector<int> selected = soup.triangleSelection(faces);
    if (selected.empty())
        return MeshEditResult::refused(Modelling::tr("Select the faces to delete first."));
    std::vector<int> candidates;
    for (int t : selected) {
        soup.triangles[t].removed = true;
        for (const SoupCorner &c : soup.triangles[t].corners)
            candidates.push_back(c.vertex);
    }
    if (!keepVertices)
        soup.removeUnusedVertices(candidates);
    return soup.finish(
        Modelling::tr("Delete %n face(s)", nullptr, static_cast<int>(selected.size())));
}

MeshEditResult deleteVertices(const DocumentContent &content, std::span<const int> vertices)
{
    MeshSoup soup(content);
    const std::vector<int> selected = soup.vertexSelection(vertices);
    if (selected.empty())
        return MeshEditResult::refused(Modelling::tr("Select the vertices to delete first."));
    std::vector<std::uint8_t> doomed(soup.vertices.size(), 0);
    for (int v : selected) {
        doomed[v] = 1;
        soup.vertices[v].removed = true;
    }
    for (SoupTriangle &t : soup.triangles) {
        for (const SoupCorner &c : t.corners)
            t.removed = t.removed || doomed[c.vertex];
    }
    return soup.finish(
        Modelling::tr("Delete %n vertex(es)", nullptr, static_cast<int>(selected.size())));
}

MeshEditResult reverseWinding(const DocumentContent &content, std::span<const int> faces)
{
    MeshSoup soup(content);
    const std::vector<int> selected = soup.triangleSelection(faces);
    if (selected.empty())
        return MeshEditResult::refused(Modelling::tr("Select the faces to turn round first."));
    for (int t : selected) {
        SoupTriangle &tri = soup.triangles[t];
        std::swap(tri.corners[1], tri.corners[2]);
        for (SoupCorner &c : tri.corners)
            c.normal = -c.normal;
    }
    return soup.finish(
        Modelling::tr("Reverse winding of %n face(s)", nullptr, static_cast<int>(selected.size())),
        {}, selected);
}

MeshEditResult setSmoothingGroup(const DocumentContent &content, std::span<const int> faces,
                                 int group)
{
    if (group < 0 || group > 32)
        return MeshEditResult::refused(
            Modelling::tr(
                "Smoothing groups are numbered 1 to 32 (0 makes faces flat); %1 is none of them.")
                .arg(group));
    MeshSoup soup(content);
    const std::vector<int> selected = soup.triangleSelection(faces);
    if (selected.empty())
        return MeshEditResult::refused(
            Modelling::tr("Select the faces to put in a smoothing group first."));
    for (int t : selected) {
        soup.triangles[t].smoothing = static_cast<std::uint8_t>(group);
        soup.recomputeNormalsOf(t);
    }
    return soup.finish(Modelling::tr("Set smoothing group %1").arg(group), {}, selected);
}

MeshEditResult smoothAll(const DocumentContent &content, std::span<const int> faces)
{
    const Mesh &mesh = content.mesh;
    const auto source = meshprops::sourceVertex(mesh);
    const auto faceSmoothing = meshprops::smoothingGroup(mesh);
    const int vertexCount = static_cast<int>(mesh.n_vertices());
    const int faceCount = static_cast<int>(mesh.n_faces());
    if (faceCount == 0)
        return MeshEditResult::refused(Modelling::tr("There are no faces to smooth."));
    auto sourceOf = [&](int v) { return v < static_cast<int>(source.size()) ? source[v] : v; };
    std::vector<std::array<int, 3>> triangles(faceCount);
    std::vector<std::array<OpenMesh::HalfedgeHandle, 3>> corners(faceCount);
    std::vector<std::array<OpenMesh::Vec3f, 3>> normals(faceCount);
    std::vector<std::uint8_t> smoothing(faceCount, 1);
    for (int f = 0; f < faceCount; ++f) {
        const OpenMesh::HalfedgeHandle h0 = mesh.halfedge_handle(OpenMesh::FaceHandle(f));
        corners[f] = {h0, mesh.next_halfedge_handle(h0), mesh.prev_halfedge_handle(h0)};
        for (int k = 0; k < 3; ++k) {
            triangles[f][k] = sourceOf(mesh.to_vertex_handle(corners[f][k]).idx());
            normals[f][k] = mesh.normal(corners[f][k]);
        }
        if (f < static_cast<int>(faceSmoothing.size()))
            smoothing[f] = faceSmoothing[f];
    }
    std::vector<std::uint8_t> recompute;
    if (!faces.empty()) {
        recompute.assign(vertexCount, 0);
        bool any = false;
        for (int f : faces) {
            if (f < 0 || f >= faceCount)
                continue;
            for (int s : triangles[f])
                recompute[s] = 1;
            any = true;
        }
        if (!any)
            return MeshEditResult::refused(Modelling::tr("Select the faces to smooth first."));
    }
    smoothedCornerNormals(triangles, smoothing,
                          std::span<const OpenMesh::Vec3f>(mesh.points(), vertexCount), recompute,
                          normals);
    MeshEditResult result;
    result.text = faces.empty() ? Modelling::tr("Smooth all")
                                : Modelling::tr("Smooth %n face(s)", nullptr, int(faces.size()));
    result.geometry = std::make_unique<GeometryPatch>();
    GeometryPatch &patch = *result.geometry;
    patch.vertexCount = vertexCount;
    patch.faceCount = faceCount;
    patch.halfedgeCount = static_cast<int>(mesh.n_halfedges());
    for (int f = 0; f < faceCount; ++f) {
        for (int k = 0; k < 3; ++k) {
            const OpenMesh::Vec3f old = mesh.normal(corners[f][k]);
            if (old == normals[f][k])
                continue;
            patch.halfedgeNormals.indices.push_back(corners[f][k].idx());
            patch.halfedgeNormals.before.push_back(old);
            patch.halfedgeNormals.after.push_back(normals[f][k]);
        }
    }
    return result;
}

} // namespace marionette
