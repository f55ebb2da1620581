#include "meshsource.h"

#include "model/documentcontent.h"

namespace marionette {

void MeshSource::rebuild(const DocumentContent &content)
{
    m_skinned = m_deformed.rebuild(content) && !m_deformed.isEmpty();
    if (m_skinned) {
        m_positions.clear();
        m_normals.clear();
        m_cornerNormals.clear();
        m_triangles.clear();
        return;
    }
    readRestMesh(content);
}

void MeshSource::update(const Rig &rig)
{
    if (m_skinned)
        m_deformed.update(rig);
}

MeshArrays MeshSource::arrays() const
{
    if (m_skinned)
        return {m_deformed.vertexPositions(), m_deformed.vertexNormals(),
                m_deformed.cornerNormals(), m_deformed.triangles()};
    return {m_positions, m_normals, m_cornerNormals, m_triangles};
}

void MeshSource::readRestMesh(const DocumentContent &content)
{
    const Mesh &mesh = content.mesh;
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

} // namespace marionette
