#pragma once

#include <QStringList>

/// `marionette-cli reach IN --effector J --samples N OUT.ply [--chain N] [--pin J…] [--seed S]
/// [--hull HULL.obj [--voxel SIZE]]`: the reach envelope of joint J of IN (a SKEL.json or the rig
/// of an .ms3d): N random poses of the chain above J within the limits (ReachJob), the effector
/// positions written as a PLY point cloud, and with --hull the voxel hull's surface as a mesh.
/// Prints a JSON summary (chain, bounds, hull volume). Returns a CliExitCode.
int reachCommand(const QStringList &arguments);
