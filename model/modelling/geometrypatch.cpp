#include "geometrypatch.h"

namespace marionette {

namespace {

template <typename Change, typename Target>
void write(const Change &change, bool after, Target &&target)
{
    const auto &values = after ? change.after : change.before;
    for (size_t i = 0; i < change.indices.size(); ++i)
        target(change.indices[i], values[i]);
}

} // namespace

bool GeometryPatch::isEmpty() const
{
    return points.indices.empty() && vertexNormals.indices.empty() && faceNormals.indices.empty() &&
           halfedgeNormals.indices.empty();
}

bool GeometryPatch::fits(const Mesh &mesh) const
{
    return static_cast<int>(mesh.n_vertices()) == vertexCount &&
           static_cast<int>(mesh.n_faces()) == faceCount &&
           static_cast<int>(mesh.n_halfedges()) == halfedgeCount;
}

void GeometryPatch::applyTo(MeshGeometry &geometry, bool after) const
{
    write(points, after, [&](int i, const OpenMesh::Vec3f &p) { geometry.points[i] = p; });
    write(vertexNormals, after,
          [&](int i, const OpenMesh::Vec3f &n) { geometry.vertexNormals[i] = n; });
    write(faceNormals, after,
          [&](int i, const OpenMesh::Vec3f &n) { geometry.faceNormals[i] = n; });
    write(halfedgeNormals, after,
          [&](int i, const OpenMesh::Vec3f &n) { geometry.halfedgeNormals[i] = n; });
}

void GeometryPatch::applyTo(Mesh &mesh, bool after) const
{
    write(points, after,
          [&](int i, const OpenMesh::Vec3f &p) { mesh.set_point(OpenMesh::VertexHandle(i), p); });
    write(vertexNormals, after,
          [&](int i, const OpenMesh::Vec3f &n) { mesh.set_normal(OpenMesh::VertexHandle(i), n); });
    write(faceNormals, after,
          [&](int i, const OpenMesh::Vec3f &n) { mesh.set_normal(OpenMesh::FaceHandle(i), n); });
    write(halfedgeNormals, after, [&](int i, const OpenMesh::Vec3f &n) {
        mesh.set_normal(OpenMesh::HalfedgeHandle(i), n);
    });
}

std::size_t GeometryPatch::memoryUsage() const
{
    std::size_t bytes = sizeof(GeometryPatch);
    for (const Vec3Change *c : {&points, &vertexNormals, &faceNormals, &halfedgeNormals})
        bytes += c->indices.capacity() * sizeof(int) +
                 (c->before.capacity() + c->after.capacity()) * sizeof(OpenMesh::Vec3f);
    return bytes;
}

} // namespace marionette
