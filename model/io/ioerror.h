#pragma once

#include <QCoreApplication>
#include <QString>

namespace marionette {

/// Why reading or writing a file failed: the file, the part of it (an MS3D section such as
/// "triangles" or "vertex extra"), the byte offset where the problem was found (-1 if none) and
/// the reason, all ready for a dialog or a CLI message.
struct IoError
{
    QString file;
    QString section;
    qint64 offset = -1;
    QString reason;

    bool isSet() const { return !reason.isEmpty(); }

    /// One line: "FILE: SECTION at byte OFFSET: REASON" (parts that are empty are left out).
    QString message() const
    {
        QString where = section;
        if (offset >= 0)
            where = where.isEmpty()
                        ? QCoreApplication::translate("IoError", "at byte %1").arg(offset)
                        : QCoreApplication::translate("IoError", "%1 at byte %2")
                              .arg(section)
                              .arg(offset);
        if (file.isEmpty())
            return where.isEmpty() ? reason : QStringLiteral("%1: %2").arg(where, reason);
        if (where.isEmpty())
            return QStringLiteral("%1: %2").arg(file, reason);
        return QStringLiteral("%1: %2: %3").arg(file, where, reason);
    }
};

} // namespace marionette
