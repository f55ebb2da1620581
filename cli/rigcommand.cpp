#include "rigcommand.h"

#include "clicommand.h"
#include "cliio.h"
#include "modelfiles.h"

#include "model/commands/placementgeometry.h"
#include "model/documentcontent.h"
#include "model/hanim/hanimtemplate.h"
#include "model/hanim/placeatorigin.h"
#include "model/meshgeometry.h"
#include "model/meshproperties.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QJsonArray>

#include <algorithm>
#include <cmath>

using namespace marionette;

namespace {

class Text
{
    Q_DECLARE_TR_FUNCTIONS(RigCommand)
};

QJsonArray vector3(const Eigen::Vector3d &v)
{
    return {v.x(), v.y(), v.z()};
}

/// What ApplyHanimTemplateCommand (fitToMesh = true) does to a document, on a bare content: the
/// same pure functions (placeAtOrigin, transformedGeometry, withFreshIds), the same rules (the
/// old rig's weights and keys go, the mesh is now in the H-Anim frame), without the undo
/// bookkeeping a one-shot conversion does not need.
void applyPlacement(const PlaceAtOriginResult &placement, const QString &templateId,
                    const PlaceAtOriginOptions &options, DocumentContent *content)
{
    transformedGeometry(MeshGeometry::capture(content->mesh), placement.transform)
        .applyTo(content->mesh);
    content->rig = withFreshIds(placement.rig, content->rig);
    std::span<SkinInfluences> weights = meshprops::weights(content->mesh);
    std::fill(weights.begin(), weights.end(), SkinInfluences{});
    content->animation.keys.clear();
    content->hanimTemplate = templateId;
    content->inHanimFrame = true;
    if (options.scaleToMetres)
        content->unitsPerMetre = 1.0;
}

} // namespace

int rigCommand(const QStringList &arguments)
{
    const QString command = QStringLiteral("rig");
    QCommandLineParser parser;
    parser.setApplicationDescription(
        Text::tr("marionette-cli rig: places the mesh at the H-Anim origin (feet on y = 0, +Y up, "
                 "facing +Z) and fits an H-Anim template's joints to it. An .ms3d OUT keeps the "
                 "rig; a mesh format gets the placed mesh only."));
    parser.addPositionalArgument(
        QStringLiteral("IN"),
        Text::tr("Model to rig (%1).").arg(modelfiles::extensionList(FileFormat::Read)));
    parser.addPositionalArgument(
        QStringLiteral("OUT"),
        Text::tr("File to write (%1).").arg(modelfiles::extensionList(FileFormat::Write)));
    const QStringList templates = HanimTemplate::availableIds();
    const QCommandLineOption templateOption(
        QStringLiteral("template"),
        Text::tr("H-Anim template: %1.").arg(templates.join(QStringLiteral(", "))), Text::tr("id"));
    const QCommandLineOption metresOption(
        QStringLiteral("scale-to-metres"),
        Text::tr("Scale the mesh so that it is as tall as the template's figure (metres)."));
    const QCommandLineOption heightOption(
        QStringLiteral("height"),
        Text::tr("Scale the mesh so that it is this many metres tall (implies "
                 "--scale-to-metres)."),
        Text::tr("metres"));
    parser.addOptions({templateOption, metresOption, heightOption});
    const QString synopsis = Text::tr("marionette-cli rig IN OUT --template %1 "
                                      "[--scale-to-metres] [--height METRES]")
                                 .arg(templates.join(QLatin1Char('|')));
    if (const int code = cliio::parseArguments(parser, command, synopsis, arguments,
                                               {QStringLiteral("IN"), QStringLiteral("OUT")});
        code >= 0)
        return code;
    if (!parser.isSet(templateOption)) {
        cliio::printUsageError(command, Text::tr("--template is required"), parser);
        return CliBadUsage;
    }
    const QString templateId = parser.value(templateOption);
    if (!templates.contains(templateId)) {
        cliio::printUsageError(command,
                               Text::tr("unknown template '%1' (choose %2)")
                                   .arg(templateId, templates.join(QStringLiteral(", "))),
                               parser);
        return CliBadUsage;
    }
    PlaceAtOriginOptions options;
    options.scaleToMetres = parser.isSet(metresOption) || parser.isSet(heightOption);
    if (parser.isSet(heightOption)) {
        bool ok = false;
        options.targetHeightMetres = parser.value(heightOption).toDouble(&ok);
        if (!ok || !std::isfinite(options.targetHeightMetres) ||
            !(options.targetHeightMetres > 0.0)) {
            cliio::printUsageError(command,
                                   Text::tr("--height must be a positive number of metres, not "
                                            "'%1'")
                                       .arg(parser.value(heightOption)),
                                   parser);
            return CliBadUsage;
        }
    }
    const QString in = parser.positionalArguments().at(0);
    const QString out = parser.positionalArguments().at(1);
    if (!modelfiles::checkWritable(out))
        return CliBadInput;

    HanimTemplate hanimTemplate;
    QString error;
    if (!HanimTemplate::load(templateId, &hanimTemplate, &error)) {
        // A built-in resource missing: a broken build, not the user's input.
        cliio::printInputError(templateId, error);
        return CliBadInput;
    }
    DocumentContent content;
    if (!modelfiles::read(in, &content))
        return CliBadInput;
    if (content.mesh.n_faces() == 0) {
        cliio::printInputError(in, Text::tr("there is no mesh to rig"));
        return CliBadInput;
    }
    if (!content.rig.isEmpty())
        modelfiles::printWarnings(
            in, {Text::tr("its rig (%n joints) is replaced by the template; its skin weights and "
                          "keys are dropped",
                          nullptr, content.rig.jointCount())});

    const PlaceAtOriginResult placement = placeAtOrigin(content.mesh, hanimTemplate, options);
    if (!placement.ok) {
        cliio::printInputError(in, Text::tr("cannot place the mesh: %1").arg(placement.error));
        return CliBadInput;
    }
    applyPlacement(placement, templateId, options, &content);
    if (!modelfiles::write(out, content))
        return CliBadInput;
    modelfiles::warnAboutMeshOnlyOutput(out, content);

    QJsonArray notes;
    for (const QString &note : placement.notes)
        notes.append(note);
    cliio::printJson({
        {QStringLiteral("output"), out},
        {QStringLiteral("template"), templateId},
        {QStringLiteral("joints"), content.rig.jointCount()},
        {QStringLiteral("transform"), cliio::matrixRowByRow(placement.transform)},
        {QStringLiteral("scale"), placement.scale},
        {QStringLiteral("height"), placement.height},
        {QStringLiteral("mesh_up"), vector3(placement.meshUp)},
        {QStringLiteral("mesh_front"), vector3(placement.meshFront)},
        {QStringLiteral("front_from_feet"), placement.frontFromFeet},
        {QStringLiteral("arm_angles_deg"),
         QJsonArray{placement.armAngleDegrees[0], placement.armAngleDegrees[1]}},
        {QStringLiteral("notes"), notes},
    });
    return CliSuccess;
}
