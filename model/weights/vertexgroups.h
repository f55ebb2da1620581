#pragma once

// MilkShape-style vertex groups on the active joint (issue 7 §3): assign, remove, select
// assigned, and the per-joint counts the outliner shows. Edits RETURN new weights (on whole
// percents, see weighttools.h) for one makeSetWeightsCommand().

#include "weightedit.h"

#include "model/jointid.h"
#include "model/mesh.h"

#include <QHash>
#include <QString>

#include <span>
#include <vector>

namespace marionette {

class Rig;

/// Assign: `weight` 1 makes each vertex belong to `joint` alone; a partial weight (0, 1) gives
/// `joint` that weight and scales the vertex's other joints to share the rest in proportion (a
/// vertex with no other joint, or an unweighted one, gets `joint` at 100 %). A fifth joint
/// pushes out the smallest. Refused for an unknown joint or a weight outside (0, 1].
WeightEdit assignToJoint(const Mesh &mesh, const Rig &rig, std::span<const int> vertices,
                         JointId joint, float weight = 1.0f, QString *error = nullptr);

/// Remove: takes `joint` out of each vertex and renormalises the others; a vertex left with no
/// joint becomes unweighted.
WeightEdit removeFromJoint(const Mesh &mesh, const Rig &rig, std::span<const int> vertices,
                           JointId joint, QString *error = nullptr);

/// Select Assigned / select by joint: every mesh vertex (duplicates included, they carry their
/// source's weights) whose weight on `joint` is above `threshold`, ascending.
std::vector<int> verticesOfJoint(const Mesh &mesh, JointId joint, float threshold = 0.0f);

/// For the outliner: how many source vertices each joint influences (any weight > 0).
QHash<JointId, int> jointVertexCounts(const Mesh &mesh);

} // namespace marionette
