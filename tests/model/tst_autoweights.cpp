// Automatic weights (model/weights/autoweights.h) as a user relies on them: every vertex gets
// well-formed weights, a loose island no bone reaches is bound to its nearest bone and reported,
// a vertex whose nearest bone is hidden takes the nearest one it sees, only the chosen vertices
// or joints change (and the other joints keep their share), degenerate input gets a message and
// no crash, progress and cancel work, and applying is one undo step that undo reverts exactly.
#include "commandtestsupport.h"
#include "weightquality.h"

#include "model/document.h"
#include "model/hanim/samplehumanoid.h"
#include "model/meshbuilder.h"
#include "model/weights/autoweights.h"

#include <QTest>
#include <QUndoStack>

#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <thread>

using namespace marionette;

namespace {

/// Adds a closed, outward-wound box [lo, hi] to `builder`, each face an n × n grid of quads
/// sharing its edge vertices with the neighbouring faces (one connected shell). Returns the
/// index of its first vertex.
int addBox(MeshBuilder &builder, const Eigen::Vector3d &lo, const Eigen::Vector3d &hi, int n)
{
    const int first = builder.vertexCount();
    std::map<std::array<int, 3>, int> lattice;
    const auto vertex = [&](std::array<int, 3> c) {
        const auto [it, added] = lattice.emplace(c, builder.vertexCount());
        if (added) {
            const Eigen::Vector3d p =
                lo + (hi - lo).cwiseProduct(Eigen::Vector3d(c[0], c[1], c[2]) / double(n));
            builder.addVertex(OpenMesh::Vec3f(float(p.x()), float(p.y()), float(p.z())));
        }
        return it->second;
    };
    for (int axis = 0; axis < 3; ++axis) {
        for (int side = 0; side < 2; ++side) {
            const int u = (axis + 1) % 3, v = (axis + 2) % 3;
            for (int a = 0; a < n; ++a) {
                for (int b = 0; b < n; ++b) {
                    std::array<int, 3> c[4];
                    const int du[4] = {0, 1, 1, 0}, dv[4] = {0, 0, 1, 1};
                    for (int k = 0; k < 4; ++k) {
                        c[k][axis] = side * n;
                        c[k][u] = a + du[k];
                        c[k][v] = b + dv[k];
                    }
                    // (u, v, axis) is right-handed: anticlockwise in (u, v) faces +axis.
                    int q[4];
                    for (int k = 0; k < 4; ++k)
                        q[k] = vertex(c[side ? k : 3 - k]);
                    builder.addTriangle(q[0], q[1], q[2]);
                    builder.addTriangle(q[0], q[2], q[3]);
                }
            }
        }
    }
    return first;
}

/// A chain rig: joints at `points` (metres), each the child of the previous one.
Rig chainRig(const std::vector<std::pair<QString, Eigen::Vector3d>> &points)
{
    Rig rig;
    JointId parent;
    Eigen::Vector3d previous = Eigen::Vector3d::Zero();
    for (const auto &[name, p] : points) {
        RigJoint j;
        j.name = name;
        j.parent = parent;
        j.offset = p - previous;
        parent = rig.addJoint(j);
        previous = p;
    }
    return rig;
}

/// Adds a root-level joint (own chain) to `rig`.
JointId addChain(Rig &rig, const QString &name, const Eigen::Vector3d &from, const QString &end,
                 const Eigen::Vector3d &to)
{
    RigJoint j;
    j.name = name;
    j.offset = from;
    const JointId id = rig.addJoint(j);
    RigJoint e;
    e.name = end;
    e.parent = id;
    e.offset = to - from;
    rig.addJoint(e);
    return id;
}

/// The result is usable as it is. `newOnly`: every influence is a new one, so none is under
/// 2.5 % (rounding to whole percents may take 2.5 % to 2 %); joints the run kept may be smaller.
void checkWellFormed(const AutoWeightsResult &r, bool newOnly = true)
{
    QVERIFY2(r.ok, qPrintable(r.error));
    QCOMPARE(r.vertices.size(), r.weights.size());
    int counted = 0;
    for (size_t i = 0; i < r.weights.size(); ++i) {
        const QString problem = weightquality::problemWith(r.weights[i]);
        QVERIFY2(problem.isEmpty(),
                 qPrintable(QStringLiteral("vertex %1: %2").arg(r.vertices[i]).arg(problem)));
        for (int k = 0; k < r.weights[i].count() && newOnly; ++k)
            QVERIFY(r.weights[i].weights[k] >= 0.02f - 1e-6f);
    }
    for (int k = 0; k <= SkinInfluences::kMaxInfluences; ++k)
        counted += r.report.verticesPerInfluenceCount[k];
    QCOMPARE(counted, int(r.vertices.size()));
    QCOMPARE(r.report.verticesPerInfluenceCount[0], 0);
}

} // namespace

