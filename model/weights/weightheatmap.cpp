#include "weightheatmap.h"

#include "model/meshproperties.h"

#include <algorithm>
#include <cmath>

namespace marionette {

std::uint32_t WeightHeatMap::packRgba8(float r, float g, float b, float a)
{
    auto byte = [](float v) {
        return static_cast<std::uint32_t>(std::clamp(v, 0.0f, 1.0f) * 255.0f + 0.5f);
    };
    return byte(r) | (byte(g) << 8) | (byte(b) << 16) | (byte(a) << 24);
}

std::uint32_t WeightHeatMap::weightColor(float weight)
{
    const float w = std::isnan(weight) ? 0.0f : std::clamp(weight, 0.0f, 1.0f);
    // Four linear quarters: blue → cyan → green → yellow → red.
    if (w <= 0.25f)
        return packRgba8(0.0f, w * 4.0f, 1.0f);
    if (w <= 0.5f)
        return packRgba8(0.0f, 1.0f, 1.0f - (w - 0.25f) * 4.0f);
    if (w <= 0.75f)
        return packRgba8((w - 0.5f) * 4.0f, 1.0f, 0.0f);
    return packRgba8(1.0f, 1.0f - (w - 0.75f) * 4.0f, 0.0f);
}

std::uint32_t WeightHeatMap::unweightedColor()
{
    return packRgba8(1.0f, 0.0f, 1.0f);
}

std::uint32_t WeightHeatMap::influenceCountColor(int count)
{
    switch (count) {
    case 1:
        return weightColor(0.0f);
    case 2:
        return weightColor(0.5f);
    case 3:
        return weightColor(0.75f);
    case 4:
        return weightColor(1.0f);
    default:
        return unweightedColor();
    }
}

std::uint32_t WeightHeatMap::colorOf(const SkinInfluences &influences, Mode mode, JointId joint)
{
    const int count = influences.count();
    if (mode == Mode::InfluenceCount)
        return influenceCountColor(count);
    if (count == 0)
        return unweightedColor();
    return weightColor(influences.weightOf(joint));
}

void WeightHeatMap::rebuild(const Mesh &mesh, Mode mode, JointId joint)
{
    m_mode = mode;
    m_joint = joint;
    const int all = int(mesh.n_vertices());
    const int sources = std::min(meshprops::sourceVertexCount(mesh), all);
    const std::span<const SkinInfluences> weights = meshprops::weights(mesh);
    m_colors.resize(all);
    for (int v = 0; v < all; ++v)
        m_colors[v] =
            colorOf(size_t(v) < weights.size() ? weights[v] : SkinInfluences{}, mode, joint);
    // Duplicates by source vertex, so an update recolours them with their source.
    const std::span<const int> sourceOf = meshprops::sourceVertex(mesh);
    m_duplicateOffsets.assign(sources + 1, 0);
    m_duplicates.clear();
    for (int v = sources; v < all && size_t(v) < sourceOf.size(); ++v)
        if (sourceOf[v] >= 0 && sourceOf[v] < sources)
            ++m_duplicateOffsets[sourceOf[v] + 1];
    for (int s = 0; s < sources; ++s)
        m_duplicateOffsets[s + 1] += m_duplicateOffsets[s];
    m_duplicates.resize(m_duplicateOffsets[sources]);
    std::vector<int> cursor(m_duplicateOffsets.begin(), m_duplicateOffsets.end() - 1);
    for (int v = sources; v < all && size_t(v) < sourceOf.size(); ++v)
        if (sourceOf[v] >= 0 && sourceOf[v] < sources)
            m_duplicates[cursor[sourceOf[v]]++] = v;
}

void WeightHeatMap::setColor(int source, std::uint32_t color)
{
    if (source < 0 || size_t(source) >= m_colors.size())
        return;
    m_colors[source] = color;
    if (size_t(source) + 1 >= m_duplicateOffsets.size())
        return;
    for (int k = m_duplicateOffsets[source]; k < m_duplicateOffsets[source + 1]; ++k)
        m_colors[m_duplicates[k]] = color;
}

void WeightHeatMap::update(const WeightEdit &edit)
{
    update(edit.vertices, edit.weights);
}

void WeightHeatMap::update(std::span<const int> vertices, std::span<const SkinInfluences> weights)
{
    const size_t n = std::min(vertices.size(), weights.size());
    for (size_t i = 0; i < n; ++i)
        setColor(vertices[i], colorOf(weights[i], m_mode, m_joint));
}

} // namespace marionette
