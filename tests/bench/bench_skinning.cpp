// Linear blend skinning of 1M vertices with 4 influences (float), and the memory-streaming floor
// it is measured against: the same bytes read (36 per vertex: 4 uint16 indices, 4 float weights,
// 3 float position) and written (12) with no arithmetic to speak of. Target: positions within
// 1.5× of the floor.

#include "kinematics/skinningjob.h"
#include "kinematics/skinningkernel.h"

#include "benchutil.h"

#include <Eigen/Geometry>

namespace {

struct SkinData
{
    std::vector<Eigen::Matrix4f> matrices;
    std::vector<std::uint16_t> indices;
    std::vector<float> weights, positions, normals, outPositions, outNormals;
};

SkinData makeData(std::size_t vertices, int joints = 71)
{
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<float> u(-1, 1);
    SkinData d;
    for (int j = 0; j < joints; ++j) {
        const Eigen::Affine3f t =
            Eigen::Translation3f(u(rng), u(rng), u(rng)) *
            Eigen::AngleAxisf(u(rng), Eigen::Vector3f(u(rng), u(rng), 1).normalized());
        d.matrices.push_back(t.matrix());
    }
    d.indices.resize(4 * vertices);
    d.weights.resize(4 * vertices);
    d.positions.resize(3 * vertices);
    d.normals.resize(3 * vertices);
    d.outPositions.resize(3 * vertices);
    d.outNormals.resize(3 * vertices);
    for (std::size_t v = 0; v < vertices; ++v) {
        // Neighbouring vertices share joints, as on a real mesh.
        const int base = static_cast<int>((v * joints) / vertices);
        for (int k = 0; k < 4; ++k) {
            d.indices[4 * v + k] = static_cast<std::uint16_t>((base + k) % joints);
            d.weights[4 * v + k] = 0.25f;
        }
        for (int c = 0; c < 3; ++c) {
            d.positions[3 * v + c] = u(rng);
            d.normals[3 * v + c] = u(rng);
        }
    }
    return d;
}

marionette::SkinningJob makeJob(SkinData &d, bool normals)
{
    const std::size_t n = d.positions.size() / 3;
    marionette::SkinningJob job;
    job.skinningMatrices = d.matrices;
    job.influences = 4;
    job.jointIndices = {d.indices.data(), n, 4 * sizeof(std::uint16_t)};
    job.weights = {d.weights.data(), n, 4 * sizeof(float)};
    job.inPositions = {d.positions.data(), n, 3 * sizeof(float)};
    job.outPositions = {d.outPositions.data(), n, 3 * sizeof(float)};
    if (normals) {
        job.inNormals = {d.normals.data(), n, 3 * sizeof(float)};
        job.outNormals = {d.outNormals.data(), n, 3 * sizeof(float)};
    }
    return job;
}

void runSkinning(
    benchmark::State &state, bool normals, bool threaded,
    marionette::detail::SkinningKernel kernel = marionette::detail::SkinningKernel::Auto)
{
    const std::size_t n = static_cast<std::size_t>(state.range(0));
    if (!marionette::detail::setSkinningKernel(kernel)) {
        state.SkipWithError("kernel not available on this CPU");
        return;
    }
    SkinData d = makeData(n);
    const marionette::SkinningJob job = makeJob(d, normals);
    for (auto _ : state) {
        if (threaded)
            marionette::runSkinningThreaded(job);
        else
            job.run();
        benchmark::DoNotOptimize(d.outPositions.data());
        benchmark::ClobberMemory();
    }
    marionette::detail::setSkinningKernel(marionette::detail::SkinningKernel::Auto);
    benchsupport::setTimePerItem(state, "per_vertex", double(n));
}

void BM_SkinPositions(benchmark::State &state)
{
    runSkinning(state, false, false);
}
// 16384 vertices stay in the caches: what the arithmetic costs without the memory traffic.
BENCHMARK(BM_SkinPositions)->Arg(16384)->Arg(1000000)->Unit(benchmark::kMillisecond);

void BM_SkinPositionsNormals(benchmark::State &state)
{
    runSkinning(state, true, false);
}
BENCHMARK(BM_SkinPositionsNormals)->Arg(1000000)->Unit(benchmark::kMillisecond);

void BM_SkinPositionsNormalsThreaded(benchmark::State &state)
{
    runSkinning(state, true, true);
}
BENCHMARK(BM_SkinPositionsNormalsThreaded)
    ->Arg(1000000)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The baseline x86-64 kernel (what a CPU without AVX2 gets).
void BM_SkinPositionsSse2(benchmark::State &state)
{
    runSkinning(state, false, false, marionette::detail::SkinningKernel::Sse2);
}
BENCHMARK(BM_SkinPositionsSse2)->Arg(1000000)->Unit(benchmark::kMillisecond);

// Floor: stream the same 36 bytes in and 12 bytes out per vertex with trivial arithmetic.
void BM_MemoryStreamingFloor(benchmark::State &state)
{
    const std::size_t n = static_cast<std::size_t>(state.range(0));
    SkinData d = makeData(n);
    const std::uint16_t *idx = d.indices.data();
    const float *w = d.weights.data();
    const float *p = d.positions.data();
    float *out = d.outPositions.data();
    for (auto _ : state) {
        for (std::size_t v = 0; v < n; ++v) {
            const float wsum = w[4 * v] + w[4 * v + 1] + w[4 * v + 2] + w[4 * v + 3];
            const float isum = float(idx[4 * v] ^ idx[4 * v + 1] ^ idx[4 * v + 2] ^ idx[4 * v + 3]);
            out[3 * v] = p[3 * v] + wsum;
            out[3 * v + 1] = p[3 * v + 1] + isum;
            out[3 * v + 2] = p[3 * v + 2];
        }
        benchmark::DoNotOptimize(out);
        benchmark::ClobberMemory();
    }
    benchsupport::setTimePerItem(state, "per_vertex", double(n));
}
BENCHMARK(BM_MemoryStreamingFloor)->Arg(1000000)->Unit(benchmark::kMillisecond);

} // namespace
