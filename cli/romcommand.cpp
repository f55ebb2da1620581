#include "romcommand.h"

#include "clicommand.h"
#include "cliio.h"
#include "modelfiles.h"
#include "posejson.h"

#include "model/documentcontent.h"

#include "kinematics/rangeofmotion.h"
#include "kinematics/rotation.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QDir>
#include <QJsonArray>
#include <QJsonObject>

using namespace marionette;

namespace {

class Text
{
    Q_DECLARE_TR_FUNCTIONS(RomCommand)
};

} // namespace

int romCommand(const QStringList &arguments)
{
    const QString command = QStringLiteral("rom");
    QCommandLineParser parser;
    parser.setApplicationDescription(
        Text::tr("marionette-cli rom: a range-of-motion sweep of one joint (minimum to maximum "
                 "and back) written as posed meshes."));
    parser.addPositionalArgument(QStringLiteral("IN"), Text::tr("Rigged model (.ms3d)."));
    parser.addPositionalArgument(QStringLiteral("OUTDIR"),
                                 Text::tr("Folder for the posed meshes (created if missing)."));
    const QCommandLineOption jointOption(QStringLiteral("joint"), Text::tr("Joint to sweep."),
                                         Text::tr("joint"));
    const QCommandLineOption axisOption(
        QStringLiteral("axis"),
        Text::tr("Motion: x, y or z (Euler box; a hinge's angle is x), or swing-u, swing-v or "
                 "twist (swing-twist limits)."),
        Text::tr("axis"));
    const QCommandLineOption stepsOption(QStringLiteral("steps"),
                                         Text::tr("Samples from minimum to maximum (2 or more)."),
                                         Text::tr("n"));
    const QCommandLineOption poseOption(
        QStringLiteral("pose"), Text::tr("Pose of the other joints (POSE.json); default: rest."),
        Text::tr("file"));
    const QCommandLineOption formatOption(QStringLiteral("format"),
                                          Text::tr("Mesh format of the files (default obj)."),
                                          Text::tr("ext"));
    parser.addOptions({jointOption, axisOption, stepsOption, poseOption, formatOption});
    const QString synopsis = Text::tr("marionette-cli rom IN --joint J --axis x|y|z --steps N "
                                      "OUTDIR");
    if (const int code = cliio::parseArguments(parser, command, synopsis, arguments,
                                               {QStringLiteral("IN"), QStringLiteral("OUTDIR")});
        code >= 0)
        return code;
    if (!parser.isSet(jointOption) || !parser.isSet(axisOption) || !parser.isSet(stepsOption)) {
        cliio::printUsageError(command, Text::tr("--joint, --axis and --steps are required"),
                               parser);
        return CliBadUsage;
    }
    const std::optional<RomAxis> axis = romAxisFromName(parser.value(axisOption).toStdString());
    if (!axis) {
        cliio::printUsageError(command, Text::tr("unknown axis '%1'").arg(parser.value(axisOption)),
                               parser);
        return CliBadUsage;
    }
    bool ok = false;
    const int steps = parser.value(stepsOption).toInt(&ok);
    if (!ok || steps < 2 || steps > 10000) {
        cliio::printUsageError(command, Text::tr("--steps must be a whole number from 2 to 10000"),
                               parser);
        return CliBadUsage;
    }
    const QString extension =
        parser.isSet(formatOption) ? parser.value(formatOption) : QStringLiteral("obj");
    const QString in = parser.positionalArguments().at(0);
    const QDir outDir(parser.positionalArguments().at(1));
    const QString jointName = parser.value(jointOption);
    const QString probe = outDir.filePath(QStringLiteral("probe.") + extension);
    if (!modelfiles::checkWritable(probe))
        return CliBadInput;
    if (modelfiles::isProjectFile(probe)) {
        cliio::printUsageError(command, Text::tr("--format must be a mesh format"), parser);
        return CliBadUsage;
    }

    DocumentContent content;
    if (!modelfiles::read(in, &content))
        return CliBadInput;
    QString error;
    const std::optional<Skeleton> skeleton =
        content.rig.isEmpty() ? std::nullopt : content.rig.buildSkeleton(&error);
    if (!skeleton) {
        cliio::printInputError(
            in, error.isEmpty() ? Text::tr("the file has no rig (no joints) to pose") : error);
        return CliBadInput;
    }
    const int joint = skeleton->indexOf(jointName.toStdString());
    if (joint < 0) {
        cliio::printInputError(in, Text::tr("no joint '%1'").arg(jointName));
        return CliBadInput;
    }
    Pose pose = Pose::rest(*skeleton);
    if (parser.isSet(poseOption) &&
        !posejson::readFile(parser.value(poseOption), *skeleton, &pose, &error)) {
        cliio::printInputError(parser.value(poseOption), error);
        return CliBadInput;
    }
    std::vector<Eigen::Vector3d> sweep;
    const DofLimits &limits = skeleton->limits()[joint];
    const JointType type = skeleton->types()[joint];
    switch (rangeOfMotionSweep(limits, type, *axis, steps, pose.angles[joint], &sweep)) {
    case RomIssue::None:
        break;
    case RomIssue::TooFewSteps:
        cliio::printUsageError(command, Text::tr("--steps must be 2 or more"), parser);
        return CliBadUsage;
    case RomIssue::NoSuchMotion:
        cliio::printInputError(in,
                               Text::tr("joint '%1' (%2, %3 limits) has no %4 motion")
                                   .arg(jointName, QString::fromLatin1(jointTypeName(type).data()),
                                        QString::fromLatin1(limitModeName(limits.mode).data()),
                                        parser.value(axisOption)));
        return CliBadInput;
    case RomIssue::Locked:
        cliio::printInputError(in, Text::tr("joint '%1': the %2 motion is locked")
                                       .arg(jointName, parser.value(axisOption)));
        return CliBadInput;
    }
    if (!outDir.exists() && !QDir().mkpath(outDir.path())) {
        cliio::printInputError(outDir.path(), Text::tr("cannot create the folder"));
        return CliBadInput;
    }

    const std::span<const int> rigIndexOf = skeleton->sourceIndices();
    QJsonArray frames;
    WriteOptions options;
    options.posed = true;
    for (std::size_t f = 0; f < sweep.size(); ++f) {
        pose.angles[joint] = sweep[f];
        std::vector<RigJoint> joints = content.rig.joints();
        for (int s = 0; s < skeleton->jointCount(); ++s)
            joints[rigIndexOf[s]].pose = pose.angles[s];
        if (!content.rig.setJoints(std::move(joints), &error)) {
            cliio::printInputError(in, error);
            return CliBadInput;
        }
        const QString file = outDir.filePath(QStringLiteral("%1_%2_%3.%4")
                                                 .arg(jointName, parser.value(axisOption))
                                                 .arg(f, 3, 10, QLatin1Char('0'))
                                                 .arg(extension));
        if (!modelfiles::write(file, content, options))
            return CliBadInput;
        frames.append(
            QJsonObject{{QStringLiteral("file"), file},
                        {QStringLiteral("angles_deg"),
                         QJsonArray{radiansToDegrees(sweep[f].x()), radiansToDegrees(sweep[f].y()),
                                    radiansToDegrees(sweep[f].z())}}});
    }
    cliio::printJson({{QStringLiteral("joint"), jointName},
                      {QStringLiteral("axis"), parser.value(axisOption)},
                      {QStringLiteral("frames"), frames}});
    return CliSuccess;
}
