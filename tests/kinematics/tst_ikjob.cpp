#include "kinematics/ikdata.h"
#include "kinematics/ikjob.h"
#include "kinematics/kinematicchain.h"
#include "kinematics/localtoworldjob.h"
#include "kinematics/randompose.h"
#include "kinematics/skeleton.h"

#include "allocationcounter.h"
#include "humanarm.h"
#include "kinematicstestutil.h"

#include <QtTest>

#include <limits>
#include <numbers>

using namespace marionette;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

AxisLimit degrees(double lo, double hi)
{
    return {lo * kDeg, hi * kDeg};
}

// A torso with an arm hanging down: chest (ball) → shoulder (ball, 0.2 m to the side) →
// elbow (hinge about x, 0.3 m down) → wrist (ball, 0.25 m down) → fingertip (fixed, 0.1 m).
// Reach from the shoulder: 0.3 + 0.25 + 0.1 = 0.65 m.
SkeletonDescription arm(bool limited)
{
    auto joint = [](const char *name, const char *parent, JointType type, Eigen::Vector3d offset) {
        JointDescription j;
        j.name = name;
        j.parent = parent;
        j.type = type;
        j.offset = offset;
        return j;
    };
    SkeletonDescription d;
    d.joints = {joint("chest", "", JointType::Ball, {0, 1.3, 0}),
                joint("shoulder", "chest", JointType::Ball, {0.2, 0.15, 0}),
                joint("elbow", "shoulder", JointType::Hinge, {0, -0.3, 0}),
                joint("wrist", "elbow", JointType::Ball, {0, -0.25, 0}),
                joint("fingertip", "wrist", JointType::Fixed, {0, -0.1, 0})};
    if (limited) {
        d.joints[1].limits.axis = {degrees(-90, 150), degrees(-60, 60), degrees(-30, 120)};
        d.joints[2].limits.axis[0] = degrees(-150, 0);
        d.joints[3].limits.axis = {degrees(-60, 60), degrees(-30, 30), degrees(-45, 45)};
    }
    return d;
}

Eigen::Vector3d worldPosition(const Skeleton &s, const std::vector<Eigen::Vector3d> &angles,
                              int joint)
{
    std::vector<Eigen::Matrix4d> w(s.jointCount());
    LocalToWorldJob fk;
    fk.skeleton = &s;
    fk.angles = angles;
    fk.world = w;
    fk.run();
    return w[joint].topRightCorner<3, 1>();
}

} // namespace

class TestIkJob : public QObject
{
    Q_OBJECT

private slots:
    void reachableTargetsConverge_data()
    {
        QTest::addColumn<int>("method");
        QTest::newRow("CCD") << int(IkMethod::Ccd);
        QTest::newRow("damped least squares") << int(IkMethod::DampedLeastSquares);
    }

    void reachableTargetsConverge()
    {
        QFETCH(int, method);
        const auto s = Skeleton::build(arm(true), nullptr);
        QVERIFY(s);
        IkData data(*s);
        RandomPose random(11);
        const int fingertip = s->indexOf("fingertip");
        const int shoulder = s->indexOf("shoulder");
        int converged = 0;
        constexpr int trials = 100;
        for (int t = 0; t < trials; ++t) {
            // A target the arm can reach within its limits: where a random legal pose puts it.
            std::vector<Eigen::Vector3d> goal = random.generate(*s).angles;
            goal[0].setZero(); // the chest is not part of the chain
            const Eigen::Vector3d target = worldPosition(*s, goal, fingertip);

            std::vector<Eigen::Vector3d> angles(s->jointCount(), Eigen::Vector3d::Zero());
            IkJob job;
            job.skeleton = &*s;
            job.method = IkMethod(method);
            job.endEffector = fingertip;
            job.chainRoot = shoulder;
            job.target = target;
            job.data = &data;
            job.angles = angles;
            job.maxIterations = 300;
            job.tolerance = 1e-4;
            std::string error;
            QVERIFY2(job.validate(&error), error.c_str());
            QVERIFY(job.run());
            // The reported error is the real distance (checked with an independent FK run).
            const double real = (worldPosition(*s, angles, fingertip) - target).norm();
            QVERIFY(std::abs(real - job.result.error) < 1e-12);
            QVERIFY(job.result.iterations <= 300);
            for (int j = 0; j < s->jointCount(); ++j)
                QVERIFY(s->limits()[j].contains(angles[j]));
            QCOMPARE(angles[0], Eigen::Vector3d::Zero().eval());
            if (job.result.converged) {
                QVERIFY(job.result.error <= 1e-4);
                ++converged;
            }
        }
        // CCD and DLS are local methods: with joint limits a few starts end in a local minimum or
        // converge too slowly (CCD), even after the solver's restarts. Nearly all must converge.
        QVERIFY2(converged >= trials * 95 / 100, qPrintable(QString::number(converged)));
    }

