#include "vertexgroups.h"

#include "influenceedit.h"
#include "jointtable.h"

#include "model/meshproperties.h"
#include "model/rig.h"

#include <QCoreApplication>

#include <cmath>

namespace marionette {
namespace {

WeightEdit refused(QString *error, const QString &message)
{
    if (error)
        *error = message;
    return {};
}

WeightEdit pinEach(const Mesh &mesh, const Rig &rig, std::span<const int> vertices,
                   const PinnedWeight &pinned, bool keepPinned)
{
    const JointTable joints(rig);
    const std::span<const SkinInfluences> weights = meshprops::weights(mesh);
    WeightEdit result;
    for (const int v : sourceVerticesOf(mesh, vertices)) {
        const SkinInfluences current = size_t(v) < weights.size() ? weights[v] : SkinInfluences{};
        SkinInfluences next = current;
        if (!setJointWeights(next, std::span<const PinnedWeight>(&pinned, 1), joints, keepPinned))
            continue; // nothing to do (removing a joint from an unweighted vertex)
        const SkinInfluences stored = quantisedKeepingLocks(next, joints);
        if (stored != current)
            result.add(v, stored);
    }
    return result;
}

} // namespace

WeightEdit assignToJoint(const Mesh &mesh, const Rig &rig, std::span<const int> vertices,
                         JointId joint, float weight, QString *error)
{
    if (!rig.joint(joint))
        return refused(error, QCoreApplication::translate("WeightTools",
                                                          "The joint to assign does not exist."));
    if (!std::isfinite(weight) || weight <= 0.0f || weight > 1.0f)
        return refused(error, QCoreApplication::translate(
                                  "WeightTools", "The weight to assign must be above 0 and at most "
                                                 "100 %."));
    if (weight == 1.0f) {
        const std::span<const SkinInfluences> weights = meshprops::weights(mesh);
        const SkinInfluences only = SkinInfluences::single(joint);
        WeightEdit result;
        for (const int v : sourceVerticesOf(mesh, vertices))
            if (size_t(v) >= weights.size() || weights[v] != only)
                result.add(v, only);
        return result;
    }
    return pinEach(mesh, rig, vertices, PinnedWeight{joint, weight}, true);
}

WeightEdit removeFromJoint(const Mesh &mesh, const Rig &rig, std::span<const int> vertices,
                           JointId joint, QString *error)
{
    if (!rig.joint(joint))
        return refused(error, QCoreApplication::translate("WeightTools",
                                                          "The joint to remove does not exist."));
    return pinEach(mesh, rig, vertices, PinnedWeight{joint, 0.0f}, false);
}

std::vector<int> verticesOfJoint(const Mesh &mesh, JointId joint, float threshold)
{
    const std::span<const SkinInfluences> weights = meshprops::weights(mesh);
    std::vector<int> result;
    if (!joint.isValid() || std::isnan(threshold))
        return result;
    const int all = std::min<int>(int(mesh.n_vertices()), int(weights.size()));
    for (int v = 0; v < all; ++v)
        if (weights[v].weightOf(joint) > threshold)
            result.push_back(v);
    return result;
}

QHash<JointId, int> jointVertexCounts(const Mesh &mesh)
{
    const std::span<const SkinInfluences> weights = meshprops::weights(mesh);
    const int sources = std::min<int>(
        {meshprops::sourceVertexCount(mesh), int(mesh.n_vertices()), int(weights.size())});
    QHash<JointId, int> counts;
    for (int v = 0; v < sources; ++v) {
        const SkinInfluences &w = weights[v];
        for (int k = 0; k < w.count(); ++k)
            ++counts[w.joints[k]];
    }
    return counts;
}

} // namespace marionette