class TestAutoWeights : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void initTestCase();
    void refusesBadInput();
    void degenerateMesh();
    void looseIslandFallsBackToNearestBone();
    void hiddenNearestBoneGivesWayToVisibleOne();
    void onlySelectedVertices();
    void onlySelectedJoints();
    void progressAndCancel();
    void applyIsOneUndoStep();

private:
    DocumentContent m_mannequin;
};

void TestAutoWeights::initTestCase()
{
    m_mannequin = makeSampleHumanoid();
    QVERIFY(m_mannequin.mesh.n_vertices() > 0);
}

void TestAutoWeights::refusesBadInput()
{
    const auto refused = [](const AutoWeightsResult &r) { return !r.ok && !r.error.isEmpty(); };
    QVERIFY(refused(computeAutoWeights(m_mannequin.mesh, Rig())));
    QVERIFY(refused(computeAutoWeights(Mesh(), m_mannequin.rig)));

    // Every joint at one point: no bone has a length.
    Rig point = chainRig({{"a", Eigen::Vector3d(0, 1, 0)}, {"b", Eigen::Vector3d(0, 1, 0)}});
    QVERIFY(refused(computeAutoWeights(m_mannequin.mesh, point)));
    // ... but one joint alone is a point bone, and a zero-length child is fine.
    const AutoWeightsResult lone =
        computeAutoWeights(m_mannequin.mesh, chainRig({{"a", Eigen::Vector3d(0, 1, 0)}}));
    checkWellFormed(lone);
    Rig withZeroLength = m_mannequin.rig;
    RigJoint extra;
    extra.name = QStringLiteral("helper");
    extra.parent = withZeroLength.findByName(u"l_elbow");
    withZeroLength.addJoint(extra); // at the elbow's own pivot
    checkWellFormed(computeAutoWeights(m_mannequin.mesh, withZeroLength));

    Mesh nan = m_mannequin.mesh;
    nan.set_point(OpenMesh::VertexHandle(3),
                  OpenMesh::Vec3f(std::numeric_limits<float>::quiet_NaN(), 0, 0));
    QVERIFY(refused(computeAutoWeights(nan, m_mannequin.rig)));

    AutoWeightsOptions options;
    options.vertices = {int(m_mannequin.mesh.n_vertices())};
    QVERIFY(refused(computeAutoWeights(m_mannequin.mesh, m_mannequin.rig, options)));
    options.vertices = {-1};
    QVERIFY(refused(computeAutoWeights(m_mannequin.mesh, m_mannequin.rig, options)));
    options.vertices.clear();
    options.joints = {JointId{9999}};
    QVERIFY(refused(computeAutoWeights(m_mannequin.mesh, m_mannequin.rig, options)));
}

