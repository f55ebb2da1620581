#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <limits>
#include <vector>

namespace marionette {

/// One planar cross-section of a triangle mesh: oriented segments in the plane's 2D coordinates
/// (u, v) = coordinates ((axis + 1) % 3, (axis + 2) % 3) of the slicer's frame. For a closed
/// mesh wound outwards the segments form anticlockwise loops around the solid, so the winding
/// number is 1 inside a part, 2 where two parts overlap, 0 outside.
struct MeshSection
{
    struct Cluster
    {
        Eigen::Vector2f centroid = Eigen::Vector2f::Zero(); ///< outline-length weighted
        Eigen::AlignedBox2f box;
        float length = 0.0f; ///< total outline length
    };

    int axis = 1;
    float value = 0.0f;
    std::vector<Eigen::Vector2f> from;
    std::vector<Eigen::Vector2f> to;

    bool isEmpty() const { return from.empty(); }
    /// Winding number of `p` (ray towards +u); for open or inconsistently wound meshes callers
    /// should use contains(), which falls back to the crossing parity.
    int winding(const Eigen::Vector2f &p) const;
    /// True when `p` is inside the solid: winding number > 0, or an odd number of crossings.
    bool contains(const Eigen::Vector2f &p) const;
    /// Distance from `p` along `dir` (snapped to ±u or ±v) to where the ray leaves the solid (the
    /// union of overlapping parts); 0 when `p` is outside; +inf when it never leaves.
    float exitDistance(const Eigen::Vector2f &p, const Eigen::Vector2f &dir) const;
    /// Closest point of the outline to `p` (p itself when the section is empty).
    Eigen::Vector2f closestOutlinePoint(const Eigen::Vector2f &p) const;
    /// Connected pieces of the outline, merged when closer than about `cell` (grid
    /// rasterisation, 8-connected), largest first.
    std::vector<Cluster> clusters(float cell) const;
};

/// Cross-sections of a triangle mesh with axis-aligned planes, for the H-Anim placement and
/// fitting. Triangles are bucketed per axis by their extent (a 1D interval index built on first
/// use), so a section costs time proportional to the triangles near the plane, not to the mesh.
/// A hand-written bucket index rather than a KD-tree (nanoflann): the queries are planes, not
/// neighbourhoods of points, and the buckets are built in one linear pass.
class MeshSlicer
{
public:
    MeshSlicer(std::vector<Eigen::Vector3f> points, std::vector<std::array<int, 3>> triangles);

    const std::vector<Eigen::Vector3f> &points() const { return m_points; }
    const std::vector<std::array<int, 3>> &triangles() const { return m_triangles; }
    const Eigen::AlignedBox3f &bounds() const { return m_bounds; }

    /// Applies p -> linear·p + translation to every point. When `linear` is a signed axis
    /// permutation times a positive scale (every turn placeAtOrigin makes) the indexes are
    /// remapped instead of rebuilt; otherwise they are dropped.
    void transform(const Eigen::Matrix3f &linear, const Eigen::Vector3f &translation);
    /// Section with the plane {p : p[axis] = value}.
    MeshSection section(int axis, float value) const;

private:
    struct AxisIndex
    {
        bool built = false;
        float lo = 0.0f;
        float width = 1.0f;
        bool reversed = false;  ///< bucket order runs against the axis (after a mirror)
        std::vector<int> start; ///< CSR: bucket b holds triangles[start[b] .. start[b + 1])
        std::vector<int> triangles;
    };
    void buildIndex(int axis) const;

    std::vector<Eigen::Vector3f> m_points;
    std::vector<std::array<int, 3>> m_triangles;
    Eigen::AlignedBox3f m_bounds;
    mutable std::array<AxisIndex, 3> m_index;
};

} // namespace marionette
