#pragma once

#include "jointtable.h"
#include "mirrorrole.h"
#include "weightbrushsettings.h"
#include "weightedit.h"

#include "model/mesh.h"
#include "model/vertexkdtree.h"

#include <Eigen/Core>

#include <memory>
#include <optional>
#include <span>
#include <vector>

namespace marionette {

class Document;
class MirrorVertexMap;
class Rig;
class SetWeightsCommand;
class VertexNeighbours;
struct DocumentContent;

/// What a stroke paints on. The mesh and rig must stay unchanged while the stroke runs (the
/// editor blocks edits during a stroke); the stroke copies what it needs from the spans.
struct WeightStrokeTarget
{
    /// Topology, source-vertex map and the weights at the stroke start (meshprops::weights).
    const Mesh *mesh = nullptr;
    const Rig *rig = nullptr;
    /// Where the brush looks for vertices: 3 floats per mesh vertex, the POSED positions
    /// (DeformedMesh::vertexPositions()) so that painting while posed hits the posed mesh; empty
    /// for the rest positions. Weights are written per vertex, so in rest space as always.
    std::span<const float> positions;
    /// Posed vertex normals in the same layout (DeformedMesh::vertexNormals()); needed only
    /// for frontFacesOnly.
    std::span<const float> normals;
    /// Caches the editor may keep between strokes (rebuilt when the topology or rest positions
    /// change); begin() builds what is missing and needed (neighbours for blur, the mirror map
    /// for x-mirror), and neighbours()/mirror() hand them back (also after end(), until the next
    /// begin()).
    std::shared_ptr<const VertexNeighbours> neighbours;
    std::shared_ptr<const MirrorVertexMap> mirror;
};

/// One weight-brush stroke (Blender's weight paint, see WeightBrushSettings): begin() on mouse
/// press, dab()/dabTo() on moves (each returns what changed, for the preview and the heat map),
/// then either result() pushed as ONE SetWeightsCommand (makeCommand()) or revert() to cancel.
/// The stroke keeps every touched vertex's stroke-start weights (for one coat per stroke, blur
/// and the revert) and its own working copy of the weights, so the preview can be written into
/// and taken out of the document freely: put revert() back before pushing the command, so that
/// the command's "before" is the stroke start. The KD-tree over the posed positions is built once
/// in begin(); a dab costs one radius query plus the touched vertices.
class WeightBrushStroke
{
public:
    WeightBrushStroke();
    ~WeightBrushStroke();
    WeightBrushStroke(const WeightBrushStroke &) = delete;
    WeightBrushStroke &operator=(const WeightBrushStroke &) = delete;

    /// Starts a stroke painting `joint`. Refused (false, reason in *error, translated) when the
    /// joint does not exist or is locked, the settings are invalid (WeightBrushSettings::
    /// validate()), the mirror joint is locked, or the positions/normals do not fit the mesh or
    /// are not finite. A stroke already running is ended first.
    bool begin(const WeightStrokeTarget &target, JointId joint, const WeightBrushSettings &settings,
               QString *error = nullptr);
    /// The same on a document's content.
    bool begin(const DocumentContent &content, std::span<const float> positions,
               std::span<const float> normals, JointId joint, const WeightBrushSettings &settings,
               QString *error = nullptr);
    bool isActive() const { return m_active; }
    /// Forgets the stroke (after its command was pushed or its preview reverted).
    void end();

    const WeightBrushSettings &settings() const { return m_settings; }
    JointId joint() const { return m_joint; }
    /// What x-mirror paints on the partner vertices: the l_/r_ partner, the joint itself when it
    /// has no side, invalid (mirror side not painted) for a sided joint without a partner or
    /// when x-mirror is off.
    JointId mirrorJoint() const { return m_mirrorJoint; }
    std::shared_ptr<const VertexNeighbours> neighbours() const { return m_neighbours; }
    std::shared_ptr<const MirrorVertexMap> mirror() const { return m_mirror; }

    /// One dab centred at `centre` (model space, on the posed mesh), seen along `viewDirection`
    /// (camera to centre; used for frontFacesOnly). Returns the vertices this dab changed and
    /// their new weights (valid until the next dab); empty for a non-finite centre, or a
    /// non-finite or zero view direction with frontFacesOnly.
    const WeightEdit &dab(const Eigen::Vector3d &centre, const Eigen::Vector3d &viewDirection);
    /// Stroke spacing: the first call dabs at `cursor`; later calls dab every
    /// settings().dabDistance() along the line from the last dab towards `cursor` (none if it is
    /// closer than that; spacedDabCentres()). Returns the union of what those dabs changed.
    const WeightEdit &dabTo(const Eigen::Vector3d &cursor, const Eigen::Vector3d &viewDirection);
    /// Centre of the last dab, if any.
    std::optional<Eigen::Vector3d> lastDab() const { return m_lastDab; }
    int dabCount() const { return m_dabCount; }

    /// The working weights of every source vertex (the preview).
    std::span<const SkinInfluences> weights() const { return m_weights; }

    /// The whole stroke: the vertices whose weights differ from the stroke start, ascending, with
    /// their final weights on whole percents with the locked joints kept
    /// (quantisedKeepingLocks()): exactly what SetWeightsCommand will store.
    WeightEdit result() const;
    /// The vertices the stroke changed, with their stroke-start weights (to take the preview
    /// out of the document).
    WeightEdit revert() const;
    /// result() as one undo step, "Paint weights" (nullptr when the stroke changed nothing).
    std::unique_ptr<SetWeightsCommand> makeCommand(Document *document) const;

private:
    struct Touched
    {
        int vertex;
        SkinInfluences start;
        float maxAlpha[2]; // strongest dab met so far: painted joint, mirror joint
    };
    struct Op
    {
        int vertex;
        float alpha[2];
        float blurTarget[2]; // blur: the neighbourhood average as the dab starts
    };

    void addOp(int vertex, int channel, float alpha);
    void applyOp(const Op &op);
    Touched &touch(int vertex);
    const SkinInfluences &startWeights(int vertex) const;
    float blurTarget(int vertex, JointId joint) const;
    MirrorRole mirrorRole(int vertex) const;

    bool m_active = false;
    WeightBrushSettings m_settings;
    JointId m_joint, m_mirrorJoint;
    JointTable m_joints;
    VertexKdTree m_tree;
    std::vector<float> m_normals;
    std::shared_ptr<const VertexNeighbours> m_neighbours;
    std::shared_ptr<const MirrorVertexMap> m_mirror;
    std::vector<SkinInfluences> m_weights;
    std::vector<int> m_touchedOf; // per source vertex: index in m_touched, or -1
    std::vector<Touched> m_touched;
    std::optional<Eigen::Vector3d> m_lastDab;
    int m_dabCount = 0;
    // Scratch reused by every dab (no allocation once warm).
    std::vector<std::pair<int, double>> m_hits;
    std::vector<Op> m_ops;
    std::vector<int> m_opOf;
    WeightEdit m_dabEdit;
    WeightEdit m_moveEdit;
    std::vector<int> m_moveSlot;
};

} // namespace marionette
