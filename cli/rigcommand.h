#pragma once

#include <QStringList>

/// `marionette-cli rig IN OUT --template loa1|loa2|loa3|paper14 [--scale-to-metres]
/// [--height METRES]`: places the mesh of IN in the H-Anim frame, fits the template's joints to
/// it (the editor's "Apply H-Anim template" with fitting) and writes OUT. Prints a JSON summary
/// (transform, scale, notes, joint count). Returns a CliExitCode.
int rigCommand(const QStringList &arguments);
