#include "jointframe.h"

#include "kinematics/rotation.h"
#include "model/rig.h"

#include <Eigen/Geometry>

namespace marionette {

Eigen::Matrix3d jointPoseRotation(const RigJoint &joint, const Eigen::Vector3d &angles)
{
    switch (joint.type) {
    case JointType::Ball:
        return ballRotation(angles);
    case JointType::Hinge:
        return axisAngleRotation(joint.axis.normalized(), angles.x());
    case JointType::Fixed:
        break;
    }
    return Eigen::Matrix3d::Identity();
}

Eigen::Vector3d JointFrame::boneDirection(const RigJoint &joint, const Eigen::Vector3d &a) const
{
    return (restFrame * jointPoseRotation(joint, a) * boneLocal).normalized();
}

std::optional<JointFrame> JointFrame::of(const Rig &rig,
                                         std::span<const Eigen::Matrix4d> posedWorld, JointId id,
                                         const Eigen::Vector3d *angles)
{
    const int index = rig.indexOf(id);
    if (index < 0 || index >= int(posedWorld.size()))
        return std::nullopt;
    const RigJoint &joint = rig.joints()[index];
    JointFrame frame;
    frame.index = index;
    frame.angles = angles ? *angles : joint.pose;
    const int parent = rig.indexOf(joint.parent);
    const Eigen::Matrix3d parentRotation =
        parent >= 0 && parent < int(posedWorld.size())
            ? Eigen::Matrix3d(posedWorld[parent].topLeftCorner<3, 3>())
            : Eigen::Matrix3d::Identity();
    const Eigen::Matrix3d rest = ballRotation(joint.restRotation);
    frame.restFrame = parentRotation * rest;
    // The pivot does not depend on the joint's own pose angles.
    frame.pivot = posedWorld[index].topRightCorner<3, 1>();

    Eigen::Vector3d bone = Eigen::Vector3d::Zero();
    for (const RigJoint &child : rig.joints()) {
        if (child.parent == id && child.offset.norm() > 1e-9) {
            bone = child.offset.normalized();
            break;
        }
    }
    if (bone.isZero() && joint.offset.norm() > 1e-9)
        bone = (rest.transpose() * joint.offset).normalized();
    frame.boneLocal = bone.isZero() ? Eigen::Vector3d::UnitY() : bone;
    return frame;
}

Eigen::Vector3d ballAnglesNear(const Eigen::Matrix3d &rotation, const Eigen::Vector3d &near)
{
    const std::array<Eigen::Vector3d, 2> solutions = ballAngleSolutions(rotation);
    Eigen::Vector3d best = solutions[0];
    double bestDistance = -1.0;
    for (const Eigen::Vector3d &s : solutions) {
        Eigen::Vector3d a;
        for (int k = 0; k < 3; ++k)
            a[k] = nearestTurn(s[k], near[k]);
        const double distance = (a - near).squaredNorm();
        if (bestDistance < 0.0 || distance < bestDistance) {
            best = a;
            bestDistance = distance;
        }
    }
    return best;
}

} // namespace marionette
