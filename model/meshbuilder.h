#pragma once

#include "mesh.h"

#include <array>
#include <vector>

namespace marionette {

/// Builds a document Mesh from indexed triangles while keeping the caller's numbering: vertex i
/// added is vertex handle i, triangle k added is face k. OpenMesh refuses triangles that would
/// make the mesh non-manifold (complex edges, flipped neighbours, repeated corners); those are
/// kept by giving them private copies of their corners (recorded in meshprops::sourceVertex, so
/// writers map them back to the original vertex) and counted, never dropped.
///
/// The result is exactly what OpenMesh's add_face() builds face by face (same edges, halfedge
/// links, refusals and normals; tests/model/tst_meshbuilder checks it element by element), but
/// the connectivity is worked out on plain arrays and handed to OpenMesh once in finish(): the
/// per-face property bookkeeping and checks of add_face() made it most of the cost of opening a
/// file (see BM_Ms3dRead).
class MeshBuilder
{
public:
    MeshBuilder(int vertexCountHint = 0, int triangleCountHint = 0);

    /// Adds a vertex and returns its index.
    int addVertex(const OpenMesh::Vec3f &position);
    /// Adds triangle (a, b, c) as the next face. Indices must be < vertexCount() (callers validate;
    /// an out-of-range index is a programming error and the triangle is then skipped and counted
    /// in skippedTriangles()). Corner normals and UVs are optional.
    void addTriangle(int a, int b, int c,
                     const std::array<OpenMesh::Vec3f, 3> *cornerNormals = nullptr,
                     const std::array<OpenMesh::Vec2f, 3> *cornerUvs = nullptr);

    int vertexCount() const { return m_sourceVertexCount; }
    /// Triangles OpenMesh rejected and that were kept with duplicated corners.
    int duplicatedTriangles() const { return m_duplicatedTriangles; }
    int skippedTriangles() const { return m_skippedTriangles; }

    /// Finishes the mesh: face normals, vertex normals (area-weighted), and corner normals for the
    /// triangles that had none. The builder is empty afterwards.
    Mesh finish();
    /// The same, built straight into `*mesh` (replacing what it held): OpenMesh meshes cannot be
    /// moved, only copied, so this spares a copy of every array.
    void finish(Mesh *mesh);

private:
    // OpenMesh's halfedge record, on plain ints (-1 = invalid). Halfedges 2e and 2e + 1 are the
    // two sides of edge e, as in OpenMesh's ArrayKernel.
    struct Halfedge
    {
        int to = -1;
        int next = -1;
        int prev = -1;
        int face = -1;
    };

    int newEdge(int from, int to);
    static void link(Halfedge *he, int h, int next);
    static bool isBoundaryVertex(const Halfedge *he, const int *vertexHalfedge, int v);
    static int findHalfedge(const Halfedge *he, const int *vertexHalfedge, int from, int to);
    static void adjustOutgoingHalfedge(const Halfedge *he, int *vertexHalfedge, int v);
    /// OpenMesh's PolyConnectivity::add_face() for a triangle, on the arrays: false (and nothing
    /// changed) where it would refuse the face.
    bool addFace(const int corners[3]);
    void clear();

    int m_sourceVertexCount = 0;
    int m_duplicatedTriangles = 0;
    int m_skippedTriangles = 0;
    std::vector<OpenMesh::Vec3f> m_points;
    std::vector<int> m_vertexHalfedge;
    std::vector<int> m_sourceOfDuplicate; ///< for vertices m_sourceVertexCount and up
    std::vector<Halfedge> m_halfedges;
    std::vector<int> m_faceHalfedges; ///< per face: halfedges v0→v1, v1→v2, v2→v0
    // Corner data per halfedge (zero on boundary halfedges), handed to OpenMesh as they are.
    std::vector<OpenMesh::Vec3f> m_halfedgeNormals;
    std::vector<OpenMesh::Vec2f> m_halfedgeUvs;
    std::vector<unsigned char> m_faceHasNormals; // not vector<bool>: read and written per face
};

} // namespace marionette
