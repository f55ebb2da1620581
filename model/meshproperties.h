#pragma once

#include "mesh.h"
#include "skininfluences.h"

#include <cstdint>
#include <span>

namespace marionette {

/// Named OpenMesh properties the document keeps on its mesh, and typed access to them.
/// Each accessor returns a span over the property's contiguous storage (one entry per vertex or
/// face); the mutable ones create the property (zero-initialised) when it is missing, the const
/// ones return an empty span then. Spans are invalidated by adding elements and by
/// garbage_collection(), so never keep them.
namespace meshprops {

inline constexpr const char *kWeights = "marionette:weights";            // SkinInfluences / vertex
inline constexpr const char *kSourceVertex = "marionette:source_vertex"; // int / vertex
inline constexpr const char *kVertexFlags = "marionette:ms3d_flags";     // uint8 / vertex
inline constexpr const char *kFaceGroup = "marionette:group";            // int / face
inline constexpr const char *kFaceFlags = "marionette:ms3d_face_flags";  // uint16 / face
inline constexpr const char *kSmoothingGroup = "marionette:smoothing";   // uint8 / face
inline constexpr const char *kSourceVertexCount = "marionette:source_vertex_count"; // int / mesh
inline constexpr const char *kStoredMs3dWeights = "marionette:ms3d_weights"; // StoredMs3dWeights

/// The weight bytes of one vertex exactly as an MS3D file stored them (the vertex record's
/// boneId, the vertex extra record's bone ids and percents). MilkShape writes the same weights in
/// several ways (a single bone as (0,0,0) or (100,0,0), percents summing to 99, ids on unused
/// slots): saving writes these bytes again as long as they still decode to the vertex's
/// weights, so an unchanged file is written back byte for byte (see ms3dconversion.cpp).
struct StoredMs3dWeights
{
    std::int8_t boneId = -1;
    std::int8_t boneIds[3] = {-1, -1, -1};
    std::uint8_t weights[3] = {0, 0, 0};
    std::uint8_t present = 0; ///< 0: nothing stored for this vertex
};

std::span<SkinInfluences> weights(Mesh &mesh);
std::span<const SkinInfluences> weights(const Mesh &mesh);

/// For each vertex the index of the source (file) vertex it stands for: itself for vertices
/// 0..sourceVertexCount-1, the original for the duplicates MeshBuilder made so that faces OpenMesh
/// rejects (complex edges) are kept. Duplicates always mirror their source's data.
std::span<int> sourceVertex(Mesh &mesh);
std::span<const int> sourceVertex(const Mesh &mesh);
/// Vertices that stand for file vertices (the rest are duplicates); n_vertices() if never set.
int sourceVertexCount(const Mesh &mesh);
void setSourceVertexCount(Mesh &mesh, int count);

std::span<StoredMs3dWeights> storedMs3dWeights(Mesh &mesh);
std::span<const StoredMs3dWeights> storedMs3dWeights(const Mesh &mesh);

std::span<std::uint8_t> vertexFlags(Mesh &mesh);
std::span<const std::uint8_t> vertexFlags(const Mesh &mesh);
std::span<int> faceGroup(Mesh &mesh);
std::span<const int> faceGroup(const Mesh &mesh);
std::span<std::uint16_t> faceFlags(Mesh &mesh);
std::span<const std::uint16_t> faceFlags(const Mesh &mesh);
std::span<std::uint8_t> smoothingGroup(Mesh &mesh);
std::span<const std::uint8_t> smoothingGroup(const Mesh &mesh);

} // namespace meshprops
} // namespace marionette
