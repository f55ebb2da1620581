#include "kinematics/randompose.h"
#include "kinematics/rotation.h"
#include "kinematics/skeleton.h"

#include "allocationcounter.h"

#include <QtTest>

#include <Eigen/Geometry>

#include <cmath>
#include <numbers>

using namespace marionette;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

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

    void swingTwistIsUniformOverRotations()
    {
        // RandomPose draws the bone direction on a sphere cap and the twist independently; the
        // reference draws rotations uniformly (Shoemake's method: uniform unit quaternions) and
        // keeps those within the limits. Both must give the same distribution of swing and
        // twist: means, variances and quadrant shares within 5 standard errors.
        DofLimits limits;
        limits.mode = LimitMode::SwingTwist;
        limits.swingTwist = SwingTwistLimit::aroundAxis({0.1, -1, 0.2});
        limits.swingTwist.twist = {-40 * kDeg, 70 * kDeg};
        limits.swingTwist.swing = {100 * kDeg, 60 * kDeg, 30 * kDeg, 80 * kDeg};
        const SwingTwistLimit &st = limits.swingTwist;
        constexpr int n = 30000;
        std::vector<Eigen::Vector3d> ours, reference;
        RandomPose random(99);
        for (int i = 0; i < n; ++i) {
            const Eigen::Vector3d a = random.jointAngles(limits, JointType::Ball);
            QVERIFY(limits.contains(a));
            const SwingTwist p = st.decompose(Eigen::Quaterniond(ballRotation(a)));
            ours.emplace_back(p.swing.x(), p.swing.y(), p.twist);
        }
        std::mt19937_64 rng(7);
        std::uniform_real_distribution<double> u(0.0, 1.0);
        while (int(reference.size()) < n) {
            const double u1 = u(rng), u2 = 2 * std::numbers::pi * u(rng),
                         u3 = 2 * std::numbers::pi * u(rng);
            const Eigen::Quaterniond q(
                std::sqrt(u1) * std::cos(u3), std::sqrt(1 - u1) * std::sin(u2),
                std::sqrt(1 - u1) * std::cos(u2), std::sqrt(u1) * std::sin(u3));
            const SwingTwist p = st.decompose(q);
            if (st.contains(p))
                reference.emplace_back(p.swing.x(), p.swing.y(), p.twist);
        }
        for (int k = 0; k < 3; ++k) {
            double ma = 0, mb = 0, va = 0, vb = 0;
            for (int i = 0; i < n; ++i) {
                ma += ours[i][k];
                mb += reference[i][k];
            }
            ma /= n;
            mb /= n;
            for (int i = 0; i < n; ++i) {
                va += std::pow(ours[i][k] - ma, 2);
                vb += std::pow(reference[i][k] - mb, 2);
            }
            va /= n - 1;
            vb /= n - 1;
            const double sigmaMean = std::sqrt((va + vb) / n);
            QVERIFY2(std::abs(ma - mb) < 5 * sigmaMean,
                     qPrintable(QString("coordinate %1: mean %2 vs %3").arg(k).arg(ma).arg(mb)));
            QVERIFY2(
                std::abs(va - vb) < 0.05 * vb,
                qPrintable(QString("coordinate %1: variance %2 vs %3").arg(k).arg(va).arg(vb)));
        }
        for (int quadrant = 0; quadrant < 4; ++quadrant) {
            auto share = [&](const std::vector<Eigen::Vector3d> &v) {
                int c = 0;
                for (const Eigen::Vector3d &p : v)
                    c += ((p.x() >= 0) == (quadrant % 2 == 0)) && ((p.y() >= 0) == (quadrant < 2));
                return double(c) / n;
            };
            const double a = share(ours), b = share(reference);
            QVERIFY2(std::abs(a - b) < 5 * std::sqrt(2 * b * (1 - b) / n),
                     qPrintable(QString("quadrant %1: %2 vs %3").arg(quadrant).arg(a).arg(b)));
        }
    }

    void locksHoldTheirValue()
    {
        DofLimits limits;
        limits.axis = {AxisLimit{-1, 1}, AxisLimit{0.2, 0.4}, AxisLimit{-0.5, 0.5}};
        limits.locked[1] = true;
        RandomPose random(3);
        for (int i = 0; i < 100; ++i) {
            const Eigen::Vector3d a = random.jointAngles(limits, JointType::Ball);
            QCOMPARE(a.y(), 0.2);
            QVERIFY(limits.contains(a));
        }
        limits.mode = LimitMode::SwingTwist;
        limits.swingTwist.swingLocked = true;
        limits.swingTwist.twist = {0.1, 0.3};
        for (int i = 0; i < 100; ++i) {
            const Eigen::Vector3d a = random.jointAngles(limits, JointType::Ball);
            const SwingTwist p = limits.swingTwist.decompose(Eigen::Quaterniond(ballRotation(a)));
            QVERIFY(p.swing.norm() < 1e-12);
            QVERIFY(p.twist >= 0.1 - 1e-12 && p.twist <= 0.3 + 1e-12);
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
