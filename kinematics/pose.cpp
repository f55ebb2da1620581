#include "pose.h"

#include "rotation.h"
#include "skeleton.h"

#include <algorithm>

namespace marionette {

Pose Pose::rest(const Skeleton &skeleton)
{
    Pose pose;
    pose.angles.assign(skeleton.jointCount(), Eigen::Vector3d::Zero());
    return pose;
}

int clampToLimits(const Skeleton &skeleton, Pose &pose, std::vector<int> *clampedJoints)
{
    const int count = std::min<int>(skeleton.jointCount(), static_cast<int>(pose.angles.size()));
    int clamped = 0;
    for (int i = 0; i < count; ++i) {
        Eigen::Vector3d &a = pose.angles[i];
        // Only the angles the joint type uses change (a hinge's y and z are left alone).
        const Eigen::Vector3d legal = skeleton.limits()[i].project(a, skeleton.types()[i]);
        if (legal != a) {
            a = legal;
            ++clamped;
            if (clampedJoints)
                clampedJoints->push_back(i);
        }
    }
    return clamped;
}

Eigen::Matrix3d poseRotation(const Skeleton &skeleton, int joint, const Eigen::Vector3d &angles)
{
    switch (skeleton.types()[joint]) {
    case JointType::Ball:
        return ballRotation(angles);
    case JointType::Hinge:
        return axisAngleRotation(skeleton.axes()[joint], angles.x());
    case JointType::Fixed:
        break;
    }
    return Eigen::Matrix3d::Identity();
}

Eigen::Matrix4d localMatrix(const Skeleton &skeleton, int joint, const Eigen::Vector3d &angles)
{
    Eigen::Matrix4d pose = Eigen::Matrix4d::Identity();
    pose.topLeftCorner<3, 3>() = poseRotation(skeleton, joint, angles);
    return skeleton.restLocalMatrices()[joint] * pose;
}

} // namespace marionette
