// The weight brush (issue 7 §9): one dab of a stroke on a rigged body tube of 100k and 1M
// vertices (LOA-1 rig, four distance weights per vertex), with the default brush (mix towards
// 1, smooth falloff, strength 0.5, auto-normalise, accumulate off = one coat per stroke) moving
// along the surface at the default spacing (0.2 radius). A dab is the KD-tree radius query (the
// tree is built once per stroke, in begin()), the weight update with the four-influence rule and
// normalisation, and the heat-map colour update of the changed vertices; no GPU work. The radius
// is set so that a dab covers 1.5 % of the vertices (counter `hit`: vertices within the radius
// per dab; `changed`: vertices whose weights changed). Also: the stroke start (KD-tree build and
// weight copy) and the mirror map build, for scale.

#include "../model/generatedmeshes.h"

#include "model/meshproperties.h"
#include "model/vertexkdtree.h"
#include "model/weights/mirrorvertexmap.h"
#include "model/weights/vertexneighbours.h"
#include "model/weights/weightbrushstroke.h"
#include "model/weights/weightheatmap.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <map>
#include <memory>

using namespace marionette;

namespace {

constexpr double kCoverage = 0.015;

struct BrushScene
{
    DocumentContent content;
    std::vector<float> positions;
    double radius = 0.0;
    double hitsPerDab = 0.0;           // vertices within the radius, on average
    std::vector<Eigen::Vector3d> path; // dab centres, 0.2 radius apart, never revisiting
    JointId joint;
};

// A closed tube of `vertices` vertices (around × along), as bench_deformedmesh's body.
const BrushScene &brushScene(int vertices)
{
    static std::map<int, std::unique_ptr<BrushScene>> scenes;
    auto &slot = scenes[vertices];
    if (slot)
        return *slot;
    slot = std::make_unique<BrushScene>();
    BrushScene &scene = *slot;
    int around = int(std::sqrt(vertices / 1.4));
    while (around > 3 && vertices % around != 0)
        --around;
    const int along = vertices / around;
    scene.content = testmeshes::riggedBody(around, along, false);
    for (auto vh : scene.content.mesh.vertices()) {
        const OpenMesh::Vec3f p = scene.content.mesh.point(vh);
        scene.positions.insert(scene.positions.end(), {p[0], p[1], p[2]});
    }
    scene.joint = scene.content.rig.findByName(u"vl5");
    auto at = [&](int row, int column) {
        const int v = row * around + column % around;
        return Eigen::Vector3d(scene.positions[3 * v], scene.positions[3 * v + 1],
                               scene.positions[3 * v + 2]);
    };
    // Radius covering kCoverage of the vertices on average over the heights the path visits
    // (the tube widens upwards, so one probe would not do): bisection.
    VertexKdTree tree;
    tree.build(scene.positions);
    std::vector<std::pair<int, double>> found;
    std::vector<Eigen::Vector3d> probes;
    for (int band = 1; band <= 10; ++band)
        for (int k = 0; k < 4; ++k)
            probes.push_back(at(along * band / 12, around * k / 4));
    auto averageHits = [&](double radius) {
        double total = 0.0;
        for (const Eigen::Vector3d &p : probes) {
            tree.withinRadius(p, radius, found);
            total += double(found.size());
        }
        return total / double(probes.size());
    };
    double lo = 0.0, hi = 2.0;
    for (int i = 0; i < 40; ++i) {
        const double mid = 0.5 * (lo + hi);
        (averageHits(mid) < kCoverage * vertices ? lo : hi) = mid;
    }
    scene.radius = hi;
    scene.hitsPerDab = averageHits(hi);
    // Rings around the body at ten heights, a dab every 0.2 radius along each.
    const double spacing = 0.2 * scene.radius;
    for (int band = 1; band <= 10; ++band) {
        const int row = along * band / 12;
        double travelled = 0.0;
        Eigen::Vector3d last = at(row, 0);
        scene.path.push_back(last);
        for (int c = 1; c <= around; ++c) {
            const Eigen::Vector3d p = at(row, c);
            travelled += (p - last).norm();
            last = p;
            if (travelled >= spacing) {
                scene.path.push_back(p);
                travelled = 0.0;
            }
        }
    }
    return scene;
}

void brushDab(benchmark::State &state, BrushMode mode, bool mirror)
{
    const BrushScene &scene = brushScene(int(state.range(0)));
    WeightBrushSettings settings;
    settings.radius = scene.radius;
    settings.mode = mode;
    settings.xMirror = mirror;
    WeightBrushStroke stroke;
    WeightHeatMap heat;
    heat.rebuild(scene.content.mesh, WeightHeatMap::Mode::JointWeight, scene.joint);
    WeightStrokeTarget target;
    target.mesh = &scene.content.mesh;
    target.rig = &scene.content.rig;
    target.positions = scene.positions;
    // The editor keeps these between strokes; built once here, outside the timing.
    auto neighbours =
        std::make_shared<const VertexNeighbours>(VertexNeighbours::build(scene.content.mesh));
    target.neighbours = neighbours;
    if (mirror)
        target.mirror = std::make_shared<const MirrorVertexMap>(
            MirrorVertexMap::build(scene.content.mesh, neighbours.get()));
    size_t next = scene.path.size();
    double changed = 0.0;
    for (auto _ : state) {
        if (next == scene.path.size()) {
            state.PauseTiming();
            if (!stroke.begin(target, scene.joint, settings)) {
                state.SkipWithError("stroke refused");
                return;
            }
            next = 0;
            state.ResumeTiming();
        }
        const WeightEdit &edit = stroke.dab(scene.path[next++], {0, 0, -1});
        heat.update(edit);
        changed += edit.size();
        benchmark::DoNotOptimize(heat.colors().data());
    }
    state.counters["hit"] = scene.hitsPerDab;
    state.counters["changed"] = changed / double(std::max<int64_t>(state.iterations(), 1));
    state.counters["radius_mm"] = 1000.0 * scene.radius;
}

void BM_BrushDab(benchmark::State &state)
{
    brushDab(state, BrushMode::Mix, false);
}

void BM_BrushDabMirror(benchmark::State &state)
{
    brushDab(state, BrushMode::Mix, true);
}

void BM_BrushDabBlur(benchmark::State &state)
{
    brushDab(state, BrushMode::Blur, false);
}

void BM_BrushStrokeBegin(benchmark::State &state)
{
    const BrushScene &scene = brushScene(int(state.range(0)));
    WeightBrushSettings settings;
    settings.radius = scene.radius;
    WeightBrushStroke stroke;
    for (auto _ : state) {
        stroke.begin(scene.content, scene.positions, {}, scene.joint, settings);
        benchmark::DoNotOptimize(stroke.weights().data());
    }
}

void BM_MirrorVertexMapBuild(benchmark::State &state)
{
    const BrushScene &scene = brushScene(int(state.range(0)));
    const VertexNeighbours neighbours = VertexNeighbours::build(scene.content.mesh);
    for (auto _ : state) {
        const MirrorVertexMap map = MirrorVertexMap::build(scene.content.mesh, &neighbours);
        benchmark::DoNotOptimize(map.unpairedCount());
    }
}

} // namespace

BENCHMARK(BM_BrushDab)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BrushDabMirror)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BrushDabBlur)->Arg(100000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BrushStrokeBegin)->Arg(1000000)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_MirrorVertexMapBuild)->Arg(100000)->Unit(benchmark::kMillisecond)->Iterations(3);
