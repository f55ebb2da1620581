#pragma once

#include "fileformat.h"

namespace marionette {

/// BVH motion capture (.bvh), export only: the skeleton and its keyframes, no mesh (bvhwriter.h).
class BvhFormat : public FileFormat
{
public:
    QString id() const override { return QStringLiteral("bvh"); }
    QString displayName() const override;
    QStringList extensions() const override { return {QStringLiteral("bvh")}; }
    Capabilities capabilities() const override { return Write | Skeleton | Motion | NoMesh; }

    /// Not readable: always fails with a message.
    bool read(const QString &path, DocumentContent *out, IoError *error, QStringList *warnings,
              const ReadOptions &options = {}) const override;
    bool write(const QString &path, const DocumentContent &content, const WriteOptions &options,
               IoError *error, QStringList *warnings) const override;
};

} // namespace marionette
