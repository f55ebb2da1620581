// MeshBuilder works out OpenMesh's connectivity on plain arrays instead of calling add_face()
// face by face. This checks that the result is the very mesh OpenMesh's own add_face() builds
// (the reference below is the plain add_face() loop MeshBuilder used to be): same vertices,
// edges, halfedge links, face and vertex halfedges, the same triangles refused and duplicated,
// bit-identical normals and UVs. Inputs: closed and open grids, the MS3D benchmark torus, the
// same triangles shuffled (which makes add_face() re-link patches), triangle soups full of
// non-manifold edges and vertices, flipped and repeated corners, and the real MS3D samples of
// ../shared when present.

#include "generatedmeshes.h"
#include "tests/skiporfail.h"

#include "model/io/ms3dreader.h"
#include "model/io/ms3dsamplegenerator.h"
#include "model/meshbuilder.h"
#include "model/meshproperties.h"

#include <OpenMesh/Core/System/omstream.hh>
#include <QDir>
#include <QTest>

#include <cstring>
#include <random>

using namespace marionette;

namespace {

struct Triangle
{
    int v[3];
    std::array<OpenMesh::Vec3f, 3> normals;
    std::array<OpenMesh::Vec2f, 3> uvs;
    bool hasNormals = true;
};

struct Soup
{
    std::vector<OpenMesh::Vec3f> points;
    std::vector<Triangle> triangles;
};

/// What MeshBuilder did before it had its own connectivity code: OpenMesh's add_face() per
/// triangle, private corner copies for refused ones, normals from OpenMesh.
struct Reference
{
    Mesh mesh;
    int duplicated = 0;
};

Reference referenceBuild(const Soup &soup)
{
    Reference r;
    Mesh &m = r.mesh;
    for (const OpenMesh::Vec3f &p : soup.points)
        m.add_vertex(p);
    const int sourceCount = int(soup.points.size());
    std::vector<bool> hasNormals;
    std::vector<std::pair<int, int>> duplicates;
    for (const Triangle &t : soup.triangles) {
        OpenMesh::VertexHandle h[3] = {OpenMesh::VertexHandle(t.v[0]),
                                       OpenMesh::VertexHandle(t.v[1]),
                                       OpenMesh::VertexHandle(t.v[2])};
        OpenMesh::FaceHandle face;
        if (t.v[0] != t.v[1] && t.v[1] != t.v[2] && t.v[0] != t.v[2]) {
            omerr().disable();
            face = m.add_face(h[0], h[1], h[2]);
            omerr().enable();
        }
        if (!face.is_valid()) {
            for (int k = 0; k < 3; ++k) {
                const OpenMesh::Vec3f p = m.point(h[k]);
                h[k] = m.add_vertex(p);
                duplicates.push_back({h[k].idx(), t.v[k]});
            }
            face = m.add_face(h[0], h[1], h[2]);
            ++r.duplicated;
        }
        for (auto heh : m.fh_range(face)) {
            for (int k = 0; k < 3; ++k) {
                if (h[k] != m.to_vertex_handle(heh))
                    continue;
                if (t.hasNormals)
                    m.set_normal(heh, t.normals[k]);
                m.set_texcoord2D(heh, t.uvs[k]);
            }
        }
        hasNormals.push_back(t.hasNormals);
    }
    meshprops::setSourceVertexCount(m, sourceCount);
    auto source = meshprops::sourceVertex(m);
    for (int v = 0; v < sourceCount; ++v)
        source[v] = v;
    for (const auto &[copy, original] : duplicates)
        source[copy] = original;
    m.update_face_normals();
    m.update_vertex_normals();
    for (auto f : m.faces()) {
        if (hasNormals[f.idx()])
            continue;
        for (auto heh : m.fh_range(f))
            m.set_normal(heh, m.normal(m.to_vertex_handle(heh)));
    }
    return r;
}

Mesh builderBuild(const Soup &soup, int *duplicated)
{
    MeshBuilder b(int(soup.points.size()), int(soup.triangles.size()));
    for (const OpenMesh::Vec3f &p : soup.points)
        b.addVertex(p);
    for (const Triangle &t : soup.triangles)
        b.addTriangle(t.v[0], t.v[1], t.v[2], t.hasNormals ? &t.normals : nullptr, &t.uvs);
    *duplicated = b.duplicatedTriangles();
    return b.finish();
}

bool sameBits(const void *a, const void *b, size_t n)
{
    return std::memcmp(a, b, n) == 0;
}

/// Empty when equal, else the first difference.
QString compare(const Mesh &a, const Mesh &b)
{
    if (a.n_vertices() != b.n_vertices() || a.n_edges() != b.n_edges() ||
        a.n_faces() != b.n_faces())
        return QStringLiteral("counts differ: %1/%2/%3 vs %4/%5/%6")
            .arg(a.n_vertices())
            .arg(a.n_edges())
            .arg(a.n_faces())
            .arg(b.n_vertices())
            .arg(b.n_edges())
            .arg(b.n_faces());
    for (auto v : a.vertices()) {
        const auto w = OpenMesh::VertexHandle(v.idx());
        if (a.halfedge_handle(v) != b.halfedge_handle(w))
            return QStringLiteral("vertex %1: halfedge").arg(v.idx());
        if (!sameBits(&a.point(v), &b.point(w), sizeof(OpenMesh::Vec3f)))
            return QStringLiteral("vertex %1: point").arg(v.idx());
        if (!sameBits(&a.normal(v), &b.normal(w), sizeof(OpenMesh::Vec3f)))
            return QStringLiteral("vertex %1: normal").arg(v.idx());
        if (meshprops::sourceVertex(a)[v.idx()] != meshprops::sourceVertex(b)[v.idx()])
            return QStringLiteral("vertex %1: source").arg(v.idx());
    }
    for (auto h : a.halfedges()) {
        const auto g = OpenMesh::HalfedgeHandle(h.idx());
        if (a.to_vertex_handle(h) != b.to_vertex_handle(g) ||
            a.next_halfedge_handle(h) != b.next_halfedge_handle(g) ||
            a.prev_halfedge_handle(h) != b.prev_halfedge_handle(g) ||
            a.face_handle(h) != b.face_handle(g))
            return QStringLiteral("halfedge %1: links").arg(h.idx());
        if (a.is_boundary(h))
            continue; // OpenMesh leaves boundary corner data uninitialised
        if (!sameBits(&a.normal(h), &b.normal(g), sizeof(OpenMesh::Vec3f)))
            return QStringLiteral("halfedge %1: normal").arg(h.idx());
        if (!sameBits(&a.texcoord2D(h), &b.texcoord2D(g), sizeof(OpenMesh::Vec2f)))
            return QStringLiteral("halfedge %1: uv").arg(h.idx());
    }
    for (auto f : a.faces()) {
        const auto e = OpenMesh::FaceHandle(f.idx());
        if (a.halfedge_handle(f) != b.halfedge_handle(e))
            return QStringLiteral("face %1: halfedge").arg(f.idx());
        if (!sameBits(&a.normal(f), &b.normal(e), sizeof(OpenMesh::Vec3f)))
            return QStringLiteral("face %1: normal").arg(f.idx());
    }
    if (meshprops::sourceVertexCount(a) != meshprops::sourceVertexCount(b))
        return QStringLiteral("source vertex count");
    return {};
}

Triangle triangle(const std::vector<OpenMesh::Vec3f> &points, int a, int b, int c,
                  bool normals = true)
{
    Triangle t;
    t.v[0] = a;
    t.v[1] = b;
    t.v[2] = c;
    for (int k = 0; k < 3; ++k) {
        const OpenMesh::Vec3f &p = points[t.v[k]];
        t.normals[k] = OpenMesh::Vec3f(p[1], -p[0], 0.5f);
        t.uvs[k] = OpenMesh::Vec2f(p[0] * 0.1f, p[2] + 0.25f * float(k));
    }
    t.hasNormals = normals;
    return t;
}

/// A grid of columns × rows vertices, closed into a tube along the columns when `wrap`.
Soup grid(int columns, int rows, bool wrap, bool normals)
{
    Soup s;
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < columns; ++c)
            s.points.emplace_back(float(c), float(r), float((c * 7 + r * 3) % 5) * 0.1f);
    const int cells = wrap ? columns : columns - 1;
    for (int r = 0; r + 1 < rows; ++r) {
        for (int c = 0; c < cells; ++c) {
            const int a = r * columns + c, b = r * columns + (c + 1) % columns;
            const int d = a + columns, e = b + columns;
            s.triangles.push_back(triangle(s.points, a, b, e, normals));
            s.triangles.push_back(triangle(s.points, a, e, d, normals));
        }
    }
    return s;
}

