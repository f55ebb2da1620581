#pragma once

#include "animation.h"

#include <Eigen/Core>
#include <QString>

#include <optional>
#include <span>
#include <vector>

namespace marionette {

class Rig;

/// One joint's key values at a frame: rotation as X-Y-Z Euler radians (the pose angles), and a
/// translation when the joint moves (MS3D keys are relative to the rest transform).
struct KeyValue
{
    JointId joint;
    Eigen::Vector3d rotation = Eigen::Vector3d::Zero();
    std::optional<Eigen::Vector3d> translation;
};

// Key editing as pure functions: each returns the new Animation, which SetAnimationCommand
// swaps in (its undo swaps the old one back). Frames are MilkShape's 1-based frames; a key sits
// on frame f when time = f / fps. Keys stay sorted by time and one frame holds at most one key
// per channel (a key within 1/1000 of a frame of `frame` is replaced).

/// `animation` with a key per value at `frame` (rotation always, translation when given; a
/// translation key at the frame is removed when the value has none). totalFrames grows to cover
/// the frame.
Animation withKeys(const Animation &animation, std::span<const KeyValue> values, int frame);
/// Keys for `joints` at `frame` from the rig's preview poses (rotation only).
Animation withPoseKeys(const Animation &animation, const Rig &rig, std::span<const JointId> joints,
                       int frame);
/// `animation` without the keys of `joints` at `frame` (both channels).
Animation withoutKeys(const Animation &animation, std::span<const JointId> joints, int frame);

/// The pose library. A named pose is a frame holding a rotation key for every joint; storing one
/// writes those keys (the rig's preview poses) at `frame` and records the name, replacing a pose
/// of the same name. Returns nullopt with a translated reason for an empty name or a frame < 1.
std::optional<Animation> withNamedPose(const Animation &animation, const Rig &rig,
                                       const QString &name, int frame, QString *error = nullptr);
/// The first frame after every key and named pose: where a new named pose goes by default.
int nextFreeFrame(const Animation &animation);
/// `animation` without the named pose `name` (and its keys when `removeKeys`).
Animation withoutNamedPose(const Animation &animation, const Rig &rig, const QString &name,
                           bool removeKeys);
/// The named pose `name`, or nullptr.
const NamedPose *findNamedPose(const Animation &animation, const QString &name);

/// Re-expresses the keys of the joints in `changed` after a hierarchy edit (a joint removed, a
/// joint moved under another parent) so every joint keeps its animated world transform. `before`
/// and `after` are the rig around the edit (same ids; rest world transforms preserved, as
/// Rig::removeJoint() and ReparentJointCommand do). A changed joint whose old and new ancestors
/// hold no keys keeps its keys as they are (they are relative to an unchanged world frame);
/// otherwise it gets keys at every frame from the first to the last key of itself and those
/// ancestors (and at fractional key frames), matching the world transform exactly at those
/// frames. Keys of joints no longer in `after` are dropped.
Animation reexpressedForHierarchy(const Animation &animation, const Rig &before, const Rig &after,
                                  std::span<const JointId> changed);

} // namespace marionette
