#pragma once

#include "model/io/ioerror.h"
#include "model/io/ms3dfile.h"

#include <QString>
#include <QStringList>

namespace marionette {

struct DocumentContent;

/// Raw MS3D file → document content: mesh (vertex i = file vertex i, face k = triangle k; flags,
/// smoothing groups, groups, per-corner normals and UVs), materials, rig (joint order kept when it
/// is parents-first; unknown parents become roots that remember the name), weights, keys,
/// comments, joint colours, model extras, and Marionette's own block from the model comment
/// (joint types, DOF limits, H-Anim names, pose, reference images, template, units, frame).
/// `file` must come from readMs3d() (validated). *out is untouched on failure.
bool ms3dToContent(const Ms3dFile &file, const QString &fileName, DocumentContent *out,
                   IoError *error, QStringList *warnings);

/// Document content → raw MS3D file ready for writeMs3d(). Refuses, with a message saying what
/// does not fit, a document beyond the format: too many vertices/triangles/groups/materials/
/// joints, names over 31 Latin-1 characters, weights that are not whole percents (see
/// SkinInfluences::quantisedToPercent), more vertices than MS3D indices can address.
bool contentToMs3d(const DocumentContent &content, Ms3dFile *out, QString *problem,
                   QStringList *warnings);

} // namespace marionette
