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
    DampedLeastSquares, ///< Δθ = Jᵀ(J·Jᵀ + λ²·I)⁻¹·e over the whole chain, CCD as a fallback
};

/// What an IK run achieved.
struct IkResult
{
    bool converged = false; ///< error <= tolerance
    int iterations = 0;     ///< sweeps (CCD) or steps (DLS) taken
    double error = 0.0;     ///< final distance from effector to target, metres
    int restarts = 0;       ///< times the solver started again from another legal pose
    int ccdSweeps = 0;      ///< CCD sweeps run (all of them for Ccd; the fallback's for DLS)
};

/// Moves an end effector towards a target by changing the angles of a chain of joints above it
/// (ChainSelection in kinematicchain.h: up to `chainRoot`, at most `chainLength` joints, never
/// moving a `pinned` joint); the other joints keep their angles. The search starts from the
/// given angles (warm start). Every chain joint goes through DofLimits::project() at the start
/// and after every iteration, so a result never violates the limits. Damped least squares
/// adapts its damping (Levenberg-Marquardt style: a step that makes the error worse is undone
/// and damped more); when it stalls, CCD sweeps take over for a while, and when both stall the
/// solver restarts from other legal poses a few times (within maxIterations). The best pose found
/// is returned, so an unreachable target ends stretched towards it with `error` = the remaining
/// distance. Work buffers live in `data` (IkData sized for the skeleton): no allocation in run().
struct IkJob
{
    // Inputs.
    const Skeleton *skeleton = nullptr;
    IkMethod method = IkMethod::DampedLeastSquares;
    /// End effector joint and the point in its frame that should reach the target. The end
    /// effector's own angles move only when the offset is not zero (they cannot move its pivot).
    int endEffector = -1;
    Eigen::Vector3d effectorOffset = Eigen::Vector3d::Zero();
    /// Highest joint that may move; -1 = up to the root of the end effector's tree.
    int chainRoot = -1;
    /// Most joints above the end effector that may move; 0 = as many as the rest allows.
    int chainLength = 0;
    /// Joints that stay where they are (see ChainSelection).
    std::span<const int> pinned;
    /// Target in model space (the frame `root` maps the skeleton into).
    Eigen::Vector3d target = Eigen::Vector3d::Zero();
    Eigen::Matrix4d root = Eigen::Matrix4d::Identity();
    int maxIterations = 100;
    /// Converged when the effector is within this distance of the target (metres).
    double tolerance = 1e-4;
    /// Initial λ of damped least squares, metres (ignored by CCD). Larger is steadier near
    /// singular poses, smaller converges faster; the solver adapts it as it goes.
    double damping = 0.05;
    /// Whether damped least squares falls back to CCD sweeps when it stalls.
    bool ccdFallback = true;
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
