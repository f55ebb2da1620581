// The reach envelope: effector points of random legal poses of the chain (against an
// independent FK of the same draws), within the chain's stretched length, repeatable by seed,
// no allocation; and the voxel hull (volume of a sampled ball and of a hollow shell, closed
// surface).

#include "kinematics/localtoworldjob.h"
#include "kinematics/randompose.h"
#include "kinematics/reachjob.h"
#include "kinematics/voxelhull.h"

#include "allocationcounter.h"
#include "humanarm.h"
#include "kinematicstestutil.h"

#include <QtTest>

#include <map>
#include <numbers>

using namespace marionette;

class TestReachJob : public QObject
{
    Q_OBJECT

private slots:
    void pointsAreLegalPosesOfTheChain()
    {
        const auto s = Skeleton::build(testsupport::humanArm(true), nullptr);
        QVERIFY(s);
        const int n = s->jointCount();
        const int fingertip = s->indexOf("fingertip");
        std::vector<Eigen::Vector3d> angles(n, Eigen::Vector3d::Zero()), points(2000);
        angles[0] = {0.2, 0.1, -0.1}; // the chest, held
        std::vector<Eigen::Matrix4d> world(n);
        std::vector<int> chain(n);
        ReachJob job;
        job.skeleton = &*s;
        job.endEffector = fingertip;
        job.chainLength = 7;
        job.seed = 5;
        job.angles = angles;
        job.world = world;
        job.chain = chain;
        job.points = points;
        std::string error;
        QVERIFY2(job.validate(&error), error.c_str());
        QCOMPARE(testsupport::allocationsDuring([&] { QVERIFY(job.run()); }), 0L);
        QCOMPARE(angles[0], Eigen::Vector3d(0.2, 0.1, -0.1));

        // The same draws, by hand: RandomPose with the seed, joint by joint down the chain,
        // then a whole-skeleton FK.
        RandomPose random(5);
        std::vector<Eigen::Vector3d> pose(n, Eigen::Vector3d::Zero());
        pose[0] = {0.2, 0.1, -0.1};
        const int order[] = {1, 2, 3, 4, 5, 6, 7};
        std::vector<Eigen::Matrix4d> w(n);
        const Eigen::Vector3d pivot = [&] {
            LocalToWorldJob fk;
            fk.skeleton = &*s;
            fk.angles = pose;
            fk.world = w;
            fk.run();
            return Eigen::Vector3d(w[1].topRightCorner<3, 1>());
        }();
        for (std::size_t i = 0; i < points.size(); ++i) {
            for (int j : order)
                pose[j] = random.jointAngles(s->limits()[j], s->types()[j]);
            LocalToWorldJob fk;
            fk.skeleton = &*s;
            fk.angles = pose;
            fk.world = w;
            fk.run();
            QVERIFY((w[fingertip].topRightCorner<3, 1>() - points[i]).norm() < 1e-12);
            QVERIFY((points[i] - pivot).norm() <= 0.82 + 1e-9); // the arm's stretched length
        }
        // Another seed, other points; the same seed, the same points.
        std::vector<Eigen::Vector3d> again(2000);
        job.points = again;
        QVERIFY(job.run());
        QCOMPARE(again, points);
        job.seed = 6;
        QVERIFY(job.run());
        QVERIFY(again != points);
    }

    void invalidInputs()
    {
        const auto s = Skeleton::build(testsupport::humanArm(), nullptr);
        std::vector<Eigen::Vector3d> angles(s->jointCount()), points(3);
        std::vector<Eigen::Matrix4d> world(s->jointCount());
        std::vector<int> chain(s->jointCount());
        ReachJob job;
        std::string error;
        QVERIFY(!job.validate(&error));
        QCOMPARE(QString::fromStdString(error), QString("ReachJob: no skeleton"));
        job.skeleton = &*s;
        job.angles = angles;
        job.world = world;
        job.chain = std::span(chain).first(2);
        job.points = points;
        job.endEffector = 1;
        QVERIFY(!job.validate(&error));
        QCOMPARE(QString::fromStdString(error),
                 QString("ReachJob: angles, world and chain must hold one entry per joint"));
        job.chain = chain;
        job.endEffector = 42;
        QVERIFY(!job.validate(&error));
        QCOMPARE(QString::fromStdString(error),
                 QString("ReachJob: end effector index out of range"));
        job.endEffector = 1;
        angles[3].x() = std::nan("");
        QVERIFY(!job.validate(&error));
        QCOMPARE(QString::fromStdString(error), QString("ReachJob: angles must be finite"));
        QVERIFY(!job.run());
    }

    void voxelHullVolume()
    {
        // Points filling a ball of radius 1: the hull's volume approaches 4π/3 as the voxels
        // shrink (the voxels straddling the sphere add a shell about one voxel thick).
        std::mt19937_64 rng(2);
        std::vector<Eigen::Vector3d> ball, shell;
        while (ball.size() < 200000) {
            const Eigen::Vector3d p = testsupport::randomVector(rng, -1, 1);
            if (p.norm() <= 1.0)
                ball.push_back(p);
        }
        for (int i = 0; i < 100000; ++i)
            shell.push_back(testsupport::randomUnit(rng));
        const double exact = 4.0 / 3.0 * std::numbers::pi;
        const VoxelHull filled = voxelHull(ball, 0.05);
        QVERIFY2(std::abs(filled.volume() - exact) < 0.15 * exact,
                 qPrintable(QString::number(filled.volume())));
        QVERIFY(filled.volume() > 0.9 * exact);
        // A hollow shell of points encloses the same ball: the cavity is filled.
        const VoxelHull hollow = voxelHull(shell, 0.05);
        QVERIFY2(std::abs(hollow.volume() - filled.volume()) < 0.1 * exact,
                 qPrintable(QString("%1 vs %2").arg(hollow.volume()).arg(filled.volume())));
        // The surface is closed: every edge belongs to exactly two squares of it... or four
        // where voxels touch along an edge; in any case an even number.
        std::map<std::array<long long, 6>, int> edges;
        auto key = [&](const Eigen::Vector3d &a, const Eigen::Vector3d &b) {
            auto grid = [&](const Eigen::Vector3d &p) {
                const Eigen::Vector3d g = (p - hollow.origin) / hollow.voxelSize;
                return std::array<long long, 3>{std::llround(g.x()), std::llround(g.y()),
                                                std::llround(g.z())};
            };
            std::array<long long, 3> ga = grid(a), gb = grid(b);
            if (gb < ga)
                std::swap(ga, gb);
            return std::array<long long, 6>{ga[0], ga[1], ga[2], gb[0], gb[1], gb[2]};
        };
        const auto faces = hollow.surface();
        QVERIFY(!faces.empty());
        for (const auto &f : faces)
            for (int k = 0; k < 4; ++k)
                ++edges[key(f[k], f[(k + 1) % 4])];
        for (const auto &[edge, count] : edges)
            QVERIFY(count % 2 == 0);
        // A grid that would be too big gets coarser voxels.
        const VoxelHull coarse = voxelHull(ball, 1e-4, 1 << 20);
        QVERIFY(coarse.voxelSize > 1e-4);
        QVERIFY((long long)coarse.dims.x() * coarse.dims.y() * coarse.dims.z() <= (1 << 20));
        QCOMPARE(voxelHull({}, 0.1).solidCount, 0);
    }
};

QTEST_APPLESS_MAIN(TestReachJob)
#include "tst_reachjob.moc"
