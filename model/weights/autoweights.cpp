#include "autoweights.h"

#include "autoweightsbones.h"
#include "autoweightsfield.h"
#include "autoweightsparallel.h"
#include "autoweightsrays.h"
#include "autoweightssurface.h"

#include "model/commands/setweightscommand.h"
#include "model/document.h"
#include "model/meshproperties.h"
#include "model/rig.h"

#include <QCoreApplication>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>

namespace marionette {

namespace {

/// Influences below this share of a vertex are dropped (Blender drops below 2.5 % as well).
constexpr float kMinInfluence = 0.025f;

AutoWeightsResult failure(const QString &message)
{
    AutoWeightsResult r;
    r.error = message;
    return r;
}

/// The four largest of `pairs`, without those under kMinInfluence, renormalised and rounded to
/// whole percents as MS3D stores them.
SkinInfluences limited(std::vector<std::pair<JointId, float>> &pairs)
{
    SkinInfluences s = SkinInfluences::fromPairs(pairs);
    pairs.clear();
    for (int k = 0; k < s.count(); ++k) {
        if (k == 0 || s.weights[k] >= kMinInfluence)
            pairs.emplace_back(s.joints[k], s.weights[k]);
    }
    return SkinInfluences::fromPairs(pairs).quantisedToPercent();
}

/// Raw (joint index, value) pairs of every vertex, gathered from the per-joint lists.
struct VertexPairs
{
    std::vector<int> first;
    std::vector<std::pair<int, float>> items;

