#include "bvhformat.h"

#include "bvhwriter.h"
#include "formatregistry.h"

#include <QCoreApplication>
#include <QSaveFile>

namespace marionette {

QString BvhFormat::displayName() const
{
    return QCoreApplication::translate("BvhFormat", "BVH motion");
}

bool BvhFormat::read(const QString &path, DocumentContent *, IoError *error, QStringList *,
                     const ReadOptions &) const
{
    if (error)
        *error = {path,
                  {},
                  -1,
                  QCoreApplication::translate("BvhFormat", "BVH files can be exported, not read")};
    return false;
}

bool BvhFormat::write(const QString &path, const DocumentContent &content,
                      const WriteOptions &options, IoError *error, QStringList *warnings) const
{
    QString problem;
    const QByteArray bytes = writeBvh(content, options.posed, &problem, warnings);
    if (bytes.isEmpty()) {
        if (error)
            *error = {path, {}, -1, problem};
        return false;
    }
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly) || file.write(bytes) != bytes.size() || !file.commit()) {
        if (error)
            *error = {path,
                      {},
                      -1,
                      QCoreApplication::translate("BvhFormat", "cannot write the file: %1")
                          .arg(file.errorString())};
        return false;
    }
    return true;
}

void registerBvhFormats(std::vector<std::unique_ptr<FileFormat>> &formats)
{
    formats.push_back(std::make_unique<BvhFormat>());
}

} // namespace marionette
