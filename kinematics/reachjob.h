#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <span>
#include <string>

namespace marionette {

class Skeleton;

/// The reach envelope of an end effector (the seed paper's ergonomics application): the effector
/// point of `points.size()` random poses of a chain, each joint of the chain drawn within its
/// limits by RandomPose (seeded), the other joints held at `angles`. The chain is chosen as for
/// IK (ChainSelection: up to `chainRoot`, at most `chainLength` joints above the effector, never
/// moving a `pinned` joint). Work buffers are the caller's: no allocation in run().
struct ReachJob
{
    // Inputs.
    const Skeleton *skeleton = nullptr;
    int endEffector = -1;
    /// Point in the effector's frame that is sampled; when not zero the effector's own angles
    /// are drawn too.
    Eigen::Vector3d effectorOffset = Eigen::Vector3d::Zero();
    int chainRoot = -1;
    int chainLength = 0;
    std::span<const int> pinned;
    Eigen::Matrix4d root = Eigen::Matrix4d::Identity();
    std::uint64_t seed = 1;

    // Work buffers (jointCount() entries each). `angles` is also an input: the pose of the joints
    // outside the chain (and the start of those in it); it holds the last sample afterwards.
    std::span<Eigen::Vector3d> angles;
    std::span<Eigen::Matrix4d> world;
    std::span<int> chain;

    // Output: one effector position per sample, in model space.
    std::span<Eigen::Vector3d> points;

    bool validate(std::string *error = nullptr) const;
    /// Samples; false (and does nothing) when validate() fails.
    bool run() const;
};

} // namespace marionette
