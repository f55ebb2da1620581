#pragma once

#include <cmath>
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
    /// `angle` moved into [min, max] without wrapping; a free axis returns it unchanged.
    double clamp(double angle) const
    {
        if (isFree())
            return angle;
        return angle < min ? min : (angle > max ? max : angle);
    }
    /// The limit's clamp: an angle inside (or a free axis) is returned unchanged; one outside is
    /// first wrapped by whole turns to within half a turn of the range's middle, then clamped.
    /// So 350° against [-30°, 60°] becomes -10°, and an angle is moved to the bound that is
    /// nearer around the circle, not along the number line.
    double project(double angle) const
    {
        if (contains(angle) || !std::isfinite(angle))
            return angle;
        return clamp(wrapNearMiddle(angle));
    }
    /// How far `angle` is outside the range once wrapped near its middle (0 inside), radians.
    double violation(double angle) const
    {
        if (contains(angle))
            return 0.0;
        const double a = wrapNearMiddle(angle);
        return a < min ? min - a : (a > max ? a - max : 0.0);
    }
    /// `angle` plus the whole number of turns that brings it within half a turn of the middle.
    double wrapNearMiddle(double angle) const
    {
        const double middle = 0.5 * (min + max);
        return middle + std::remainder(angle - middle, kFullTurnRad);
    }
    /// The angle a locked axis holds: the rest angle 0, or the bound nearest to it when the
    /// range excludes 0.
    double lockValue() const { return clamp(0.0); }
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

} // namespace marionette
