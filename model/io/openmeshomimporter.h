#pragma once

#include "openmeshpolygonsoup.h"

#include <OpenMesh/Core/IO/importer/ImporterT.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>

#include <QString>

#include <atomic>
#include <vector>

namespace marionette {

/// Polygon mesh the OM reader fills (its native topology: the OM format stores halfedges).
using OpenMeshOmMesh = OpenMesh::PolyMesh_ArrayKernelT<>;

/// OM files Marionette writes keep the face groups: meshprops::kFaceGroup as a persistent face
/// property, and the groups, one "name<TAB>material" line each, in this mesh property.
inline constexpr const char *kOmGroupsProperty = "marionette:groups";

/// Importer for OpenMesh's own .om files. The OM reader needs a real kernel (it restores
/// halfedge topology and named properties), so this is an ImporterT over a polygon mesh, with
/// every handle the file supplies checked before ImporterT writes through it (ImporterT does no
/// checks: a hostile file would write out of bounds) and element counts capped by the file size.
/// toSoup() then validates the whole topology and hands polygons to the common import path.
class OpenMeshOmImporter : public OpenMesh::IO::ImporterT<OpenMeshOmMesh>
{
public:
    struct Limits
    {
        qint64 maxVertices = 0;
        qint64 maxFaces = 0;
        qint64 maxEdges = 0;
    };

    OpenMeshOmImporter(OpenMeshOmMesh &mesh, const Limits &limits, const std::atomic<bool> *cancel);

    /// Checks the restored topology (every handle in range, every face a closed cycle of its own
    /// halfedges) and appends vertices and polygons, with normals and texture coordinates, and
    /// the face groups when the file has them (kOmGroupsProperty), to `soup`. False with
    /// `*reason` when the file's topology is inconsistent.
    bool toSoup(OpenMeshPolygonSoup &soup, qint64 *degenerateFaces, QString *reason) const;

    OpenMesh::VertexHandle add_vertex(const OpenMesh::Vec3f &point) override;
    OpenMesh::VertexHandle add_vertex(const OpenMesh::Vec3d &point) override;
    OpenMesh::VertexHandle add_vertex() override;
    OpenMesh::HalfedgeHandle add_edge(OpenMesh::VertexHandle v0,
                                      OpenMesh::VertexHandle v1) override;
    OpenMesh::FaceHandle add_face(const VHandles &indices) override;
    OpenMesh::FaceHandle add_face(OpenMesh::HalfedgeHandle heh) override;
    void add_face_texcoords(OpenMesh::FaceHandle, OpenMesh::VertexHandle,
                            const std::vector<OpenMesh::Vec2f> &) override
    {}
    void add_face_texcoords(OpenMesh::FaceHandle, OpenMesh::VertexHandle,
                            const std::vector<OpenMesh::Vec3f> &) override
    {}
    void set_point(OpenMesh::VertexHandle vh, const OpenMesh::Vec3f &point) override;
    void set_halfedge(OpenMesh::VertexHandle vh, OpenMesh::HalfedgeHandle heh) override;
    void set_normal(OpenMesh::VertexHandle vh, const OpenMesh::Vec3f &normal) override;
    void set_normal(OpenMesh::VertexHandle vh, const OpenMesh::Vec3d &normal) override;
    void set_texcoord(OpenMesh::VertexHandle vh, const OpenMesh::Vec2f &texcoord) override;
    void set_texcoord(OpenMesh::HalfedgeHandle heh, const OpenMesh::Vec2f &texcoord) override;
    void set_next(OpenMesh::HalfedgeHandle heh, OpenMesh::HalfedgeHandle next) override;
    void set_face(OpenMesh::HalfedgeHandle heh, OpenMesh::FaceHandle fh) override;
    void set_status(OpenMesh::VertexHandle, const OpenMesh::Attributes::StatusInfo &) override {}
    void set_status(OpenMesh::HalfedgeHandle, const OpenMesh::Attributes::StatusInfo &) override {}
    void set_status(OpenMesh::EdgeHandle, const OpenMesh::Attributes::StatusInfo &) override {}
    void set_status(OpenMesh::FaceHandle, const OpenMesh::Attributes::StatusInfo &) override {}
    void set_normal(OpenMesh::FaceHandle, const OpenMesh::Vec3f &) override {}
    void set_normal(OpenMesh::FaceHandle, const OpenMesh::Vec3d &) override {}

private:
    void tick();
    void checkVertex(OpenMesh::VertexHandle vh) const;
    void checkHalfedge(OpenMesh::HalfedgeHandle heh) const;

    OpenMeshOmMesh &m_mesh;
    Limits m_limits;
    const std::atomic<bool> *m_cancel = nullptr;
    qint64 m_elements = 0;
    bool m_sawVertexNormals = false;
    bool m_sawVertexUvs = false;
    bool m_sawHalfedgeUvs = false;
    // Faces given as vertex lists (OM files before format 2.0 store faces that way).
    std::vector<int> m_listStart{0};
    std::vector<int> m_listVertices;
};

} // namespace marionette
