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
