#pragma once

#include "doflimits.h"
#include "jointtype.h"

#include <Eigen/Core>

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

namespace marionette {

/// The motion a range-of-motion sweep plays: an Euler angle of a box (a hinge's angle is X), or
/// a swing-twist motion.
enum class RomAxis : std::uint8_t { X, Y, Z, SwingU, SwingV, Twist };

/// "x", "y", "z", "swing-u", "swing-v", "twist" (command-line names).
std::string_view romAxisName(RomAxis axis);
/// Inverse of romAxisName(); nullopt for an unknown name.
std::optional<RomAxis> romAxisFromName(std::string_view name);

/// Why a sweep cannot be made.
enum class RomIssue {
    None,
    TooFewSteps,  ///< steps < 2
    NoSuchMotion, ///< the joint type or limit mode has no such motion (y of a hinge, twist of a
                  ///< box, anything of a fixed joint)
    Locked,       ///< the motion is locked
};

/// A range-of-motion sweep of one joint: `steps` samples from the motion's minimum to its maximum
/// (both included) and back, 2·steps − 1 pose-angle triples (min→max→min). The motion's other
/// angles stay at `reference` projected into the limits. Box and hinge: the axis range (a free
/// axis: −180° to 180°). Swing-twist: SwingU and SwingV swing from the −u (−v) half-angle to the
/// +u (+v) one with no swing the other way, Twist sweeps the twist interval (free: ±180°) with no
/// swing; the other part held at the reference's. Every sample is within the limits.
RomIssue rangeOfMotionSweep(const DofLimits &limits, JointType type, RomAxis axis, int steps,
                            const Eigen::Vector3d &reference, std::vector<Eigen::Vector3d> *out);

} // namespace marionette
