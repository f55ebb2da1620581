#include "rigframes.h"

#include <cmath>

namespace marionette {

Eigen::Matrix4d restWorldMatrix(const Rig &rig, JointId id)
{
    const int index = rig.indexOf(id);
    if (index < 0)
        return Eigen::Matrix4d::Identity();
    return rig.restWorldMatrices()[index];
}

Eigen::Vector3d pointInFrame(const Eigen::Matrix4d &frame, const Eigen::Vector3d &worldPoint)
{
    return frame.topLeftCorner<3, 3>().transpose() * (worldPoint - frame.topRightCorner<3, 1>());
}

bool isFinite(const Eigen::Vector3d &v)
{
    return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z());
}

} // namespace marionette
