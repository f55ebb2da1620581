#include "pose.h"
#include "rotation.h"

namespace marionette {

Eigen::Matrix4d jointLocalMatrix(const Eigen::Vector3d &offset, const Eigen::Vector3d &restRotation,
                                 JointType type, const Eigen::Vector3d &axis,
                                 const Eigen::Vector3d &angles)
{
    Eigen::Matrix3d rotation = ballRotation(restRotation);
    switch (type) {
    case JointType::Ball:
        rotation = rotation * ballRotation(angles);
        break;
    case JointType::Hinge:
        rotation = rotation * axisAngleRotation(axis.normalized(), angles.x());
        break;
    case JointType::Fixed:
        break;
    }
    Eigen::Matrix4d local = Eigen::Matrix4d::Identity();
    local.topLeftCorner<3, 3>() = rotation;
    local.topRightCorner<3, 1>() = offset;
    return local;
}

} // namespace marionette
