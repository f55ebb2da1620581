#include "posecommand.h"

#include "clicommand.h"
#include "cliio.h"
#include "modelfiles.h"
#include "posejson.h"

#include "model/documentcontent.h"
#include "model/io/formatregistry.h"
#include "model/meshproperties.h"

#include "kinematics/randompose.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QJsonArray>

using namespace marionette;

namespace {

class Text
{
    Q_DECLARE_TR_FUNCTIONS(PoseCommand)
};

/// The writable formats that hold only a mesh (where the posed export applies).
QString meshExtensions()
{
    QStringList extensions;
    for (const auto &format : FormatRegistry::instance().formats()) {
        if (format->can(FileFormat::Write) && !format->can(FileFormat::Project))
            extensions << format->extensions();
    }
    return extensions.join(QStringLiteral(", "));
}

} // namespace

int poseCommand(const QStringList &arguments)
{
    const QString command = QStringLiteral("pose");
    QCommandLineParser parser;
    parser.setApplicationDescription(
        Text::tr("marionette-cli pose: the skinned mesh of a rigged model in a pose. Each "
                 "joint's pose angles apply after its rest rotation: L = T(offset)·R(rest)·"
                 "R(pose)."));
    parser.addPositionalArgument(QStringLiteral("IN"), Text::tr("Rigged model (.ms3d)."));
    parser.addPositionalArgument(QStringLiteral("OUT"),
                                 Text::tr("Posed mesh to write (%1).").arg(meshExtensions()));
    const QCommandLineOption poseOption(
        QStringLiteral("pose"),
        Text::tr("Joint angles in degrees (POSE.json, as for fk); joints not named stay at rest."),
        Text::tr("file"));
    const QCommandLineOption clampOption(QStringLiteral("clamp"),
                                         Text::tr("Clamp the angles to the joints' limits first."));
    const QCommandLineOption randomOption(
        QStringLiteral("random"),
        Text::tr("A random pose within the joints' limits instead of --pose (seeded)."));
    const QCommandLineOption seedOption(QStringLiteral("seed"),
                                        Text::tr("Seed of --random (default 1)."), Text::tr("n"));
    const QCommandLineOption savePoseOption(
        QStringLiteral("save-pose"), Text::tr("Also write the pose used (POSE.json, degrees)."),
        Text::tr("file"));
    parser.addOptions({poseOption, clampOption, randomOption, seedOption, savePoseOption});
    const QString synopsis =
        Text::tr("marionette-cli pose IN OUT --pose POSE.json [--clamp] | --random [--seed N] "
                 "[--save-pose POSE.json]");
    if (const int code = cliio::parseArguments(parser, command, synopsis, arguments,
                                               {QStringLiteral("IN"), QStringLiteral("OUT")});
        code >= 0)
        return code;
    if (parser.isSet(poseOption) == parser.isSet(randomOption)) {
        cliio::printUsageError(command, Text::tr("give either --pose or --random"), parser);
        return CliBadUsage;
    }
    bool seedOk = true;
    const qulonglong seed =
        parser.isSet(seedOption) ? parser.value(seedOption).toULongLong(&seedOk) : 1;
    if (!seedOk || (parser.isSet(seedOption) && !parser.isSet(randomOption))) {
        cliio::printUsageError(
            command, Text::tr("--seed takes a whole number of 0 or more, with --random"), parser);
        return CliBadUsage;
    }
    const QString savePosePath = parser.value(savePoseOption);
    const QString in = parser.positionalArguments().at(0);
    const QString out = parser.positionalArguments().at(1);
    const QString posePath = parser.value(poseOption);
    if (!modelfiles::checkWritable(out))
        return CliBadInput;
    if (!savePosePath.isEmpty() && !QFileInfo(savePosePath).absoluteDir().exists()) {
        // Checked before any work, so a pose file that cannot be written leaves nothing behind.
        cliio::printInputError(savePosePath, Text::tr("its folder does not exist"));
        return CliBadInput;
    }
    if (modelfiles::isProjectFile(out)) {
        cliio::printInputError(
            out, Text::tr("pose writes a mesh (%1), not a project file").arg(meshExtensions()));
        return CliBadInput;
    }

    DocumentContent content;
    if (!modelfiles::read(in, &content))
        return CliBadInput;
    if (content.rig.isEmpty()) {
        cliio::printInputError(in, Text::tr("the file has no rig (no joints) to pose"));
        return CliBadInput;
    }
    QString error;
    const std::optional<Skeleton> skeleton = content.rig.buildSkeleton(&error);
    if (!skeleton) {
        cliio::printInputError(in, error);
        return CliBadInput;
    }
    Pose pose;
    if (parser.isSet(randomOption)) {
        pose = RandomPose(seed).generate(*skeleton);
    } else if (!posejson::readFile(posePath, *skeleton, &pose, &error)) {
        cliio::printInputError(posePath, error);
        return CliBadInput;
    }
    std::vector<int> clamped;
    if (parser.isSet(clampOption))
        clampToLimits(*skeleton, pose, &clamped);

    // The pose goes into each RigJoint::pose, which the posed export (DeformedMesh: FK, then
    // linear blend skinning) applies after the rest rotation. Every joint is set, so a preview
    // pose saved in IN does not leak into the output.
    std::vector<RigJoint> joints = content.rig.joints();
    const std::span<const int> rigIndexOf = skeleton->sourceIndices();
    for (int s = 0; s < skeleton->jointCount(); ++s)
        joints[rigIndexOf[s]].pose = pose.angles[s];
    if (!content.rig.setJoints(std::move(joints), &error)) {
        cliio::printInputError(in, error);
        return CliBadInput;
    }
    WriteOptions options;
    options.posed = true;
    if (!modelfiles::write(out, content, options))
        return CliBadInput;
    if (!savePosePath.isEmpty() && !posejson::writeFile(savePosePath, pose, *skeleton, &error)) {
        cliio::printInputError(savePosePath, error);
        return CliBadInput;
    }

    std::vector<bool> wasClamped(content.rig.jointCount(), false);
    for (int s : clamped)
        wasClamped[rigIndexOf[s]] = true;
    QJsonArray clampedNames;
    for (int i = 0; i < content.rig.jointCount(); ++i) {
        if (wasClamped[i])
            clampedNames.append(content.rig.joints()[i].name);
    }
    cliio::printJson({
        {QStringLiteral("output"), out},
        {QStringLiteral("vertices"), meshprops::sourceVertexCount(content.mesh)},
        {QStringLiteral("triangles"), static_cast<int>(content.mesh.n_faces())},
        {QStringLiteral("joints"), content.rig.jointCount()},
        {QStringLiteral("clamped"), clampedNames},
    });
    return CliSuccess;
}
