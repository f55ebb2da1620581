#pragma once

#include "gltfnodes.h"
#include "tinygltf.h"

#include <QString>
#include <QStringList>

namespace marionette {

struct DocumentContent;

/// A glTF made by any tool → document content: the triangles of every mesh in the scene (meshes
/// without a skin placed by their node transforms), vertices welded where position and weights
/// are equal (glTF splits them where normals or UVs differ; the document keeps those per
/// corner), one group per primitive; the first skin used as the rig (joints parents-first, rest
/// pose from the inverse bind matrices, scale removed); weights from every JOINTS_n/WEIGHTS_n
/// set, the 4 strongest kept and renormalised; materials; the first animation as MS3D keys
/// (relative to the rest pose). Node extras Marionette writes (H-Anim names, joint types, DOF
/// limits) are read back; other joints named like H-Anim joints get that H-Anim name.
/// `*out` is untouched on failure.
bool importGltfScene(const tinygltf::Model &model, const GltfNodeGraph &graph, DocumentContent *out,
                     QString *problem, QStringList *warnings);

} // namespace marionette
