#include "addjointcommand.h"

#include "renamejointcommand.h"
#include "rigframes.h"

#include "model/document.h"
#include "model/documentedit.h"

#include <QCoreApplication>

namespace marionette {

AddJointCommand::AddJointCommand(Document *document, JointId parent, const Eigen::Vector3d &offset,
                                 const QString &name)
    : DocumentCommand(document)
{
    RigJoint joint;
    joint.parent = parent;
    joint.offset = offset;
    joint.name = name;
    init(std::move(joint));
}

AddJointCommand::AddJointCommand(Document *document, const RigJoint &joint)
    : DocumentCommand(document)
{
    init(joint);
}

std::unique_ptr<AddJointCommand>
AddJointCommand::atWorldPosition(Document *document, JointId parent,
                                 const Eigen::Vector3d &worldPosition, const QString &name)
{
    // An unknown parent gets identity here; the constructor then refuses it with its message.
    const Eigen::Vector3d offset =
        pointInFrame(restWorldMatrix(document->rig(), parent), worldPosition);
    return std::make_unique<AddJointCommand>(document, parent, offset, name);
}

void AddJointCommand::init(RigJoint joint)
{
    const Rig &rig = document()->rig();
    const QString base = joint.name.isEmpty() ? QStringLiteral("joint") : joint.name;
    joint.name = rig.uniqueName(base);
    setText(QCoreApplication::translate("UndoCommands", "Add joint %1").arg(joint.name));
    if (joint.parent.isValid() && !rig.joint(joint.parent)) {
        refuse(QCoreApplication::translate("UndoCommands",
                                           "The parent of the new joint does not exist."));
        return;
    }
    if (!isFinite(joint.offset) || !isFinite(joint.restRotation) || !isFinite(joint.pose)) {
        refuse(QCoreApplication::translate(
            "UndoCommands", "The position of the new joint is not a finite number."));
        return;
    }
    const QString problem = RenameJointCommand::validateName(rig, joint.name);
    if (!problem.isEmpty()) {
        refuse(problem);
        return;
    }
    m_rig = rig;
    joint.id = JointId{};
    m_id = m_rig.addJoint(std::move(joint));
    if (!m_id.isValid())
        refuse(QCoreApplication::translate("UndoCommands", "The joint could not be added."));
}

std::size_t AddJointCommand::memoryUsage() const
{
    return DocumentCommand::memoryUsage() + m_rig.memoryUsage();
}

void AddJointCommand::apply(DocumentEdit &edit)
{
    edit.swapRig(m_rig);
}

} // namespace marionette
