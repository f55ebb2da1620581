#include "kinematics/randompose.h"
#include "kinematics/skeleton.h"

#include "allocationcounter.h"

#include <QtTest>

#include <cmath>
#include <numbers>

using namespace marionette;

namespace {

// Ball with three different limits, a hinge, a fixed joint and a free ball.
Skeleton testSkeleton()
{
    SkeletonDescription d;
    JointDescription a;
    a.name = "limited";
    a.limits.axis[0] = {-0.5, 1.5};
    a.limits.axis[1] = {0.1, 0.2};
    a.limits.axis[2] = {-3.0, -2.0};
    JointDescription h;
    h.name = "hinge";
    h.parent = "limited";
    h.type = JointType::Hinge;
    h.limits.axis[0] = {0.0, 2.4};
    JointDescription f;
    f.name = "fixed";
    f.parent = "hinge";
    f.type = JointType::Fixed;
    JointDescription free;
    free.name = "free";
    free.parent = "fixed";
    d.joints = {a, h, f, free};
    return *Skeleton::build(d, nullptr);
}

} // namespace

class TestRandomPose : public QObject
{
    Q_OBJECT

private slots:
    void withinLimitsAndUnusedAxesZero()
    {
        const Skeleton s = testSkeleton();
        RandomPose random(123);
        for (int i = 0; i < 5000; ++i) {
            const Pose p = random.generate(s);
            QCOMPARE(int(p.angles.size()), 4);
            for (int j = 0; j < 4; ++j)
                QVERIFY(s.limits()[j].contains(p.angles[j]));
            QCOMPARE(p.angles[1].y(), 0.0); // hinge uses x only
            QCOMPARE(p.angles[1].z(), 0.0);
            QCOMPARE(p.angles[2], Eigen::Vector3d::Zero().eval()); // fixed
            for (int k = 0; k < 3; ++k)                            // free axes: one turn, [-π, π]
                QVERIFY(std::abs(p.angles[3][k]) <= std::numbers::pi);
        }
    }

    void seedDeterminesSequence()
    {
        const Skeleton s = testSkeleton();
        RandomPose a(7), b(7), c(8);
        for (int i = 0; i < 10; ++i) {
            const Pose pa = a.generate(s), pb = b.generate(s), pc = c.generate(s);
            QCOMPARE(pa.angles, pb.angles);
            QVERIFY(pa.angles != pc.angles);
        }
        // Successive poses of one generator differ.
        RandomPose d(7);
        QVERIFY(d.generate(s).angles != d.generate(s).angles);
    }

    void roughlyUniformPerAxis()
    {
        // Mean (a+b)/2 and variance (b-a)²/12 per axis, within 5 standard errors; and a
        // 10-bin histogram with every bin within 5σ of N/10.
        const Skeleton s = testSkeleton();
        RandomPose random(2024);
        constexpr int n = 40000;
        struct Axis
        {
            int joint, k;
            double lo, hi;
        };
        const std::vector<Axis> axes = {{0, 0, -0.5, 1.5},
                                        {0, 1, 0.1, 0.2},
                                        {0, 2, -3.0, -2.0},
                                        {1, 0, 0.0, 2.4},
                                        {3, 1, -std::numbers::pi, std::numbers::pi}};
        std::vector<std::vector<double>> samples(axes.size());
        for (int i = 0; i < n; ++i) {
            const Pose p = random.generate(s);
            for (std::size_t a = 0; a < axes.size(); ++a)
                samples[a].push_back(p.angles[axes[a].joint][axes[a].k]);
        }
        for (std::size_t a = 0; a < axes.size(); ++a) {
            const double lo = axes[a].lo, hi = axes[a].hi, w = hi - lo;
            double mean = 0, var = 0;
            for (double x : samples[a])
                mean += x;
            mean /= n;
            for (double x : samples[a])
                var += (x - mean) * (x - mean);
            var /= n - 1;
            const double sigmaMean = w / std::sqrt(12.0 * n);
            QVERIFY2(std::abs(mean - (lo + hi) / 2) < 5 * sigmaMean,
                     qPrintable(QString::number(a)));
            // Var of the sample variance of a uniform: (w^4/180)/n.
            const double sigmaVar = std::sqrt(w * w * w * w / 180.0 / n);
            QVERIFY(std::abs(var - w * w / 12) < 5 * sigmaVar);
            std::vector<int> bins(10, 0);
            for (double x : samples[a])
                ++bins[std::min(9, int((x - lo) / w * 10))];
            const double expected = n / 10.0, sigmaBin = std::sqrt(n * 0.1 * 0.9);
            for (int b : bins)
                QVERIFY(std::abs(b - expected) < 5 * sigmaBin);
        }
    }

    void spanFormDoesNotAllocate()
    {
        const Skeleton s = testSkeleton();
        RandomPose random(5);
        std::vector<Eigen::Vector3d> angles(4);
        QCOMPARE(testsupport::allocationsDuring([&] { random.generate(s, angles); }), 0L);
        for (int j = 0; j < 4; ++j)
            QVERIFY(s.limits()[j].contains(angles[j]));
        RandomPose again(5);
        QCOMPARE(again.generate(s).angles, angles);
    }
};

QTEST_APPLESS_MAIN(TestRandomPose)
#include "tst_randompose.moc"
