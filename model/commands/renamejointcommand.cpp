#include "renamejointcommand.h"

#include "model/document.h"
#include "model/documentedit.h"

#include <QCoreApplication>

namespace marionette {

namespace {

// MS3D stores names as 8-bit characters; Marionette writes them as Latin-1, so anything beyond
// U+00FF (or a control character, which no tool displays) would be lost on save.
bool isStorableInMs3d(QChar c)
{
    const char16_t u = c.unicode();
    return u <= 0xff && u >= 0x20 && !(u >= 0x7f && u <= 0x9f);
}

} // namespace

QString RenameJointCommand::validateName(const Rig &rig, const QString &name, JointId self)
{
    if (name.trimmed().isEmpty())
        return QCoreApplication::translate("UndoCommands", "A joint name cannot be empty.");
    for (QChar c : name) {
        if (!isStorableInMs3d(c))
            return QCoreApplication::translate(
                       "UndoCommands",
                       "The joint name '%1' contains characters that MS3D files cannot store "
                       "(only Latin-1 letters, digits and signs are allowed).")
                .arg(name);
    }
    if (name.size() > kMaxNameLength)
        return QCoreApplication::translate(
                   "UndoCommands",
                   "The joint name '%1' has %2 characters; MS3D files allow at most %3.")
            .arg(name)
            .arg(name.size())
            .arg(kMaxNameLength);
    const JointId existing = rig.findByName(name);
    if (existing.isValid() && existing != self)
        return QCoreApplication::translate("UndoCommands", "Another joint is already called '%1'.")
            .arg(name);
    return {};
}

RenameJointCommand::RenameJointCommand(Document *document, JointId joint, const QString &newName)
    : JointEditCommand(document)
{
    const RigJoint *current = document->rig().joint(joint);
    if (!current) {
        refuse(QCoreApplication::translate("UndoCommands", "The joint to rename does not exist."));
        return;
    }
    setText(QCoreApplication::translate("UndoCommands", "Rename joint %1 to %2")
                .arg(current->name, newName));
    if (newName == current->name) {
        markNoOp();
        return;
    }
    const QString problem = validateName(document->rig(), newName, joint);
    if (!problem.isEmpty()) {
        refuse(problem);
        return;
    }
    RigJoint renamed = *current;
    renamed.name = newName;
    setEdit({*current}, {renamed});
}

} // namespace marionette
