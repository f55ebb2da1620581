#include "infocommand.h"

#include "clicommand.h"
#include "cliio.h"
#include "modelfiles.h"

#include "model/documentcontent.h"
#include "model/io/formatregistry.h"
#include "model/io/marionetteblock.h"
#include "model/io/ms3dconversion.h"
#include "model/io/ms3dreader.h"
#include "model/meshproperties.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonObject>
#include <QTextStream>

#include <array>
#include <optional>

using namespace marionette;

namespace {

class Text
{
    Q_DECLARE_TR_FUNCTIONS(InfoCommand)
};

/// What MS3D files record beyond the document (Ms3dFile level).
struct Ms3dFacts
{
    int version = 4;
    std::array<int, 4> comments{}; ///< group, material, joint, model (0 or 1)
    int vertexExtraSubVersion = 0; ///< 0 = no vertex extra block
    bool hasBlock = false;
    int blockVersion = 0; ///< 0 = unreadable
    MarionetteBlock block;
};

struct Facts
{
    QString formatId;
    QString formatName;
    int vertices = 0, triangles = 0, groups = 0, materials = 0, joints = 0;
    int rotationKeys = 0, positionKeys = 0;
    std::array<int, 5> influences{}; ///< vertices with 0, 1, 2, 3, 4 influences
    std::optional<Ms3dFacts> ms3d;
};

/// The block's version as its begin line states it ("…PROJECT DATA v1-----"; marionetteblock.cpp
/// writes the same number there and in the JSON), 0 if it cannot be read.
int blockVersion(const QByteArray &comment)
{
    static const QByteArray begin = QByteArrayLiteral("-----BEGIN MARIONETTE PROJECT DATA v");
    const qsizetype at = comment.lastIndexOf(begin);
    if (at < 0)
        return 0;
    const qsizetype digits = at + begin.size();
    qsizetype end = digits;
    while (end < comment.size() && end - digits < 9 && comment.at(end) >= '0' &&
           comment.at(end) <= '9')
        ++end;
    return comment.mid(digits, end - digits).toInt();
}

void countDocument(const DocumentContent &content, Facts *facts)
{
    const Mesh &mesh = content.mesh;
    // File vertices only: copies made for non-manifold corners are not in the file.
    facts->vertices = meshprops::sourceVertexCount(mesh);
    facts->triangles = static_cast<int>(mesh.n_faces());
    facts->groups = static_cast<int>(content.groups.size());
    facts->materials = static_cast<int>(content.materials.size());
    facts->joints = content.rig.jointCount();
    facts->rotationKeys = content.animation.rotationKeyCount();
    facts->positionKeys = content.animation.translationKeyCount();
    const std::span<const SkinInfluences> weights = meshprops::weights(mesh);
    for (int v = 0; v < facts->vertices; ++v)
        ++facts->influences[v < static_cast<int>(weights.size()) ? weights[v].count() : 0];
}

/// Reads the file as the editor opens it; MS3D at the raw level too, for what only the file
/// records. Errors are printed; false then.
bool readFacts(const QString &path, Facts *facts)
{
    const FileFormat *format = FormatRegistry::instance().formatForPath(path, FileFormat::Read);
    if (format) {
        facts->formatId = format->id();
        facts->formatName = format->displayName();
    }
    DocumentContent content;
    if (facts->formatId != QLatin1String("ms3d")) {
        if (!modelfiles::read(path, &content))
            return false;
        countDocument(content, facts);
        return true;
    }
    if (!QFileInfo::exists(path)) {
        cliio::printInputError(path, Text::tr("no such file"));
        return false;
    }
    // What Ms3dFormat::read() does, keeping the raw file.
    Ms3dFile file;
    IoError error;
    QStringList warnings;
    const bool ok = readMs3dFile(path, &file, &error, &warnings) &&
                    ms3dToContent(file, path, &content, &error, &warnings);
    modelfiles::printWarnings(path, warnings);
    if (!ok) {
        modelfiles::printIoError(path, error);
        return false;
    }
    countDocument(content, facts);
    Ms3dFacts ms3d;
    ms3d.version = file.version;
    ms3d.comments = {static_cast<int>(file.comments.groupComments.size()),
                     static_cast<int>(file.comments.materialComments.size()),
                     static_cast<int>(file.comments.jointComments.size()),
                     file.comments.hasModelComment ? 1 : 0};
    ms3d.vertexExtraSubVersion = file.vertexExtra.present ? file.vertexExtra.subVersion : 0;
    if (file.comments.hasModelComment) {
        QByteArray userText;
        // Its warnings were printed by ms3dToContent() already.
        ms3d.hasBlock =
            MarionetteBlock::extract(file.comments.modelComment, &userText, &ms3d.block, nullptr);
        if (ms3d.hasBlock)
            ms3d.blockVersion = blockVersion(file.comments.modelComment);
    }
    facts->ms3d = ms3d;
    return true;
}

int jointsWithLimits(const MarionetteBlock &block)
{
    int n = 0;
    for (const MarionetteJointData &j : block.joints)
        n += !j.limits.isFree() ? 1 : 0;
    return n;
}

int jointsWithHanimNames(const MarionetteBlock &block)
{
    int n = 0;
    for (const MarionetteJointData &j : block.joints)
        n += !j.hanimName.isEmpty() ? 1 : 0;
    return n;
}

QJsonValue orNull(bool present, const QJsonValue &value)
{
    return present ? value : QJsonValue(QJsonValue::Null);
}

void printJson(const QString &path, const Facts &f)
{
    QJsonArray influences;
    for (int n : f.influences)
        influences.append(n);
    const bool isMs3d = f.ms3d.has_value();
    QJsonValue comments(QJsonValue::Null), marionette(QJsonValue::Null);
    if (isMs3d) {
        comments = QJsonObject{{QStringLiteral("group"), f.ms3d->comments[0]},
                               {QStringLiteral("material"), f.ms3d->comments[1]},
                               {QStringLiteral("joint"), f.ms3d->comments[2]},
                               {QStringLiteral("model"), f.ms3d->comments[3]}};
        if (f.ms3d->hasBlock) {
            const MarionetteBlock &b = f.ms3d->block;
            marionette = QJsonObject{
                {QStringLiteral("version"), orNull(f.ms3d->blockVersion > 0, f.ms3d->blockVersion)},
                {QStringLiteral("template"), orNull(!b.hanimTemplate.isEmpty(), b.hanimTemplate)},
                {QStringLiteral("hanim_frame"), b.inHanimFrame},
                {QStringLiteral("units_per_metre"), b.unitsPerMetre},
                {QStringLiteral("joints"), static_cast<int>(b.joints.size())},
                {QStringLiteral("joints_with_limits"), jointsWithLimits(b)},
                {QStringLiteral("joints_with_hanim_names"), jointsWithHanimNames(b)},
                {QStringLiteral("reference_images"), static_cast<int>(b.referenceImages.size())}};
        }
    }
    cliio::printJson({
        {QStringLiteral("file"), path},
        {QStringLiteral("format"), f.formatId},
        {QStringLiteral("vertices"), f.vertices},
        {QStringLiteral("triangles"), f.triangles},
        {QStringLiteral("groups"), f.groups},
        {QStringLiteral("materials"), f.materials},
        {QStringLiteral("joints"), f.joints},
        {QStringLiteral("rotation_keys"), f.rotationKeys},
        {QStringLiteral("position_keys"), f.positionKeys},
        {QStringLiteral("influences"), influences},
        {QStringLiteral("ms3d_version"), orNull(isMs3d, isMs3d ? f.ms3d->version : 0)},
        {QStringLiteral("comments"), comments},
        {QStringLiteral("vertex_extra_subversion"),
         orNull(isMs3d && f.ms3d->vertexExtraSubVersion > 0,
                isMs3d ? f.ms3d->vertexExtraSubVersion : 0)},
        {QStringLiteral("marionette_data"), isMs3d && f.ms3d->hasBlock},
        {QStringLiteral("marionette"), marionette},
    });
}

void printText(const QString &path, const Facts &f)
{
    QTextStream out(stdout);
    if (f.ms3d)
        out << Text::tr("%1: %2 (version %3)").arg(path, f.formatName).arg(f.ms3d->version) << '\n';
    else
        out << Text::tr("%1: %2").arg(path, f.formatName) << '\n';
    out << Text::tr("  vertices %1, triangles %2, groups %3, materials %4, joints %5")
               .arg(f.vertices)
               .arg(f.triangles)
               .arg(f.groups)
               .arg(f.materials)
               .arg(f.joints)
        << '\n';
    out << Text::tr("  keys: %1 rotation, %2 position").arg(f.rotationKeys).arg(f.positionKeys)
        << '\n';
    out << Text::tr("  vertices by influence count: 0: %1, 1: %2, 2: %3, 3: %4, 4: %5")
               .arg(f.influences[0])
               .arg(f.influences[1])
               .arg(f.influences[2])
               .arg(f.influences[3])
               .arg(f.influences[4])
        << '\n';
    if (!f.ms3d)
        return;
    const Ms3dFacts &m = *f.ms3d;
    out << Text::tr("  comments: %1 group, %2 material, %3 joint, %4 model")
               .arg(m.comments[0])
               .arg(m.comments[1])
               .arg(m.comments[2])
               .arg(m.comments[3])
        << '\n';
    if (m.vertexExtraSubVersion > 0)
        out << Text::tr("  vertex extra sub-version: %1").arg(m.vertexExtraSubVersion) << '\n';
    else
        out << Text::tr("  vertex extra: none") << '\n';
    if (!m.hasBlock) {
        out << Text::tr("  Marionette data: none") << '\n';
        return;
    }
    const MarionetteBlock &b = m.block;
    out << Text::tr("  Marionette data: version %1, template %2, %3 joints (%4 with limits, %5 "
                    "with H-Anim names), %6 reference images")
               .arg(m.blockVersion)
               .arg(b.hanimTemplate.isEmpty() ? Text::tr("none") : b.hanimTemplate)
               .arg(b.joints.size())
               .arg(jointsWithLimits(b))
               .arg(jointsWithHanimNames(b))
               .arg(b.referenceImages.size())
        << '\n';
}

} // namespace

int infoCommand(const QStringList &arguments)
{
    const QString command = QStringLiteral("info");
    QCommandLineParser parser;
    parser.setApplicationDescription(
        Text::tr("marionette-cli info: what a model file holds (counts, skin influences, MS3D "
                 "comments and extensions, Marionette data)."));
    parser.addPositionalArgument(
        QStringLiteral("FILE"),
        Text::tr("Model file (%1).").arg(modelfiles::extensionList(FileFormat::Read)));
    const QCommandLineOption jsonOption(QStringLiteral("json"),
                                        Text::tr("Print one JSON object instead of text."));
    parser.addOption(jsonOption);
    const QString synopsis = Text::tr("marionette-cli info FILE [--json]");
    if (const int code =
            cliio::parseArguments(parser, command, synopsis, arguments, {QStringLiteral("FILE")});
        code >= 0)
        return code;
    const QString path = parser.positionalArguments().constFirst();
    Facts facts;
    if (!readFacts(path, &facts))
        return CliBadInput;
    if (parser.isSet(jsonOption))
        printJson(path, facts);
    else
        printText(path, facts);
    return CliSuccess;
}
