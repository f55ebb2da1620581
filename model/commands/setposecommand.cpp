#include "setposecommand.h"

#include "rigframes.h"

#include "model/document.h"
#include "model/documentedit.h"

#include <QCoreApplication>

#include <algorithm>

namespace marionette {

QString SetPoseCommand::validate(const Rig &rig, const std::vector<JointPose> &poses)
{
    for (const JointPose &pose : poses) {
        const RigJoint *joint = rig.joint(pose.joint);
        if (!joint)
            return QCoreApplication::translate("UndoCommands", "The joint to pose does not exist.");
        if (!isFinite(pose.angles))
            return QCoreApplication::translate("UndoCommands",
                                               "The pose angles of %1 are not finite numbers.")
                .arg(joint->name);
    }
    return {};
}

SetPoseCommand::SetPoseCommand(Document *document, const std::vector<JointPose> &poses,
                               bool clampToLimits, int dragId)
    : JointEditCommand(document), m_dragId(dragId)
{
    const Rig &rig = document->rig();
    if (poses.size() == 1 && rig.joint(poses.front().joint))
        setText(QCoreApplication::translate("UndoCommands", "Pose %1")
                    .arg(rig.joint(poses.front().joint)->name));
    else
        setText(QCoreApplication::translate("UndoCommands", "Pose %n joints", nullptr,
                                            static_cast<int>(poses.size())));
    const QString problem = validate(rig, poses);
    if (!problem.isEmpty()) {
        refuse(problem);
        return;
    }
    std::vector<RigJoint> before;
    std::vector<RigJoint> after;
    for (const JointPose &pose : poses) {
        const RigJoint &current = *rig.joint(pose.joint);
        const Eigen::Vector3d angles =
            clampToLimits ? current.limits.project(pose.angles, current.type) : pose.angles;
        auto it = std::find_if(after.begin(), after.end(),
                               [&](const RigJoint &j) { return j.id == pose.joint; });
        if (it != after.end()) {
            it->pose = angles; // listed twice: the last angles win
            continue;
        }
        before.push_back(current);
        after.push_back(current);
        after.back().pose = angles;
    }
    setEdit(std::move(before), std::move(after));
}

int SetPoseCommand::id() const
{
    return m_dragId != 0 ? static_cast<int>(CommandMergeId::SetPose) : -1;
}

bool SetPoseCommand::mergeWith(const QUndoCommand *other)
{
    const auto *later = dynamic_cast<const SetPoseCommand *>(other);
    if (!later || m_dragId == 0 || later->m_dragId != m_dragId || later->isInert())
        return false;
    mergeEdit(*later);
    return true;
}

} // namespace marionette
