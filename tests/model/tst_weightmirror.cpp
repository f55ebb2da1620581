// X-mirror: MirrorVertexMap against the pairs known from building a symmetric mesh (a sheet with
// a centre column and two separate eye shells), its topology fallback for vertices moved off
// symmetry and for coincident seam vertices, bad positions; painting with x-mirror on a
// symmetric rigged mesh gives exactly symmetric weights (floats, and the stored percents); the
// Mirror Weights tool copies one side onto the other exactly.

#include "weighttestmeshes.h"

#include "model/weights/mirrorvertexmap.h"
#include "model/weights/vertexneighbours.h"
#include "model/weights/weightbrushstroke.h"
#include "model/weights/weighttools.h"

#include <QTest>

#include <cmath>

using namespace marionette;

namespace {

// The weights after applying `edit` to `mesh`'s.
std::vector<SkinInfluences> applied(const Mesh &mesh, const WeightEdit &edit)
{
    const auto start = meshprops::weights(mesh);
    std::vector<SkinInfluences> out(start.begin(), start.end());
    for (int i = 0; i < edit.size(); ++i)
        out[edit.vertices[i]] = edit.weights[i];
    return out;
}

// Index of the first pair whose weights do not mirror exactly, or -1.
int firstAsymmetry(const Rig &rig, const std::vector<int> &mirrorOf,
                   std::span<const SkinInfluences> weights)
{
    for (int v = 0; v < int(mirrorOf.size()); ++v)
        if (!weighttest::mirrorsExactly(rig, weights[v], weights[mirrorOf[v]]))
            return v;
    return -1;
}

} // namespace

class TestWeightMirror : public QObject
{
    Q_OBJECT

private slots:
    void pairsASymmetricMeshAcrossShells()
    {
        const weighttest::SymmetricMesh subject = weighttest::symmetricMesh();
        const VertexNeighbours neighbours = VertexNeighbours::build(subject.mesh);
        const MirrorVertexMap map = MirrorVertexMap::build(subject.mesh, &neighbours);
        QCOMPARE(map.vertexCount(), int(subject.mirrorOf.size()));
        QCOMPARE(std::vector<int>(map.partners().begin(), map.partners().end()), subject.mirrorOf);
        QCOMPARE(map.unpairedCount(), 0);
        QCOMPARE(map.topologyPairs(), 0);
        int centres = 0;
        for (int v = 0; v < map.vertexCount(); ++v) {
            centres += map.isCentre(v);
            if (!map.isCentre(v))
                QVERIFY(map.isNegativeSide(v) != map.isNegativeSide(map.mirrorOf(v)));
            QCOMPARE(map.isNegativeSide(v), subject.mesh.point(OpenMesh::VertexHandle(v))[0] < 0);
        }
        QCOMPARE(centres, subject.rows); // the centre column
    }

    void topologyRecoversVerticesMovedOffSymmetry()
    {
        weighttest::SymmetricMesh subject = weighttest::symmetricMesh();
        const double tolerance = 1e-4;
        // Right-side vertices (sheet and right eye) and a centre vertex moved by 5 tolerances.
        const int sheet = subject.columns * subject.rows;
        const int rightEye = sheet + 48;
        const std::vector<int> moved = {5 * 41 + 3,   5 * 41 + 4,   6 * 41 + 4,
                                        20 * 41 + 10, rightEye + 9, rightEye + 17};
        for (const int v : moved) {
            OpenMesh::Vec3f p = subject.mesh.point(OpenMesh::VertexHandle(v));
            p[1] += 5e-4f;
            subject.mesh.set_point(OpenMesh::VertexHandle(v), p);
        }
        const int centre = 30 * 41 + 20;
        OpenMesh::Vec3f c = subject.mesh.point(OpenMesh::VertexHandle(centre));
        c[0] += 5e-4f;
        subject.mesh.set_point(OpenMesh::VertexHandle(centre), c);

        MirrorVertexMapOptions options;
        options.tolerance = tolerance;
        const VertexNeighbours neighbours = VertexNeighbours::build(subject.mesh);
        options.topologyFallback = false;
        const MirrorVertexMap spatial = MirrorVertexMap::build(subject.mesh, &neighbours, options);
        QCOMPARE(spatial.unpairedCount(), 2 * int(moved.size()) + 1);
        options.topologyFallback = true;
        const MirrorVertexMap map = MirrorVertexMap::build(subject.mesh, &neighbours, options);
        QCOMPARE(std::vector<int>(map.partners().begin(), map.partners().end()), subject.mirrorOf);
        QCOMPARE(map.topologyPairs(), int(moved.size()) + 1);
        QVERIFY(map.isCentre(centre));
    }

