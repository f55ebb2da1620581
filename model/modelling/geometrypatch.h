#pragma once

#include "model/meshgeometry.h"

#include <vector>

namespace marionette {

/// A change of positions and normals only (a move, rotate or scale of some vertices): the values
/// before and after of just the elements that change, so an undo step costs what it touches, not
/// the whole mesh. Indices are the mesh's own (vertex, face and halfedge handles); the topology
/// must be the one the patch was computed on.
struct GeometryPatch
{
    template <typename T> struct Change
    {
        std::vector<int> indices;
        std::vector<T> before;
        std::vector<T> after;
    };
    using Vec3Change = Change<OpenMesh::Vec3f>;

    Vec3Change points;
    Vec3Change vertexNormals;
    Vec3Change faceNormals;
    /// Corner normals (per halfedge, as MS3D stores them per triangle corner).
    Vec3Change halfedgeNormals;
    /// Element counts of the mesh the patch belongs to (checked before applying).
    int vertexCount = 0;
    int faceCount = 0;
    int halfedgeCount = 0;

    bool isEmpty() const;
    /// True when `mesh` has the element counts the patch was made for.
    bool fits(const Mesh &mesh) const;
    /// `geometry` (captured from the mesh) with the after (or before) values written in.
    void applyTo(MeshGeometry &geometry, bool after) const;
    /// The same straight on a mesh (a preview on a scratch copy, say).
    void applyTo(Mesh &mesh, bool after) const;
    /// Bytes the patch holds (for the undo history's budget).
    std::size_t memoryUsage() const;
};

} // namespace marionette
