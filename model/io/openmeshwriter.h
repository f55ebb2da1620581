#pragma once

#include "fileformat.h"

namespace marionette {

/// The write half of OpenMeshFormat: the rest or posed (DeformedMesh) mesh through an OpenMesh
/// writer into a QSaveFile, so a failed write leaves the previous file as it was.
/// What each format gets:
/// * obj: positions, vertex normals, per-corner texture coordinates (vt), triangles.
/// * ply: binary little-endian; positions, vertex normals, one texture coordinate per vertex.
/// * off: ASCII; positions, vertex normals, one texture coordinate per vertex.
/// * stl: binary; triangles with facet normals (the format holds nothing else).
/// * om: OpenMesh's topology (non-manifold duplicates included, their mapping kept in a
///   property), vertex normals, per-corner texture coordinates.
/// Per-corner normals are not written: OpenMesh's writers only store vertex normals.
class OpenMeshWriter
{
public:
    static bool write(const QString &path, const QString &format, const DocumentContent &content,
                      const WriteOptions &options, IoError *error, QStringList *warnings);
};

} // namespace marionette
