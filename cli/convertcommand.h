#pragma once

#include <QStringList>

/// `marionette-cli convert IN OUT [--compatible]`: any readable format to any writable one, by
/// extension. Warnings go to stderr ("marionette-cli: warning: FILE: …"), including what OUT's
/// format cannot hold (a rig, weights, keys written to a mesh format). Writing MS3D rounds weights
/// to whole percents (with a warning). OUT may be .glb/.gltf (the whole project), .x3d (H-Anim
/// humanoid) or .bvh (motion) too. Returns a CliExitCode.
int convertCommand(const QStringList &arguments);
