#include "kinematics/rotation.h"
#include "kinematics/skeleton.h"

#include "kinematicstestutil.h"

#include <QtTest>

#include <cmath>
#include <limits>

using namespace marionette;

Q_DECLARE_METATYPE(marionette::SkeletonDescription)

namespace {

JointDescription joint(const std::string &name, const std::string &parent,
                       const Eigen::Vector3d &offset = Eigen::Vector3d::Zero())
{
    JointDescription j;
    j.name = name;
    j.parent = parent;
    j.offset = offset;
    return j;
}

// A small leg: humanoid_root → sacroiliac → l_hip → l_knee, r_hip → r_knee.
SkeletonDescription leg()
{
    SkeletonDescription d;
    d.joints = {joint("humanoid_root", ""),
                joint("sacroiliac", "humanoid_root", {0, 0.9, 0}),
                joint("l_hip", "sacroiliac", {0.1, -0.05, 0}),
                joint("l_knee", "l_hip", {0, -0.45, 0}),
                joint("r_hip", "sacroiliac", {-0.1, -0.05, 0}),
                joint("r_knee", "r_hip", {0, -0.45, 0})};
    return d;
}

QStringList names(const Skeleton &s)
{
    QStringList out;
    for (const std::string &n : s.names())
        out << QString::fromStdString(n);
    return out;
}

} // namespace

class TestSkeleton : public QObject
{
    Q_OBJECT

private slots:
    void sortedInputKeepsItsOrder()
    {
        std::string error;
        const auto s = Skeleton::build(leg(), &error);
        QVERIFY2(s, error.c_str());
        QCOMPARE(names(*s), QStringList({"humanoid_root", "sacroiliac", "l_hip", "l_knee", "r_hip",
                                         "r_knee"}));
        QCOMPARE(std::vector<int>(s->parents().begin(), s->parents().end()),
                 std::vector<int>({-1, 0, 1, 2, 1, 4}));
        QCOMPARE(s->sourceIndices()[3], 3);
    }

    void unsortedInputIsSortedParentsFirstAndStable()
    {
        SkeletonDescription d;
        const SkeletonDescription l = leg();
        // r_knee, l_knee, r_hip, l_hip, sacroiliac, humanoid_root (children before parents).
        for (int i : {5, 3, 4, 2, 1, 0})
            d.joints.push_back(l.joints[i]);
        std::string error;
        const auto s = Skeleton::build(d, &error);
        QVERIFY2(s, error.c_str());
        for (int i = 0; i < s->jointCount(); ++i)
            QVERIFY(s->parents()[i] < i);
        // r_knee comes first in the description, so its branch (placed with its ancestors) comes
        // before the l_ branch: siblings keep their description order.
        QCOMPARE(names(*s), QStringList({"humanoid_root", "sacroiliac", "r_hip", "r_knee", "l_hip",
                                         "l_knee"}));
        QCOMPARE(s->parents()[s->indexOf("l_knee")], s->indexOf("l_hip"));
        QCOMPARE(s->parents()[s->indexOf("r_hip")], s->indexOf("sacroiliac"));
        // sourceIndices maps back into the description.
        for (int i = 0; i < s->jointCount(); ++i)
            QCOMPARE(d.joints[s->sourceIndices()[i]].name, s->names()[i]);
    }

    void randomTreesBuildParentsFirst()
    {
        std::mt19937_64 rng(5);
        for (int round = 0; round < 20; ++round) {
            const SkeletonDescription d = testsupport::randomDescription(rng, 40);
            std::string error;
            const auto s = Skeleton::build(d, &error);
            QVERIFY2(s, error.c_str());
            QCOMPARE(s->jointCount(), 40);
            for (int i = 0; i < s->jointCount(); ++i) {
                const int p = s->parents()[i];
                QVERIFY(p < i);
                const JointDescription &src = d.joints[s->sourceIndices()[i]];
                QCOMPARE(src.parent, p < 0 ? std::string() : s->names()[p]);
            }
        }
    }

