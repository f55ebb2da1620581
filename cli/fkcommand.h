#pragma once

#include <QStringList>

/// `marionette-cli fk --skeleton SKEL.json [--pose POSE.json] [--clamp]`: prints
/// {"joints": [{"name": …, "world": [16 numbers, row by row]}, …], "clamped": [names]} with the
/// joints in the order of SKEL.json. SKEL.json may also be an .ms3d: its rig, in rig order.
/// Returns a CliExitCode.
int fkCommand(const QStringList &arguments);
