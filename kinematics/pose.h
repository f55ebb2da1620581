#pragma once

#include "jointtype.h"

#include <Eigen/Core>

#include <vector>

namespace marionette {

class Skeleton;

/// Pose angles (radians) per joint, indexed like the skeleton: ball joints use (x, y, z), hinges
/// use x, fixed joints ignore theirs. A default-constructed entry (0, 0, 0) is the rest pose.
struct Pose
{
    std::vector<Eigen::Vector3d> angles;

    /// The rest pose of `skeleton` (all zeros).
    static Pose rest(const Skeleton &skeleton);
};

/// Moves every joint's angles into its DOF limits (DofLimits::project()). Appends to
/// `clampedJoints` (when given) the index of each joint whose angles changed. Returns the number of
/// joints clamped.
int clampToLimits(const Skeleton &skeleton, Pose &pose, std::vector<int> *clampedJoints = nullptr);

/// L = T(offset)·R(rest)·R(pose) for one joint given by its parts (implemented in
/// jointlocalmatrix.cpp; the editable rig in model/ uses it without building a Skeleton).
/// Ball: R(pose) = ballRotation(angles); hinge: rotation about `axis` by angles.x(); fixed: I.
Eigen::Matrix4d jointLocalMatrix(const Eigen::Vector3d &offset, const Eigen::Vector3d &restRotation,
                                 JointType type, const Eigen::Vector3d &axis,
                                 const Eigen::Vector3d &angles);

/// Pose rotation R(pose) of joint `joint`: Rz·Ry·Rx for a ball, the rotation about the axis for a
/// hinge, identity for a fixed joint.
Eigen::Matrix3d poseRotation(const Skeleton &skeleton, int joint, const Eigen::Vector3d &angles);

/// Local matrix of joint `joint`: L = T(offset)·R(rest)·R(pose).
Eigen::Matrix4d localMatrix(const Skeleton &skeleton, int joint, const Eigen::Vector3d &angles);

} // namespace marionette
