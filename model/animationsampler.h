#pragma once

#include "animation.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <vector>

namespace marionette {

class Rig;

/// How a translation channel is interpolated between two keys (rotations always slerp).
enum class KeyInterpolation {
    /// As MilkShape's viewer plays keys (msModel::EvaluateJoint): Hermite with each key's
    /// tangent from its neighbours (looped at the ends, split by the key intervals), zero
    /// tangents when the channel has two keys or fewer.
    MilkShape,
    /// Straight lines between keys (Irrlicht's playback).
    Linear,
};

/// One joint's animation at one frame, relative to its rest transform:
/// Local_anim = T(offset)·R(rest) · T(translation)·R(rotation) (MilkShape's key composition).
struct JointSample
{
    Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
    Eigen::Vector3d translation = Eigen::Vector3d::Zero();
};

/// The rotation channel at `frame`, as MilkShape's viewer evaluates it: key frames are
/// time × fps (fps below 1 counts as 1); before the first key the first is held, from the last key
/// on the last; between key i and i + 1 (the first i with t_i ≤ frame < t_i+1) the two Euler keys,
/// as quaternions, are slerped along the shorter arc. No keys: identity.
Eigen::Quaterniond sampleRotation(const std::vector<AnimationKey> &keys, double frame, double fps);
/// The translation channel at `frame` (same key search; see KeyInterpolation). No keys: zero.
Eigen::Vector3d sampleTranslation(const std::vector<AnimationKey> &keys, double frame, double fps,
                                  KeyInterpolation interpolation = KeyInterpolation::MilkShape);

/// Every rig joint's sample at `frame`, rig order (joints without keys: identity).
std::vector<JointSample>
sampleAnimation(const Animation &animation, const Rig &rig, double frame,
                KeyInterpolation interpolation = KeyInterpolation::MilkShape);
/// World matrices of the animated skeleton at `frame`, rig order (the preview pose is not
/// applied: keys replace it, as in MilkShape).
std::vector<Eigen::Matrix4d>
animatedWorldMatrices(const Animation &animation, const Rig &rig, double frame,
                      KeyInterpolation interpolation = KeyInterpolation::MilkShape);
/// The rotation channels at `frame` as pose angles (X-Y-Z radians, rig order), for posing the
/// rig at a frame; the translation channels are not part of a pose.
std::vector<Eigen::Vector3d> sampledPoseAngles(const Animation &animation, const Rig &rig,
                                               double frame);

/// Frame of a key (time × fps, fps below 1 counting as 1, as the viewer does).
double keyFrame(const AnimationKey &key, double fps);
/// The last frame any key of `animation` sits on (0 without keys).
double lastKeyFrame(const Animation &animation);

} // namespace marionette
