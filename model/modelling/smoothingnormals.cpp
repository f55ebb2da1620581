#include "smoothingnormals.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace marionette {

OpenMesh::Vec3f triangleNormal(const OpenMesh::Vec3f &p0, const OpenMesh::Vec3f &p1,
                               const OpenMesh::Vec3f &p2)
{
    // PolyMeshT::calc_face_normal's order of operations: (p2 - p1) × (p0 - p1).
    OpenMesh::Vec3f n = OpenMesh::cross(p2 - p1, p0 - p1);
    const float length = n.norm();
    if (length == 0.0f)
        return OpenMesh::Vec3f(0, 0, 0);
    n *= 1.0f / length;
    return n;
}

bool isDegenerateTriangle(const OpenMesh::Vec3f &p0, const OpenMesh::Vec3f &p1,
                          const OpenMesh::Vec3f &p2)
{
    // In double: float cross products of long thin triangles lose the very digits that decide.
    const OpenMesh::Vec3d a(p0[0], p0[1], p0[2]);
    const OpenMesh::Vec3d b(p1[0], p1[1], p1[2]);
    const OpenMesh::Vec3d c(p2[0], p2[1], p2[2]);
    const double longest2 = std::max({(b - a).sqrnorm(), (c - b).sqrnorm(), (a - c).sqrnorm()});
    if (!(longest2 > 0.0))
        return true;
    // |cross| is twice the area = longest edge × height.
    const double twiceArea = OpenMesh::cross(b - a, c - a).norm();
    return twiceArea <= 1e-6 * longest2;
}

void smoothedCornerNormals(std::span<const std::array<int, 3>> triangles,
                           std::span<const std::uint8_t> smoothing,
                           std::span<const OpenMesh::Vec3f> positions,
                           std::span<const std::uint8_t> recompute,
                           std::span<std::array<OpenMesh::Vec3f, 3>> out)
{
    const bool all = recompute.empty();
    auto flagged = [&](int v) { return all || recompute[v] != 0; };
    // Corners to write, keyed by (vertex, group): sorting brings each smoothing fan together
    // without a hash map (the whole mesh for Smooth All).
    struct Corner
    {
        std::uint64_t key;
        int corner; // 3 × triangle + k
    };
    std::vector<Corner> corners;
    std::vector<OpenMesh::Vec3f> faceNormal(triangles.size(), OpenMesh::Vec3f(0, 0, 0));
    for (size_t t = 0; t < triangles.size(); ++t) {
        const std::array<int, 3> &v = triangles[t];
        if (!flagged(v[0]) && !flagged(v[1]) && !flagged(v[2]))
            continue;
        faceNormal[t] = triangleNormal(positions[v[0]], positions[v[1]], positions[v[2]]);
        for (int k = 0; k < 3; ++k) {
            if (!flagged(v[k]))
                continue;
            if (smoothing[t] == 0) {
                out[t][k] = faceNormal[t];
                continue;
            }
            corners.push_back({std::uint64_t(v[k]) << 8 | smoothing[t], int(3 * t + k)});
        }
    }
    // A flagged vertex's fan includes every triangle around it, and each of those has this
    // vertex as a flagged corner, so the face normals summed below were all computed above.
    std::sort(corners.begin(), corners.end(), [](const Corner &a, const Corner &b) {
        return a.key != b.key ? a.key < b.key : a.corner < b.corner;
    });
    for (size_t begin = 0; begin < corners.size();) {
        size_t end = begin;
        OpenMesh::Vec3f sum(0, 0, 0);
        while (end < corners.size() && corners[end].key == corners[begin].key)
            sum += faceNormal[corners[end++].corner / 3];
        const float length = sum.norm();
        for (size_t i = begin; i < end; ++i) {
            const int t = corners[i].corner / 3;
            // A fan of degenerate triangles sums to nothing: fall back to the face's own.
            out[t][corners[i].corner % 3] = length > 0.0f ? sum / length : faceNormal[t];
        }
        begin = end;
    }
}

} // namespace marionette
