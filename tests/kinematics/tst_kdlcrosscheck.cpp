// Cross-check of LocalToWorldJob against Orocos KDL's ChainFkSolverPos_recursive.
//
// KDL conventions: a Segment's pose is joint.pose(q) · f_tip (the joint moves first, at the
// segment's root); Frame(R, p) is the column-vector transform p' = R·x + p; Rotation's nine-value
// constructor takes the matrix row by row; Rotation::RPY(roll, pitch, yaw) = Rz(yaw)·Ry(pitch)·
// Rx(roll), the same order as our ball joints. Our L = T(offset)·R(rest)·R(pose) therefore becomes
// one fixed segment with f_tip = Frame(RPY(rest), offset) followed by RotZ, RotY, RotX segments
// (ball) or one RotAxis segment (hinge).

#include "kinematics/dhtable.h"
#include "kinematics/localtoworldjob.h"
#include "kinematics/skeleton.h"

#include "kinematicstestutil.h"

#include <QtTest>

#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/frames.hpp>
#include <kdl/jntarray.hpp>

using namespace marionette;

namespace {

struct KdlChain
{
    KDL::Chain chain;
    std::vector<int> qJoint, qAxis; // skeleton joint and angle index of each KDL joint value
    std::vector<int> lastSegment;   // per skeleton chain entry: its last segment's index
};

KdlChain kdlChainFor(const Skeleton &s, const std::vector<int> &joints)
{
    KdlChain k;
    for (int j : joints) {
        const Eigen::Vector3d o = s.offsets()[j], r = s.restRotations()[j];
        k.chain.addSegment(KDL::Segment(
            KDL::Joint(KDL::Joint::Fixed),
            KDL::Frame(KDL::Rotation::RPY(r.x(), r.y(), r.z()), KDL::Vector(o.x(), o.y(), o.z()))));
        switch (s.types()[j]) {
        case JointType::Ball:
            k.chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotZ)));
            k.chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotY)));
            k.chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotX)));
            for (int axis : {2, 1, 0}) {
                k.qJoint.push_back(j);
                k.qAxis.push_back(axis);
            }
            break;
        case JointType::Hinge: {
            const Eigen::Vector3d a = s.axes()[j];
            k.chain.addSegment(KDL::Segment(KDL::Joint(
                KDL::Vector::Zero(), KDL::Vector(a.x(), a.y(), a.z()), KDL::Joint::RotAxis)));
            k.qJoint.push_back(j);
            k.qAxis.push_back(0);
            break;
        }
        case JointType::Fixed:
            break;
        }
        k.lastSegment.push_back(int(k.chain.getNrOfSegments()) - 1);
    }
    return k;
}

Eigen::Matrix4d toEigen(const KDL::Frame &f)
{
    Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
    for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c)
            m(r, c) = f.M(r, c);
        m(r, 3) = f.p(r);
    }
    return m;
}

} // namespace

class TestKdlCrossCheck : public QObject
{
    Q_OBJECT

private slots:
    void chainsMatchKdl_data()
    {
        QTest::addColumn<int>("joints");
        QTest::addColumn<double>("ballShare");
        QTest::addColumn<double>("hingeShare");
        QTest::newRow("ball joints only") << 12 << 1.0 << 0.0;
        QTest::newRow("ball, hinge and fixed") << 20 << 0.5 << 0.35;
        QTest::newRow("a random tree, every leaf chain") << 40 << 0.6 << 0.3;
    }

