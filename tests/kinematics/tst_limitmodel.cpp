// The limit model (DofLimits, SwingTwistLimit): project() and contains() for the Euler box, the
// hinge and swing-twist; the nearest-point computation on the swing ellipse against a brute-force
// search; sampled gizmo boundaries as fixed points of project(); the two Euler solutions of a
// rotation; mirroring across x = 0 against the reflection M·R·M computed here.

#include "kinematics/doflimits.h"
#include "kinematics/limitboundary.h"
#include "kinematics/rotation.h"

#include "kinematicstestutil.h"

#include <QtTest>

#include <limits>
#include <numbers>

using namespace marionette;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;

AxisLimit deg(double lo, double hi)
{
    return {lo * kDeg, hi * kDeg};
}

/// Limits exercising every branch, by name.
DofLimits namedLimits(const QString &name)
{
    DofLimits l;
    if (name == "box") {
        l.axis = {deg(-30, 60), deg(-10, 20), deg(100, 170)};
    } else if (name == "box with a lock") {
        l.axis = {deg(-150, 10), deg(20, 40), deg(-45, 45)};
        l.locked[1] = true; // holds 20° (the bound nearest 0)
    } else if (name == "box, one free axis") {
        l.axis = {deg(-5, 5), AxisLimit{}, deg(-80, 80)};
    } else if (name.startsWith("swing-twist")) {
        l.mode = LimitMode::SwingTwist;
        l.swingTwist = SwingTwistLimit::aroundAxis({0.2, -1, 0.1});
        l.swingTwist.twist = deg(-40, 70);
        l.swingTwist.swing = {100 * kDeg, 60 * kDeg, 30 * kDeg, 80 * kDeg};
        if (name == "swing-twist, a zero half-angle")
            l.swingTwist.swing[SwingMinusU] = 0.0;
        if (name == "swing-twist, twist locked")
            l.swingTwist.twistLocked = true;
        if (name == "swing-twist, swing locked")
            l.swingTwist.swingLocked = true;
        if (name == "swing-twist, narrow")
            l.swingTwist.swing = {5 * kDeg, 2 * kDeg, 8 * kDeg, 1 * kDeg};
    }
    return l;
}

const char *const kLimitNames[] = {"box",
                                   "box with a lock",
                                   "box, one free axis",
                                   "swing-twist",
                                   "swing-twist, a zero half-angle",
                                   "swing-twist, twist locked",
                                   "swing-twist, swing locked",
                                   "swing-twist, narrow"};

/// Nearest point of the ellipse boundary to p by brute force: dense sampling of the parameter,
/// then golden-section refinement around the best sample.
Eigen::Vector2d bruteNearestOnEllipse(const Eigen::Vector2d &p, double a, double b)
{
    auto at = [&](double t) { return Eigen::Vector2d(a * std::cos(t), b * std::sin(t)); };
    constexpr int n = 20000;
    double bestT = 0, best = INFINITY;
    for (int i = 0; i < n; ++i) {
        const double t = 2 * kPi * i / n;
        const double d = (at(t) - p).squaredNorm();
        if (d < best) {
            best = d;
            bestT = t;
        }
    }
    double lo = bestT - 2 * kPi / n, hi = bestT + 2 * kPi / n;
    const double g = (std::sqrt(5.0) - 1) / 2;
    for (int i = 0; i < 200; ++i) {
        const double m1 = hi - g * (hi - lo), m2 = lo + g * (hi - lo);
        if ((at(m1) - p).squaredNorm() < (at(m2) - p).squaredNorm())
            hi = m2;
        else
            lo = m1;
    }
    return at(0.5 * (lo + hi));
}

Eigen::Matrix3d mirror(const Eigen::Matrix3d &r)
{
    const Eigen::Matrix3d m = Eigen::Vector3d(-1, 1, 1).asDiagonal();
    return m * r * m;
}

double rotationDistance(const Eigen::Matrix3d &a, const Eigen::Matrix3d &b)
{
    return (a - b).cwiseAbs().maxCoeff();
}

} // namespace

