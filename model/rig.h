#pragma once

#include "rigjoint.h"

#include "kinematics/skeleton.h"

#include <Eigen/Core>
#include <QString>
#include <QStringView>

#include <optional>
#include <vector>

namespace marionette {

/// The editable skeleton: joints kept parents-first (so rig index i is kinematic Skeleton index
/// i), addressed by stable JointId. Plain value type; the Document owns one and commands swap it.
class Rig
{
public:
    const std::vector<RigJoint> &joints() const { return m_joints; }
    int jointCount() const { return static_cast<int>(m_joints.size()); }
    bool isEmpty() const { return m_joints.empty(); }

    /// Joint with this id, or nullptr.
    const RigJoint *joint(JointId id) const;
    /// Index in joints() of `id`, or -1.
    int indexOf(JointId id) const;
    /// Joint whose name is `name` (exact), or an invalid id.
    JointId findByName(QStringView name) const;
    /// Joint playing H-Anim joint `hanimName`, or an invalid id.
    JointId findByHanimName(QStringView hanimName) const;
    /// Direct children of `id` (of the roots when `id` is invalid), in array order.
    std::vector<JointId> children(JointId id) const;
    /// `id` and everything below it.
    std::vector<JointId> subtree(JointId id) const;
    /// True when `ancestor` is `id` or above it.
    bool isAncestorOrSelf(JointId ancestor, JointId id) const;

    /// Replaces all joints at once, keeping their order when it is already parents-first (file
    /// order matters: other tools index joints by position). Ids must be valid and unique and
    /// parents must exist without cycles; false + message otherwise (the rig is then unchanged).
    bool setJoints(std::vector<RigJoint> joints, QString *error = nullptr);
    /// Adds a joint (assigning a fresh id when joint.id is invalid) after its parent's subtree
    /// and returns its id. The parent must exist (or be invalid for a root).
    JointId addJoint(RigJoint joint);
    /// Replaces the data of joint `joint.id` (which must exist). A new parent re-sorts the array;
    /// refuses (returns false) a parent that does not exist or would create a cycle.
    bool setJoint(const RigJoint &joint);
    /// Removes one joint; its children are re-attached to its parent keeping their world rest
    /// transform. Returns false if it does not exist.
    bool removeJoint(JointId id);
    /// A name not used by any joint, made from `base` ("joint" -> "joint", "joint.1", ...).
    QString uniqueName(const QString &base) const;
    /// Fresh id for a joint that will be added later (ids are never reused).
    JointId allocateId();

    /// Kinematic description in rig order (names are the joint names).
    SkeletonDescription skeletonDescription() const;
    /// Validated kinematic skeleton, or nullopt with the reason.
    std::optional<Skeleton> buildSkeleton(QString *error = nullptr) const;

    /// World matrix of every joint in the rest pose (pose angles ignored), rig order.
    std::vector<Eigen::Matrix4d> restWorldMatrices() const;
    /// World matrix of every joint with the joints' preview pose applied.
    std::vector<Eigen::Matrix4d> posedWorldMatrices() const;
    /// Rest world position (pivot) of every joint, rig order.
    std::vector<Eigen::Vector3d> restWorldPositions() const;

    bool operator==(const Rig &other) const;
    /// Bytes this rig holds (for the undo history's budget; an estimate).
    std::size_t memoryUsage() const;

private:
    void sortParentsFirst();

    std::vector<RigJoint> m_joints;
    std::uint32_t m_nextId = 1;
};

} // namespace marionette
