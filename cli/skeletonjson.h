#pragma once

#include "kinematics/skeleton.h"
#include "kinematics/skeletondescription.h"

#include <QJsonDocument>
#include <QString>

#include <optional>

/// SKEL.json ↔ SkeletonDescription. Depends on Qt Core, kinematics and jsonutil only (nothing of
/// the CLI), so model code can use it too: the two files move to model/io/ as they are.
///   {"joints": [{"name": "l_hip", "parent": "sacroiliac" | null, "offset": [x, y, z],
///                "rest_rotation_deg": [x, y, z], "type": "ball" | "hinge" | "fixed",
///                "axis": [x, y, z], "limits_deg": {"x": [min, max], "y": [...], "z": [...]}}]}
///                "locked": ["y"],
///                "swing_twist": {"twist_axis": [x, y, z], "swing_axis": [x, y, z],
///                                "twist_deg": [min, max], "swing_deg": [+u, +v, -u, -v],
///                                "locked": ["twist", "swing"]},
///                "limit_mode": "euler_box" | "swing_twist"}]}
/// Offsets are metres relative to the parent; omitted fields default to zero / ball / x axis /
/// free; joints may come in any order. Unknown keys are ignored. Angles are degrees here and
/// radians in the description. "locked" holds the box axes (a hinge's angle is "x") at their
/// lock value; "swing_twist" switches a ball joint to swing-twist limits (docs/posing.md):
/// twist_axis is the bone's direction in the rest frame, swing_axis (optional; made
/// perpendicular) the swing's u axis, swing_deg the half-angles (one number: all four);
/// "limit_mode": "euler_box" keeps the swing-twist values but uses the box.
namespace skeletonjson {

/// Parses a document. False and a one-line, translated `error` naming the joint on failure.
bool parse(const QJsonDocument &document, marionette::SkeletonDescription *out, QString *error);

/// Builds a Skeleton from a description, wording Skeleton::build()'s errors as translated
/// one-liners ("joint 'l_knee': unknown parent 'l_hipp'").
std::optional<marionette::Skeleton> build(const marionette::SkeletonDescription &description,
                                          QString *error);

/// Reads, parses and builds in one go. `error` does not name the file (callers prefix it).
std::optional<marionette::Skeleton> readFile(const QString &path, QString *error);

/// The description as a SKEL.json document (the inverse of parse()).
QJsonDocument write(const marionette::SkeletonDescription &description);

} // namespace skeletonjson
