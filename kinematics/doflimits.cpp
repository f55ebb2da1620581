#include "doflimits.h"

#include "rotation.h"

#include <cmath>
#include <cstdio>

namespace marionette {

namespace {

std::string formatDegrees(double value)
{
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%g", value);
    return buffer;
}

void setError(std::string *error, std::string message)
{
    if (error)
        *error = std::move(message);
}

const char *axisName(int axis)
{
    static const char *const names[] = {"x", "y", "z"};
    return names[axis];
}

/// One box axis: a locked axis is a range of one value.
bool axisContains(const AxisLimit &limit, bool locked, double angle)
{
    return locked ? angle == limit.lockValue() : limit.contains(angle);
}

double axisProject(const AxisLimit &limit, bool locked, double angle)
{
    return locked ? limit.lockValue() : limit.project(angle);
}

double axisViolation(const AxisLimit &limit, bool locked, double angle)
{
    if (!locked)
        return limit.violation(angle);
    return std::abs(nearestTurn(angle, limit.lockValue()) - limit.lockValue());
}

Eigen::Quaterniond quaternionOf(const Eigen::Vector3d &angles)
{
    return Eigen::Quaterniond(ballRotation(angles));
}

/// Of the two Euler solutions of `rotation`, the one nearest to `near` (each angle moved by
/// whole turns towards it first).
Eigen::Vector3d nearestAngles(const Eigen::Matrix3d &rotation, const Eigen::Vector3d &near)
{
    const std::array<Eigen::Vector3d, 2> solutions = ballAngleSolutions(rotation);
    Eigen::Vector3d best;
    double bestDistance = INFINITY;
    for (Eigen::Vector3d s : solutions) {
        for (int k = 0; k < 3; ++k)
            s[k] = nearestTurn(s[k], near[k]);
        const double d = (s - near).squaredNorm();
        if (d < bestDistance) {
            bestDistance = d;
            best = s;
        }
    }
    return best;
}

} // namespace

std::string_view limitModeName(LimitMode mode)
{
    return mode == LimitMode::SwingTwist ? "swing_twist" : "euler_box";
}

std::optional<LimitMode> limitModeFromName(std::string_view name)
{
    if (name == "euler_box")
        return LimitMode::EulerBox;
    if (name == "swing_twist")
        return LimitMode::SwingTwist;
    return std::nullopt;
}

LimitIssue AxisLimit::checkDegrees(double minDeg, double maxDeg)
{
    if (!std::isfinite(minDeg) || !std::isfinite(maxDeg))
        return LimitIssue::NotFinite;
    if (minDeg < -360.0 || minDeg > 360.0 || maxDeg < -360.0 || maxDeg > 360.0)
        return LimitIssue::BeyondFullTurn;
    if (minDeg > maxDeg)
        return LimitIssue::MinGreaterThanMax;
    return LimitIssue::None;
}

bool AxisLimit::fromDegrees(double minDeg, double maxDeg, AxisLimit *out, std::string *error)
{
    switch (checkDegrees(minDeg, maxDeg)) {
    case LimitIssue::NotFinite:
        setError(error, "limit is not a finite number");
        return false;
    case LimitIssue::BeyondFullTurn:
        setError(error, "limit [" + formatDegrees(minDeg) + ", " + formatDegrees(maxDeg) +
                            "] degrees is beyond ±360");
        return false;
    case LimitIssue::MinGreaterThanMax:
        setError(error, "min " + formatDegrees(minDeg) + " is greater than max " +
                            formatDegrees(maxDeg) + " (degrees)");
        return false;
    case LimitIssue::None:
        break;
    }
    if (out) {
        out->min = degreesToRadians(minDeg);
        out->max = degreesToRadians(maxDeg);
    }
    return true;
}

double AxisLimit::minDegrees() const
{
    return radiansToDegrees(min);
}

double AxisLimit::maxDegrees() const
{
    return radiansToDegrees(max);
}

bool DofLimits::isFree() const
{
    if (mode == LimitMode::SwingTwist)
        return swingTwist.isFree() && axis[0].isFree() && !locked[0]; // axis[0]: hinges
    for (int k = 0; k < 3; ++k) {
        if (locked[k] || !axis[k].isFree())
            return false;
    }
    return true;
}

bool DofLimits::contains(const Eigen::Vector3d &angles, JointType type) const
{
    switch (type) {
    case JointType::Fixed:
        return true;
    case JointType::Hinge:
        return axisContains(axis[0], locked[0], angles.x());
    case JointType::Ball:
        break;
    }
    if (mode == LimitMode::SwingTwist)
        return swingTwist.isFree() || swingTwist.contains(quaternionOf(angles));
    for (int k = 0; k < 3; ++k) {
        if (!axisContains(axis[k], locked[k], angles[k]))
            return false;
    }
    return true;
}

Eigen::Vector3d DofLimits::project(const Eigen::Vector3d &angles, JointType type) const
{
    Eigen::Vector3d out = angles;
    switch (type) {
    case JointType::Fixed:
        return out;
    case JointType::Hinge:
        out.x() = axisProject(axis[0], locked[0], angles.x());
        return out;
    case JointType::Ball:
        break;
    }
    if (mode == LimitMode::SwingTwist) {
        if (swingTwist.isFree())
            return out;
        const Eigen::Quaterniond q = quaternionOf(angles);
        const SwingTwist parts = swingTwist.decompose(q);
        if (swingTwist.contains(parts))
            return out;
        const Eigen::Quaterniond legal = swingTwist.compose(swingTwist.project(parts));
        return nearestAngles(legal.toRotationMatrix(), angles);
    }
    for (int k = 0; k < 3; ++k)
        out[k] = axisProject(axis[k], locked[k], angles[k]);
    return out;
}

double DofLimits::boxViolation(const Eigen::Vector3d &angles) const
{
    double sum = 0.0;
    for (int k = 0; k < 3; ++k) {
        const double v = axisViolation(axis[k], locked[k], angles[k]);
        sum += v * v;
    }
    return sum;
}

Eigen::Vector3d DofLimits::projectRotation(const Eigen::Matrix3d &rotation,
                                           const Eigen::Vector3d *near) const
{
    if (mode == LimitMode::SwingTwist) {
        const Eigen::Quaterniond legal = swingTwist.project(Eigen::Quaterniond(rotation));
        const Eigen::Vector3d reference = near ? *near : Eigen::Vector3d::Zero();
        return nearestAngles(legal.toRotationMatrix(), reference);
    }
    std::array<Eigen::Vector3d, 2> solutions = ballAngleSolutions(rotation);
    int best = 0;
    double bestViolation = INFINITY, bestDistance = INFINITY;
    for (int s = 0; s < 2; ++s) {
        Eigen::Vector3d &a = solutions[s];
        // Each angle on its whole-turn representative: inside its range when one is, else
        // near `near` (or the range's middle), so the comparison and the result agree.
        for (int k = 0; k < 3; ++k) {
            const AxisLimit &limit = axis[k];
            double candidate = near ? nearestTurn(a[k], (*near)[k]) : a[k];
            if (!limit.contains(candidate) && !limit.isFree()) {
                const double wrapped = limit.wrapNearMiddle(candidate);
                if (limit.contains(wrapped) || !near)
                    candidate = wrapped;
            }
            a[k] = candidate;
        }
        const double violation = boxViolation(a);
        const double distance = near ? (a - *near).squaredNorm() : a.squaredNorm();
        if (violation < bestViolation - 1e-15 ||
            (violation <= bestViolation + 1e-15 && distance < bestDistance)) {
            best = s;
            bestViolation = violation;
            bestDistance = distance;
        }
    }
    return project(solutions[best]);
}

bool DofLimits::validate(std::string *error) const
{
    for (int i = 0; i < 3; ++i) {
        const AxisLimit &limit = axis[i];
        const std::string prefix = std::string("axis ") + axisName(i) + ": ";
        if (!std::isfinite(limit.min) || !std::isfinite(limit.max)) {
            setError(error, prefix + "limit is not a finite number");
            return false;
        }
        if (std::abs(limit.min) > kFullTurnRad || std::abs(limit.max) > kFullTurnRad) {
            setError(error, prefix + "limit [" + formatDegrees(radiansToDegrees(limit.min)) + ", " +
                                formatDegrees(radiansToDegrees(limit.max)) +
                                "] degrees is beyond ±360");
            return false;
        }
        if (limit.min > limit.max) {
            setError(error, prefix + "min " + formatDegrees(radiansToDegrees(limit.min)) +
                                " is greater than max " +
                                formatDegrees(radiansToDegrees(limit.max)) + " (degrees)");
            return false;
        }
    }
    return swingTwist.validate(error);
}

bool DofLimits::operator==(const DofLimits &other) const
{
    return mode == other.mode && axis == other.axis && locked == other.locked &&
           swingTwist == other.swingTwist;
}

DofLimits mirroredAcrossX(const DofLimits &limits)
{
    DofLimits out = limits;
    for (int k : {1, 2})
        out.axis[k] = AxisLimit{-limits.axis[k].max, -limits.axis[k].min};
    const SwingTwistLimit &st = limits.swingTwist;
    SwingTwistLimit &m = out.swingTwist;
    m.twistAxis = {-st.twistAxis.x(), st.twistAxis.y(), st.twistAxis.z()};
    m.swingAxis = {-st.swingAxis.x(), st.swingAxis.y(), st.swingAxis.z()};
    m.twist = AxisLimit{-st.twist.max, -st.twist.min};
    m.swing[SwingPlusU] = st.swing[SwingMinusU];
    m.swing[SwingMinusU] = st.swing[SwingPlusU];
    return out;
}

} // namespace marionette
