#pragma once

#include "model/mesh.h"

#include <cstdint>
#include <span>
#include <vector>

namespace marionette {

/// The edge neighbours of every source vertex (meshprops::sourceVertex: the duplicates made for
/// complex edges add their faces and neighbours to the vertex they copy), in compressed rows.
/// Each neighbour carries how many faces share its edge with the vertex (1 on a border, 2
/// inside), and each vertex its face count, so that "the average over the corners of the faces
/// around a vertex" (Blender's blur) is faceCount·w(v) + Σ faces(u)·w(u) over 3·faceCount.
/// Built once per topology with OpenMesh's outgoing-halfedge circulator; read-only afterwards.
class VertexNeighbours
{
public:
    static VertexNeighbours build(const Mesh &mesh);

    /// Source vertices (the first meshprops::sourceVertexCount() mesh vertices).
    int vertexCount() const { return int(m_faceCount.size()); }
    /// Neighbours of source vertex `v` (source indices; one entry per edge, so a vertex reached
    /// through a duplicate can appear twice).
    std::span<const int> neighbours(int v) const
    {
        return {m_neighbours.data() + m_offsets[v], m_neighbours.data() + m_offsets[v + 1]};
    }
    /// For each entry of neighbours(v): the faces on that edge (1 or 2).
    std::span<const std::uint8_t> edgeFaces(int v) const
    {
        return {m_edgeFaces.data() + m_offsets[v], m_edgeFaces.data() + m_offsets[v + 1]};
    }
    /// Faces around source vertex `v`.
    int faceCount(int v) const { return m_faceCount[v]; }

private:
    std::vector<int> m_offsets; // vertexCount() + 1
    std::vector<int> m_neighbours;
    std::vector<std::uint8_t> m_edgeFaces;
    std::vector<int> m_faceCount;
};

} // namespace marionette
