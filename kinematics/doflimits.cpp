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

} // namespace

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

bool DofLimits::contains(const Eigen::Vector3d &angles) const
{
    return axis[0].contains(angles.x()) && axis[1].contains(angles.y()) &&
           axis[2].contains(angles.z());
}

Eigen::Vector3d DofLimits::clamp(const Eigen::Vector3d &angles) const
{
    return {axis[0].clamp(angles.x()), axis[1].clamp(angles.y()), axis[2].clamp(angles.z())};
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
    return true;
}

} // namespace marionette
