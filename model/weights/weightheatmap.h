#pragma once

#include "weightedit.h"

#include "model/jointid.h"
#include "model/mesh.h"

#include <cstdint>
#include <span>
#include <vector>

namespace marionette {

/// Per-vertex colours showing skin weights, in the viewport's RGBA8 layout (red in the low byte,
/// then green, blue, alpha: the packing of editor/viewport/geometryentity.h packColor(), which
/// MeshEntity::setVertexColors() takes; the model cannot include the editor, so packRgba8() is
/// this layer's copy of it). One colour per mesh vertex, duplicates included.
class WeightHeatMap
{
public:
    enum class Mode {
        /// The weight of one joint: blue 0 → cyan → green → yellow → red 1, as Blender draws
        /// weights; vertices with no weight at all in unweightedColor().
        JointWeight,
        /// How many joints influence each vertex (influenceCountColor()).
        InfluenceCount,
    };

    /// 0..1 floats to RGBA8 exactly as packColor() does (clamped, rounded to nearest).
    static std::uint32_t packRgba8(float r, float g, float b, float a = 1.0f);
    /// Heat-map colour of a weight (clamped to 0..1; NaN counts as 0).
    static std::uint32_t weightColor(float weight);
    /// Colour of a vertex without any weight (magenta: no weight of the ramp looks like it).
    static std::uint32_t unweightedColor();
    /// Colour of a vertex with `count` influences: 0 unweightedColor(), 1 blue, 2 green,
    /// 3 yellow, 4 red.
    static std::uint32_t influenceCountColor(int count);
    /// The colour `mode` gives a vertex with `influences` (`joint` for JointWeight).
    static std::uint32_t colorOf(const SkinInfluences &influences, Mode mode, JointId joint);

    /// Colours every vertex of `mesh` from its weights property.
    void rebuild(const Mesh &mesh, Mode mode, JointId joint = {});
    /// Recolours just the vertices of `edit` (source vertices with their new weights) and their
    /// duplicates: the per-dab path.
    void update(const WeightEdit &edit);
    /// The same for parallel spans.
    void update(std::span<const int> vertices, std::span<const SkinInfluences> weights);

    /// One colour per mesh vertex (empty before rebuild()).
    const std::vector<std::uint32_t> &colors() const { return m_colors; }
    Mode mode() const { return m_mode; }
    JointId joint() const { return m_joint; }

private:
    void setColor(int source, std::uint32_t color);

    Mode m_mode = Mode::JointWeight;
    JointId m_joint;
    std::vector<std::uint32_t> m_colors;
    // Duplicates of each source vertex, compressed rows (most meshes have none).
    std::vector<int> m_duplicateOffsets;
    std::vector<int> m_duplicates;
};

} // namespace marionette
