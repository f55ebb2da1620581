#include "animationsampler.h"

#include "rig.h"

#include "kinematics/pose.h"
#include "kinematics/rotation.h"

#include <algorithm>

namespace marionette {

namespace {

double effectiveFps(double fps)
{
    return fps < 1.0 ? 1.0 : fps; // the viewer's clamp
}

Eigen::Vector3d valueOf(const AnimationKey &key)
{
    return {key.value[0], key.value[1], key.value[2]};
}

Eigen::Quaterniond rotationOf(const AnimationKey &key)
{
    return Eigen::Quaterniond(ballRotation(valueOf(key)));
}

/// The viewer's key search: the first i with frame(i) ≤ frame < frame(i + 1), or -1.
int segmentAt(const std::vector<AnimationKey> &keys, double frame, double fps)
{
    for (std::size_t i = 0; i + 1 < keys.size(); ++i) {
        if (frame >= keyFrame(keys[i], fps) && frame < keyFrame(keys[i + 1], fps))
            return static_cast<int>(i);
    }
    return -1;
}

/// Hermite tangents (incoming, outgoing) of key k, as msModel::SetupTangents() computes them.
void tangents(const std::vector<AnimationKey> &keys, int k, double fps, Eigen::Vector3d *in,
              Eigen::Vector3d *out)
{
    const int n = static_cast<int>(keys.size());
    if (n <= 2) {
        in->setZero();
        out->setZero();
        return;
    }
    const int k0 = k == 0 ? n - 1 : k - 1; // looped at the ends
    const int k2 = k + 1 == n ? 0 : k + 1;
    const Eigen::Vector3d t = valueOf(keys[k2]) - valueOf(keys[k0]);
    const double dt1 = keyFrame(keys[k], fps) - keyFrame(keys[k0], fps);
    const double dt2 = keyFrame(keys[k2], fps) - keyFrame(keys[k], fps);
    const double dt = dt1 + dt2;
    *in = t * (dt1 / dt);
    *out = t * (dt2 / dt);
}

} // namespace

double keyFrame(const AnimationKey &key, double fps)
{
    return double(key.time) * effectiveFps(fps);
}

double lastKeyFrame(const Animation &animation)
{
    double last = 0.0;
    for (const JointKeys &k : animation.keys) {
        for (const auto *channel : {&k.rotation, &k.translation}) {
            for (const AnimationKey &key : *channel)
                last = std::max(last, keyFrame(key, animation.fps));
        }
    }
    return last;
}

Eigen::Quaterniond sampleRotation(const std::vector<AnimationKey> &keys, double frame, double fps)
{
    if (keys.empty())
        return Eigen::Quaterniond::Identity();
    const int i = segmentAt(keys, frame, fps);
    if (i < 0)
        return rotationOf(frame < keyFrame(keys.front(), fps) ? keys.front() : keys.back());
    const double t =
        (frame - keyFrame(keys[i], fps)) / (keyFrame(keys[i + 1], fps) - keyFrame(keys[i], fps));
    // Eigen's slerp takes the shorter arc, as QuaternionSlerp's sign test does.
    return rotationOf(keys[i]).slerp(t, rotationOf(keys[i + 1]));
}

Eigen::Vector3d sampleTranslation(const std::vector<AnimationKey> &keys, double frame, double fps,
                                  KeyInterpolation interpolation)
{
    if (keys.empty())
        return Eigen::Vector3d::Zero();
    const int i = segmentAt(keys, frame, fps);
    if (i < 0)
        return valueOf(frame < keyFrame(keys.front(), fps) ? keys.front() : keys.back());
    const double t =
        (frame - keyFrame(keys[i], fps)) / (keyFrame(keys[i + 1], fps) - keyFrame(keys[i], fps));
    const Eigen::Vector3d p0 = valueOf(keys[i]), p1 = valueOf(keys[i + 1]);
    if (interpolation == KeyInterpolation::Linear)
        return p0 + t * (p1 - p0);
    Eigen::Vector3d in0, out0, in1, out1;
    tangents(keys, i, fps, &in0, &out0);
    tangents(keys, i + 1, fps, &in1, &out1);
    const double t2 = t * t, t3 = t2 * t;
    const double h1 = 2 * t3 - 3 * t2 + 1, h2 = -2 * t3 + 3 * t2;
    const double h3 = t3 - 2 * t2 + t, h4 = t3 - t2;
    return h1 * p0 + h3 * out0 + h2 * p1 + h4 * in1;
}

std::vector<JointSample> sampleAnimation(const Animation &animation, const Rig &rig, double frame,
                                         KeyInterpolation interpolation)
{
    std::vector<JointSample> samples(rig.jointCount());
    for (int i = 0; i < rig.jointCount(); ++i) {
        const auto it = animation.keys.constFind(rig.joints()[i].id);
        if (it == animation.keys.cend())
            continue;
        samples[i].rotation = sampleRotation(it->rotation, frame, animation.fps);
        samples[i].translation =
            sampleTranslation(it->translation, frame, animation.fps, interpolation);
    }
    return samples;
}

std::vector<Eigen::Matrix4d> animatedWorldMatrices(const Animation &animation, const Rig &rig,
                                                   double frame, KeyInterpolation interpolation)
{
    const std::vector<JointSample> samples = sampleAnimation(animation, rig, frame, interpolation);
    std::vector<Eigen::Matrix4d> world(rig.jointCount());
    for (int i = 0; i < rig.jointCount(); ++i) {
        const RigJoint &j = rig.joints()[i];
        Eigen::Matrix4d rest = Eigen::Matrix4d::Identity();
        rest.topLeftCorner<3, 3>() = ballRotation(j.restRotation);
        rest.topRightCorner<3, 1>() = j.offset;
        Eigen::Matrix4d key = Eigen::Matrix4d::Identity();
        key.topLeftCorner<3, 3>() = samples[i].rotation.toRotationMatrix();
        key.topRightCorner<3, 1>() = samples[i].translation;
        const int parent = rig.indexOf(j.parent);
        world[i] = (parent >= 0 ? world[parent] : Eigen::Matrix4d::Identity()) * rest * key;
    }
    return world;
}

std::vector<Eigen::Vector3d> sampledPoseAngles(const Animation &animation, const Rig &rig,
                                               double frame)
{
    std::vector<Eigen::Vector3d> angles(rig.jointCount(), Eigen::Vector3d::Zero());
    const std::vector<JointSample> samples = sampleAnimation(animation, rig, frame);
    for (int i = 0; i < rig.jointCount(); ++i) {
        const auto it = animation.keys.constFind(rig.joints()[i].id);
        if (it == animation.keys.cend() || it->rotation.empty())
            continue;
        // The Euler solution nearest the key at or before the frame, so a key read back gives
        // its own angles.
        int k = segmentAt(it->rotation, frame, animation.fps);
        if (k < 0)
            k = frame < keyFrame(it->rotation.front(), animation.fps)
                    ? 0
                    : static_cast<int>(it->rotation.size()) - 1;
        const Eigen::Vector3d near = valueOf(it->rotation[k]);
        Eigen::Vector3d best = near;
        double bestDistance = INFINITY;
        for (Eigen::Vector3d s : ballAngleSolutions(samples[i].rotation.toRotationMatrix())) {
            for (int c = 0; c < 3; ++c)
                s[c] = nearestTurn(s[c], near[c]);
            if ((s - near).squaredNorm() < bestDistance) {
                bestDistance = (s - near).squaredNorm();
                best = s;
            }
        }
        angles[i] = best;
    }
    return angles;
}

} // namespace marionette
