#include "kinematics/dhchainjob.h"
#include "kinematics/dhtable.h"
#include "kinematics/localtoworldjob.h"
#include "kinematics/skeleton.h"

#include "kinematicstestutil.h"

#include <QtTest>

#include <map>
#include <numbers>
#include <set>

using namespace marionette;
using testsupport::maxDiff;

namespace {

Eigen::Matrix4d dhTransform(const DhTable &table, const std::vector<Eigen::Vector3d> &angles)
{
    const std::vector<double> q = table.jointValues(angles);
    Eigen::Matrix4d t;
    DhChainJob job;
    job.links = table.links;
    job.q = q;
    job.transform = &t;
    if (!job.run())
        return Eigen::Matrix4d::Zero();
    return t;
}

std::vector<Eigen::Matrix4d> treeWorld(const Skeleton &s,
                                       const std::vector<Eigen::Vector3d> &angles)
{
    std::vector<Eigen::Matrix4d> world(s.jointCount());
    LocalToWorldJob job;
    job.skeleton = &s;
    job.angles = angles;
    job.world = world;
    job.run();
    return world;
}

std::vector<int> leaves(const Skeleton &s)
{
    std::vector<bool> hasChild(s.jointCount(), false);
    for (int i = 0; i < s.jointCount(); ++i)
        if (s.parents()[i] >= 0)
            hasChild[s.parents()[i]] = true;
    std::vector<int> out;
    for (int i = 0; i < s.jointCount(); ++i)
        if (!hasChild[i])
            out.push_back(i);
    return out;
}

JointDescription joint(const std::string &name, const std::string &parent, JointType type,
                       const Eigen::Vector3d &offset, const Eigen::Vector3d &rest,
                       const Eigen::Vector3d &axis = Eigen::Vector3d::UnitX())
{
    JointDescription j;
    j.name = name;
    j.parent = parent;
    j.type = type;
    j.offset = offset;
    j.restRotation = rest;
    j.axis = axis;
    return j;
}

} // namespace

class TestDhTable : public QObject
{
    Q_OBJECT

private slots:
    void dhEqualsTreeFkForRandomPoses_data()
    {
        QTest::addColumn<double>("ballShare");
        QTest::addColumn<double>("hingeShare");
        QTest::addColumn<bool>("restRotations");
        QTest::newRow("ball joints, no rest rotation") << 1.0 << 0.0 << false;
        QTest::newRow("ball joints with rest rotations") << 1.0 << 0.0 << true;
        QTest::newRow("hinges about arbitrary axes") << 0.0 << 1.0 << true;
        QTest::newRow("ball, hinge and fixed") << 0.5 << 0.3 << true;
    }

    void dhEqualsTreeFkForRandomPoses()
    {
        QFETCH(double, ballShare);
        QFETCH(double, hingeShare);
        QFETCH(bool, restRotations);
        std::mt19937_64 rng(17);
        testsupport::RandomSkeletonOptions o;
        o.ballShare = ballShare;
        o.hingeShare = hingeShare;
        o.restRotations = restRotations;
        for (int round = 0; round < 10; ++round) {
            const auto s = Skeleton::build(testsupport::randomDescription(rng, 25, o), nullptr);
            QVERIFY(s);
            for (int pose = 0; pose < 10; ++pose) {
                const auto angles = testsupport::randomAngles(rng, 25, std::numbers::pi);
                const auto world = treeWorld(*s, angles);
                for (int leaf : leaves(*s)) {
                    std::string error;
                    const auto table = DhTable::fromSkeletonChain(*s, leaf, -1, &error);
                    QVERIFY2(table, error.c_str());
                    const double diff = maxDiff(dhTransform(*table, angles), world[leaf]);
                    QVERIFY2(diff < 1e-9,
                             qPrintable(QStringLiteral("leaf %1: %2").arg(leaf).arg(diff)));
                }
            }
        }
    }

    void subChainIsRelativeToChainRootParent()
    {
        std::mt19937_64 rng(21);
        testsupport::RandomSkeletonOptions o;
        o.chain = true;
        const auto s = Skeleton::build(testsupport::randomDescription(rng, 12, o), nullptr);
        QVERIFY(s);
        const auto angles = testsupport::randomAngles(rng, 12, 3.0);
        const auto world = treeWorld(*s, angles);
        for (int root : {1, 5, 11}) {
            const auto table = DhTable::fromSkeletonChain(*s, 11, root);
            QVERIFY(table);
            QCOMPARE(table->chain.front(), root);
            QCOMPARE(table->chain.back(), 11);
            const Eigen::Matrix4d expected = world[s->parent(root)].inverse() * world[11];
            QVERIFY(maxDiff(dhTransform(*table, angles), expected) < 1e-9);
        }
    }

