#include "ikjob.h"

#include "ikdata.h"
#include "localtoworldjob.h"
#include "pose.h"
#include "rotation.h"
#include "skeleton.h"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>

namespace marionette {

void IkData::resize(const Skeleton &skeleton)
{
    const std::size_t n = static_cast<std::size_t>(skeleton.jointCount());
    world.assign(n, Eigen::Matrix4d::Identity());
    chain.assign(n, -1);
    chainLength = 0;
    dofJoint.assign(3 * n, -1);
    dofAxis.assign(3 * n, 0);
    jacobian.assign(3 * n, Eigen::Vector3d::Zero());
    step.assign(3 * n, 0.0);
    locked.assign(3 * n, 0);
    bestAngles.assign(n, Eigen::Vector3d::Zero());
}

namespace {

// One run of the solver; everything it touches lives in IkData or on the stack.
class Solver
{
public:
    explicit Solver(const IkJob &job)
        : m_job(job), m_data(*job.data), m_skeleton(*job.skeleton), m_angles(job.angles)
    {}

    IkResult solve()
    {
        buildChain();
        clampChain();
        LocalToWorldJob fk;
        fk.skeleton = &m_skeleton;
        fk.angles = m_angles;
        fk.root = m_job.root;
        fk.world = m_data.world;
        fk.run();

        const double reach = chainReach();
        // DLS moves towards a clamped sub-target so one step never asks for more than a
        // fraction of the chain's length (Buss & Kim's target clamping).
        const double maxStep = std::max(m_job.tolerance, 0.2 * reach);

        IkResult result;
        double best = (effector() - m_job.target).norm();
        saveBest();
        int sinceImprovement = 0;
        int escapes = 0;
        for (int it = 1; it <= m_job.maxIterations && best > m_job.tolerance; ++it) {
            if (m_job.method == IkMethod::Ccd)
                ccdSweep();
            else
                dlsStep(maxStep);
            forwardChain();
            result.iterations = it;
            const double err = (effector() - m_job.target).norm();
            if (err < best * (1.0 - 1e-9) - 1e-15) {
                best = err;
                saveBest();
                sinceImprovement = 0;
            } else if (err <= best) {
                best = err;
                saveBest();
                ++sinceImprovement;
            } else {
                ++sinceImprovement;
            }
            if (sinceImprovement >= 5) {
                // Stalled: out of reach, blocked by limits, or stuck on a saddle such as a
                // straight arm whose elbow may only bend one way (both methods see a zero
                // gradient there). Restart from another legal pose a few times; the best
                // pose is kept either way, so an unreachable target still reports its true
                // remaining distance.
                if (escapes == kMaxEscapes)
                    break;
                nudge(++escapes);
                forwardChain();
                sinceImprovement = 0;
            }
        }
        restoreBest();
        forwardChain();
        result.error = best;
        result.converged = best <= m_job.tolerance;
        return result;
    }

private:
    void buildChain()
    {
        int n = 0;
        for (int k = m_job.endEffector; k >= 0; k = m_skeleton.parent(k)) {
            m_data.chain[n++] = k;
            if (k == m_job.chainRoot)
                break;
        }
        std::reverse(m_data.chain.begin(), m_data.chain.begin() + n);
        m_data.chainLength = n;

        int dofs = 0;
        for (int c = 0; c < n; ++c) {
            const int j = m_data.chain[c];
            for (int a = 0; a < degreesOfFreedom(m_skeleton.types()[j]); ++a) {
                m_data.dofJoint[dofs] = j;
                m_data.dofAxis[dofs] = a;
                ++dofs;
            }
        }
        m_dofCount = dofs;
    }

    std::span<const int> chain() const
    {
        return {m_data.chain.data(), static_cast<std::size_t>(m_data.chainLength)};
    }

    void clampChain()
    {
        for (int j : chain()) {
            const int dofs = degreesOfFreedom(m_skeleton.types()[j]);
            for (int a = 0; a < dofs; ++a)
                m_angles[j][a] = m_skeleton.limits()[j].axis[a].clamp(m_angles[j][a]);
        }
    }

    double chainReach() const
    {
        // Length of the chain stretched out, from the first moving joint's pivot.
        double reach = 0.0;
        for (int c = 1; c < m_data.chainLength; ++c)
            reach += m_skeleton.offsets()[m_data.chain[c]].norm();
        return reach + m_job.effectorOffset.norm();
    }

    const Eigen::Matrix4d &parentWorld(int j) const
    {
        const int p = m_skeleton.parent(j);
        return p < 0 ? m_job.root : m_data.world[p];
    }

    void forwardChain()
    {
        for (int j : chain())
            m_data.world[j] = parentWorld(j) * localMatrix(m_skeleton, j, m_angles[j]);
    }

