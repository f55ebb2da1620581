#pragma once

#include "kinematics/pose.h"
#include "kinematics/skeleton.h"

#include <QJsonDocument>
#include <QJsonObject>
#include <QString>

/// POSE.json → Pose for a skeleton: {"angles_deg": {"l_elbow": [x, y, z], ...}}. Degrees here,
/// radians in the Pose. A ball joint takes up to three values (missing ones are 0), a hinge its
/// first value as the angle about its axis, a fixed joint ignores them; a bare number counts as
/// [number]. Joints not named stay at rest; a name the skeleton does not have, and an angle that
/// is not a finite number (1e999 reads as infinity), are errors.
namespace posejson {

/// False and a one-line, translated `error` (naming the joint) on failure.
bool parse(const QJsonDocument &document, const marionette::Skeleton &skeleton,
           marionette::Pose *out, QString *error);

/// Reads and parses. `error` does not name the file (callers prefix it).
bool readFile(const QString &path, const marionette::Skeleton &skeleton, marionette::Pose *out,
              QString *error);

/// The pose as POSE.json's "angles_deg" object (what parse() reads back): every joint with a
/// degree of freedom, [x, y, z] for a ball joint, [angle] for a hinge, degrees.
QJsonObject anglesJson(const marionette::Pose &pose, const marionette::Skeleton &skeleton);
/// Writes {"angles_deg": anglesJson()} atomically; false and `error` (not naming the file).
bool writeFile(const QString &path, const marionette::Pose &pose,
               const marionette::Skeleton &skeleton, QString *error);

} // namespace posejson
