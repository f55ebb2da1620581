// The SKEL.json reader on its own (the CLI tests cover it through the binary).

#include "cli/skeletonjson.h"

#include "kinematics/rotation.h"

#include <QtTest>

#include <numbers>

using namespace marionette;

class TestSkeletonJson : public QObject
{
    Q_OBJECT

private slots:
    void defaultsAndUnits()
    {
        const QByteArray text = R"({"joints": [
            {"name": "root"},
            {"name": "knee", "parent": "root", "type": "hinge", "axis": [0, 0, 2],
             "offset": [0.1, -0.4, 0.05], "rest_rotation_deg": [90, 0, -45],
             "limits_deg": {"x": [-150, 0]}, "comment": "unknown keys are ignored"}]})";
        SkeletonDescription d;
        QString error;
        QVERIFY2(skeletonjson::parse(QJsonDocument::fromJson(text), &d, &error), qPrintable(error));
        QCOMPARE(int(d.joints.size()), 2);
        const JointDescription &root = d.joints[0];
        QVERIFY(root.parent.empty());
        QCOMPARE(int(root.type), int(JointType::Ball));
        QCOMPARE(root.offset, Eigen::Vector3d::Zero().eval());
        QVERIFY(root.limits.isFree());
        const JointDescription &knee = d.joints[1];
        QCOMPARE(knee.parent, std::string("root"));
        QCOMPARE(int(knee.type), int(JointType::Hinge));
        QCOMPARE(knee.offset, Eigen::Vector3d(0.1, -0.4, 0.05));
        QCOMPARE(knee.restRotation,
                 Eigen::Vector3d(std::numbers::pi / 2, 0, -std::numbers::pi / 4));
        QCOMPARE(knee.limits.axis[0].min, degreesToRadians(-150));
        QCOMPARE(knee.limits.axis[0].max, 0.0);
        QVERIFY(knee.limits.axis[1].isFree());
        const auto s = skeletonjson::build(d, &error);
        QVERIFY(s);
        QCOMPARE(s->axes()[1], Eigen::Vector3d(0, 0, 1));
    }

    void writeThenParseRoundTrips()
    {
        SkeletonDescription d;
        JointDescription a;
        a.name = "a";
        a.offset = {1, 2, 3};
        a.restRotation = {0.1, 0.2, 0.3};
        a.limits.axis[2] = {-0.5, 0.25};
        JointDescription b;
        b.name = "b";
        b.parent = "a";
        b.type = JointType::Hinge;
        b.axis = {0, 1, 0};
        d.joints = {a, b};
        SkeletonDescription back;
        QString error;
        QVERIFY(skeletonjson::parse(skeletonjson::write(d), &back, &error));
        QCOMPARE(back.joints.size(), d.joints.size());
        for (std::size_t i = 0; i < d.joints.size(); ++i) {
            QCOMPARE(back.joints[i].name, d.joints[i].name);
            QCOMPARE(back.joints[i].parent, d.joints[i].parent);
            QVERIFY((back.joints[i].offset - d.joints[i].offset).norm() < 1e-15);
            QVERIFY((back.joints[i].restRotation - d.joints[i].restRotation).norm() < 1e-15);
            QCOMPARE(int(back.joints[i].type), int(d.joints[i].type));
            for (int k = 0; k < 3; ++k) {
                QVERIFY(std::abs(back.joints[i].limits.axis[k].min -
                                 d.joints[i].limits.axis[k].min) < 1e-15);
                QVERIFY(std::abs(back.joints[i].limits.axis[k].max -
                                 d.joints[i].limits.axis[k].max) < 1e-15);
            }
        }
    }

    void buildErrorsNameTheJoint()
    {
        SkeletonDescription d;
        JointDescription a;
        a.name = "l_knee";
        a.parent = "l_hipp";
        d.joints = {a};
        QString error;
        QVERIFY(!skeletonjson::build(d, &error));
        QCOMPARE(error, QStringLiteral("joint 'l_knee': unknown parent 'l_hipp'"));
    }
};

QTEST_APPLESS_MAIN(TestSkeletonJson)
#include "tst_skeletonjson.moc"
