#pragma once

#include "mirrorrole.h"

#include "model/mesh.h"

#include <span>
#include <vector>

namespace marionette {

class VertexNeighbours;

/// How MirrorVertexMap pairs vertices.
struct MirrorVertexMapOptions
{
    /// Largest distance between a vertex's mirror image (x -> -x) and its partner, in model
    /// units; 0 or less: 1e-4 of the bounding box diagonal.
    double tolerance = 0.0;
    /// Pair what positions leave unpaired through the mesh's neighbourhoods (see build()).
    bool topologyFallback = true;
};

/// Pairs the source vertices of a mesh across the plane x = 0 (left is +x), in the rest pose: the
/// partner of v is the vertex at v's mirror image. Every pair is mutual (mirrorOf(mirrorOf(v)) ==
/// v); a centre vertex (on x = 0) is its own partner; a vertex with no partner maps to -1.
/// Built once per rest geometry and shared (read-only) by strokes and tools.
class MirrorVertexMap
{
public:
    /// Pairs the rest positions of `mesh`'s source vertices; `neighbours` (optional, built from
    /// the same mesh) enables the topology fallback.
    static MirrorVertexMap build(const Mesh &mesh, const VertexNeighbours *neighbours = nullptr,
                                 const MirrorVertexMapOptions &options = {});
    /// Pairs `positions` (3 floats per vertex). Three passes:
    /// 1. spatial: a KD-tree (VertexKdTree) finds, for each vertex, the vertices within the
    ///    tolerance of its mirror image; a vertex with exactly one such candidate that has it as
    ///    its only candidate is paired. This matches across separate shells (eyes, teeth) alike.
    /// 2. topology: a vertex still unpaired is matched with the unpaired vertex adjacent to the
    ///    partners of most of its paired neighbours (ties: the nearest to its mirror image),
    ///    accepted only when both vertices choose each other; repeated while it pairs more. This
    ///    recovers vertices moved off symmetry and splits coincident vertices (UV seams).
    /// 3. what is left with several spatial candidates (coincident duplicates without
    ///    distinguishing neighbours) is paired in index order.
    static MirrorVertexMap build(std::span<const float> positions,
                                 const VertexNeighbours *neighbours = nullptr,
                                 const MirrorVertexMapOptions &options = {});

    int vertexCount() const { return int(m_partner.size()); }
    /// Partner of source vertex `v`: itself for a centre vertex, -1 when it has none.
    int mirrorOf(int v) const { return v >= 0 && v < vertexCount() ? m_partner[v] : -1; }
    bool isCentre(int v) const { return mirrorOf(v) == v; }
    /// The side whose joints are compared as their l_/r_ partners when ties are broken
    /// (influenceedit.h): for a pair, exactly one of the two vertices (the one with the smaller
    /// x, by index when equal); false for centre and unpaired vertices.
    bool isNegativeSide(int v) const { return v >= 0 && v < vertexCount() && m_negative[v]; }
    /// The tie rule influenceedit.h applies to `v` (None when unpaired).
    MirrorRole roleOf(int v) const
    {
        return isCentre(v)         ? MirrorRole::Centre
               : isNegativeSide(v) ? MirrorRole::NegativeSide
                                   : MirrorRole::None;
    }
    std::span<const int> partners() const { return m_partner; }

    /// Vertices without a partner.
    int unpairedCount() const { return m_unpaired; }
    /// Pairs (a centre vertex counts once) found by the topology and index-order passes.
    int topologyPairs() const { return m_topologyPairs; }
    double tolerance() const { return m_tolerance; }

private:
    std::vector<int> m_partner;
    std::vector<bool> m_negative;
    int m_unpaired = 0;
    int m_topologyPairs = 0;
    double m_tolerance = 0.0;
};

} // namespace marionette
