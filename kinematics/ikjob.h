#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <span>
#include <string>

namespace marionette {

class Skeleton;
struct IkData;

/// Inverse kinematics solver.
enum class IkMethod : std::uint8_t {
    Ccd,                ///< cyclic coordinate descent, one axis at a time, end effector first
    DampedLeastSquares, ///< Δθ = Jᵀ(J·Jᵀ + λ²·I)⁻¹·e over the whole chain
};

/// What an IK run achieved.
struct IkResult
{
    bool converged = false; ///< error <= tolerance
    int iterations = 0;     ///< sweeps (CCD) or steps (DLS) taken
    double error = 0.0;     ///< final distance from effector to target, metres
};

/// Moves an end effector towards a target by changing the angles of the chain from `chainRoot`
/// to `endEffector` (joints outside the chain keep their angles). Angles are clamped to the DOF
/// limits at the start and after every iteration, so a result never violates them. When the
/// error stops shrinking the solver restarts from other legal poses a few times (within
/// maxIterations); the best pose found is returned, so an unreachable target ends stretched
/// towards it with `error` = the distance beyond reach. Work buffers live in `data` (IkData sized
/// for the skeleton): no allocation in run().
struct IkJob
{
    // Inputs.
    const Skeleton *skeleton = nullptr;
    IkMethod method = IkMethod::DampedLeastSquares;
    /// End effector joint and the point in its frame that should reach the target.
    int endEffector = -1;
    Eigen::Vector3d effectorOffset = Eigen::Vector3d::Zero();
    /// First joint that may move; -1 = the root of the end effector's tree.
    int chainRoot = -1;
    /// Target in model space (the frame `root` maps the skeleton into).
    Eigen::Vector3d target = Eigen::Vector3d::Zero();
    Eigen::Matrix4d root = Eigen::Matrix4d::Identity();
    int maxIterations = 100;
    /// Converged when the effector is within this distance of the target (metres).
    double tolerance = 1e-4;
    /// λ of damped least squares, metres (ignored by CCD). Larger is steadier near singular
    /// poses, smaller converges faster.
    double damping = 0.05;
    /// Work buffers (see IkData).
    IkData *data = nullptr;

    // In/out: the pose, one entry per joint (radians); starts the search, receives the result.
    std::span<Eigen::Vector3d> angles;

    // Output.
    IkResult result;

    bool validate(std::string *error = nullptr) const;
    /// Solves; false (and does nothing) when validate() fails.
    bool run();
};

} // namespace marionette
