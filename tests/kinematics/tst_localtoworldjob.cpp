#include "kinematics/localtoworldjob.h"
#include "kinematics/skeleton.h"

#include "allocationcounter.h"
#include "kinematicstestutil.h"

#include <QtTest>

#include <numbers>

using namespace marionette;
using testsupport::maxDiff;

namespace {

// Reorders the naive reference (description order) into skeleton order.
std::vector<Eigen::Matrix4d> referenceInSkeletonOrder(const Skeleton &s,
                                                      const SkeletonDescription &d,
                                                      const std::vector<Eigen::Vector3d> &angles,
                                                      const Eigen::Matrix4d &root)
{
    std::vector<Eigen::Vector3d> byDescription(d.joints.size());
    for (int i = 0; i < s.jointCount(); ++i)
        byDescription[s.sourceIndices()[i]] = angles[i];
    const std::vector<Eigen::Matrix4d> ref = testsupport::naiveWorld(d, byDescription, root);
    std::vector<Eigen::Matrix4d> out(s.jointCount());
    for (int i = 0; i < s.jointCount(); ++i)
        out[i] = ref[s.sourceIndices()[i]];
    return out;
}

} // namespace

class TestLocalToWorldJob : public QObject
{
    Q_OBJECT

private slots:
    void invalidInputs_data()
    {
        QTest::addColumn<int>("variant");
        QTest::addColumn<QString>("message");
        QTest::newRow("no skeleton") << 0 << "LocalToWorldJob: no skeleton";
        QTest::newRow("angles too short")
            << 1 << "LocalToWorldJob: angles must be empty (rest pose) or one per joint";
        QTest::newRow("angles too long")
            << 2 << "LocalToWorldJob: angles must be empty (rest pose) or one per joint";
        QTest::newRow("world too short")
            << 3 << "LocalToWorldJob: world must hold one matrix per joint";
        QTest::newRow("world missing")
            << 4 << "LocalToWorldJob: world must hold one matrix per joint";
    }

    void invalidInputs()
    {
        QFETCH(int, variant);
        QFETCH(QString, message);
        std::mt19937_64 rng(1);
        const auto s = Skeleton::build(testsupport::randomDescription(rng, 5), nullptr);
        QVERIFY(s);
        std::vector<Eigen::Vector3d> angles(6, Eigen::Vector3d::Constant(0.1));
        std::vector<Eigen::Matrix4d> world(5, Eigen::Matrix4d::Constant(7.0));
        LocalToWorldJob job;
        job.skeleton = &*s;
        job.angles = std::span(angles).first(5);
        job.world = world;
        QVERIFY(job.validate());
        switch (variant) {
        case 0:
            job.skeleton = nullptr;
            break;
        case 1:
            job.angles = std::span(angles).first(4);
            break;
        case 2:
            job.angles = angles;
            break;
        case 3:
            job.world = std::span(world).first(4);
            break;
        case 4:
            job.world = {};
            break;
        }
        std::string error;
        QVERIFY(!job.validate(&error));
        QCOMPARE(QString::fromStdString(error), message);
        QVERIFY(!job.run());
        for (const Eigen::Matrix4d &w : world)
            QCOMPARE(w, Eigen::Matrix4d::Constant(7.0)); // untouched
    }

    void matchesNaiveRecursiveReference_data()
    {
        QTest::addColumn<int>("joints");
        QTest::addColumn<double>("angleRange");
        QTest::newRow("5 joints") << 5 << 3.2;
        QTest::newRow("31 joints") << 31 << 3.2;
        QTest::newRow("146 joints (several sin/cos blocks)") << 146 << 3.2;
        QTest::newRow("large angles") << 40 << 50.0;
    }

    void matchesNaiveRecursiveReference()
    {
        QFETCH(int, joints);
        QFETCH(double, angleRange);
        std::mt19937_64 rng(joints);
        for (int round = 0; round < 20; ++round) {
            const SkeletonDescription d = testsupport::randomDescription(rng, joints);
            const auto s = Skeleton::build(d, nullptr);
            QVERIFY(s);
            const std::vector<Eigen::Vector3d> angles =
                testsupport::randomAngles(rng, joints, angleRange);
            Eigen::Matrix4d root = Eigen::Matrix4d::Identity();
            root.topLeftCorner<3, 3>() = testsupport::eigenBall({0.3, 1.0, -2.0});
            root.topRightCorner<3, 1>() = Eigen::Vector3d(1, 2, -3);
            std::vector<Eigen::Matrix4d> world(joints);
            LocalToWorldJob job;
            job.skeleton = &*s;
            job.angles = angles;
            job.root = root;
            job.world = world;
            QVERIFY(job.run());
            const auto ref = referenceInSkeletonOrder(*s, d, angles, root);
            for (int i = 0; i < joints; ++i)
                QVERIFY2(maxDiff(world[i], ref[i]) < 1e-12,
                         qPrintable(
                             QStringLiteral("joint %1: %2").arg(i).arg(maxDiff(world[i], ref[i]))));
        }
    }

