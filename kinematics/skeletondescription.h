#pragma once

#include "doflimits.h"
#include "jointtype.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace marionette {

/// One joint as an author writes it: parent by name (empty = root), offset from the parent's
/// origin in the parent's frame (metres), rest rotation (radians, X-Y-Z as in ballRotation()),
/// joint type, hinge axis (unit, in the joint's rest frame) and DOF limits.
struct JointDescription
{
    std::string name;
    std::string parent;
    Eigen::Vector3d offset = Eigen::Vector3d::Zero();
    Eigen::Vector3d restRotation = Eigen::Vector3d::Zero();
    JointType type = JointType::Ball;
    Eigen::Vector3d axis = Eigen::Vector3d::UnitX();
    DofLimits limits;
};

/// A skeleton as a list of joints in any order; Skeleton::build() validates and sorts it.
struct SkeletonDescription
{
    std::vector<JointDescription> joints;
};

} // namespace marionette
