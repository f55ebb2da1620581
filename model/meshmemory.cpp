#include "meshmemory.h"

namespace marionette {

std::size_t meshMemoryUsage(const Mesh &mesh)
{
    // The kernel's connectivity items (vertex: outgoing halfedge; halfedge: next, vertex,
    // face; face: one halfedge). Everything else, points, normals, texture coordinates, status
    // and the named document properties, lives in OpenMesh property vectors counted below.
    std::size_t bytes = sizeof(Mesh);
    bytes += mesh.n_vertices() * sizeof(int) + mesh.n_halfedges() * 3 * sizeof(int) +
             mesh.n_faces() * sizeof(int);
    for (auto it = mesh.vprops_begin(); it != mesh.vprops_end(); ++it) {
        if (*it)
            bytes += (*it)->size_of();
    }
    for (auto it = mesh.fprops_begin(); it != mesh.fprops_end(); ++it) {
        if (*it)
            bytes += (*it)->size_of();
    }
    for (auto it = mesh.hprops_begin(); it != mesh.hprops_end(); ++it) {
        if (*it)
            bytes += (*it)->size_of();
    }
    for (auto it = mesh.eprops_begin(); it != mesh.eprops_end(); ++it) {
        if (*it)
            bytes += (*it)->size_of();
    }
    return bytes;
}

} // namespace marionette
