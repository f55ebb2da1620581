// The built-in sample humanoid (mannequin): closed outward shells around the LOA 1 joint
// centres, in the H-Anim frame, with normalised skin weights that follow the body segments.
#include "model/document.h"
#include "model/hanim/hanimtemplate.h"
#include "model/hanim/samplehumanoid.h"
#include "model/meshproperties.h"

#include <Eigen/Geometry>
#include <QHash>
#include <QTest>

#include <cmath>
#include <numbers>
#include <numeric>

using namespace marionette;

namespace {

Eigen::Vector3d point(const Mesh &m, OpenMesh::VertexHandle v)
{
    const auto p = m.point(v);
    return Eigen::Vector3d(p[0], p[1], p[2]);
}

/// Generalised winding number of the closed mesh around p (solid angles, Van Oosterom and
/// Strackee): 1 inside one shell, 2 inside two overlapping shells, 0 outside.
double windingNumber(const Mesh &m, const Eigen::Vector3d &p)
{
    double total = 0.0;
    for (const auto f : m.faces()) {
        Eigen::Vector3d c[3];
        int k = 0;
        for (const auto v : m.fv_range(f))
            c[k++] = point(m, v) - p;
        const double la = c[0].norm(), lb = c[1].norm(), lc = c[2].norm();
        const double num = c[0].dot(c[1].cross(c[2]));
        const double den =
            la * lb * lc + c[0].dot(c[1]) * lc + c[0].dot(c[2]) * lb + c[1].dot(c[2]) * la;
        total += 2.0 * std::atan2(num, den);
    }
    return total / (4.0 * std::numbers::pi);
}

/// Distance from p to segment ab.
double segmentDistance(const Eigen::Vector3d &p, const Eigen::Vector3d &a, const Eigen::Vector3d &b)
{
    const Eigen::Vector3d ab = b - a;
    const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    return (a + t * ab - p).norm();
}

} // namespace

class TestSampleHumanoid : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void initTestCase();
    void closedAndOutward();
    void inTheHanimFrame();
    void jointCentresInside();
    void weightsNormalisedAndSegmentFollowing();
    void documentInfo();
    void deterministic();

private:
    DocumentContent m_content;
    HanimTemplate m_loa1;
};

void TestSampleHumanoid::initTestCase()
{
    QString error;
    QVERIFY2(HanimTemplate::load(QStringLiteral("loa1"), &m_loa1, &error), qPrintable(error));
    m_content = makeSampleHumanoid();
    QVERIFY(m_content.mesh.n_faces() > 5000); // "thousands of triangles"
}

void TestSampleHumanoid::closedAndOutward()
{
    const Mesh &m = m_content.mesh;
    // Every edge has two faces and OpenMesh had to duplicate nothing (a clean manifold).
    for (const auto e : m.edges())
        QVERIFY(!m.is_boundary(e));
    QCOMPARE(meshprops::sourceVertexCount(m), int(m.n_vertices()));
    // Each shell (connected component) is wound outwards: positive signed volume.
    std::vector<int> component(m.n_faces(), -1);
    int components = 0;
    for (const auto seed : m.faces()) {
        if (component[seed.idx()] >= 0)
            continue;
        std::vector<OpenMesh::FaceHandle> stack = {seed};
        component[seed.idx()] = components;
        double volume = 0.0;
        while (!stack.empty()) {
            const auto f = stack.back();
            stack.pop_back();
            Eigen::Vector3d c[3];
            int k = 0;
            for (const auto v : m.fv_range(f))
                c[k++] = point(m, v);
            volume += c[0].dot(c[1].cross(c[2])) / 6.0;
            for (const auto g : m.ff_range(f)) {
                if (component[g.idx()] < 0) {
                    component[g.idx()] = components;
                    stack.push_back(g);
                }
            }
        }
        QVERIFY2(volume > 1e-6,
                 qPrintable(QStringLiteral("shell %1 volume %2").arg(components).arg(volume)));
        ++components;
    }
    QVERIFY(components >= 18); // one shell per body part, not one blob
}

void TestSampleHumanoid::inTheHanimFrame()
{
    Eigen::AlignedBox3d box;
    for (const auto v : m_content.mesh.vertices())
        box.extend(point(m_content.mesh, v));
    QVERIFY2(std::abs(box.min().y()) < 1e-4, "feet on y = 0");
    QVERIFY2(std::abs(box.max().y() - m_loa1.height) < 1e-4, "as tall as the template");
    // Left is +X: the left hand is on the +X side, and the toes point to +Z.
    QVERIFY(box.max().x() > 0.2 && box.min().x() < -0.2);
    QVERIFY(box.max().z() > 0.12 && box.min().z() > -0.2);
}

void TestSampleHumanoid::jointCentresInside()
{
    for (const HanimTemplateJoint &j : m_loa1.joints) {
        if (j.center.y() < 0.001) {
            // H-Anim puts the LOA 1 toe joints on the floor (y = 0.0001 and 0): on the sole of
            // any figure standing on y = 0. The foot is right above them.
            const Eigen::Vector3d above = j.center + Eigen::Vector3d(0, 0.01, 0);
            QVERIFY2(windingNumber(m_content.mesh, above) > 0.5, qPrintable(j.name));
            continue;
        }
        const double w = windingNumber(m_content.mesh, j.center);
        QVERIFY2(w > 0.5, qPrintable(QStringLiteral("%1 winding %2").arg(j.name).arg(w)));
    }
}

