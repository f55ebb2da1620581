// Envelope weights: no equation, only distances. Every vertex is shared among the bones that are
// nearly as near as its nearest one: weight ∝ f(d_j / d_min) with f(1) = 1 falling smoothly to 0
// at kReach, so the middle of a limb belongs to its own bone alone and the weight crosses over
// where two bones are about as near (around a joint). Distances are Blender's surface distances
// (a bone behind the surface counts as farther); there is no visibility test, so, unlike bone
// heat, a bone may reach through a gap (the inside of a thigh, fingers).

#include "autoweightsbones.h"
#include "autoweightsfield.h"
#include "autoweightsparallel.h"
#include "autoweightssurface.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>

namespace marionette {

namespace {

/// A bone takes part while its distance is below kReach times the nearest bone's.
constexpr double kReach = 1.6;
constexpr int kChunk = 2048;

double falloff(double ratio)
{
    const double t = std::clamp((kReach - ratio) / (kReach - 1.0), 0.0, 1.0);
    return t * t * (3.0 - 2.0 * t); // smoothstep
}

} // namespace

AutoWeightsField computeEnvelopeWeights(const AutoWeightsContext &c)
{
    AutoWeightsField field;
    const AutoWeightsSurface &s = *c.surface;
    const AutoWeightsBones &bones = *c.bones;
    const int n = s.vertexCount();
    const int joints = bones.jointCount();
    field.perJoint.resize(joints);
    std::vector<int> wanted;
    for (int v = 0; v < n; ++v) {
        if (c.islandWanted[s.island[v]])
            wanted.push_back(v);
    }
    const double minDistance = 5e-5 * s.diagonal;
    const int chunks = (int(wanted.size()) + kChunk - 1) / kChunk;
    std::mutex merge;
    autoWeightsParallelFor(
        chunks, c.threads,
        [&](int chunk) {
            std::vector<std::vector<std::pair<int, float>>> local(joints);
            std::vector<double> distance(joints);
            const int end = std::min<int>(int(wanted.size()), (chunk + 1) * kChunk);
            for (int i = chunk * kChunk; i < end; ++i) {
                const int v = wanted[i];
                double nearest = std::numeric_limits<double>::infinity();
                for (int j = 0; j < joints; ++j) {
                    distance[j] = bones.surfaceDistance(j, s.points[v], s.normals[v]);
                    nearest = std::min(nearest, distance[j]);
                }
                nearest = std::max(nearest, minDistance);
                double total = 0.0;
                for (int j = 0; j < joints; ++j) {
                    distance[j] = falloff(std::max(distance[j], minDistance) / nearest);
                    total += distance[j];
                }
                for (int j = 0; j < joints; ++j) {
                    if (distance[j] > 0.0)
                        local[j].emplace_back(v, float(distance[j] / total));
                }
            }
            const std::lock_guard<std::mutex> lock(merge);
            for (int j = 0; j < joints; ++j)
                field.perJoint[j].insert(field.perJoint[j].end(), local[j].begin(), local[j].end());
        },
        [&](int done) {
            if (c.progress)
                c.progress(double(done) / std::max(1, chunks));
        },
        c.cancel);
    field.cancelled = c.cancelled();
    return field;
}

} // namespace marionette