    void topologyPropagatesThroughALargeAsymmetricRegion()
    {
        // Half the right side of the sheet (rows 10-30, every vertex with x < 0) is off
        // symmetry: pairs come from the neighbourhoods, ring after ring.
        weighttest::SymmetricMesh subject = weighttest::symmetricMesh();
        int moved = 0;
        for (int r = 10; r <= 30; ++r)
            for (int c = 0; c < 20; ++c) {
                const OpenMesh::VertexHandle vh(r * 41 + c);
                OpenMesh::Vec3f p = subject.mesh.point(vh);
                p[1] += 1e-3f * std::sin(0.7f * float(c)) + 2e-3f; // beyond the 2.8e-4 tolerance
                subject.mesh.set_point(vh, p);
                ++moved;
            }
        const VertexNeighbours neighbours = VertexNeighbours::build(subject.mesh);
        const MirrorVertexMap map = MirrorVertexMap::build(subject.mesh, &neighbours);
        QCOMPARE(std::vector<int>(map.partners().begin(), map.partners().end()), subject.mirrorOf);
        QCOMPARE(map.topologyPairs(), moved);
    }

    void coincidentSeamVerticesAreToldApart()
    {
        // A sheet cut along x = 0: each half has its own copy of the centre column, so every
        // centre position holds two vertices. Each copy's partner is the other copy.
        const int columns = 11, rows = 7, half = 5;
        MeshBuilder builder;
        std::vector<int> expected;
        auto index = [&](int side, int c, int r) {
            return side * (half + 1) * rows + r * (half + 1) + c;
        };
        for (int side = 0; side < 2; ++side) // 0: x <= 0 (columns 0..5), 1: x >= 0 (5..10)
            for (int r = 0; r < rows; ++r)
                for (int c = 0; c <= half; ++c) {
                    const int column = side == 0 ? c : half + c;
                    builder.addVertex(OpenMesh::Vec3f(float(column - half) * 0.2f, 0.3f * r, 0));
                    expected.push_back(index(1 - side, half - c, r));
                }
        for (int side = 0; side < 2; ++side)
            for (int r = 0; r + 1 < rows; ++r)
                for (int c = 0; c < half; ++c) {
                    builder.addTriangle(index(side, c, r), index(side, c + 1, r),
                                        index(side, c + 1, r + 1));
                    builder.addTriangle(index(side, c, r), index(side, c + 1, r + 1),
                                        index(side, c, r + 1));
                }
        const Mesh mesh = builder.finish();
        QCOMPARE(int(mesh.n_vertices()), 2 * (half + 1) * rows);
        Q_UNUSED(columns);
        const VertexNeighbours neighbours = VertexNeighbours::build(mesh);
        const MirrorVertexMap map = MirrorVertexMap::build(mesh, &neighbours);
        QCOMPARE(std::vector<int>(map.partners().begin(), map.partners().end()), expected);
        QVERIFY(map.topologyPairs() >= rows);
    }

    void badPositionsStayUnpaired()
    {
        std::vector<float> positions = {1, 0, 0, -1, 0, 0, std::nanf(""), 0, 0, 0, 2, 0};
        const MirrorVertexMap map = MirrorVertexMap::build(positions);
        QCOMPARE(map.mirrorOf(0), 1);
        QCOMPARE(map.mirrorOf(1), 0);
        QCOMPARE(map.mirrorOf(2), -1);
        QVERIFY(map.isCentre(3));
        QCOMPARE(map.unpairedCount(), 1);
        QCOMPARE(map.mirrorOf(99), -1);
        QCOMPARE(MirrorVertexMap::build(std::span<const float>()).vertexCount(), 0);
        // Beyond the tolerance, positions alone pair nothing.
        MirrorVertexMapOptions tight;
        tight.tolerance = 1e-3;
        const std::vector<float> off = {1, 0, 0, -1.01f, 0, 0};
        QCOMPARE(MirrorVertexMap::build(off, nullptr, tight).unpairedCount(), 2);
    }

