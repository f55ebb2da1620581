#include "dhcommand.h"

#include "clicommand.h"
#include "cliio.h"
#include "dhjson.h"

#include "kinematics/dhchainjob.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QJsonArray>
#include <QJsonObject>

using namespace marionette;

namespace {

class Text
{
    Q_DECLARE_TR_FUNCTIONS(DhCommand)
};

} // namespace

int dhCommand(const QStringList &arguments)
{
    const QString command = QStringLiteral("dh");
    QCommandLineParser parser;
    parser.setApplicationDescription(
        Text::tr("marionette-cli dh: Denavit-Hartenberg link matrices A_i and T = A_1…A_n."));
    const QCommandLineOption tableOption(QStringLiteral("table"), Text::tr("DH table (DH.json)."),
                                         Text::tr("file"));
    parser.addOption(tableOption);
    const QString synopsis = Text::tr("marionette-cli dh --table DH.json");
    if (const int code = cliio::parseArguments(parser, command, synopsis, arguments); code >= 0)
        return code;
    if (!parser.isSet(tableOption)) {
        cliio::printUsageError(command, Text::tr("--table is required"), parser);
        return CliBadUsage;
    }
    const QString path = parser.value(tableOption);
    std::vector<DhLink> links;
    std::vector<double> q;
    QString error;
    if (!dhjson::readFile(path, &links, &q, &error)) {
        cliio::printInputError(path, error);
        return CliBadInput;
    }
    std::vector<Eigen::Matrix4d> a(links.size());
    Eigen::Matrix4d t;
    DhChainJob job;
    job.links = links;
    job.q = q;
    job.linkMatrices = a;
    job.transform = &t;
    std::string jobError;
    if (!job.validate(&jobError)) { // JSON cannot hold NaN/Inf, but a huge number can overflow
        cliio::printInputError(path, QString::fromStdString(jobError));
        return CliBadInput;
    }
    job.run();
    QJsonArray matrices;
    for (const Eigen::Matrix4d &m : a)
        matrices.append(cliio::matrixRowByRow(m));
    cliio::printJson(
        {{QStringLiteral("A"), matrices}, {QStringLiteral("T"), cliio::matrixRowByRow(t)}});
    return CliSuccess;
}
