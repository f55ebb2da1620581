#include "setjointpropertiescommand.h"

#include "rigframes.h"

#include "model/document.h"
#include "model/documentedit.h"

#include <QCoreApplication>

#include <cmath>

namespace marionette {

namespace {

/// `base` with the fields this command edits taken from `source`.
RigJoint withProperties(RigJoint base, const RigJoint &source)
{
    base.hanimName = source.hanimName;
    base.type = source.type;
    base.axis = source.axis;
    base.color = source.color;
    base.hasColor = source.hasColor;
    base.comment = source.comment;
    return base;
}

} // namespace

QString SetJointPropertiesCommand::validate(const Rig &rig, const RigJoint &newJoint)
{
    const RigJoint *current = rig.joint(newJoint.id);
    if (!current)
        return QCoreApplication::translate("UndoCommands", "The joint to edit does not exist.");
    if (newJoint.type != JointType::Ball && newJoint.type != JointType::Hinge &&
        newJoint.type != JointType::Fixed)
        return QCoreApplication::translate("UndoCommands", "Unknown joint type.");
    if (!isFinite(newJoint.axis) || newJoint.axis.norm() < 1e-12)
        return QCoreApplication::translate(
                   "UndoCommands", "The hinge axis of %1 must be a non-zero finite direction.")
            .arg(current->name);
    for (float c : newJoint.color) {
        if (!(c >= 0.0f && c <= 1.0f))
            return QCoreApplication::translate(
                       "UndoCommands", "The colour components of %1 must lie between 0 and 1.")
                .arg(current->name);
    }
    if (!newJoint.hanimName.isEmpty()) {
        const JointId other = rig.findByHanimName(newJoint.hanimName);
        if (other.isValid() && other != newJoint.id)
            return QCoreApplication::translate("UndoCommands",
                                               "Joint %1 already plays the H-Anim joint %2.")
                .arg(rig.joint(other)->name, newJoint.hanimName);
    }
    return {};
}

SetJointPropertiesCommand::SetJointPropertiesCommand(Document *document, const RigJoint &newJoint)
    : JointEditCommand(document)
{
    const RigJoint *current = document->rig().joint(newJoint.id);
    init(current ? *current : newJoint, newJoint);
}

void SetJointPropertiesCommand::init(const RigJoint &oldJoint, const RigJoint &newJoint)
{
    const Rig &rig = document()->rig();
    const RigJoint *current = rig.joint(newJoint.id);
    if (current)
        setText(QCoreApplication::translate("UndoCommands", "Edit joint %1").arg(current->name));
    if (current && oldJoint.id != newJoint.id) {
        refuse(QCoreApplication::translate("UndoCommands",
                                           "The old and new values describe different joints."));
        return;
    }
    const QString problem = validate(rig, newJoint);
    if (!problem.isEmpty()) {
        refuse(problem);
        return;
    }
    RigJoint before = withProperties(*current, oldJoint);
    RigJoint after = withProperties(*current, newJoint);
    // Normalise only an axis the user changed: an untouched one keeps its bits.
    if (after.axis != before.axis)
        after.axis.normalize();
    setEdit({before}, {after});
}

} // namespace marionette
