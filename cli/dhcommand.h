#pragma once

#include <QStringList>

/// `marionette-cli dh --table DH.json`: prints {"A": [[16 numbers] per link], "T": [16]}, each
/// matrix row by row (the seed paper's A_i and T = A_1…A_n).
/// `marionette-cli dh --from MODEL --chain ROOT END [--pose POSE.json]`: the DH table of the
/// skeleton chain from ROOT down to END (DhTable::fromSkeletonChain()): prints {"chain": [joint
/// names], "links": [{"theta_deg", "d", "a", "alpha_deg", "type", "q_deg", "joint", "axis"}],
/// "A": …, "T": …, "fk": END's world matrix in the frame of ROOT's parent}; T equals fk. END not
/// below ROOT is bad input. Returns a CliExitCode.
int dhCommand(const QStringList &arguments);
