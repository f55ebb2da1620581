#pragma once

#include "animation.h"
#include "material.h"
#include "mesh.h"
#include "meshgroup.h"
#include "ms3dmodelinfo.h"
#include "referenceimage.h"
#include "rig.h"

#include <QString>

#include <vector>

namespace marionette {

/// Everything a rig project holds, as a plain value: what readers produce, what the Document
/// owns, what a failed load never touches (it is built on the side and swapped in on success).
struct DocumentContent
{
    /// Triangles, per-corner normals/UVs, and named per-element properties (weights, groups,
    /// MS3D flags): see mesh.h and meshproperties.h.
    Mesh mesh;
    std::vector<MeshGroup> groups;
    std::vector<Material> materials;
    Rig rig;
    Animation animation;
    std::vector<ReferenceImage> referenceImages;
    Ms3dModelInfo ms3d;

    /// H-Anim template the rig came from ("loa1", "loa2", "loa3", "paper14"), empty if none.
    QString hanimTemplate;
    /// True once the model has been placed in the H-Anim frame (metres, +Y up, faces +Z).
    bool inHanimFrame = false;
    /// Model units per metre as the user declared them (1 in the H-Anim frame).
    double unitsPerMetre = 1.0;
};

} // namespace marionette
