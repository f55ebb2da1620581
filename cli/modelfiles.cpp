#include "modelfiles.h"

#include "cliio.h"
#include "skeletonjson.h"

#include "model/documentcontent.h"
#include "model/io/formatregistry.h"
#include "model/meshproperties.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <QTextStream>

#include <algorithm>

namespace modelfiles {

using namespace marionette;

namespace {

class Text
{
    Q_DECLARE_TR_FUNCTIONS(ModelFiles)
};

} // namespace

void printWarnings(const QString &file, const QStringList &warnings)
{
    QTextStream err(stderr);
    for (QString line : warnings) {
        line.replace(QLatin1Char('\n'), QLatin1Char(' ')); // one line per warning
        err << QCoreApplication::translate("Cli", "marionette-cli: warning: %1: %2").arg(file, line)
            << '\n';
    }
}

void printNotes(const QString &file, const QStringList &notes)
{
    QTextStream err(stderr);
    for (QString line : notes) {
        line.replace(QLatin1Char('\n'), QLatin1Char(' '));
        err << QCoreApplication::translate("Cli", "marionette-cli: note: %1: %2").arg(file, line)
            << '\n';
    }
}

QString problemOf(const IoError &error)
{
    IoError withoutFile = error;
    withoutFile.file.clear();
    return withoutFile.message();
}

void printIoError(const QString &path, const IoError &error)
{
    cliio::printInputError(path, problemOf(error));
}

bool isModelFile(const QString &path)
{
    return FormatRegistry::instance().formatForPath(path, FileFormat::Read) != nullptr;
}

bool isProjectFile(const QString &path)
{
    const FileFormat *format = FormatRegistry::instance().formatForPath(path, FileFormat::Write);
    return format && format->can(FileFormat::Project);
}

QString extensionList(FileFormat::Capability capability)
{
    QStringList extensions;
    for (const auto &format : FormatRegistry::instance().formats()) {
        if (format->can(capability))
            extensions << format->extensions();
    }
    return extensions.join(QStringLiteral(", "));
}

bool read(const QString &path, DocumentContent *content)
{
    if (!QFileInfo::exists(path)) {
        cliio::printInputError(path, Text::tr("no such file"));
        return false;
    }
    IoError error;
    QStringList warnings;
    QStringList notes;
    ReadOptions options;
    options.notes = &notes;
    const bool ok = FormatRegistry::readFile(path, content, &error, &warnings, options);
    printWarnings(path, warnings);
    printNotes(path, notes);
    if (!ok)
        printIoError(path, error);
    return ok;
}

bool checkWritable(const QString &path)
{
    if (FormatRegistry::instance().formatForPath(path, FileFormat::Write))
        return true;
    cliio::printInputError(path,
                           Text::tr("cannot write files of type '.%1' (supported: %2)")
                               .arg(QFileInfo(path).suffix(), extensionList(FileFormat::Write)));
    return false;
}

bool write(const QString &path, const DocumentContent &content, const WriteOptions &options)
{
    if (!checkWritable(path))
        return false;
    IoError error;
    QStringList warnings;
    const bool ok = FormatRegistry::writeFile(path, content, options, &error, &warnings);
    printWarnings(path, warnings);
    if (!ok)
        printIoError(path, error);
    return ok;
}

void warnAboutMeshOnlyOutput(const QString &path, const DocumentContent &content)
{
    if (isProjectFile(path))
        return;
    const FileFormat *writer = FormatRegistry::instance().formatForPath(path, FileFormat::Write);
    const bool skeleton = writer && writer->can(FileFormat::Skeleton);
    const bool motion = writer && writer->can(FileFormat::Motion);
    const bool noMesh = writer && writer->can(FileFormat::NoMesh);
    QStringList lost;
    if (noMesh && content.mesh.n_faces() > 0)
        lost << Text::tr("the mesh (%n triangles)", nullptr, int(content.mesh.n_faces()));
    if (!content.rig.isEmpty() && !skeleton)
        lost << Text::tr("the rig (%n joints)", nullptr, content.rig.jointCount());
    const std::span<const SkinInfluences> weights = meshprops::weights(content.mesh);
    if ((!skeleton || noMesh) && std::any_of(weights.begin(), weights.end(),
                                             [](const SkinInfluences &w) { return !w.isEmpty(); }))
        lost << Text::tr("the skin weights");
    const int keys = content.animation.rotationKeyCount() + content.animation.translationKeyCount();
    if (keys > 0 && !motion)
        lost << Text::tr("the animation (%n keys)", nullptr, keys);
    if (!content.referenceImages.empty())
        lost << Text::tr("the reference images (%n)", nullptr,
                         static_cast<int>(content.referenceImages.size()));
    if (lost.isEmpty())
        return;
    const FileFormat *format = FormatRegistry::instance().formatForPath(path, FileFormat::Write);
    const QString formatName = format ? format->displayName() : QFileInfo(path).suffix();
    if (skeleton)
        printWarnings(path, {Text::tr("%1 files do not hold everything; not written: %2")
                                 .arg(formatName, lost.join(Text::tr(", ")))});
    else
        printWarnings(path, {Text::tr("%1 files hold only the mesh; not written: %2")
                                 .arg(formatName, lost.join(Text::tr(", ")))});
}

std::optional<Skeleton> readSkeleton(const QString &path, QString *error, double *unitsPerMetre)
{
    if (!QFileInfo::exists(path)) {
        *error = Text::tr("no such file");
        return std::nullopt;
    }
    DocumentContent content;
    IoError ioError;
    QStringList warnings;
    const bool ok = FormatRegistry::readFile(path, &content, &ioError, &warnings);
    printWarnings(path, warnings);
    if (!ok) {
        *error = problemOf(ioError);
        return std::nullopt;
    }
    if (content.rig.isEmpty()) {
        *error = Text::tr("the file has no rig (no joints)");
        return std::nullopt;
    }
    if (unitsPerMetre)
        *unitsPerMetre = content.unitsPerMetre;
    return content.rig.buildSkeleton(error);
}

std::optional<Skeleton> loadSkeleton(const QString &path, double *unitsPerMetre)
{
    QString error;
    if (unitsPerMetre)
        *unitsPerMetre = 1.0;
    std::optional<Skeleton> skeleton = isModelFile(path) ? readSkeleton(path, &error, unitsPerMetre)
                                                         : skeletonjson::readFile(path, &error);
    if (!skeleton)
        cliio::printInputError(path, error);
    return skeleton;
}

} // namespace modelfiles
