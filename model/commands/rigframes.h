#pragma once

#include "model/rig.h"

#include <Eigen/Core>

namespace marionette {

/// Rest world matrix of joint `id`; identity for an invalid id (the frame above the roots).
Eigen::Matrix4d restWorldMatrix(const Rig &rig, JointId id);

/// `worldPoint` in the coordinates of the rigid frame `frame`: Rᵀ·(p − t). Rig frames are rigid
/// (rotations and translations only), so this is the exact inverse without a 4×4 inversion.
Eigen::Vector3d pointInFrame(const Eigen::Matrix4d &frame, const Eigen::Vector3d &worldPoint);

/// True when every component is finite.
bool isFinite(const Eigen::Vector3d &v);

} // namespace marionette
