#pragma once

#include "openmeshpolygonsoup.h"

#include <OpenMesh/Core/IO/importer/BaseImporter.hh>

#include <atomic>
#include <functional>

namespace marionette {

/// OpenMesh importer that records what a reader delivers into an OpenMeshPolygonSoup instead of
/// building a mesh, so that Marionette decides what happens to each face (OpenMesh's ImporterT
/// silently drops faces with repeated vertices, duplicates vertices of non-manifold faces behind
/// the caller's back and writes through unchecked handles). Every handle is validated; invalid
/// ones, element counts beyond the limits and cancellation throw OpenMeshImportAbort.
///
/// Per-corner data: readers hand normals and texture coordinates to set_normal(vh)/
/// set_texcoord(vh). Values set right before a face (OBJ "f v/t/n") are that face's corner
/// data; values set in a vertex section (OFF, PLY) are vertex data. A value counts as corner
/// data when it was set since the previous face and the number of such calls is no more than
/// the face can explain (see cornerSetLimit()).
class OpenMeshSoupImporter : public OpenMesh::IO::BaseImporter
{
public:
    struct Limits
    {
        qint64 maxVertices = 0;
        qint64 maxFaces = 0;
        qint64 maxCorners = 0;
    };

    /// `indexBase` is added to vertex and face numbers in messages (1 for OBJ, 0 otherwise).
    /// `tick` (may be empty) is called every few thousand elements with (vertices, faces) so far.
    OpenMeshSoupImporter(OpenMeshPolygonSoup &soup, const Limits &limits, int indexBase,
                         const std::atomic<bool> *cancel,
                         std::function<void(qint64, qint64)> tick = {});

    /// add_face() calls made by the reader (kept or not).
    qint64 faceCalls() const { return m_faceCalls; }
    /// Faces dropped because fewer than three distinct vertices were left.
    qint64 degenerateFaces() const { return m_degenerateFaces; }
    /// Faces kept after removing repeated corners.
    qint64 repairedFaces() const { return m_repairedFaces; }

    // --- OpenMesh::IO::BaseImporter ---
    OpenMesh::VertexHandle add_vertex(const OpenMesh::Vec3f &point) override;
    OpenMesh::VertexHandle add_vertex(const OpenMesh::Vec3d &point) override;
    OpenMesh::VertexHandle add_vertex() override;
    OpenMesh::HalfedgeHandle add_edge(OpenMesh::VertexHandle, OpenMesh::VertexHandle) override;
    OpenMesh::FaceHandle add_face(const VHandles &indices) override;
    OpenMesh::FaceHandle add_face(OpenMesh::HalfedgeHandle) override;
    void add_face_texcoords(OpenMesh::FaceHandle fh, OpenMesh::VertexHandle vh,
                            const std::vector<OpenMesh::Vec2f> &texcoords) override;
    void add_face_texcoords(OpenMesh::FaceHandle, OpenMesh::VertexHandle,
                            const std::vector<OpenMesh::Vec3f> &) override
    {}
    void set_face_texindex(OpenMesh::FaceHandle, int) override {}
    void set_point(OpenMesh::VertexHandle vh, const OpenMesh::Vec3f &point) override;
    void set_halfedge(OpenMesh::VertexHandle, OpenMesh::HalfedgeHandle) override {}
    void set_normal(OpenMesh::VertexHandle vh, const OpenMesh::Vec3f &normal) override;
    void set_normal(OpenMesh::VertexHandle vh, const OpenMesh::Vec3d &normal) override;
    void set_color(OpenMesh::VertexHandle, const OpenMesh::Vec3uc &) override {}
    void set_color(OpenMesh::VertexHandle, const OpenMesh::Vec4uc &) override {}
    void set_color(OpenMesh::VertexHandle, const OpenMesh::Vec3f &) override {}
    void set_color(OpenMesh::VertexHandle, const OpenMesh::Vec4f &) override {}
    void set_texcoord(OpenMesh::VertexHandle vh, const OpenMesh::Vec2f &texcoord) override;
    void set_status(OpenMesh::VertexHandle, const OpenMesh::Attributes::StatusInfo &) override {}
    void set_next(OpenMesh::HalfedgeHandle, OpenMesh::HalfedgeHandle) override {}
    void set_face(OpenMesh::HalfedgeHandle, OpenMesh::FaceHandle) override {}
    void request_face_texcoords2D() override {}
    void set_texcoord(OpenMesh::HalfedgeHandle, const OpenMesh::Vec2f &) override {}
    void set_texcoord(OpenMesh::VertexHandle, const OpenMesh::Vec3f &) override {}
    void set_texcoord(OpenMesh::HalfedgeHandle, const OpenMesh::Vec3f &) override {}
    void set_status(OpenMesh::HalfedgeHandle, const OpenMesh::Attributes::StatusInfo &) override {}
    void set_color(OpenMesh::EdgeHandle, const OpenMesh::Vec3uc &) override {}
    void set_color(OpenMesh::EdgeHandle, const OpenMesh::Vec4uc &) override {}
    void set_color(OpenMesh::EdgeHandle, const OpenMesh::Vec3f &) override {}
    void set_color(OpenMesh::EdgeHandle, const OpenMesh::Vec4f &) override {}
    void set_status(OpenMesh::EdgeHandle, const OpenMesh::Attributes::StatusInfo &) override {}
    void set_normal(OpenMesh::FaceHandle fh, const OpenMesh::Vec3f &normal) override;
    void set_normal(OpenMesh::FaceHandle fh, const OpenMesh::Vec3d &normal) override;
    void set_color(OpenMesh::FaceHandle, const OpenMesh::Vec3uc &) override {}
    void set_color(OpenMesh::FaceHandle, const OpenMesh::Vec4uc &) override {}
    void set_color(OpenMesh::FaceHandle, const OpenMesh::Vec3f &) override {}
    void set_color(OpenMesh::FaceHandle, const OpenMesh::Vec4f &) override {}
    void set_status(OpenMesh::FaceHandle, const OpenMesh::Attributes::StatusInfo &) override {}
    void add_texture_information(int id, std::string name) override;
    size_t n_vertices() const override { return m_soup.positions.size(); }
    size_t n_faces() const override { return m_soup.polygonCount(); }
    size_t n_edges() const override { return 0; }

private:
    void checkVertex(OpenMesh::VertexHandle vh, const char *what) const;
    void tickElement();
    [[noreturn]] void abortFaceIndex(int index) const;
    void ensureVertexNormals();
    void ensureVertexUvs();
    qint64 cornerSetLimit(size_t corners) const { return 2 * static_cast<qint64>(corners) + 2; }

    OpenMeshPolygonSoup &m_soup;
    Limits m_limits;
    int m_indexBase = 0;
    const std::atomic<bool> *m_cancel = nullptr;
    std::function<void(qint64, qint64)> m_tick;
    qint64 m_elements = 0;
    qint64 m_faceCalls = 0;
    qint64 m_degenerateFaces = 0;
    qint64 m_repairedFaces = 0;

    // Pending per-corner data: the face counter when each vertex's normal / UV was last set.
    std::vector<qint64> m_normalStamp;
    std::vector<qint64> m_uvStamp;
    qint64 m_normalSetsSinceFace = 0;
    qint64 m_uvSetsSinceFace = 0;

    // The last face as the reader gave it, for add_face_texcoords(): original corner j is kept
    // corner m_lastKept[j] (-1 when removed as a repeat).
    int m_lastPolygon = -1;
    std::vector<int> m_lastKept;
    std::vector<int> m_scratch;
};

} // namespace marionette
