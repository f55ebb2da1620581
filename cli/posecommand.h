#pragma once

#include <QStringList>

/// `marionette-cli pose IN OUT --pose POSE.json [--clamp]`: poses the rig of IN (an .ms3d) with
/// POSE.json (fk's format: degrees, joint names; each joint's L = T(offset)·R(rest)·R(pose)) and
/// writes the skinned mesh to OUT (a mesh format: obj, ply, off, stl, om). `--random [--seed N]`
/// draws a pose within the limits instead (RandomPose), `--save-pose FILE` writes the pose used.
/// Prints a JSON summary with the clamped joints. Returns a CliExitCode.
int poseCommand(const QStringList &arguments);
