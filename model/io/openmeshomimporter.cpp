#include "openmeshomimporter.h"

#include "openmeshimportabort.h"
#include "openmeshsoupimporter.h"

#include "model/meshproperties.h"

#include <QCoreApplication>

#include <cmath>
#include <string>

#include <limits>

namespace marionette {
namespace {} // namespace

OpenMeshOmImporter::OpenMeshOmImporter(OpenMeshOmMesh &mesh, const Limits &limits,
                                       const std::atomic<bool> *cancel)
    : ImporterT<OpenMeshOmMesh>(mesh), m_mesh(mesh), m_limits(limits), m_cancel(cancel)
{}

void OpenMeshOmImporter::tick()
{
    if (++m_elements % 8192 == 0 && m_cancel && m_cancel->load(std::memory_order_relaxed))
        throw OpenMeshImportAbort{QCoreApplication::translate("OpenMeshFormat", "cancelled")};
}

void OpenMeshOmImporter::checkVertex(OpenMesh::VertexHandle vh) const
{
    if (vh.idx() < 0 || vh.idx() >= static_cast<int>(m_mesh.n_vertices()))
        throw OpenMeshImportAbort{
            QCoreApplication::translate("OpenMeshFormat",
                                        "vertex %1 is out of range (the file has %2 vertices)")
                .arg(vh.idx())
                .arg(m_mesh.n_vertices())};
}

void OpenMeshOmImporter::checkHalfedge(OpenMesh::HalfedgeHandle heh) const
{
    if (heh.idx() < 0 || heh.idx() >= static_cast<int>(m_mesh.n_halfedges()))
        throw OpenMeshImportAbort{
            QCoreApplication::translate("OpenMeshFormat",
                                        "halfedge %1 is out of range (the file has %2 halfedges)")
                .arg(heh.idx())
                .arg(m_mesh.n_halfedges())};
}

OpenMesh::VertexHandle OpenMeshOmImporter::add_vertex(const OpenMesh::Vec3f &point)
{
    tick();
    if (static_cast<qint64>(m_mesh.n_vertices()) >= m_limits.maxVertices)
        throw OpenMeshImportAbort{QCoreApplication::translate(
            "OpenMeshFormat", "the file holds more vertices than it declares")};
    return ImporterT::add_vertex(point);
}

OpenMesh::VertexHandle OpenMeshOmImporter::add_vertex(const OpenMesh::Vec3d &point)
{
    return add_vertex(toFloat(point));
}

OpenMesh::VertexHandle OpenMeshOmImporter::add_vertex()
{
    return add_vertex(OpenMesh::Vec3f(0, 0, 0));
}

OpenMesh::HalfedgeHandle OpenMeshOmImporter::add_edge(OpenMesh::VertexHandle v0,
                                                      OpenMesh::VertexHandle v1)
{
    tick();
    if (static_cast<qint64>(m_mesh.n_edges()) >= m_limits.maxEdges)
        throw OpenMeshImportAbort{QCoreApplication::translate(
            "OpenMeshFormat", "the file holds more edges than it declares")};
    // new_edge() only stores the handles; toSoup() checks them once everything is read.
    return ImporterT::add_edge(v0, v1);
}

OpenMesh::FaceHandle OpenMeshOmImporter::add_face(const VHandles &indices)
{
    tick();
    if (static_cast<qint64>(m_listStart.size()) > m_limits.maxFaces)
        throw OpenMeshImportAbort{QCoreApplication::translate(
            "OpenMeshFormat", "the file holds more faces than it declares")};
    for (OpenMesh::VertexHandle vh : indices)
        checkVertex(vh);
    for (OpenMesh::VertexHandle vh : indices)
        m_listVertices.push_back(vh.idx());
    m_listStart.push_back(static_cast<int>(m_listVertices.size()));
    return OpenMesh::FaceHandle(static_cast<int>(m_listStart.size()) - 2);
}

OpenMesh::FaceHandle OpenMeshOmImporter::add_face(OpenMesh::HalfedgeHandle heh)
{
    tick();
    if (static_cast<qint64>(m_mesh.n_faces()) >= m_limits.maxFaces)
        throw OpenMeshImportAbort{QCoreApplication::translate(
            "OpenMeshFormat", "the file holds more faces than it declares")};
    return ImporterT::add_face(heh);
}

void OpenMeshOmImporter::set_point(OpenMesh::VertexHandle vh, const OpenMesh::Vec3f &point)
{
    checkVertex(vh);
    ImporterT::set_point(vh, point);
}

void OpenMeshOmImporter::set_halfedge(OpenMesh::VertexHandle vh, OpenMesh::HalfedgeHandle heh)
{
    checkVertex(vh);
    ImporterT::set_halfedge(vh, heh);
}

void OpenMeshOmImporter::set_normal(OpenMesh::VertexHandle vh, const OpenMesh::Vec3f &normal)
{
    checkVertex(vh);
    m_sawVertexNormals = true;
    m_mesh.set_normal(vh, normal);
}

void OpenMeshOmImporter::set_normal(OpenMesh::VertexHandle vh, const OpenMesh::Vec3d &normal)
{
    set_normal(vh, toFloat(normal));
}

void OpenMeshOmImporter::set_texcoord(OpenMesh::VertexHandle vh, const OpenMesh::Vec2f &texcoord)
{
    checkVertex(vh);
    m_sawVertexUvs = true;
    m_mesh.set_texcoord2D(vh, texcoord);
}

void OpenMeshOmImporter::set_texcoord(OpenMesh::HalfedgeHandle heh, const OpenMesh::Vec2f &texcoord)
{
    checkHalfedge(heh);
    m_sawHalfedgeUvs = true;
    m_mesh.set_texcoord2D(heh, texcoord);
}

void OpenMeshOmImporter::set_next(OpenMesh::HalfedgeHandle heh, OpenMesh::HalfedgeHandle next)
{
    // set_next_halfedge_handle() also writes `next`'s prev handle: both must exist.
    checkHalfedge(heh);
    checkHalfedge(next);
    ImporterT::set_next(heh, next);
}

void OpenMeshOmImporter::set_face(OpenMesh::HalfedgeHandle heh, OpenMesh::FaceHandle fh)
{
    checkHalfedge(heh);
    ImporterT::set_face(heh, fh);
}

bool OpenMeshOmImporter::toSoup(OpenMeshPolygonSoup &soup, qint64 *degenerateFaces,
                                QString *reason) const
{
    const int nV = static_cast<int>(m_mesh.n_vertices());
    const int nH = static_cast<int>(m_mesh.n_halfedges());
    const int nF = static_cast<int>(m_mesh.n_faces());
    auto fail = [reason](const QString &text) {
        *reason = text;
        return false;
    };
    // Topology as restored: every reference in range before anything walks it.
    for (int h = 0; h < nH; ++h) {
        const OpenMesh::HalfedgeHandle heh(h);
        const int to = m_mesh.to_vertex_handle(heh).idx();
        const int next = m_mesh.next_halfedge_handle(heh).idx();
        const int face = m_mesh.face_handle(heh).idx();
        if (to < 0 || to >= nV || next < 0 || next >= nH || face < -1 || face >= nF)
            return fail(QCoreApplication::translate("OpenMeshFormat",
                                                    "inconsistent topology at halfedge %1")
                            .arg(h));
    }
    std::vector<std::vector<int>> polygons;
    std::vector<std::vector<OpenMesh::Vec2f>> polygonUvs;
    polygons.reserve(nF);
    for (int f = 0; f < nF; ++f) {
        const OpenMesh::FaceHandle fh(f);
        const int start = m_mesh.halfedge_handle(fh).idx();
        if (start < 0 || start >= nH)
            return fail(
                QCoreApplication::translate("OpenMeshFormat", "inconsistent topology at face %1")
                    .arg(f));
        std::vector<int> corners;
        std::vector<OpenMesh::Vec2f> uvs;
        int h = start;
        do {
            const OpenMesh::HalfedgeHandle heh(h);
            if (m_mesh.face_handle(heh).idx() != f || static_cast<int>(corners.size()) > nH)
                return fail(QCoreApplication::translate("OpenMeshFormat",
                                                        "inconsistent topology at face %1")
                                .arg(f));
            corners.push_back(m_mesh.to_vertex_handle(heh).idx());
            if (m_sawHalfedgeUvs)
                uvs.push_back(m_mesh.texcoord2D(heh));
            h = m_mesh.next_halfedge_handle(heh).idx();
        } while (h != start);
        polygons.push_back(std::move(corners));
        polygonUvs.push_back(std::move(uvs));
    }
    for (size_t p = 0; p + 1 < m_listStart.size(); ++p)
        polygons.emplace_back(m_listVertices.begin() + m_listStart[p],
                              m_listVertices.begin() + m_listStart[p + 1]);
    polygonUvs.resize(polygons.size());

    // Files Marionette wrote carry its duplicate map (meshprops::sourceVertex, persistent):
    // vertices past the count stand for earlier ones. Used only when fully consistent.
    std::vector<int> sourceOf(nV);
    for (int v = 0; v < nV; ++v)
        sourceOf[v] = v;
    int fileVertices = nV;
    OpenMesh::VPropHandleT<int> sourceProperty;
    OpenMesh::MPropHandleT<int> countProperty;
    if (m_mesh.get_property_handle(sourceProperty, meshprops::kSourceVertex) &&
        m_mesh.get_property_handle(countProperty, meshprops::kSourceVertexCount)) {
        const int count = m_mesh.property(countProperty);
        bool consistent = count > 0 && count < nV;
        for (int v = 0; consistent && v < nV; ++v) {
            const int s = m_mesh.property(sourceProperty, OpenMesh::VertexHandle(v));
            consistent = v < count ? s == v : s >= 0 && s < count;
        }
        if (consistent) {
            fileVertices = count;
            for (int v = count; v < nV; ++v)
                sourceOf[v] = m_mesh.property(sourceProperty, OpenMesh::VertexHandle(v));
        }
    }

    // Face groups of a file Marionette wrote: used only when every face names a group listed.
    std::vector<OpenMeshPolygonSoup::Part> parts;
    std::vector<int> partOfFace;
    {
        OpenMesh::FPropHandleT<int> groupProperty;
        OpenMesh::MPropHandleT<std::string> groupsProperty;
        if (m_listStart.size() == 1 &&
            m_mesh.get_property_handle(groupProperty, meshprops::kFaceGroup) &&
            m_mesh.get_property_handle(groupsProperty, kOmGroupsProperty)) {
            const QStringList lines =
                QString::fromStdString(m_mesh.property(groupsProperty)).split(QLatin1Char('\n'));
            for (const QString &line : lines) {
                if (line.isEmpty())
                    continue;
                const qsizetype tab = line.indexOf(QLatin1Char('\t'));
                parts.push_back({line.left(tab), tab < 0 ? QString() : line.mid(tab + 1)});
            }
            bool consistent = !parts.empty();
            for (int f = 0; consistent && f < nF; ++f) {
                const int g = m_mesh.property(groupProperty, OpenMesh::FaceHandle(f));
                consistent = g >= 0 && size_t(g) < parts.size();
                partOfFace.push_back(g);
            }
            if (!consistent) {
                parts.clear();
                partOfFace.clear();
            }
        }
    }

    // Replay through the common importer so repeated corners and degenerate faces are handled
    // exactly as for the other formats.
    const qint64 big = std::numeric_limits<qint64>::max();
    OpenMeshSoupImporter replay(soup, {big, big, big}, 0, nullptr);
    for (int v = 0; v < fileVertices; ++v)
        replay.add_vertex(m_mesh.point(OpenMesh::VertexHandle(v)));
    for (int v = 0; v < fileVertices; ++v) {
        const OpenMesh::VertexHandle vh(v);
        if (m_sawVertexNormals)
            replay.set_normal(vh, m_mesh.normal(vh));
        if (m_sawVertexUvs && !m_sawHalfedgeUvs)
            replay.set_texcoord(vh, m_mesh.texcoord2D(vh));
    }
    OpenMeshSoupImporter::VHandles handles;
    for (size_t p = 0; p < polygons.size(); ++p) {
        handles.clear();
        for (size_t k = 0; k < polygons[p].size(); ++k) {
            handles.emplace_back(sourceOf[polygons[p][k]]);
            if (k < polygonUvs[p].size())
                replay.set_texcoord(handles.back(), polygonUvs[p][k]);
        }
        const int before = soup.polygonCount();
        replay.add_face(handles);
        if (!parts.empty() && soup.polygonCount() > before)
            soup.polygonPart.push_back(partOfFace[p]);
    }
    if (!parts.empty())
        soup.parts = std::move(parts);
    *degenerateFaces = replay.degenerateFaces();
    return true;
}

} // namespace marionette
