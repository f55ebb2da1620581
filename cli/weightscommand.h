#pragma once

#include <QStringList>

/// `marionette-cli weights IN OUT --auto heat|envelope [--joints A,B,…] [--selected]`: computes
/// automatic skin weights of IN's mesh for IN's rig (bone heat or envelope, the editor's
/// Automatic Weights), writes OUT (an .ms3d keeps the weights) and prints a JSON report: method,
/// seconds, islands that fell back to their nearest bone, vertices per influence count.
/// --joints weighs only those joints (the others keep their share), --selected only the vertices
/// MS3D marks selected. Returns a CliExitCode.
int weightsCommand(const QStringList &arguments);
