#include "rig.h"

#include "changeevent.h"

#include "kinematics/pose.h"
#include "kinematics/rotation.h"

#include <QHash>

#include <algorithm>

namespace marionette {

bool RigJoint::operator==(const RigJoint &o) const
{
    return id == o.id && parent == o.parent && name == o.name && hanimName == o.hanimName &&
           comment == o.comment && offset == o.offset && restRotation == o.restRotation &&
           type == o.type && axis == o.axis && limits == o.limits && pose == o.pose &&
           color == o.color && hasColor == o.hasColor && ms3dFlags == o.ms3dFlags &&
           unresolvedParentName == o.unresolvedParentName;
}

unsigned changedJointParts(const RigJoint &a, const RigJoint &b)
{
    unsigned parts = 0;
    if (a.name != b.name || a.hanimName != b.hanimName || a.comment != b.comment)
        parts |= ChangeEvent::JointNames;
    if (a.parent != b.parent || a.unresolvedParentName != b.unresolvedParentName)
        parts |= ChangeEvent::Hierarchy;
    if (a.offset != b.offset || a.restRotation != b.restRotation)
        parts |= ChangeEvent::RestTransforms;
    if (a.type != b.type || a.axis != b.axis || a.color != b.color || a.hasColor != b.hasColor ||
        a.ms3dFlags != b.ms3dFlags)
        parts |= ChangeEvent::JointProperties;
    if (!(a.limits == b.limits))
        parts |= ChangeEvent::Limits;
    if (a.pose != b.pose)
        parts |= ChangeEvent::Pose;
    return parts;
}

std::size_t Rig::memoryUsage() const
{
    std::size_t bytes = sizeof(Rig) + m_joints.capacity() * sizeof(RigJoint);
    for (const RigJoint &j : m_joints)
        bytes += (j.name.size() + j.hanimName.size() + j.comment.size() +
                  j.unresolvedParentName.size()) *
                 sizeof(QChar);
    return bytes;
}

const RigJoint *Rig::joint(JointId id) const
{
    const int index = indexOf(id);
    return index < 0 ? nullptr : &m_joints[index];
}

int Rig::indexOf(JointId id) const
{
    if (!id.isValid())
        return -1;
    for (int i = 0; i < jointCount(); ++i) {
        if (m_joints[i].id == id)
            return i;
    }
    return -1;
}

JointId Rig::findByName(QStringView name) const
{
    for (const RigJoint &j : m_joints) {
        if (j.name == name)
            return j.id;
    }
    return {};
}

JointId Rig::findByHanimName(QStringView hanimName) const
{
    for (const RigJoint &j : m_joints) {
        if (!j.hanimName.isEmpty() && j.hanimName == hanimName)
            return j.id;
    }
    return {};
}

std::vector<JointId> Rig::children(JointId id) const
{
    std::vector<JointId> result;
    for (const RigJoint &j : m_joints) {
        if (j.parent == id)
            result.push_back(j.id);
    }
    return result;
}

bool Rig::isAncestorOrSelf(JointId ancestor, JointId id) const
{
    for (int guard = 0; id.isValid() && guard <= jointCount(); ++guard) {
        if (id == ancestor)
            return true;
        const RigJoint *j = joint(id);
        if (!j)
            return false;
        id = j->parent;
    }
    return false;
}

std::vector<JointId> Rig::subtree(JointId id) const
{
    // Parents come first, so one forward pass collects every descendant.
    std::vector<JointId> result;
    if (indexOf(id) < 0)
        return result;
    result.push_back(id);
    for (const RigJoint &j : m_joints) {
        if (j.parent.isValid() &&
            std::find(result.begin(), result.end(), j.parent) != result.end() &&
            std::find(result.begin(), result.end(), j.id) == result.end())
            result.push_back(j.id);
    }
    return result;
}

JointId Rig::allocateId()
{
    return JointId{m_nextId++};
}

bool Rig::setJoints(std::vector<RigJoint> joints, QString *error)
{
    auto fail = [error](const QString &message) {
        if (error)
            *error = message;
        return false;
    };
    QHash<std::uint32_t, int> index;
    for (int i = 0; i < static_cast<int>(joints.size()); ++i) {
        const JointId id = joints[i].id;
        if (!id.isValid())
            return fail(QStringLiteral("joint '%1' has no id").arg(joints[i].name));
        if (index.contains(id.value))
            return fail(QStringLiteral("joint id %1 is used twice").arg(id.value));
        index.insert(id.value, i);
    }
    for (const RigJoint &j : joints) {
        if (j.parent.isValid() && !index.contains(j.parent.value))
            return fail(QStringLiteral("joint '%1': parent does not exist").arg(j.name));
        // Walk up: a cycle never reaches a root within jointCount steps.
        JointId up = j.parent;
        for (size_t steps = 0; up.isValid(); ++steps) {
            if (up == j.id || steps > joints.size())
                return fail(QStringLiteral("joint '%1' is its own ancestor").arg(j.name));
            up = joints[index.value(up.value)].parent;
        }
    }
    std::uint32_t next = 1;
    for (const RigJoint &j : joints)
        next = std::max(next, j.id.value + 1);
    m_joints = std::move(joints);
    m_nextId = std::max(m_nextId, next);
    sortParentsFirst();
    return true;
}

JointId Rig::addJoint(RigJoint joint)
{
    if (joint.parent.isValid() && indexOf(joint.parent) < 0)
        return {};
    if (!joint.id.isValid())
        joint.id = allocateId();
    else if (indexOf(joint.id) >= 0)
        return {};
    m_nextId = std::max(m_nextId, joint.id.value + 1);
    // Insert after the parent's subtree so siblings keep creation order and parents stay first.
    int insertAt = jointCount();
    if (joint.parent.isValid()) {
        const std::vector<JointId> below = subtree(joint.parent);
        int last = indexOf(joint.parent);
        for (JointId id : below)
            last = std::max(last, indexOf(id));
        insertAt = last + 1;
    }
    const JointId id = joint.id;
    m_joints.insert(m_joints.begin() + insertAt, std::move(joint));
    return id;
}

bool Rig::setJoint(const RigJoint &joint)
{
    const int index = indexOf(joint.id);
    if (index < 0)
        return false;
    if (joint.parent.isValid()) {
        if (indexOf(joint.parent) < 0 || isAncestorOrSelf(joint.id, joint.parent))
            return false;
    }
    const bool reparented = m_joints[index].parent != joint.parent;
    m_joints[index] = joint;
    if (reparented)
        sortParentsFirst();
    return true;
}

bool Rig::removeJoint(JointId id)
{
    const int index = indexOf(id);
    if (index < 0)
        return false;
    const RigJoint removed = m_joints[index];
    // Children keep their rest world transform: fold the removed joint's rest local transform
    // (T·R) into each child's offset and rest rotation.
    const Eigen::Matrix4d removedLocal =
        jointLocalMatrix(removed.offset, removed.restRotation, JointType::Fixed, removed.axis,
                         Eigen::Vector3d::Zero());
    for (RigJoint &child : m_joints) {
        if (child.parent != id)
            continue;
        const Eigen::Matrix4d childLocal =
            jointLocalMatrix(child.offset, child.restRotation, JointType::Fixed, child.axis,
                             Eigen::Vector3d::Zero());
        const Eigen::Matrix4d combined = removedLocal * childLocal;
        child.offset = combined.topRightCorner<3, 1>();
        if (!removed.restRotation.isZero()) {
            const Eigen::Matrix3d r = combined.topLeftCorner<3, 3>();
            child.restRotation = ballAnglesFromRotation(r);
        }
        child.parent = removed.parent;
    }
    m_joints.erase(m_joints.begin() + index);
    return true;
}

QString Rig::uniqueName(const QString &base) const
{
    const QString stem = base.isEmpty() ? QStringLiteral("joint") : base;
    if (!findByName(stem).isValid())
        return stem;
    for (int n = 1;; ++n) {
        const QString candidate = QStringLiteral("%1.%2").arg(stem).arg(n);
        if (!findByName(candidate).isValid())
            return candidate;
    }
}

void Rig::sortParentsFirst()
{
    // Stable topological order: a depth-first walk from the roots in current array order keeps
    // an already sorted array unchanged (important for files whose joint order others index).
    std::vector<RigJoint> sorted;
    sorted.reserve(m_joints.size());
    std::vector<bool> placed(m_joints.size(), false);
    while (sorted.size() < m_joints.size()) {
        bool progress = false;
        for (size_t i = 0; i < m_joints.size(); ++i) {
            if (placed[i])
                continue;
            const JointId parent = m_joints[i].parent;
            const bool parentPlaced =
                !parent.isValid() || std::any_of(sorted.begin(), sorted.end(),
                                                 [&](const RigJoint &j) { return j.id == parent; });
            if (parentPlaced) {
                sorted.push_back(m_joints[i]);
                placed[i] = true;
                progress = true;
            }
        }
        if (!progress)
            break; // a cycle; setJoint() refuses those, so this cannot happen
    }
    m_joints = std::move(sorted);
}

SkeletonDescription Rig::skeletonDescription() const
{
    SkeletonDescription description;
    description.joints.reserve(m_joints.size());
    for (const RigJoint &j : m_joints) {
        JointDescription d;
        d.name = j.name.toStdString();
        if (const RigJoint *p = joint(j.parent))
            d.parent = p->name.toStdString();
        d.offset = j.offset;
        d.restRotation = j.restRotation;
        d.type = j.type;
        d.axis = j.axis;
        d.limits = j.limits;
        description.joints.push_back(std::move(d));
    }
    return description;
}

std::optional<Skeleton> Rig::buildSkeleton(QString *error) const
{
    std::string message;
    std::optional<Skeleton> skeleton = Skeleton::build(skeletonDescription(), &message);
    if (!skeleton && error)
        *error = QString::fromStdString(message);
    return skeleton;
}

namespace {

std::vector<Eigen::Matrix4d> worldMatrices(const std::vector<RigJoint> &joints, const Rig &rig,
                                           bool posed)
{
    std::vector<Eigen::Matrix4d> world(joints.size());
    for (size_t i = 0; i < joints.size(); ++i) {
        const RigJoint &j = joints[i];
        const Eigen::Matrix4d local =
            jointLocalMatrix(j.offset, j.restRotation, j.type, j.axis,
                             posed ? j.pose : Eigen::Vector3d::Zero().eval());
        const int parent = rig.indexOf(j.parent);
        world[i] = parent >= 0 ? Eigen::Matrix4d(world[parent] * local) : local;
    }
    return world;
}

} // namespace

std::vector<Eigen::Matrix4d> Rig::restWorldMatrices() const
{
    return worldMatrices(m_joints, *this, false);
}

std::vector<Eigen::Matrix4d> Rig::posedWorldMatrices() const
{
    return worldMatrices(m_joints, *this, true);
}

std::vector<Eigen::Vector3d> Rig::restWorldPositions() const
{
    const std::vector<Eigen::Matrix4d> world = restWorldMatrices();
    std::vector<Eigen::Vector3d> positions;
    positions.reserve(world.size());
    for (const Eigen::Matrix4d &w : world)
        positions.emplace_back(w.topRightCorner<3, 1>());
    return positions;
}

bool Rig::operator==(const Rig &other) const
{
    return m_joints == other.m_joints;
}

} // namespace marionette