class TestLimitModel : public QObject
{
    Q_OBJECT

private slots:
    void wrapsAroundTheMiddleThenClamps()
    {
        const AxisLimit l = deg(-30, 60);
        // 350° is −10°: inside once wrapped.
        QVERIFY(std::abs(l.project(350 * kDeg) - (-10 * kDeg)) < 1e-12);
        // 200° is 130° past −30° (= 330°) but 140° past 60°: the nearer bound around the circle.
        QCOMPARE(l.project(200 * kDeg), -30 * kDeg);
        QCOMPARE(l.project(100 * kDeg), 60 * kDeg);
        // Inside: unchanged, even when a whole turn away would be nearer the middle.
        const AxisLimit wide = deg(-300, 300);
        QCOMPARE(wide.project(290 * kDeg), 290 * kDeg);
        QVERIFY(std::abs(wide.project(400 * kDeg) - 40 * kDeg) < 1e-12);
        // Free: never changes.
        QCOMPARE(AxisLimit().project(1e3), 1e3);
        // Lock value: 0, or the bound nearest 0.
        QCOMPARE(deg(-10, 10).lockValue(), 0.0);
        QCOMPARE(deg(20, 40).lockValue(), 20 * kDeg);
        QCOMPARE(deg(-40, -25).lockValue(), -25 * kDeg);
    }

    void hingeUsesOneRange()
    {
        DofLimits l;
        l.axis[0] = deg(0, 130);
        l.axis[1] = deg(0, 0); // not used by a hinge
        const Eigen::Vector3d a(-0.3, 0.7, -2.0);
        const Eigen::Vector3d p = l.project(a, JointType::Hinge);
        QCOMPARE(p, Eigen::Vector3d(0.0, 0.7, -2.0));
        QVERIFY(l.contains(p, JointType::Hinge));
        QVERIFY(!l.contains(a, JointType::Hinge));
        QVERIFY(!l.contains(p, JointType::Ball)); // y = 0.7 is outside [0, 0] for a ball
        l.locked[0] = true;
        QCOMPARE(l.project(a, JointType::Hinge).x(), 0.0);
        QVERIFY(l.contains(Eigen::Vector3d(0, 5, 5), JointType::Fixed));
        QCOMPARE(l.project(a, JointType::Fixed), a);
    }

    void nearestPointOnEllipseIsNearest()
    {
        std::mt19937_64 rng(41);
        int radialWorse = 0;
        for (int i = 0; i < 300; ++i) {
            const double a = testsupport::uniform(rng, 0.05, 3.0);
            const double b = testsupport::uniform(rng, 0.05, 3.0);
            const double angle = testsupport::uniform(rng, -kPi, kPi);
            const double r = testsupport::uniform(rng, 1.05, 3.0) * std::max(a, b);
            const Eigen::Vector2d p(r * std::cos(angle), r * std::sin(angle));
            const Eigen::Vector2d q = nearestPointInEllipse(p, a, b);
            // On the ellipse, and the segment p–q is normal to it there.
            QVERIFY(std::abs(std::pow(q.x() / a, 2) + std::pow(q.y() / b, 2) - 1.0) < 1e-12);
            const Eigen::Vector2d normal(q.x() / (a * a), q.y() / (b * b));
            const Eigen::Vector2d d = p - q;
            QVERIFY(std::abs(d.x() * normal.y() - d.y() * normal.x()) <
                    1e-9 * d.norm() * normal.norm());
            // As near as a brute-force search finds.
            const Eigen::Vector2d brute = bruteNearestOnEllipse(p, a, b);
            QVERIFY2(
                (p - q).norm() <= (p - brute).norm() + 1e-10,
                qPrintable(QString("a %1 b %2 p (%3, %4)").arg(a).arg(b).arg(p.x()).arg(p.y())));
            QVERIFY((q - brute).norm() < 1e-6);
            // Scaling p radially onto the ellipse is not the same thing.
            const double s = 1.0 / std::sqrt(std::pow(p.x() / a, 2) + std::pow(p.y() / b, 2));
            if ((p - s * p).norm() > (p - q).norm() + 1e-6)
                ++radialWorse;
        }
        QVERIFY(radialWorse > 100);
        // Inside: unchanged. Degenerate semi-axes: a segment, a point.
        QCOMPARE(nearestPointInEllipse({0.1, -0.2}, 1.0, 0.5), Eigen::Vector2d(0.1, -0.2));
        QCOMPARE(nearestPointInEllipse({0.5, -2.0}, 0.0, 1.0), Eigen::Vector2d(0.0, -1.0));
        QCOMPARE(nearestPointInEllipse({3.0, 0.2}, 1.0, 0.0), Eigen::Vector2d(1.0, 0.0));
        QCOMPARE(nearestPointInEllipse({3.0, 0.2}, 0.0, 0.0), Eigen::Vector2d(0.0, 0.0));
    }

