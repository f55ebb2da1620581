#include "dhcommand.h"

#include "clicommand.h"
#include "cliio.h"
#include "dhjson.h"
#include "modelfiles.h"
#include "posejson.h"

#include "kinematics/dhchainjob.h"
#include "kinematics/dhtable.h"
#include "kinematics/localtoworldjob.h"
#include "kinematics/rotation.h"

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

/// A_i (as JSON, row by row) and T of `links` at `q`. False, after printing why, when the values
/// do not fit (JSON cannot hold NaN/Inf, but a huge number can overflow).
bool evaluate(const QString &file, const std::vector<DhLink> &links, const std::vector<double> &q,
              QJsonArray *matrices, Eigen::Matrix4d *t)
{
    std::vector<Eigen::Matrix4d> a(links.size());
    DhChainJob job;
    job.links = links;
    job.q = q;
    job.linkMatrices = a;
    job.transform = t;
    std::string jobError;
    if (!job.validate(&jobError)) {
        cliio::printInputError(file, QString::fromStdString(jobError));
        return false;
    }
    job.run();
    for (const Eigen::Matrix4d &m : a)
        matrices->append(cliio::matrixRowByRow(m));
    return true;
}

/// `dh --from MODEL --chain ROOT END [--pose POSE.json]`.
int chainFromModel(const QString &modelPath, const QStringList &chainNames, const QString &posePath)
{
    const std::optional<Skeleton> skeleton = modelfiles::loadSkeleton(modelPath);
    if (!skeleton)
        return CliBadInput;
    const int root = skeleton->indexOf(chainNames[0].toStdString());
    const int end = skeleton->indexOf(chainNames[1].toStdString());
    for (int i : {0, 1}) {
        if ((i == 0 ? root : end) < 0) {
            cliio::printInputError(modelPath, Text::tr("no joint '%1'").arg(chainNames[i]));
            return CliBadInput;
        }
    }
    const std::optional<DhTable> table = DhTable::fromSkeletonChain(*skeleton, end, root);
    if (!table) {
        cliio::printInputError(modelPath,
                               Text::tr("'%1' is not below '%2': there is no chain from %2 to %1")
                                   .arg(chainNames[1], chainNames[0]));
        return CliBadInput;
    }
    Pose pose = Pose::rest(*skeleton);
    QString poseError;
    if (!posePath.isEmpty() && !posejson::readFile(posePath, *skeleton, &pose, &poseError)) {
        cliio::printInputError(posePath, poseError);
        return CliBadInput;
    }
    const std::vector<double> q = table->jointValues(pose.angles);
    static const char *const kAxes[] = {"x", "y", "z"};
    QJsonArray links;
    for (std::size_t i = 0; i < table->links.size(); ++i) {
        const DhLink &l = table->links[i];
        const DhLinkSource &s = table->sources[i];
        links.append(QJsonObject{
            {QStringLiteral("theta_deg"), radiansToDegrees(l.theta)},
            {QStringLiteral("d"), l.d},
            {QStringLiteral("a"), l.a},
            {QStringLiteral("alpha_deg"), radiansToDegrees(l.alpha)},
            {QStringLiteral("type"), QString::fromLatin1(dhJointTypeName(l.type).data())},
            {QStringLiteral("q_deg"), radiansToDegrees(q[i])},
            {QStringLiteral("joint"),
             s.isFixed() ? QJsonValue() : QString::fromStdString(skeleton->names()[s.joint])},
            {QStringLiteral("axis"), s.isFixed() ? QJsonValue() : QLatin1String(kAxes[s.axis])}});
    }
    QJsonArray chain;
    for (int j : table->chain)
        chain.append(QString::fromStdString(skeleton->names()[j]));
    // FK of END in the frame of ROOT's parent, by the tree: what T must equal.
    std::vector<Eigen::Matrix4d> world(skeleton->jointCount());
    LocalToWorldJob fk;
    fk.skeleton = &*skeleton;
    fk.angles = pose.angles;
    fk.world = world;
    fk.run();
    const int parent = skeleton->parent(root);
    const Eigen::Matrix4d frame = parent < 0 ? Eigen::Matrix4d::Identity() : world[parent];
    const Eigen::Matrix4d relative = frame.inverse() * world[end];
    QJsonArray matrices;
    Eigen::Matrix4d t;
    if (!evaluate(modelPath, table->links, q, &matrices, &t))
        return CliBadInput;
    cliio::printJson({{QStringLiteral("chain"), chain},
                      {QStringLiteral("links"), links},
                      {QStringLiteral("A"), matrices},
                      {QStringLiteral("T"), cliio::matrixRowByRow(t)},
                      {QStringLiteral("fk"), cliio::matrixRowByRow(relative)}});
    return CliSuccess;
}

} // namespace

