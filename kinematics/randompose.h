#pragma once

#include "pose.h"

#include <Eigen/Core>

#include <cstdint>
#include <random>
#include <span>

namespace marionette {

class Skeleton;

/// Seeded random poses, uniform within each joint's DOF limits (the seed paper's "random
/// simulation" of chains). Free axes draw from [-π, π] (every orientation once, not twice).
/// Axes a joint type does not use stay 0. The sequence depends only on the seed, on every
/// platform (the engine is mt19937_64 and the mapping to [0, 1) is our own).
class RandomPose
{
public:
    explicit RandomPose(std::uint64_t seed = 1);

    /// A new random pose for `skeleton`.
    Pose generate(const Skeleton &skeleton);
    /// Same, into a caller buffer of jointCount() entries (no allocation).
    void generate(const Skeleton &skeleton, std::span<Eigen::Vector3d> angles);
    /// Uniform in [lo, hi).
    double uniform(double lo, double hi);

private:
    std::mt19937_64 m_engine;
};

} // namespace marionette