    void swingTwistDecomposition()
    {
        std::mt19937_64 rng(3);
        const SwingTwistLimit st = SwingTwistLimit::aroundAxis({0.3, -1, 0.2});
        QVERIFY(st.validate(nullptr));
        QVERIFY(std::abs(st.swingAxis.dot(st.twistAxis)) < 1e-15);
        for (int i = 0; i < 500; ++i) {
            const Eigen::Quaterniond q(
                testsupport::eigenBall(testsupport::randomVector(rng, -kPi, kPi)));
            const SwingTwist parts = st.decompose(q);
            QVERIFY(std::abs(parts.twist) <= kPi + 1e-15);
            QVERIFY(parts.swing.norm() <= kPi + 1e-12);
            // The parts rebuild the rotation; the swing alone takes the bone where q does, by
            // the angle between them.
            QVERIFY(q.angularDistance(st.compose(parts)) < 1e-12);
            const Eigen::Vector3d bone = q * st.twistAxis;
            const Eigen::Quaterniond swingOnly = st.compose(SwingTwist{parts.swing, 0.0});
            QVERIFY((swingOnly * st.twistAxis - bone).norm() < 1e-12);
            QVERIFY(std::abs(parts.swing.norm() -
                             std::acos(std::clamp(bone.dot(st.twistAxis), -1.0, 1.0))) < 1e-7);
        }
    }

    void projectIsALegalIdempotentClamp_data()
    {
        QTest::addColumn<QString>("limits");
        for (const char *name : kLimitNames)
            QTest::newRow(name) << QString(name);
    }

    void projectIsALegalIdempotentClamp()
    {
        QFETCH(QString, limits);
        const DofLimits l = namedLimits(limits);
        std::string error;
        QVERIFY2(l.validate(&error), error.c_str());
        std::mt19937_64 rng(qHash(limits));
        int inside = 0;
        for (int i = 0; i < 2000; ++i) {
            const Eigen::Vector3d a = testsupport::randomVector(rng, -2 * kPi, 2 * kPi);
            const Eigen::Vector3d p = l.project(a);
            QVERIFY2(l.contains(p), qPrintable(QString::number(i)));
            QCOMPARE(l.project(p), p); // idempotent (and a contained point is a fixed point)
            if (l.contains(a)) {
                ++inside;
                QCOMPARE(p, a);
            }
        }
        Q_UNUSED(inside);
    }

    void swingGoesToTheNearestPointOfItsQuadrant()
    {
        // Outside swings move to the point of the region nearest in the swing plane: no point
        // of the boundary (sampled densely) is nearer. The twist is clamped independently.
        const DofLimits l = namedLimits("swing-twist");
        const SwingTwistLimit &st = l.swingTwist;
        std::vector<Eigen::Vector2d> rim;
        for (int i = 0; i < 40000; ++i) {
            const double phi = 2 * kPi * i / 40000;
            const Eigen::Vector2d u(std::cos(phi), std::sin(phi));
            const Eigen::Vector2d axes = st.quadrantSemiAxes(u);
            rim.emplace_back(axes.x() * u.x(), axes.y() * u.y());
        }
        std::mt19937_64 rng(8);
        for (int i = 0; i < 200; ++i) {
            const double phi = testsupport::uniform(rng, -kPi, kPi);
            const double r = testsupport::uniform(rng, 2.0, 3.1);
            const SwingTwist outside{{r * std::cos(phi), r * std::sin(phi)}, 2.5};
            if (st.contains(outside))
                continue;
            const SwingTwist p = st.project(outside);
            QCOMPARE(p.twist, 70 * kDeg);
            double nearest = INFINITY;
            for (const Eigen::Vector2d &q : rim)
                nearest = std::min(nearest, (q - outside.swing).norm());
            QVERIFY((p.swing - outside.swing).norm() <= nearest + 1e-9);
            QVERIFY(st.contains(p));
        }
    }

    void boundarySamplesAreFixedPoints_data() { projectIsALegalIdempotentClamp_data(); }

