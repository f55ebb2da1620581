#pragma once

#include <QStringList>

/// `marionette-cli info FILE [--json]`: what a model file holds, as Marionette reads it: counts
/// (vertices, triangles, groups, materials, joints, rotation and position keys), the number of
/// vertices with 0..4 skin influences, and for MS3D files the header version, comment counts,
/// vertex-extra sub-version and the Marionette block (null for other formats). Returns a
/// CliExitCode.
int infoCommand(const QStringList &arguments);