void TestSampleHumanoid::weightsNormalisedAndSegmentFollowing()
{
    const Mesh &m = m_content.mesh;
    const Rig &rig = m_content.rig;
    const auto weights = meshprops::weights(m);
    QCOMPARE(weights.size(), m.n_vertices());
    for (const auto v : m.vertices()) {
        const SkinInfluences &w = weights[v.idx()];
        const int n = w.count();
        QVERIFY(n >= 1 && n <= SkinInfluences::kMaxInfluences);
        float sum = 0.0f;
        for (int i = 0; i < n; ++i) {
            QVERIFY(rig.joint(w.joints[i]) != nullptr);
            sum += w.weights[i];
        }
        QVERIFY(std::abs(sum - 1.0f) < 1e-5f);
    }

    // Segments follow the body parts. Each part is one shell (connected component); its joint is
    // the strongest joint of most of its vertices. (1) A vertex's strongest joint is its part's
    // joint or a joint next to it (blending only across a joint). (2) A limb part — one whose
    // centre lies on a bone of an arm or a leg, away from the joint centres (the ball joints sit
    // on those) — belongs to that bone's joint: the nearest segment's joint.
    std::vector<int> shell(m.n_vertices(), -1);
    int shells = 0;
    for (const auto seed : m.vertices()) {
        if (shell[seed.idx()] >= 0)
            continue;
        std::vector<OpenMesh::VertexHandle> stack = {seed};
        shell[seed.idx()] = shells;
        while (!stack.empty()) {
            const auto v = stack.back();
            stack.pop_back();
            for (const auto u : m.vv_range(v)) {
                if (shell[u.idx()] < 0) {
                    shell[u.idx()] = shells;
                    stack.push_back(u);
                }
            }
        }
        ++shells;
    }
    const auto centre = [&](const QString &name) {
        return m_loa1.joints[m_loa1.indexOf(name)].center;
    };
    QStringList limbBones;
    for (const char *side : {"l_", "r_"}) {
        for (const char *base : {"hip", "knee", "shoulder", "elbow"})
            limbBones << QLatin1String(side) + QLatin1String(base);
    }
    int limbParts = 0;
    for (int s = 0; s < shells; ++s) {
        QHash<JointId, int> votes;
        Eigen::Vector3d mean = Eigen::Vector3d::Zero();
        int count = 0;
        for (const auto v : m.vertices()) {
            if (shell[v.idx()] != s)
                continue;
            ++votes[weights[v.idx()].joints[0]];
            mean += point(m, v);
            ++count;
        }
        mean /= count;
        JointId joint;
        for (auto it = votes.cbegin(); it != votes.cend(); ++it) {
            if (!joint.isValid() || it.value() > votes.value(joint))
                joint = it.key();
        }
        const RigJoint *j = rig.joint(joint);
        for (const auto v : m.vertices()) {
            if (shell[v.idx()] != s)
                continue;
            const JointId strongest = weights[v.idx()].joints[0];
            const RigJoint *k = rig.joint(strongest);
            QVERIFY2(
                strongest == joint || k->parent == joint || j->parent == strongest,
                qPrintable(QStringLiteral("part of %1 has a vertex on %2").arg(j->name, k->name)));
        }
        double nearJoint = 1e9;
        for (const HanimTemplateJoint &t : m_loa1.joints)
            nearJoint = std::min(nearJoint, (mean - t.center).norm());
        for (const QString &bone : limbBones) {
            const QString child = rig.joint(rig.children(rig.findByName(bone)).front())->name;
            if (nearJoint > 0.05 && segmentDistance(mean, centre(bone), centre(child)) < 0.02) {
                QCOMPARE(j->name, bone);
                ++limbParts;
            }
        }
    }
    QCOMPARE(limbParts, 8); // thighs, calves, upper arms, forearms
}

void TestSampleHumanoid::documentInfo()
{
    QCOMPARE(m_content.rig.jointCount(), 18);
    for (const HanimTemplateJoint &j : m_loa1.joints)
        QVERIFY(m_content.rig.findByHanimName(j.name).isValid());
    QCOMPARE(int(m_content.groups.size()), 1);
    QCOMPARE(m_content.groups[0].name, QStringLiteral("mannequin"));
    QCOMPARE(m_content.groups[0].materialIndex, 0);
    QCOMPARE(int(m_content.materials.size()), 1);
    const auto groups = meshprops::faceGroup(m_content.mesh);
    QCOMPARE(groups.size(), m_content.mesh.n_faces());
    QVERIFY(std::all_of(groups.begin(), groups.end(), [](int g) { return g == 0; }));
    QCOMPARE(m_content.hanimTemplate, QStringLiteral("loa1"));
    QVERIFY(m_content.inHanimFrame);
    QCOMPARE(m_content.unitsPerMetre, 1.0);
    // Smooth normals: unit length at every corner.
    for (const auto h : m_content.mesh.halfedges()) {
        if (m_content.mesh.is_boundary(h))
            continue;
        QVERIFY(std::abs(m_content.mesh.normal(h).norm() - 1.0f) < 1e-3f);
    }
}

void TestSampleHumanoid::deterministic()
{
    Document a, b;
    a.resetContent(makeSampleHumanoid());
    b.resetContent(makeSampleHumanoid());
    QCOMPARE(a.fingerprint(), b.fingerprint());
    QVERIFY(!a.fingerprint().isEmpty());
}

QTEST_GUILESS_MAIN(TestSampleHumanoid)
#include "tst_samplehumanoid.moc"
