#pragma once

#include <Eigen/Core>

#include <array>
#include <numbers>
#include <string>

namespace marionette {

/// One full turn in radians: the widest limit a DOF accepts (±360°).
inline constexpr double kFullTurnRad = 2.0 * std::numbers::pi;

/// What is wrong with a limit given in degrees (see AxisLimit::checkDegrees()).
enum class LimitIssue { None, NotFinite, MinGreaterThanMax, BeyondFullTurn };

/// Range of one rotational degree of freedom, in radians. Invariant: min <= max, both finite and
/// within ±kFullTurnRad. The default range [-2π, 2π] means "free" (never clamps).
struct AxisLimit
{
    double min = -kFullTurnRad;
    double max = kFullTurnRad;

    bool isFree() const { return min <= -kFullTurnRad && max >= kFullTurnRad; }
    /// True when `angle` is within [min, max]; a free axis contains every angle.
    bool contains(double angle) const { return isFree() || (angle >= min && angle <= max); }
    /// `angle` moved into [min, max]; a free axis returns it unchanged (no wrapping either).
    double clamp(double angle) const
    {
        if (isFree())
            return angle;
        return angle < min ? min : (angle > max ? max : angle);
    }
    friend bool operator==(const AxisLimit &, const AxisLimit &) = default;

    /// Builds a limit from degrees (the API edge). False and a message naming the problem when
    /// min > max, either is NaN/Inf, or either is beyond ±360°.
    static bool fromDegrees(double minDeg, double maxDeg, AxisLimit *out, std::string *error);
    /// The check fromDegrees() makes, as a code, so callers with their own (translated) messages
    /// need not repeat it.
    static LimitIssue checkDegrees(double minDeg, double maxDeg);
    /// Limit in degrees (the API edge).
    double minDegrees() const;
    double maxDegrees() const;
};

/// Limits of the three rotation axes of a joint (x, y, z). A hinge uses x for its single angle.
struct DofLimits
{
    std::array<AxisLimit, 3> axis;

    bool isFree() const { return axis[0].isFree() && axis[1].isFree() && axis[2].isFree(); }
    bool contains(const Eigen::Vector3d &angles) const;
    Eigen::Vector3d clamp(const Eigen::Vector3d &angles) const;
    friend bool operator==(const DofLimits &, const DofLimits &) = default;

    /// Checks the invariant of every axis (used when limits come from files); false + message.
    bool validate(std::string *error) const;
};

} // namespace marionette
