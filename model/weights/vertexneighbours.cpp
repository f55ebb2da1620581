#include "vertexneighbours.h"

#include "model/meshproperties.h"

namespace marionette {

VertexNeighbours VertexNeighbours::build(const Mesh &mesh)
{
    VertexNeighbours result;
    const int all = int(mesh.n_vertices());
    const int sources = std::min(meshprops::sourceVertexCount(mesh), all);
    const std::span<const int> sourceOf = meshprops::sourceVertex(mesh);
    auto source = [&](int v) {
        const int s = v >= sources && size_t(v) < sourceOf.size() ? sourceOf[v] : v;
        return s >= 0 && s < sources ? s : -1;
    };
    // Two passes over OpenMesh's circulators: count each source vertex's entries, then fill.
    result.m_offsets.assign(sources + 1, 0);
    result.m_faceCount.assign(sources, 0);
    for (const auto vh : mesh.vertices()) {
        const int s = source(vh.idx());
        if (s < 0)
            continue;
        for (const auto heh : mesh.voh_range(vh)) {
            if (!heh.is_boundary())
                ++result.m_faceCount[s];
            if (source(heh.to().idx()) >= 0 && source(heh.to().idx()) != s)
                ++result.m_offsets[s + 1];
        }
    }
    for (int s = 0; s < sources; ++s)
        result.m_offsets[s + 1] += result.m_offsets[s];
    result.m_neighbours.resize(result.m_offsets[sources]);
    result.m_edgeFaces.resize(result.m_offsets[sources]);
    std::vector<int> cursor(result.m_offsets.begin(), result.m_offsets.end() - 1);
    for (const auto vh : mesh.vertices()) {
        const int s = source(vh.idx());
        if (s < 0)
            continue;
        for (const auto heh : mesh.voh_range(vh)) {
            const int u = source(heh.to().idx());
            if (u < 0 || u == s)
                continue;
            const int faces = int(!heh.is_boundary()) + int(!heh.opp().is_boundary());
            result.m_neighbours[cursor[s]] = u;
            result.m_edgeFaces[cursor[s]] = std::uint8_t(faces);
            ++cursor[s];
        }
    }
    return result;
}

} // namespace marionette
