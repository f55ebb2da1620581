#include "ms3dformat.h"

#include "formatregistry.h"
#include "ms3dconversion.h"
#include "ms3dreader.h"
#include "ms3dwriter.h"

#include "model/documentcontent.h"

#include <QCoreApplication>
#include <QFile>

namespace marionette {

QString Ms3dFormat::displayName() const
{
    return QCoreApplication::translate("Ms3dFormat", "MilkShape 3D");
}

bool Ms3dFormat::read(const QString &path, DocumentContent *out, IoError *error,
                      QStringList *warnings, const ReadOptions &options) const
{
    auto cancelled = [&] {
        if (options.cancel && options.cancel->load()) {
            if (error)
                *error = {path, {}, -1, QCoreApplication::translate("Ms3dFormat", "cancelled")};
            return true;
        }
        return false;
    };
    if (options.progress)
        options.progress(0);
    Ms3dFile file;
    if (!readMs3dFile(path, &file, error, warnings) || cancelled())
        return false;
    if (options.progress)
        options.progress(50);
    // Straight into *out: ms3dToContent() leaves it untouched on failure, and a local content
    // moved into *out would copy the whole mesh (OpenMesh meshes have no move). A cancel is
    // honoured up to here; the conversion itself is not interrupted.
    if (!ms3dToContent(file, path, out, error, warnings))
        return false;
    if (options.progress)
        options.progress(100);
    return true;
}

bool Ms3dFormat::write(const QString &path, const DocumentContent &content,
                       const WriteOptions &options, IoError *error, QStringList *warnings) const
{
    Ms3dFile file;
    QString problem;
    if (!contentToMs3d(content, &file, &problem, warnings)) {
        if (error)
            *error = {path, {}, -1, problem};
        return false;
    }
    Ms3dWriteOptions writeOptions;
    writeOptions.compatible = options.compatible;
    return writeMs3dFile(path, file, writeOptions, error, warnings);
}

void registerMs3dFormats(std::vector<std::unique_ptr<FileFormat>> &formats)
{
    formats.push_back(std::make_unique<Ms3dFormat>());
}

} // namespace marionette