    void unreachableTargetReportsDistanceBeyondReach_data() { reachableTargetsConverge_data(); }

    void unreachableTargetReportsDistanceBeyondReach()
    {
        QFETCH(int, method);
        const auto s = Skeleton::build(arm(false), nullptr);
        QVERIFY(s);
        IkData data(*s);
        const int fingertip = s->indexOf("fingertip");
        const int shoulder = s->indexOf("shoulder");
        const double reach = 0.65;
        for (const Eigen::Vector3d &dir :
             {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0.3, 0.5, 0.8), Eigen::Vector3d(0, 1, 0)}) {
            const double distance = 1.5;
            std::vector<Eigen::Vector3d> angles(s->jointCount(), Eigen::Vector3d::Constant(0.1));
            // The chest (outside the chain) is turned too; the shoulder pivot moves with it.
            const Eigen::Vector3d pivot = worldPosition(*s, angles, shoulder);
            IkJob job;
            job.skeleton = &*s;
            job.method = IkMethod(method);
            job.endEffector = fingertip;
            job.chainRoot = shoulder;
            job.target = pivot + distance * dir.normalized();
            job.data = &data;
            job.angles = angles;
            job.maxIterations = 300;
            QVERIFY(job.run());
            QVERIFY(!job.result.converged);
            QVERIFY2(std::abs(job.result.error - (distance - reach)) < 1e-3,
                     qPrintable(QString::number(job.result.error)));
        }
    }

    void limitsAreNeverViolated_data() { reachableTargetsConverge_data(); }

    void limitsAreNeverViolated()
    {
        QFETCH(int, method);
        const auto s = Skeleton::build(arm(true), nullptr);
        QVERIFY(s);
        IkData data(*s);
        std::mt19937_64 rng(3);
        const int fingertip = s->indexOf("fingertip");
        for (int t = 0; t < 40; ++t) {
            // Start outside the limits too: the job clamps first.
            std::vector<Eigen::Vector3d> angles =
                testsupport::randomAngles(rng, s->jointCount(), 4.0);
            const std::vector<Eigen::Vector3d> before = angles;
            IkJob job;
            job.skeleton = &*s;
            job.method = IkMethod(method);
            job.endEffector = fingertip;
            job.chainRoot = s->indexOf("shoulder");
            job.target = testsupport::randomVector(rng, -1, 2);
            job.data = &data;
            job.angles = angles;
            QVERIFY(job.run());
            for (int j = 1; j < s->jointCount(); ++j) {
                for (int k = 0; k < degreesOfFreedom(s->types()[j]); ++k)
                    QVERIFY(s->limits()[j].axis[k].contains(angles[j][k]));
            }
            QCOMPARE(angles[0], before[0]); // outside the chain: untouched
            QCOMPARE(angles[4], before[4]);
        }
    }

    void sevenJointArmReachesRandomReachableTargets_data()
    {
        QTest::addColumn<bool>("swingTwist");
        QTest::addColumn<bool>("warm");
        QTest::newRow("Euler box, from rest") << false << false;
        QTest::newRow("Euler box, from a random pose") << false << true;
        QTest::newRow("swing-twist shoulder, from rest") << true << false;
        QTest::newRow("swing-twist shoulder, from a random pose") << true << true;
    }

    void sevenJointArmReachesRandomReachableTargets()
    {
        // Targets are where FK puts the fingertip for random legal poses, so each is reachable
        // within the limits; the solver (default settings) must get within 1 mm of every one,
        // and stay within the limits.
        QFETCH(bool, swingTwist);
        QFETCH(bool, warm);
        const auto s = Skeleton::build(testsupport::humanArm(swingTwist), nullptr);
        QVERIFY(s);
        IkData data(*s);
        RandomPose random(swingTwist ? 101 : 202);
        const int fingertip = s->indexOf("fingertip");
        const int clavicle = s->indexOf("clavicle");
        constexpr int trials = 400;
        int converged = 0;
        double worst = 0;
        for (int t = 0; t < trials; ++t) {
            std::vector<Eigen::Vector3d> goal = random.generate(*s).angles;
            goal[0] = Eigen::Vector3d(0.1, -0.2, 0.05); // the chest, outside the chain
            const Eigen::Vector3d target = worldPosition(*s, goal, fingertip);
            std::vector<Eigen::Vector3d> angles(s->jointCount(), Eigen::Vector3d::Zero());
            if (warm)
                angles = random.generate(*s).angles;
            angles[0] = goal[0];
            IkJob job;
            job.skeleton = &*s;
            job.endEffector = fingertip;
            job.chainLength = 7;
            job.target = target;
            job.data = &data;
            job.angles = angles;
            QVERIFY(job.run());
            const double real = (worldPosition(*s, angles, fingertip) - target).norm();
            QVERIFY(std::abs(real - job.result.error) < 1e-12);
            worst = std::max(worst, real);
            converged += job.result.converged;
            for (int j = 1; j < s->jointCount(); ++j)
                QVERIFY2(s->limits()[j].contains(angles[j], s->types()[j]),
                         qPrintable(QString("trial %1 joint %2").arg(t).arg(j)));
            QCOMPARE(angles[0], goal[0]);
            QCOMPARE(data.chain[0], clavicle);
        }
        QVERIFY2(worst <= 1e-3, qPrintable(QString::number(worst)));
        QVERIFY2(converged >= trials * 99 / 100, qPrintable(QString::number(converged)));
    }

    void pinnedJointsStayWhereTheyAre()
    {
        // A body: root → two legs (hip, knee, ankle) and a spine → shoulder → elbow → wrist.
        auto joint = [](const char *name, const char *parent, Eigen::Vector3d offset) {
            JointDescription j;
            j.name = name;
            j.parent = parent;
            j.offset = offset;
            return j;
        };
        SkeletonDescription d;
        d.joints = {joint("root", "", {0, 1, 0}),
                    joint("l_hip", "root", {0.1, 0, 0}),
                    joint("l_knee", "l_hip", {0, -0.45, 0}),
                    joint("l_ankle", "l_knee", {0, -0.45, 0}),
                    joint("r_hip", "root", {-0.1, 0, 0}),
                    joint("r_knee", "r_hip", {0, -0.45, 0}),
                    joint("r_ankle", "r_knee", {0, -0.45, 0}),
                    joint("spine", "root", {0, 0.3, 0}),
                    joint("shoulder", "spine", {0.2, 0.2, 0}),
                    joint("elbow", "shoulder", {0.3, 0, 0}),
                    joint("wrist", "elbow", {0.25, 0, 0})};
        const auto s = Skeleton::build(d, nullptr);
        QVERIFY(s);
        IkData data(*s);
        const int ankles[] = {s->indexOf("l_ankle"), s->indexOf("r_ankle")};
        const int wrist = s->indexOf("wrist");
        std::vector<Eigen::Vector3d> angles(s->jointCount(), Eigen::Vector3d::Zero());
        const Eigen::Vector3d leftBefore = worldPosition(*s, angles, ankles[0]);
        IkJob job;
        job.skeleton = &*s;
        job.endEffector = wrist;
        job.pinned = ankles;
        job.target = {0.3, 1.9, 0.3};
        job.data = &data;
        job.angles = angles;
        QVERIFY(job.run());
        QVERIFY(job.result.converged);
        // The chain stops below the root (turning it would carry the feet along).
        QCOMPARE(data.chainLength, 4); // spine, shoulder, elbow, wrist
        QCOMPARE(data.chain[0], s->indexOf("spine"));
        QCOMPARE(angles[s->indexOf("root")], Eigen::Vector3d::Zero().eval());
        QVERIFY((worldPosition(*s, angles, ankles[0]) - leftBefore).norm() < 1e-15);
        // A pinned joint on the chain stops it there but may turn itself: its pivot stays put.
        const int elbow = s->indexOf("elbow");
        const Eigen::Vector3d elbowBefore = worldPosition(*s, angles, elbow);
        const std::vector<Eigen::Vector3d> before = angles;
        const int pins[] = {elbow};
        job.pinned = pins;
        job.target = elbowBefore + 0.25 * Eigen::Vector3d(0, 0.8, 0.6); // the forearm is 0.25 m
        QVERIFY(job.run());
        QVERIFY(job.result.converged);
        QCOMPARE(data.chainLength, 2); // elbow, wrist
        QVERIFY((worldPosition(*s, angles, elbow) - elbowBefore).norm() < 1e-15);
        QCOMPARE(angles[s->indexOf("shoulder")], before[s->indexOf("shoulder")]);
        // The effector cannot move when every joint above it carries a pinned joint.
        const int blocked[] = {s->indexOf("spine")};
        job.endEffector = s->indexOf("l_knee");
        job.pinned = blocked;
        QVERIFY(job.validate());
        const int feet[] = {ankles[0]};
        job.endEffector = s->indexOf("l_hip");
        job.pinned = feet;
        std::string error;
        QVERIFY(!job.validate(&error));
        QCOMPARE(QString::fromStdString(error),
                 QString("IkJob: every joint that moves the end effector also moves a pinned "
                         "joint"));
    }

    void chainLengthCountsJointsAboveTheEffector()
    {
        const auto s = Skeleton::build(testsupport::humanArm(), nullptr);
        QVERIFY(s);
        IkData data(*s);
        std::vector<Eigen::Vector3d> angles(s->jointCount(), Eigen::Vector3d::Zero());
        const std::vector<Eigen::Vector3d> before = angles;
        IkJob job;
        job.skeleton = &*s;
        job.endEffector = s->indexOf("fingertip");
        job.chainLength = 3; // finger, hand, wrist
        job.target = {0.25, 0.72, 0.1};
        job.data = &data;
        job.angles = angles;
        QVERIFY(job.run());
        QCOMPARE(data.chainLength, 4);
        for (const char *still : {"chest", "clavicle", "shoulder", "elbow", "forearm"})
            QCOMPARE(angles[s->indexOf(still)], before[s->indexOf(still)]);
        ChainSelection selection;
        selection.endEffector = s->indexOf("fingertip");
        QCOMPARE(buildMovingChain(*s, selection), s->jointCount()); // up to the root
        selection.chainRoot = s->indexOf("shoulder");
        QCOMPARE(buildMovingChain(*s, selection), 7);
    }

    void locksAndSwingTwistHold()
    {
        // The wrist's Y is locked (at 0): IK never turns it. The swing-twist shoulder stays in
        // its cone even for targets it cannot reach.
        const auto s = Skeleton::build(testsupport::humanArm(true), nullptr);
        QVERIFY(s);
        IkData data(*s);
        std::mt19937_64 rng(12);
        const int wrist = s->indexOf("wrist"), shoulder = s->indexOf("shoulder");
        for (int t = 0; t < 100; ++t) {
            std::vector<Eigen::Vector3d> angles =
                testsupport::randomAngles(rng, s->jointCount(), 3.0);
            IkJob job;
            job.skeleton = &*s;
            job.endEffector = s->indexOf("fingertip");
            job.chainRoot = s->indexOf("clavicle");
            job.target = testsupport::randomVector(rng, -1, 2);
            job.data = &data;
            job.angles = angles;
            QVERIFY(job.run());
            QCOMPARE(angles[wrist].y(), 0.0);
            QVERIFY(s->limits()[shoulder].contains(angles[shoulder]));
        }
    }

    void effectorOffsetAndRootTransform()
    {
        const auto s = Skeleton::build(arm(false), nullptr);
        QVERIFY(s);
        IkData data(*s);
        Eigen::Matrix4d root = Eigen::Matrix4d::Identity();
        root.topLeftCorner<3, 3>() = testsupport::eigenBall({0, 1.0, 0});
        root.topRightCorner<3, 1>() = Eigen::Vector3d(2, 0, 1);
        std::vector<Eigen::Vector3d> angles(s->jointCount(), Eigen::Vector3d::Zero());
        const Eigen::Vector3d offset(0.05, 0, 0);
        IkJob job;
        job.skeleton = &*s;
        job.endEffector = s->indexOf("wrist");
        job.effectorOffset = offset;
        job.root = root;
        job.target = root.topLeftCorner<3, 3>() * Eigen::Vector3d(0.5, 1.2, 0.3) +
                     root.topRightCorner<3, 1>();
        job.data = &data;
        job.angles = angles;
        QVERIFY(job.run());
        QVERIFY(job.result.converged);
        std::vector<Eigen::Matrix4d> w(s->jointCount());
        LocalToWorldJob fk;
        fk.skeleton = &*s;
        fk.angles = angles;
        fk.root = root;
        fk.world = w;
        fk.run();
        const Eigen::Vector3d tip = w[job.endEffector].topLeftCorner<3, 3>() * offset +
                                    w[job.endEffector].topRightCorner<3, 1>();
        QVERIFY((tip - job.target).norm() <= 1e-4);
    }

    void invalidInputs_data()
    {
        QTest::addColumn<int>("variant");
        QTest::addColumn<QString>("message");
        QTest::newRow("no skeleton") << 0 << "IkJob: no skeleton";
        QTest::newRow("no data") << 1 << "IkJob: no IkData";
        QTest::newRow("data for another skeleton")
            << 2 << "IkJob: IkData is not sized for this skeleton (call IkData::resize)";
        QTest::newRow("angles too short") << 3 << "IkJob: angles must hold one entry per joint";
        QTest::newRow("end effector out of range") << 4 << "IkJob: end effector index out of range";
        QTest::newRow("chain root out of range") << 5 << "IkJob: chain root index out of range";
        QTest::newRow("chain root not an ancestor")
            << 6 << "IkJob: chain root is not an ancestor of the end effector";
        QTest::newRow("negative iterations") << 7 << "IkJob: maxIterations is negative";
        QTest::newRow("zero tolerance") << 8 << "IkJob: tolerance must be positive and finite";
        QTest::newRow("NaN tolerance") << 9 << "IkJob: tolerance must be positive and finite";
        QTest::newRow("zero damping") << 10 << "IkJob: damping must be positive and finite";
        QTest::newRow("infinite target")
            << 11 << "IkJob: target, effector offset and root must be finite";
        QTest::newRow("NaN angle") << 12 << "IkJob: angles must be finite";
        QTest::newRow("pinned out of range") << 13 << "IkJob: pinned joint index out of range";
        QTest::newRow("effector pinned") << 14 << "IkJob: the end effector is pinned";
        QTest::newRow("negative chain length") << 15 << "IkJob: chainLength is negative";
    }

    void invalidInputs()
    {
        QFETCH(int, variant);
        QFETCH(QString, message);
        SkeletonDescription d = arm(true);
        JointDescription other;
        other.name = "other";
        other.parent = "chest";
        d.joints.push_back(other);
        const auto s = Skeleton::build(d, nullptr);
        QVERIFY(s);
        IkData data(*s);
        IkData small(*Skeleton::build(arm(true), nullptr));
        std::vector<Eigen::Vector3d> angles(s->jointCount(), Eigen::Vector3d::Constant(0.2));
        IkJob job;
        job.skeleton = &*s;
        job.endEffector = s->indexOf("fingertip");
        job.target = {0.3, 0.8, 0.2};
        job.data = &data;
        job.angles = angles;
        QVERIFY(job.validate());
        const double nan = std::numeric_limits<double>::quiet_NaN();
        const int badPin[] = {99};
        const int effectorPin[] = {job.endEffector};
        switch (variant) {
        case 0:
            job.skeleton = nullptr;
            break;
        case 1:
            job.data = nullptr;
            break;
        case 2:
            job.data = &small;
            break;
        case 3:
            job.angles = std::span(angles).first(3);
            break;
        case 4:
            job.endEffector = 99;
            break;
        case 5:
            job.chainRoot = -5;
            break;
        case 6:
            job.chainRoot = s->indexOf("other");
            break;
        case 7:
            job.maxIterations = -1;
            break;
        case 8:
            job.tolerance = 0;
            break;
        case 9:
            job.tolerance = nan;
            break;
        case 10:
            job.damping = 0;
            break;
        case 11:
            job.target.x() = std::numeric_limits<double>::infinity();
            break;
        case 12:
            angles[2].y() = nan;
            break;
        case 13:
            job.pinned = badPin;
            break;
        case 14:
            job.pinned = effectorPin;
            break;
        case 15:
            job.chainLength = -1;
            break;
        }
        const std::vector<Eigen::Vector3d> before = angles;
        std::string error;
        QVERIFY(!job.validate(&error));
        QCOMPARE(QString::fromStdString(error), message);
        QVERIFY(!job.run());
        for (std::size_t i = 0; i < angles.size(); ++i) // untouched (NaN compares as bits)
            QVERIFY(std::memcmp(angles[i].data(), before[i].data(), sizeof(Eigen::Vector3d)) == 0);
    }

    void zeroDampingIsFineForCcd()
    {
        const auto s = Skeleton::build(arm(true), nullptr);
        IkData data(*s);
        std::vector<Eigen::Vector3d> angles(s->jointCount(), Eigen::Vector3d::Zero());
        IkJob job;
        job.skeleton = &*s;
        job.method = IkMethod::Ccd;
        job.damping = 0;
        job.endEffector = s->indexOf("fingertip");
        job.data = &data;
        job.angles = angles;
        QVERIFY(job.validate());
    }

    void runDoesNotAllocate_data() { reachableTargetsConverge_data(); }

    void runDoesNotAllocate()
    {
        QFETCH(int, method);
        const auto s = Skeleton::build(testsupport::humanArm(true), nullptr);
        IkData data(*s);
        std::vector<Eigen::Vector3d> angles(s->jointCount(), Eigen::Vector3d::Zero());
        IkJob job;
        job.skeleton = &*s;
        job.method = IkMethod(method);
        job.endEffector = s->indexOf("fingertip");
        job.chainRoot = s->indexOf("clavicle");
        job.target = {1.5, 1.0, 0.3}; // out of reach: every phase and restart runs
        job.data = &data;
        job.angles = angles;
        QCOMPARE(testsupport::allocationsDuring([&] { QVERIFY(job.run()); }), 0L);
        QVERIFY(job.result.restarts > 1);
        QVERIFY(job.result.iterations > 0);
    }
};

QTEST_APPLESS_MAIN(TestIkJob)
#include "tst_ikjob.moc"
