#pragma once

#include "marionetteblock.h"

#include "model/animation.h"
#include "model/material.h"
#include "model/meshgroup.h"
#include "model/ms3dmodelinfo.h"

#include <QJsonObject>
#include <QString>
#include <QStringList>

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

namespace marionette {

struct DocumentContent;
struct GltfMeshLayout;

/// Where the project data's binary arrays sit in the glTF buffer (bufferView indices; -1 when
/// the array is not written because it holds only defaults). Little-endian, tightly packed:
/// u32 per glTF vertex / triangle, u8 / u16 / u8 per file vertex / face, 8 bytes of stored MS3D
/// weights per file vertex, loose vertices as
/// (u32 index, 3 f32), normal fixes as (u32 corner, 3 f32), weights as 4 u32 ids + 4 f32 per
/// file vertex, group triangle orders as u32 lists.
struct GltfProjectArrays
{
    int vertexSource = -1;
    int faceOfTriangle = -1;
    int vertexFlags = -1;
    int faceFlags = -1;
    int smoothing = -1;
    int looseVertices = -1;
    int normalFixes = -1;
    int weights = -1;
    /// MS3D's weight bytes per file vertex as its source file stored them (8 bytes each, see
    /// meshprops::StoredMs3dWeights), so that an MS3D saved from a glTF project is the same file.
    int storedMs3dWeights = -1;
    /// The block's doubles bit for bit (JSON numbers lose -0.0): units per metre, then per
    /// joint offset, rest rotation, axis, pose (3 each) and limits (6), then per reference image
    /// centre x, y, width and opacity.
    int exactDoubles = -1;
    std::vector<int> groupTriangleOrder; ///< per document group
};

/// Where one joint's MS3D keys are: buffer views of (time, x, y, z) f32 quadruples, -1 = none.
struct GltfKeyViews
{
    std::uint32_t joint = 0;
    int rotation = -1;
    int translation = -1;
};

/// Marionette's project data in a glTF file: what the glTF structures cannot hold (or not
/// exactly) so that a document saved as glTF reads back identical (Document::fingerprint). It
/// rides in the asset's `extras.marionette`; docs/interchange.md describes it.
struct GltfProjectData
{
    static constexpr int kVersion = 1;

    struct Joint
    {
        std::uint32_t id = 0;
        std::uint32_t parent = 0;
        QString comment;
        std::array<float, 3> color{};
        bool hasColor = false;
        std::uint8_t ms3dFlags = 0;
        QString unresolvedParentName;
    };

    /// The MS3D project block's content (joint types, limits, H-Anim names, pose, exact rest
    /// transforms, reference images, template, frame, units), the same JSON as in MS3D files.
    MarionetteBlock block;
    std::vector<Joint> joints; ///< rig order = the skin's joint order
    std::vector<MeshGroup> groups;
    std::vector<Material> materials;
    /// fps, times and totals; the keys themselves are in keyViews.
    Animation animation;
    std::vector<GltfKeyViews> keyViews;
    Ms3dModelInfo ms3d;
    /// The face-group value of each glTF primitive, in order.
    std::vector<int> primitiveGroups;
    int sourceVertexCount = 0;
    int faceCount = 0;
    int gltfVertexCount = 0;
    GltfProjectArrays arrays;
};

/// The JSON object of `content`'s project data for a glTF laid out as `layout`, with its arrays
/// at `arrays`; `addView` stores the animation keys' bytes and returns their buffer view.
QJsonObject encodeGltfProjectData(const DocumentContent &content, const GltfMeshLayout &layout,
                                  const GltfProjectArrays &arrays,
                                  const std::function<int(const QByteArray &)> &addView);

/// Reads what encodeGltfProjectData() wrote. False with the reason when it is not usable (the
/// reader then reads the file as a plain glTF); recoverable damage is a warning.
bool decodeGltfProjectData(const QJsonObject &object, GltfProjectData *out, QString *problem,
                           QStringList *warnings);

} // namespace marionette
