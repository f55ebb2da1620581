#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace marionette {

/// Which triangles of the viewport mesh may be drawn one-sided.
///
/// A closed surface (every edge shared by exactly two of its triangles, in opposite directions)
/// shows only one side of each triangle from outside it: the side its winding faces outward.
/// Rasterising the other side costs as much as drawing it, and on a software renderer
/// (llvmpipe) the per-triangle cost is what sets the frame time: culling it made a paint-stroke
/// frame of a 65,534-triangle rig 7 ms faster (marionette-viewport-bench). Open parts (a cape,
/// a neck hole, an eye with its back missing) and non-manifold ones stay two-sided, so nothing
/// a user can see from outside changes. From inside a closed part (a camera pushed into the
/// head) its surface is not drawn, as in any modeller with back-face culling.
///
/// Vertices at the same position count as one: MilkShape and most exporters split a vertex
/// along texture seams and hard edges, and the surface is still closed.
///
/// The edge bookkeeping is a sort of edge keys rather than OpenMesh: the viewport gets flat
/// arrays (the posed soup), not the document's mesh, and seams are welded by position here.
class ClosedSurfaces
{
public:
    enum class Culling : std::uint8_t {
        None,  ///< two-sided (open, non-manifold, flat or degenerate)
        Back,  ///< closed, wound counter-clockwise seen from outside: cull back faces
        Front, ///< closed, wound inside out: cull front faces
    };

    /// Reads the topology: `positions` are xyz floats per vertex, `triangles` three vertex
    /// indices each (all below positions.size() / 3).
    void analyse(std::span<const float> positions, std::span<const std::uint32_t> triangles);
    /// The same topology at new positions: re-derives each closed part's outward side (a mirror
    /// or a negative scale turns a surface inside out). True when some triangle changed culling.
    bool reorient(std::span<const float> positions, std::span<const std::uint32_t> triangles);

    /// One entry per triangle of the last analyse().
    std::span<const Culling> culling() const { return m_culling; }

private:
    static constexpr std::uint32_t kOpen = 0xffffffffu;

    std::vector<std::uint32_t> m_component; // per triangle: closed part, or kOpen
    std::size_t m_componentCount = 0;
    std::vector<Culling> m_culling; // per triangle
};

} // namespace marionette