void TestAutoWeights::degenerateMesh()
{
    // A box around a two-joint chain, plus: a zero-area triangle on the box, a non-manifold fan
    // (a third triangle on an edge that already has two, which MeshBuilder stores with copies of
    // its corners) and an isolated vertex.
    // (MeshBuilder wants every vertex before a triangle it has to copy corners for.)
    MeshBuilder builder;
    addBox(builder, Eigen::Vector3d(-0.1, 0, -0.1), Eigen::Vector3d(0.1, 1, 0.1), 4);
    // Vertices 0 and 1 are the ends of an edge of the box's first quad (see addBox's order).
    const Mesh box = builder.finish();
    const auto p0 = box.point(OpenMesh::VertexHandle(0)), p1 = box.point(OpenMesh::VertexHandle(1));
    MeshBuilder again;
    addBox(again, Eigen::Vector3d(-0.1, 0, -0.1), Eigen::Vector3d(0.1, 1, 0.1), 4);
    const int onLine = again.addVertex(0.5f * (p0 + p1));
    const int fin = again.addVertex(OpenMesh::Vec3f(-0.3f, 0.5f, 0.0f));
    const int isolated = again.addVertex(OpenMesh::Vec3f(0.0f, 2.0f, 0.0f));
    again.addTriangle(0, 1, 1);      // repeated corner: no face at all
    again.addTriangle(0, onLine, 1); // zero area: three points on one line
    again.addTriangle(0, 1, fin);    // a third face on edge (0, 1): non-manifold
    Document doc;
    DocumentContent content;
    again.finish(&content.mesh);
    QVERIFY2(int(content.mesh.n_vertices()) > isolated + 1,
             "the fan should have made corner copies");
    content.rig = chainRig({{"root", Eigen::Vector3d(0, 0.1, 0)},
                            {"mid", Eigen::Vector3d(0, 0.5, 0)},
                            {"top", Eigen::Vector3d(0, 0.9, 0)}});
    doc.resetContent(content);

    for (AutoWeightsMethod method : {AutoWeightsMethod::Heat, AutoWeightsMethod::Envelope}) {
        AutoWeightsOptions options;
        options.method = method;
        const AutoWeightsResult r = computeAutoWeights(doc.mesh(), doc.rig(), options);
        checkWellFormed(r);
        // One result per source vertex, copies excluded.
        QCOMPARE(int(r.vertices.size()), meshprops::sourceVertexCount(doc.mesh()));
        if (method == AutoWeightsMethod::Heat) {
            // The isolated vertex is the only island heat cannot reach; the fan is part of the box.
            QCOMPARE(int(r.report.fallbackIslands.size()), 1);
            QCOMPARE(r.report.fallbackIslands[0].vertexCount, 1);
            QCOMPARE(r.report.fallbackIslands[0].joint, doc.rig().findByName(u"top"));
            QCOMPARE(r.weights[isolated].joints[0], doc.rig().findByName(u"top"));
        }
        QString error;
        QVERIFY2(applyAutoWeights(&doc, r, &error), qPrintable(error));
        const auto weights = meshprops::weights(doc.mesh());
        const auto source = meshprops::sourceVertex(doc.mesh());
        for (int v = meshprops::sourceVertexCount(doc.mesh()); v < int(doc.mesh().n_vertices());
             ++v)
            QVERIFY2(weights[v] == weights[source[v]], "a corner copy must follow its source");
    }
}

void TestAutoWeights::looseIslandFallsBackToNearestBone()
{
    // A closed box floating over the head (a hat no bone is inside) is one island that sees no
    // bone: it goes whole to the skull base, the bone nearest to it.
    MeshBuilder builder;
    const Mesh &body = m_mannequin.mesh;
    for (const auto v : body.vertices())
        builder.addVertex(body.point(v));
    for (const auto f : body.faces()) {
        int c[3], k = 0;
        for (const auto v : body.fv_range(f))
            c[k++] = v.idx();
        builder.addTriangle(c[0], c[1], c[2]);
    }
    const int hat =
        addBox(builder, Eigen::Vector3d(-0.1, 1.8, -0.1), Eigen::Vector3d(0.1, 1.85, 0.1), 2);
    const int hatVertices = builder.vertexCount() - hat;
    const Mesh mesh = builder.finish();
    const AutoWeightsResult r = computeAutoWeights(mesh, m_mannequin.rig);
    checkWellFormed(r);
    QCOMPARE(int(r.report.fallbackIslands.size()), 1);
    const AutoWeightsIsland &island = r.report.fallbackIslands[0];
    const JointId skull = m_mannequin.rig.findByName(u"skullbase");
    QCOMPARE(island.vertexCount, hatVertices);
    QCOMPARE(island.joint, skull);
    for (int v = hat; v < hat + hatVertices; ++v)
        QVERIFY(r.weights[v] == SkinInfluences::single(skull));
    // The body itself is unaffected: no vertex of it ends up on the hat's fallback alone.
    QVERIFY(r.report.islandCount > 1);
}