    void specialRestRotationsAndAxes()
    {
        // Rest rotations where the Z-X-Z split degenerates (about z only, half turns about x),
        // hinges along ±z, ±x and arbitrary axes, offsets on every axis.
        SkeletonDescription d;
        d.joints = {
            joint("a", "", JointType::Ball, {0.1, 0.2, 0.3}, {0, 0, 0.7}),
            joint("b", "a", JointType::Hinge, {0, -0.4, 0}, {std::numbers::pi, 0, 0}, {0, 0, 1}),
            joint("c", "b", JointType::Hinge, {0.2, 0, -0.1}, {0, 0, 0}, {0, 0, -1}),
            joint("d", "c", JointType::Ball, {0, 0, 0}, {0, std::numbers::pi / 2, 0}),
            joint("e", "d", JointType::Hinge, {0.05, 0.05, 0.05}, {0.3, -0.2, 0.1}, {-1, 0, 0}),
            joint("f", "e", JointType::Fixed, {0, 0.1, 0}, {1, 2, 3}),
            joint("g", "f", JointType::Hinge, {0, 0, 0.2}, {0, 0, 0}, {1, 1, 1}),
        };
        const auto s = Skeleton::build(d, nullptr);
        QVERIFY(s);
        std::mt19937_64 rng(3);
        for (int pose = 0; pose < 50; ++pose) {
            const auto angles = testsupport::randomAngles(rng, 7, std::numbers::pi);
            const auto world = treeWorld(*s, angles);
            const auto table = DhTable::fromSkeletonChain(*s, 6);
            QVERIFY(table);
            QVERIFY(maxDiff(dhTransform(*table, angles), world[6]) < 1e-9);
        }
    }

    void everyDofDrivesExactlyOneLink()
    {
        std::mt19937_64 rng(5);
        testsupport::RandomSkeletonOptions o;
        o.chain = true;
        o.ballShare = 0.5;
        o.hingeShare = 0.3;
        const auto s = Skeleton::build(testsupport::randomDescription(rng, 15, o), nullptr);
        QVERIFY(s);
        const auto table = DhTable::fromSkeletonChain(*s, 14);
        QVERIFY(table);
        QCOMPARE(table->links.size(), table->sources.size());
        std::map<std::pair<int, int>, int> uses;
        int expectedDofs = 0;
        for (int j : table->chain)
            expectedDofs += degreesOfFreedom(s->types()[j]);
        for (std::size_t i = 0; i < table->links.size(); ++i) {
            const DhLinkSource &src = table->sources[i];
            if (src.isFixed())
                continue;
            QCOMPARE(int(table->links[i].type), int(DhJointType::Revolute));
            QVERIFY(src.axis < degreesOfFreedom(s->types()[src.joint]));
            ++uses[{src.joint, src.axis}];
        }
        QCOMPARE(int(uses.size()), expectedDofs);
        for (const auto &[key, count] : uses)
            QCOMPARE(count, 1);
        // Moving one pose angle changes only its link's q.
        std::vector<Eigen::Vector3d> angles(15, Eigen::Vector3d::Zero());
        const int j = table->chain[3];
        angles[j][0] = 0.5;
        const std::vector<double> q = table->jointValues(angles);
        for (std::size_t i = 0; i < q.size(); ++i) {
            const bool driven = table->sources[i] == DhLinkSource{j, 0};
            QCOMPARE(q[i], driven && degreesOfFreedom(s->types()[j]) > 0 ? 0.5 : 0.0);
        }
    }

    void invalidChains()
    {
        std::mt19937_64 rng(6);
        testsupport::RandomSkeletonOptions o;
        o.shuffle = false;
        SkeletonDescription d = testsupport::randomDescription(rng, 4, o);
        d.joints[1].parent = "j0";
        d.joints[2].parent = "j0";
        d.joints[3].parent = "j1";
        const auto s = Skeleton::build(d, nullptr);
        QVERIFY(s);
        std::string error;
        QVERIFY(!DhTable::fromSkeletonChain(*s, 4, -1, &error));
        QCOMPARE(QString::fromStdString(error),
                 QStringLiteral("DH table: end joint index 4 is out of range"));
        QVERIFY(!DhTable::fromSkeletonChain(*s, 3, 2, &error));
        QCOMPARE(QString::fromStdString(error),
                 QStringLiteral("DH table: joint 'j2' is not an ancestor of 'j3'"));
        QVERIFY(!DhTable::fromSkeletonChain(*s, 3, 9, &error));
        QVERIFY(DhTable::fromSkeletonChain(*s, 3, 3, &error)); // a one-joint chain
    }
};

QTEST_APPLESS_MAIN(TestDhTable)
#include "tst_dhtable.moc"
