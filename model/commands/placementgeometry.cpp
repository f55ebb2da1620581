#include "placementgeometry.h"

#include "kinematics/rotation.h"

#include <Eigen/Geometry>

#include <QHash>

namespace marionette {

namespace {

/// The rotation part of a similarity (its columns divided by the uniform scale).
Eigen::Matrix3d rotationOf(const Eigen::Matrix4d &transform)
{
    const Eigen::Matrix3d linear = transform.topLeftCorner<3, 3>();
    const double scale = linear.col(0).norm();
    return scale > 0.0 ? Eigen::Matrix3d(linear / scale) : Eigen::Matrix3d::Identity();
}

double scaleOf(const Eigen::Matrix4d &transform)
{
    return transform.topLeftCorner<3, 3>().col(0).norm();
}

void transformPoints(std::vector<OpenMesh::Vec3f> &points, const Eigen::Matrix3d &linear,
                     const Eigen::Vector3d &translation)
{
    for (OpenMesh::Vec3f &p : points) {
        const Eigen::Vector3d q = linear * Eigen::Vector3d(p[0], p[1], p[2]) + translation;
        p = OpenMesh::Vec3f(float(q.x()), float(q.y()), float(q.z()));
    }
}

} // namespace

MeshGeometry transformedGeometry(const MeshGeometry &geometry, const Eigen::Matrix4d &transform)
{
    MeshGeometry out = geometry;
    const Eigen::Matrix3d rotation = rotationOf(transform);
    transformPoints(out.points, transform.topLeftCorner<3, 3>(), transform.topRightCorner<3, 1>());
    for (auto *normals : {&out.vertexNormals, &out.faceNormals, &out.halfedgeNormals})
        transformPoints(*normals, rotation, Eigen::Vector3d::Zero());
    return out;
}

Rig transformedRig(const Rig &rig, const Eigen::Matrix4d &transform)
{
    Rig out = rig;
    const Eigen::Matrix3d rotation = rotationOf(transform);
    const double scale = scaleOf(transform);
    const bool rotates = !rotation.isIdentity(0.0);
    for (RigJoint joint : rig.joints()) {
        if (joint.parent.isValid()) {
            joint.offset *= scale;
        } else {
            joint.offset =
                transform.topLeftCorner<3, 3>() * joint.offset + transform.topRightCorner<3, 1>();
            // W' = T·W for a root: its rest frame turns by the rotation (the scale is carried by
            // the offsets, joint frames stay orthonormal).
            if (rotates)
                joint.restRotation =
                    ballAnglesFromRotation(rotation * ballRotation(joint.restRotation));
        }
        out.setJoint(joint);
    }
    return out;
}

Rig withFreshIds(const Rig &rig, const Rig &current)
{
    Rig counter = current;
    std::uint32_t next = counter.allocateId().value;
    QHash<JointId, JointId> renumbered;
    Rig out;
    for (RigJoint joint : rig.joints()) {
        const JointId fresh{next++};
        renumbered.insert(joint.id, fresh);
        joint.id = fresh;
        joint.parent = joint.parent.isValid() ? renumbered.value(joint.parent) : JointId{};
        out.addJoint(std::move(joint));
    }
    return out;
}

} // namespace marionette
