#pragma once

#include "movejointcommand.h"

#include <Eigen/Core>

#include <QString>

#include <vector>

namespace marionette {

class Rig;

/// The name of the other side for an H-Anim-style sided name ("l_knee" <-> "r_knee"), or an empty
/// string when `name` has no side prefix.
QString mirroredSideName(const QString &name);

/// The joint on the other side of `joint` (left is +X): matched by H-Anim name first
/// ("l_hip" <-> "r_hip"), then by joint name. Invalid when there is none (a centre joint).
JointId mirrorPartner(const Rig &rig, JointId joint);

/// `position` mirrored across the X = 0 plane (x -> -x).
Eigen::Vector3d mirroredAcrossX(const Eigen::Vector3d &position);

/// The moves the mirror mode makes when `joint` is moved to `worldPosition`: that move, plus
/// the partner's move to the mirrored position when `joint` has a partner.
std::vector<JointMove> mirroredJointMoves(const Rig &rig, JointId joint,
                                          const Eigen::Vector3d &worldPosition);

} // namespace marionette
