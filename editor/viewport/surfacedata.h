#pragma once

#include "texturedsurface.h"

#include <QImage>
#include <QString>

#include <cstdint>
#include <vector>

namespace marionette {

struct DocumentContent;
class TextureCache;

/// What the textured shading mode draws of a document, in the drawn (triangle soup) order: the
/// corner UVs, one image per material, and one part per group.
struct SurfaceData
{
    /// Two floats (u, t) per corner, three corners per face.
    std::vector<float> uvs;
    /// Per material: its texture (with its alpha map as alpha), null when it has none or it
    /// could not be read (the material's colour shows then).
    std::vector<QImage> images;
    /// One per group, then one for the faces outside every group (clay); hidden groups empty.
    std::vector<SurfacePart> parts;
    /// Faces drawn (the soup's triangles).
    std::size_t faces = 0;
};

/// One flag per face (1: in a group with the MS3D hidden flag), empty when none is hidden.
std::vector<std::uint8_t> hiddenFaces(const DocumentContent &content);

/// Builds the textured mode's data; textures are found and decoded through `textures` (relative
/// to `projectPath`), which keeps each problem to report once.
SurfaceData buildSurfaceData(const DocumentContent &content, const QString &projectPath,
                             TextureCache &textures);

} // namespace marionette
