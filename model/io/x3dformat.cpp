#include "x3dformat.h"

#include "formatregistry.h"
#include "x3dhanimwriter.h"

#include <QCoreApplication>
#include <QSaveFile>

namespace marionette {

QString X3dFormat::displayName() const
{
    return QCoreApplication::translate("X3dFormat", "X3D H-Anim humanoid");
}

bool X3dFormat::read(const QString &path, DocumentContent *, IoError *error, QStringList *,
                     const ReadOptions &) const
{
    if (error)
        *error = {path,
                  {},
                  -1,
                  QCoreApplication::translate("X3dFormat", "X3D files can be exported, not read")};
    return false;
}

bool X3dFormat::write(const QString &path, const DocumentContent &content,
                      const WriteOptions &options, IoError *error, QStringList *warnings) const
{
    const QByteArray bytes = writeX3dHanim(content, options.posed, warnings);
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly) || file.write(bytes) != bytes.size() || !file.commit()) {
        if (error)
            *error = {path,
                      {},
                      -1,
                      QCoreApplication::translate("X3dFormat", "cannot write the file: %1")
                          .arg(file.errorString())};
        return false;
    }
    return true;
}

void registerX3dFormats(std::vector<std::unique_ptr<FileFormat>> &formats)
{
    formats.push_back(std::make_unique<X3dFormat>());
}

} // namespace marionette
