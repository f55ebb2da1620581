#pragma once

#include "jointeditcommand.h"

#include <Eigen/Core>

namespace marionette {

/// Sets a joint's rest rotation (X-Y-Z Euler angles in radians, R = Rz·Ry·Rx). The subtree turns
/// with the joint (children's offsets are in its frame); the pivot stays. Refused when the joint
/// does not exist or an angle is not finite.
class SetRestRotationCommand : public JointEditCommand
{
public:
    SetRestRotationCommand(Document *document, JointId joint, const Eigen::Vector3d &restRotation);
};

} // namespace marionette
