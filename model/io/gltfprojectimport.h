#pragma once

#include "gltfprojectdata.h"
#include "tinygltf.h"

#include <QString>
#include <QStringList>

namespace marionette {

struct DocumentContent;

/// A glTF written by Marionette → the exact document it was written from, from the glTF data
/// and its project data. False with the reason when the two do not agree (the file was edited
/// by another tool): the caller then reads it as any glTF. `*out` is untouched on failure.
bool importGltfProject(const tinygltf::Model &model, const GltfProjectData &data,
                       DocumentContent *out, QString *problem, QStringList *warnings);

} // namespace marionette
