#include "meshgeometry.h"

namespace marionette {

MeshGeometry MeshGeometry::capture(const Mesh &mesh)
{
    MeshGeometry g;
    g.points.assign(mesh.points(), mesh.points() + mesh.n_vertices());
    g.vertexNormals.assign(mesh.vertex_normals(), mesh.vertex_normals() + mesh.n_vertices());
    g.faceNormals.reserve(mesh.n_faces());
    for (auto f : mesh.faces())
        g.faceNormals.push_back(mesh.normal(f));
    g.halfedgeNormals.reserve(mesh.n_halfedges());
    for (auto h : mesh.halfedges())
        g.halfedgeNormals.push_back(mesh.normal(h));
    return g;
}

bool MeshGeometry::applyTo(Mesh &mesh) const
{
    if (points.size() != mesh.n_vertices() || vertexNormals.size() != mesh.n_vertices() ||
        faceNormals.size() != mesh.n_faces() || halfedgeNormals.size() != mesh.n_halfedges())
        return false;
    for (auto v : mesh.vertices()) {
        mesh.set_point(v, points[v.idx()]);
        mesh.set_normal(v, vertexNormals[v.idx()]);
    }
    for (auto f : mesh.faces())
        mesh.set_normal(f, faceNormals[f.idx()]);
    for (auto h : mesh.halfedges())
        mesh.set_normal(h, halfedgeNormals[h.idx()]);
    return true;
}

} // namespace marionette
