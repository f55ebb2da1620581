// Range-of-motion sweeps: min → max → min per Euler axis, hinge angle and swing-twist motion,
// every sample legal, the rest of the pose held; and the refusals.

#include "kinematics/rangeofmotion.h"
#include "kinematics/rotation.h"

#include <QtTest>

#include <numbers>

using namespace marionette;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

DofLimits box()
{
    DofLimits l;
    l.axis = {AxisLimit{-1.0, 0.5}, AxisLimit{0.1, 0.3}, AxisLimit{}};
    l.locked[1] = false;
    return l;
}

DofLimits swingTwist()
{
    DofLimits l = box();
    l.mode = LimitMode::SwingTwist;
    l.swingTwist = SwingTwistLimit::aroundAxis({0, -1, 0});
    l.swingTwist.twist = {-30 * kDeg, 50 * kDeg};
    l.swingTwist.swing = {90 * kDeg, 40 * kDeg, 20 * kDeg, 60 * kDeg};
    return l;
}

} // namespace

class TestRangeOfMotion : public QObject
{
    Q_OBJECT

private slots:
    void boxAxisGoesThereAndBack()
    {
        std::vector<Eigen::Vector3d> sweep;
        const Eigen::Vector3d reference(0.2, 0.9, 1.0); // y outside: held at its projection
        QCOMPARE(rangeOfMotionSweep(box(), JointType::Ball, RomAxis::X, 5, reference, &sweep),
                 RomIssue::None);
        QCOMPARE(int(sweep.size()), 9);
        QCOMPARE(sweep.front().x(), -1.0);
        QCOMPARE(sweep[4].x(), 0.5);
        QCOMPARE(sweep.back().x(), -1.0);
        for (int i = 0; i < 9; ++i) {
            QVERIFY(box().contains(sweep[i]));
            QCOMPARE(sweep[i].y(), 0.3);
            QCOMPARE(sweep[i].z(), 1.0);
            if (i > 0 && i < 5)
                QVERIFY(sweep[i].x() > sweep[i - 1].x());
            QCOMPARE(sweep[i].x(), sweep[8 - i].x()); // the way back retraces the way there
        }
        // A free axis sweeps one turn.
        QCOMPARE(rangeOfMotionSweep(box(), JointType::Ball, RomAxis::Z, 3, reference, &sweep),
                 RomIssue::None);
        QCOMPARE(sweep[0].z(), -std::numbers::pi);
        QCOMPARE(sweep[2].z(), std::numbers::pi);
        // A hinge has only X.
        QCOMPARE(rangeOfMotionSweep(box(), JointType::Hinge, RomAxis::X, 3, reference, &sweep),
                 RomIssue::None);
        QCOMPARE(rangeOfMotionSweep(box(), JointType::Hinge, RomAxis::Y, 3, reference, &sweep),
                 RomIssue::NoSuchMotion);
    }

    void swingTwistMotions()
    {
        const DofLimits l = swingTwist();
        const SwingTwistLimit &st = l.swingTwist;
        std::vector<Eigen::Vector3d> sweep;
        for (RomAxis axis : {RomAxis::SwingU, RomAxis::SwingV, RomAxis::Twist}) {
            QCOMPARE(
                rangeOfMotionSweep(l, JointType::Ball, axis, 7, Eigen::Vector3d::Zero(), &sweep),
                RomIssue::None);
            QCOMPARE(int(sweep.size()), 13);
            for (const Eigen::Vector3d &a : sweep)
                QVERIFY(l.contains(a));
            auto parts = [&](const Eigen::Vector3d &a) {
                return st.decompose(Eigen::Quaterniond(ballRotation(a)));
            };
            const SwingTwist first = parts(sweep.front()), top = parts(sweep[6]);
            if (axis == RomAxis::SwingU) {
                QVERIFY(std::abs(first.swing.x() + 20 * kDeg) < 1e-9);
                QVERIFY(std::abs(top.swing.x() - 90 * kDeg) < 1e-9);
                QVERIFY(std::abs(top.swing.y()) < 1e-9);
            } else if (axis == RomAxis::SwingV) {
                QVERIFY(std::abs(first.swing.y() + 60 * kDeg) < 1e-9);
                QVERIFY(std::abs(top.swing.y() - 40 * kDeg) < 1e-9);
            } else {
                QVERIFY(std::abs(first.twist + 30 * kDeg) < 1e-9);
                QVERIFY(std::abs(top.twist - 50 * kDeg) < 1e-9);
                QVERIFY(top.swing.norm() < 1e-9);
            }
        }
        QCOMPARE(
            rangeOfMotionSweep(l, JointType::Ball, RomAxis::X, 3, Eigen::Vector3d::Zero(), &sweep),
            RomIssue::NoSuchMotion);
    }

    void refusals()
    {
        std::vector<Eigen::Vector3d> sweep;
        DofLimits l = box();
        QCOMPARE(
            rangeOfMotionSweep(l, JointType::Ball, RomAxis::X, 1, Eigen::Vector3d::Zero(), &sweep),
            RomIssue::TooFewSteps);
        l.locked[0] = true;
        QCOMPARE(
            rangeOfMotionSweep(l, JointType::Ball, RomAxis::X, 3, Eigen::Vector3d::Zero(), &sweep),
            RomIssue::Locked);
        QCOMPARE(
            rangeOfMotionSweep(l, JointType::Fixed, RomAxis::Y, 3, Eigen::Vector3d::Zero(), &sweep),
            RomIssue::NoSuchMotion);
        QCOMPARE(rangeOfMotionSweep(l, JointType::Ball, RomAxis::Twist, 3, Eigen::Vector3d::Zero(),
                                    &sweep),
                 RomIssue::NoSuchMotion);
        DofLimits st = swingTwist();
        st.swingTwist.twistLocked = true;
        QCOMPARE(rangeOfMotionSweep(st, JointType::Ball, RomAxis::Twist, 3, Eigen::Vector3d::Zero(),
                                    &sweep),
                 RomIssue::Locked);
        QCOMPARE(romAxisFromName("swing-v"), std::optional<RomAxis>(RomAxis::SwingV));
        QVERIFY(!romAxisFromName("w"));
    }
};

QTEST_APPLESS_MAIN(TestRangeOfMotion)
#include "tst_rangeofmotion.moc"
