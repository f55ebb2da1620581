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
    /// Chain joints, top first and the end effector last; only the first chainLength are used.
    std::vector<int> chain;
    int chainLength = 0;
    /// Per chain joint (indexed like the skeleton): the world directions of its three pose
    /// axes (column k turns angle k; a hinge uses column 0), from the last forward pass.
    std::vector<Eigen::Matrix3d, Eigen::aligned_allocator<Eigen::Matrix3d>> axes;
    /// Per degree of freedom of the chain: joint, axis and Jacobian column (DLS).
    std::vector<int> dofJoint;
    std::vector<int> dofAxis;
    std::vector<Eigen::Vector3d> jacobian;
    std::vector<double> step;
    std::vector<unsigned char> locked;
    /// Best pose found so far (restored at the end if the last iterate is worse), and the pose
    /// before the last damped least squares step (restored when the step made things worse).
    std::vector<Eigen::Vector3d> bestAngles;
    std::vector<Eigen::Vector3d> previousAngles;
    /// Swing-twist joints are solved in their own coordinates (swing u, swing v, twist), where
    /// their limit is convex and its projection the nearest point: current, best and previous.
    std::vector<Eigen::Vector3d> swingTwist;
    std::vector<Eigen::Vector3d> bestSwingTwist;
    std::vector<Eigen::Vector3d> previousSwingTwist;
    /// Per swing-twist joint, during a damped least squares step: the rim tangent its swing
    /// slides along (zero when the swing moves freely).
    std::vector<Eigen::Vector2d> tangent;
};

} // namespace marionette
