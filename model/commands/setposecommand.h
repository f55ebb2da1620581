#pragma once

#include "jointeditcommand.h"

#include <Eigen/Core>

#include <vector>

namespace marionette {

class Rig;

/// Preview pose angles of one joint, radians (ball: x, y, z; hinge: x; fixed: ignored).
struct JointPose
{
    JointId joint;
    Eigen::Vector3d angles = Eigen::Vector3d::Zero();
};

/// Sets the preview pose angles of some joints, moved into each joint's DOF limits
/// (DofLimits::project()) or not.
/// Commands with the same non-zero `dragId` merge (one slider drag is one undo step).
/// Refused when a joint does not exist or an angle is not finite.
class SetPoseCommand : public JointEditCommand
{
public:
    SetPoseCommand(Document *document, const std::vector<JointPose> &poses,
                   bool clampToLimits = true, int dragId = 0);

    /// Why `poses` cannot be applied to `rig` (translated), or an empty string.
    static QString validate(const Rig &rig, const std::vector<JointPose> &poses);

    int id() const override;
    bool mergeWith(const QUndoCommand *other) override;

private:
    int m_dragId;
};

} // namespace marionette
