#pragma once

#include <Eigen/Core>
#include <Eigen/StdVector>

#include <vector>

namespace marionette {

class Skeleton;

/// Work buffers for IkJob, sized once for a skeleton (the Pinocchio "data": the skeleton is the
/// const model). Reuse one IkData for many runs; run() never resizes it.
struct IkData
{
    IkData() = default;
    explicit IkData(const Skeleton &skeleton) { resize(skeleton); }

    /// (Re)allocates every buffer for `skeleton` (outside run(), so run() needs no allocation).
    void resize(const Skeleton &skeleton);
    /// Number of joints the buffers were sized for.
    int jointCapacity() const { return static_cast<int>(world.size()); }

    std::vector<Eigen::Matrix4d, Eigen::aligned_allocator<Eigen::Matrix4d>> world;
    /// Chain joints, root first; only the first chainLength entries are used.
    std::vector<int> chain;
    int chainLength = 0;
    /// Per degree of freedom of the chain: joint, axis and Jacobian column (DLS).
    std::vector<int> dofJoint;
    std::vector<int> dofAxis;
    std::vector<Eigen::Vector3d> jacobian;
    std::vector<double> step;
    std::vector<unsigned char> locked;
    /// Best pose found so far (restored at the end if the last iterate is worse).
    std::vector<Eigen::Vector3d> bestAngles;
};

} // namespace marionette
