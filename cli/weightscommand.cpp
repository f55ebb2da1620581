#include "weightscommand.h"

#include "clicommand.h"
#include "cliio.h"
#include "modelfiles.h"

#include "model/documentcontent.h"
#include "model/meshproperties.h"
#include "model/weights/autoweights.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QJsonArray>
#include <QJsonObject>

using namespace marionette;

namespace {

class Text
{
    Q_DECLARE_TR_FUNCTIONS(WeightsCommand)
};

/// MS3D's per-vertex "selected" flag (ms3d-format.md: vertex flags, 1 = selected).
constexpr std::uint8_t kSelectedFlag = 1;
/// Fallback islands named one by one on stderr (all of them are in the JSON report).
constexpr int kMaxIslandWarnings = 5;

/// Writes `result` into the content's weights; corner copies take their source's.
void applyTo(const AutoWeightsResult &result, Mesh &mesh)
{
    const std::span<SkinInfluences> weights = meshprops::weights(mesh);
    for (size_t i = 0; i < result.vertices.size(); ++i)
        weights[result.vertices[i]] = result.weights[i];
    const std::span<const int> source = meshprops::sourceVertex(mesh);
    for (int v = meshprops::sourceVertexCount(mesh); v < int(weights.size()); ++v) {
        if (static_cast<size_t>(v) < source.size() && source[v] >= 0 &&
            source[v] < int(weights.size()))
            weights[v] = weights[source[v]];
    }
}

} // namespace

