#pragma once

#include "mesh.h"

#include <vector>

namespace marionette {

/// The geometric part of a mesh (positions and every normal), captured so that commands which
/// move vertices (place at origin) can restore it exactly on undo without copying topology.
struct MeshGeometry
{
    std::vector<OpenMesh::Vec3f> points;
    std::vector<OpenMesh::Vec3f> vertexNormals;
    std::vector<OpenMesh::Vec3f> faceNormals;
    std::vector<OpenMesh::Vec3f> halfedgeNormals;

    static MeshGeometry capture(const Mesh &mesh);
    /// Writes the arrays back; they must come from a mesh with the same element counts.
    bool applyTo(Mesh &mesh) const;
    friend bool operator==(const MeshGeometry &, const MeshGeometry &) = default;
};

} // namespace marionette
