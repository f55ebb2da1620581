#pragma once

#include <Eigen/Core>

#include <QJsonDocument>
#include <QJsonValue>
#include <QString>

/// Small JSON reading helpers (Qt Core only) shared by the SKEL/POSE/DH readers.
namespace jsonutil {

/// Reads and parses a JSON file. On failure false, with a translated `error` saying why (not
/// naming the file: callers prefix it): missing, unreadable, or malformed at byte N.
bool readFile(const QString &path, QJsonDocument *document, QString *error);

/// Writes `document` (indented) atomically (QSaveFile): on failure false with a translated
/// `error` (not naming the file) and no partial file.
bool writeFile(const QString &path, const QJsonDocument &document, QString *error);

/// `value` as a vector of exactly three numbers; false if it is not one.
bool readVector3(const QJsonValue &value, Eigen::Vector3d *out);

} // namespace jsonutil