int weightsCommand(const QStringList &arguments)
{
    const QString command = QStringLiteral("weights");
    QCommandLineParser parser;
    parser.setApplicationDescription(Text::tr(
        "marionette-cli weights: automatic skin weights for the rig of a model. heat: bone heat "
        "(Baran & Popović, as in Blender), diffused over the surface from the nearest bone each "
        "vertex sees; envelope: by distance to the bones. Every vertex gets 1 to 4 influences "
        "in whole percents summing to 100; a loose part that no bone reaches goes whole to its "
        "nearest bone and is listed. An .ms3d OUT keeps the weights."));
    parser.addPositionalArgument(
        QStringLiteral("IN"),
        Text::tr("Rigged model (%1).").arg(modelfiles::extensionList(FileFormat::Read)));
    parser.addPositionalArgument(
        QStringLiteral("OUT"),
        Text::tr("File to write (%1).").arg(modelfiles::extensionList(FileFormat::Write)));
    const QCommandLineOption autoOption(QStringLiteral("auto"),
                                        Text::tr("Method: heat or envelope."), Text::tr("method"));
    const QCommandLineOption jointsOption(
        QStringLiteral("joints"),
        Text::tr("Weigh only these joints (names, comma-separated): what a vertex gives to the "
                 "other joints stays, the rest is shared among these."),
        Text::tr("names"));
    const QCommandLineOption selectedOption(
        QStringLiteral("selected"),
        Text::tr("Weigh only the vertices the MS3D file marks selected; the others keep their "
                 "weights."));
    parser.addOptions({autoOption, jointsOption, selectedOption});
    const QString synopsis = Text::tr("marionette-cli weights IN OUT --auto heat|envelope "
                                      "[--joints A,B,…] [--selected]");
    if (const int code = cliio::parseArguments(parser, command, synopsis, arguments,
                                               {QStringLiteral("IN"), QStringLiteral("OUT")});
        code >= 0)
        return code;
    if (!parser.isSet(autoOption)) {
        cliio::printUsageError(command, Text::tr("--auto is required"), parser);
        return CliBadUsage;
    }
    AutoWeightsOptions options;
    const QString method = parser.value(autoOption);
    if (method == QLatin1String("heat")) {
        options.method = AutoWeightsMethod::Heat;
    } else if (method == QLatin1String("envelope")) {
        options.method = AutoWeightsMethod::Envelope;
    } else {
        cliio::printUsageError(
            command, Text::tr("unknown method '%1' (choose heat or envelope)").arg(method), parser);
        return CliBadUsage;
    }
    QStringList jointNames;
    if (parser.isSet(jointsOption)) {
        jointNames = parser.value(jointsOption).split(QLatin1Char(','));
        for (QString &name : jointNames)
            name = name.trimmed();
        if (jointNames.contains(QString())) {
            cliio::printUsageError(
                command, Text::tr("--joints needs joint names separated by commas"), parser);
            return CliBadUsage;
        }
    }
    const QString in = parser.positionalArguments().at(0);
    const QString out = parser.positionalArguments().at(1);
    if (!modelfiles::checkWritable(out))
        return CliBadInput;

    DocumentContent content;
    if (!modelfiles::read(in, &content))
        return CliBadInput;
    if (content.rig.isEmpty()) {
        cliio::printInputError(in, Text::tr("the file has no rig (no joints) to weigh to"));
        return CliBadInput;
    }
    for (const QString &name : jointNames) {
        const JointId id = content.rig.findByName(name);
        if (!id.isValid()) {
            cliio::printInputError(in, Text::tr("unknown joint '%1'").arg(name));
            return CliBadInput;
        }
        options.joints.push_back(id);
    }
    if (parser.isSet(selectedOption)) {
        const std::span<const std::uint8_t> flags = meshprops::vertexFlags(content.mesh);
        const int sources = meshprops::sourceVertexCount(content.mesh);
        for (int v = 0; v < sources && static_cast<size_t>(v) < flags.size(); ++v) {
            if (flags[v] & kSelectedFlag)
                options.vertices.push_back(v);
        }
        if (options.vertices.empty()) {
            cliio::printInputError(
                in, Text::tr("no vertex is selected (--selected uses the MS3D selected flag)"));
            return CliBadInput;
        }
    }

    const AutoWeightsResult result = computeAutoWeights(content.mesh, content.rig, options);
    if (!result.ok) {
        cliio::printInputError(in, result.error);
        return CliBadInput;
    }
    QStringList notes;
    QJsonArray fallback;
    for (const AutoWeightsIsland &island : result.report.fallbackIslands) {
        const QString joint = content.rig.joint(island.joint)->name;
        fallback.append(QJsonObject{{QStringLiteral("island"), island.island},
                                    {QStringLiteral("vertices"), island.vertexCount},
                                    {QStringLiteral("joint"), joint}});
        if (notes.size() < kMaxIslandWarnings)
            notes << Text::tr("island %1 (%n vertices) is reached by no bone: it follows '%2' "
                              "whole",
                              nullptr, island.vertexCount)
                         .arg(island.island)
                         .arg(joint);
    }
    const int unlisted = int(result.report.fallbackIslands.size()) - kMaxIslandWarnings;
    if (unlisted > 0)
        notes << Text::tr("%n more islands are reached by no bone (see fallback_islands)", nullptr,
                          unlisted);
    modelfiles::printWarnings(in, notes);
    applyTo(result, content.mesh);
    if (!modelfiles::write(out, content))
        return CliBadInput;
    modelfiles::warnAboutMeshOnlyOutput(out, content);

    QJsonObject perCount;
    for (int k = 1; k <= SkinInfluences::kMaxInfluences; ++k)
        perCount.insert(QString::number(k), result.report.verticesPerInfluenceCount[k]);
    cliio::printJson({
        {QStringLiteral("output"), out},
        {QStringLiteral("method"), autoWeightsMethodId(options.method)},
        {QStringLiteral("seconds"), result.report.seconds},
        {QStringLiteral("vertices"), static_cast<int>(result.vertices.size())},
        {QStringLiteral("joints"), content.rig.jointCount()},
        {QStringLiteral("islands"), result.report.islandCount},
        {QStringLiteral("fallback_islands"), fallback},
        {QStringLiteral("vertices_seeing_no_bone"), result.report.verticesSeeingNoBone},
        {QStringLiteral("vertices_per_influence_count"), perCount},
    });
    return CliSuccess;
}
