#pragma once

// Internal to the IK job (ikjob.cpp, iksolver.cpp, iksolverdls.cpp): one run of IkJob's solver.
// Everything it touches lives in IkData or on the stack (run() does not allocate). The damped
// least squares step and its active set are in iksolverdls.cpp, the rest in iksolver.cpp.

#include "ikdata.h"
#include "ikjob.h"
#include "skeleton.h"

#include <Eigen/Core>

#include <array>
#include <span>

namespace marionette::detail {

/// One IK solve: damped least squares with an active set for the limits, a CCD fallback and
/// restarts (see IkJob and docs/posing.md).
class IkSolver
{
public:
    explicit IkSolver(const IkJob &job)
        : m_job(job), m_data(*job.data), m_skeleton(*job.skeleton), m_angles(job.angles)
    {}

    IkResult solve();

private:
    void buildChain();

    std::span<const int> chain() const
    {
        return {m_data.chain.data(), static_cast<std::size_t>(m_data.chainLength)};
    }

    /// A joint whose angles are limited together (swing-twist) rather than one by one.
    bool isCoupled(int j) const
    {
        const DofLimits &limits = m_skeleton.limits()[j];
        return m_skeleton.types()[j] == JointType::Ball && limits.mode == LimitMode::SwingTwist;
    }

    bool movesEffector(int j) const
    {
        return j != m_job.endEffector || !m_job.effectorOffset.isZero(0.0);
    }

    static bool isLockedSwingTwist(const SwingTwistLimit &st, int coordinate)
    {
        return coordinate == 2 ? st.twistLocked : st.swingLocked;
    }

    /// Moves joint j's angles into its limits. A swing-twist joint's coordinates are read from
    /// its (projected) rotation.
    void projectJoint(int j);

    /// Sets a swing-twist joint's coordinates (projected into its limits) and the Euler angles of
    /// that rotation nearest to the current ones.
    void setSwingTwist(int j, const Eigen::Vector3d &coordinates);

    double chainReach() const;

    const Eigen::Matrix4d &parentWorld(int j) const
    {
        const int p = m_skeleton.parent(j);
        return p < 0 ? m_job.root : m_data.world[p];
    }

    /// World matrices and pose axes of the chain joints, top first.
    void forwardChain();

    // A swing-twist joint's rotation S(s)·T(τ) and the world axes its coordinates turn about:
    // d(P·S·T) = [P·J(s)·ṡ]× (P·S·T) for the swing, with J the left Jacobian of the exponential
    // map, and [P·S·t·τ̇]× (P·S·T) for the twist.
    void swingTwistFrame(int j, const Eigen::Matrix3d &p, Eigen::Matrix3d *r);

    Eigen::Vector3d effector() const
    {
        const Eigen::Matrix4d &w = m_data.world[m_job.endEffector];
        return w.topLeftCorner<3, 3>() * m_job.effectorOffset + w.topRightCorner<3, 1>();
    }

    double distance() const { return (effector() - m_job.target).norm(); }

    Eigen::Vector3d pivot(int j) const { return m_data.world[j].topRightCorner<3, 1>(); }

    // CCD: each axis turns the effector towards the target about that axis, end effector
    // first. Within a joint the axes go x, y, z: turning about x does not move the y and z axes,
    // turning about y does not move z, so the axes of the last forward pass stay valid; turning
    // a joint does not move its own pivot or any joint closer to the root either, so only the
    // effector position needs updating during a sweep. A swing-twist joint is projected once its
    // three axes have turned, and the effector follows that correction.
    void ccdSweep();

    // CCD for a swing-twist joint: the shortest turn of the effector towards the target (capped
    // like an axis), then the nearest legal rotation. Returns the effector's new position.
    Eigen::Vector3d ccdBallStep(int j, const Eigen::Vector3d &p, const Eigen::Vector3d &x);

    // One damped least squares step, with an active set for the limits: box and hinge DOFs that
    // would cross a limit are moved to it, taken out of the Jacobian, and the step is solved
    // again for the others (at most three passes). A swing-twist joint's twist is treated the
    // same way; its swing, when it would leave the region from the rim, keeps one degree of
    // freedom along the rim's tangent (so the solver slides along the limit instead of crawling
    // by projection), and when it would leave it from inside it stops at the nearest rim point.
    void dlsStep(double maxStep, double lambda);

    // The active-set part of dlsStep(): locks what the current steps would push past a limit,
    // removing from `e` what moving to the limit achieves. True when it locked anything.
    bool lockLimits(Eigen::Vector3d *e);

    bool lockTwist(int j, int k, Eigen::Vector3d *e);

    // Swing DOFs u (index k) and v (k + 1, the joint's next DOF; both free here).
    bool lockSwing(int j, int k, Eigen::Vector3d *e);

    // Restarts from a different pose: restart 1 moves each chain DOF halfway to the middle of
    // its range (staying close to where the user started), later ones jump to scattered legal
    // poses (seeded by the restart number, so runs are repeatable). This takes a limb off a
    // one-sided limit and out of straight, singular poses where CCD and DLS see no gradient.
    void nudge(int restart);

    void saveBest();

    void restoreBest();

    void savePrevious();

    void restorePrevious();

    static constexpr int kMaxRestarts = 8;

    // Iterations over which a phase must gain 10 % not to count as stalled.
    static constexpr int kWindow = 6;

    // CCD sweeps the fallback runs before handing back to damped least squares.
    static constexpr int kCcdPhaseSweeps = 4;

    // CCD turns an axis at most this far per sweep: otherwise the joints nearest the end
    // effector swing to their limits in the first sweep and block the rest of the chain.
    static constexpr double kCcdMaxStep = 0.5;

    const IkJob &m_job;

    IkData &m_data;

    const Skeleton &m_skeleton;

    std::span<Eigen::Vector3d> m_angles;

    int m_dofCount = 0;

    std::array<double, kWindow + 1> m_history{}; // errors of the last kWindow + 1 iterations

    int m_historyCount = 0;
};

} // namespace marionette::detail
