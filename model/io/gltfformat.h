#pragma once

#include "fileformat.h"

namespace marionette {

/// glTF 2.0, binary (.glb) or JSON + buffer file (.gltf): a whole project (see gltfwriter.h and
/// gltfreader.h), readable by game engines, three.js and Blender. docs/interchange.md.
class GltfFormat : public FileFormat
{
public:
    explicit GltfFormat(bool binary) : m_binary(binary) {}

    QString id() const override
    {
        return m_binary ? QStringLiteral("glb") : QStringLiteral("gltf");
    }
    QString displayName() const override;
    QStringList extensions() const override
    {
        return {m_binary ? QStringLiteral("glb") : QStringLiteral("gltf")};
    }
    Capabilities capabilities() const override
    {
        return Read | Write | Project | Skeleton | Motion;
    }

    bool read(const QString &path, DocumentContent *out, IoError *error, QStringList *warnings,
              const ReadOptions &options = {}) const override;
    bool write(const QString &path, const DocumentContent &content, const WriteOptions &options,
               IoError *error, QStringList *warnings) const override;

private:
    bool m_binary;
};

} // namespace marionette