    VertexPairs(const AutoWeightsField &field, int vertexCount) : first(vertexCount + 1, 0)
    {
        for (const auto &list : field.perJoint) {
            for (const auto &[v, value] : list)
                ++first[v + 1];
        }
        for (int v = 0; v < vertexCount; ++v)
            first[v + 1] += first[v];
        items.resize(first.back());
        std::vector<int> fill(first.begin(), first.end() - 1);
        for (int j = 0; j < int(field.perJoint.size()); ++j) {
            for (const auto &[v, value] : field.perJoint[j])
                items[fill[v]++] = {j, value};
        }
    }
    std::span<const std::pair<int, float>> of(int v) const
    {
        return std::span<const std::pair<int, float>>(items).subspan(first[v],
                                                                     first[v + 1] - first[v]);
    }
};

/// The new weights of a vertex when only the joints marked in `chosen` are weighed (see
/// AutoWeightsOptions::joints): the other joints keep exactly their weights (and slots); the rest
/// of the vertex goes to the chosen joints in proportion to their raw values, at most as many as
/// there are free slots, none under kMinInfluence (the largest always stays), then rounded to
/// percents. The other joints' weights are whole percents already, so the rounding only moves
/// the chosen ones.
SkinInfluences chosenJointsWeights(std::span<const std::pair<int, float>> raw, const Rig &rig,
                                   const std::vector<char> &chosen, const SkinInfluences &old,
                                   int nearestChosen, std::vector<std::pair<JointId, float>> &pairs)
{
    pairs.clear();
    double budget = 1.0;
    for (int k = 0; k < old.count(); ++k) {
        const int j = rig.indexOf(old.joints[k]);
        if (j >= 0 && !chosen[j]) {
            pairs.emplace_back(old.joints[k], old.weights[k]);
            budget -= old.weights[k];
        }
    }
    const int freeSlots = SkinInfluences::kMaxInfluences - int(pairs.size());
    if (!(budget > 1e-6) || freeSlots <= 0)
        return old;
    std::vector<std::pair<float, int>> shares; // (raw value, joint), largest first
    for (const auto &[j, value] : raw) {
        if (chosen[j])
            shares.emplace_back(value, j);
    }
    std::sort(shares.begin(), shares.end(), std::greater<>());
    if (shares.empty())
        shares.emplace_back(1.0f, nearestChosen);
    if (int(shares.size()) > freeSlots)
        shares.resize(freeSlots);
    double total = 0.0;
    for (const auto &s : shares)
        total += s.first;
    while (shares.size() > 1 && budget * shares.back().first / total < kMinInfluence) {
        total -= shares.back().first;
        shares.pop_back();
    }
    for (const auto &[value, j] : shares)
        pairs.emplace_back(rig.joints()[j].id, float(budget * value / total));
    return SkinInfluences::fromPairs(pairs).quantisedToPercent();
}

} // namespace

QString autoWeightsMethodId(AutoWeightsMethod method)
{
    return method == AutoWeightsMethod::Heat ? QStringLiteral("heat") : QStringLiteral("envelope");
}

AutoWeightsResult computeAutoWeights(const Mesh &mesh, const Rig &rig,
                                     const AutoWeightsOptions &options)
{
    const auto start = std::chrono::steady_clock::now();
    if (rig.isEmpty())
        return failure(QCoreApplication::translate(
            "AutoWeights", "There is no skeleton to weigh the mesh to: add or insert one first."));
    const AutoWeightsSurface surface = AutoWeightsSurface::fromMesh(mesh);
    if (surface.vertexCount() == 0)
        return failure(QCoreApplication::translate("AutoWeights", "The mesh has no vertices."));
    if (surface.hasNonFinitePoint)
        return failure(QCoreApplication::translate(
            "AutoWeights", "The mesh has a vertex with a coordinate that is not a finite number."));

    // Which vertices and joints.
    const int n = surface.vertexCount();
    const int total = static_cast<int>(mesh.n_vertices());
    const std::span<const int> sourceOf = meshprops::sourceVertex(mesh);
    std::vector<char> target(n, options.vertices.empty() ? 1 : 0);
    for (int v : options.vertices) {
        if (v < 0 || v >= total)
            return failure(
                QCoreApplication::translate("AutoWeights", "Vertex %1 does not exist.").arg(v));
        if (v >= n && static_cast<size_t>(v) < sourceOf.size())
            v = sourceOf[v];
        if (v >= 0 && v < n)
            target[v] = 1;
    }
    std::vector<char> chosen(rig.jointCount(), options.joints.empty() ? 1 : 0);
    for (JointId id : options.joints) {
        const int j = rig.indexOf(id);
        if (j < 0)
            return failure(QCoreApplication::translate(
                "AutoWeights", "A joint chosen for automatic weights does not exist."));
        chosen[j] = 1;
    }

    AutoWeightsRays rays(surface);
    AutoWeightsBones bones;
    QString error;
    if (!bones.build(
            rig,
            [&rays](const Eigen::Vector3d &o, const Eigen::Vector3d &d) {
                return rays.exitDistance(o, d);
            },
            &error))
        return failure(error);

    AutoWeightsContext context;
    context.surface = &surface;
    context.bones = &bones;
    context.rays = &rays;
    context.threads = autoWeightsThreadCount(options.threads);
    context.cancel = options.cancel;
    context.progress = [&options](double f) {
        if (options.progress)
            options.progress(0.95 * f);
    };
    context.islandWanted.assign(surface.islandCount, 0);
    for (int v = 0; v < n; ++v) {
        if (target[v])
            context.islandWanted[surface.island[v]] = 1;
    }
    const AutoWeightsField field = options.method == AutoWeightsMethod::Heat
                                       ? computeBoneHeat(context)
                                       : computeEnvelopeWeights(context);
    AutoWeightsResult result;
    if (field.cancelled || context.cancelled()) {
        result.cancelled = true;
        return result;
    }
    if (!field.error.isEmpty())
        return failure(field.error);

    // Limit, drop, round; the chosen-joints rule.
    const VertexPairs raw(field, n);
    const std::span<const SkinInfluences> current = meshprops::weights(mesh);
    std::vector<std::pair<JointId, float>> pairs;
    for (int v = 0; v < n; ++v) {
        if (!target[v])
            continue;
        SkinInfluences weights;
        if (options.joints.empty()) {
            pairs.clear();
            for (const auto &[j, value] : raw.of(v))
                pairs.emplace_back(rig.joints()[j].id, value);
            weights = limited(pairs);
        } else {
            const SkinInfluences old =
                static_cast<size_t>(v) < current.size() ? current[v] : SkinInfluences{};
            int nearest = -1;
            double nearestDistance = std::numeric_limits<double>::infinity();
            for (int j = 0; j < rig.jointCount(); ++j) {
                const double d = chosen[j] ? bones.distance(j, surface.points[v])
                                           : std::numeric_limits<double>::infinity();
                if (d < nearestDistance) {
                    nearestDistance = d;
                    nearest = j;
                }
            }
            weights = chosenJointsWeights(raw.of(v), rig, chosen, old, nearest, pairs);
        }
        if (weights.isEmpty()) // cannot happen (every vertex has a field value); stay safe
            weights = SkinInfluences::single(rig.joints()[0].id);
        result.vertices.push_back(v);
        result.weights.push_back(weights);
        ++result.report.verticesPerInfluenceCount[weights.count()];
    }

    AutoWeightsReport &report = result.report;
    report.method = options.method;
    report.solver = field.solver;
    report.verticesSeeingNoBone = field.verticesSeeingNoBone;
    report.islandCount =
        static_cast<int>(std::count(context.islandWanted.begin(), context.islandWanted.end(), 1));
    for (const AutoWeightsFallbackIsland &f : field.fallbackIslands)
        report.fallbackIslands.push_back({f.island, f.vertexCount, rig.joints()[f.joint].id});
    report.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (options.progress)
        options.progress(1.0);
    result.ok = true;
    return result;
}

bool applyAutoWeights(Document *document, const AutoWeightsResult &result, QString *error)
{
    if (!result.ok) {
        if (error)
            *error = result.cancelled ? QCoreApplication::translate(
                                            "AutoWeights", "Automatic weights were cancelled.")
                                      : result.error;
        return false;
    }
    auto command = std::make_unique<SetWeightsCommand>(document, result.vertices, result.weights);
    command->setText(QCoreApplication::translate("UndoCommands", "Automatic weights"));
    return pushCommand(std::move(command), error);
}

} // namespace marionette
