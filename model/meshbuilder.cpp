#include "meshbuilder.h"

#include "meshproperties.h"

#include <algorithm>
#include <utility>

namespace marionette {

namespace {

/// OpenMesh's PolyMeshT::calc_face_normal(p0, p1, p2) for float points, term for term (so the
/// result is bit-identical to update_face_normals()), but inline: OpenMesh's out-of-line call
/// was an eighth of reading an MS3D file, and inline the loop overlaps the divisions.
inline OpenMesh::Vec3f faceNormal(const OpenMesh::Vec3f &p0, const OpenMesh::Vec3f &p1,
                                  const OpenMesh::Vec3f &p2)
{
    OpenMesh::Vec3f p1p0 = p0;
    p1p0 -= p1;
    OpenMesh::Vec3f p1p2 = p2;
    p1p2 -= p1;
    OpenMesh::Vec3f n = OpenMesh::cross(p1p2, p1p0);
    const float length = OpenMesh::norm(n);
    if (length == 0.0f)
        return OpenMesh::Vec3f(0, 0, 0);
    n *= 1.0f / length;
    return n;
}

} // namespace

// Why not add_face() on the Mesh itself: for every face it resizes every halfedge, edge and face
// property (normals, UVs, status, ...) one element at a time, validates handles and searches
// through OpenMesh's generic circulators; for a 32,000-triangle file that was ~2,000 instructions
// a face, most of the time to open a model. Here the same algorithm runs on four ints per
// halfedge, and OpenMesh gets the finished arrays once (resize + plain setters).

MeshBuilder::MeshBuilder(int vertexCountHint, int triangleCountHint)
{
    const size_t vertices = static_cast<size_t>(std::max(0, vertexCountHint));
    const size_t faces = static_cast<size_t>(std::max(0, triangleCountHint));
    m_points.reserve(vertices);
    m_vertexHalfedge.reserve(vertices);
    m_halfedges.reserve(3 * faces + 6); // closed meshes: 3 halfedges a face
    m_halfedgeNormals.reserve(3 * faces + 6);
    m_halfedgeUvs.reserve(3 * faces + 6);
    m_faceHalfedges.reserve(3 * faces);
    m_faceHasNormals.reserve(faces);
}

int MeshBuilder::addVertex(const OpenMesh::Vec3f &position)
{
    m_points.push_back(position);
    m_vertexHalfedge.push_back(-1);
    return m_sourceVertexCount++;
}

int MeshBuilder::newEdge(int from, int to)
{
    const int h = static_cast<int>(m_halfedges.size());
    m_halfedges.push_back({to, -1, -1, -1});
    m_halfedges.push_back({from, -1, -1, -1});
    return h;
}

// The helpers below take the arrays' data pointers: they run several times for every face.

constexpr int kNextCorner[3] = {1, 2, 0};

inline void MeshBuilder::link(Halfedge *he, int h, int next)
{
    he[h].next = next;
    he[next].prev = h;
}

inline bool MeshBuilder::isBoundaryVertex(const Halfedge *he, const int *vertexHalfedge, int v)
{
    const int h = vertexHalfedge[v];
    return h < 0 || he[h].face < 0;
}

inline int MeshBuilder::findHalfedge(const Halfedge *he, const int *vertexHalfedge, int from,
                                     int to)
{
    // OpenMesh's vertex-outgoing-halfedge circulator: clockwise, h → next(opposite(h)).
    const int start = vertexHalfedge[from];
    int h = start;
    while (h >= 0) {
        if (he[h].to == to)
            return h;
        h = he[h ^ 1].next;
        if (h == start)
            break;
    }
    return -1;
}

inline void MeshBuilder::adjustOutgoingHalfedge(const Halfedge *he, int *vertexHalfedge, int v)
{
    const int start = vertexHalfedge[v];
    int h = start;
    while (h >= 0) {
        if (he[h].face < 0) {
            vertexHalfedge[v] = h;
            return;
        }
        h = he[h ^ 1].next;
        if (h == start)
            return;
    }
}

bool MeshBuilder::addFace(const int corners[3])
{
    // A line-by-line transcription of OpenMesh 9's PolyConnectivity::add_face() for n = 3, so
    // that refusals, edge numbering, halfedge links and vertex halfedges come out the same.
    struct EdgeData
    {
        int halfedge;
        bool isNew;
        bool needsAdjust;
    } edge[3];
    Halfedge *he = m_halfedges.data();
    int *vertexHalfedge = m_vertexHalfedge.data();
    for (int i = 0; i < 3; ++i) {
        const int ii = kNextCorner[i];
        if (!isBoundaryVertex(he, vertexHalfedge, corners[i]))
            return false; // "complex vertex"
        edge[i].halfedge = findHalfedge(he, vertexHalfedge, corners[i], corners[ii]);
        edge[i].isNew = edge[i].halfedge < 0;
        edge[i].needsAdjust = false;
        if (!edge[i].isNew && he[edge[i].halfedge].face >= 0)
            return false; // "complex edge"
    }

    // Next links are only set once the face is accepted. At most 3 × 3 for re-linking plus
    // 3 × 3 for the new face.
    int cacheFrom[18], cacheTo[18]; // left uninitialised: only [0, cached) is read
    int cached = 0;
    auto cache = [&](int h, int next) {
        cacheFrom[cached] = h;
        cacheTo[cached] = next;
        ++cached;
    };
    // Re-link patches if necessary.
    for (int i = 0; i < 3; ++i) {
        const int ii = kNextCorner[i];
        if (edge[i].isNew || edge[ii].isNew)
            continue;
        const int innerPrev = edge[i].halfedge;
        const int innerNext = edge[ii].halfedge;
        if (he[innerPrev].next == innerNext)
            continue;
        // Search a free gap: it will be between boundaryPrev and boundaryNext.
        const int outerPrev = innerNext ^ 1;
        int boundaryPrev = outerPrev;
        do
            boundaryPrev = he[boundaryPrev].next ^ 1;
        while (he[boundaryPrev].face >= 0);
        const int boundaryNext = he[boundaryPrev].next;
        if (boundaryPrev == innerPrev)
            return false; // "patch re-linking failed"
        const int patchStart = he[innerPrev].next;
        const int patchEnd = he[innerNext].prev;
        cache(boundaryPrev, patchStart);
        cache(patchEnd, boundaryNext);
        cache(innerPrev, innerNext);
    }

    // Create the missing edges, then the face.
    for (int i = 0; i < 3; ++i) {
        if (edge[i].isNew)
            edge[i].halfedge = newEdge(corners[i], corners[kNextCorner[i]]);
    }
    he = m_halfedges.data(); // newEdge() may have moved the array
    const int face = static_cast<int>(m_faceHasNormals.size());

    // Set up the halfedges.
    for (int i = 0; i < 3; ++i) {
        const int ii = kNextCorner[i];
        const int vh = corners[ii];
        const int innerPrev = edge[i].halfedge;
        const int innerNext = edge[ii].halfedge;
        const int id = (edge[i].isNew ? 1 : 0) | (edge[ii].isNew ? 2 : 0);
        if (id) {
            const int outerPrev = innerNext ^ 1;
            const int outerNext = innerPrev ^ 1;
            switch (id) {
            case 1: { // prev is new, next is old
                const int boundaryPrev = he[innerNext].prev;
                cache(boundaryPrev, outerNext);
                vertexHalfedge[vh] = outerNext;
                break;
            }
            case 2: { // next is new, prev is old
                const int boundaryNext = he[innerPrev].next;
                cache(outerPrev, boundaryNext);
                vertexHalfedge[vh] = boundaryNext;
                break;
            }
            default: // both are new
                if (vertexHalfedge[vh] < 0) {
                    vertexHalfedge[vh] = outerNext;
                    cache(outerPrev, outerNext);
                } else {
                    const int boundaryNext = vertexHalfedge[vh];
                    const int boundaryPrev = he[boundaryNext].prev;
                    cache(boundaryPrev, outerNext);
                    cache(outerPrev, boundaryNext);
                }
                break;
            }
            cache(innerPrev, innerNext); // the inner link
        } else {
            edge[ii].needsAdjust = vertexHalfedge[vh] == innerNext;
        }
        he[edge[i].halfedge].face = face;
    }
    for (int k = 0; k < cached; ++k)
        link(he, cacheFrom[k], cacheTo[k]);
    for (int i = 0; i < 3; ++i) {
        if (edge[i].needsAdjust)
            adjustOutgoingHalfedge(he, vertexHalfedge, corners[i]);
    }
    for (int i = 0; i < 3; ++i)
        m_faceHalfedges.push_back(edge[i].halfedge);
    return true;
}

void MeshBuilder::addTriangle(int a, int b, int c,
                              const std::array<OpenMesh::Vec3f, 3> *cornerNormals,
                              const std::array<OpenMesh::Vec2f, 3> *cornerUvs)
{
    int corners[3] = {a, b, c};
    for (int v : corners) {
        if (v < 0 || v >= m_sourceVertexCount) {
            ++m_skippedTriangles;
            return;
        }
    }
    const bool repeated = a == b || b == c || a == c;
    if (repeated || !addFace(corners)) {
        // OpenMesh cannot hold this triangle on the shared vertices (it would make an edge or a
        // vertex non-manifold). Private copies of the corners keep it, and keep face k = triangle
        // k.
        for (int &v : corners) {
            const int source = v;
            v = static_cast<int>(m_points.size());
            m_points.push_back(m_points[source]);
            m_vertexHalfedge.push_back(-1);
            m_sourceOfDuplicate.push_back(source);
        }
        addFace(corners); // cannot fail: three fresh vertices
        ++m_duplicatedTriangles;
    }
    // Corner k is where the halfedge into it ends: v2 → v0 for corner 0, and so on. OpenMesh
    // leaves new property values uninitialised: always write a UV.
    // New halfedges' slots: uninitialised (OpenMesh's vectors do nothing in their default
    // constructor); the corners are written now, boundary halfedges zeroed in finish().
    if (m_halfedgeNormals.size() < m_halfedges.size()) {
        m_halfedgeNormals.resize(m_halfedges.size());
        m_halfedgeUvs.resize(m_halfedges.size());
    }
    const int *faceHalfedges = &m_faceHalfedges[m_faceHalfedges.size() - 3];
    for (int k = 0; k < 3; ++k) {
        const int h = faceHalfedges[kNextCorner[kNextCorner[k]]]; // (k + 2) mod 3
        if (cornerNormals)
            m_halfedgeNormals[h] = (*cornerNormals)[k];
        m_halfedgeUvs[h] = cornerUvs ? (*cornerUvs)[k] : OpenMesh::Vec2f(0, 0);
    }
    m_faceHasNormals.push_back(cornerNormals != nullptr ? 1 : 0);
}

Mesh MeshBuilder::finish()
{
    Mesh mesh;
    finish(&mesh);
    return mesh;
}

void MeshBuilder::finish(Mesh *out)
{
    Mesh &mesh = *out;
    mesh = Mesh(); // drops any element and custom property the target had (cheap: it is empty)
    const size_t vertexCount = m_points.size();
    const size_t halfedgeCount = m_halfedges.size();
    const size_t faceCount = m_faceHasNormals.size();

    // Normals as update_face_normals() and update_vertex_normals() compute them (the same
    // OpenMesh formula, the same summation order around each vertex: clockwise from its
    // halfedge), without OpenMesh's circulators, which allocate.
    std::vector<OpenMesh::Vec3f> faceNormals(faceCount);
    for (size_t f = 0; f < faceCount; ++f) {
        const int *h = &m_faceHalfedges[3 * f];
        faceNormals[f] = faceNormal(m_points[m_halfedges[h[2]].to], m_points[m_halfedges[h[0]].to],
                                    m_points[m_halfedges[h[1]].to]);
    }
    std::vector<OpenMesh::Vec3f> vertexNormals(vertexCount);
    for (size_t v = 0; v < vertexCount; ++v) {
        OpenMesh::Vec3f n(0, 0, 0);
        const int start = m_vertexHalfedge[v];
        for (int h = start; h >= 0;) {
            if (m_halfedges[h].face >= 0)
                n += faceNormals[m_halfedges[h].face];
            h = m_halfedges[h ^ 1].next;
            if (h == start)
                break;
        }
        const float length = n.norm();
        if (length != 0.0f)
            n *= 1.0f / length;
        vertexNormals[v] = n;
    }
    for (size_t h = 0; h < halfedgeCount; ++h) {
        if (m_halfedges[h].face < 0) {
            m_halfedgeNormals[h] = OpenMesh::Vec3f(0, 0, 0);
            m_halfedgeUvs[h] = OpenMesh::Vec2f(0, 0);
        }
    }
    for (size_t f = 0; f < faceCount; ++f) {
        if (m_faceHasNormals[f])
            continue;
        for (int k = 0; k < 3; ++k) {
            const int h = m_faceHalfedges[3 * f + k];
            m_halfedgeNormals[h] = vertexNormals[m_halfedges[h].to];
        }
    }

    // Whole arrays go into the properties first, so that resize() finds them at their size
    // and neither allocates nor initialises them again.
    mesh.property(mesh.points_pph()).data_vector().swap(m_points);
    mesh.property(mesh.vertex_normals_pph()).data_vector().swap(vertexNormals);
    mesh.property(mesh.halfedge_normals_pph()).data_vector().swap(m_halfedgeNormals);
    mesh.property(mesh.halfedge_texcoords2D_pph()).data_vector().swap(m_halfedgeUvs);
    mesh.property(mesh.face_normals_pph()).data_vector().swap(faceNormals);
    mesh.resize(vertexCount, halfedgeCount / 2, faceCount);

    using HH = OpenMesh::HalfedgeHandle;
    for (size_t v = 0; v < vertexCount; ++v) {
        if (m_vertexHalfedge[v] >= 0)
            mesh.set_halfedge_handle(OpenMesh::VertexHandle(int(v)), HH(m_vertexHalfedge[v]));
    }
    for (size_t h = 0; h < halfedgeCount; ++h) {
        const Halfedge &e = m_halfedges[h];
        const HH heh(static_cast<int>(h));
        mesh.set_vertex_handle(heh, OpenMesh::VertexHandle(e.to));
        // Every halfedge of a finished face set is linked, so this also sets every prev.
        if (e.next >= 0)
            mesh.set_next_halfedge_handle(heh, HH(e.next));
        if (e.face >= 0)
            mesh.set_face_handle(heh, OpenMesh::FaceHandle(e.face));
    }
    // add_face() gives a face the halfedge of its last corner (v2 → v0).
    for (size_t f = 0; f < faceCount; ++f)
        mesh.set_halfedge_handle(OpenMesh::FaceHandle(int(f)), HH(m_faceHalfedges[3 * f + 2]));

    meshprops::setSourceVertexCount(mesh, m_sourceVertexCount);
    const std::span<int> source = meshprops::sourceVertex(mesh);
    for (int v = 0; v < m_sourceVertexCount; ++v)
        source[v] = v;
    std::copy(m_sourceOfDuplicate.begin(), m_sourceOfDuplicate.end(),
              source.begin() + m_sourceVertexCount);
    clear();
}

void MeshBuilder::clear()
{
    m_sourceVertexCount = 0;
    m_duplicatedTriangles = 0;
    m_skippedTriangles = 0;
    m_points.clear();
    m_vertexHalfedge.clear();
    m_sourceOfDuplicate.clear();
    m_halfedges.clear();
    m_faceHalfedges.clear();
    m_halfedgeNormals.clear();
    m_halfedgeUvs.clear();
    m_faceHasNormals.clear();
}

} // namespace marionette
