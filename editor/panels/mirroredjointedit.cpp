#include "mirroredjointedit.h"

#include "editor/application/editorstate.h"
#include "model/commands/compositecommand.h"
#include "model/commands/documentcommand.h"
#include "model/commands/jointmirror.h"
#include "model/commands/renamejointcommand.h"
#include "model/commands/setjointpropertiescommand.h"
#include "model/document.h"

#include <QCoreApplication>
#include <QUndoStack>

namespace marionette {

bool MirroredJointEdit::push(EditorState *state, JointId joint, const CommandFactory &make,
                             QString *error)
{
    Document *document = state->document();
    std::unique_ptr<DocumentCommand> primary = make(joint, false);
    if (!primary)
        return false;
    if (primary->isInert()) {
        if (error)
            *error = primary->errorString();
        return false;
    }
    const JointId partner = state->mirrorMode() ? mirrorPartner(document->rig(), joint) : JointId{};
    std::unique_ptr<DocumentCommand> second = partner.isValid() ? make(partner, true) : nullptr;
    if (!second || second->isInert())
        return pushCommand(std::move(primary), error);

    CommandBatch batch(
        document,
        QCoreApplication::translate("UndoCommands", "%1 (mirrored)").arg(primary->text()));
    if (!batch.add(std::move(primary), error))
        return false;
    // The partner's command was built before the first one ran; it stores the partner's new
    // values, which the first command does not touch.
    batch.add(std::move(second));
    return batch.push();
}

bool MirroredJointEdit::rename(EditorState *state, JointId joint, const QString &name,
                               QString *error)
{
    Document *document = state->document();
    const QString partnerName = mirroredSideName(name);
    return push(
        state, joint,
        [&](JointId target, bool mirrored) -> std::unique_ptr<DocumentCommand> {
            if (mirrored && partnerName.isEmpty())
                return nullptr;
            return std::make_unique<RenameJointCommand>(document, target,
                                                        mirrored ? partnerName : name);
        },
        error);
}

bool MirroredJointEdit::setHanimName(EditorState *state, JointId joint, const QString &hanimName,
                                     QString *error)
{
    Document *document = state->document();
    const QString partnerName = mirroredSideName(hanimName);
    return push(
        state, joint,
        [&](JointId target, bool mirrored) -> std::unique_ptr<DocumentCommand> {
            const RigJoint *targetJoint = document->rig().joint(target);
            if (!targetJoint || (mirrored && partnerName.isEmpty()))
                return nullptr;
            RigJoint changed = *targetJoint;
            changed.hanimName = mirrored ? partnerName : hanimName;
            return std::make_unique<SetJointPropertiesCommand>(document, changed);
        },
        error);
}

Eigen::Vector3d MirroredJointEdit::mirroredRotation(const Eigen::Vector3d &euler)
{
    return {euler.x(), -euler.y(), -euler.z()};
}

Eigen::Vector3d MirroredJointEdit::mirroredAxis(const Eigen::Vector3d &axis)
{
    return {axis.x(), -axis.y(), -axis.z()};
}

DofLimits MirroredJointEdit::mirroredLimits(const DofLimits &limits)
{
    // The kinematics' mirror also carries locks and the swing-twist part (docs/posing.md).
    return mirroredAcrossX(limits);
}

} // namespace marionette
