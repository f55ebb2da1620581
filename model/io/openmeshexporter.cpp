#include "openmeshexporter.h"

#include "model/meshproperties.h"

namespace marionette {

OpenMeshExporter::OpenMeshExporter(const Mesh &mesh, std::span<const float> positions,
                                   std::span<const float> normals)
{
    const int vertexCount = static_cast<int>(mesh.n_vertices());
    const auto source = meshprops::sourceVertex(mesh);
    const bool mapped = source.size() == mesh.n_vertices();
    const int sources =
        mapped ? std::min(meshprops::sourceVertexCount(mesh), vertexCount) : vertexCount;
    auto sourceOf = [&](int v) {
        const int s = mapped ? source[v] : v;
        return s >= 0 && s < sources ? s : v; // a broken map still writes a valid index
    };
    const bool posedPositions = positions.size() == 3 * static_cast<size_t>(vertexCount);
    const bool posedNormals = normals.size() == 3 * static_cast<size_t>(vertexCount);

    // Vertices past `sources` would only be written if the map is broken (then they are real).
    int written = sources;
    for (int v = sources; v < vertexCount; ++v) {
        if (sourceOf(v) == v)
            written = v + 1;
    }
    m_points.resize(written);
    m_normals.resize(written);
    for (int v = 0; v < written; ++v) {
        const OpenMesh::VertexHandle vh(v);
        m_points[v] = posedPositions ? OpenMesh::Vec3f(positions[3 * v], positions[3 * v + 1],
                                                       positions[3 * v + 2])
                                     : mesh.point(vh);
        OpenMesh::Vec3f n =
            posedNormals ? OpenMesh::Vec3f(normals[3 * v], normals[3 * v + 1], normals[3 * v + 2])
                         : mesh.normal(vh);
        const float length = n.norm();
        m_normals[v] = length > 0 ? n / length : n;
    }

    m_triangles.reserve(3 * mesh.n_faces());
    m_cornerUvs.reserve(3 * mesh.n_faces());
    for (auto face : mesh.faces()) {
        for (auto heh : mesh.fh_range(face)) {
            m_triangles.push_back(sourceOf(mesh.to_vertex_handle(heh).idx()));
            const OpenMesh::Vec2f uv = mesh.texcoord2D(heh);
            m_hasUvs = m_hasUvs || uv[0] != 0.0f || uv[1] != 0.0f;
            m_cornerUvs.push_back(uv);
        }
    }
    m_faceNormals.resize(mesh.n_faces());
    for (size_t f = 0; f < mesh.n_faces(); ++f) {
        const OpenMesh::Vec3f &a = m_points[m_triangles[3 * f]];
        const OpenMesh::Vec3f &b = m_points[m_triangles[3 * f + 1]];
        const OpenMesh::Vec3f &c = m_points[m_triangles[3 * f + 2]];
        OpenMesh::Vec3f n = (b - a) % (c - a);
        const float length = n.norm();
        m_faceNormals[f] = length > 0 ? n / length : OpenMesh::Vec3f(0, 0, 0);
    }
    m_vertexUvs.assign(written, OpenMesh::Vec2f(0, 0));
    std::vector<std::uint8_t> seen(written, 0);
    for (size_t k = 0; k < m_triangles.size(); ++k) {
        const int v = m_triangles[k];
        if (!seen[v]) {
            seen[v] = 1;
            m_vertexUvs[v] = m_cornerUvs[k];
        } else if (seen[v] == 1 && m_vertexUvs[v] != m_cornerUvs[k]) {
            seen[v] = 2;
            ++m_uvSeamVertices;
        }
    }
}

OpenMesh::Vec3f OpenMeshExporter::point(OpenMesh::VertexHandle vh) const
{
    return m_points[vh.idx()];
}

OpenMesh::Vec3d OpenMeshExporter::pointd(OpenMesh::VertexHandle vh) const
{
    const OpenMesh::Vec3f &p = m_points[vh.idx()];
    return {p[0], p[1], p[2]};
}

OpenMesh::Vec3f OpenMeshExporter::normal(OpenMesh::VertexHandle vh) const
{
    return m_normals[vh.idx()];
}

OpenMesh::Vec3d OpenMeshExporter::normald(OpenMesh::VertexHandle vh) const
{
    const OpenMesh::Vec3f &n = m_normals[vh.idx()];
    return {n[0], n[1], n[2]};
}

OpenMesh::Vec2f OpenMeshExporter::texcoord(OpenMesh::VertexHandle vh) const
{
    return m_vertexUvs[vh.idx()];
}

OpenMesh::Vec2f OpenMeshExporter::texcoord(OpenMesh::HalfedgeHandle heh) const
{
    if (heh.idx() < 0 || static_cast<size_t>(heh.idx()) >= m_cornerUvs.size())
        return {0, 0};
    return m_cornerUvs[heh.idx()];
}

unsigned int OpenMeshExporter::get_vhandles(OpenMesh::FaceHandle fh,
                                            std::vector<OpenMesh::VertexHandle> &vhandles) const
{
    vhandles.clear();
    for (int k = 0; k < 3; ++k)
        vhandles.emplace_back(m_triangles[3 * fh.idx() + k]);
    return 3;
}

OpenMesh::HalfedgeHandle OpenMeshExporter::getHeh(OpenMesh::FaceHandle fh,
                                                  OpenMesh::VertexHandle vh) const
{
    for (int k = 0; k < 3; ++k) {
        if (m_triangles[3 * fh.idx() + k] == vh.idx())
            return OpenMesh::HalfedgeHandle(3 * fh.idx() + k);
    }
    return OpenMesh::HalfedgeHandle();
}

unsigned int OpenMeshExporter::get_face_texcoords(std::vector<OpenMesh::Vec2f> &texcoords) const
{
    texcoords = m_cornerUvs;
    return static_cast<unsigned int>(texcoords.size());
}

OpenMesh::Vec3f OpenMeshExporter::normal(OpenMesh::FaceHandle fh) const
{
    return m_faceNormals[fh.idx()];
}

OpenMesh::Vec3d OpenMeshExporter::normald(OpenMesh::FaceHandle fh) const
{
    const OpenMesh::Vec3f &n = m_faceNormals[fh.idx()];
    return {n[0], n[1], n[2]};
}

} // namespace marionette
