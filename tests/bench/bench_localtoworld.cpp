// Whole-skeleton FK (pose angles → world matrices) of ball joints, at the sizes of H-Anim
// LOA 1 (18 joints), LOA 2 (71) and LOA 4 (146). Target: ≤ 15 ns per joint.

#include "kinematics/batchsincos.h"
#include "kinematics/localtoworldjob.h"
#include "kinematics/pose.h"
#include "kinematics/rotation.h"

#include "benchutil.h"

#include <cmath>

namespace {

void BM_LocalToWorld(benchmark::State &state)
{
    const int joints = static_cast<int>(state.range(0));
    const auto skeleton = marionette::Skeleton::build(benchsupport::ballSkeleton(joints), nullptr);
    const std::vector<Eigen::Vector3d> angles = benchsupport::randomAngles(joints);
    std::vector<Eigen::Matrix4d> world(joints);
    marionette::LocalToWorldJob job;
    job.skeleton = &*skeleton;
    job.angles = angles;
    job.world = world;
    for (auto _ : state) {
        job.run();
        benchmark::DoNotOptimize(world.data());
        benchmark::ClobberMemory();
    }
    benchsupport::setTimePerItem(state, "per_joint", joints);
}
BENCHMARK(BM_LocalToWorld)->Arg(18)->Arg(71)->Arg(146);

// The straightforward version for comparison: Eigen 4×4 products, std::sin/std::cos.
void BM_LocalToWorldNaiveEigen(benchmark::State &state)
{
    const int joints = static_cast<int>(state.range(0));
    const auto skeleton = marionette::Skeleton::build(benchsupport::ballSkeleton(joints), nullptr);
    const std::vector<Eigen::Vector3d> angles = benchsupport::randomAngles(joints);
    std::vector<Eigen::Matrix4d> world(joints);
    for (auto _ : state) {
        for (int i = 0; i < joints; ++i) {
            const int p = skeleton->parents()[i];
            const Eigen::Matrix4d local = marionette::localMatrix(*skeleton, i, angles[i]);
            world[i] = p < 0 ? local : Eigen::Matrix4d(world[p] * local);
        }
        benchmark::DoNotOptimize(world.data());
        benchmark::ClobberMemory();
    }
    benchsupport::setTimePerItem(state, "per_joint", joints);
}
BENCHMARK(BM_LocalToWorldNaiveEigen)->Arg(71);

// Why batchSinCos exists: the cost of three std::sin + std::cos pairs per joint.
void BM_StdSinCos(benchmark::State &state)
{
    const int n = static_cast<int>(state.range(0));
    std::vector<double> x(n), s(n), c(n);
    for (int i = 0; i < n; ++i)
        x[i] = -3.1 + 6.2 * i / n;
    for (auto _ : state) {
        for (int i = 0; i < n; ++i) {
            s[i] = std::sin(x[i]);
            c[i] = std::cos(x[i]);
        }
        benchmark::DoNotOptimize(s.data());
        benchmark::DoNotOptimize(c.data());
        benchmark::ClobberMemory();
    }
    benchsupport::setTimePerItem(state, "per_angle", n);
}
BENCHMARK(BM_StdSinCos)->Arg(438);

void BM_BatchSinCos(benchmark::State &state)
{
    const int n = static_cast<int>(state.range(0));
    std::vector<double> x(n), s(n), c(n);
    for (int i = 0; i < n; ++i)
        x[i] = -3.1 + 6.2 * i / n;
    for (auto _ : state) {
        marionette::batchSinCos(x, s, c);
        benchmark::DoNotOptimize(s.data());
        benchmark::DoNotOptimize(c.data());
        benchmark::ClobberMemory();
    }
    benchsupport::setTimePerItem(state, "per_angle", n);
}
BENCHMARK(BM_BatchSinCos)->Arg(438);

} // namespace
