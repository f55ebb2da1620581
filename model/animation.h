#pragma once

#include "jointid.h"

#include <QHash>
#include <QString>

#include <array>
#include <vector>

namespace marionette {

/// One MS3D animation key: time in seconds, value = Euler radians (rotation) or a translation,
/// both relative to the joint's rest transform.
struct AnimationKey
{
    float time = 0.0f;
    std::array<float, 3> value{};
    friend bool operator==(const AnimationKey &, const AnimationKey &) = default;
};

/// The keys of one joint; rotation and translation channels are independent.
struct JointKeys
{
    std::vector<AnimationKey> rotation;
    std::vector<AnimationKey> translation;
    friend bool operator==(const JointKeys &, const JointKeys &) = default;
};

/// A named pose of the pose library: the pose the keys give at `frame` (MilkShape's 1-based
/// frames), so MilkShape shows it as that frame of the timeline. Names are unique.
struct NamedPose
{
    QString name;
    int frame = 1;
    friend bool operator==(const NamedPose &, const NamedPose &) = default;
};

/// MS3D keyframe animation: MilkShape's own keys (so MilkShape plays them) plus Marionette's pose
/// library (saved in the Marionette block). Keyed by joint so it survives joint reordering.
/// Sampling and editing: model/animationsampler.h, model/animationedit.h.
struct Animation
{
    float fps = 24.0f;
    /// The editor's current frame as MilkShape stores it (fCurrentTime).
    float currentTime = 1.0f;
    int totalFrames = 30;
    QHash<JointId, JointKeys> keys;
    /// The pose library, in the order the poses were stored.
    std::vector<NamedPose> namedPoses;

    int rotationKeyCount() const;
    int translationKeyCount() const;
    /// Bytes the keys hold (for the undo history's budget; an estimate).
    std::size_t memoryUsage() const;
    friend bool operator==(const Animation &, const Animation &) = default;
};

} // namespace marionette
