#pragma once

#include "model/mesh.h"

#include <array>
#include <cstdint>
#include <span>

namespace marionette {

/// Unit normal of the counter-clockwise triangle (p0, p1, p2), by the formula OpenMesh and
/// MeshBuilder use; zero for a triangle without area.
OpenMesh::Vec3f triangleNormal(const OpenMesh::Vec3f &p0, const OpenMesh::Vec3f &p1,
                               const OpenMesh::Vec3f &p2);

/// True when the triangle has no area to speak of: a corner repeated, or all three on one line
/// within float precision (its height is below a millionth of its longest edge).
bool isDegenerateTriangle(const OpenMesh::Vec3f &p0, const OpenMesh::Vec3f &p1,
                          const OpenMesh::Vec3f &p2);

/// Corner normals from MS3D smoothing groups, as MilkShape derives them: a corner of a triangle
/// in group g > 0 gets the normalised sum of the unit normals of the triangles around its
/// vertex that are in group g; a triangle in group 0 is flat (every corner gets its own normal).
/// `triangles` are vertex indices into `positions`, `smoothing` one group per triangle. Only
/// corners at vertices with `recompute[v] != 0` are written into `out` (one entry per
/// triangle); every corner when `recompute` is empty.
void smoothedCornerNormals(std::span<const std::array<int, 3>> triangles,
                           std::span<const std::uint8_t> smoothing,
                           std::span<const OpenMesh::Vec3f> positions,
                           std::span<const std::uint8_t> recompute,
                           std::span<std::array<OpenMesh::Vec3f, 3>> out);

} // namespace marionette
