// Modelling operations on a rig-sized mesh (65,534 vertices, the MS3D maximum): the model side
// of dragging every vertex (compute the move, apply it through EditMeshCommand as one drag step
// would end), and the cost of a topology edit, which rebuilds the mesh (MeshSoup +
// MeshBuilder). The viewport frame of the same drag is BM_MoveSelectionFrame (viewport bench).

#include "../model/generatedmeshes.h"
#include "benchutil.h"

#include "model/commands/editmeshcommand.h"
#include "model/document.h"
#include "model/modelling/meshedits.h"
#include "model/modelling/vertextransforms.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <numeric>

using namespace marionette;

namespace {

// 65,534 = 217 × 302: a closed tube of 217 vertices around and 302 along, LOA 1 rig, weights.
DocumentContent rigWithVertices(int vertices)
{
    int around = int(std::sqrt(vertices / 1.4));
    while (around > 3 && vertices % around != 0)
        --around;
    DocumentContent content = testmeshes::riggedBody(around, vertices / around, false);
    for (SkinInfluences &w : meshprops::weights(content.mesh))
        w = w.quantisedToPercent();
    return content;
}

std::vector<int> everyVertex(const Mesh &mesh)
{
    std::vector<int> all(mesh.n_vertices());
    std::iota(all.begin(), all.end(), 0);
    return all;
}

/// Computing the move of the selection (what a drag previews).
void BM_MoveSelectionCompute(benchmark::State &state)
{
    const DocumentContent content = rigWithVertices(int(state.range(0)));
    const std::vector<int> all = everyVertex(content.mesh);
    double step = 0.001;
    for (auto _ : state) {
        MeshEditResult result = moveVertices(content, all, {step, 0.0, 0.0});
        benchmark::DoNotOptimize(result.geometry.get());
        step = -step;
    }
    state.counters["vertices"] = double(content.mesh.n_vertices());
    benchsupport::setTimePerItem(state, "per_vertex", double(content.mesh.n_vertices()));
}

/// Moving every vertex of the rig: compute the move and apply it to the document through the
/// command (a drag's end); the command is dropped afterwards so the undo stack does not grow.
void BM_MoveSelection(benchmark::State &state)
{
    Document doc;
    doc.resetContent(rigWithVertices(int(state.range(0))));
    const std::vector<int> all = everyVertex(doc.mesh());
    double step = 0.001;
    for (auto _ : state) {
        EditMeshCommand command(&doc, moveVertices(doc.content(), all, {step, 0.0, 0.0}));
        command.redo();
        benchmark::DoNotOptimize(doc.mesh().points());
        step = -step;
    }
    state.counters["vertices"] = double(doc.mesh().n_vertices());
    benchsupport::setTimePerItem(state, "per_vertex", double(doc.mesh().n_vertices()));
}

/// A rotation of the upper half: corner normals turn on the rigid part and are recomputed from
/// the smoothing groups along the seam.
void BM_RotateHalf(benchmark::State &state)
{
    const DocumentContent content = rigWithVertices(int(state.range(0)));
    std::vector<int> upper;
    for (auto v : content.mesh.vertices()) {
        if (content.mesh.point(v)[1] > 0.8f)
            upper.push_back(v.idx());
    }
    for (auto _ : state) {
        MeshEditResult result = rotateVertices(content, upper, {0.2, 0.0, 0.0});
        benchmark::DoNotOptimize(result.geometry.get());
    }
    state.counters["vertices"] = double(upper.size());
}

/// A topology edit on the whole rig (deleting one face): the soup, the checks and the rebuild.
void BM_TopologyEdit(benchmark::State &state)
{
    const DocumentContent content = rigWithVertices(int(state.range(0)));
    const std::vector<int> face = {0};
    for (auto _ : state) {
        MeshEditResult result = deleteFaces(content, face, true);
        benchmark::DoNotOptimize(result.part.get());
    }
    state.counters["faces"] = double(content.mesh.n_faces());
}

} // namespace

BENCHMARK(BM_MoveSelectionCompute)->Arg(65534)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MoveSelection)->Arg(65534)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RotateHalf)->Arg(65534)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TopologyEdit)->Arg(65534)->Unit(benchmark::kMillisecond);
