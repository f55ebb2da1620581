#include "openmeshsoupimporter.h"

#include "openmeshimportabort.h"

#include <QCoreApplication>

#include <cmath>
#include <limits>

#include <algorithm>

namespace marionette {
namespace {

constexpr qint64 kTickInterval = 8192;

} // namespace

OpenMeshSoupImporter::OpenMeshSoupImporter(OpenMeshPolygonSoup &soup, const Limits &limits,
                                           int indexBase, const std::atomic<bool> *cancel,
                                           std::function<void(qint64, qint64)> tick)
    : m_soup(soup), m_limits(limits), m_indexBase(indexBase), m_cancel(cancel),
      m_tick(std::move(tick))
{}

void OpenMeshSoupImporter::tickElement()
{
    if (++m_elements % kTickInterval != 0)
        return;
    if (m_cancel && m_cancel->load(std::memory_order_relaxed))
        throw OpenMeshImportAbort{QCoreApplication::translate("OpenMeshFormat", "cancelled")};
    if (m_tick)
        m_tick(static_cast<qint64>(m_soup.positions.size()), m_faceCalls);
}

void OpenMeshSoupImporter::ensureVertexNormals()
{
    if (m_soup.vertexNormals.size() == m_soup.positions.size())
        return;
    m_soup.vertexNormals.resize(m_soup.positions.size(), OpenMesh::Vec3f(0, 0, 0));
    m_soup.hasVertexNormal.resize(m_soup.positions.size(), 0);
    m_normalStamp.resize(m_soup.positions.size(), -1);
}

void OpenMeshSoupImporter::ensureVertexUvs()
{
    if (m_soup.vertexUvs.size() == m_soup.positions.size())
        return;
    m_soup.vertexUvs.resize(m_soup.positions.size(), OpenMesh::Vec2f(0, 0));
    m_soup.hasVertexUv.resize(m_soup.positions.size(), 0);
    m_uvStamp.resize(m_soup.positions.size(), -1);
}

OpenMesh::VertexHandle OpenMeshSoupImporter::add_vertex(const OpenMesh::Vec3f &point)
{
    if (static_cast<qint64>(m_soup.positions.size()) >= m_limits.maxVertices)
        throw OpenMeshImportAbort{QCoreApplication::translate(
            "OpenMeshFormat", "the file holds more vertices than it declares or than "
                              "its size allows")};
    tickElement();
    m_soup.positions.push_back(point);
    // Vertex-data arrays, once they exist, stay one entry per vertex.
    if (!m_soup.vertexNormals.empty())
        ensureVertexNormals();
    if (!m_soup.vertexUvs.empty())
        ensureVertexUvs();
    return OpenMesh::VertexHandle(static_cast<int>(m_soup.positions.size() - 1));
}

OpenMesh::VertexHandle OpenMeshSoupImporter::add_vertex(const OpenMesh::Vec3d &point)
{
    return add_vertex(toFloat(point));
}

OpenMesh::VertexHandle OpenMeshSoupImporter::add_vertex()
{
    return add_vertex(OpenMesh::Vec3f(0, 0, 0));
}

OpenMesh::HalfedgeHandle OpenMeshSoupImporter::add_edge(OpenMesh::VertexHandle,
                                                        OpenMesh::VertexHandle)
{
    // Only the OM reader builds halfedges directly, and it uses OpenMeshOmImporter.
    throw OpenMeshImportAbort{
        QCoreApplication::translate("OpenMeshFormat", "unexpected halfedge data")};
}

OpenMesh::FaceHandle OpenMeshSoupImporter::add_face(OpenMesh::HalfedgeHandle)
{
    throw OpenMeshImportAbort{
        QCoreApplication::translate("OpenMeshFormat", "unexpected halfedge data")};
}

void OpenMeshSoupImporter::abortFaceIndex(int index) const
{
    // Called while face number m_faceCalls (0-based) is being read.
    throw OpenMeshImportAbort{
        QCoreApplication::translate("OpenMeshFormat",
                                    "face %1 refers to vertex %2, but the file has %3 vertices")
            .arg(m_faceCalls + m_indexBase)
            .arg(static_cast<qint64>(index) + m_indexBase)
            .arg(m_soup.positions.size())};
}

void OpenMeshSoupImporter::checkVertex(OpenMesh::VertexHandle vh, const char *) const
{
    if (vh.idx() < 0 || vh.idx() >= static_cast<int>(m_soup.positions.size()))
        abortFaceIndex(vh.idx());
}

OpenMesh::FaceHandle OpenMeshSoupImporter::add_face(const VHandles &indices)
{
    tickElement();
    for (OpenMesh::VertexHandle vh : indices)
        checkVertex(vh, "face");
    const qint64 face = m_faceCalls++;
    const qint64 normalSets = std::exchange(m_normalSetsSinceFace, 0);
    const qint64 uvSets = std::exchange(m_uvSetsSinceFace, 0);
    m_lastPolygon = -1;

    // Keep the first occurrence of every vertex (what OpenMesh's OBJ reader does before it calls
    // us); a face needs three distinct vertices to have a surface.
    m_lastKept.assign(indices.size(), -1);
    m_scratch.clear();
    for (size_t j = 0; j < indices.size(); ++j) {
        const int v = indices[j].idx();
        if (std::find(m_scratch.begin(), m_scratch.end(), v) != m_scratch.end())
            continue;
        m_lastKept[j] = static_cast<int>(m_scratch.size());
        m_scratch.push_back(v);
    }
    if (m_scratch.size() < 3) {
        ++m_degenerateFaces;
        return OpenMesh::FaceHandle();
    }
    if (m_scratch.size() != indices.size())
        ++m_repairedFaces;
    if (static_cast<qint64>(m_soup.polygonCount()) >= m_limits.maxFaces ||
        static_cast<qint64>(m_soup.cornerVertex.size() + m_scratch.size()) > m_limits.maxCorners)
        throw OpenMeshImportAbort{QCoreApplication::translate(
            "OpenMeshFormat", "the file holds more faces than it declares or than its "
                              "size allows")};

    const size_t first = m_soup.cornerVertex.size();
    m_soup.cornerVertex.insert(m_soup.cornerVertex.end(), m_scratch.begin(), m_scratch.end());
    m_soup.polygonStart.push_back(static_cast<int>(m_soup.cornerVertex.size()));
    const size_t corners = m_soup.cornerVertex.size();

    // Corner data set for this face (OBJ) is copied now: the vertex arrays get overwritten by
    // the next face that uses the vertex.
    const bool cornerNormals = normalSets > 0 && normalSets <= cornerSetLimit(indices.size());
    const bool cornerUvs = uvSets > 0 && uvSets <= cornerSetLimit(indices.size());
    if (cornerNormals || !m_soup.cornerNormals.empty()) {
        m_soup.cornerNormals.resize(corners, OpenMesh::Vec3f(0, 0, 0));
        m_soup.hasCornerNormal.resize(corners, 0);
    }
    if (cornerUvs || !m_soup.cornerUvs.empty()) {
        m_soup.cornerUvs.resize(corners, OpenMesh::Vec2f(0, 0));
        m_soup.hasCornerUv.resize(corners, 0);
    }
    for (size_t k = first; k < corners; ++k) {
        const int v = m_soup.cornerVertex[k];
        if (cornerNormals && m_normalStamp[v] == face) {
            m_soup.cornerNormals[k] = m_soup.vertexNormals[v];
            m_soup.hasCornerNormal[k] = 1;
        }
        if (cornerUvs && m_uvStamp[v] == face) {
            m_soup.cornerUvs[k] = m_soup.vertexUvs[v];
            m_soup.hasCornerUv[k] = 1;
        }
    }
    if (!m_soup.polygonNormals.empty()) {
        m_soup.polygonNormals.emplace_back(0, 0, 0);
        m_soup.hasPolygonNormal.push_back(0);
    }
    m_lastPolygon = m_soup.polygonCount() - 1;
    return OpenMesh::FaceHandle(m_lastPolygon);
}

void OpenMeshSoupImporter::add_face_texcoords(OpenMesh::FaceHandle fh, OpenMesh::VertexHandle,
                                              const std::vector<OpenMesh::Vec2f> &texcoords)
{
    // Readers pass the texture coordinates of the face they just added, in the order they gave
    // its corners (PLY "texcoord" lists); anything else cannot be matched and is ignored.
    if (!fh.is_valid() || fh.idx() != m_lastPolygon || texcoords.size() != m_lastKept.size())
        return;
    const size_t first = m_soup.polygonStart[m_lastPolygon];
    m_soup.cornerUvs.resize(m_soup.cornerVertex.size(), OpenMesh::Vec2f(0, 0));
    m_soup.hasCornerUv.resize(m_soup.cornerVertex.size(), 0);
    for (size_t j = 0; j < texcoords.size(); ++j) {
        if (m_lastKept[j] < 0)
            continue;
        m_soup.cornerUvs[first + m_lastKept[j]] = texcoords[j];
        m_soup.hasCornerUv[first + m_lastKept[j]] = 1;
    }
}

void OpenMeshSoupImporter::set_point(OpenMesh::VertexHandle vh, const OpenMesh::Vec3f &point)
{
    checkVertex(vh, "point");
    m_soup.positions[vh.idx()] = point;
}

void OpenMeshSoupImporter::set_normal(OpenMesh::VertexHandle vh, const OpenMesh::Vec3f &normal)
{
    checkVertex(vh, "normal");
    ensureVertexNormals();
    m_soup.vertexNormals[vh.idx()] = normal;
    m_soup.hasVertexNormal[vh.idx()] = 1;
    m_normalStamp[vh.idx()] = m_faceCalls;
    ++m_normalSetsSinceFace;
}

void OpenMeshSoupImporter::set_normal(OpenMesh::VertexHandle vh, const OpenMesh::Vec3d &normal)
{
    set_normal(vh, toFloat(normal));
}

void OpenMeshSoupImporter::set_texcoord(OpenMesh::VertexHandle vh, const OpenMesh::Vec2f &uv)
{
    checkVertex(vh, "texcoord");
    ensureVertexUvs();
    m_soup.vertexUvs[vh.idx()] = uv;
    m_soup.hasVertexUv[vh.idx()] = 1;
    m_uvStamp[vh.idx()] = m_faceCalls;
    ++m_uvSetsSinceFace;
}

void OpenMeshSoupImporter::set_normal(OpenMesh::FaceHandle fh, const OpenMesh::Vec3f &normal)
{
    if (!fh.is_valid() || fh.idx() >= m_soup.polygonCount())
        return; // the reader's face was dropped (degenerate): nothing to attach the normal to
    m_soup.polygonNormals.resize(m_soup.polygonCount(), OpenMesh::Vec3f(0, 0, 0));
    m_soup.hasPolygonNormal.resize(m_soup.polygonCount(), 0);
    m_soup.polygonNormals[fh.idx()] = normal;
    m_soup.hasPolygonNormal[fh.idx()] = 1;
}

void OpenMeshSoupImporter::set_normal(OpenMesh::FaceHandle fh, const OpenMesh::Vec3d &normal)
{
    set_normal(fh, toFloat(normal));
}

void OpenMeshSoupImporter::add_texture_information(int, std::string name)
{
    const QString texture = QString::fromStdString(name);
    if (!texture.isEmpty() && !m_soup.textures.contains(texture))
        m_soup.textures << texture;
}

} // namespace marionette
