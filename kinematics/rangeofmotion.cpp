#include "rangeofmotion.h"

#include "rotation.h"

#include <Eigen/Geometry>

#include <numbers>

namespace marionette {

namespace {

constexpr double kPi = std::numbers::pi;

/// Evenly spaced values lo → hi → lo with the ends exact.
std::vector<double> thereAndBack(double lo, double hi, int steps)
{
    std::vector<double> v;
    v.reserve(2 * steps - 1);
    for (int i = 0; i < steps; ++i)
        v.push_back(i == 0 ? lo : (i + 1 == steps ? hi : lo + (hi - lo) * i / (steps - 1.0)));
    for (int i = steps - 2; i >= 0; --i)
        v.push_back(v[i]);
    return v;
}

Eigen::Vector3d anglesNear(const Eigen::Quaterniond &q, const Eigen::Vector3d &near)
{
    Eigen::Vector3d best = near;
    double bestDistance = INFINITY;
    for (Eigen::Vector3d s : ballAngleSolutions(q.toRotationMatrix())) {
        for (int k = 0; k < 3; ++k)
            s[k] = nearestTurn(s[k], near[k]);
        if ((s - near).squaredNorm() < bestDistance) {
            bestDistance = (s - near).squaredNorm();
            best = s;
        }
    }
    return best;
}

} // namespace

std::string_view romAxisName(RomAxis axis)
{
    switch (axis) {
    case RomAxis::X:
        return "x";
    case RomAxis::Y:
        return "y";
    case RomAxis::Z:
        return "z";
    case RomAxis::SwingU:
        return "swing-u";
    case RomAxis::SwingV:
        return "swing-v";
    case RomAxis::Twist:
        return "twist";
    }
    return "x";
}

std::optional<RomAxis> romAxisFromName(std::string_view name)
{
    for (RomAxis a :
         {RomAxis::X, RomAxis::Y, RomAxis::Z, RomAxis::SwingU, RomAxis::SwingV, RomAxis::Twist}) {
        if (romAxisName(a) == name)
            return a;
    }
    return std::nullopt;
}

RomIssue rangeOfMotionSweep(const DofLimits &limits, JointType type, RomAxis axis, int steps,
                            const Eigen::Vector3d &reference, std::vector<Eigen::Vector3d> *out)
{
    if (steps < 2)
        return RomIssue::TooFewSteps;
    const bool swingTwist = type == JointType::Ball && limits.mode == LimitMode::SwingTwist;
    const bool swingTwistAxis =
        axis == RomAxis::SwingU || axis == RomAxis::SwingV || axis == RomAxis::Twist;
    if (type == JointType::Fixed || swingTwist != swingTwistAxis ||
        (type == JointType::Hinge && axis != RomAxis::X))
        return RomIssue::NoSuchMotion;
    const Eigen::Vector3d legal = limits.project(reference, type);
    out->clear();
    if (!swingTwist) {
        const int k = static_cast<int>(axis);
        const AxisLimit &limit = limits.axis[k];
        if (limits.locked[k])
            return RomIssue::Locked;
        const double lo = limit.isFree() ? -kPi : limit.min;
        const double hi = limit.isFree() ? kPi : limit.max;
        for (double v : thereAndBack(lo, hi, steps)) {
            Eigen::Vector3d a = legal;
            a[k] = v;
            out->push_back(a);
        }
        return RomIssue::None;
    }
    const SwingTwistLimit &st = limits.swingTwist;
    const SwingTwist ref = st.project(st.decompose(Eigen::Quaterniond(ballRotation(legal))));
    if (axis == RomAxis::Twist ? st.twistLocked : st.swingLocked)
        return RomIssue::Locked;
    std::vector<double> values;
    if (axis == RomAxis::Twist) {
        values = thereAndBack(st.twist.isFree() ? -kPi : st.twist.min,
                              st.twist.isFree() ? kPi : st.twist.max, steps);
    } else {
        const bool u = axis == RomAxis::SwingU;
        values = thereAndBack(-st.swing[u ? SwingMinusU : SwingMinusV],
                              st.swing[u ? SwingPlusU : SwingPlusV], steps);
    }
    Eigen::Vector3d previous = legal;
    for (double v : values) {
        SwingTwist parts = ref;
        if (axis == RomAxis::Twist)
            parts = {Eigen::Vector2d::Zero(), v};
        else
            parts.swing = axis == RomAxis::SwingU ? Eigen::Vector2d(v, 0) : Eigen::Vector2d(0, v);
        previous = anglesNear(st.compose(parts), previous);
        out->push_back(previous);
    }
    return RomIssue::None;
}

} // namespace marionette
