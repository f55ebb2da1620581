#include "movejointcommand.h"

#include "rigframes.h"

#include "model/document.h"
#include "model/documentedit.h"

#include "kinematics/pose.h"

#include <QCoreApplication>

#include <algorithm>
#include <optional>

namespace marionette {

MoveJointCommand::MoveJointCommand(Document *document, JointId joint,
                                   const Eigen::Vector3d &worldPosition, Mode mode, int mergeKey)
    : JointEditCommand(document), m_mode(mode), m_mergeKey(mergeKey)
{
    init({JointMove{joint, worldPosition}});
}

MoveJointCommand::MoveJointCommand(Document *document, const std::vector<JointMove> &moves,
                                   Mode mode, int mergeKey)
    : JointEditCommand(document), m_mode(mode), m_mergeKey(mergeKey)
{
    init(moves);
}

QString MoveJointCommand::validate(const Rig &rig, const std::vector<JointMove> &moves)
{
    for (const JointMove &move : moves) {
        const RigJoint *joint = rig.joint(move.joint);
        if (!joint)
            return QCoreApplication::translate("UndoCommands", "The joint to move does not exist.");
        if (!isFinite(move.worldPosition))
            return QCoreApplication::translate(
                       "UndoCommands", "The new position of joint %1 is not a finite number.")
                .arg(joint->name);
    }
    return {};
}

void MoveJointCommand::init(const std::vector<JointMove> &moves)
{
    const Rig &rig = document()->rig();
    if (moves.size() == 1 && rig.joint(moves.front().joint))
        setText(QCoreApplication::translate("UndoCommands", "Move joint %1")
                    .arg(rig.joint(moves.front().joint)->name));
    else
        setText(QCoreApplication::translate("UndoCommands", "Move %n joints", nullptr,
                                            static_cast<int>(moves.size())));
    const QString problem = validate(rig, moves);
    if (!problem.isEmpty()) {
        refuse(problem);
        return;
    }

    for (const JointMove &move : moves) {
        if (std::find(m_moved.begin(), m_moved.end(), move.joint) == m_moved.end())
            m_moved.push_back(move.joint);
    }
    std::sort(m_moved.begin(), m_moved.end());
    std::vector<RigJoint> after = movedJoints(rig, moves, m_mode);
    std::vector<RigJoint> before;
    before.reserve(after.size());
    for (const RigJoint &joint : after)
        before.push_back(*rig.joint(joint.id));
    setEdit(before, std::move(after));
}

std::vector<RigJoint> MoveJointCommand::movedJoints(const Rig &rig,
                                                    const std::vector<JointMove> &moves, Mode mode)
{
    if (!validate(rig, moves).isEmpty())
        return {};
    const std::vector<RigJoint> &joints = rig.joints();
    const std::vector<Eigen::Matrix4d> oldWorld = rig.restWorldMatrices();
    std::vector<std::optional<Eigen::Vector3d>> target(joints.size());
    std::vector<bool> moved(joints.size(), false);
    for (const JointMove &move : moves) {
        const int index = rig.indexOf(move.joint);
        target[index] = move.worldPosition; // a joint listed twice: the last position wins
        moved[index] = true;
    }
    if (mode == Mode::ChildrenStay) {
        for (size_t i = 0; i < joints.size(); ++i) {
            const int parent = rig.indexOf(joints[i].parent);
            if (parent >= 0 && moved[parent] && !moved[i])
                target[i] = oldWorld[i].topRightCorner<3, 1>().eval();
        }
    }

    // Parents come first, so each joint's parent already has its new world matrix. Moving pivots
    // changes no rotation, so only the offsets of joints with a target need recomputing.
    std::vector<Eigen::Matrix4d> newWorld(joints.size());
    std::vector<RigJoint> after;
    for (size_t i = 0; i < joints.size(); ++i) {
        const RigJoint &old = joints[i];
        const int parent = rig.indexOf(old.parent);
        const Eigen::Matrix4d parentWorld =
            parent >= 0 ? newWorld[parent] : Eigen::Matrix4d::Identity().eval();
        RigJoint updated = old;
        if (target[i])
            updated.offset = pointInFrame(parentWorld, *target[i]);
        newWorld[i] =
            parentWorld * jointLocalMatrix(updated.offset, updated.restRotation, JointType::Fixed,
                                           updated.axis, Eigen::Vector3d::Zero());
        if (!(updated == old))
            after.push_back(std::move(updated));
    }
    return after;
}

int MoveJointCommand::id() const
{
    return m_mergeKey != 0 ? static_cast<int>(CommandMergeId::MoveJoint) : -1;
}

bool MoveJointCommand::mergeWith(const QUndoCommand *other)
{
    const auto *later = dynamic_cast<const MoveJointCommand *>(other);
    if (!later || later->m_mergeKey != m_mergeKey || m_mergeKey == 0 || later->m_mode != m_mode ||
        later->m_moved != m_moved || later->isInert())
        return false;
    mergeEdit(*later);
    return true;
}

} // namespace marionette
