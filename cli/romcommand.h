#pragma once

#include <QStringList>

/// `marionette-cli rom IN --joint J --axis x|y|z|swing-u|swing-v|twist --steps N OUTDIR`: a
/// range-of-motion sweep of one joint of the rigged model IN (rangeOfMotionSweep(): N samples from
/// the motion's minimum to its maximum and back, 2N − 1 frames), each written as a posed mesh
/// OUTDIR/J_AXIS_000.obj, … (the other joints at rest, or at --pose). Prints the files and the
/// angles as JSON. Returns a CliExitCode.
int romCommand(const QStringList &arguments);
