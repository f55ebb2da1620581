#pragma once

// Shared helpers of the benchmark cases.

#include "kinematics/skeleton.h"

#include <benchmark/benchmark.h>

#include <numbers>
#include <random>
#include <string>
#include <vector>

namespace benchsupport {

/// Sets a counter `name` = time per item (items = work items per iteration); the console shows
/// it with an SI prefix ("per_joint=9.8ns"), JSON output in seconds. Also sets items/s.
inline void setTimePerItem(benchmark::State &state, const char *name, double itemsPerIteration)
{
    state.counters[name] =
        benchmark::Counter(double(state.iterations()) * itemsPerIteration,
                           benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * itemsPerIteration));
}

/// A humanoid-shaped tree of `count` ball joints: a spine with limbs branching off every few
/// joints, offsets of a few centimetres on all axes and rest rotations, parents first.
inline marionette::SkeletonDescription ballSkeleton(int count, std::uint64_t seed = 1)
{
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> off(-0.1, 0.1), rot(-0.3, 0.3);
    marionette::SkeletonDescription d;
    for (int i = 0; i < count; ++i) {
        marionette::JointDescription j;
        j.name = "joint";
        j.name += std::to_string(i);
        if (i > 0) {
            const int parent = (i % 6 == 0) ? i / 2 : i - 1;
            j.parent = "joint";
            j.parent += std::to_string(parent);
        }
        j.offset = {off(rng), off(rng) + 0.1, off(rng)};
        j.restRotation = {rot(rng), rot(rng), rot(rng)};
        d.joints.push_back(j);
    }
    return d;
}

/// Uniform angles in [-π, π] for `count` joints.
inline std::vector<Eigen::Vector3d> randomAngles(int count, std::uint64_t seed = 2)
{
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-std::numbers::pi, std::numbers::pi);
    std::vector<Eigen::Vector3d> a(count);
    for (Eigen::Vector3d &v : a)
        v = {u(rng), u(rng), u(rng)};
    return a;
}

} // namespace benchsupport
