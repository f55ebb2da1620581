#include "limitpresets.h"

#include "documentcontent.h"
#include "rig.h"

#include "commands/jointmirror.h"
#include "hanim/hanimnames.h"
#include "hanim/hanimtemplate.h"

#include <QCoreApplication>

#include <cmath>
#include <optional>

namespace marionette {

namespace {

/// Index of the coordinate axis `v` lies along (±), or -1.
int coordinateAxis(const Eigen::Vector3d &v, double *sign)
{
    const Eigen::Vector3d u = v.normalized();
    for (int k = 0; k < 3; ++k) {
        if (std::abs(u[k]) > 1.0 - 1e-6) {
            *sign = u[k] > 0 ? 1.0 : -1.0;
            return k;
        }
    }
    return -1;
}

AxisLimit signedRange(const AxisLimit &limit, double sign)
{
    return sign > 0 ? limit : AxisLimit{-limit.max, -limit.min};
}

/// The template joint's limits for a rig joint of another type or axis, or nullopt.
std::optional<DofLimits> convert(const HanimTemplateJoint &from, const RigJoint &to)
{
    DofLimits out = to.limits; // keeps the swing-twist part for when the user switches back
    out.mode = LimitMode::EulerBox;
    out.locked = {false, false, false};
    if (to.type == JointType::Fixed || from.type == JointType::Fixed)
        return std::nullopt;
    if (from.type == JointType::Ball && to.type == JointType::Ball) {
        out.axis = from.limits.axis;
        return out;
    }
    double sign = 1.0;
    if (from.type == JointType::Hinge && to.type == JointType::Hinge) {
        const double d = from.axis.normalized().dot(to.axis.normalized());
        if (std::abs(d) < 1.0 - 1e-6)
            return std::nullopt;
        out.axis[0] = signedRange(from.limits.axis[0], d);
        return out;
    }
    if (from.type == JointType::Hinge) { // onto a ball joint
        const int k = coordinateAxis(from.axis, &sign);
        if (k < 0)
            return std::nullopt;
        out.axis = {AxisLimit{0, 0}, AxisLimit{0, 0}, AxisLimit{0, 0}};
        out.axis[k] = signedRange(from.limits.axis[0], sign);
        return out;
    }
    const int k = coordinateAxis(to.axis, &sign); // a template box onto a hinge
    if (k < 0)
        return std::nullopt;
    out.axis[0] = signedRange(from.limits.axis[k], sign);
    return out;
}

} // namespace

QString defaultRomTemplate(const DocumentContent &content)
{
    const QString own = content.hanimTemplate;
    if (own == QLatin1String("loa1") || own == QLatin1String("loa2") ||
        own == QLatin1String("loa3"))
        return own;
    int loa = 1;
    for (const RigJoint &j : content.rig.joints()) {
        const QString name = j.hanimName.isEmpty() ? j.name : j.hanimName;
        if (hanim::isJointName(name))
            loa = std::max(loa, hanim::jointLoa(name));
    }
    return loa <= 3 ? QStringLiteral("loa%1").arg(loa) : QStringLiteral("loa3");
}

bool presetLimits(const Rig &rig, LimitPreset preset, const QString &templateId, LimitsEdit *out,
                  QString *error)
{
    const QString id = preset == LimitPreset::Paper
                           ? QStringLiteral("paper14")
                           : (templateId.isEmpty() ? QStringLiteral("loa3") : templateId);
    HanimTemplate t;
    QString problem;
    if (!HanimTemplate::load(id, &t, &problem)) {
        if (error)
            *error = problem;
        return false;
    }
    LimitsEdit edit;
    for (const RigJoint &j : rig.joints()) {
        int index = j.hanimName.isEmpty() ? -1 : t.indexOf(j.hanimName);
        if (index < 0)
            index = t.indexOf(j.name);
        if (index < 0)
            continue;
        const HanimTemplateJoint &from = t.joints[index];
        if (const std::optional<DofLimits> limits = convert(from, j))
            edit.limits.emplace_back(j.id, *limits);
        else if (j.type != JointType::Fixed && from.type != JointType::Fixed)
            edit.notes << QCoreApplication::translate(
                              "LimitPresets",
                              "%1: the preset's %2 limits do not fit this %3 joint; kept as it was")
                              .arg(j.name, QString::fromLatin1(jointTypeName(from.type).data()),
                                   QString::fromLatin1(jointTypeName(j.type).data()));
    }
    *out = std::move(edit);
    return true;
}

LimitsEdit mirroredLimitsToPartners(const Rig &rig, std::span<const JointId> joints)
{
    LimitsEdit edit;
    for (JointId id : joints) {
        const RigJoint *j = rig.joint(id);
        const RigJoint *partner = rig.joint(mirrorPartner(rig, id));
        if (!j || !partner)
            continue;
        if (partner->type != j->type) {
            edit.notes << QCoreApplication::translate(
                              "LimitPresets", "%1 and %2 are different joint types; not mirrored")
                              .arg(j->name, partner->name);
            continue;
        }
        DofLimits mirrored = mirroredAcrossX(j->limits);
        if (j->type == JointType::Hinge) {
            // The range is about the mirrored axis (x, −y, −z); a partner whose own axis points
            // the other way (rigs often share one hinge axis) turns the other way.
            const Eigen::Vector3d axis(j->axis.x(), -j->axis.y(), -j->axis.z());
            const double d = axis.normalized().dot(partner->axis.normalized());
            if (std::abs(d) < 1.0 - 1e-6) {
                edit.notes << QCoreApplication::translate(
                                  "LimitPresets",
                                  "%1 and %2 have hinge axes that are not mirror images; not "
                                  "mirrored")
                                  .arg(j->name, partner->name);
                continue;
            }
            mirrored.axis[0] = signedRange(mirrored.axis[0], d);
        }
        edit.limits.emplace_back(partner->id, mirrored);
    }
    return edit;
}

} // namespace marionette
