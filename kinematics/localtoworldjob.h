#pragma once

#include <Eigen/Core>

#include <span>
#include <string>

namespace marionette {

class Skeleton;

/// Forward kinematics over a whole skeleton in one pass, parents first:
/// W(i) = W(parent(i)) · L(i), L(i) = T(offset)·R(rest)·R(pose), roots: W = root · L.
/// The column-vector form of the paper's W = L · W_parent. No allocation in run().
struct LocalToWorldJob
{
    // Inputs.
    const Skeleton *skeleton = nullptr;
    /// Pose angles in radians, one per joint (size == jointCount()), or empty for the rest pose.
    std::span<const Eigen::Vector3d> angles;
    /// Transform applied above every root (model placement); identity by default. Any 4×4 works
    /// (the product is exact for affine joint matrices).
    Eigen::Matrix4d root = Eigen::Matrix4d::Identity();

    // Output: one world matrix per joint (size == jointCount()).
    std::span<Eigen::Matrix4d> world;

    /// True when the inputs and outputs fit; otherwise false and `error` says what is wrong.
    bool validate(std::string *error = nullptr) const;
    /// Computes `world`. Returns false (and does nothing) when validate() fails.
    bool run() const;
};

/// Inverse bind matrices: inverse of each joint's world matrix in the rest pose.
/// `out` must hold jointCount() matrices. No allocation.
bool computeInverseBindMatrices(const Skeleton &skeleton, std::span<Eigen::Matrix4d> out,
                                std::string *error = nullptr);

} // namespace marionette
