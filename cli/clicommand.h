#pragma once

#include <QStringList>

/// Exit codes shared by every subcommand.
enum CliExitCode : int {
    CliSuccess = 0,  ///< done; output on stdout
    CliBadInput = 1, ///< an input file is missing or wrong; one line on stderr names it
    CliBadUsage = 2, ///< wrong command line; usage on stderr
};

/// One marionette-cli subcommand: `run` gets the arguments after the subcommand name and
/// returns a CliExitCode. `summary` is translated when shown.
struct CliCommand
{
    const char *name;
    const char *summary; ///< untranslated; shown through QCoreApplication::translate("Cli", …)
    int (*run)(const QStringList &arguments);
};
