#include "ikjob.h"

#include "ikdata.h"
#include "iksolver.h"
#include "kinematicchain.h"
#include "skeleton.h"

#include <cmath>

namespace marionette {

void IkData::resize(const Skeleton &skeleton)
{
    const std::size_t n = static_cast<std::size_t>(skeleton.jointCount());
    world.assign(n, Eigen::Matrix4d::Identity());
    chain.assign(n, -1);
    chainLength = 0;
    axes.assign(n, Eigen::Matrix3d::Identity());
    dofJoint.assign(3 * n, -1);
    dofAxis.assign(3 * n, 0);
    jacobian.assign(3 * n, Eigen::Vector3d::Zero());
    step.assign(3 * n, 0.0);
    locked.assign(3 * n, 0);
    bestAngles.assign(n, Eigen::Vector3d::Zero());
    previousAngles.assign(n, Eigen::Vector3d::Zero());
    swingTwist.assign(n, Eigen::Vector3d::Zero());
    bestSwingTwist.assign(n, Eigen::Vector3d::Zero());
    previousSwingTwist.assign(n, Eigen::Vector3d::Zero());
    tangent.assign(n, Eigen::Vector2d::Zero());
}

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
        static_cast<int>(data->jacobian.size()) != 3 * count ||
        static_cast<int>(data->axes.size()) != count ||
        static_cast<int>(data->previousAngles.size()) != count ||
        static_cast<int>(data->previousSwingTwist.size()) != count ||
        static_cast<int>(data->tangent.size()) != count)
        return fail("IkJob: IkData is not sized for this skeleton (call IkData::resize)");
    if (static_cast<int>(angles.size()) != count)
        return fail("IkJob: angles must hold one entry per joint");
    if (endEffector < 0 || endEffector >= count)
        return fail("IkJob: end effector index out of range");
    if (chainRoot < -1 || chainRoot >= count)
        return fail("IkJob: chain root index out of range");
    if (chainRoot >= 0 && !isAncestorOrSelf(*skeleton, chainRoot, endEffector))
        return fail("IkJob: chain root is not an ancestor of the end effector");
    if (chainLength < 0)
        return fail("IkJob: chainLength is negative");
    for (int p : pinned) {
        if (p < 0 || p >= count)
            return fail("IkJob: pinned joint index out of range");
        if (p == endEffector)
            return fail("IkJob: the end effector is pinned");
    }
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
    if (!pinned.empty() && effectorOffset.isZero(0.0) && skeleton->parent(endEffector) >= 0) {
        ChainSelection selection{endEffector, chainRoot, chainLength, pinned};
        if (buildMovingChain(*skeleton, selection) == 1)
            return fail("IkJob: every joint that moves the end effector also moves a pinned "
                        "joint");
    }
    return true;
}

bool IkJob::run()
{
    if (!validate())
        return false;
    result = detail::IkSolver(*this).solve();
    return true;
}

} // namespace marionette
