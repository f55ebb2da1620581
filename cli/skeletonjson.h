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
/// Offsets are metres relative to the parent; omitted fields default to zero / ball / x axis /
/// free; joints may come in any order. Unknown keys are ignored. Angles are degrees here and
/// radians in the description.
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
