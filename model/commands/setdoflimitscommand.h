#pragma once

#include "jointeditcommand.h"

#include "kinematics/doflimits.h"

#include <array>
#include <memory>

namespace marionette {

/// Sets the DOF limits of one joint. Refused, with a message naming the axis and the problem
/// (validate()), when a limit is not finite, min > max, or a value lies beyond ±360°. The joint's
/// preview pose is left as it is (limits constrain posing; SetPoseCommand clamps on request).
class SetDofLimitsCommand : public JointEditCommand
{
public:
    /// Minimum and maximum of one axis, in degrees (the UI edge).
    struct AxisDegrees
    {
        double min = -360.0;
        double max = 360.0;
    };

    /// `limits` in radians.
    SetDofLimitsCommand(Document *document, JointId joint, const DofLimits &limits);
    /// Limits of the x, y, z axes in degrees.
    static std::unique_ptr<SetDofLimitsCommand> fromDegrees(Document *document, JointId joint,
                                                            const std::array<AxisDegrees, 3> &axes);

    /// Why [minDeg, maxDeg] cannot limit axis `axis` (0 = x, 1 = y, 2 = z), translated, or an
    /// empty string when it can. For the limit editor to check one row as the user types.
    static QString validateDegrees(int axis, double minDeg, double maxDeg);
    /// The first problem of `limits` (radians), translated, or an empty string.
    static QString validate(const DofLimits &limits);
};

} // namespace marionette
