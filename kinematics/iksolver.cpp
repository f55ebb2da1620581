#include "iksolver.h"

#include "kinematicchain.h"
#include "localtoworldjob.h"
#include "pose.h"
#include "randompose.h"
#include "rotation.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>

namespace marionette::detail {

IkResult IkSolver::solve()
{
    buildChain();
    for (int j : chain())
        projectJoint(j); // also reads a swing-twist joint's coordinates
    LocalToWorldJob fk;
    fk.skeleton = &m_skeleton;
    fk.angles = m_angles;
    fk.root = m_job.root;
    fk.world = m_data.world;
    fk.run();
    forwardChain();

    const double reach = std::max(chainReach(), m_job.tolerance);
    // DLS moves towards a clamped sub-target so one step never asks for more than a
    // fraction of the chain's length (Buss & Kim's target clamping).
    const double maxStep = 0.2 * reach;
    const double lambdaMin = 1e-5 * reach;
    const double lambdaMax = 10.0 * reach;

    IkResult result;
    double error = distance();
    double best = error;
    saveBest();
    const bool ccdOnly = m_job.method == IkMethod::Ccd;
    bool ccdPhase = ccdOnly;
    double lambda = m_job.damping;
    int stalled = 0, ccdPhaseSweeps = 0;
    double bestAtPhaseStart = best;
    for (int it = 1; it <= m_job.maxIterations && best > m_job.tolerance; ++it) {
        result.iterations = it;
        if (ccdPhase) {
            ccdSweep();
            ++result.ccdSweeps;
            ++ccdPhaseSweeps;
            forwardChain();
            error = distance();
        } else {
            // Levenberg-Marquardt damping: a step that does not help is undone and the
            // next one damped more; one that helps lets the damping shrink again.
            savePrevious();
            dlsStep(maxStep, lambda);
            forwardChain();
            const double next = distance();
            if (next < error) {
                error = next;
                lambda = std::max(0.5 * lambda, lambdaMin);
            } else {
                restorePrevious();
                forwardChain();
                lambda = std::min(4.0 * lambda, lambdaMax);
            }
        }
        // Stalled: less than 10 % better than a window of iterations ago (a slow crawl
        // along a limit counts as a stall too), or no better at all for as long.
        m_history[m_historyCount % m_history.size()] = error;
        ++m_historyCount;
        if (m_historyCount > kWindow &&
            error > 0.9 * m_history[(m_historyCount - 1 - kWindow) % m_history.size()])
            stalled = kWindow;
        else
            stalled = 0;
        if (error < best) {
            best = error;
            saveBest();
        }
        if (best <= m_job.tolerance)
            break;

        if (!ccdOnly && ccdPhase && ccdPhaseSweeps >= kCcdPhaseSweeps) {
            if (best < bestAtPhaseStart * 0.9) {
                // CCD got things moving again: damped least squares converges faster from
                // here.
                ccdPhase = false;
                lambda = m_job.damping;
                stalled = 0;
                m_historyCount = 0;
                continue;
            }
            stalled = kWindow; // CCD did not help either: restart
        }
        if (stalled < kWindow)
            continue;
        stalled = 0;
        m_historyCount = 0;
        if (!ccdPhase && m_job.ccdFallback) {
            // Stalled on a saddle or against the limits: CCD turns one axis at a time and
            // gets out of many of those.
            ccdPhase = true;
            ccdPhaseSweeps = 0;
            bestAtPhaseStart = best;
            continue;
        }
        // Both stalled: out of reach, blocked by limits, or stuck in a local minimum (a
        // straight arm whose elbow may only bend one way has a zero gradient). Restart from
        // another legal pose a few times; the best pose is kept either way, so an
        // unreachable target still reports its true remaining distance.
        if (result.restarts == kMaxRestarts)
            break;
        nudge(++result.restarts);
        forwardChain();
        error = distance();
        if (error < best) {
            best = error;
            saveBest();
        }
        ccdPhase = ccdOnly;
        lambda = m_job.damping;
    }
    restoreBest();
    forwardChain();
    result.error = distance();
    result.converged = result.error <= m_job.tolerance;
    return result;
}

void IkSolver::buildChain()
{
    ChainSelection selection;
    selection.endEffector = m_job.endEffector;
    selection.chainRoot = m_job.chainRoot;
    selection.chainLength = m_job.chainLength;
    selection.pinned = m_job.pinned;
    m_data.chainLength = buildMovingChain(m_skeleton, selection, m_data.chain);

    // The effector's own angles cannot move its pivot: they are degrees of freedom only
    // when the target point is offset from it.
    const bool effectorMoves = !m_job.effectorOffset.isZero(0.0);
    int dofs = 0;
    for (int c = 0; c < m_data.chainLength; ++c) {
        const int j = m_data.chain[c];
        if (j == m_job.endEffector && !effectorMoves)
            continue;
        const DofLimits &limits = m_skeleton.limits()[j];
        for (int a = 0; a < degreesOfFreedom(m_skeleton.types()[j]); ++a) {
            if (isCoupled(j) ? isLockedSwingTwist(limits.swingTwist, a) : limits.locked[a])
                continue; // a locked axis is not a degree of freedom
            m_data.dofJoint[dofs] = j;
            m_data.dofAxis[dofs] = a;
            ++dofs;
        }
    }
    m_dofCount = dofs;
}

/// Moves joint j's angles into its limits. A swing-twist joint's coordinates are read from
/// its (projected) rotation.
void IkSolver::projectJoint(int j)
{
    const DofLimits &limits = m_skeleton.limits()[j];
    m_angles[j] = limits.project(m_angles[j], m_skeleton.types()[j]);
    if (isCoupled(j)) {
        const SwingTwistLimit &st = limits.swingTwist;
        const SwingTwist parts =
            st.project(st.decompose(Eigen::Quaterniond(ballRotation(m_angles[j]))));
        m_data.swingTwist[j] = {parts.swing.x(), parts.swing.y(), parts.twist};
    }
}

/// Sets a swing-twist joint's coordinates (projected into its limits) and the Euler angles of
/// that rotation nearest to the current ones.
void IkSolver::setSwingTwist(int j, const Eigen::Vector3d &coordinates)
{
    const SwingTwistLimit &st = m_skeleton.limits()[j].swingTwist;
    const SwingTwist parts =
        st.project(SwingTwist{{coordinates.x(), coordinates.y()}, coordinates.z()});
    m_data.swingTwist[j] = {parts.swing.x(), parts.swing.y(), parts.twist};
    const Eigen::Matrix3d r = st.compose(parts).toRotationMatrix();
    const Eigen::Vector3d near = m_angles[j];
    double best = INFINITY;
    for (Eigen::Vector3d a : ballAngleSolutions(r)) {
        for (int k = 0; k < 3; ++k)
            a[k] = nearestTurn(a[k], near[k]);
        if ((a - near).squaredNorm() < best) {
            best = (a - near).squaredNorm();
            m_angles[j] = a;
        }
    }
}

double IkSolver::chainReach() const
{
    // Length of the chain stretched out, from the top joint's pivot.
    double reach = 0.0;
    for (int c = 1; c < m_data.chainLength; ++c)
        reach += m_skeleton.offsets()[m_data.chain[c]].norm();
    return reach + m_job.effectorOffset.norm();
}

/// World matrices and pose axes of the chain joints, top first.
void IkSolver::forwardChain()
{
    for (int j : chain()) {
        const Eigen::Matrix4d frame = parentWorld(j) * m_skeleton.restLocalMatrices()[j];
        const Eigen::Matrix3d p = frame.topLeftCorner<3, 3>();
        const Eigen::Vector3d &a = m_angles[j];
        Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
        switch (m_skeleton.types()[j]) {
        case JointType::Ball:
            if (isCoupled(j)) {
                swingTwistFrame(j, p, &r);
            } else {
                r = ballRotation(a);
                m_data.axes[j].noalias() = p * ballAngleAxes(a);
            }
            break;
        case JointType::Hinge:
            r = axisAngleRotation(m_skeleton.axes()[j], a.x());
            m_data.axes[j].col(0).noalias() = p * m_skeleton.axes()[j];
            break;
        case JointType::Fixed:
            break;
        }
        Eigen::Matrix4d &w = m_data.world[j];
        w = frame;
        w.topLeftCorner<3, 3>().noalias() = p * r;
    }
}

// A swing-twist joint's rotation S(s)·T(τ) and the world axes its coordinates turn about:
// d(P·S·T) = [P·J(s)·ṡ]× (P·S·T) for the swing, with J the left Jacobian of the exponential
// map, and [P·S·t·τ̇]× (P·S·T) for the twist.
void IkSolver::swingTwistFrame(int j, const Eigen::Matrix3d &p, Eigen::Matrix3d *r)
{
    const SwingTwistLimit &st = m_skeleton.limits()[j].swingTwist;
    const Eigen::Vector3d &c = m_data.swingTwist[j];
    const Eigen::Vector3d s = c.x() * st.swingAxis + c.y() * st.swingAxisV();
    const double theta = s.norm();
    const Eigen::Matrix3d swing = theta > 0.0
                                      ? Eigen::AngleAxisd(theta, s / theta).toRotationMatrix()
                                      : Eigen::Matrix3d::Identity().eval();
    *r = swing * Eigen::AngleAxisd(c.z(), st.twistAxis).toRotationMatrix();
    // J(s) = I + (1 − cos θ)/θ²·[s]× + (θ − sin θ)/θ³·[s]×² (series near 0).
    const double t2 = theta * theta;
    const double a = theta < 1e-4 ? 0.5 - t2 / 24.0 : (1.0 - std::cos(theta)) / t2;
    const double b =
        theta < 1e-4 ? 1.0 / 6.0 - t2 / 120.0 : (theta - std::sin(theta)) / (t2 * theta);
    Eigen::Matrix3d cross;
    cross << 0, -s.z(), s.y(), s.z(), 0, -s.x(), -s.y(), s.x(), 0;
    const Eigen::Matrix3d jl = Eigen::Matrix3d::Identity() + a * cross + b * cross * cross;
    m_data.axes[j].col(0).noalias() = p * (jl * st.swingAxis);
    m_data.axes[j].col(1).noalias() = p * (jl * st.swingAxisV());
    m_data.axes[j].col(2).noalias() = p * (swing * st.twistAxis);
}

// CCD: each axis turns the effector towards the target about that axis, end effector
// first. Within a joint the axes go x, y, z: turning about x does not move the y and z axes,
// turning about y does not move z, so the axes of the last forward pass stay valid; turning
// a joint does not move its own pivot or any joint closer to the root either, so only the
// effector position needs updating during a sweep. A swing-twist joint is projected once its
// three axes have turned, and the effector follows that correction.
void IkSolver::ccdSweep()
{
    Eigen::Vector3d x = effector();
    for (int c = m_data.chainLength - 1; c >= 0; --c) {
        const int j = m_data.chain[c];
        if (!movesEffector(j))
            continue;
        const Eigen::Vector3d p = pivot(j);
        if (isCoupled(j)) {
            x = ccdBallStep(j, p, x);
            continue;
        }
        const DofLimits &limits = m_skeleton.limits()[j];
        const int dofs = degreesOfFreedom(m_skeleton.types()[j]);
        for (int axis = 0; axis < dofs; ++axis) {
            if (limits.locked[axis])
                continue;
            const Eigen::Vector3d u = m_data.axes[j].col(axis).normalized();
            const Eigen::Vector3d e = x - p, t = m_job.target - p;
            const Eigen::Vector3d ep = e - e.dot(u) * u, tp = t - t.dot(u) * u;
            if (ep.squaredNorm() < 1e-24 || tp.squaredNorm() < 1e-24)
                continue;
            const double delta =
                std::clamp(std::atan2(u.dot(ep.cross(tp)), ep.dot(tp)), -kCcdMaxStep, kCcdMaxStep);
            double &angle = m_angles[j][axis];
            const double next = limits.axis[axis].project(angle + delta);
            const double applied = next - angle;
            angle = next;
            x = p + axisAngleRotation(u, applied) * e;
        }
    }
}

// CCD for a swing-twist joint: the shortest turn of the effector towards the target (capped
// like an axis), then the nearest legal rotation. Returns the effector's new position.
Eigen::Vector3d IkSolver::ccdBallStep(int j, const Eigen::Vector3d &p, const Eigen::Vector3d &x)
{
    const Eigen::Vector3d e = x - p, t = m_job.target - p;
    const Eigen::Vector3d axis = e.cross(t);
    if (axis.squaredNorm() < 1e-24)
        return x;
    const double angle = std::min(std::atan2(axis.norm(), e.dot(t)), kCcdMaxStep);
    const Eigen::Matrix3d frame = parentWorld(j).topLeftCorner<3, 3>() *
                                  m_skeleton.restLocalMatrices()[j].topLeftCorner<3, 3>();
    const Eigen::Matrix3d before = ballRotation(m_angles[j]);
    const Eigen::Matrix3d turned =
        frame.transpose() * axisAngleRotation(axis.normalized(), angle) * frame * before;
    m_angles[j] = m_skeleton.limits()[j].projectRotation(turned, &m_angles[j]);
    projectJoint(j);
    return p + frame * ballRotation(m_angles[j]) * before.transpose() * frame.transpose() * e;
}

// Restarts from a different pose: restart 1 moves each chain DOF halfway to the middle of
// its range (staying close to where the user started), later ones jump to scattered legal
// poses (seeded by the restart number, so runs are repeatable). This takes a limb off a
// one-sided limit and out of straight, singular poses where CCD and DLS see no gradient.
void IkSolver::nudge(int restart)
{
    if (restart == 1) {
        for (int j : chain()) {
            if (!movesEffector(j))
                continue;
            if (isCoupled(j)) {
                setSwingTwist(j, 0.5 * m_data.swingTwist[j]);
                continue;
            }
            const DofLimits &limits = m_skeleton.limits()[j];
            Eigen::Vector3d &a = m_angles[j];
            for (int axis = 0; axis < 3; ++axis) {
                const AxisLimit &limit = limits.axis[axis];
                const double middle = limit.isFree() ? 0.0 : 0.5 * (limit.min + limit.max);
                a[axis] = 0.5 * (a[axis] + middle);
            }
            projectJoint(j);
        }
        return;
    }
    RandomPose random(0x9e3779b97f4a7c15ull * static_cast<std::uint64_t>(restart));
    for (int j : chain()) {
        if (!movesEffector(j))
            continue;
        m_angles[j] = random.jointAngles(m_skeleton.limits()[j], m_skeleton.types()[j]);
        projectJoint(j);
    }
}

void IkSolver::saveBest()
{
    for (int j : chain()) {
        m_data.bestAngles[j] = m_angles[j];
        m_data.bestSwingTwist[j] = m_data.swingTwist[j];
    }
}

void IkSolver::restoreBest()
{
    for (int j : chain()) {
        m_angles[j] = m_data.bestAngles[j];
        m_data.swingTwist[j] = m_data.bestSwingTwist[j];
    }
}

void IkSolver::savePrevious()
{
    for (int j : chain()) {
        m_data.previousAngles[j] = m_angles[j];
        m_data.previousSwingTwist[j] = m_data.swingTwist[j];
    }
}

void IkSolver::restorePrevious()
{
    for (int j : chain()) {
        m_angles[j] = m_data.previousAngles[j];
        m_data.swingTwist[j] = m_data.previousSwingTwist[j];
    }
}

} // namespace marionette::detail
