#include "kinematics/pose.h"
#include "kinematics/skeleton.h"

#include "kinematicstestutil.h"

#include <QtTest>

using namespace marionette;

class TestPose : public QObject
{
    Q_OBJECT

private:
    static Skeleton threeTypes()
    {
        SkeletonDescription d;
        JointDescription ball;
        ball.name = "ball";
        ball.limits.axis[0] = {-0.5, 0.5};
        ball.limits.axis[1] = {-0.1, 0.2};
        ball.limits.axis[2] = {0.0, 1.0};
        JointDescription hinge;
        hinge.name = "hinge";
        hinge.parent = "ball";
        hinge.type = JointType::Hinge;
        hinge.axis = {0, 1, 0};
        hinge.offset = {0, 0.3, 0};
        hinge.limits.axis[0] = {0.0, 2.0};
        hinge.limits.axis[1] = {0.0, 0.0}; // unused by a hinge: must not clamp
        JointDescription fixed;
        fixed.name = "fixed";
        fixed.parent = "hinge";
        fixed.type = JointType::Fixed;
        fixed.limits.axis[0] = {0.0, 0.0}; // ignored: fixed joints have no DOF
        d.joints = {ball, hinge, fixed};
        return *Skeleton::build(d, nullptr);
    }

private slots:
    void restPoseIsZero()
    {
        const Skeleton s = threeTypes();
        const Pose p = Pose::rest(s);
        QCOMPARE(int(p.angles.size()), 3);
        for (const Eigen::Vector3d &a : p.angles)
            QCOMPARE(a, Eigen::Vector3d::Zero());
    }

    void clampOnlyUsedAxes()
    {
        const Skeleton s = threeTypes();
        Pose p;
        p.angles = {{1.0, -1.0, 0.5}, {3.0, 5.0, 5.0}, {7.0, 7.0, 7.0}};
        std::vector<int> clamped;
        QCOMPARE(clampToLimits(s, p, &clamped), 2);
        QCOMPARE(clamped, std::vector<int>({0, 1}));
        QCOMPARE(p.angles[0], Eigen::Vector3d(0.5, -0.1, 0.5));
        QCOMPARE(p.angles[1], Eigen::Vector3d(2.0, 5.0, 5.0));
        QCOMPARE(p.angles[2], Eigen::Vector3d(7.0, 7.0, 7.0));
        // Clamping again changes nothing.
        clamped.clear();
        QCOMPARE(clampToLimits(s, p, &clamped), 0);
        QVERIFY(clamped.empty());
    }

    void localMatrixMatchesComposition()
    {
        std::mt19937_64 rng(23);
        const SkeletonDescription d = testsupport::randomDescription(rng, 30);
        const auto s = Skeleton::build(d, nullptr);
        QVERIFY(s);
        for (int i = 0; i < s->jointCount(); ++i) {
            const JointDescription &j = d.joints[s->sourceIndices()[i]];
            const Eigen::Vector3d a = testsupport::randomVector(rng, -3, 3);
            Eigen::Matrix4d ref = Eigen::Matrix4d::Identity();
            Eigen::Matrix3d pose = Eigen::Matrix3d::Identity();
            if (j.type == JointType::Ball)
                pose = testsupport::eigenBall(a);
            else if (j.type == JointType::Hinge)
                pose = Eigen::AngleAxisd(a.x(), j.axis.normalized()).toRotationMatrix();
            ref.topLeftCorner<3, 3>() = testsupport::eigenBall(j.restRotation) * pose;
            ref.topRightCorner<3, 1>() = j.offset;
            QVERIFY(testsupport::maxDiff(localMatrix(*s, i, a), ref) < 1e-14);
            // The model layer's part-wise form must agree with the skeleton's.
            QVERIFY(
                testsupport::maxDiff(jointLocalMatrix(j.offset, j.restRotation, j.type, j.axis, a),
                                     ref) < 1e-14);
        }
    }
};

QTEST_APPLESS_MAIN(TestPose)
#include "tst_pose.moc"
