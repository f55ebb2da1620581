#include "skininfluences.h"

#include <algorithm>
#include <vector>

namespace marionette {

int SkinInfluences::count() const
{
    int n = 0;
    while (n < kMaxInfluences && joints[n].isValid() && weights[n] > 0.0f)
        ++n;
    return n;
}

float SkinInfluences::weightOf(JointId joint) const
{
    for (int i = 0; i < count(); ++i) {
        if (joints[i] == joint)
            return weights[i];
    }
    return 0.0f;
}

SkinInfluences SkinInfluences::single(JointId joint)
{
    SkinInfluences s;
    if (joint.isValid()) {
        s.joints[0] = joint;
        s.weights[0] = 1.0f;
    }
    return s;
}

SkinInfluences SkinInfluences::fromPairs(std::span<const std::pair<JointId, float>> pairs)
{
    // At most a handful of pairs per vertex: a small vector beats a map here.
    std::vector<std::pair<JointId, float>> merged;
    merged.reserve(pairs.size());
    for (const auto &[joint, weight] : pairs) {
        if (!joint.isValid() || !(weight > 0.0f))
            continue;
        auto it = std::find_if(merged.begin(), merged.end(),
                               [joint = joint](const auto &p) { return p.first == joint; });
        if (it == merged.end())
            merged.emplace_back(joint, weight);
        else
            it->second += weight;
    }
    // Descending weight; ties broken by joint id so the result does not depend on input order.
    std::sort(merged.begin(), merged.end(), [](const auto &a, const auto &b) {
        return a.second != b.second ? a.second > b.second : a.first < b.first;
    });
    if (merged.size() > kMaxInfluences)
        merged.resize(kMaxInfluences);
    float sum = 0.0f;
    for (const auto &p : merged)
        sum += p.second;
    SkinInfluences s;
    if (sum <= 0.0f)
        return s;
    for (size_t i = 0; i < merged.size(); ++i) {
        s.joints[i] = merged[i].first;
        s.weights[i] = merged[i].second / sum;
    }
    return s;
}

} // namespace marionette
