#pragma once

#include "model/jointid.h"

#include <Eigen/Core>

#include <optional>
#include <span>

namespace marionette {

class Rig;
struct RigJoint;

/// R(pose) of a joint for `angles`: Rz·Ry·Rx for a ball, the rotation about the hinge axis for a
/// hinge, the identity for a fixed joint.
Eigen::Matrix3d jointPoseRotation(const RigJoint &joint, const Eigen::Vector3d &angles);

/// Where a joint's pose acts, in model space, for the gizmos and the pose tools.
struct JointFrame
{
    int index = -1;
    /// The posed pivot.
    Eigen::Vector3d pivot = Eigen::Vector3d::Zero();
    /// The frame R(pose) acts in: the posed parent's rotation times R(rest). Limits are
    /// expressed in it (they constrain R(pose)).
    Eigen::Matrix3d restFrame = Eigen::Matrix3d::Identity();
    /// The pose angles the frame was built for (the joint's, or the override).
    Eigen::Vector3d angles = Eigen::Vector3d::Zero();
    /// Unit direction of the bone in the joint's own rest frame (towards its first child, or
    /// along its parent's bone for a leaf, +Y for a lone root).
    Eigen::Vector3d boneLocal = Eigen::Vector3d::UnitY();

    /// The bone's direction in model space for pose angles `a`.
    Eigen::Vector3d boneDirection(const RigJoint &joint, const Eigen::Vector3d &a) const;

    /// The frame of `joint` in the pose `posedWorld` (Rig::posedWorldMatrices() order); with
    /// `angles`, as if the joint had those pose angles (its parent's frame does not change).
    static std::optional<JointFrame> of(const Rig &rig, std::span<const Eigen::Matrix4d> posedWorld,
                                        JointId joint, const Eigen::Vector3d *angles = nullptr);
};

/// The Euler angles of a ball joint's rotation `rotation` nearest `near` (of both solutions,
/// each angle taken to the whole turn nearest `near`'s).
Eigen::Vector3d ballAnglesNear(const Eigen::Matrix3d &rotation, const Eigen::Vector3d &near);

} // namespace marionette
