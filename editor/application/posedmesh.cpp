#include "editor/application/posedmesh.h"

#include "model/document.h"

namespace marionette {

PosedMesh::PosedMesh(QObject *parent) : QObject(parent) {}

void PosedMesh::setDocument(Document *document)
{
    disconnect(m_connection);
    m_document = document;
    if (document)
        m_connection = connect(document, &Document::changed, this, &PosedMesh::documentChanged);
    rebuild();
    ChangeEvent everything;
    everything.parts = ChangeEvent::Everything;
    Q_EMIT changed(everything);
}

MeshArrays PosedMesh::arrays() const
{
    if (m_skinned)
        return {m_deformed.vertexPositions(), m_deformed.vertexNormals(),
                m_deformed.cornerNormals(), m_deformed.triangles()};
    return {m_positions, m_normals, m_cornerNormals, m_triangles};
}

void PosedMesh::documentChanged(const ChangeEvent &event)
{
    ChangeEvent out = event;
    // Rest transforms are the bind pose of the skin: a moved pivot re-binds (the mesh does not
    // follow the pivot); only pose changes re-skin with the bind data kept.
    const bool rebind = event.isEverything() || event.touchesAny(ChangeEvent::kRebindParts);
    // Positions and normals of the rest mesh alone (a vertex drag, a transform, its undo): the
    // bind data of those vertices is re-read and the mesh re-skinned, nothing is rebuilt.
    const bool geometryOnly =
        !event.isEverything() &&
        (unsigned(event.parts) & ChangeEvent::kRebindParts) == ChangeEvent::MeshGeometry;
    if (geometryOnly && updateGeometry(event.vertices)) {
        out.parts |= ChangeEvent::MeshGeometry;
        m_bvhStale = true;
    } else if (rebind) {
        rebuild();
        out.parts |= ChangeEvent::MeshTopology | ChangeEvent::MeshGeometry;
    } else {
        bool moved = false;
        if (event.touches(ChangeEvent::Weights) && m_skinned && m_document)
            m_deformed.updateWeights(m_document->content(), event.vertices);
        // Posed vertices move with their weights; in the rest pose nothing moves (and a brush
        // stroke on a mesh in its rest pose costs no re-skinning).
        const bool reskin =
            event.touches(ChangeEvent::Pose) || (event.touches(ChangeEvent::Weights) && isPosed());
        if (reskin && m_skinned && m_document) {
            m_deformed.update(m_document->rig());
            moved = true;
        }
        if (moved) {
            out.parts |= ChangeEvent::MeshGeometry;
            m_bvhStale = true;
        }
    }
    Q_EMIT changed(out);
}

bool PosedMesh::updateGeometry(std::span<const int> vertices)
{
    if (!m_document)
        return false;
    if (m_skinned)
        return m_deformed.updateBindGeometry(m_document->content(), vertices);
    const Mesh &mesh = m_document->mesh();
    if (m_positions.size() != 3 * mesh.n_vertices() || m_triangles.size() != 3 * mesh.n_faces())
        return false;
    readRestMesh();
    return true;
}

void PosedMesh::rebuild()
{
    const DocumentContent empty;
    const DocumentContent &content = m_document ? m_document->content() : empty;
    m_skinned = m_deformed.rebuild(content) && !m_deformed.isEmpty();
    if (m_skinned) {
        m_positions.clear();
        m_normals.clear();
        m_cornerNormals.clear();
        m_triangles.clear();
    } else {
        readRestMesh();
    }
    m_bvhBuilt = false;
    m_bvhStale = false;
}

void PosedMesh::readRestMesh()
{
    const DocumentContent empty;
    const Mesh &mesh = m_document ? m_document->mesh() : empty.mesh;
    m_positions.resize(mesh.n_vertices() * 3);
    m_normals.resize(mesh.n_vertices() * 3);
    for (const auto vh : mesh.vertices()) {
        const auto &p = mesh.point(vh);
        const auto &n = mesh.normal(vh);
        for (int k = 0; k < 3; ++k) {
            m_positions[3 * vh.idx() + k] = p[k];
            m_normals[3 * vh.idx() + k] = n[k];
        }
    }
    m_triangles.clear();
    m_cornerNormals.clear();
    m_triangles.reserve(mesh.n_faces() * 3);
    m_cornerNormals.reserve(mesh.n_faces() * 9);
    for (const auto fh : mesh.faces()) {
        if (mesh.status(fh).deleted())
            continue;
        for (const auto heh : mesh.fh_range(fh)) {
            m_triangles.push_back(std::uint32_t(mesh.to_vertex_handle(heh).idx()));
            const auto &n = mesh.normal(heh);
            m_cornerNormals.insert(m_cornerNormals.end(), {n[0], n[1], n[2]});
        }
    }
}

bool PosedMesh::isPosed() const
{
    if (!m_document)
        return false;
    for (const RigJoint &joint : m_document->rig().joints()) {
        if (!joint.pose.isZero())
            return true;
    }
    return false;
}

TriangleHit PosedMesh::raycast(const Ray &ray) const
{
    const MeshArrays a = arrays();
    if (a.triangles.empty())
        return {};
    if (!m_bvhBuilt) {
        m_bvh.build(a.vertexPositions, a.triangles);
        m_bvhBuilt = true;
        m_bvhStale = false;
    } else if (m_bvhStale) {
        m_bvh.refit(a.vertexPositions);
        m_bvhStale = false;
    }
    return m_bvh.raycast(ray, a.vertexPositions);
}

Eigen::Vector3f PosedMesh::triangleNormal(int t) const
{
    const MeshArrays a = arrays();
    if (t < 0 || static_cast<size_t>(3 * t + 2) >= a.triangles.size())
        return Eigen::Vector3f::Zero();
    auto p = [&](int corner) {
        const size_t v = a.triangles[3 * t + corner];
        return Eigen::Vector3f(a.vertexPositions[3 * v], a.vertexPositions[3 * v + 1],
                               a.vertexPositions[3 * v + 2]);
    };
    const Eigen::Vector3f n = (p(1) - p(0)).cross(p(2) - p(0));
    const float length = n.norm();
    return length > 0.0f ? Eigen::Vector3f(n / length) : Eigen::Vector3f::Zero();
}

} // namespace marionette
