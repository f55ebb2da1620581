#include "setdoflimitscommand.h"

#include "model/document.h"
#include "model/documentedit.h"

#include "kinematics/rotation.h"

#include <QCoreApplication>

#include <algorithm>
#include <cmath>
#include <numbers>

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

/// The SwingTwistLimit invariants (SwingTwistLimit::validate()), in the user's language.
QString validateSwingTwist(const SwingTwistLimit &st)
{
    auto isUnit = [](const Eigen::Vector3d &v) {
        return v.allFinite() && std::abs(v.norm() - 1.0) < 1e-6;
    };
    if (!isUnit(st.twistAxis))
        return QCoreApplication::translate("UndoCommands",
                                           "Swing-twist: the twist axis must be a unit vector.");
    if (!isUnit(st.swingAxis) || std::abs(st.swingAxis.dot(st.twistAxis)) > 1e-6)
        return QCoreApplication::translate(
            "UndoCommands",
            "Swing-twist: the swing axis must be a unit vector perpendicular to the twist axis.");
    for (double h : st.swing) {
        if (!std::isfinite(h) || h < 0.0 || h > std::numbers::pi)
            return QCoreApplication::translate(
                "UndoCommands", "Swing-twist: the swing half-angles must lie between 0° and 180°.");
    }
    const double min = st.twist.min, max = st.twist.max;
    if (!std::isfinite(min) || !std::isfinite(max))
        return QCoreApplication::translate("UndoCommands",
                                           "Swing-twist: the twist limits must be numbers.");
    if (min > max)
        return QCoreApplication::translate(
                   "UndoCommands",
                   "Swing-twist: the twist minimum (%1°) is greater than the maximum (%2°).")
            .arg(degreesText(radiansToDegrees(min)), degreesText(radiansToDegrees(max)));
    if (!st.twist.isFree() && (min < -std::numbers::pi - 1e-12 || max > std::numbers::pi + 1e-12))
        return QCoreApplication::translate(
                   "UndoCommands",
                   "Swing-twist: the twist limits must lie between -180° and 180° (they are %1° "
                   "and %2°).")
            .arg(degreesText(radiansToDegrees(min)), degreesText(radiansToDegrees(max)));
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
    return validateSwingTwist(limits.swingTwist);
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

SetDofLimitsCommand::SetDofLimitsCommand(Document *document,
                                         const std::vector<std::pair<JointId, DofLimits>> &limits,
                                         const QString &text)
    : JointEditCommand(document)
{
    const Rig &rig = document->rig();
    std::vector<RigJoint> before, after;
    for (const auto &[joint, jointLimits] : limits) {
        const RigJoint *current = rig.joint(joint);
        if (!current) {
            refuse(
                QCoreApplication::translate("UndoCommands", "The joint to limit does not exist."));
            return;
        }
        const QString problem = validate(jointLimits);
        if (!problem.isEmpty()) {
            refuse(
                QCoreApplication::translate("UndoCommands", "%1: %2").arg(current->name, problem));
            return;
        }
        const auto it = std::find_if(after.begin(), after.end(),
                                     [&](const RigJoint &j) { return j.id == joint; });
        if (it != after.end()) {
            it->limits = jointLimits; // listed twice: the last limits win
            continue;
        }
        before.push_back(*current);
        after.push_back(*current);
        after.back().limits = jointLimits;
    }
    if (!text.isEmpty())
        setText(text);
    else if (before.size() == 1)
        setText(
            QCoreApplication::translate("UndoCommands", "Set limits of %1").arg(before[0].name));
    else
        setText(QCoreApplication::translate("UndoCommands", "Set limits of %n joints", nullptr,
                                            static_cast<int>(before.size())));
    setEdit(std::move(before), std::move(after));
}

std::unique_ptr<SetDofLimitsCommand>
SetDofLimitsCommand::fromDegrees(Document *document, JointId joint,
                                 const std::array<AxisDegrees, 3> &axes)
{
    // Only the ranges change: the joint's mode, locks and swing-twist part stay.
    const RigJoint *current = document->rig().joint(joint);
    DofLimits limits = current ? current->limits : DofLimits();
    for (int axis = 0; axis < 3; ++axis) {
        limits.axis[axis].min = degreesToRadians(axes[axis].min);
        limits.axis[axis].max = degreesToRadians(axes[axis].max);
    }
    return std::make_unique<SetDofLimitsCommand>(document, joint, limits);
}

} // namespace marionette
