#include "animationedit.h"

#include "animationsampler.h"
#include "rig.h"

#include "kinematics/rotation.h"

#include <QCoreApplication>

#include <algorithm>
#include <cmath>
#include <set>

namespace marionette {

namespace {

/// Keys within this many frames of a frame sit on it.
constexpr double kSameFrame = 1e-3;

double fpsOf(const Animation &animation)
{
    return animation.fps < 1.0f ? 1.0 : double(animation.fps);
}

AnimationKey makeKey(double frame, double fps, const Eigen::Vector3d &value)
{
    AnimationKey key;
    key.time = static_cast<float>(frame / fps);
    for (int k = 0; k < 3; ++k)
        key.value[k] = static_cast<float>(value[k]);
    return key;
}

void setKey(std::vector<AnimationKey> &channel, double frame, double fps,
            const Eigen::Vector3d &value)
{
    const AnimationKey key = makeKey(frame, fps, value);
    for (AnimationKey &existing : channel) {
        if (std::abs(keyFrame(existing, fps) - frame) < kSameFrame) {
            existing = key;
            return;
        }
    }
    const auto at = std::upper_bound(
        channel.begin(), channel.end(), key,
        [](const AnimationKey &a, const AnimationKey &b) { return a.time < b.time; });
    channel.insert(at, key);
}

void removeKey(std::vector<AnimationKey> &channel, double frame, double fps)
{
    channel.erase(std::remove_if(channel.begin(), channel.end(),
                                 [&](const AnimationKey &k) {
                                     return std::abs(keyFrame(k, fps) - frame) < kSameFrame;
                                 }),
                  channel.end());
}

void dropEmpty(Animation &animation, JointId joint)
{
    const auto it = animation.keys.find(joint);
    if (it != animation.keys.end() && it->rotation.empty() && it->translation.empty())
        animation.keys.erase(it);
}

std::vector<JointId> ancestors(const Rig &rig, JointId joint)
{
    std::vector<JointId> out;
    const RigJoint *j = rig.joint(joint);
    for (const RigJoint *p = j ? rig.joint(j->parent) : nullptr; p; p = rig.joint(p->parent))
        out.push_back(p->id);
    return out;
}

void addKeyFrames(const Animation &animation, JointId joint, std::set<double> *frames)
{
    const auto it = animation.keys.constFind(joint);
    if (it == animation.keys.cend())
        return;
    for (const auto *channel : {&it->rotation, &it->translation}) {
        for (const AnimationKey &key : *channel)
            frames->insert(keyFrame(key, animation.fps));
    }
}

Eigen::Matrix4d restLocal(const RigJoint &j)
{
    Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
    m.topLeftCorner<3, 3>() = ballRotation(j.restRotation);
    m.topRightCorner<3, 1>() = j.offset;
    return m;
}

} // namespace

Animation withKeys(const Animation &animation, std::span<const KeyValue> values, int frame)
{
    Animation out = animation;
    const double fps = fpsOf(out);
    for (const KeyValue &v : values) {
        JointKeys &keys = out.keys[v.joint];
        setKey(keys.rotation, frame, fps, v.rotation);
        if (v.translation)
            setKey(keys.translation, frame, fps, *v.translation);
        else
            removeKey(keys.translation, frame, fps);
    }
    out.totalFrames = std::max(out.totalFrames, frame);
    return out;
}

Animation withPoseKeys(const Animation &animation, const Rig &rig, std::span<const JointId> joints,
                       int frame)
{
    std::vector<KeyValue> values;
    for (JointId id : joints) {
        if (const RigJoint *j = rig.joint(id))
            values.push_back({id, j->pose, std::nullopt});
    }
    return withKeys(animation, values, frame);
}

Animation withoutKeys(const Animation &animation, std::span<const JointId> joints, int frame)
{
    Animation out = animation;
    const double fps = fpsOf(out);
    for (JointId id : joints) {
        const auto it = out.keys.find(id);
        if (it == out.keys.end())
            continue;
        removeKey(it->rotation, frame, fps);
        removeKey(it->translation, frame, fps);
        dropEmpty(out, id);
    }
    return out;
}

int nextFreeFrame(const Animation &animation)
{
    int last = static_cast<int>(std::ceil(lastKeyFrame(animation) - kSameFrame));
    for (const NamedPose &p : animation.namedPoses)
        last = std::max(last, p.frame);
    return last + 1;
}

const NamedPose *findNamedPose(const Animation &animation, const QString &name)
{
    const auto it = std::find_if(animation.namedPoses.begin(), animation.namedPoses.end(),
                                 [&](const NamedPose &p) { return p.name == name; });
    return it == animation.namedPoses.end() ? nullptr : &*it;
}

std::optional<Animation> withNamedPose(const Animation &animation, const Rig &rig,
                                       const QString &name, int frame, QString *error)
{
    if (name.trimmed().isEmpty() || frame < 1) {
        if (error)
            *error = name.trimmed().isEmpty()
                         ? QCoreApplication::translate("AnimationEdit", "A pose needs a name.")
                         : QCoreApplication::translate(
                               "AnimationEdit", "Pose '%1' needs a frame of 1 or more (not %2).")
                               .arg(name)
                               .arg(frame);
        return std::nullopt;
    }
    std::vector<JointId> all;
    for (const RigJoint &j : rig.joints())
        all.push_back(j.id);
    Animation out = withPoseKeys(animation, rig, all, frame);
    auto it = std::find_if(out.namedPoses.begin(), out.namedPoses.end(),
                           [&](const NamedPose &p) { return p.name == name; });
    if (it != out.namedPoses.end())
        it->frame = frame;
    else
        out.namedPoses.push_back({name, frame});
    return out;
}

Animation withoutNamedPose(const Animation &animation, const Rig &rig, const QString &name,
                           bool removeKeys)
{
    const NamedPose *pose = findNamedPose(animation, name);
    if (!pose)
        return animation;
    const int frame = pose->frame;
    Animation out = animation;
    if (removeKeys) {
        std::vector<JointId> all;
        for (const RigJoint &j : rig.joints())
            all.push_back(j.id);
        out = withoutKeys(out, all, frame);
    }
    out.namedPoses.erase(std::remove_if(out.namedPoses.begin(), out.namedPoses.end(),
                                        [&](const NamedPose &p) { return p.name == name; }),
                         out.namedPoses.end());
    return out;
}

Animation reexpressedForHierarchy(const Animation &animation, const Rig &before, const Rig &after,
                                  std::span<const JointId> changed)
{
    Animation out = animation;
    for (auto it = out.keys.begin(); it != out.keys.end();) {
        if (!after.joint(it.key()))
            it = out.keys.erase(it);
        else
            ++it;
    }
    // Parents first, so a changed joint below another one sees its parent's new keys.
    std::vector<JointId> order(changed.begin(), changed.end());
    order.erase(std::remove_if(order.begin(), order.end(),
                               [&](JointId id) { return !after.joint(id) || !before.joint(id); }),
                order.end());
    std::sort(order.begin(), order.end(),
              [&](JointId a, JointId b) { return after.indexOf(a) < after.indexOf(b); });
    const double fps = fpsOf(animation);

    for (JointId id : order) {
        // Ancestors on one side only: common ones move both frames alike and cancel out.
        std::vector<JointId> above = ancestors(before, id), aboveAfter = ancestors(after, id);
        std::vector<JointId> differing;
        for (JointId a : above) {
            if (std::find(aboveAfter.begin(), aboveAfter.end(), a) == aboveAfter.end())
                differing.push_back(a);
        }
        for (JointId a : aboveAfter) {
            if (std::find(above.begin(), above.end(), a) == above.end())
                differing.push_back(a);
        }
        std::set<double> ancestorFrames;
        for (JointId a : differing) {
            addKeyFrames(animation, a, &ancestorFrames);
            addKeyFrames(out, a, &ancestorFrames);
        }
        if (ancestorFrames.empty())
            continue; // nothing above moves differently: the keys still mean the same motion
        std::set<double> frames = ancestorFrames;
        addKeyFrames(animation, id, &frames);
        for (double f = std::ceil(*frames.begin()); f < *frames.rbegin(); f += 1.0)
            frames.insert(f);

        const int jb = before.indexOf(id), ja = after.indexOf(id);
        const RigJoint &joint = after.joints()[ja];
        const int parent = after.indexOf(joint.parent);
        const Eigen::Matrix4d restInverse = restLocal(joint).inverse();
        const auto old = animation.keys.constFind(id);
        bool translates = old != animation.keys.cend() && !old->translation.empty();
        JointKeys keys;
        std::vector<Eigen::Vector3d> translations;
        Eigen::Vector3d previous = Eigen::Vector3d::Zero();
        double lastFrame = -INFINITY;
        for (double f : frames) {
            if (f - lastFrame < kSameFrame)
                continue; // the set may hold near-duplicates from float key times
            lastFrame = f;
            const Eigen::Matrix4d worldBefore = animatedWorldMatrices(animation, before, f)[jb];
            const Eigen::Matrix4d parentAfter = parent >= 0
                                                    ? animatedWorldMatrices(out, after, f)[parent]
                                                    : Eigen::Matrix4d::Identity().eval();
            // Local_anim = Local_rest · T(p)·R(r) must give the same world matrix.
            const Eigen::Matrix4d key = restInverse * parentAfter.inverse() * worldBefore;
            Eigen::Vector3d angles = previous;
            double best = INFINITY;
            for (Eigen::Vector3d s : ballAngleSolutions(key.topLeftCorner<3, 3>())) {
                for (int c = 0; c < 3; ++c)
                    s[c] = nearestTurn(s[c], previous[c]);
                if ((s - previous).squaredNorm() < best) {
                    best = (s - previous).squaredNorm();
                    angles = s;
                }
            }
            previous = angles;
            keys.rotation.push_back(makeKey(f, fps, angles));
            translations.push_back(key.topRightCorner<3, 1>());
            translates = translates || key.topRightCorner<3, 1>().norm() > 1e-9;
        }
        if (translates) {
            for (std::size_t k = 0; k < translations.size(); ++k) {
                AnimationKey t = keys.rotation[k];
                for (int c = 0; c < 3; ++c)
                    t.value[c] = static_cast<float>(translations[k][c]);
                keys.translation.push_back(t);
            }
        }
        out.keys.insert(id, keys);
    }
    return out;
}

} // namespace marionette
