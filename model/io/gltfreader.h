#pragma once

#include "ioerror.h"

#include <QByteArray>
#include <QString>
#include <QStringList>

namespace marionette {

struct DocumentContent;

/// What readGltf() may do beyond parsing the bytes.
struct GltfReadOptions
{
    /// .gltf: read the buffer files it refers to (relative to its folder). Off: only buffers
    /// embedded as data URIs (or the .glb's own) are there.
    bool externalFiles = true;
    /// Read the file as one from another tool, ignoring Marionette's project data.
    bool ignoreProjectData = false;
};

/// glTF 2.0 bytes (.glb, or .gltf JSON) → document content. A file Marionette wrote comes back
/// exactly as it was saved (see GltfProjectData); any other becomes a document as
/// importGltfScene() describes. What MS3D could not hold (more than 65,534 vertices or
/// triangles, names over 31 Latin-1 characters, ...) is reported as a warning. Every count,
/// index and offset is checked: a damaged or hostile file gives an error naming `path` and the
/// problem, and `*out` is untouched.
bool readGltf(const QByteArray &bytes, const QString &path, const GltfReadOptions &options,
              DocumentContent *out, IoError *error, QStringList *warnings);

/// Warnings for what of `content` an MS3D file cannot hold (its vertex, triangle, joint,
/// group and material limits, 31-character Latin-1 names).
QStringList ms3dLimitWarnings(const DocumentContent &content);

} // namespace marionette
