#include "setdoflimitscommand.h"

#include "model/document.h"
#include "model/documentedit.h"

#include "kinematics/rotation.h"

#include <QCoreApplication>

#include <cmath>

namespace marionette {

namespace {

QString axisLabel(int axis)
{
    switch (axis) {
    case 0:
        return QCoreApplication::translate("UndoCommands", "X axis");
    case 1:
        return QCoreApplication::translate("UndoCommands", "Y axis");
    default:
        return QCoreApplication::translate("UndoCommands", "Z axis");
    }
}

QString degreesText(double degrees)
{
    return QString::number(degrees, 'g', 6);
}

QString issueMessage(LimitIssue issue, int axis, double minDeg, double maxDeg)
{
    switch (issue) {
    case LimitIssue::NotFinite:
        return QCoreApplication::translate("UndoCommands", "%1: the limits must be numbers.")
            .arg(axisLabel(axis));
    case LimitIssue::BeyondFullTurn:
        return QCoreApplication::translate(
                   "UndoCommands",
                   "%1: limits must lie between -360° and 360° (they are %2° and %3°).")
            .arg(axisLabel(axis), degreesText(minDeg), degreesText(maxDeg));
    case LimitIssue::MinGreaterThanMax:
        return QCoreApplication::translate(
                   "UndoCommands", "%1: the minimum (%2°) is greater than the maximum (%3°).")
            .arg(axisLabel(axis), degreesText(minDeg), degreesText(maxDeg));
    case LimitIssue::None:
        break;
    }
    return {};
}

} // namespace

QString SetDofLimitsCommand::validateDegrees(int axis, double minDeg, double maxDeg)
{
    return issueMessage(AxisLimit::checkDegrees(minDeg, maxDeg), axis, minDeg, maxDeg);
}

QString SetDofLimitsCommand::validate(const DofLimits &limits)
{
    // The AxisLimit invariant, checked on the radians themselves (the degrees are for the text).
    for (int axis = 0; axis < 3; ++axis) {
        const double min = limits.axis[axis].min;
        const double max = limits.axis[axis].max;
        LimitIssue issue = LimitIssue::None;
        if (!std::isfinite(min) || !std::isfinite(max))
            issue = LimitIssue::NotFinite;
        else if (std::abs(min) > kFullTurnRad || std::abs(max) > kFullTurnRad)
            issue = LimitIssue::BeyondFullTurn;
        else if (min > max)
            issue = LimitIssue::MinGreaterThanMax;
        if (issue != LimitIssue::None)
            return issueMessage(issue, axis, radiansToDegrees(min), radiansToDegrees(max));
    }
    return {};
}

SetDofLimitsCommand::SetDofLimitsCommand(Document *document, JointId joint, const DofLimits &limits)
    : JointEditCommand(document)
{
    const RigJoint *current = document->rig().joint(joint);
    if (!current) {
        refuse(QCoreApplication::translate("UndoCommands", "The joint to limit does not exist."));
        return;
    }
    setText(QCoreApplication::translate("UndoCommands", "Set limits of %1").arg(current->name));
    const QString problem = validate(limits);
    if (!problem.isEmpty()) {
        refuse(problem);
        return;
    }
    RigJoint limited = *current;
    limited.limits = limits;
    setEdit({*current}, {limited});
}

std::unique_ptr<SetDofLimitsCommand>
SetDofLimitsCommand::fromDegrees(Document *document, JointId joint,
                                 const std::array<AxisDegrees, 3> &axes)
{
    DofLimits limits;
    for (int axis = 0; axis < 3; ++axis) {
        limits.axis[axis].min = degreesToRadians(axes[axis].min);
        limits.axis[axis].max = degreesToRadians(axes[axis].max);
    }
    return std::make_unique<SetDofLimitsCommand>(document, joint, limits);
}

} // namespace marionette
