#pragma once

#include "jointeditcommand.h"

#include "kinematics/doflimits.h"

#include <array>
#include <memory>
#include <utility>
#include <vector>

namespace marionette {

/// Sets the DOF limits (mode, box ranges, locks, swing-twist part) of one joint, or of several at
/// once as one undo step (a preset, a mirror). Refused, with a message naming the axis and the
/// problem (validate()), when a limit is not finite, min > max, a value lies beyond ±360°, or the
/// swing-twist part is impossible. The joints' preview poses are left as they are (limits
/// constrain posing; SetPoseCommand clamps on request).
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
    /// Several joints at once; `text` names the action in the undo history ("Apply limits
    /// preset"), or, when empty, the joint (one) or the number of joints.
    SetDofLimitsCommand(Document *document,
                        const std::vector<std::pair<JointId, DofLimits>> &limits,
                        const QString &text = QString());
    /// Ranges of the x, y, z axes in degrees (the joint's mode, locks and swing-twist part stay).
    static std::unique_ptr<SetDofLimitsCommand> fromDegrees(Document *document, JointId joint,
                                                            const std::array<AxisDegrees, 3> &axes);

    /// Why [minDeg, maxDeg] cannot limit axis `axis` (0 = x, 1 = y, 2 = z), translated, or an
    /// empty string when it can. For the limit editor to check one row as the user types.
    static QString validateDegrees(int axis, double minDeg, double maxDeg);
    /// The first problem of `limits` (radians), translated, or an empty string.
    static QString validate(const DofLimits &limits);
};

} // namespace marionette
