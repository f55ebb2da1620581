#pragma once

// The Weights menu (issue 7 §6): one-shot tools over a set of vertices (the selection, or
// allSourceVertices() for everything). Each reads the mesh's weights and RETURNS the new weights
// of the vertices it changes, already on whole percents with the locked joints kept
// (quantisedKeepingLocks()), so what the editor previews is what the command stores; wrap the
// result in one makeSetWeightsCommand() (one undo step). Selections may name duplicate corner
// vertices: they stand for their source vertex (sourceVerticesOf()). Bad parameters give an
// empty edit and a translated reason in *error.

#include "weightedit.h"

#include "model/jointid.h"
#include "model/mesh.h"

#include <QSet>
#include <QString>

#include <span>

namespace marionette {

class MirrorVertexMap;
class Rig;
class VertexNeighbours;

/// Normalize All: every vertex's weights sum to 1 again (the locked joints keep theirs, the
/// others are rescaled); influences on joints the rig does not have are dropped.
WeightEdit normalizeAllWeights(const Mesh &mesh, const Rig &rig, std::span<const int> vertices,
                               const QSet<JointId> &locked = {});

/// Limit Total: at most `maxInfluences` (1..4) influences per vertex; the smallest unlocked ones
/// go and the rest is renormalised.
WeightEdit limitTotalWeights(const Mesh &mesh, const Rig &rig, std::span<const int> vertices,
                             int maxInfluences, const QSet<JointId> &locked = {},
                             QString *error = nullptr);

/// Clean: drops unlocked influences at or below `threshold` (0..1) and renormalises. A weighted
/// vertex is never left empty: when all its unlocked influences are at or below the threshold,
/// the strongest one stays (cleanInfluences()).
WeightEdit cleanWeights(const Mesh &mesh, const Rig &rig, std::span<const int> vertices,
                        float threshold, const QSet<JointId> &locked = {},
                        QString *error = nullptr);

/// Quantize: weights on whole percents summing to 100 (largest remainder; locked joints keep
/// their percent).
WeightEdit quantizeWeights(const Mesh &mesh, const Rig &rig, std::span<const int> vertices,
                           const QSet<JointId> &locked = {});

/// Which side Mirror Weights copies from (left is +x).
enum class MirrorDirection { LeftToRight, RightToLeft };

/// Mirror Weights: for every mirror pair with a vertex in `vertices`, the vertex on the target
/// side gets the weights of its partner with each l_/r_ joint swapped for its partner (centre
/// joints stay); a centre vertex gets the average of its weights and their mirror image. Vertices
/// without a partner are listed in `skipped`. `mirror` must be built from this mesh.
WeightEdit mirrorWeights(const Mesh &mesh, const Rig &rig, const MirrorVertexMap &mirror,
                         std::span<const int> vertices, MirrorDirection direction,
                         QString *error = nullptr);

/// Smooth Weights: `passes` (1..1000) of w ← (1 - factor)·w + factor·(average over the edge
/// neighbours, OpenMesh's vertex-vertex ring), factor in (0, 1], on the unlocked joints; locked
/// joints keep their weights, at most four influences stay (the smallest unlocked go). Only the
/// given vertices change (their neighbours outside still count); unweighted vertices stay
/// unweighted and unweighted neighbours are left out of the average. `neighbours` is built when
/// not given.
WeightEdit smoothWeights(const Mesh &mesh, const Rig &rig, std::span<const int> vertices,
                         int passes, float factor = 0.5f, const QSet<JointId> &locked = {},
                         const VertexNeighbours *neighbours = nullptr, QString *error = nullptr);

} // namespace marionette