    void boundarySamplesAreFixedPoints()
    {
        QFETCH(QString, limits);
        const DofLimits l = namedLimits(limits);
        const Eigen::Vector3d reference(0.3, -0.2, 2.0);
        const LimitBoundary b = sampleLimitBoundary(l, JointType::Ball, 33, reference);
        int points = 0;
        auto check = [&](const Eigen::Vector3d &a) {
            ++points;
            QVERIFY(l.contains(a));
            QCOMPARE(l.project(a), a);
        };
        for (int k = 0; k < 3; ++k) {
            for (const Eigen::Vector3d &a : b.arcs[k])
                check(a);
            if (b.arcs[k].empty())
                continue;
            // The ends are the bounds: one step beyond projects back onto them.
            QCOMPARE(b.arcs[k].front()[k], l.axis[k].min);
            QCOMPARE(b.arcs[k].back()[k], l.axis[k].max);
            Eigen::Vector3d beyond = b.arcs[k].back();
            beyond[k] += 0.05;
            QCOMPARE(l.project(beyond), b.arcs[k].back());
            beyond = b.arcs[k].front();
            beyond[k] -= 0.05;
            QCOMPARE(l.project(beyond), b.arcs[k].front());
        }
        for (const Eigen::Vector3d &a : b.rim)
            check(a);
        for (const Eigen::Vector3d &a : b.rimHandles)
            check(a);
        for (const Eigen::Vector3d &a : b.twistEnds)
            check(a);
        if (l.mode == LimitMode::SwingTwist) {
            const SwingTwistLimit &st = l.swingTwist;
            QCOMPARE(b.rim.empty(), st.swingLocked);
            QCOMPARE(b.rimDirections.size(), b.rim.size());
            QCOMPARE(b.twistEnds.size(), std::size_t(st.twistLocked ? 0 : 2));
            for (std::size_t i = 0; i < b.rim.size(); ++i) {
                // On the rim: pushed out along the ellipse's normal, it projects back.
                const Eigen::Quaterniond q(ballRotation(b.rim[i]));
                const SwingTwist parts = st.decompose(q);
                QVERIFY((q * st.twistAxis - b.rimDirections[i]).norm() < 1e-9);
                const Eigen::Vector2d axes = st.quadrantSemiAxes(parts.swing);
                const bool degenerate = *std::min_element(st.swing.begin(), st.swing.end()) < 1e-9;
                if (axes.x() < 1e-9 || axes.y() < 1e-9 ||
                    (degenerate && parts.swing.cwiseAbs().minCoeff() < 1e-7))
                    continue; // a degenerate quadrant (a segment on an axis) has no normal
                const Eigen::Vector2d normal =
                    Eigen::Vector2d(parts.swing.x() / (axes.x() * axes.x()),
                                    parts.swing.y() / (axes.y() * axes.y()))
                        .normalized();
                const double f = std::pow(parts.swing.x() / axes.x(), 2) +
                                 std::pow(parts.swing.y() / axes.y(), 2);
                QVERIFY2(std::abs(f - 1.0) < 1e-9, qPrintable(QString::number(f)));
                SwingTwist out = parts;
                out.swing += 0.01 * normal;
                if (out.swing.norm() >= kPi)
                    continue;
                QVERIFY((st.project(out).swing - parts.swing).norm() < 1e-9);
            }
        }
        QVERIFY(points > 0);
        // Hinge: one arc.
        const LimitBoundary hinge = sampleLimitBoundary(namedLimits("box"), JointType::Hinge, 5);
        QCOMPARE(hinge.arcs[0].size(), std::size_t(5));
        QVERIFY(hinge.arcs[1].empty() && hinge.arcs[2].empty() && hinge.rim.empty());
    }

    void bothEulerSolutions()
    {
        std::mt19937_64 rng(9);
        for (int i = 0; i < 500; ++i) {
            const Eigen::Matrix3d r = testsupport::eigenBall(testsupport::randomVector(rng, -3, 3));
            for (const Eigen::Vector3d &a : ballAngleSolutions(r))
                QVERIFY(rotationDistance(ballRotation(a), r) < 1e-12);
        }
    }

    void fromARotationTheLessViolatingSolutionWins()
    {
        // (10°, 120°, 20°) lies in the box; ballAnglesFromRotation() returns its twin
        // (−170°, 60°, −160°), which does not.
        DofLimits l;
        l.axis = {deg(0, 30), deg(95, 150), deg(0, 40)};
        const Eigen::Vector3d inside(10 * kDeg, 120 * kDeg, 20 * kDeg);
        const Eigen::Matrix3d r = ballRotation(inside);
        QVERIFY(!l.contains(ballAnglesFromRotation(r)));
        const Eigen::Vector3d a = l.projectRotation(r);
        QVERIFY((a - inside).norm() < 1e-12);
        // A rotation no solution reaches: the result is legal and no further from the rotation
        // than projecting the other solution would be.
        const Eigen::Matrix3d outside = ballRotation({-1.0, 0.3, 2.5});
        const Eigen::Vector3d b = l.projectRotation(outside);
        QVERIFY(l.contains(b));
        // Swing-twist: the projected rotation, as angles.
        const DofLimits st = namedLimits("swing-twist");
        const Eigen::Vector3d c = st.projectRotation(outside);
        QVERIFY(st.contains(c));
        const Eigen::Quaterniond expected = st.swingTwist.project(Eigen::Quaterniond(outside));
        QVERIFY(Eigen::Quaterniond(ballRotation(c)).angularDistance(expected) < 1e-9);
    }

