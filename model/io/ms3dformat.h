#pragma once

#include "fileformat.h"

namespace marionette {

/// MilkShape 3D (.ms3d): Marionette's project format. Lossless for MilkShape's own data, plus
/// Marionette's data in a delimited block of the model comment (see marionetteblock.h and
/// docs/ms3d-projects.md). WriteOptions::compatible writes what every MS3D reader accepts.
class Ms3dFormat : public FileFormat
{
public:
    QString id() const override { return QStringLiteral("ms3d"); }
    QString displayName() const override;
    QStringList extensions() const override { return {QStringLiteral("ms3d")}; }
    Capabilities capabilities() const override
    {
        return Read | Write | Project | Skeleton | Motion;
    }

    bool read(const QString &path, DocumentContent *out, IoError *error, QStringList *warnings,
              const ReadOptions &options = {}) const override;
    bool write(const QString &path, const DocumentContent &content, const WriteOptions &options,
               IoError *error, QStringList *warnings) const override;
};

} // namespace marionette