Soup fromMs3d(const Ms3dFile &file)
{
    Soup s;
    for (const Ms3dVertex &v : file.vertices)
        s.points.emplace_back(v.position[0], v.position[1], v.position[2]);
    for (const Ms3dTriangle &t : file.triangles) {
        Triangle tri;
        for (int k = 0; k < 3; ++k) {
            tri.v[k] = t.vertexIndices[k];
            tri.normals[k] = {t.normals[k][0], t.normals[k][1], t.normals[k][2]};
            tri.uvs[k] = {t.s[k], t.t[k]};
        }
        s.triangles.push_back(tri);
    }
    return s;
}

} // namespace

class TestMeshBuilder : public QObject
{
    Q_OBJECT

private:
    void check(const Soup &soup, int expectedDuplicates = -1)
    {
        const Reference ref = referenceBuild(soup);
        int duplicated = -1;
        const Mesh built = builderBuild(soup, &duplicated);
        QCOMPARE(duplicated, ref.duplicated);
        if (expectedDuplicates >= 0)
            QCOMPARE(duplicated, expectedDuplicates);
        const QString difference = compare(ref.mesh, built);
        QVERIFY2(difference.isEmpty(), qPrintable(difference));
    }

private slots:
    void grids_data()
    {
        QTest::addColumn<int>("columns");
        QTest::addColumn<int>("rows");
        QTest::addColumn<bool>("wrap");
        QTest::addColumn<bool>("normals");
        QTest::newRow("open sheet") << 12 << 9 << false << true;
        QTest::newRow("tube, computed normals") << 16 << 10 << true << false;
        QTest::newRow("single cell") << 2 << 2 << false << true;
    }

