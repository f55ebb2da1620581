#include "swingtwistlimit.h"

#include <algorithm>
#include <cmath>

namespace marionette {

namespace {

constexpr double kPi = std::numbers::pi;
// Below this a half-angle is a degenerate ellipse (a segment or a point).
constexpr double kDegenerate = 1e-12;

bool isUnit(const Eigen::Vector3d &v)
{
    return v.allFinite() && std::abs(v.norm() - 1.0) < 1e-6;
}

void setError(std::string *error, const char *message)
{
    if (error)
        *error = message;
}

} // namespace

Eigen::Vector2d nearestPointInEllipse(const Eigen::Vector2d &p, double a, double b)
{
    // By symmetry the nearest point lies in p's quadrant: work on |p| and restore the signs.
    const double x0 = std::abs(p.x()), y0 = std::abs(p.y());
    const double sx = p.x() < 0 ? -1.0 : 1.0, sy = p.y() < 0 ? -1.0 : 1.0;
    if (a <= kDegenerate && b <= kDegenerate)
        return Eigen::Vector2d::Zero();
    if (a <= kDegenerate)
        return {0.0, sy * std::min(y0, b)};
    if (b <= kDegenerate)
        return {sx * std::min(x0, a), 0.0};
    const double fx = x0 / a, fy = y0 / b;
    if (fx * fx + fy * fy <= 1.0)
        return p;
    // The foot of the normal is x = a²x0/(t + a²), y = b²y0/(t + b²) for the root t > 0 of
    // F(t) = (a·x0/(t + a²))² + (b·y0/(t + b²))² − 1 (Eberly, "Distance from a point to an
    // ellipse"). F is decreasing and convex for t > −min(a², b²) and F(0) > 0 outside, so
    // Newton's method from t = 0 climbs monotonically to the root without overshooting.
    const double a2 = a * a, b2 = b * b;
    double t = 0.0;
    for (int i = 0; i < 200; ++i) {
        const double ga = a * x0 / (t + a2), gb = b * y0 / (t + b2);
        const double f = ga * ga + gb * gb - 1.0;
        if (!(f > 0.0))
            break;
        const double df = -2.0 * (ga * ga / (t + a2) + gb * gb / (t + b2));
        const double step = -f / df;
        t += step;
        if (step <= 1e-17 * t)
            break;
    }
    return {sx * a2 * x0 / (t + a2), sy * b2 * y0 / (t + b2)};
}

bool SwingTwistLimit::isFree() const
{
    if (twistLocked || swingLocked || !twist.isFree())
        return false;
    return std::all_of(swing.begin(), swing.end(), [](double h) { return h >= kPi; });
}

SwingTwist SwingTwistLimit::decompose(const Eigen::Quaterniond &rotation) const
{
    Eigen::Quaterniond q = rotation.normalized();
    if (q.w() < 0.0)
        q.coeffs() = -q.coeffs(); // w ≥ 0: the twist comes out in [-π, π]
    const Eigen::Vector3d &t = twistAxis;
    const Eigen::Vector3d v = q.vec();
    const double p = v.dot(t);
    const double n = std::hypot(q.w(), p);
    SwingTwist out;
    Eigen::Vector3d swingVector = Eigen::Vector3d::Zero();
    if (n < 1e-12) {
        // A half-turn swing: every twist fits it; take none (the swing axis is v itself).
        swingVector = kPi * v.normalized();
    } else {
        out.twist = 2.0 * std::atan2(p, q.w());
        // swing = q · twist⁻¹ with twist = (w, p·t)/n: its scalar part is n and its vector part
        // (w·(v − p·t) − p·(v × t))/n, which is perpendicular to t.
        const Eigen::Vector3d s = (q.w() * (v - p * t) - p * v.cross(t)) / n;
        const double sn = s.norm();
        if (sn > 0.0)
            swingVector = s * (2.0 * std::atan2(sn, n) / sn);
    }
    out.swing = {swingVector.dot(swingAxis), swingVector.dot(swingAxisV())};
    return out;
}

Eigen::Quaterniond SwingTwistLimit::compose(const SwingTwist &parts) const
{
    const Eigen::Vector3d s = parts.swing.x() * swingAxis + parts.swing.y() * swingAxisV();
    const double angle = s.norm();
    const Eigen::Quaterniond swingRotation =
        angle > 0.0 ? Eigen::Quaterniond(Eigen::AngleAxisd(angle, s / angle))
                    : Eigen::Quaterniond::Identity();
    return swingRotation * Eigen::Quaterniond(Eigen::AngleAxisd(parts.twist, twistAxis));
}

Eigen::Vector2d SwingTwistLimit::quadrantSemiAxes(const Eigen::Vector2d &s) const
{
    return {s.x() >= 0.0 ? swing[SwingPlusU] : swing[SwingMinusU],
            s.y() >= 0.0 ? swing[SwingPlusV] : swing[SwingMinusV]};
}

bool SwingTwistLimit::contains(const SwingTwist &parts, double tolerance) const
{
    if (twistLocked ? std::abs(parts.twist - twist.lockValue()) > tolerance
                    : twist.violation(parts.twist) > tolerance)
        return false;
    if (swingLocked)
        return parts.swing.norm() <= tolerance;
    const Eigen::Vector2d axes = quadrantSemiAxes(parts.swing);
    if (axes.x() > kDegenerate && axes.y() > kDegenerate) {
        const double fx = parts.swing.x() / axes.x(), fy = parts.swing.y() / axes.y();
        if (fx * fx + fy * fy <= 1.0)
            return true;
    }
    // Outside the ellipse (or a degenerate one): within rounding of its nearest point?
    return (nearestPointInEllipse(parts.swing, axes.x(), axes.y()) - parts.swing).norm() <=
           tolerance;
}

SwingTwist SwingTwistLimit::project(const SwingTwist &parts) const
{
    SwingTwist out;
    out.twist = twistLocked ? twist.lockValue() : twist.project(parts.twist);
    if (!swingLocked) {
        const Eigen::Vector2d axes = quadrantSemiAxes(parts.swing);
        out.swing = nearestPointInEllipse(parts.swing, axes.x(), axes.y());
    }
    return out;
}

bool SwingTwistLimit::contains(const Eigen::Quaterniond &rotation, double tolerance) const
{
    return contains(decompose(rotation), tolerance);
}

Eigen::Quaterniond SwingTwistLimit::project(const Eigen::Quaterniond &rotation) const
{
    const SwingTwist parts = decompose(rotation);
    if (contains(parts))
        return rotation;
    return compose(project(parts));
}

SwingTwistLimit SwingTwistLimit::aroundAxis(const Eigen::Vector3d &boneDirection)
{
    SwingTwistLimit limit;
    const double norm = boneDirection.norm();
    if (!(norm > 1e-12) || !boneDirection.allFinite())
        return limit;
    const Eigen::Vector3d t = boneDirection / norm;
    int least = 0;
    for (int k = 1; k < 3; ++k) {
        if (std::abs(t[k]) < std::abs(t[least]))
            least = k;
    }
    const Eigen::Vector3d e = Eigen::Vector3d::Unit(least);
    limit.twistAxis = t;
    limit.swingAxis = (e - e.dot(t) * t).normalized();
    return limit;
}

bool SwingTwistLimit::validate(std::string *error) const
{
    if (!isUnit(twistAxis)) {
        setError(error, "swing-twist: the twist axis is not a unit vector");
        return false;
    }
    if (!isUnit(swingAxis) || std::abs(swingAxis.dot(twistAxis)) > 1e-6) {
        setError(error, "swing-twist: the swing axis is not a unit vector perpendicular to the "
                        "twist axis");
        return false;
    }
    for (double h : swing) {
        if (!std::isfinite(h) || h < 0.0 || h > kPi) {
            setError(error, "swing-twist: a swing half-angle is not between 0 and 180 degrees");
            return false;
        }
    }
    if (!std::isfinite(twist.min) || !std::isfinite(twist.max) || twist.min > twist.max) {
        setError(error, "swing-twist: the twist limit is not a finite [min, max] with min <= max");
        return false;
    }
    if (!twist.isFree() && (twist.min < -kPi - 1e-12 || twist.max > kPi + 1e-12)) {
        setError(error, "swing-twist: the twist limit is beyond ±180 degrees");
        return false;
    }
    return true;
}

bool SwingTwistLimit::operator==(const SwingTwistLimit &other) const
{
    return twistAxis == other.twistAxis && swingAxis == other.swingAxis && twist == other.twist &&
           swing == other.swing && twistLocked == other.twistLocked &&
           swingLocked == other.swingLocked;
}

} // namespace marionette
