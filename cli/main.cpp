// marionette-cli: JSON in, JSON out. `marionette-cli <command> [options]`; each command lives
// in its own file and is listed in kCommands below.

#include "clicommand.h"
#include "convertcommand.h"
#include "dhcommand.h"
#include "fkcommand.h"
#include "ikcommand.h"
#include "infocommand.h"
#include "posecommand.h"
#include "reachcommand.h"
#include "rigcommand.h"
#include "romcommand.h"
#include "weightscommand.h"

#include <QCoreApplication>
#include <QLocale>
#include <QTextStream>
#include <QTranslator>

#include <iterator>

namespace {

const CliCommand kCommands[] = {
    {"fk", QT_TRANSLATE_NOOP("Cli", "forward kinematics: world matrices of a posed skeleton"),
     &fkCommand},
    {"dh", QT_TRANSLATE_NOOP("Cli", "Denavit-Hartenberg chain: A_i and T from a table or a rig"),
     &dhCommand},
    {"info", QT_TRANSLATE_NOOP("Cli", "what a model file holds: counts, influences, MS3D details"),
     &infoCommand},
    {"convert", QT_TRANSLATE_NOOP("Cli", "convert between model formats, by extension"),
     &convertCommand},
    {"rig", QT_TRANSLATE_NOOP("Cli", "place a mesh at the H-Anim origin and fit a template rig"),
     &rigCommand},
    {"pose", QT_TRANSLATE_NOOP("Cli", "write the skinned mesh of a rigged model in a pose"),
     &poseCommand},
    {"ik", QT_TRANSLATE_NOOP("Cli", "inverse kinematics: a pose that puts a joint on a target"),
     &ikCommand},
    {"rom", QT_TRANSLATE_NOOP("Cli", "range-of-motion sweep of one joint as posed meshes"),
     &romCommand},
    {"reach", QT_TRANSLATE_NOOP("Cli", "reach envelope of a joint: point cloud and voxel hull"),
     &reachCommand},
    {"weights", QT_TRANSLATE_NOOP("Cli", "automatic skin weights for a rig (bone heat, envelope)"),
     &weightsCommand},
};

QString usage()
{
    QString text = QCoreApplication::translate(
        "Cli", "Usage: marionette-cli <command> [options]   (marionette-cli <command> --help)\n"
               "\nCommands:\n");
    for (const CliCommand &c : kCommands)
        text += QStringLiteral("  %1  %2\n")
                    .arg(QString::fromLatin1(c.name).leftJustified(8),
                         QCoreApplication::translate("Cli", c.summary));
    return text;
}

} // namespace

int main(int argc, char *argv[])
{
    QCoreApplication app(argc, argv);
    QCoreApplication::setApplicationName(QStringLiteral("marionette-cli"));
    QCoreApplication::setApplicationVersion(QStringLiteral(MARIONETTE_VERSION));
    // Messages in the user's language (LANGUAGE / LC_MESSAGES / LANG) when Marionette has it;
    // the .qm files are embedded in marionette_model. JSON output is never translated.
    QTranslator translator;
    if (translator.load(QLocale(), QStringLiteral("marionette"), QStringLiteral("_"),
                        QStringLiteral(":/i18n")))
        QCoreApplication::installTranslator(&translator);

    QStringList arguments = QCoreApplication::arguments();
    arguments.removeFirst();
    if (arguments.isEmpty()) {
        QTextStream(stderr) << usage();
        return CliBadUsage;
    }
    const QString name = arguments.takeFirst();
    if (name == QLatin1String("--help") || name == QLatin1String("-h")) {
        QTextStream(stdout) << usage();
        return CliSuccess;
    }
    if (name == QLatin1String("--version")) {
        QTextStream(stdout) << "marionette-cli " << QCoreApplication::applicationVersion() << '\n';
        return CliSuccess;
    }
    for (const CliCommand &c : kCommands) {
        if (name == QLatin1String(c.name))
            return c.run(arguments);
    }
    QTextStream(stderr)
        << QCoreApplication::translate("Cli", "marionette-cli: unknown command '%1'").arg(name)
        << '\n'
        << usage();
    return CliBadUsage;
}
