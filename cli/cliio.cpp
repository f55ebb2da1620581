#include "cliio.h"

#include "clicommand.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QRegularExpression>
#include <QTextStream>

#include <cmath>

#include <cstdio>

namespace cliio {

void printInputError(const QString &file, const QString &problem)
{
    // Newlines in a problem (from a message we quote) would break the one-line promise.
    QString line = problem;
    line.replace(QLatin1Char('\n'), QLatin1Char(' '));
    QTextStream(stderr)
        << QCoreApplication::translate("Cli", "marionette-cli: %1: %2").arg(file, line) << '\n';
}

void printUsageError(const QString &command, const QString &problem,
                     const QCommandLineParser &parser)
{
    QTextStream err(stderr);
    err << QCoreApplication::translate("Cli", "marionette-cli: %1: %2").arg(command, problem)
        << '\n';
    err << helpText(parser);
}

namespace {
// parseArguments() stores the synopsis here; one parser per process run.
QString g_synopsis;
} // namespace

QString helpText(const QCommandLineParser &parser)
{
    // Qt's first line is "Usage: <full path of the binary> [options]"; ours names the
    // subcommand and its required options instead.
    QString text = parser.helpText();
    const qsizetype firstLineEnd = text.indexOf(QLatin1Char('\n'));
    text.remove(0, firstLineEnd < 0 ? text.size() : firstLineEnd);
    return QCoreApplication::translate("Cli", "Usage: %1").arg(g_synopsis) + text;
}

void printJson(std::initializer_list<std::pair<QString, QJsonValue>> fields)
{
    // Each key and value is serialised by Qt (escaping, number format) inside a one-element
    // array whose brackets are then dropped.
    auto serialise = [](const QJsonValue &v) {
        const QByteArray a = QJsonDocument(QJsonArray{v}).toJson(QJsonDocument::Compact);
        return a.mid(1, a.size() - 2);
    };
    QByteArray bytes = "{";
    for (const auto &[key, value] : fields) {
        if (bytes.size() > 1)
            bytes += ',';
        bytes += serialise(key) + ':' + serialise(value);
    }
    bytes += "}\n";
    std::fwrite(bytes.constData(), 1, static_cast<std::size_t>(bytes.size()), stdout);
    std::fflush(stdout);
}

QJsonArray matrixRowByRow(const Eigen::Matrix4d &m)
{
    QJsonArray a;
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c)
            a.append(m(r, c));
    return a;
}

int parseArguments(QCommandLineParser &parser, const QString &command, const QString &synopsis,
                   const QStringList &arguments, const QStringList &positionalNames)
{
    g_synopsis = synopsis;
    const QCommandLineOption help(QStringList{QStringLiteral("h"), QStringLiteral("help")},
                                  QCoreApplication::translate("Cli", "Show this help."));
    parser.addOption(help);
    QStringList all = arguments;
    all.prepend(QStringLiteral("marionette-cli ") + command);
    if (!parser.parse(all)) {
        printUsageError(command, parser.errorText(), parser);
        return CliBadUsage;
    }
    if (parser.isSet(help)) {
        QTextStream(stdout) << helpText(parser);
        return CliSuccess;
    }
    const QStringList positional = parser.positionalArguments();
    if (positional.size() > positionalNames.size()) {
        printUsageError(command,
                        QCoreApplication::translate("Cli", "unexpected argument '%1'")
                            .arg(positional.at(positionalNames.size())),
                        parser);
        return CliBadUsage;
    }
    if (positional.size() < positionalNames.size()) {
        printUsageError(command,
                        QCoreApplication::translate("Cli", "%1 is required")
                            .arg(positionalNames.at(positional.size())),
                        parser);
        return CliBadUsage;
    }
    return -1;
}

QStringList joinTripleOption(const QStringList &arguments, const QString &name)
{
    const QString flag = QStringLiteral("--") + name;
    QStringList out;
    for (qsizetype i = 0; i < arguments.size(); ++i) {
        // Three words that are not options and hold no comma ("--target 1,2,3" is one value).
        auto word = [&](qsizetype k) {
            return k < arguments.size() && !arguments[k].startsWith(QLatin1String("--")) &&
                   !arguments[k].contains(QLatin1Char(','));
        };
        if (arguments[i] == flag && word(i + 1) && word(i + 2) && word(i + 3)) {
            out << flag + QLatin1Char('=') + arguments[i + 1] + QLatin1Char(',') +
                       arguments[i + 2] + QLatin1Char(',') + arguments[i + 3];
            i += 3;
        } else {
            out << arguments[i];
        }
    }
    return out;
}

bool parseTriple(const QString &value, Eigen::Vector3d *out)
{
    const QStringList parts =
        value.split(QRegularExpression(QStringLiteral("[,\\s]+")), Qt::SkipEmptyParts);
    if (parts.size() != 3)
        return false;
    for (int k = 0; k < 3; ++k) {
        bool ok = false;
        (*out)[k] = parts[k].toDouble(&ok);
        if (!ok || !std::isfinite((*out)[k]))
            return false;
    }
    return true;
}

QStringList listValues(const QCommandLineParser &parser, const QString &option)
{
    QStringList out;
    for (const QString &v : parser.values(option))
        out << v.split(QLatin1Char(','), Qt::SkipEmptyParts);
    return out;
}

} // namespace cliio
