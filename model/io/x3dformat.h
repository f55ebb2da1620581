#pragma once

#include "fileformat.h"

namespace marionette {

/// X3D 4.0 H-Anim humanoid (.x3d, XML encoding), export only: see x3dhanimwriter.h.
class X3dFormat : public FileFormat
{
public:
    QString id() const override { return QStringLiteral("x3d"); }
    QString displayName() const override;
    QStringList extensions() const override { return {QStringLiteral("x3d")}; }
    Capabilities capabilities() const override { return Write | Skeleton; }

    /// Not readable: always fails with a message.
    bool read(const QString &path, DocumentContent *out, IoError *error, QStringList *warnings,
              const ReadOptions &options = {}) const override;
    bool write(const QString &path, const DocumentContent &content, const WriteOptions &options,
               IoError *error, QStringList *warnings) const override;
};

} // namespace marionette