    void mirroredStrokeIsExactlySymmetric_data()
    {
        QTest::addColumn<QString>("joint");
        QTest::addColumn<int>("mode");
        QTest::addColumn<bool>("accumulate");
        QTest::addColumn<bool>("autoNormalize");
        QTest::addColumn<bool>("lockKnees");
        QTest::newRow("mix") << "l_hip" << int(BrushMode::Mix) << false << true << false;
        QTest::newRow("mix, knees locked")
            << "l_hip" << int(BrushMode::Mix) << false << true << true;
        QTest::newRow("add, accumulate")
            << "l_shoulder" << int(BrushMode::Add) << true << true << false;
        QTest::newRow("subtract, no auto-normalise")
            << "l_elbow" << int(BrushMode::Subtract) << false << false << false;
        QTest::newRow("blur, accumulate")
            << "l_hip" << int(BrushMode::Blur) << true << true << false;
        QTest::newRow("centre joint") << "vl5" << int(BrushMode::Mix) << false << true << false;
        QTest::newRow("new joint everywhere (fifth influence)")
            << "l_eyeball" << int(BrushMode::Mix) << false << true << false;
    }
    void mirroredStrokeIsExactlySymmetric()
    {
        QFETCH(QString, joint);
        QFETCH(int, mode);
        QFETCH(bool, accumulate);
        QFETCH(bool, autoNormalize);
        QFETCH(bool, lockKnees);
        weighttest::SymmetricMesh subject;
        const DocumentContent content = weighttest::symmetricContent(&subject);
        const auto start = meshprops::weights(content.mesh);
        QCOMPARE(firstAsymmetry(content.rig, subject.mirrorOf, start), -1);
        WeightBrushSettings s;
        s.radius = 0.3;
        s.strength = 0.6;
        s.weight = 0.9;
        s.mode = BrushMode(mode);
        s.accumulate = accumulate;
        s.autoNormalize = autoNormalize;
        s.xMirror = true;
        if (lockKnees)
            s.lockedJoints = {content.rig.findByName(u"l_knee"), content.rig.findByName(u"r_knee")};
        WeightBrushStroke stroke;
        QString error;
        QVERIFY2(stroke.begin(content, {}, {}, content.rig.findByName(joint), s, &error),
                 qPrintable(error));
        // Across the left side, then over the centre line and back.
        for (double t = 0.0; t <= 1.0; t += 0.02)
            stroke.dabTo({0.7 - 0.85 * t, 0.3 + 1.2 * t, 0.0}, {0, 0, -1});
        int changedRight = 0;
        for (int v = 0; v < int(start.size()); ++v)
            changedRight += stroke.weights()[v] != start[v] &&
                            content.mesh.point(OpenMesh::VertexHandle(v))[0] < -0.3f;
        QVERIFY2(changedRight > 20, "the mirror side was not painted");
        const int bad = firstAsymmetry(content.rig, subject.mirrorOf, stroke.weights());
        QVERIFY2(bad < 0, qPrintable(QStringLiteral("vertex %1 and %2 differ")
                                         .arg(bad)
                                         .arg(bad < 0 ? -1 : subject.mirrorOf[bad])));
        // What the command stores (whole percents) is symmetric too.
        const std::vector<SkinInfluences> stored = applied(content.mesh, stroke.result());
        QCOMPARE(firstAsymmetry(content.rig, subject.mirrorOf, stored), -1);
        if (lockKnees) {
            for (int v = 0; v < int(start.size()); ++v)
                QCOMPARE(stored[v].weightOf(content.rig.findByName(u"l_knee")),
                         start[v].weightOf(content.rig.findByName(u"l_knee")));
        }
    }

    void mirrorWeightsCopiesOneSide()
    {
        weighttest::SymmetricMesh subject;
        DocumentContent content = weighttest::symmetricContent(&subject);
        // Paint the left side only: the mesh is no longer symmetric.
        WeightBrushSettings s;
        s.radius = 0.3;
        WeightBrushStroke stroke;
        QVERIFY(stroke.begin(content, {}, {}, content.rig.findByName(u"l_hip"), s));
        for (double x = 0.0; x < 0.8; x += 0.05)
            stroke.dabTo({x, 0.5, 0.0}, {0, 0, -1});
        const WeightEdit painted = stroke.result();
        auto weights = meshprops::weights(content.mesh);
        for (int i = 0; i < painted.size(); ++i)
            weights[painted.vertices[i]] = painted.weights[i];
        QVERIFY(firstAsymmetry(content.rig, subject.mirrorOf, weights) >= 0);
        const VertexNeighbours neighbours = VertexNeighbours::build(content.mesh);
        const MirrorVertexMap map = MirrorVertexMap::build(content.mesh, &neighbours);
        const std::vector<SkinInfluences> painted2(weights.begin(), weights.end());

        const WeightEdit edit =
            mirrorWeights(content.mesh, content.rig, map, allSourceVertices(content.mesh),
                          MirrorDirection::LeftToRight);
        QVERIFY(!edit.isEmpty() && edit.skipped.empty());
        const std::vector<SkinInfluences> after = applied(content.mesh, edit);
        QCOMPARE(firstAsymmetry(content.rig, subject.mirrorOf, after), -1);
        for (int v = 0; v < int(after.size()); ++v)
            if (content.mesh.point(OpenMesh::VertexHandle(v))[0] > 0.0f)
                QCOMPARE(after[v], painted2[v]); // the source side is untouched
        // Right to left on a selection of right-side vertices: only their partners change.
        const std::vector<int> selection = {10 * 41 + 2, 10 * 41 + 3};
        const WeightEdit back =
            mirrorWeights(content.mesh, content.rig, map, selection, MirrorDirection::RightToLeft);
        for (const int v : back.vertices)
            QVERIFY(v == subject.mirrorOf[selection[0]] || v == subject.mirrorOf[selection[1]]);
        QString error;
        const MirrorVertexMap other = MirrorVertexMap::build(std::vector<float>{1, 0, 0});
        QVERIFY(mirrorWeights(content.mesh, content.rig, other, selection,
                              MirrorDirection::LeftToRight, &error)
                    .isEmpty());
        QVERIFY(!error.isEmpty());
    }
};

QTEST_GUILESS_MAIN(TestWeightMirror)
#include "tst_weightmirror.moc"
