#pragma once

#include "model/mesh.h"

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <vector>

namespace marionette {

/// The mesh as automatic weights see it: one point per source (file) vertex, its triangles on
/// those points, normals, vertex areas and connected pieces ("islands"). The corner copies that
/// MeshBuilder makes for faces OpenMesh cannot hold (non-manifold fans, complex edges) are folded
/// back into their source vertex, so such a fan stays one surface and a copy gets exactly its
/// source's weights. Triangles with a repeated corner are left out; zero-area ones are kept for
/// the rays but add nothing to areas and normals.
struct AutoWeightsSurface
{
    std::vector<Eigen::Vector3d> points;
    std::vector<float> packedPoints; ///< x, y, z per point (TriangleBvh's layout)
    std::vector<std::array<int, 3>> triangles;
    std::vector<std::uint32_t> packedTriangles; ///< the same, 3 indices per triangle
    std::vector<Eigen::Vector3d> normals;       ///< area-weighted, unit; zero without faces
    std::vector<double> areas;                  ///< a third of the adjacent triangles' area
    std::vector<int> island;                    ///< connected piece of each point
    int islandCount = 0;
    /// Diagonal of the bounding box of the points (the scale for tolerances).
    double diagonal = 0.0;
    /// True when a coordinate is not a finite number (nothing else is filled in then).
    bool hasNonFinitePoint = false;

    int vertexCount() const { return static_cast<int>(points.size()); }

    /// The surface of `mesh` (source vertices 0..meshprops::sourceVertexCount(mesh) - 1).
    /// Islands are numbered in the order of their lowest vertex.
    static AutoWeightsSurface fromMesh(const Mesh &mesh);
};

} // namespace marionette