    void columnFormEqualsPaperRowForm()
    {
        // The paper: W = L · W_parent with row vectors, L as in equations (1) and (2) (offset in
        // the bottom row). Ours: W = W_parent · L with column vectors. They are transposes.
        std::mt19937_64 rng(99);
        testsupport::RandomSkeletonOptions o;
        o.ballShare = 1.0;
        o.restRotations = false; // the paper's L has no separate rest rotation
        o.chain = true;
        o.shuffle = false;
        const SkeletonDescription d = testsupport::randomDescription(rng, 6, o);
        const auto s = Skeleton::build(d, nullptr);
        QVERIFY(s);
        const auto angles = testsupport::randomAngles(rng, 6, 3.0);
        std::vector<Eigen::Matrix4d> world(6);
        LocalToWorldJob job;
        job.skeleton = &*s;
        job.angles = angles;
        job.world = world;
        QVERIFY(job.run());
        Eigen::Matrix4d rowWorld = Eigen::Matrix4d::Identity();
        for (int i = 0; i < 6; ++i) {
            const double Sx = std::sin(angles[i].x()), Cx = std::cos(angles[i].x());
            const double Sy = std::sin(angles[i].y()), Cy = std::cos(angles[i].y());
            const double Sz = std::sin(angles[i].z()), Cz = std::cos(angles[i].z());
            const Eigen::Vector3d t = d.joints[i].offset;
            Eigen::Matrix4d l;             // equation (2), typo in entry (2,1) fixed
            l << Cy * Cz, Cy * Sz, -Sy, 0, //
                Sx * Sy * Cz - Cx * Sz, Sx * Sy * Sz + Cx * Cz, Sx * Cy, 0, //
                Cx * Sy * Cz + Sx * Sz, Cx * Sy * Sz - Sx * Cz, Cx * Cy, 0, //
                t.x(), t.y(), t.z(), 1;
            rowWorld = l * rowWorld;
            QVERIFY(maxDiff(world[i], rowWorld.transpose()) < 1e-12);
        }
    }

    void emptyAnglesMeanRestPose()
    {
        std::mt19937_64 rng(4);
        const SkeletonDescription d = testsupport::randomDescription(rng, 50);
        const auto s = Skeleton::build(d, nullptr);
        QVERIFY(s);
        std::vector<Eigen::Matrix4d> rest(50), zero(50);
        const std::vector<Eigen::Vector3d> zeros(50, Eigen::Vector3d::Zero());
        LocalToWorldJob job;
        job.skeleton = &*s;
        job.world = rest;
        QVERIFY(job.run());
        job.angles = zeros;
        job.world = zero;
        QVERIFY(job.run());
        const auto ref = referenceInSkeletonOrder(*s, d, zeros, Eigen::Matrix4d::Identity());
        for (int i = 0; i < 50; ++i) {
            QVERIFY(maxDiff(rest[i], zero[i]) < 1e-15);
            QVERIFY(maxDiff(rest[i], ref[i]) < 1e-12);
        }
    }

    void inverseBindMatricesUndoRestPose()
    {
        std::mt19937_64 rng(8);
        const auto s = Skeleton::build(testsupport::randomDescription(rng, 60), nullptr);
        QVERIFY(s);
        std::vector<Eigen::Matrix4d> rest(60), inverseBind(60);
        LocalToWorldJob job;
        job.skeleton = &*s;
        job.world = rest;
        QVERIFY(job.run());
        QVERIFY(computeInverseBindMatrices(*s, inverseBind));
        for (int i = 0; i < 60; ++i) {
            QVERIFY(maxDiff(rest[i] * inverseBind[i], Eigen::Matrix4d::Identity()) < 1e-12);
            QVERIFY(maxDiff(inverseBind[i], rest[i].inverse()) < 1e-12);
        }
        std::string error;
        QVERIFY(!computeInverseBindMatrices(*s, std::span(inverseBind).first(59), &error));
        QCOMPARE(QString::fromStdString(error),
                 QStringLiteral("LocalToWorldJob: world must hold one matrix per joint"));
    }

    void runDoesNotAllocate()
    {
        std::mt19937_64 rng(2);
        const auto s = Skeleton::build(testsupport::randomDescription(rng, 100), nullptr);
        QVERIFY(s);
        const auto angles = testsupport::randomAngles(rng, 100, 3.0);
        std::vector<Eigen::Matrix4d> world(100);
        LocalToWorldJob job;
        job.skeleton = &*s;
        job.angles = angles;
        job.world = world;
        QCOMPARE(testsupport::allocationsDuring([&] { QVERIFY(job.run()); }), 0L);
        // The counter itself works (or the assertion above proves nothing).
        QVERIFY(testsupport::allocationsDuring([] {
                    int *volatile p = new int(1);
                    delete p;
                }) > 0);
    }
};

QTEST_APPLESS_MAIN(TestLocalToWorldJob)
#include "tst_localtoworldjob.moc"
