#pragma once

#include <QStringList>

/// `marionette-cli dh --table DH.json`: prints {"A": [[16 numbers] per link], "T": [16]}, each
/// matrix row by row (the seed paper's A_i and T = A_1…A_n). Returns a CliExitCode.
int dhCommand(const QStringList &arguments);
