#include "texturelookup.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QImageReader>

#include <algorithm>

namespace marionette {

namespace {

QString projectFolder(const QString &projectPath)
{
    if (projectPath.isEmpty())
        return {};
    const QFileInfo info(projectPath);
    return info.isDir() ? info.absoluteFilePath() : info.absolutePath();
}

/// `path` as a file: absolute, or relative to `folder` (when there is one).
QString existingFile(const QString &path, const QString &folder)
{
    const QFileInfo direct(path);
    if (direct.isAbsolute())
        return direct.isFile() ? direct.absoluteFilePath() : QString();
    if (folder.isEmpty())
        return {};
    const QFileInfo relative(QDir(folder).filePath(path));
    return relative.isFile() ? relative.absoluteFilePath() : QString();
}

/// The folders searched by name: the stored path's own (when it exists), the project's, and
/// its textures folders in any case.
QStringList searchFolders(const QString &normalised, const QString &folder)
{
    QStringList out;
    const int slash = normalised.lastIndexOf(QLatin1Char('/'));
    if (slash > 0) {
        const QString own = normalised.left(slash);
        const QFileInfo info = QFileInfo(own).isAbsolute() || folder.isEmpty()
                                   ? QFileInfo(own)
                                   : QFileInfo(QDir(folder).filePath(own));
        if (info.isDir())
            out.push_back(info.absoluteFilePath());
    }
    if (!folder.isEmpty()) {
        out.push_back(folder);
        const QDir dir(folder);
        for (const QString &sub : dir.entryList(QDir::Dirs | QDir::NoDotAndDotDot, QDir::Name)) {
            if (sub.compare(QLatin1String("textures"), Qt::CaseInsensitive) == 0)
                out.push_back(dir.filePath(sub));
        }
    }
    out.removeDuplicates();
    return out;
}

/// Lower-case suffixes Qt reads, most common first (the order a tie is broken in).
QStringList imageSuffixes()
{
    QStringList preferred = {QStringLiteral("png"), QStringLiteral("jpg"), QStringLiteral("jpeg"),
                             QStringLiteral("tga"), QStringLiteral("bmp")};
    QStringList out;
    const QList<QByteArray> formats = QImageReader::supportedImageFormats();
    for (const QString &p : preferred) {
        if (formats.contains(p.toLatin1()))
            out.push_back(p);
    }
    for (const QByteArray &f : formats) {
        const QString s = QString::fromLatin1(f).toLower();
        if (!out.contains(s))
            out.push_back(s);
    }
    return out;
}

} // namespace

QString resolveTexturePath(const QString &storedPath, const QString &projectPath)
{
    const QString stored = storedPath.trimmed();
    if (stored.isEmpty())
        return {};
    const QString folder = projectFolder(projectPath);
    QString normalised = stored;
    normalised.replace(QLatin1Char('\\'), QLatin1Char('/'));

    // 1. The path as stored, then relative to the project.
    for (const QString &path : {stored, normalised}) {
        if (const QString found = existingFile(path, folder); !found.isEmpty())
            return found;
    }
    // 2. The base name in the usual places, in any case.
    const QString base = normalised.section(QLatin1Char('/'), -1);
    if (base.isEmpty())
        return {};
    const QStringList folders = searchFolders(normalised, folder);
    for (const QString &f : folders) {
        const QDir dir(f);
        for (const QString &entry : dir.entryList(QDir::Files, QDir::Name)) {
            if (entry.compare(base, Qt::CaseInsensitive) == 0)
                return dir.absoluteFilePath(entry);
        }
    }
    // 3. The same stem with another image extension.
    const QString stem = QFileInfo(base).completeBaseName();
    if (stem.isEmpty())
        return {};
    const QStringList suffixes = imageSuffixes();
    for (const QString &f : folders) {
        const QDir dir(f);
        QString best;
        qsizetype bestRank = suffixes.size();
        for (const QString &entry : dir.entryList(QDir::Files, QDir::Name)) {
            const QFileInfo info(entry);
            if (info.completeBaseName().compare(stem, Qt::CaseInsensitive) != 0)
                continue;
            const qsizetype rank = suffixes.indexOf(info.suffix().toLower());
            if (rank >= 0 && rank < bestRank) {
                best = entry;
                bestRank = rank;
            }
        }
        if (!best.isEmpty())
            return dir.absoluteFilePath(best);
    }
    return {};
}

QString storedTexturePath(const QString &imageFile, const QString &projectPath)
{
    const QString absolute = QFileInfo(imageFile).absoluteFilePath();
    const QString folder = projectFolder(projectPath);
    if (folder.isEmpty())
        return QDir::fromNativeSeparators(absolute);
    return QDir::fromNativeSeparators(QDir(folder).relativeFilePath(absolute));
}

TextureLoad loadTexture(const QString &storedPath, const QString &projectPath)
{
    TextureLoad load;
    load.path = resolveTexturePath(storedPath, projectPath);
    if (load.path.isEmpty()) {
        // Say what is there instead, when it is a folder.
        QString normalised = storedPath.trimmed();
        normalised.replace(QLatin1Char('\\'), QLatin1Char('/'));
        const QString folder = projectFolder(projectPath);
        const QFileInfo direct(normalised);
        const bool isFolder = (direct.isAbsolute() && direct.isDir()) ||
                              (!direct.isAbsolute() && !folder.isEmpty() &&
                               QFileInfo(QDir(folder).filePath(normalised)).isDir());
        load.error =
            isFolder ? QCoreApplication::translate(
                           "Modelling", "The texture '%1' is a folder, not an image file.")
                           .arg(storedPath)
                     : QCoreApplication::translate(
                           "Modelling", "The texture '%1' was not found (looked for it beside the "
                                        "project and in its textures folder, also with other image "
                                        "extensions).")
                           .arg(storedPath);
        return load;
    }
    QImageReader reader(load.path);
    reader.setAutoTransform(true);
    load.image = reader.read();
    if (load.image.isNull())
        load.error = QCoreApplication::translate(
                         "Modelling", "The texture '%1' (%2) cannot be read as an image: %3.")
                         .arg(storedPath, load.path, reader.errorString());
    return load;
}

} // namespace marionette
