#pragma once

#include "model/rig.h"

#include "kinematics/doflimits.h"
#include "kinematics/jointtype.h"

#include <Eigen/Core>
#include <QByteArray>
#include <QString>
#include <QStringList>
#include <QStringView>

#include <vector>

namespace marionette {

/// One joint of an H-Anim template: H-Anim 2.0 name, hierarchy, default centre (absolute
/// humanoid coordinates, metres), joint type and DOF limits (radians).
struct HanimTemplateJoint
{
    /// H-Anim 2.0 name ("l_talocrural").
    QString name;
    /// H-Anim 1.1 name ("l_ankle"), empty when the joint has none.
    QString hanim1Name;
    /// Other names the joint is known by (1.1 name, X3D UOM aliases).
    QStringList aliases;
    /// Parent's name, empty for the root.
    QString parent;
    /// Index of the parent in HanimTemplate::joints (-1 for the root); parents come first.
    int parentIndex = -1;
    /// Joint centre in the H-Anim frame (metres, +Y up, faces +Z, left = +X).
    Eigen::Vector3d center = Eigen::Vector3d::Zero();
    /// Where the centre comes from ("X3DUOM", ...), for display.
    QString centerSource;
    /// H-Anim segment the joint moves ("l_calf").
    QString segment;
    JointType type = JointType::Ball;
    /// Hinge axis (unit) in the humanoid frame; UnitX for other types.
    Eigen::Vector3d axis = Eigen::Vector3d::UnitX();
    /// Limits in radians (a hinge keeps its angle in axis[0]); free axes stay at the default.
    DofLimits limits;
    /// Why these limits (source and policy), for display.
    QString limitsSource;
};

/// A named point on the body (end effector, landmark) from the template.
struct HanimTemplateSite
{
    QString name;
    QString hanim1Name;
    /// Joint whose segment carries the site, empty when the data gives none.
    QString joint;
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
};

/// An H-Anim skeleton template (LOA 1, 2, 3 or the seed paper's 14 joints) as read from its JSON
/// file (format: docs/hanim.md). Joints are parents-first; exactly one root.
struct HanimTemplate
{
    QString id;
    /// Translated name for menus ("H-Anim LOA 1 (18 joints)").
    QString displayName;
    /// H-Anim level of articulation, -1 for templates that are not a LOA (paper14).
    int loa = -1;
    /// Standing height of the figure the centres belong to (metres; skull vertex height).
    double height = 0.0;
    std::vector<HanimTemplateJoint> joints;
    std::vector<HanimTemplateSite> sites;

    /// Ids of the built-in templates: "loa1", "loa2", "loa3", "paper14".
    static QStringList availableIds();
    /// Loads a built-in template from the resource :/hanim/<id>.json. False and a message naming
    /// the file and the problem on failure (*out is untouched then).
    static bool load(const QString &id, HanimTemplate *out, QString *error);
    /// Loads a user-provided template file (same format and validation).
    static bool loadFromFile(const QString &path, HanimTemplate *out, QString *error);
    /// Parses template JSON; `fileName` is only used in messages.
    static bool parse(const QByteArray &json, const QString &fileName, HanimTemplate *out,
                      QString *error);

    /// Index of the joint called `name` (H-Anim 2.0 name), or -1.
    int indexOf(QStringView name) const;
    /// Joint centres in template order.
    std::vector<Eigen::Vector3d> centers() const;
    /// The template as an editable rig: names and hanimName = H-Anim 2.0 names, offsets =
    /// centre − parent centre, rest rotations zero, types, axes and limits from the template.
    Rig toRig() const;
};

} // namespace marionette
