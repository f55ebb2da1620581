// Automatic weights on the sample mannequin tessellated to about N vertices (the `detail`
// option), with its LOA 1 rig (18 joints): bone heat (visibility rays, one factorisation, one
// solve per joint on the worker threads) and the envelope. Wall time (the work is threaded) and
// the CPU time of all threads; counters: the mesh's vertex count and the wall time per vertex.

#include "benchutil.h"

#include "model/hanim/samplehumanoid.h"
#include "model/weights/autoweights.h"

#include <benchmark/benchmark.h>

#include <cmath>

using namespace marionette;

namespace {

/// The default mannequin has 9,890 vertices; the count grows with the square of the detail.
DocumentContent mannequinWith(int vertices)
{
    SampleHumanoidOptions options;
    options.detail = std::sqrt(vertices / 9890.0);
    return makeSampleHumanoid(options);
}

void runAutoWeights(benchmark::State &state, AutoWeightsMethod method)
{
    const DocumentContent figure = mannequinWith(int(state.range(0)));
    AutoWeightsOptions options;
    options.method = method;
    for (auto _ : state) {
        const AutoWeightsResult r = computeAutoWeights(figure.mesh, figure.rig, options);
        if (!r.ok)
            state.SkipWithError("automatic weights failed");
        benchmark::DoNotOptimize(r.weights.data());
    }
    const double n = double(figure.mesh.n_vertices());
    state.counters["vertices"] = n;
    benchsupport::setTimePerItem(state, "per_vertex", n);
}

void BM_HeatWeights(benchmark::State &state)
{
    runAutoWeights(state, AutoWeightsMethod::Heat);
}
BENCHMARK(BM_HeatWeights)
    ->Arg(20000)
    ->Arg(100000)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

void BM_EnvelopeWeights(benchmark::State &state)
{
    runAutoWeights(state, AutoWeightsMethod::Envelope);
}
BENCHMARK(BM_EnvelopeWeights)
    ->Arg(100000)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

} // namespace
