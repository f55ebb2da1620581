#pragma once

#include <OpenMesh/Core/Geometry/VectorT.hh>

#include <array>
#include <span>
#include <vector>

namespace marionette {

/// Splits one polygon (corner positions in order) into corners.size() - 2 triangles of corner
/// indices, keeping its winding. Ear clipping in the plane of the polygon's Newell normal, so
/// concave polygons get no triangles outside their outline (OpenMesh's own triangulation is a
/// fan from corner 0, and Qt's triangulator is private API). Falls back to a fan for polygons
/// it cannot clip (self-intersecting, degenerate) and for very large ones (quadratic cost).
/// Appends to `out`.
void triangulatePolygon(std::span<const OpenMesh::Vec3f> corners,
                        std::vector<std::array<int, 3>> &out);

} // namespace marionette
