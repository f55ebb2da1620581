#pragma once

#include "pose.h"

#include <Eigen/Core>

#include <cstdint>
#include <random>
#include <span>

namespace marionette {

class Skeleton;
struct DofLimits;

/// Seeded random poses within each joint's DOF limits (the seed paper's "random simulation" of
/// chains). Euler box and hinge: uniform in each range (free axes draw from [-π, π], every
/// orientation once, not twice; locked axes hold their lock value). Swing-twist: uniform over
/// rotations (the Haar measure) restricted to the limits, by rejection: the bone direction is
/// uniform on the sphere cap that holds the swing region and is kept when its swing lies inside
/// the region, and the twist is uniform in its interval (under the Haar measure the bone
/// direction and the twist about it are independent and uniform). Axes a joint type does not use
/// stay 0. The sequence depends only on the seed, on every platform (the engine is mt19937_64
/// and the mapping to [0, 1) is our own).
class RandomPose
{
public:
    explicit RandomPose(std::uint64_t seed = 1);

    /// A new random pose for `skeleton`.
    Pose generate(const Skeleton &skeleton);
    /// Same, into a caller buffer of jointCount() entries (no allocation).
    void generate(const Skeleton &skeleton, std::span<Eigen::Vector3d> angles);
    /// New random angles for the listed joints only (the others keep theirs); no allocation.
    void generate(const Skeleton &skeleton, std::span<const int> joints,
                  std::span<Eigen::Vector3d> angles);
    /// Random legal angles of one joint.
    Eigen::Vector3d jointAngles(const DofLimits &limits, JointType type);
    /// Uniform in [lo, hi).
    double uniform(double lo, double hi);

private:
    Eigen::Vector3d swingTwistAngles(const DofLimits &limits);

    std::mt19937_64 m_engine;
};

} // namespace marionette
