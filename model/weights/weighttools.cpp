#include "weighttools.h"

#include "influenceedit.h"
#include "jointtable.h"
#include "mirrorvertexmap.h"
#include "vertexneighbours.h"

#include "model/meshproperties.h"
#include "model/rig.h"

#include <QCoreApplication>

#include <cmath>
#include <optional>
#include <utility>
#include <vector>

namespace marionette {
namespace {

SkinInfluences weightsOf(std::span<const SkinInfluences> weights, int v)
{
    return size_t(v) < weights.size() ? weights[v] : SkinInfluences{};
}

WeightEdit refused(QString *error, const QString &message)
{
    if (error)
        *error = message;
    return {};
}

// Runs `edit` (SkinInfluences& -> bool, false = impossible under the locks) on every source
// vertex behind `vertices` and keeps what changed, on whole percents.
template <typename Edit>
WeightEdit editEach(const Mesh &mesh, const JointTable &joints, std::span<const int> vertices,
                    Edit edit)
{
    const std::span<const SkinInfluences> weights = meshprops::weights(mesh);
    WeightEdit result;
    for (const int v : sourceVerticesOf(mesh, vertices)) {
        const SkinInfluences current = weightsOf(weights, v);
        SkinInfluences next = current;
        if (!edit(next)) {
            result.skipped.push_back(v);
            continue;
        }
        const SkinInfluences stored = quantisedKeepingLocks(next, joints);
        if (stored != current)
            result.add(v, stored);
    }
    return result;
}

} // namespace

WeightEdit normalizeAllWeights(const Mesh &mesh, const Rig &rig, std::span<const int> vertices,
                               const QSet<JointId> &locked)
{
    const JointTable joints(rig, locked);
    return editEach(mesh, joints, vertices,
                    [&](SkinInfluences &w) { return normalizeInfluences(w, joints); });
}

WeightEdit limitTotalWeights(const Mesh &mesh, const Rig &rig, std::span<const int> vertices,
                             int maxInfluences, const QSet<JointId> &locked, QString *error)
{
    if (maxInfluences < 1 || maxInfluences > SkinInfluences::kMaxInfluences)
        return refused(error, QCoreApplication::translate(
                                  "WeightTools", "The number of influences must be 1 to %1.")
                                  .arg(SkinInfluences::kMaxInfluences));
    const JointTable joints(rig, locked);
    return editEach(mesh, joints, vertices,
                    [&](SkinInfluences &w) { return limitInfluences(w, maxInfluences, joints); });
}

WeightEdit cleanWeights(const Mesh &mesh, const Rig &rig, std::span<const int> vertices,
                        float threshold, const QSet<JointId> &locked, QString *error)
{
    if (!std::isfinite(threshold) || threshold < 0.0f || threshold >= 1.0f)
        return refused(error, QCoreApplication::translate(
                                  "WeightTools", "The clean threshold must be from 0 to below 1."));
    const JointTable joints(rig, locked);
    return editEach(mesh, joints, vertices,
                    [&](SkinInfluences &w) { return cleanInfluences(w, threshold, joints); });
}

WeightEdit quantizeWeights(const Mesh &mesh, const Rig &rig, std::span<const int> vertices,
                           const QSet<JointId> &locked)
{
    const JointTable joints(rig, locked);
    return editEach(mesh, joints, vertices, [](SkinInfluences &) { return true; });
}

WeightEdit mirrorWeights(const Mesh &mesh, const Rig &rig, const MirrorVertexMap &mirror,
                         std::span<const int> vertices, MirrorDirection direction, QString *error)
{
    const int sources = std::min<int>(meshprops::sourceVertexCount(mesh), int(mesh.n_vertices()));
    if (mirror.vertexCount() != sources)
        return refused(error, QCoreApplication::translate(
                                  "WeightTools", "The mirror map was made for another mesh."));
    const JointTable joints(rig);
    const std::span<const SkinInfluences> weights = meshprops::weights(mesh);
    WeightEdit result;
    std::vector<bool> done(sources, false);
    for (const int v : sourceVerticesOf(mesh, vertices)) {
        const int partner = mirror.mirrorOf(v);
        if (partner < 0) {
            result.skipped.push_back(v);
            continue;
        }
        if (done[v])
            continue;
        done[v] = done[partner] = true;
        if (partner == v) {
            // A centre vertex: the average of its weights and their mirror image.
            const SkinInfluences own = weightsOf(weights, v);
            const SkinInfluences image = mirroredInfluences(own, joints);
            std::vector<std::pair<JointId, float>> halves;
            for (int k = 0; k < own.count(); ++k)
                halves.emplace_back(own.joints[k], 0.5f * own.weights[k]);
            for (int k = 0; k < image.count(); ++k)
                halves.emplace_back(image.joints[k], 0.5f * image.weights[k]);
            SkinInfluences next;
            if (!composeWithLocks(next, halves, joints, MirrorRole::Centre))
                continue;
            const SkinInfluences stored = quantisedKeepingLocks(next, joints, MirrorRole::Centre);
            if (stored != own)
                result.add(v, stored);
            continue;
        }
        // The negative side is the smaller x: the right side (left is +x).
        const bool vIsRight = mirror.isNegativeSide(v);
        const bool fromLeft = direction == MirrorDirection::LeftToRight;
        const int target = vIsRight == fromLeft ? v : partner;
        const int source = target == v ? partner : v;
        const SkinInfluences next = quantisedKeepingLocks(
            mirroredInfluences(weightsOf(weights, source), joints), joints, mirror.roleOf(target));
        if (next != weightsOf(weights, target))
            result.add(target, next);
    }
    // One entry per vertex, ascending (pairs were visited from either end).
    std::vector<int> order(result.size());
    for (int i = 0; i < result.size(); ++i)
        order[i] = i;
    std::sort(order.begin(), order.end(),
              [&](int a, int b) { return result.vertices[a] < result.vertices[b]; });
    WeightEdit sorted;
    sorted.skipped = std::move(result.skipped);
    for (const int i : order)
        sorted.add(result.vertices[i], result.weights[i]);
    return sorted;
}

WeightEdit smoothWeights(const Mesh &mesh, const Rig &rig, std::span<const int> vertices,
                         int passes, float factor, const QSet<JointId> &locked,
                         const VertexNeighbours *neighbours, QString *error)
{
    if (passes < 1 || passes > 1000)
        return refused(error,
                       QCoreApplication::translate(
                           "WeightTools", "The number of smoothing passes must be 1 to 1000."));
    if (!std::isfinite(factor) || factor <= 0.0f || factor > 1.0f)
        return refused(error,
                       QCoreApplication::translate(
                           "WeightTools", "The smoothing factor must be above 0 and at most 1."));
    const int sources = std::min<int>(meshprops::sourceVertexCount(mesh), int(mesh.n_vertices()));
    std::optional<VertexNeighbours> built;
    if (!neighbours || neighbours->vertexCount() != sources) {
        built = VertexNeighbours::build(mesh);
        neighbours = &*built;
    }
    const JointTable joints(rig, locked);
    const std::span<const SkinInfluences> original = meshprops::weights(mesh);
    std::vector<SkinInfluences> current(sources);
    for (int v = 0; v < sources; ++v)
        current[v] = weightsOf(original, v);
    const std::vector<int> subset = sourceVerticesOf(mesh, vertices);
    std::vector<SkinInfluences> next = current;
    std::vector<std::pair<JointId, float>> candidates;
    WeightEdit result;
    std::vector<bool> impossible(sources, false);
    for (int pass = 0; pass < passes; ++pass) {
        for (const int v : subset) {
            const SkinInfluences &own = current[v];
            if (own.isEmpty())
                continue;
            // Average of the weighted neighbours, per joint (Jacobi: last pass's values).
            candidates.clear();
            int weighted = 0;
            for (const int u : neighbours->neighbours(v)) {
                const SkinInfluences &w = current[u];
                if (w.isEmpty())
                    continue;
                ++weighted;
                for (int k = 0; k < w.count(); ++k)
                    candidates.emplace_back(w.joints[k], w.weights[k]);
            }
            if (weighted == 0)
                continue;
            const float share = factor / float(weighted);
            for (auto &c : candidates)
                c.second *= share;
            for (int k = 0; k < own.count(); ++k)
                candidates.emplace_back(own.joints[k], (1.0f - factor) * own.weights[k]);
            SkinInfluences smoothed = own;
            if (composeWithLocks(smoothed, candidates, joints))
                next[v] = smoothed;
            else
                impossible[v] = true;
        }
        for (const int v : subset)
            current[v] = next[v];
    }
    for (const int v : subset) {
        if (impossible[v]) {
            result.skipped.push_back(v);
            continue;
        }
        const SkinInfluences stored = quantisedKeepingLocks(current[v], joints);
        if (stored != weightsOf(original, v))
            result.add(v, stored);
    }
    return result;
}

} // namespace marionette
