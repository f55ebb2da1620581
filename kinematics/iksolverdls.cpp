// IkSolver's damped least squares step and its active set for the limits (iksolver.h).

#include "iksolver.h"

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>

namespace marionette::detail {

// One damped least squares step, with an active set for the limits: box and hinge DOFs that
// would cross a limit are moved to it, taken out of the Jacobian, and the step is solved
// again for the others (at most three passes). A swing-twist joint's twist is treated the
// same way; its swing, when it would leave the region from the rim, keeps one degree of
// freedom along the rim's tangent (so the solver slides along the limit instead of crawling
// by projection), and when it would leave it from inside it stops at the nearest rim point.
void IkSolver::dlsStep(double maxStep, double lambda)
{
    const Eigen::Vector3d x = effector();
    Eigen::Vector3d e = m_job.target - x;
    const double norm = e.norm();
    if (norm > maxStep)
        e *= maxStep / norm;
    for (int k = 0; k < m_dofCount; ++k) {
        const int j = m_data.dofJoint[k];
        m_data.jacobian[k] = m_data.axes[j].col(m_data.dofAxis[k]).cross(x - pivot(j));
        m_data.locked[k] = 0;
        m_data.tangent[j].setZero(); // no swing on its tangent yet
    }
    const double lambda2 = lambda * lambda;
    constexpr int kPasses = 3;
    for (int pass = 0; pass < kPasses; ++pass) {
        Eigen::Matrix3d a = lambda2 * Eigen::Matrix3d::Identity();
        for (int k = 0; k < m_dofCount; ++k) {
            if (!m_data.locked[k])
                a.noalias() += m_data.jacobian[k] * m_data.jacobian[k].transpose();
        }
        const Eigen::Vector3d y = a.ldlt().solve(e);
        for (int k = 0; k < m_dofCount; ++k) {
            if (!m_data.locked[k])
                m_data.step[k] = m_data.jacobian[k].dot(y);
        }
        if (pass + 1 == kPasses || !lockLimits(&e))
            break;
    }
    for (int k = 0; k < m_dofCount; ++k) {
        if (m_data.locked[k])
            continue;
        const int j = m_data.dofJoint[k], axis = m_data.dofAxis[k];
        if (!isCoupled(j)) {
            m_angles[j][axis] += m_data.step[k];
        } else if (axis < 2 && !m_data.tangent[j].isZero(0.0)) {
            m_data.swingTwist[j].head<2>() += m_data.step[k] * m_data.tangent[j];
        } else {
            m_data.swingTwist[j][axis] += m_data.step[k];
        }
    }
    for (int j : chain()) {
        if (isCoupled(j))
            setSwingTwist(j, m_data.swingTwist[j]);
        else
            projectJoint(j);
    }
}

// The active-set part of dlsStep(): locks what the current steps would push past a limit,
// removing from `e` what moving to the limit achieves. True when it locked anything.
bool IkSolver::lockLimits(Eigen::Vector3d *e)
{
    bool lockedAny = false;
    for (int k = 0; k < m_dofCount; ++k) {
        const int j = m_data.dofJoint[k], axis = m_data.dofAxis[k];
        if (m_data.locked[k])
            continue;
        if (isCoupled(j)) {
            if (axis == 0)
                lockedAny = lockSwing(j, k, e) || lockedAny;
            if (axis == 2)
                lockedAny = lockTwist(j, k, e) || lockedAny;
            continue;
        }
        const double angle = m_angles[j][axis];
        const double next = m_skeleton.limits()[j].axis[axis].project(angle + m_data.step[k]);
        if (next != angle + m_data.step[k]) {
            *e -= m_data.jacobian[k] * (next - angle);
            m_angles[j][axis] = next;
            m_data.locked[k] = 1;
            lockedAny = true;
        }
    }
    return lockedAny;
}

bool IkSolver::lockTwist(int j, int k, Eigen::Vector3d *e)
{
    const AxisLimit &twist = m_skeleton.limits()[j].swingTwist.twist;
    double &value = m_data.swingTwist[j].z();
    const double next = twist.project(value + m_data.step[k]);
    if (next == value + m_data.step[k])
        return false;
    *e -= m_data.jacobian[k] * (next - value);
    value = next;
    m_data.locked[k] = 1;
    return true;
}

// Swing DOFs u (index k) and v (k + 1, the joint's next DOF; both free here).
bool IkSolver::lockSwing(int j, int k, Eigen::Vector3d *e)
{
    if (k + 1 >= m_dofCount || m_data.dofJoint[k + 1] != j || m_data.dofAxis[k + 1] != 1 ||
        m_data.locked[k + 1] || !m_data.tangent[j].isZero(0.0))
        return false;
    const SwingTwistLimit &st = m_skeleton.limits()[j].swingTwist;
    const Eigen::Vector2d s = m_data.swingTwist[j].head<2>();
    const Eigen::Vector2d step(m_data.step[k], m_data.step[k + 1]);
    const SwingTwist moved{s + step, m_data.swingTwist[j].z()};
    if (st.contains(moved))
        return false;
    const Eigen::Vector2d semi = st.quadrantSemiAxes(s);
    const bool onRim = semi.minCoeff() > 1e-12 &&
                       std::pow(s.x() / semi.x(), 2) + std::pow(s.y() / semi.y(), 2) >= 1.0 - 1e-9;
    if (onRim) {
        // Slide along the rim: one DOF along its tangent, pointing the way the step goes.
        Eigen::Vector2d tangent(-s.y() / (semi.y() * semi.y()), s.x() / (semi.x() * semi.x()));
        tangent.normalize();
        if (tangent.dot(step) < 0)
            tangent = -tangent;
        m_data.jacobian[k] =
            tangent.x() * m_data.jacobian[k] + tangent.y() * m_data.jacobian[k + 1];
        m_data.locked[k + 1] = 1;
        m_data.tangent[j] = tangent;
        return true;
    }
    // From inside: stop at the rim point nearest to where the step would go.
    const Eigen::Vector2d rim = nearestPointInEllipse(
        moved.swing, st.quadrantSemiAxes(moved.swing).x(), st.quadrantSemiAxes(moved.swing).y());
    *e -= m_data.jacobian[k] * (rim.x() - s.x()) + m_data.jacobian[k + 1] * (rim.y() - s.y());
    m_data.swingTwist[j].head<2>() = rim;
    m_data.locked[k] = m_data.locked[k + 1] = 1;
    return true;
}

} // namespace marionette::detail