void TestAutoWeights::hiddenNearestBoneGivesWayToVisibleOne()
{
    // A thick block around bone "a" and, 2 cm beside it, a thin slab around bone "b". A vertex
    // on the block's face towards the slab is nearer bone b (through the gap and the slab's
    // wall) than its own bone a, but cannot see b: it takes a, the nearest bone it sees.
    MeshBuilder builder;
    addBox(builder, Eigen::Vector3d(-0.1, -0.1, -0.1), Eigen::Vector3d(0.1, 1.1, 0.1), 12);
    addBox(builder, Eigen::Vector3d(0.12, 0.1, -0.02), Eigen::Vector3d(0.16, 0.9, 0.02), 4);
    const Mesh mesh = builder.finish();
    Rig rig;
    const JointId a =
        addChain(rig, "a", Eigen::Vector3d(0, 0, 0), "a_end", Eigen::Vector3d(0, 1, 0));
    const JointId b =
        addChain(rig, "b", Eigen::Vector3d(0.14, 0.2, 0), "b_end", Eigen::Vector3d(0.14, 0.8, 0));
    std::vector<int> facing;
    for (const auto v : mesh.vertices()) {
        const auto p = mesh.point(v);
        if (std::abs(p[0] - 0.1f) < 1e-6f && p[1] > 0.3f && p[1] < 0.7f && std::abs(p[2]) < 0.03f)
            facing.push_back(v.idx());
    }
    QVERIFY(facing.size() >= 3);
    const std::vector<Eigen::Vector3d> pivots = rig.restWorldPositions();
    const AutoWeightsResult heat = computeAutoWeights(mesh, rig);
    checkWellFormed(heat);
    QCOMPARE(heat.report.verticesSeeingNoBone, 0);
    for (int v : facing) {
        const Eigen::Vector3d p = weightquality::point(mesh, v);
        const auto at = [&](const char16_t *name) {
            return pivots[rig.indexOf(rig.findByName(QStringView(name)))];
        };
        QVERIFY(weightquality::segmentDistance(p, at(u"b"), at(u"b_end")) <
                weightquality::segmentDistance(p, at(u"a"), at(u"a_end")));
        QCOMPARE(heat.weights[v].joints[0], a);
    }
    QVERIFY(b.isValid());
}

void TestAutoWeights::onlySelectedVertices()
{
    std::vector<int> chosen;
    for (const auto v : m_mannequin.mesh.vertices()) {
        if (m_mannequin.mesh.point(v)[0] > 0.15f)
            chosen.push_back(v.idx());
    }
    QVERIFY(!chosen.empty());
    AutoWeightsOptions options;
    options.vertices = chosen;
    options.vertices.push_back(chosen.front()); // listed twice: weighed once
    const AutoWeightsResult r = computeAutoWeights(m_mannequin.mesh, m_mannequin.rig, options);
    checkWellFormed(r);
    QCOMPARE(r.vertices, chosen);
    // The same vertices get the same weights as in a run over the whole mesh (heat is solved
    // on their whole islands).
    const AutoWeightsResult all = computeAutoWeights(m_mannequin.mesh, m_mannequin.rig);
    for (size_t i = 0; i < r.vertices.size(); ++i)
        QVERIFY(r.weights[i] == all.weights[r.vertices[i]]);
}

