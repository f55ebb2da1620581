#pragma once

#include <QString>

namespace marionette {

class Rig;

/// Reads POSE.json, the format `marionette-cli pose`, `fk` and `ik` share:
/// {"angles_deg": {"l_elbow": [x, y, z], "r_knee": 40, ...}}, degrees, joints by name or H-Anim
/// name, up to three angles (missing ones 0; a hinge uses the first). Sets those joints' pose in
/// `rig` (the others keep theirs). False and a one-line translated `error` (not naming the file)
/// for unreadable JSON, an unknown joint or an angle that is not a finite number; `rig` is then
/// unchanged. (cli/posejson.cpp reads the same format for a kinematic Skeleton; the editor does
/// not link the CLI's library.)
bool applyPoseFile(const QString &path, Rig *rig, QString *error);

} // namespace marionette
