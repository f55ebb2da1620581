#pragma once

// Shared helpers of the kinematics tests: random skeletons and an independent, deliberately
// naive FK reference (recursive over the description by name, Eigen::AngleAxis rotations), so
// the library is never checked against itself.

#include "kinematics/skeleton.h"
#include "kinematics/skeletondescription.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <numbers>
#include <random>
#include <string>
#include <vector>

namespace testsupport {

struct RandomSkeletonOptions
{
    double ballShare = 0.6;  // share of ball joints
    double hingeShare = 0.3; // share of hinges; the rest are fixed joints
    bool shuffle = true;     // description order random (Skeleton::build must sort)
    bool restRotations = true;
    bool chain = false; // one chain (parent = previous) instead of a random tree
};

inline double uniform(std::mt19937_64 &rng, double lo, double hi)
{
    return std::uniform_real_distribution<double>(lo, hi)(rng);
}

inline Eigen::Vector3d randomVector(std::mt19937_64 &rng, double lo, double hi)
{
    return {uniform(rng, lo, hi), uniform(rng, lo, hi), uniform(rng, lo, hi)};
}

inline Eigen::Vector3d randomUnit(std::mt19937_64 &rng)
{
    Eigen::Vector3d v;
    do {
        v = randomVector(rng, -1, 1);
    } while (v.norm() < 0.1 || v.norm() > 1.0);
    return v.normalized();
}

/// A random tree of `count` joints named "j0".."jN" (j0 is a root; ~1 in 8 others are extra
/// roots unless `chain`), offsets on all axes, rest rotations, mixed joint types.
/// "j<i>" (appended rather than `"j" + std::to_string(i)`, which trips GCC 12's false -Wrestrict).
inline std::string jointName(int i)
{
    std::string name("j");
    name += std::to_string(i);
    return name;
}

inline marionette::SkeletonDescription randomDescription(std::mt19937_64 &rng, int count,
                                                         const RandomSkeletonOptions &o = {})
{
    marionette::SkeletonDescription d;
    for (int i = 0; i < count; ++i) {
        marionette::JointDescription j;
        j.name = jointName(i);
        if (i > 0) {
            if (o.chain)
                j.parent = jointName(i - 1);
            else if (std::uniform_int_distribution<int>(0, 7)(rng) != 0)
                j.parent = jointName(std::uniform_int_distribution<int>(0, i - 1)(rng));
        }
        j.offset = randomVector(rng, -0.3, 0.3);
        if (o.restRotations)
            j.restRotation = randomVector(rng, -std::numbers::pi, std::numbers::pi);
        const double t = uniform(rng, 0, 1);
        if (t < o.ballShare) {
            j.type = marionette::JointType::Ball;
        } else if (t < o.ballShare + o.hingeShare) {
            j.type = marionette::JointType::Hinge;
            j.axis = randomUnit(rng) * uniform(rng, 0.5, 2.0); // build() must normalise
        } else {
            j.type = marionette::JointType::Fixed;
        }
        d.joints.push_back(j);
    }
    if (o.shuffle)
        std::shuffle(d.joints.begin(), d.joints.end(), rng);
    return d;
}

/// Random angles (radians) for every joint, uniform in [-range, range].
inline std::vector<Eigen::Vector3d> randomAngles(std::mt19937_64 &rng, int count, double range)
{
    std::vector<Eigen::Vector3d> a(count);
    for (Eigen::Vector3d &v : a)
        v = randomVector(rng, -range, range);
    return a;
}

/// R = Rz(z)·Ry(y)·Rx(x) built from Eigen's AngleAxis (independent of kinematics/rotation.cpp).
inline Eigen::Matrix3d eigenBall(const Eigen::Vector3d &a)
{
    return (Eigen::AngleAxisd(a.z(), Eigen::Vector3d::UnitZ()) *
            Eigen::AngleAxisd(a.y(), Eigen::Vector3d::UnitY()) *
            Eigen::AngleAxisd(a.x(), Eigen::Vector3d::UnitX()))
        .toRotationMatrix();
}

/// Naive recursive FK over a description: W = W_parent · T(offset)·R(rest)·R(pose), traversing
/// children by name. `angles` is indexed like description.joints. Result indexed likewise.
inline std::vector<Eigen::Matrix4d>
naiveWorld(const marionette::SkeletonDescription &d, const std::vector<Eigen::Vector3d> &angles,
           const Eigen::Matrix4d &root = Eigen::Matrix4d::Identity())
{
    std::multimap<std::string, int> children;
    for (int i = 0; i < static_cast<int>(d.joints.size()); ++i)
        children.emplace(d.joints[i].parent, i);
    std::vector<Eigen::Matrix4d> world(d.joints.size(), Eigen::Matrix4d::Zero());
    std::function<void(int, const Eigen::Matrix4d &)> visit = [&](int i,
                                                                  const Eigen::Matrix4d &parent) {
        const marionette::JointDescription &j = d.joints[i];
        // Plain 4×4 products (Eigen's Transform * Matrix3d is ambiguous to read).
        Eigen::Matrix4d translation = Eigen::Matrix4d::Identity();
        translation.topRightCorner<3, 1>() = j.offset;
        Eigen::Matrix4d rest = Eigen::Matrix4d::Identity();
        rest.topLeftCorner<3, 3>() = eigenBall(j.restRotation);
        Eigen::Matrix4d pose = Eigen::Matrix4d::Identity();
        switch (j.type) {
        case marionette::JointType::Ball:
            pose.topLeftCorner<3, 3>() = eigenBall(angles[i]);
            break;
        case marionette::JointType::Hinge:
            pose.topLeftCorner<3, 3>() =
                Eigen::AngleAxisd(angles[i].x(), j.axis.normalized()).toRotationMatrix();
            break;
        case marionette::JointType::Fixed:
            break;
        }
        const Eigen::Matrix4d local = translation * rest * pose;
        world[i] = parent * local;
        const auto range = children.equal_range(j.name);
        for (auto it = range.first; it != range.second; ++it)
            visit(it->second, world[i]);
    };
    const auto roots = children.equal_range(std::string());
    for (auto it = roots.first; it != roots.second; ++it)
        visit(it->second, root);
    return world;
}

/// Largest absolute entry difference.
inline double maxDiff(const Eigen::Matrix4d &a, const Eigen::Matrix4d &b)
{
    return (a - b).cwiseAbs().maxCoeff();
}

} // namespace testsupport
