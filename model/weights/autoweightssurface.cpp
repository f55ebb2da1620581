#include "autoweightssurface.h"

#include "model/meshproperties.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace marionette {

namespace {

/// Union-find with path halving. Written here because neither Qt, OpenMesh nor Eigen label
/// connected components, and the surface's triangles (on source vertices, duplicates folded in)
/// are not OpenMesh's connectivity anyway.
class Components
{
public:
    explicit Components(int count) : m_parent(count)
    {
        std::iota(m_parent.begin(), m_parent.end(), 0);
    }

    int find(int v)
    {
        while (m_parent[v] != v) {
            m_parent[v] = m_parent[m_parent[v]];
            v = m_parent[v];
        }
        return v;
    }
    void join(int a, int b)
    {
        a = find(a);
        b = find(b);
        // The smaller index becomes the root, so every island's root is its lowest vertex.
        if (a < b)
            m_parent[b] = a;
        else if (b < a)
            m_parent[a] = b;
    }

private:
    std::vector<int> m_parent;
};

} // namespace

AutoWeightsSurface AutoWeightsSurface::fromMesh(const Mesh &mesh)
{
    AutoWeightsSurface s;
    const int total = static_cast<int>(mesh.n_vertices());
    const int sources = std::clamp(meshprops::sourceVertexCount(mesh), 0, total);
    const std::span<const int> sourceOf = meshprops::sourceVertex(mesh);
    const auto toSource = [&](int v) {
        if (v >= sources && static_cast<size_t>(v) < sourceOf.size() && sourceOf[v] >= 0 &&
            sourceOf[v] < sources)
            return sourceOf[v];
        return v < sources ? v : -1;
    };

    s.points.resize(sources);
    s.packedPoints.resize(3 * static_cast<size_t>(sources));
    Eigen::AlignedBox3d box;
    for (int v = 0; v < sources; ++v) {
        const auto p = mesh.point(OpenMesh::VertexHandle(v));
        s.points[v] = Eigen::Vector3d(p[0], p[1], p[2]);
        if (!s.points[v].allFinite()) {
            s.hasNonFinitePoint = true;
            return s;
        }
        for (int k = 0; k < 3; ++k)
            s.packedPoints[3 * static_cast<size_t>(v) + k] = p[k];
        box.extend(s.points[v]);
    }
    s.diagonal = sources > 0 ? box.diagonal().norm() : 0.0;

    s.triangles.reserve(mesh.n_faces());
    for (const auto face : mesh.faces()) {
        if (mesh.status(face).deleted())
            continue;
        std::array<int, 3> t{-1, -1, -1};
        int k = 0;
        for (const auto v : mesh.fv_range(face)) {
            if (k < 3)
                t[k] = toSource(v.idx());
            ++k;
        }
        if (k != 3 || t[0] < 0 || t[1] < 0 || t[2] < 0 || t[0] == t[1] || t[1] == t[2] ||
            t[0] == t[2])
            continue;
        s.triangles.push_back(t);
    }
    s.packedTriangles.reserve(3 * s.triangles.size());
    s.normals.assign(sources, Eigen::Vector3d::Zero());
    s.areas.assign(sources, 0.0);
    Components components(sources);
    for (const auto &t : s.triangles) {
        const Eigen::Vector3d n =
            (s.points[t[1]] - s.points[t[0]]).cross(s.points[t[2]] - s.points[t[0]]);
        const double area = 0.5 * n.norm();
        for (int c : t) {
            s.packedTriangles.push_back(static_cast<std::uint32_t>(c));
            s.normals[c] += n; // |n| = twice the area: area-weighted
            s.areas[c] += area / 3.0;
        }
        components.join(t[0], t[1]);
        components.join(t[1], t[2]);
    }
    for (Eigen::Vector3d &n : s.normals) {
        const double length = n.norm();
        n = length > 0.0 ? Eigen::Vector3d(n / length) : Eigen::Vector3d::Zero();
    }
    s.island.assign(sources, -1);
    for (int v = 0; v < sources; ++v) {
        const int root = components.find(v);
        if (root == v)
            s.island[v] = s.islandCount++;
        else
            s.island[v] = s.island[root]; // root < v: already numbered
    }
    return s;
}

} // namespace marionette