    void chainsMatchKdl()
    {
        QFETCH(int, joints);
        QFETCH(double, ballShare);
        QFETCH(double, hingeShare);
        std::mt19937_64 rng(joints * 31 + 1);
        testsupport::RandomSkeletonOptions o;
        o.ballShare = ballShare;
        o.hingeShare = hingeShare;
        o.chain = joints < 40;
        for (int round = 0; round < 10; ++round) {
            const auto s = Skeleton::build(testsupport::randomDescription(rng, joints, o), nullptr);
            QVERIFY(s);
            // Every leaf's chain from its root.
            std::vector<bool> hasChild(joints, false);
            for (int i = 0; i < joints; ++i)
                if (s->parents()[i] >= 0)
                    hasChild[s->parents()[i]] = true;
            for (int pose = 0; pose < 10; ++pose) {
                const auto angles = testsupport::randomAngles(rng, joints, std::numbers::pi);
                std::vector<Eigen::Matrix4d> world(joints);
                LocalToWorldJob job;
                job.skeleton = &*s;
                job.angles = angles;
                job.world = world;
                QVERIFY(job.run());
                for (int leaf = 0; leaf < joints; ++leaf) {
                    if (hasChild[leaf])
                        continue;
                    const std::vector<int> chain = s->chainTo(leaf);
                    KdlChain k = kdlChainFor(*s, chain);
                    KDL::JntArray q(k.chain.getNrOfJoints());
                    for (unsigned i = 0; i < q.rows(); ++i)
                        q(i) = angles[k.qJoint[i]][k.qAxis[i]];
                    KDL::ChainFkSolverPos_recursive solver(k.chain);
                    std::vector<KDL::Frame> frames(k.chain.getNrOfSegments());
                    QCOMPARE(solver.JntToCart(q, frames), 0);
                    for (std::size_t c = 0; c < chain.size(); ++c) {
                        const Eigen::Matrix4d kdl = toEigen(frames[k.lastSegment[c]]);
                        const double diff = testsupport::maxDiff(world[chain[c]], kdl);
                        QVERIFY2(diff < 1e-12, qPrintable(QStringLiteral("leaf %1, joint %2: %3")
                                                              .arg(leaf)
                                                              .arg(chain[c])
                                                              .arg(diff)));
                    }
                }
            }
        }
    }

    void dhTablesMatchKdl()
    {
        // A DH table derived from a skeleton chain (what `marionette-cli dh --from` prints), run
        // through KDL as one segment per row (a RotZ joint, then Frame::DH(a, α, d, θ), KDL's
        // standard DH frame Rot_z(θ)·Trans_z(d)·Trans_x(a)·Rot_x(α)), must give the chain end's
        // world matrix in the frame of the chain root's parent, as our tree FK computes it.
        std::mt19937_64 rng(404);
        testsupport::RandomSkeletonOptions o;
        o.chain = true;
        int checked = 0;
        for (int round = 0; round < 20; ++round) {
            const int joints = 12;
            const auto s = Skeleton::build(testsupport::randomDescription(rng, joints, o), nullptr);
            QVERIFY(s);
            const int end = joints - 1 - int(rng() % 3);
            const std::vector<int> fullChain = s->chainTo(end);
            const int root = fullChain[rng() % fullChain.size()];
            const auto table = DhTable::fromSkeletonChain(*s, end, root);
            QVERIFY(table);
            KDL::Chain chain;
            for (std::size_t i = 0; i < table->links.size(); ++i) {
                const DhLink &l = table->links[i];
                chain.addSegment(KDL::Segment(
                    KDL::Joint(table->sources[i].isFixed() ? KDL::Joint::Fixed : KDL::Joint::RotZ),
                    KDL::Frame::DH(l.a, l.alpha, l.d, l.theta)));
            }
            for (int pose = 0; pose < 10; ++pose) {
                const auto angles = testsupport::randomAngles(rng, joints, std::numbers::pi);
                const std::vector<double> q = table->jointValues(angles);
                KDL::JntArray kq(chain.getNrOfJoints());
                unsigned k = 0;
                for (std::size_t i = 0; i < table->links.size(); ++i)
                    if (!table->sources[i].isFixed())
                        kq(k++) = q[i];
                KDL::ChainFkSolverPos_recursive solver(chain);
                KDL::Frame frame;
                QCOMPARE(solver.JntToCart(kq, frame), 0);
                std::vector<Eigen::Matrix4d> world(joints);
                LocalToWorldJob job;
                job.skeleton = &*s;
                job.angles = angles;
                job.world = world;
                QVERIFY(job.run());
                const int parent = s->parent(root);
                const Eigen::Matrix4d expected =
                    (parent < 0 ? Eigen::Matrix4d::Identity() : world[parent]).inverse() *
                    world[end];
                const double diff = testsupport::maxDiff(toEigen(frame), expected);
                QVERIFY2(diff < 1e-9, qPrintable(QString::number(diff)));
                ++checked;
            }
        }
        QCOMPARE(checked, 200);
    }
};

QTEST_APPLESS_MAIN(TestKdlCrossCheck)
#include "tst_kdlcrosscheck.moc"