    void invalidDescriptions_data()
    {
        QTest::addColumn<SkeletonDescription>("description");
        QTest::addColumn<int>("issue");
        QTest::addColumn<QString>("jointName");
        QTest::addColumn<QString>("message");

        SkeletonDescription d = leg();
        d.joints[3].name.clear();
        QTest::newRow("empty name") << d << int(SkeletonIssue::EmptyName) << ""
                                    << "joint #3: empty name";

        d = leg();
        d.joints[4].name = "l_hip";
        QTest::newRow("duplicate name") << d << int(SkeletonIssue::DuplicateName) << "l_hip"
                                        << "joint 'l_hip': duplicate name (also joint #2)";

        d = leg();
        d.joints[3].parent = "l_hipp";
        QTest::newRow("unknown parent") << d << int(SkeletonIssue::UnknownParent) << "l_knee"
                                        << "joint 'l_knee': unknown parent 'l_hipp'";

        d = leg();
        d.joints[1].parent = "l_knee"; // sacroiliac → l_knee → l_hip → sacroiliac
        QTest::newRow("cycle") << d << int(SkeletonIssue::Cycle) << "sacroiliac"
                               << "joint 'sacroiliac': cycle in the parent chain (sacroiliac -> "
                                  "l_knee -> l_hip -> sacroiliac)";

        d = leg();
        d.joints[2].parent = "l_hip";
        QTest::newRow("own parent") << d << int(SkeletonIssue::Cycle) << "l_hip"
                                    << "joint 'l_hip': cycle in the parent chain (l_hip -> l_hip)";

        d = leg();
        d.joints[2].offset.y() = std::numeric_limits<double>::quiet_NaN();
        QTest::newRow("NaN offset") << d << int(SkeletonIssue::NotFinite) << "l_hip"
                                    << "joint 'l_hip': offset is not finite";

        d = leg();
        d.joints[2].restRotation.z() = std::numeric_limits<double>::infinity();
        QTest::newRow("infinite rest rotation") << d << int(SkeletonIssue::NotFinite) << "l_hip"
                                                << "joint 'l_hip': rest rotation is not finite";

        d = leg();
        d.joints[3].type = JointType::Hinge;
        d.joints[3].axis = Eigen::Vector3d::Zero();
        QTest::newRow("zero hinge axis") << d << int(SkeletonIssue::ZeroHingeAxis) << "l_knee"
                                         << "joint 'l_knee': hinge axis has zero length";

        d = leg();
        d.joints[3].limits.axis[0] = {0.5, -0.5};
        QTest::newRow("invalid limits")
            << d << int(SkeletonIssue::InvalidLimits) << "l_knee"
            << "joint 'l_knee': invalid limits: axis x: min 28.6479 is greater than max -28.6479 "
               "(degrees)";
    }

    void invalidDescriptions()
    {
        QFETCH(SkeletonDescription, description);
        QFETCH(int, issue);
        QFETCH(QString, jointName);
        QFETCH(QString, message);
        std::string error;
        SkeletonError details;
        QVERIFY(!Skeleton::build(description, &error, &details));
        QCOMPARE(QString::fromStdString(error), message);
        QCOMPARE(int(details.issue), issue);
        QCOMPARE(QString::fromStdString(details.jointName), jointName);
        QCOMPARE(QString::fromStdString(details.message()), message);
        QVERIFY(details.joint >= 0 && details.joint < int(description.joints.size()));
        QCOMPARE(QString::fromStdString(description.joints[details.joint].name), jointName);
        QVERIFY(!Skeleton::build(description, nullptr)); // no crash without error outputs
    }

    void emptySkeletonIsValid()
    {
        std::string error;
        const auto s = Skeleton::build({}, &error);
        QVERIFY(s);
        QVERIFY(s->isEmpty());
        QCOMPARE(s->chainTo(0), std::vector<int>());
    }

    void restLocalMatrixIsOffsetTimesRestRotation()
    {
        SkeletonDescription d = leg();
        d.joints[2].restRotation = {0.1, -0.2, 0.3};
        d.joints[3].type = JointType::Hinge;
        d.joints[3].axis = {0, 0, 3};
        const auto s = Skeleton::build(d, nullptr);
        QVERIFY(s);
        const int hip = s->indexOf("l_hip");
        Eigen::Matrix4d expected = Eigen::Matrix4d::Identity();
        expected.topLeftCorner<3, 3>() = testsupport::eigenBall({0.1, -0.2, 0.3});
        expected.topRightCorner<3, 1>() = Eigen::Vector3d(0.1, -0.05, 0);
        QVERIFY(testsupport::maxDiff(s->restLocalMatrices()[hip], expected) < 1e-15);
        QCOMPARE(s->axes()[s->indexOf("l_knee")], Eigen::Vector3d(0, 0, 1)); // normalised
    }

    void chainAndIndex()
    {
        const auto s = Skeleton::build(leg(), nullptr);
        QVERIFY(s);
        const int knee = s->indexOf("r_knee");
        QCOMPARE(knee, 5);
        QCOMPARE(s->indexOf("nope"), -1);
        QCOMPARE(s->chainTo(knee), std::vector<int>({0, 1, 4, 5}));
        QCOMPARE(s->chainTo(knee, 1), std::vector<int>({1, 4, 5}));
        QCOMPARE(s->chainTo(knee, knee), std::vector<int>({5}));
        QCOMPARE(s->chainTo(knee, s->indexOf("l_hip")), std::vector<int>()); // not an ancestor
        QCOMPARE(s->chainTo(99), std::vector<int>());
        QCOMPARE(s->parent(knee), 4);
    }

    void descriptionRoundTrip()
    {
        std::mt19937_64 rng(3);
        const SkeletonDescription d = testsupport::randomDescription(rng, 30);
        const auto s = Skeleton::build(d, nullptr);
        QVERIFY(s);
        const SkeletonDescription back = s->description();
        const auto again = Skeleton::build(back, nullptr);
        QVERIFY(again);
        QCOMPARE(names(*again), names(*s));
        for (int i = 0; i < s->jointCount(); ++i) {
            const JointDescription &src = d.joints[s->sourceIndices()[i]];
            QCOMPARE(back.joints[i].name, src.name);
            QCOMPARE(back.joints[i].parent, src.parent);
            QCOMPARE(back.joints[i].offset, src.offset);
            QCOMPARE(back.joints[i].restRotation, src.restRotation);
            QCOMPARE(int(back.joints[i].type), int(src.type));
            QVERIFY(back.joints[i].limits == src.limits);
            QCOMPARE(again->sourceIndices()[i], i);
        }
    }
};

QTEST_APPLESS_MAIN(TestSkeleton)
#include "tst_skeleton.moc"
