#pragma once

#include "mesh.h"

#include <array>

namespace marionette {

/// Builds a document Mesh from indexed triangles while keeping the caller's numbering: vertex i
/// added is vertex handle i, triangle k added is face k. OpenMesh refuses triangles that would
/// make the mesh non-manifold (complex edges, flipped neighbours, repeated corners); those are
/// kept by giving them private copies of their corners (recorded in meshprops::sourceVertex, so
/// writers map them back to the original vertex) and counted, never dropped.
class MeshBuilder
{
public:
    MeshBuilder(int vertexCountHint = 0, int triangleCountHint = 0);

    /// Adds a vertex and returns its index.
    int addVertex(const OpenMesh::Vec3f &position);
    /// Adds triangle (a, b, c) as the next face. Indices must be < vertexCount() (callers validate;
    /// an out-of-range index is a programming error and the triangle is then skipped and counted
    /// in skippedTriangles()). Corner normals and UVs are optional.
    void addTriangle(int a, int b, int c, const std::array<OpenMesh::Vec3f, 3> *cornerNormals = nullptr,
                     const std::array<OpenMesh::Vec2f, 3> *cornerUvs = nullptr);

    int vertexCount() const { return m_sourceVertexCount; }
    /// Triangles OpenMesh rejected and that were kept with duplicated corners.
    int duplicatedTriangles() const { return m_duplicatedTriangles; }
    int skippedTriangles() const { return m_skippedTriangles; }

    /// Finishes the mesh: face normals, vertex normals (area-weighted), and corner normals for the
    /// triangles that had none. The builder is empty afterwards.
    Mesh finish();

private:
    Mesh m_mesh;
    int m_sourceVertexCount = 0;
    int m_duplicatedTriangles = 0;
    int m_skippedTriangles = 0;
    std::vector<bool> m_faceHasNormals;
};

} // namespace marionette
