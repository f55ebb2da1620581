#pragma once

#include <QString>

#include <atomic>
#include <functional>
#include <utility>
#include <vector>

namespace marionette {

class AutoWeightsBones;
class AutoWeightsRays;
struct AutoWeightsSurface;

/// What the envelope and bone-heat methods read: the surface, the bones, the ray tests, which
/// islands to weigh, and the threads, progress and cancel flag of the run.
struct AutoWeightsContext
{
    const AutoWeightsSurface *surface = nullptr;
    const AutoWeightsBones *bones = nullptr;
    const AutoWeightsRays *rays = nullptr;
    /// Per island: compute it (an island holding no vertex to weigh is skipped).
    std::vector<char> islandWanted;
    int threads = 1;
    /// Progress of this stage, 0..1, called on the calling thread; may be empty.
    std::function<void(double)> progress;
    const std::atomic<bool> *cancel = nullptr;

    bool cancelled() const { return cancel && cancel->load(std::memory_order_relaxed); }
};

/// An island whose vertices see no bone (a loose part with no bone inside it): it is bound
/// rigidly to the joint whose bone comes nearest to it.
struct AutoWeightsFallbackIsland
{
    int island = -1;
    int vertexCount = 0;
    int joint = -1; ///< rig index
};

/// The raw result of a method, before the four-influence limit and the rounding to percents:
/// for every joint (rig index) the vertices it influences and how much (the values of a vertex
/// add up to 1 over all joints, up to the solver's precision; values below 1e-4 are left out).
struct AutoWeightsField
{
    std::vector<std::vector<std::pair<int, float>>> perJoint;
    std::vector<AutoWeightsFallbackIsland> fallbackIslands;
    /// Vertices that see no bone and took their weights from their neighbours' (heat only).
    int verticesSeeingNoBone = 0;
    /// Which sparse solver did the work (heat only), for the report.
    QString solver;
    bool cancelled = false;
    /// Translated reason when the method failed.
    QString error;
};

/// Bone heat (Baran & Popović 2007, as in Pinocchio and Blender); see boneheat.cpp.
AutoWeightsField computeBoneHeat(const AutoWeightsContext &context);
/// Envelope weights: each vertex shared among the bones nearly as near as its nearest one.
AutoWeightsField computeEnvelopeWeights(const AutoWeightsContext &context);

} // namespace marionette
