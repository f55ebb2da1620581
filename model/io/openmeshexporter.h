#pragma once

#include "model/mesh.h"

#include <OpenMesh/Core/IO/exporter/BaseExporter.hh>

#include <span>
#include <vector>

namespace marionette {

/// OpenMesh exporter over the document's triangles with every corner mapped back to its file
/// (source) vertex, so the duplicates MeshBuilder made for non-manifold faces never appear as
/// extra vertices in OBJ/OFF/PLY/STL files: those formats store plain indexed polygons and hold
/// such faces as they are. Positions and normals are the rest mesh's or, for a posed export,
/// the skinned ones. No OpenMesh connectivity is built (a mesh cannot hold those faces).
class OpenMeshExporter : public OpenMesh::IO::BaseExporter
{
public:
    /// `positions` / `normals`: 3 floats per mesh vertex (source + duplicates) to use instead of
    /// the mesh's own (a posed export); empty spans = the rest mesh.
    explicit OpenMeshExporter(const Mesh &mesh, std::span<const float> positions = {},
                              std::span<const float> normals = {});

    /// True when some corner has a texture coordinate other than (0, 0).
    bool hasTexCoords() const { return m_hasUvs; }
    /// Source vertices whose corners carry different texture coordinates (formats with one UV
    /// per vertex keep the first).
    int uvSeamVertices() const { return m_uvSeamVertices; }
    int vertexCount() const { return static_cast<int>(m_points.size()); }
    int triangleCount() const { return static_cast<int>(m_triangles.size() / 3); }

    OpenMesh::Vec3f point(OpenMesh::VertexHandle vh) const override;
    OpenMesh::Vec3d pointd(OpenMesh::VertexHandle vh) const override;
    bool is_point_double() const override { return false; }
    OpenMesh::Vec3f normal(OpenMesh::VertexHandle vh) const override;
    OpenMesh::Vec3d normald(OpenMesh::VertexHandle vh) const override;
    bool is_normal_double() const override { return false; }
    OpenMesh::Vec3uc color(OpenMesh::VertexHandle) const override { return {0, 0, 0}; }
    OpenMesh::Vec4uc colorA(OpenMesh::VertexHandle) const override { return {0, 0, 0, 255}; }
    OpenMesh::Vec3ui colori(OpenMesh::VertexHandle) const override { return {0, 0, 0}; }
    OpenMesh::Vec4ui colorAi(OpenMesh::VertexHandle) const override { return {0, 0, 0, 255}; }
    OpenMesh::Vec3f colorf(OpenMesh::VertexHandle) const override { return {0, 0, 0}; }
    OpenMesh::Vec4f colorAf(OpenMesh::VertexHandle) const override { return {0, 0, 0, 1}; }
    OpenMesh::Vec2f texcoord(OpenMesh::VertexHandle vh) const override;
    OpenMesh::Vec2f texcoord(OpenMesh::HalfedgeHandle heh) const override;
    OpenMesh::Attributes::StatusInfo status(OpenMesh::VertexHandle) const override { return {}; }

    unsigned int get_vhandles(OpenMesh::FaceHandle fh,
                              std::vector<OpenMesh::VertexHandle> &vhandles) const override;
    /// Corner k of face f is "halfedge" 3f + k.
    OpenMesh::HalfedgeHandle getHeh(OpenMesh::FaceHandle fh,
                                    OpenMesh::VertexHandle vh) const override;
    unsigned int get_face_texcoords(std::vector<OpenMesh::Vec2f> &texcoords) const override;
    OpenMesh::Vec3f normal(OpenMesh::FaceHandle fh) const override;
    OpenMesh::Vec3d normald(OpenMesh::FaceHandle fh) const override;
    OpenMesh::Vec3uc color(OpenMesh::FaceHandle) const override { return {0, 0, 0}; }
    OpenMesh::Vec4uc colorA(OpenMesh::FaceHandle) const override { return {0, 0, 0, 255}; }
    OpenMesh::Vec3ui colori(OpenMesh::FaceHandle) const override { return {0, 0, 0}; }
    OpenMesh::Vec4ui colorAi(OpenMesh::FaceHandle) const override { return {0, 0, 0, 255}; }
    OpenMesh::Vec3f colorf(OpenMesh::FaceHandle) const override { return {0, 0, 0}; }
    OpenMesh::Vec4f colorAf(OpenMesh::FaceHandle) const override { return {0, 0, 0, 1}; }
    OpenMesh::Attributes::StatusInfo status(OpenMesh::FaceHandle) const override { return {}; }
    OpenMesh::Vec3uc color(OpenMesh::EdgeHandle) const override { return {0, 0, 0}; }
    OpenMesh::Vec4uc colorA(OpenMesh::EdgeHandle) const override { return {0, 0, 0, 255}; }
    OpenMesh::Vec3ui colori(OpenMesh::EdgeHandle) const override { return {0, 0, 0}; }
    OpenMesh::Vec4ui colorAi(OpenMesh::EdgeHandle) const override { return {0, 0, 0, 255}; }
    OpenMesh::Vec3f colorf(OpenMesh::EdgeHandle) const override { return {0, 0, 0}; }
    OpenMesh::Vec4f colorAf(OpenMesh::EdgeHandle) const override { return {0, 0, 0, 1}; }
    OpenMesh::Attributes::StatusInfo status(OpenMesh::EdgeHandle) const override { return {}; }
    int get_halfedge_id(OpenMesh::VertexHandle) override { return -1; }
    int get_halfedge_id(OpenMesh::FaceHandle) override { return -1; }
    int get_next_halfedge_id(OpenMesh::HalfedgeHandle) override { return -1; }
    int get_to_vertex_id(OpenMesh::HalfedgeHandle) override { return -1; }
    int get_face_id(OpenMesh::HalfedgeHandle) override { return -1; }
    OpenMesh::Attributes::StatusInfo status(OpenMesh::HalfedgeHandle) const override { return {}; }
    /// An empty kernel: the PLY writer looks for persistent custom properties there.
    const OpenMesh::BaseKernel *kernel() override { return &m_emptyKernel; }

    size_t n_vertices() const override { return m_points.size(); }
    size_t n_faces() const override { return m_triangles.size() / 3; }
    size_t n_edges() const override { return 0; }
    bool is_triangle_mesh() const override { return true; }
    bool has_vertex_normals() const override { return true; }
    bool has_vertex_texcoords() const override { return m_hasUvs; }
    bool has_face_normals() const override { return true; }

private:
    std::vector<OpenMesh::Vec3f> m_points;
    std::vector<OpenMesh::Vec3f> m_normals;
    std::vector<OpenMesh::Vec2f> m_vertexUvs;
    std::vector<int> m_triangles;
    std::vector<OpenMesh::Vec2f> m_cornerUvs;
    std::vector<OpenMesh::Vec3f> m_faceNormals;
    bool m_hasUvs = false;
    int m_uvSeamVertices = 0;
    OpenMesh::BaseKernel m_emptyKernel;
};

} // namespace marionette
