#pragma once

#include <QStringList>

/// `marionette-cli convert IN OUT [--compatible]`: any readable format to any writable one, by
/// extension. Warnings go to stderr ("marionette-cli: warning: FILE: …"), including what OUT's
/// format cannot hold (a rig, weights, keys written to a mesh format). Returns a CliExitCode.
int convertCommand(const QStringList &arguments);
