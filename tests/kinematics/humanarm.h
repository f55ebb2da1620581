#pragma once

// A 7-joint human arm with limits, shared by the IK and reach tests and the IK benchmarks
// (tests/bench includes this file; it needs only the kinematics library). It hangs down (−Y) from
// a chest in the H-Anim I-pose: clavicle (ball), shoulder (ball: an Euler box or swing-twist),
// elbow (hinge about X), forearm twist (hinge about Y), wrist (ball with a locked twist), hand
// (ball) and finger (hinge), ending in a fixed fingertip 0.05 m below the finger. Reach from the
// clavicle: 0.15 + 0.28 + 0.12 + 0.13 + 0.05 + 0.04 + 0.05 = 0.82 m (offsets' lengths).

#include "kinematics/skeleton.h"
#include "kinematics/skeletondescription.h"

#include <numbers>

namespace testsupport {

inline marionette::AxisLimit degreeRange(double lo, double hi)
{
    constexpr double d = std::numbers::pi / 180.0;
    return {lo * d, hi * d};
}

inline marionette::SkeletonDescription humanArm(bool swingTwistShoulder = false)
{
    using namespace marionette;
    auto joint = [](const char *name, const char *parent, JointType type, Eigen::Vector3d offset) {
        JointDescription j;
        j.name = name;
        j.parent = parent;
        j.type = type;
        j.offset = offset;
        return j;
    };
    SkeletonDescription d;
    d.joints = {joint("chest", "", JointType::Ball, {0, 1.3, 0}),
                joint("clavicle", "chest", JointType::Ball, {0.03, 0.15, 0.02}),
                joint("shoulder", "clavicle", JointType::Ball, {0.15, 0.02, -0.01}),
                joint("elbow", "shoulder", JointType::Hinge, {0, -0.28, 0}),
                joint("forearm", "elbow", JointType::Hinge, {0, -0.12, 0}),
                joint("wrist", "forearm", JointType::Ball, {0, -0.13, 0}),
                joint("hand", "wrist", JointType::Ball, {0, -0.05, 0.005}),
                joint("finger", "hand", JointType::Hinge, {0, -0.04, 0}),
                joint("fingertip", "finger", JointType::Fixed, {0, -0.05, 0})};
    d.joints[1].limits.axis = {degreeRange(-15, 15), degreeRange(-20, 20), degreeRange(-10, 30)};
    DofLimits &shoulder = d.joints[2].limits;
    shoulder.axis = {degreeRange(-180, 60), degreeRange(-70, 90), degreeRange(-30, 160)};
    if (swingTwistShoulder) {
        constexpr double deg = std::numbers::pi / 180.0;
        shoulder.mode = LimitMode::SwingTwist;
        shoulder.swingTwist = SwingTwistLimit::aroundAxis({0, -1, 0});
        shoulder.swingTwist.twist = degreeRange(-80, 80);
        shoulder.swingTwist.swing = {110 * deg, 95 * deg, 45 * deg, 70 * deg};
    }
    d.joints[3].axis = {1, 0, 0};
    d.joints[3].limits.axis[0] = degreeRange(-150, 0);
    d.joints[4].axis = {0, 1, 0};
    d.joints[4].limits.axis[0] = degreeRange(-80, 80);
    d.joints[5].limits.axis = {degreeRange(-70, 80), degreeRange(-10, 10), degreeRange(-20, 30)};
    d.joints[5].limits.locked[1] = true;
    d.joints[6].limits.axis = {degreeRange(-30, 30), degreeRange(-5, 5), degreeRange(-10, 10)};
    d.joints[7].axis = {1, 0, 0};
    d.joints[7].limits.axis[0] = degreeRange(-90, 0);
    return d;
}

} // namespace testsupport
