#pragma once

#include "fileformat.h"

namespace marionette {

/// Mesh formats read and written through OpenMesh::IO: "obj" (Wavefront), "off", "ply"
/// (Stanford), "stl" and "om" (OpenMesh's own). Reading gives one mesh group named after the
/// file, a default material and no rig; polygons are triangulated (ear clipping), faces
/// OpenMesh cannot hold on shared vertices are kept with duplicated corners (counted in a
/// warning, mapped back by meshprops::sourceVertex), faces with fewer than three distinct
/// corners are skipped (counted in a warning). Writing stores the rest mesh or, with
/// WriteOptions::posed, the skinned mesh in the preview pose, atomically (QSaveFile), with the
/// duplicates mapped back to their file vertices; OM keeps OpenMesh's topology (duplicates
/// included) and records the mapping in a property so that Marionette reads it back exactly.
/// What each format stores: see capabilities notes in openmeshformat.cpp.
class OpenMeshFormat : public FileFormat
{
public:
    /// `id` is one of "obj", "off", "ply", "stl", "om".
    explicit OpenMeshFormat(const QString &id);

    QString id() const override { return m_id; }
    QString displayName() const override;
    QStringList extensions() const override;
    Capabilities capabilities() const override { return Read | Write; }

    bool read(const QString &path, DocumentContent *out, IoError *error, QStringList *warnings,
              const ReadOptions &options = {}) const override;
    bool write(const QString &path, const DocumentContent &content, const WriteOptions &options,
               IoError *error, QStringList *warnings) const override;

private:
    QString m_id;
};

} // namespace marionette
