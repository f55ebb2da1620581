#pragma once

#include "doflimits.h"
#include "jointtype.h"

#include <Eigen/Core>

#include <array>
#include <vector>

namespace marionette {

/// Sampled boundary of a joint's limits, for drawing the limit gizmo. Every entry is pose
/// angles (radians, as in Pose) that DofLimits::contains() and that DofLimits::project() returns
/// unchanged; the end points and the rim lie on the boundary (one step further out projects back
/// onto them).
struct LimitBoundary
{
    /// Box (ball joints) and hinge (axis 0 only): per axis, `samples` angles swept from its min
    /// to its max with the other angles held at the reference; front() and back() are the
    /// handles. Empty for free and locked axes and for axes the joint type does not use.
    std::array<std::vector<Eigen::Vector3d>, 3> arcs;
    /// Swing-twist: the rim of the swing region (closed: the last sample is the first), as
    /// pose angles with the twist held at the reference's (clamped) twist.
    std::vector<Eigen::Vector3d> rim;
    /// The same rim as the directions the twist axis (the bone) points to, rest frame, unit:
    /// the outline of the gizmo's cap.
    std::vector<Eigen::Vector3d> rimDirections;
    /// Swing-twist: the four rim handles, towards +u, +v, −u, −v (SwingDirection order).
    std::vector<Eigen::Vector3d> rimHandles;
    /// Swing-twist: the twist's ends (min, max) with the reference's (projected) swing; empty
    /// when the twist is free or locked.
    std::vector<Eigen::Vector3d> twistEnds;
};

/// Samples the boundary of `limits` for a joint of `type`; `samples` ≥ 2 per arc and around the
/// rim. `reference` (pose angles) fixes the angles an arc does not sweep; it is projected into
/// the limits first, so every sample is legal.
LimitBoundary sampleLimitBoundary(const DofLimits &limits, JointType type, int samples,
                                  const Eigen::Vector3d &reference = Eigen::Vector3d::Zero());

} // namespace marionette
