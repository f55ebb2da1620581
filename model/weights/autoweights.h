#pragma once

#include "model/jointid.h"
#include "model/mesh.h"
#include "model/skininfluences.h"

#include <QString>

#include <array>
#include <atomic>
#include <functional>
#include <vector>

namespace marionette {

class Document;
class Rig;

/// How automatic weights are computed.
enum class AutoWeightsMethod {
    /// Distance to the bones with a smooth falloff (fast; no visibility).
    Envelope,
    /// Bone heat (Baran & Popović 2007, as in Pinocchio and Blender): heat diffused over the
    /// surface from the nearest visible bone.
    Heat,
};

/// Options of computeAutoWeights().
struct AutoWeightsOptions
{
    AutoWeightsMethod method = AutoWeightsMethod::Heat;
    /// Only these vertices get new weights (mesh vertex indices; a corner copy stands for its
    /// source vertex); empty: every vertex. The others keep theirs.
    std::vector<int> vertices;
    /// Only these joints get new weight; empty: every joint. What a vertex gives to the other
    /// joints stays as it is; the rest (what it gave to the chosen joints, all of it for a vertex
    /// without weights) is shared among the chosen joints in proportion to their raw weights,
    /// which are always computed with every joint's bone competing (so a chosen joint never grows
    /// into another joint's region). The limits below then apply to the whole vertex.
    std::vector<JointId> joints;
    /// Worker threads; 0: one per core.
    int threads = 0;
    /// Progress from 0 to 1, called on the calling thread; may be empty.
    std::function<void(double)> progress;
    /// Stops the work early when set (from any thread); the result is then `cancelled`.
    const std::atomic<bool> *cancel = nullptr;
};

/// A loose island that no bone's heat reaches (no bone inside it or visible from it): it was
/// bound rigidly to the joint whose bone comes nearest to it.
struct AutoWeightsIsland
{
    /// Connected piece of the mesh, numbered in the order of its lowest vertex.
    int island = -1;
    int vertexCount = 0;
    JointId joint;
};

/// What a run did, for the user.
struct AutoWeightsReport
{
    AutoWeightsMethod method = AutoWeightsMethod::Heat;
    /// Wall time of computeAutoWeights().
    double seconds = 0.0;
    /// The sparse solver (heat), empty for the envelope.
    QString solver;
    /// Islands the weighed vertices lie on.
    int islandCount = 0;
    std::vector<AutoWeightsIsland> fallbackIslands;
    /// Vertices that see no bone and took their weights from the surface around them (heat).
    int verticesSeeingNoBone = 0;
    /// Weighed vertices by number of influences: [k] vertices have k (index 0 stays 0).
    std::array<int, SkinInfluences::kMaxInfluences + 1> verticesPerInfluenceCount{};
};

/// New weights for a mesh, ready for SetWeightsCommand.
struct AutoWeightsResult
{
    bool ok = false;
    bool cancelled = false;
    /// Why it failed (translated), when !ok and !cancelled.
    QString error;
    /// Source vertices weighed, ascending.
    std::vector<int> vertices;
    /// Their new weights: 1 to 4 influences, none under 2.5 %, whole percents summing to 100
    /// (SkinInfluences::quantisedToPercent()). Never empty.
    std::vector<SkinInfluences> weights;
    AutoWeightsReport report;
};

/// Computes automatic weights of `mesh` (rest pose) for `rig` (rest pose). Every weighed vertex
/// gets at least one influence: an island no bone reaches is bound to its nearest bone and
/// listed in the report. Pure: reads its inputs and returns the result; safe to run off the GUI
/// thread on copies of the document's mesh and rig. Fails with a clear message for a rig without
/// joints or length, a mesh without vertices or with non-finite coordinates, and options naming
/// vertices or joints that do not exist. See docs/weights.md.
AutoWeightsResult computeAutoWeights(const Mesh &mesh, const Rig &rig,
                                     const AutoWeightsOptions &options = {});

/// Applies `result` to `document` as one undo step (SetWeightsCommand, "Automatic weights").
/// False with the reason in `*error` when the result failed, was cancelled, no longer fits the
/// document, or changes nothing (then `*error` is empty).
bool applyAutoWeights(Document *document, const AutoWeightsResult &result,
                      QString *error = nullptr);

/// "heat" or "envelope" (as the CLI spells them; not translated).
QString autoWeightsMethodId(AutoWeightsMethod method);

} // namespace marionette
