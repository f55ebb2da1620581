#include "jsonutil.h"

#include <QCoreApplication>
#include <QFile>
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
    QFile file(path);
    if (!file.exists()) {
        *error = Text::tr("no such file");
        return false;
    }
    if (!file.open(QIODevice::ReadOnly)) {
        *error = Text::tr("cannot read: %1").arg(file.errorString());
        return false;
    }
    const QByteArray bytes = file.readAll();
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
