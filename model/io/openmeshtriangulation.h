#pragma once

#include <OpenMesh/Core/Geometry/VectorT.hh>

#include <array>
#include <atomic>
#include <span>
#include <vector>

namespace marionette {

/// How triangulatePolygon() split a polygon.
enum class Triangulation {
    /// Ear clipping along the outline: no triangle lies outside it.
    EarClipped,
    /// The outline could not be clipped (self-intersecting, degenerate, or too costly): what was
    /// left after the ears found was split as a fan, whose triangles may leave the outline.
    Fanned,
    /// `cancel` was set: nothing was appended.
    Cancelled,
};

/// Splits one polygon (corner positions in order) into corners.size() - 2 triangles of corner
/// indices, keeping its winding. Ear clipping in the plane of the polygon's Newell normal, so
/// concave polygons get no triangles outside their outline (OpenMesh's own triangulation is a
/// fan from corner 0, and Qt's triangulator is private API). Only reflex and flat corners can
/// block an ear, and they are looked up in z-order, so the outlines modelling tools write (caps,
/// concave n-gons, combs of 100,000 corners) take milliseconds: O(n log n) for the sort, then
/// work in proportion to the corners near each ear. Outlines whose every ear is a long sliver
/// (random stars, spirals of tens of thousands of corners) would take quadratic time: after a
/// bounded amount of work (about 0.1 s) what is left is fanned and Fanned returned. `cancel` is
/// polled throughout. Appends to `out`.
Triangulation triangulatePolygon(std::span<const OpenMesh::Vec3f> corners,
                                 std::vector<std::array<int, 3>> &out,
                                 const std::atomic<bool> *cancel = nullptr);

} // namespace marionette
