#pragma once

#include <Eigen/Core>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QString>

#include <initializer_list>
#include <utility>

class QCommandLineParser;

/// Output and input helpers shared by the subcommands.
namespace cliio {

/// "marionette-cli: FILE: PROBLEM" (one line) on stderr.
void printInputError(const QString &file, const QString &problem);
/// "marionette-cli: COMMAND: PROBLEM" plus the subcommand's help on stderr.
void printUsageError(const QString &command, const QString &problem,
                     const QCommandLineParser &parser);
/// The subcommand's help: its synopsis line (set by parseArguments()) and Qt's option list.
QString helpText(const QCommandLineParser &parser);
/// A JSON object with its keys in the given order (QJsonObject would sort them), compactly on
/// stdout with a final newline.
void printJson(std::initializer_list<std::pair<QString, QJsonValue>> fields);

/// The 16 entries of `m` row by row (translation at indices 3, 7, 11 in column-vector form).
QJsonArray matrixRowByRow(const Eigen::Matrix4d &m);

/// Parses `arguments` (after the subcommand) into `parser`, which has the subcommand's options;
/// `synopsis` is the usage line ("marionette-cli fk --skeleton SKEL.json ..."). Returns -1 to go
/// on, or an exit code: CliSuccess after printing --help, CliBadUsage after reporting an unknown
/// option or unexpected positional argument. `positionalNames` ("IN", "OUT") are the positional
/// arguments the subcommand requires (all of them; a missing one is bad usage too).
int parseArguments(QCommandLineParser &parser, const QString &command, const QString &synopsis,
                   const QStringList &arguments, const QStringList &positionalNames = {});

/// Rewrites "--NAME X Y Z" (three separate words that are not options and hold no comma;
/// negative numbers included) as "--NAME=X,Y,Z" so QCommandLineParser sees one value; other
/// arguments ("--NAME X,Y,Z" among them) pass unchanged.
QStringList joinTripleOption(const QStringList &arguments, const QString &name);
/// Three finite numbers from "X,Y,Z" (or "X Y Z"); false otherwise (NaN, inf, words).
bool parseTriple(const QString &value, Eigen::Vector3d *out);
/// Every value of a repeatable option, commas splitting values too ("--pin a,b --pin c").
QStringList listValues(const QCommandLineParser &parser, const QString &option);

} // namespace cliio
