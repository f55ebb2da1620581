#include "fkcommand.h"

#include "clicommand.h"
#include "cliio.h"
#include "modelfiles.h"
#include "posejson.h"
#include "skeletonjson.h"

#include "kinematics/localtoworldjob.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QJsonArray>
#include <QJsonObject>

using namespace marionette;

namespace {

class Text
{
    Q_DECLARE_TR_FUNCTIONS(FkCommand)
};

} // namespace

int fkCommand(const QStringList &arguments)
{
    const QString command = QStringLiteral("fk");
    QCommandLineParser parser;
    parser.setApplicationDescription(
        Text::tr("marionette-cli fk: world matrices of every joint of a skeleton in a pose."));
    const QCommandLineOption skeletonOption(
        QStringLiteral("skeleton"),
        Text::tr("Skeleton to pose (SKEL.json, or the rig of an .ms3d)."), Text::tr("file"));
    const QCommandLineOption poseOption(
        QStringLiteral("pose"), Text::tr("Joint angles in degrees (POSE.json); default: rest."),
        Text::tr("file"));
    const QCommandLineOption clampOption(QStringLiteral("clamp"),
                                         Text::tr("Clamp the angles to the joints' limits first."));
    parser.addOptions({skeletonOption, poseOption, clampOption});
    const QString synopsis =
        Text::tr("marionette-cli fk --skeleton SKEL.json|MODEL.ms3d [--pose POSE.json] "
                 "[--clamp]");
    if (const int code = cliio::parseArguments(parser, command, synopsis, arguments); code >= 0)
        return code;
    if (!parser.isSet(skeletonOption)) {
        cliio::printUsageError(command, Text::tr("--skeleton is required"), parser);
        return CliBadUsage;
    }

    const QString skeletonPath = parser.value(skeletonOption);
    QString error;
    // A model file (.ms3d) gives its rig, with the Marionette block's joint types and limits.
    const std::optional<Skeleton> skeleton = modelfiles::isModelFile(skeletonPath)
                                                 ? modelfiles::readSkeleton(skeletonPath, &error)
                                                 : skeletonjson::readFile(skeletonPath, &error);
    if (!skeleton) {
        cliio::printInputError(skeletonPath, error);
        return CliBadInput;
    }
    Pose pose = Pose::rest(*skeleton);
    if (parser.isSet(poseOption)) {
        const QString posePath = parser.value(poseOption);
        if (!posejson::readFile(posePath, *skeleton, &pose, &error)) {
            cliio::printInputError(posePath, error);
            return CliBadInput;
        }
    }
    std::vector<int> clamped;
    if (parser.isSet(clampOption))
        clampToLimits(*skeleton, pose, &clamped);

    // Double precision throughout (the editor's real-time path may use float).
    std::vector<Eigen::Matrix4d> world(skeleton->jointCount());
    LocalToWorldJob job;
    job.skeleton = &*skeleton;
    job.angles = pose.angles;
    job.world = world;
    job.run();

    // Report in the order of the file, not the skeleton's parents-first order.
    std::vector<int> skeletonIndexOfSource(skeleton->jointCount());
    for (int i = 0; i < skeleton->jointCount(); ++i)
        skeletonIndexOfSource[skeleton->sourceIndices()[i]] = i;
    QJsonArray joints;
    for (int source = 0; source < skeleton->jointCount(); ++source) {
        const int i = skeletonIndexOfSource[source];
        joints.append(
            QJsonObject{{QStringLiteral("name"), QString::fromStdString(skeleton->names()[i])},
                        {QStringLiteral("world"), cliio::matrixRowByRow(world[i])}});
    }
    std::vector<bool> wasClamped(skeleton->jointCount(), false);
    for (int i : clamped)
        wasClamped[i] = true;
    QJsonArray clampedNames;
    for (int source = 0; source < skeleton->jointCount(); ++source) {
        const int i = skeletonIndexOfSource[source];
        if (wasClamped[i])
            clampedNames.append(QString::fromStdString(skeleton->names()[i]));
    }
    cliio::printJson(
        {{QStringLiteral("joints"), joints}, {QStringLiteral("clamped"), clampedNames}});
    return CliSuccess;
}
