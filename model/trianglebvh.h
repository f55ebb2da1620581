#pragma once

#include "raycast.h"

#include <cstdint>
#include <limits>
#include <span>
#include <vector>

namespace marionette {

/// Bounding volume hierarchy over a triangle mesh, for picking big meshes in well under a
/// frame. Built once per topology (binned surface-area heuristic, up to 4 triangles per leaf);
/// refit() updates the boxes to new positions of the same mesh (a new pose) in linear time
/// without rebuilding. raycast() takes the positions the boxes were last built or refitted for.
///
/// Written here rather than taken from a library: nanoflann (used for VertexKdTree) indexes
/// points and has no ray queries; Eigen's unsupported KdBVH keeps one object per leaf with
/// fixed round-robin median splits, cannot refit (its boxes are private) and its BVMinimize
/// allocates a priority queue per query; OpenMesh has no spatial index for rays.
class TriangleBvh
{
public:
    /// Builds over `triangles` (3 vertex indices each) on `positions` (3 floats per vertex).
    /// Triangles with an index out of range are left out.
    void build(std::span<const float> positions, std::span<const std::uint32_t> triangles);
    /// Recomputes every box for new positions of the same vertices (same count as at build()).
    void refit(std::span<const float> positions);
    void clear();

    bool isEmpty() const { return m_nodes.empty(); }
    int triangleCount() const { return static_cast<int>(m_original.size()); }
    int nodeCount() const { return static_cast<int>(m_nodes.size()); }

    /// Nearest hit, same result as raycastTriangles() over the triangles given to build()
    /// (triangle numbers are theirs). No allocation. Hits at `maxDistance` (model units) or
    /// beyond are ignored, which lets a short ray (a visibility test) skip most boxes.
    TriangleHit raycast(const Ray &ray, std::span<const float> positions,
                        double maxDistance = std::numeric_limits<double>::infinity()) const;

private:
    struct Node
    {
        float lo[3];
        float hi[3];
        // Leaf: count > 0 triangles from m_triangles[first]; inner: children first, first + 1.
        std::int32_t first;
        std::int32_t count;
    };

    void leafBounds(Node &node, std::span<const float> positions) const;

    std::vector<Node> m_nodes;
    std::vector<std::uint32_t> m_triangles; // 3 indices per triangle, in leaf order
    std::vector<std::int32_t> m_original;   // caller's triangle number, in leaf order
};

} // namespace marionette
