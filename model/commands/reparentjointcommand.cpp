#include "reparentjointcommand.h"

#include "rigframes.h"

#include "model/animationedit.h"
#include "model/document.h"
#include "model/documentedit.h"

#include "kinematics/rotation.h"

#include <QCoreApplication>

namespace marionette {

QString ReparentJointCommand::validate(const Rig &rig, JointId joint, JointId newParent)
{
    const RigJoint *moved = rig.joint(joint);
    if (!moved)
        return QCoreApplication::translate("UndoCommands", "The joint to move does not exist.");
    if (!newParent.isValid())
        return {};
    const RigJoint *parent = rig.joint(newParent);
    if (!parent)
        return QCoreApplication::translate("UndoCommands", "The new parent joint does not exist.");
    if (rig.isAncestorOrSelf(joint, newParent)) {
        if (joint == newParent)
            return QCoreApplication::translate("UndoCommands", "A joint cannot be its own parent.");
        return QCoreApplication::translate(
                   "UndoCommands",
                   "%1 cannot become the parent of %2: it is below %2 in the hierarchy.")
            .arg(parent->name, moved->name);
    }
    return {};
}

ReparentJointCommand::ReparentJointCommand(Document *document, JointId joint, JointId newParent)
    : DocumentCommand(document)
{
    const Rig &rig = document->rig();
    const QString problem = validate(rig, joint, newParent);
    if (!problem.isEmpty()) {
        refuse(problem);
        return;
    }
    RigJoint moved = *rig.joint(joint);
    if (const RigJoint *parent = rig.joint(newParent))
        setText(QCoreApplication::translate("UndoCommands", "Move joint %1 under %2")
                    .arg(moved.name, parent->name));
    else
        setText(
            QCoreApplication::translate("UndoCommands", "Make joint %1 a root").arg(moved.name));
    if (moved.parent == newParent) {
        markNoOp();
        return;
    }

    // New local rest transform L' = W(new parent)⁻¹ · W(joint): same world frame, so the
    // subtree (whose offsets are relative to this joint) does not move either.
    const Eigen::Matrix4d world = restWorldMatrix(rig, joint);
    const Eigen::Matrix4d oldParentWorld = restWorldMatrix(rig, moved.parent);
    const Eigen::Matrix4d newParentWorld = restWorldMatrix(rig, newParent);
    moved.offset = pointInFrame(newParentWorld, world.topRightCorner<3, 1>());
    const Eigen::Matrix3d oldParentRotation = oldParentWorld.topLeftCorner<3, 3>();
    const Eigen::Matrix3d newParentRotation = newParentWorld.topLeftCorner<3, 3>();
    // Only re-derive the angles when the parents' frames differ: the Euler round trip costs a few
    // ulps that the common case (unrotated rigs) should not pay.
    if ((oldParentRotation - newParentRotation).cwiseAbs().maxCoeff() > 1e-15) {
        const Eigen::Matrix3d local =
            newParentRotation.transpose() * Eigen::Matrix3d(world.topLeftCorner<3, 3>());
        moved.restRotation = ballAnglesFromRotation(local);
    }
    moved.parent = newParent;
    // A file's unresolved parent name only describes the joint while it stays that root.
    moved.unresolvedParentName.clear();

    const Rig before = rig;
    m_rig = rig;
    m_rig.setJoint(moved);

    // Keys are relative to the parent: re-express the moved joint's so its animated world
    // transform stays the same (its subtree follows it).
    const Animation &animation = document->content().animation;
    const JointId changed[] = {joint};
    Animation reexpressed = reexpressedForHierarchy(animation, before, m_rig, changed);
    m_changesKeys = !(reexpressed == animation);
    if (m_changesKeys)
        m_animation = std::move(reexpressed);
}

std::size_t ReparentJointCommand::memoryUsage() const
{
    return DocumentCommand::memoryUsage() + m_rig.memoryUsage() +
           (m_changesKeys ? m_animation.memoryUsage() : 0);
}

void ReparentJointCommand::apply(DocumentEdit &edit)
{
    edit.swapRig(m_rig);
    if (m_changesKeys)
        edit.swapAnimation(m_animation);
}

} // namespace marionette