    Eigen::Vector3d effector() const
    {
        const Eigen::Matrix4d &w = m_data.world[m_job.endEffector];
        return w.topLeftCorner<3, 3>() * m_job.effectorOffset + w.topRightCorner<3, 1>();
    }

    Eigen::Vector3d pivot(int j) const { return m_data.world[j].topRightCorner<3, 1>(); }

    // World direction of pose axis `axis` of joint j, for R(pose) = Rz·Ry·Rx (ball) or the
    // hinge axis: z is P·ez, y is P·Rz·ey, x is P·Rz·Ry·ex with P the frame the pose rotation
    // applies in (parent world · rest local).
    Eigen::Vector3d worldAxis(int j, int axis) const
    {
        const Eigen::Matrix3d frame = parentWorld(j).topLeftCorner<3, 3>() *
                                      m_skeleton.restLocalMatrices()[j].topLeftCorner<3, 3>();
        Eigen::Vector3d u;
        if (m_skeleton.types()[j] == JointType::Hinge) {
            u = frame * m_skeleton.axes()[j];
        } else {
            const Eigen::Vector3d &a = m_angles[j];
            if (axis == 2)
                u = frame.col(2);
            else if (axis == 1)
                u = frame * (rotationZ(a.z()) * Eigen::Vector3d::UnitY());
            else
                u = frame * (rotationZ(a.z()) * (rotationY(a.y()) * Eigen::Vector3d::UnitX()));
        }
        return u.normalized();
    }

    // CCD: each axis turns the effector towards the target about that axis, end effector
    // first. Within a joint the axes go x, y, z: turning about x does not move the y and z axes,
    // turning about y does not move z, so each axis is computed once from the current angles.
    // Turning a joint does not move its own pivot or any joint closer to the root, so only the
    // effector position needs updating during a sweep.
    void ccdSweep()
    {
        Eigen::Vector3d x = effector();
        for (int c = m_data.chainLength - 1; c >= 0; --c) {
            const int j = m_data.chain[c];
            const Eigen::Vector3d p = pivot(j);
            const int dofs = degreesOfFreedom(m_skeleton.types()[j]);
            for (int axis = 0; axis < dofs; ++axis) {
                const Eigen::Vector3d u = worldAxis(j, axis);
                const Eigen::Vector3d e = x - p, t = m_job.target - p;
                const Eigen::Vector3d ep = e - e.dot(u) * u, tp = t - t.dot(u) * u;
                if (ep.squaredNorm() < 1e-24 || tp.squaredNorm() < 1e-24)
                    continue;
                const double delta = std::clamp(std::atan2(u.dot(ep.cross(tp)), ep.dot(tp)),
                                                -kCcdMaxStep, kCcdMaxStep);
                double &angle = m_angles[j][axis];
                const double next = m_skeleton.limits()[j].axis[axis].clamp(angle + delta);
                const double applied = next - angle;
                angle = next;
                x = p + axisAngleRotation(u, applied) * e;
            }
        }
    }

    // One damped least squares step. DOFs that would cross a limit are moved to it, taken out of
    // the Jacobian and the step is solved again for the others (at most three passes).
    void dlsStep(double maxStep)
    {
        const Eigen::Vector3d x = effector();
        Eigen::Vector3d e = m_job.target - x;
        const double norm = e.norm();
        if (norm > maxStep)
            e *= maxStep / norm;
        for (int k = 0; k < m_dofCount; ++k) {
            const int j = m_data.dofJoint[k];
            m_data.jacobian[k] = worldAxis(j, m_data.dofAxis[k]).cross(x - pivot(j));
            m_data.locked[k] = 0;
        }
        const double lambda2 = m_job.damping * m_job.damping;
        constexpr int kPasses = 3;
        for (int pass = 0; pass < kPasses; ++pass) {
            Eigen::Matrix3d a = lambda2 * Eigen::Matrix3d::Identity();
            for (int k = 0; k < m_dofCount; ++k) {
                if (!m_data.locked[k])
                    a.noalias() += m_data.jacobian[k] * m_data.jacobian[k].transpose();
            }
            const Eigen::Vector3d y = a.ldlt().solve(e);
            bool lockedAny = false;
            for (int k = 0; k < m_dofCount; ++k) {
                if (m_data.locked[k])
                    continue;
                m_data.step[k] = m_data.jacobian[k].dot(y);
                const int j = m_data.dofJoint[k], axis = m_data.dofAxis[k];
                const double angle = m_angles[j][axis];
                const double next = m_skeleton.limits()[j].axis[axis].clamp(angle + m_data.step[k]);
                if (next != angle + m_data.step[k] && pass + 1 < kPasses) {
                    // Move it to the limit, remove what that achieved from the error, and solve
                    // again without it.
                    e -= m_data.jacobian[k] * (next - angle);
                    m_angles[j][axis] = next;
                    m_data.locked[k] = 1;
                    lockedAny = true;
                }
            }
            if (!lockedAny || pass + 1 == kPasses) {
                for (int k = 0; k < m_dofCount; ++k) {
                    if (m_data.locked[k])
                        continue;
                    const int j = m_data.dofJoint[k], axis = m_data.dofAxis[k];
                    m_angles[j][axis] =
                        m_skeleton.limits()[j].axis[axis].clamp(m_angles[j][axis] + m_data.step[k]);
                }
                break;
            }
        }
    }

