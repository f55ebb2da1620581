#include "mirroredjointedit.h"

#include "editor/editorstate.h"
#include "model/commands/documentcommand.h"
#include "model/commands/jointmirror.h"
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

    QUndoStack *stack = document->undoStack();
    stack->beginMacro(
        QCoreApplication::translate("UndoCommands", "%1 (mirrored)").arg(primary->text()));
    const bool ok = pushCommand(std::move(primary), error);
    // The partner's command was built before the first one ran; its "before" values are the
    // partner's, which the first command does not touch.
    pushCommand(std::move(second));
    stack->endMacro();
    return ok;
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
    DofLimits out = limits;
    for (int a : {1, 2})
        out.axis[a] = AxisLimit{-limits.axis[a].max, -limits.axis[a].min};
    return out;
}

} // namespace marionette
