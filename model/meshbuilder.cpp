#include "meshbuilder.h"

#include "meshproperties.h"

#include <OpenMesh/Core/System/omstream.hh>

namespace marionette {

MeshBuilder::MeshBuilder(int vertexCountHint, int triangleCountHint)
{
    if (vertexCountHint > 0 || triangleCountHint > 0)
        m_mesh.reserve(vertexCountHint, 3 * triangleCountHint / 2 + 3, triangleCountHint);
    m_faceHasNormals.reserve(triangleCountHint);
}

int MeshBuilder::addVertex(const OpenMesh::Vec3f &position)
{
    m_mesh.add_vertex(position);
    return m_sourceVertexCount++;
}

void MeshBuilder::addTriangle(int a, int b, int c,
                              const std::array<OpenMesh::Vec3f, 3> *cornerNormals,
                              const std::array<OpenMesh::Vec2f, 3> *cornerUvs)
{
    const int corners[3] = {a, b, c};
    for (int v : corners) {
        if (v < 0 || v >= m_sourceVertexCount) {
            ++m_skippedTriangles;
            return;
        }
    }
    const bool repeated = a == b || b == c || a == c;
    OpenMesh::FaceHandle face;
    OpenMesh::VertexHandle handles[3] = {OpenMesh::VertexHandle(a), OpenMesh::VertexHandle(b),
                                         OpenMesh::VertexHandle(c)};
    if (!repeated) {
        // A refused face is expected here and handled below; OpenMesh would print a line per
        // face to stderr. The count goes into the reader's warnings instead.
        const bool wasEnabled = omerr().is_enabled();
        omerr().disable();
        face = m_mesh.add_face(handles[0], handles[1], handles[2]);
        if (wasEnabled)
            omerr().enable();
    }
    if (!face.is_valid()) {
        // OpenMesh cannot hold this triangle on the shared vertices (it would make an edge or a
        // vertex non-manifold). Private copies of the corners keep it, and keep face k = triangle k.
        for (auto &h : handles) {
            const OpenMesh::Vec3f p = m_mesh.point(h); // copy: add_vertex may reallocate
            h = m_mesh.add_vertex(p);
        }
        face = m_mesh.add_face(handles[0], handles[1], handles[2]);
        ++m_duplicatedTriangles;
        auto source = meshprops::sourceVertex(m_mesh);
        for (int k = 0; k < 3; ++k)
            source[handles[k].idx()] = corners[k];
    }
    // Corner data: the halfedge that points to a corner vertex inside this face.
    for (auto heh : m_mesh.fh_range(face)) {
        const int vertex = m_mesh.to_vertex_handle(heh).idx();
        for (int k = 0; k < 3; ++k) {
            if (handles[k].idx() != vertex)
                continue;
            if (cornerNormals)
                m_mesh.set_normal(heh, (*cornerNormals)[k]);
            // OpenMesh leaves new property values uninitialised: always write a UV.
            m_mesh.set_texcoord2D(heh, cornerUvs ? (*cornerUvs)[k] : OpenMesh::Vec2f(0.0f, 0.0f));
        }
    }
    m_faceHasNormals.push_back(cornerNormals != nullptr);
}

Mesh MeshBuilder::finish()
{
    meshprops::setSourceVertexCount(m_mesh, m_sourceVertexCount);
    auto source = meshprops::sourceVertex(m_mesh);
    for (int v = 0; v < m_sourceVertexCount; ++v)
        source[v] = v;
    m_mesh.update_face_normals();
    m_mesh.update_vertex_normals();
    for (auto face : m_mesh.faces()) {
        if (m_faceHasNormals[face.idx()])
            continue;
        for (auto heh : m_mesh.fh_range(face))
            m_mesh.set_normal(heh, m_mesh.normal(m_mesh.to_vertex_handle(heh)));
    }
    Mesh result = std::move(m_mesh);
    m_mesh = Mesh();
    m_sourceVertexCount = 0;
    m_duplicatedTriangles = 0;
    m_skippedTriangles = 0;
    m_faceHasNormals.clear();
    return result;
}

} // namespace marionette
