#include "topologyedits.h"

#include "meshsoup.h"
#include "modellingtr.h"

#include "model/documentcontent.h"
#include "model/meshproperties.h"

#include <OpenMesh/Core/Utils/PropertyManager.hh>
#include <QCoreApplication>

#include <algorithm>
#include <array>
#include <numeric>
#include <utility>

namespace marionette {

namespace {

/// A face's corner data by mesh vertex, read before OpenMesh rewires the face.
struct FaceCorners
{
    std::array<int, 3> vertex;
    std::array<OpenMesh::Vec3f, 3> normal;
    std::array<OpenMesh::Vec2f, 3> uv;

    static FaceCorners of(const Mesh &mesh, OpenMesh::FaceHandle f)
    {
        FaceCorners c{};
        int k = 0;
        for (auto h : mesh.fh_range(f)) {
            if (k == 3)
                break;
            c.vertex[k] = mesh.to_vertex_handle(h).idx();
            c.normal[k] = mesh.normal(h);
            c.uv[k++] = mesh.texcoord2D(h);
        }
        return c;
    }
    int find(int v) const
    {
        for (int k = 0; k < 3; ++k) {
            if (vertex[k] == v)
                return k;
        }
        return -1;
    }
};

int sourceOf(std::span<const int> source, int v)
{
    return v < static_cast<int>(source.size()) ? source[v] : v;
}

} // namespace

MeshEditResult turnEdge(const DocumentContent &content, int faceA, int faceB)
{
    const int faceCount = static_cast<int>(content.mesh.n_faces());
    if (faceA < 0 || faceB < 0 || faceA >= faceCount || faceB >= faceCount || faceA == faceB)
        return MeshEditResult::refused(
            Modelling::tr("Select the two triangles that share the edge to turn."));
    Mesh mesh = content.mesh;
    const OpenMesh::FaceHandle fa(faceA), fb(faceB);
    OpenMesh::HalfedgeHandle shared;
    for (auto h : mesh.fh_range(fa)) {
        if (mesh.face_handle(mesh.opposite_halfedge_handle(h)) == fb)
            shared = h;
    }
    if (!shared.is_valid()) {
        // Do they share two vertices through corner copies? Then OpenMesh cannot see the edge.
        const auto source = meshprops::sourceVertex(content.mesh);
        int common = 0;
        for (auto a : mesh.fv_range(fa))
            for (auto b : mesh.fv_range(fb))
                common += sourceOf(source, a.idx()) == sourceOf(source, b.idx());
        return MeshEditResult::refused(
            common >= 2
                ? Modelling::tr("These triangles share their edge with other triangles too (a "
                                "non-manifold edge); Turn Edge needs an edge between exactly two "
                                "triangles.")
                : Modelling::tr("The two triangles do not share an edge."));
    }
    const OpenMesh::EdgeHandle edge = mesh.edge_handle(shared);
    if (!mesh.is_flip_ok(edge))
        return MeshEditResult::refused(Modelling::tr(
            "The other diagonal of these two triangles is already an edge; turning this one "
            "would duplicate it."));
    const FaceCorners before[2] = {FaceCorners::of(mesh, fa), FaceCorners::of(mesh, fb)};
    mesh.flip(edge);
    // OpenMesh keeps the face handles; each new corner takes the data its vertex had in the
    // same face, or else in the other one (the two corners that were only in one face).
    for (int i = 0; i < 2; ++i) {
        const OpenMesh::FaceHandle f = i == 0 ? fa : fb;
        for (auto h : mesh.fh_range(f)) {
            const int v = mesh.to_vertex_handle(h).idx();
            const FaceCorners &own = before[i], &other = before[1 - i];
            const FaceCorners &from = own.find(v) >= 0 ? own : other;
            const int k = from.find(v);
            mesh.set_normal(h, from.normal[k]);
            mesh.set_texcoord2D(h, from.uv[k]);
        }
    }
    MeshSoup soup(mesh, content.groups, content.materials);
    soup.judgeAgainst(content.mesh);
    const int ta = soup.triangleOf(faceA), tb = soup.triangleOf(faceB);
    soup.recomputeNormalsOf(ta);
    soup.recomputeNormalsOf(tb);
    return soup.finish(Modelling::tr("Turn edge"), {}, std::vector<int>{ta, tb});
}

MeshEditResult subdivideFaces(const DocumentContent &content, std::span<const int> faces,
                              SubdivideMode mode)
{
    Mesh mesh = content.mesh;
    const int oldVertices = static_cast<int>(mesh.n_vertices());
    const int oldFaces = static_cast<int>(mesh.n_faces());
    std::vector<int> selected;
    for (int f : faces) {
        if (f >= 0 && f < oldFaces)
            selected.push_back(f);
    }
    std::sort(selected.begin(), selected.end());
    selected.erase(std::unique(selected.begin(), selected.end()), selected.end());
    if (selected.empty())
        return MeshEditResult::refused(Modelling::tr("Select the faces to subdivide first."));

    // New vertices get their own entry in the source map below; a mesh that never had the
    // map (every vertex its own source) gets the identity first, or the new property's zeros
    // would fold every vertex into vertex 0.
    if (meshprops::sourceVertex(std::as_const(mesh)).empty()) {
        const std::span<int> identity = meshprops::sourceVertex(mesh);
        std::iota(identity.begin(), identity.end(), 0);
    }
    // Which original face each face comes from: split_copy() copies face properties to the new
    // faces, so the tag follows the splits.
    auto origin = OpenMesh::makeTemporaryProperty<OpenMesh::FaceHandle, int>(mesh);
    std::vector<FaceCorners> corners(oldFaces);
    std::vector<std::uint8_t> isSelected(oldFaces, 0);
    for (int f = 0; f < oldFaces; ++f) {
        origin[OpenMesh::FaceHandle(f)] = f;
        corners[f] = FaceCorners::of(mesh, OpenMesh::FaceHandle(f));
    }
    for (int f : selected)
        isSelected[f] = 1;
    // The corners a new vertex lies between (2 for a midpoint, 3 for a centre).
    std::vector<std::vector<int>> parents;
    auto newVertex = [&](std::vector<int> between) {
        OpenMesh::Vec3f p(0, 0, 0);
        for (int v : between)
            p += mesh.point(OpenMesh::VertexHandle(v));
        parents.push_back(std::move(between));
        return mesh.add_vertex(p / float(parents.back().size()));
    };

    if (mode == SubdivideMode::Midpoints) {
        std::vector<OpenMesh::EdgeHandle> edges;
        for (int f : selected) {
            for (auto e : mesh.fe_range(OpenMesh::FaceHandle(f)))
                edges.push_back(e);
        }
        std::sort(edges.begin(), edges.end());
        edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
        for (OpenMesh::EdgeHandle e : edges) {
            const OpenMesh::HalfedgeHandle h = mesh.halfedge_handle(e, 0);
            const int a = mesh.from_vertex_handle(h).idx(), b = mesh.to_vertex_handle(h).idx();
            mesh.split_edge_copy(e, newVertex({a, b}));
        }
        // In each selected face the first split left an edge from its midpoint to the opposite
        // corner; flipping it gives the four-way split.
        for (auto e : mesh.edges()) {
            const OpenMesh::HalfedgeHandle h = mesh.halfedge_handle(e, 0);
            if (mesh.is_boundary(e))
                continue;
            int m = mesh.from_vertex_handle(h).idx(), o = mesh.to_vertex_handle(h).idx();
            if (m < oldVertices)
                std::swap(m, o);
            if (m < oldVertices || o >= oldVertices)
                continue;
            const std::vector<int> &between = parents[m - oldVertices];
            if (std::find(between.begin(), between.end(), o) != between.end())
                continue; // a half of the split edge
            const int f0 = origin[mesh.face_handle(h)];
            const int f1 = origin[mesh.face_handle(mesh.opposite_halfedge_handle(h))];
            if (f0 == f1 && isSelected[f0] && mesh.is_flip_ok(e))
                mesh.flip(e);
        }
    } else {
        for (int f : selected) {
            const FaceCorners &c = corners[f];
            mesh.split_copy(OpenMesh::FaceHandle(f),
                            newVertex({c.vertex[0], c.vertex[1], c.vertex[2]}));
        }
    }

    // New vertices: their own sources, the mean weights of their corners, no flags.
    const int vertexCount = static_cast<int>(mesh.n_vertices());
    auto source = meshprops::sourceVertex(mesh);
    auto weights = meshprops::weights(mesh);
    auto vflags = meshprops::vertexFlags(mesh);
    for (int v = oldVertices; v < vertexCount; ++v) {
        const std::vector<int> &between = parents[v - oldVertices];
        std::vector<std::pair<JointId, float>> pairs;
        for (int p : between) {
            const SkinInfluences &w = weights[sourceOf(source, p)];
            for (int k = 0; k < w.count(); ++k)
                pairs.emplace_back(w.joints[k], w.weights[k] / float(between.size()));
        }
        source[v] = v;
        weights[v] = SkinInfluences::fromPairs(pairs).quantisedToPercent();
        vflags[v] = 0;
    }
    // Corner data of every face made from a split face, interpolated in its original face.
    std::vector<std::uint8_t> touched(oldFaces, 0);
    for (int f = oldFaces; f < static_cast<int>(mesh.n_faces()); ++f)
        touched[origin[OpenMesh::FaceHandle(f)]] = 1;
    for (auto f : mesh.faces()) {
        const int from = origin[f];
        if (!touched[from])
            continue;
        const FaceCorners &c = corners[from];
        for (auto h : mesh.fh_range(f)) {
            const int v = mesh.to_vertex_handle(h).idx();
            OpenMesh::Vec3f n(0, 0, 0);
            OpenMesh::Vec2f t(0, 0);
            const std::vector<int> own = {v};
            const std::vector<int> &between = v < oldVertices ? own : parents[v - oldVertices];
            for (int p : between) {
                const int k = c.find(p);
                if (k < 0)
                    continue;
                n += c.normal[k];
                t += c.uv[k] / float(between.size());
            }
            const float length = n.norm();
            mesh.set_normal(h, length > 0.0f ? n / length : n);
            mesh.set_texcoord2D(h, t);
        }
    }

    MeshSoup soup(mesh, content.groups, content.materials);
    std::vector<int> originOfFace(mesh.n_faces());
    for (auto f : mesh.faces())
        originOfFace[f.idx()] = origin[f];
    soup.judgeAgainst(content.mesh, originOfFace);
    std::vector<int> selectTriangles, selectVertices;
    for (auto f : mesh.faces()) {
        if (isSelected[origin[f]])
            selectTriangles.push_back(soup.triangleOf(f.idx()));
    }
    for (int v = oldVertices; v < vertexCount; ++v)
        selectVertices.push_back(soup.vertexOf(v));
    return soup.finish(
        Modelling::tr("Subdivide %n face(s)", nullptr, static_cast<int>(selected.size())),
        selectVertices, selectTriangles);
}

} // namespace marionette
