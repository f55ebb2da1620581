#include "setrestrotationcommand.h"

#include "rigframes.h"

#include "model/document.h"
#include "model/documentedit.h"

#include <QCoreApplication>

namespace marionette {

SetRestRotationCommand::SetRestRotationCommand(Document *document, JointId joint,
                                               const Eigen::Vector3d &restRotation)
    : JointEditCommand(document)
{
    const RigJoint *current = document->rig().joint(joint);
    if (!current) {
        refuse(QCoreApplication::translate("UndoCommands", "The joint to rotate does not exist."));
        return;
    }
    setText(
        QCoreApplication::translate("UndoCommands", "Set rest rotation of %1").arg(current->name));
    if (!isFinite(restRotation)) {
        refuse(QCoreApplication::translate("UndoCommands",
                                           "The rest rotation of %1 is not a finite number.")
                   .arg(current->name));
        return;
    }
    RigJoint rotated = *current;
    rotated.restRotation = restRotation;
    setEdit({*current}, {rotated});
}

} // namespace marionette