    void grids()
    {
        QFETCH(int, columns);
        QFETCH(int, rows);
        QFETCH(bool, wrap);
        QFETCH(bool, normals);
        check(grid(columns, rows, wrap, normals), 0);
    }

    void benchmarkTorus()
    {
        Ms3dSampleOptions options;
        options.rings = 40;
        options.segments = 25;
        check(fromMs3d(generateMs3dSample(options)), 0);
    }

    void shuffledFacesRelinkPatches_data()
    {
        QTest::addColumn<int>("seed");
        for (int seed = 1; seed <= 6; ++seed)
            QTest::newRow(qPrintable(QString::number(seed))) << seed;
    }

    void shuffledFacesRelinkPatches()
    {
        // In random order, faces meet vertices whose existing faces are not yet connected:
        // add_face() has to re-link the fans (and refuses a few faces where it cannot).
        QFETCH(int, seed);
        Soup s = grid(14, 11, seed % 2 == 0, true);
        std::mt19937 rng(seed);
        std::shuffle(s.triangles.begin(), s.triangles.end(), rng);
        check(s);
    }

    void nonManifoldSoups_data()
    {
        QTest::addColumn<int>("seed");
        QTest::addColumn<int>("vertices");
        for (int seed = 1; seed <= 8; ++seed)
            QTest::newRow(qPrintable(QStringLiteral("%1 on %2").arg(seed).arg(6 + 4 * seed)))
                << seed << 6 + 4 * seed;
    }

    void nonManifoldSoups()
    {
        // Random triangles over few vertices: shared edges used three times, flipped
        // neighbours, bow-tie vertices, repeated corners.
        QFETCH(int, seed);
        QFETCH(int, vertices);
        Soup s;
        std::mt19937 rng(seed);
        std::uniform_real_distribution<float> u(-1, 1);
        for (int v = 0; v < vertices; ++v)
            s.points.emplace_back(u(rng), u(rng), u(rng));
        std::uniform_int_distribution<int> pick(0, vertices - 1);
        for (int t = 0; t < 6 * vertices; ++t)
            s.triangles.push_back(triangle(s.points, pick(rng), pick(rng), pick(rng), t % 3 != 0));
        check(s);
    }

    void knownRefusals()
    {
        Soup s;
        for (int v = 0; v < 6; ++v)
            s.points.emplace_back(float(v), float(v % 2), 0.0f);
        s.triangles = {triangle(s.points, 0, 1, 2), triangle(s.points, 0, 1, 3), // flipped
                       triangle(s.points, 2, 1, 4), triangle(s.points, 1, 2, 5), // 3rd on 1-2
                       triangle(s.points, 3, 3, 4)};                             // repeated
        check(s, 3);
    }

    void sharedSamples()
    {
        const QDir dir(QStringLiteral(MARIONETTE_SHARED_DIR "/testdata/ms3d"));
        const QStringList files = dir.entryList({QStringLiteral("*.ms3d")});
        if (files.isEmpty())
            MARIONETTE_SKIP(
                "../shared/testdata/ms3d is not there; the generated meshes above still run");
        for (const QString &name : files) {
            Ms3dFile file;
            IoError error;
            QVERIFY2(readMs3dFile(dir.filePath(name), &file, &error, nullptr),
                     qPrintable(error.message()));
            check(fromMs3d(file));
        }
    }
};

QTEST_GUILESS_MAIN(TestMeshBuilder)
#include "tst_meshbuilder.moc"
