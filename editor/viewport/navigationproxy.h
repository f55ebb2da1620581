#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace marionette {

/// A coarse version of a big mesh for drawing while the camera moves: vertex clustering on a
/// uniform grid (each occupied cell keeps one of its original vertices, triangles that collapse
/// are dropped, duplicates removed), refined until it has at most about `targetTriangles`.
/// The result indexes the *original* vertices, so it draws from the same (skinned) position
/// buffer as the full mesh and follows every pose change for free.
///
/// Written here rather than taken from OpenMesh: OpenMesh's Decimater (quadric collapses) also
/// keeps original vertices but took 16 s of CPU to bring a 1M-triangle mesh to 100k on this
/// machine; clustering takes well under a second, and a navigation proxy needs no better.
std::vector<std::uint32_t> clusteredTriangles(std::span<const float> positions,
                                              std::span<const std::uint32_t> triangles,
                                              std::size_t targetTriangles);

} // namespace marionette