    // Restarts from a different pose: escape 1 moves each chain DOF halfway to the middle of its
    // range (staying close to where the user started), later escapes jump to scattered legal
    // poses (a fixed hash of escape and DOF, so runs are repeatable). This takes a limb off a
    // one-sided limit and out of straight, singular poses where CCD and DLS see no gradient.
    void nudge(int escape)
    {
        for (int k = 0; k < m_dofCount; ++k) {
            const int j = m_data.dofJoint[k], axis = m_data.dofAxis[k];
            const AxisLimit &limit = m_skeleton.limits()[j].axis[axis];
            const double lo = limit.isFree() ? -std::numbers::pi : limit.min;
            const double hi = limit.isFree() ? std::numbers::pi : limit.max;
            double &angle = m_angles[j][axis];
            if (escape == 1)
                angle = 0.5 * (angle + 0.5 * (lo + hi));
            else
                angle = lo + (hi - lo) * unitHash(std::uint64_t(escape) << 32 | std::uint64_t(k));
            angle = limit.clamp(angle);
        }
    }

    // splitmix64 finaliser mapped to [0, 1).
    static double unitHash(std::uint64_t x)
    {
        x += 0x9e3779b97f4a7c15ull;
        x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
        x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
        x ^= x >> 31;
        return double(x >> 11) * 0x1.0p-53;
    }

    void saveBest()
    {
        for (int j : chain())
            m_data.bestAngles[j] = m_angles[j];
    }

    void restoreBest()
    {
        for (int j : chain())
            m_angles[j] = m_data.bestAngles[j];
    }

    static constexpr int kMaxEscapes = 8;
    // CCD turns an axis at most this far per sweep: otherwise the joints nearest the end
    // effector swing to their limits in the first sweep and block the rest of the chain.
    static constexpr double kCcdMaxStep = 0.5;

    const IkJob &m_job;
    IkData &m_data;
    const Skeleton &m_skeleton;
    std::span<Eigen::Vector3d> m_angles;
    int m_dofCount = 0;
};

bool isAncestorOrSelf(const Skeleton &skeleton, int ancestor, int joint)
{
    for (int k = joint; k >= 0; k = skeleton.parent(k)) {
        if (k == ancestor)
            return true;
    }
    return false;
}

} // namespace

bool IkJob::validate(std::string *error) const
{
    auto fail = [error](const char *message) {
        if (error)
            *error = message;
        return false;
    };
    if (!skeleton)
        return fail("IkJob: no skeleton");
    const int count = skeleton->jointCount();
    if (!data)
        return fail("IkJob: no IkData");
    if (data->jointCapacity() != count || static_cast<int>(data->chain.size()) != count ||
        static_cast<int>(data->jacobian.size()) != 3 * count)
        return fail("IkJob: IkData is not sized for this skeleton (call IkData::resize)");
    if (static_cast<int>(angles.size()) != count)
        return fail("IkJob: angles must hold one entry per joint");
    if (endEffector < 0 || endEffector >= count)
        return fail("IkJob: end effector index out of range");
    if (chainRoot < -1 || chainRoot >= count)
        return fail("IkJob: chain root index out of range");
    if (chainRoot >= 0 && !isAncestorOrSelf(*skeleton, chainRoot, endEffector))
        return fail("IkJob: chain root is not an ancestor of the end effector");
    if (maxIterations < 0)
        return fail("IkJob: maxIterations is negative");
    if (!(tolerance > 0.0) || !std::isfinite(tolerance))
        return fail("IkJob: tolerance must be positive and finite");
    if (method == IkMethod::DampedLeastSquares && (!(damping > 0.0) || !std::isfinite(damping)))
        return fail("IkJob: damping must be positive and finite");
    if (!target.allFinite() || !effectorOffset.allFinite() || !root.allFinite())
        return fail("IkJob: target, effector offset and root must be finite");
    for (const Eigen::Vector3d &a : angles) {
        if (!a.allFinite())
            return fail("IkJob: angles must be finite");
    }
    return true;
}

bool IkJob::run()
{
    if (!validate())
        return false;
    result = Solver(*this).solve();
    return true;
}

} // namespace marionette
