// The editor's real-time path and picking: DeformedMesh::update (FK + skinning of a rigged
// 65,534-vertex body with an H-Anim LOA-1-sized rig), and CPU ray picking on a 1M-triangle
// mesh through TriangleBvh (plus its build and refit, and brute force for scale).

#include "../model/generatedmeshes.h"

#include "model/deformedmesh.h"
#include "model/raycast.h"
#include "model/trianglebvh.h"
#include "model/vertexkdtree.h"

#include <benchmark/benchmark.h>

#include <QRandomGenerator>

#include <cmath>

using namespace marionette;

namespace {

// 65,534 = 217 × 302: a closed tube of 217 vertices around and 302 along.
DocumentContent bodyWithVertices(int vertices, bool flat)
{
    int around = int(std::sqrt(vertices / 1.4));
    while (around > 3 && vertices % around != 0)
        --around;
    DocumentContent content = testmeshes::riggedBody(around, vertices / around, true);
    if (flat) {
        content.mesh.update_face_normals();
        for (auto face : content.mesh.faces())
            for (auto heh : content.mesh.fh_range(face))
                content.mesh.set_normal(heh, content.mesh.normal(face));
    }
    return content;
}

void deformedMeshUpdate(benchmark::State &state, bool flat)
{
    DocumentContent content = bodyWithVertices(int(state.range(0)), flat);
    DeformedMesh deformed;
    if (!deformed.rebuild(content)) {
        state.SkipWithError("rebuild failed");
        return;
    }
    Rig poses[2] = {content.rig, content.rig};
    testmeshes::setPose(poses[0], 0.8);
    testmeshes::setPose(poses[1], -0.5);
    int i = 0;
    for (auto _ : state) {
        deformed.update(poses[i++ & 1]);
        benchmark::DoNotOptimize(deformed.vertexPositions().data());
        benchmark::ClobberMemory();
    }
    state.counters["vertices"] = deformed.vertexCount();
    state.counters["joints"] = content.rig.jointCount();
    state.SetItemsProcessed(int64_t(state.iterations()) * deformed.vertexCount());
}

void BM_DeformedMeshUpdate(benchmark::State &state)
{
    deformedMeshUpdate(state, false);
}

// Hard-edged shading: corner normals are skinned separately (3 per triangle).
void BM_DeformedMeshUpdateFlat(benchmark::State &state)
{
    deformedMeshUpdate(state, true);
}

struct PickScene
{
    std::vector<float> positions;
    std::vector<std::uint32_t> triangles;
    TriangleBvh bvh;
    std::vector<Ray> rays;
};

// A wavy sheet of at least `triangles` triangles and rays from a camera above it aimed at
// random points of it (every ray hits something).
const PickScene &pickScene(int triangles)
{
    static std::map<int, std::unique_ptr<PickScene>> scenes;
    auto &scene = scenes[triangles];
    if (scene)
        return *scene;
    scene = std::make_unique<PickScene>();
    const int cells = int(std::ceil(std::sqrt(triangles / 2.0)));
    const Mesh mesh = testmeshes::wavySheet(cells + 1, cells + 1, false);
    for (auto vh : mesh.vertices()) {
        const OpenMesh::Vec3f p = mesh.point(vh);
        scene->positions.insert(scene->positions.end(), {p[0], p[1], p[2]});
    }
    for (auto face : mesh.faces())
        for (auto vh : mesh.fv_range(face))
            scene->triangles.push_back(std::uint32_t(vh.idx()));
    scene->bvh.build(scene->positions, scene->triangles);
    QRandomGenerator rng(5);
    const Eigen::Vector3d eye(0.3, -1.5, 2.5);
    for (int i = 0; i < 1024; ++i) {
        const Eigen::Vector3d target(-1.0 + 2.0 * rng.generateDouble(),
                                     -0.75 + 1.5 * rng.generateDouble(), 0.0);
        scene->rays.push_back({eye, (target - eye).normalized()});
    }
    return *scene;
}

void BM_RayPick(benchmark::State &state)
{
    const PickScene &scene = pickScene(int(state.range(0)));
    size_t i = 0, hits = 0;
    for (auto _ : state) {
        const TriangleHit hit =
            scene.bvh.raycast(scene.rays[i++ % scene.rays.size()], scene.positions);
        hits += hit.isValid();
        benchmark::DoNotOptimize(hit);
    }
    state.counters["triangles"] = double(scene.triangles.size() / 3);
    state.counters["hit%"] = 100.0 * double(hits) / double(std::max<size_t>(i, 1));
}

void BM_RayPickBruteForce(benchmark::State &state)
{
    const PickScene &scene = pickScene(int(state.range(0)));
    size_t i = 0;
    for (auto _ : state) {
        const TriangleHit hit =
            raycastTriangles(scene.rays[i++ % scene.rays.size()], scene.positions, scene.triangles);
        benchmark::DoNotOptimize(hit);
    }
    state.counters["triangles"] = double(scene.triangles.size() / 3);
}

void BM_BvhBuild(benchmark::State &state)
{
    const PickScene &scene = pickScene(int(state.range(0)));
    for (auto _ : state) {
        TriangleBvh bvh;
        bvh.build(scene.positions, scene.triangles);
        benchmark::DoNotOptimize(bvh.nodeCount());
    }
}

void BM_BvhRefit(benchmark::State &state)
{
    const PickScene &scene = pickScene(int(state.range(0)));
    TriangleBvh bvh = scene.bvh;
    for (auto _ : state) {
        bvh.refit(scene.positions);
        benchmark::ClobberMemory();
    }
}

void BM_VertexRadiusQuery(benchmark::State &state)
{
    const PickScene &scene = pickScene(int(state.range(0)));
    VertexKdTree tree;
    tree.build(scene.positions);
    std::vector<std::pair<int, double>> found;
    QRandomGenerator rng(9);
    size_t total = 0;
    for (auto _ : state) {
        const Eigen::Vector3d centre(-1.0 + 2.0 * rng.generateDouble(),
                                     -0.75 + 1.5 * rng.generateDouble(), 0.0);
        tree.withinRadius(centre, 0.02, found);
        total += found.size();
    }
    state.counters["found"] = double(total) / double(std::max<int64_t>(state.iterations(), 1));
}

} // namespace

BENCHMARK(BM_DeformedMeshUpdate)->Arg(65534)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_DeformedMeshUpdateFlat)->Arg(65534)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_RayPick)->Arg(1000000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_RayPickBruteForce)->Arg(1000000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BvhBuild)->Arg(1000000)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_BvhRefit)->Arg(1000000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_VertexRadiusQuery)->Arg(1000000)->Unit(benchmark::kMicrosecond);