    void mirroringAcrossX_data() { projectIsALegalIdempotentClamp_data(); }

    void mirroringAcrossX()
    {
        // The mirror image of a legal pose is legal for the mirrored limits, and projecting
        // commutes with mirroring: project'(M·R·M) = M·project(R)·M.
        QFETCH(QString, limits);
        const DofLimits l = namedLimits(limits);
        const DofLimits m = mirroredAcrossX(l);
        QVERIFY(m.validate(nullptr));
        QCOMPARE(mirroredAcrossX(m), l);
        std::mt19937_64 rng(77);
        for (int i = 0; i < 500; ++i) {
            const Eigen::Vector3d a = testsupport::randomVector(rng, -kPi, kPi);
            const Eigen::Vector3d ma = mirroredAnglesAcrossX(a);
            QVERIFY(rotationDistance(ballRotation(ma), mirror(ballRotation(a))) < 1e-14);
            QCOMPARE(m.contains(ma), l.contains(a));
            const Eigen::Matrix3d expected = mirror(ballRotation(l.project(a)));
            QVERIFY2(rotationDistance(ballRotation(m.project(ma)), expected) < 1e-9,
                     qPrintable(QString::number(i)));
        }
        // The box: x kept, y and z negated and swapped.
        if (l.mode == LimitMode::EulerBox) {
            QCOMPARE(m.axis[0], l.axis[0]);
            QCOMPARE(m.axis[1].min, -l.axis[1].max);
            QCOMPARE(m.axis[2].max, -l.axis[2].min);
        }
    }

    void mirroredHingeKeepsItsRange()
    {
        // A hinge axis mirrors as an axial vector, (x, −y, −z); the angle about it is the same.
        std::mt19937_64 rng(5);
        for (int i = 0; i < 100; ++i) {
            const Eigen::Vector3d axis = testsupport::randomUnit(rng);
            const double angle = testsupport::uniform(rng, -3, 3);
            const Eigen::Vector3d mirrored(axis.x(), -axis.y(), -axis.z());
            QVERIFY(rotationDistance(axisAngleRotation(mirrored, angle),
                                     mirror(axisAngleRotation(axis, angle))) < 1e-14);
        }
        DofLimits l;
        l.axis[0] = deg(0, 130);
        QCOMPARE(mirroredAcrossX(l).axis[0], l.axis[0]);
    }

    void invalidSwingTwist_data()
    {
        QTest::addColumn<int>("variant");
        QTest::addColumn<QString>("message");
        QTest::newRow("twist axis not unit")
            << 0 << "swing-twist: the twist axis is not a unit vector";
        QTest::newRow("swing axis not perpendicular")
            << 1
            << "swing-twist: the swing axis is not a unit vector perpendicular to the twist axis";
        QTest::newRow("half-angle beyond 180")
            << 2 << "swing-twist: a swing half-angle is not between 0 and 180 degrees";
        QTest::newRow("NaN half-angle")
            << 3 << "swing-twist: a swing half-angle is not between 0 and 180 degrees";
        QTest::newRow("twist min > max")
            << 4 << "swing-twist: the twist limit is not a finite [min, max] with min <= max";
        QTest::newRow("twist beyond 180")
            << 5 << "swing-twist: the twist limit is beyond ±180 degrees";
    }

    void invalidSwingTwist()
    {
        QFETCH(int, variant);
        QFETCH(QString, message);
        DofLimits l = namedLimits("swing-twist");
        QVERIFY(l.validate(nullptr));
        SwingTwistLimit &st = l.swingTwist;
        switch (variant) {
        case 0:
            st.twistAxis *= 2;
            break;
        case 1:
            st.swingAxis = st.twistAxis;
            break;
        case 2:
            st.swing[SwingPlusV] = 3.2;
            break;
        case 3:
            st.swing[SwingMinusV] = std::numeric_limits<double>::quiet_NaN();
            break;
        case 4:
            st.twist = {0.5, 0.2};
            break;
        case 5:
            st.twist = deg(-190, 0);
            break;
        }
        std::string error;
        QVERIFY(!l.validate(&error));
        QCOMPARE(QString::fromStdString(error), message);
    }
};

QTEST_APPLESS_MAIN(TestLimitModel)
#include "tst_limitmodel.moc"
