#include "gltfformat.h"

#include "formatregistry.h"
#include "gltfreader.h"
#include "gltfwriter.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSaveFile>

namespace marionette {
namespace {

class Text
{
    Q_DECLARE_TR_FUNCTIONS(GltfFormat)
};

bool saveFile(const QString &path, const QByteArray &bytes, IoError *error)
{
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly) || file.write(bytes) != bytes.size() || !file.commit()) {
        if (error)
            *error = {path, {}, -1, Text::tr("cannot write the file: %1").arg(file.errorString())};
        return false;
    }
    return true;
}

} // namespace

QString GltfFormat::displayName() const
{
    return m_binary ? Text::tr("glTF 2.0 binary") : Text::tr("glTF 2.0");
}

bool GltfFormat::read(const QString &path, DocumentContent *out, IoError *error,
                      QStringList *warnings, const ReadOptions &options) const
{
    if (options.progress)
        options.progress(0);
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        if (error)
            *error = {path, {}, -1, Text::tr("cannot open the file: %1").arg(file.errorString())};
        return false;
    }
    const QByteArray bytes = file.readAll();
    if (options.cancel && options.cancel->load()) {
        if (error)
            *error = {path, {}, -1, Text::tr("cancelled")};
        return false;
    }
    if (options.progress)
        options.progress(30);
    if (!readGltf(bytes, path, {}, out, error, warnings))
        return false;
    if (options.progress)
        options.progress(100);
    return true;
}

bool GltfFormat::write(const QString &path, const DocumentContent &content,
                       const WriteOptions &options, IoError *error, QStringList *warnings) const
{
    const QFileInfo info(path);
    GltfWriteOptions gltfOptions;
    gltfOptions.binary = m_binary;
    gltfOptions.posed = options.posed;
    gltfOptions.outputDirectory = info.absolutePath();
    gltfOptions.textureDirectory =
        options.sourceDirectory.isEmpty() ? info.absolutePath() : options.sourceDirectory;
    gltfOptions.binFileName = info.completeBaseName() + QStringLiteral(".bin");
    GltfOutput output;
    QString problem;
    if (!writeGltf(content, gltfOptions, &output, &problem, warnings)) {
        if (error)
            *error = {path, {}, -1, problem};
        return false;
    }
    // The buffer file first: a .gltf never points at a buffer that is not there.
    if (!m_binary &&
        !saveFile(info.absoluteDir().filePath(gltfOptions.binFileName), output.bin, error))
        return false;
    return saveFile(path, output.main, error);
}

void registerGltfFormats(std::vector<std::unique_ptr<FileFormat>> &formats)
{
    formats.push_back(std::make_unique<GltfFormat>(true));
    formats.push_back(std::make_unique<GltfFormat>(false));
}

} // namespace marionette