int dhCommand(const QStringList &rawArguments)
{
    const QString command = QStringLiteral("dh");
    QCommandLineParser parser;
    parser.setApplicationDescription(
        Text::tr("marionette-cli dh: Denavit-Hartenberg link matrices A_i and T = A_1…A_n, from "
                 "a DH table or derived from a chain of a skeleton."));
    const QCommandLineOption tableOption(QStringLiteral("table"), Text::tr("DH table (DH.json)."),
                                         Text::tr("file"));
    const QCommandLineOption fromOption(QStringLiteral("from"),
                                        Text::tr("Skeleton (SKEL.json) or rigged model (.ms3d)."),
                                        Text::tr("file"));
    const QCommandLineOption chainOption(
        QStringLiteral("chain"),
        Text::tr("The chain ROOT END (two joint names; END below ROOT), with --from."),
        Text::tr("root end"));
    const QCommandLineOption poseOption(
        QStringLiteral("pose"), Text::tr("Joint angles in degrees (POSE.json), with --from."),
        Text::tr("file"));
    parser.addOptions({tableOption, fromOption, chainOption, poseOption});
    const QString synopsis = Text::tr("marionette-cli dh --table DH.json | --from MODEL.ms3d "
                                      "--chain ROOT END [--pose POSE.json]");
    // "--chain ROOT END": two words for one option.
    QStringList arguments;
    for (qsizetype i = 0; i < rawArguments.size(); ++i) {
        if (rawArguments[i] == QLatin1String("--chain") && i + 2 < rawArguments.size()) {
            arguments << QStringLiteral("--chain=") + rawArguments[i + 1] + QLatin1Char(',') +
                             rawArguments[i + 2];
            i += 2;
        } else {
            arguments << rawArguments[i];
        }
    }
    if (const int code = cliio::parseArguments(parser, command, synopsis, arguments); code >= 0)
        return code;
    if (parser.isSet(tableOption) == parser.isSet(fromOption)) {
        cliio::printUsageError(command, Text::tr("give either --table or --from"), parser);
        return CliBadUsage;
    }
    if (parser.isSet(fromOption)) {
        const QStringList chain = parser.value(chainOption).split(QLatin1Char(','));
        if (!parser.isSet(chainOption) || chain.size() != 2 || chain[0].isEmpty() ||
            chain[1].isEmpty()) {
            cliio::printUsageError(command, Text::tr("--from needs --chain ROOT END"), parser);
            return CliBadUsage;
        }
        return chainFromModel(parser.value(fromOption), chain, parser.value(poseOption));
    }
    if (parser.isSet(chainOption) || parser.isSet(poseOption)) {
        cliio::printUsageError(command, Text::tr("--chain and --pose go with --from"), parser);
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
    QJsonArray matrices;
    Eigen::Matrix4d t;
    if (!evaluate(path, links, q, &matrices, &t))
        return CliBadInput;
    cliio::printJson(
        {{QStringLiteral("A"), matrices}, {QStringLiteral("T"), cliio::matrixRowByRow(t)}});
    return CliSuccess;
}
