#include "ikcommand.h"

#include "clicommand.h"
#include "cliio.h"
#include "modelfiles.h"
#include "posejson.h"

#include "kinematics/ikdata.h"
#include "kinematics/ikjob.h"
#include "kinematics/kinematicchain.h"
#include "kinematics/localtoworldjob.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QJsonArray>
#include <QJsonObject>
#include <QTextStream>

using namespace marionette;

namespace {

class Text
{
    Q_DECLARE_TR_FUNCTIONS(IkCommand)
};

QJsonArray triple(const Eigen::Vector3d &v)
{
    return {v.x(), v.y(), v.z()};
}

} // namespace

int ikCommand(const QStringList &rawArguments)
{
    const QString command = QStringLiteral("ik");
    QCommandLineParser parser;
    parser.setApplicationDescription(
        Text::tr("marionette-cli ik: inverse kinematics. Moves a joint to a target point by "
                 "turning the joints above it within their limits (damped least squares, CCD as "
                 "a fallback) and prints the pose."));
    parser.addPositionalArgument(QStringLiteral("IN"),
                                 Text::tr("Skeleton (SKEL.json) or rigged model (.ms3d)."));
    const QCommandLineOption effectorOption(QStringLiteral("effector"),
                                            Text::tr("Joint that should reach the target."),
                                            Text::tr("joint"));
    const QCommandLineOption targetOption(
        QStringLiteral("target"), Text::tr("Target point X Y Z in model units (metres for JSON)."),
        Text::tr("x y z"));
    const QCommandLineOption chainOption(
        QStringLiteral("chain"),
        Text::tr("Number of joints above the effector that may move (default: up to the first "
                 "pinned joint or the root)."),
        Text::tr("n"));
    const QCommandLineOption pinOption(
        QStringLiteral("pin"),
        Text::tr("Joint that must stay where it is (repeat, or separate with commas)."),
        Text::tr("joint"));
    const QCommandLineOption poseOption(QStringLiteral("pose"),
                                        Text::tr("Start pose (POSE.json, degrees); default: rest."),
                                        Text::tr("file"));
    const QCommandLineOption iterationsOption(QStringLiteral("iterations"),
                                              Text::tr("Most solver iterations (default 500)."),
                                              Text::tr("n"));
    parser.addOptions(
        {effectorOption, targetOption, chainOption, pinOption, poseOption, iterationsOption});
    const QString synopsis = Text::tr("marionette-cli ik IN --effector J --target X Y Z "
                                      "[--chain N] [--pin J…] [--pose POSE.json]");
    const QStringList arguments = cliio::joinTripleOption(rawArguments, QStringLiteral("target"));
    if (const int code =
            cliio::parseArguments(parser, command, synopsis, arguments, {QStringLiteral("IN")});
        code >= 0)
        return code;
    if (!parser.isSet(effectorOption) || !parser.isSet(targetOption)) {
        cliio::printUsageError(command, Text::tr("--effector and --target are required"), parser);
        return CliBadUsage;
    }
    Eigen::Vector3d target;
    if (!cliio::parseTriple(parser.value(targetOption), &target)) {
        cliio::printUsageError(command, Text::tr("--target must be three finite numbers"), parser);
        return CliBadUsage;
    }
    int chainLength = 0, iterations = 500;
    bool ok = true;
    if (parser.isSet(chainOption))
        chainLength = parser.value(chainOption).toInt(&ok);
    if (!ok || chainLength < 0 || (parser.isSet(chainOption) && chainLength == 0)) {
        cliio::printUsageError(command, Text::tr("--chain must be a whole number of 1 or more"),
                               parser);
        return CliBadUsage;
    }
    if (parser.isSet(iterationsOption))
        iterations = parser.value(iterationsOption).toInt(&ok);
    if (!ok || iterations < 1) {
        cliio::printUsageError(
            command, Text::tr("--iterations must be a whole number of 1 or more"), parser);
        return CliBadUsage;
    }

    const QString in = parser.positionalArguments().at(0);
    double unitsPerMetre = 1.0;
    const std::optional<Skeleton> skeleton = modelfiles::loadSkeleton(in, &unitsPerMetre);
    if (!skeleton)
        return CliBadInput;
    auto jointIndex = [&](const QString &name) { return skeleton->indexOf(name.toStdString()); };
    const int effector = jointIndex(parser.value(effectorOption));
    if (effector < 0) {
        cliio::printInputError(in, Text::tr("no joint '%1'").arg(parser.value(effectorOption)));
        return CliBadInput;
    }
    std::vector<int> pinned;
    for (const QString &name : cliio::listValues(parser, pinOption.names().first())) {
        const int j = jointIndex(name);
        if (j < 0) {
            cliio::printInputError(in, Text::tr("no joint '%1'").arg(name));
            return CliBadInput;
        }
        if (j == effector) {
            cliio::printUsageError(
                command, Text::tr("the effector '%1' cannot be pinned").arg(name), parser);
            return CliBadUsage;
        }
        pinned.push_back(j);
    }
    Pose pose = Pose::rest(*skeleton);
    if (parser.isSet(poseOption)) {
        QString error;
        if (!posejson::readFile(parser.value(poseOption), *skeleton, &pose, &error)) {
            cliio::printInputError(parser.value(poseOption), error);
            return CliBadInput;
        }
    }

    IkData data(*skeleton);
    IkJob job;
    job.skeleton = &*skeleton;
    job.endEffector = effector;
    job.chainLength = chainLength;
    job.pinned = pinned;
    job.target = target;
    job.maxIterations = iterations;
    job.tolerance = 1e-4 * unitsPerMetre; // 0.1 mm
    job.data = &data;
    job.angles = pose.angles;
    std::string jobError;
    if (!job.validate(&jobError)) {
        // The only failure left is a chain every pin blocks: the options contradict each other.
        cliio::printUsageError(command,
                               Text::tr("no joint can move '%1' without moving a pinned joint")
                                   .arg(parser.value(effectorOption)),
                               parser);
        return CliBadUsage;
    }
    job.run();

    std::vector<Eigen::Matrix4d> world(skeleton->jointCount());
    LocalToWorldJob fk;
    fk.skeleton = &*skeleton;
    fk.angles = pose.angles;
    fk.world = world;
    fk.run();
    const Eigen::Vector3d reached = world[effector].topRightCorner<3, 1>();
    QJsonArray chain;
    for (int c = 0; c + 1 < data.chainLength; ++c) // the joints above the effector
        chain.append(QString::fromStdString(skeleton->names()[data.chain[c]]));
    const bool converged = job.result.converged;
    if (!converged)
        QTextStream(stderr) << Text::tr("marionette-cli: note: %1: the target was not reached "
                                        "(out of reach, or blocked by the limits or pins); the "
                                        "closest pose found is %2 away")
                                   .arg(in)
                                   .arg(job.result.error)
                            << '\n';
    cliio::printJson({
        {QStringLiteral("angles_deg"), posejson::anglesJson(pose, *skeleton)},
        {QStringLiteral("effector"), parser.value(effectorOption)},
        {QStringLiteral("target"), triple(target)},
        {QStringLiteral("reached"), triple(reached)},
        {QStringLiteral("distance"), job.result.error},
        {QStringLiteral("converged"), converged},
        {QStringLiteral("chain"), chain},
        {QStringLiteral("iterations"), job.result.iterations},
    });
    return CliSuccess;
}
