#pragma once

#include <QStringList>

/// `marionette-cli ik IN --effector J --target X Y Z [--chain N] [--pin J…] [--pose POSE.json]`:
/// moves joint J of IN (a SKEL.json or the rig of an .ms3d) to the target (model units) with
/// damped least squares (CCD fallback), within the joints' limits, starting from POSE.json (or
/// rest). Prints the pose as POSE.json ({"angles_deg": …}, which pose and fk accept) plus the
/// effector, target, the point reached, the remaining distance and the chain. An unreachable
/// target is not an error: the closest pose found is printed, a note on stderr says so, exit 0.
/// Returns a CliExitCode.
int ikCommand(const QStringList &arguments);
