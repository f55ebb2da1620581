#pragma once

#include <OpenMesh/Core/Mesh/Traits.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

namespace marionette {

/// OpenMesh traits of the document's mesh: float geometry (the MS3D and GPU precision), normals
/// and texture coordinates per vertex and per halfedge (a halfedge is a triangle corner: MS3D
/// stores normals and UVs per corner), status flags for deletion bookkeeping.
struct MeshTraits : public OpenMesh::DefaultTraits
{
    using Point = OpenMesh::Vec3f;
    using Normal = OpenMesh::Vec3f;
    using TexCoord2D = OpenMesh::Vec2f;

    VertexAttributes(OpenMesh::Attributes::Normal | OpenMesh::Attributes::Status);
    HalfedgeAttributes(OpenMesh::Attributes::PrevHalfedge | OpenMesh::Attributes::Normal |
                       OpenMesh::Attributes::TexCoord2D);
    FaceAttributes(OpenMesh::Attributes::Normal | OpenMesh::Attributes::Status);
};

/// The document's triangle mesh. Vertex i of an imported file is vertex handle i; face i is
/// triangle i (see MeshBuilder for faces OpenMesh cannot hold as a manifold). Per-element
/// document data lives in named properties (see meshproperties.h).
using Mesh = OpenMesh::TriMesh_ArrayKernelT<MeshTraits>;

} // namespace marionette
