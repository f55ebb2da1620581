#include "jsonutil.h"

#include "model/io/regularfile.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <QJsonArray>
#include <QSaveFile>

namespace jsonutil {

namespace {

class Text
{
    Q_DECLARE_TR_FUNCTIONS(JsonFile)
};

} // namespace

bool readFile(const QString &path, QJsonDocument *document, QString *error)
{
    if (!QFileInfo::exists(path)) {
        *error = Text::tr("no such file");
        return false;
    }
    // A folder, device or pipe is refused before it is opened; the bytes read are bounded by
    // the file's size (a skeleton, pose or DH table is a few kB; 64 MiB is far beyond any).
    QByteArray bytes;
    if (!marionette::readRegularFile(path, qint64(64) << 20, &bytes, error))
        return false;
    QJsonParseError parseError;
    *document = QJsonDocument::fromJson(bytes, &parseError);
    if (parseError.error != QJsonParseError::NoError) {
        *error = Text::tr("malformed JSON at byte %1: %2")
                     .arg(parseError.offset)
                     .arg(parseError.errorString());
        return false;
    }
    return true;
}

bool writeFile(const QString &path, const QJsonDocument &document, QString *error)
{
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly)) {
        *error = Text::tr("cannot create the file: %1").arg(file.errorString());
        return false;
    }
    file.write(document.toJson(QJsonDocument::Indented));
    if (!file.commit()) {
        *error = Text::tr("writing failed: %1").arg(file.errorString());
        return false;
    }
    return true;
}

bool readVector3(const QJsonValue &value, Eigen::Vector3d *out)
{
    if (!value.isArray())
        return false;
    const QJsonArray a = value.toArray();
    if (a.size() != 3)
        return false;
    for (int i = 0; i < 3; ++i) {
        if (!a[i].isDouble())
            return false;
        (*out)[i] = a[i].toDouble();
    }
    return true;
}

} // namespace jsonutil