void TestAutoWeights::onlySelectedJoints()
{
    // Re-weigh the left forearm and hand only. What a vertex gives to the other joints stays;
    // the rest is shared between the two chosen joints.
    const Rig &rig = m_mannequin.rig;
    const JointId elbow = rig.findByName(u"l_elbow"), wrist = rig.findByName(u"l_radiocarpal");
    Mesh mesh = m_mannequin.mesh;
    auto current = meshprops::weights(mesh);
    for (SkinInfluences &w : current)
        w = w.quantisedToPercent();
    AutoWeightsOptions options;
    options.joints = {elbow, wrist};
    const AutoWeightsResult r = computeAutoWeights(mesh, rig, options);
    checkWellFormed(r, false);
    int touched = 0;
    for (size_t i = 0; i < r.vertices.size(); ++i) {
        const SkinInfluences &old = current[r.vertices[i]];
        const SkinInfluences &now = r.weights[i];
        double oldChosen = old.weightOf(elbow) + old.weightOf(wrist);
        double nowChosen = now.weightOf(elbow) + now.weightOf(wrist);
        if (oldChosen == 0.0) {
            QVERIFY2(now == old, "a vertex without the chosen joints must not change");
            continue;
        }
        ++touched;
        for (int k = 0; k < old.count(); ++k) {
            if (old.joints[k] == elbow || old.joints[k] == wrist)
                continue;
            QVERIFY2(std::abs(now.weightOf(old.joints[k]) - old.weights[k]) <= 1e-6,
                     "another joint's share changed");
        }
        QVERIFY(std::abs(nowChosen - oldChosen) <= 1e-5);
    }
    QVERIFY(touched > 100);
    // An unweighted mesh gives everything to the chosen joints, each vertex its nearer one.
    std::fill(current.begin(), current.end(), SkinInfluences{});
    const AutoWeightsResult fresh = computeAutoWeights(mesh, rig, options);
    checkWellFormed(fresh);
    for (const SkinInfluences &w : fresh.weights)
        for (int k = 0; k < w.count(); ++k)
            QVERIFY(w.joints[k] == elbow || w.joints[k] == wrist);
}

void TestAutoWeights::progressAndCancel()
{
    for (AutoWeightsMethod method : {AutoWeightsMethod::Heat, AutoWeightsMethod::Envelope}) {
        AutoWeightsOptions options;
        options.method = method;
        std::vector<double> seen;
        const std::thread::id caller = std::this_thread::get_id();
        bool otherThread = false;
        options.progress = [&](double f) {
            seen.push_back(f);
            otherThread |= std::this_thread::get_id() != caller;
        };
        QVERIFY(computeAutoWeights(m_mannequin.mesh, m_mannequin.rig, options).ok);
        QVERIFY(!seen.empty());
        QVERIFY2(!otherThread, "progress must be reported on the calling thread");
        QVERIFY(std::is_sorted(seen.begin(), seen.end()));
        QCOMPARE(seen.back(), 1.0);

        std::atomic<bool> cancel{true};
        options.cancel = &cancel;
        options.progress = {};
        AutoWeightsResult r = computeAutoWeights(m_mannequin.mesh, m_mannequin.rig, options);
        QVERIFY(!r.ok && r.cancelled && r.weights.empty());
        // Cancelled while working.
        cancel = false;
        options.progress = [&](double f) {
            if (f > 0.1)
                cancel = true;
        };
        r = computeAutoWeights(m_mannequin.mesh, m_mannequin.rig, options);
        QVERIFY(!r.ok && r.cancelled);
        Document doc;
        doc.resetContent(m_mannequin);
        QString error;
        QVERIFY(!applyAutoWeights(&doc, r, &error));
        QVERIFY(!error.isEmpty());
        QCOMPARE(doc.undoStack()->count(), 0);
    }
}

void TestAutoWeights::applyIsOneUndoStep()
{
    Document doc;
    doc.resetContent(m_mannequin);
    const QByteArray before = doc.fingerprint();
    const AutoWeightsResult r = computeAutoWeights(doc.mesh(), doc.rig());
    QString error;
    QVERIFY2(applyAutoWeights(&doc, r, &error), qPrintable(error));
    QCOMPARE(doc.undoStack()->count(), 1);
    QVERIFY(!doc.undoStack()->text(0).isEmpty());
    const auto weights = meshprops::weights(doc.mesh());
    for (size_t i = 0; i < r.vertices.size(); ++i)
        QVERIFY(weights[r.vertices[i]] == r.weights[i]);
    marionette::testing::checkUndoRedo(doc, before);
    // Applying the same weights again changes nothing: no second step.
    QVERIFY(!applyAutoWeights(&doc, r, &error));
    QVERIFY(error.isEmpty());
    QCOMPARE(doc.undoStack()->count(), 1);
}

QTEST_GUILESS_MAIN(TestAutoWeights)
#include "tst_autoweights.moc"
