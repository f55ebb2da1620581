// "Place at origin (H-Anim)" on a dense humanoid: the sample mannequin split into ever more
// triangles (midpoint subdivision keeps it closed), turned, scaled and moved, then placed and
// fitted with the LOA 1 and LOA 3 templates.

#include "model/hanim/hanimtemplate.h"
#include "model/hanim/placeatorigin.h"
#include "model/hanim/samplehumanoid.h"
#include "model/meshbuilder.h"

#include <benchmark/benchmark.h>

#include <Eigen/Geometry>

#include <array>
#include <cstdint>
#include <unordered_map>
#include <vector>

using namespace marionette;

namespace {

/// The mannequin, 4-split (each triangle into four at its edge midpoints) until it has at least
/// `triangles` triangles, then turned 90° about Y, scaled ×40 and moved.
Mesh denseMannequin(int triangles)
{
    const Mesh base = makeSampleHumanoid().mesh;
    std::vector<Eigen::Vector3f> points;
    for (const auto v : base.vertices()) {
        const auto p = base.point(v);
        points.emplace_back(p[0], p[1], p[2]);
    }
    std::vector<std::array<int, 3>> faces;
    for (const auto f : base.faces()) {
        std::array<int, 3> t{};
        int k = 0;
        for (const auto v : base.fv_range(f))
            t[k++] = v.idx();
        faces.push_back(t);
    }
    while (int(faces.size()) < triangles) {
        std::unordered_map<std::uint64_t, int> midpoints;
        const auto mid = [&](int a, int b) {
            const std::uint64_t key =
                (std::uint64_t(std::min(a, b)) << 32) | std::uint32_t(std::max(a, b));
            const auto [it, inserted] = midpoints.emplace(key, int(points.size()));
            if (inserted)
                points.push_back(0.5f * (points[a] + points[b]));
            return it->second;
        };
        std::vector<std::array<int, 3>> next;
        next.reserve(faces.size() * 4);
        for (const auto &t : faces) {
            const int ab = mid(t[0], t[1]), bc = mid(t[1], t[2]), ca = mid(t[2], t[0]);
            next.push_back({t[0], ab, ca});
            next.push_back({ab, t[1], bc});
            next.push_back({ca, bc, t[2]});
            next.push_back({ab, bc, ca});
        }
        faces = std::move(next);
    }
    const Eigen::Affine3f move = Eigen::Translation3f(3.0f, -1.0f, 7.0f) * Eigen::Scaling(40.0f) *
                                 Eigen::AngleAxisf(1.5707964f, Eigen::Vector3f::UnitY());
    MeshBuilder builder(int(points.size()), int(faces.size()));
    for (const Eigen::Vector3f &p : points) {
        const Eigen::Vector3f q = move * p;
        builder.addVertex(OpenMesh::Vec3f(q.x(), q.y(), q.z()));
    }
    for (const auto &t : faces)
        builder.addTriangle(t[0], t[1], t[2]);
    return builder.finish();
}

void placeAtOriginCase(benchmark::State &state, const char *templateId)
{
    const Mesh mesh = denseMannequin(int(state.range(0)));
    HanimTemplate hanimTemplate;
    if (!HanimTemplate::load(QString::fromLatin1(templateId), &hanimTemplate, nullptr)) {
        state.SkipWithError("template resource missing");
        return;
    }
    PlaceAtOriginOptions options;
    options.scaleToMetres = true;
    for (auto _ : state) {
        PlaceAtOriginResult r = placeAtOrigin(mesh, hanimTemplate, options);
        benchmark::DoNotOptimize(r.transform);
        if (!r.ok)
            state.SkipWithError("placement failed");
    }
    state.counters["triangles"] = double(mesh.n_faces());
    state.counters["joints"] = double(hanimTemplate.joints.size());
}

void BM_PlaceAtOrigin(benchmark::State &state)
{
    placeAtOriginCase(state, "loa1");
}

void BM_PlaceAtOriginLoa3(benchmark::State &state)
{
    placeAtOriginCase(state, "loa3");
}

} // namespace

BENCHMARK(BM_PlaceAtOrigin)->Arg(19680)->Arg(1000000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PlaceAtOriginLoa3)->Arg(1000000)->Unit(benchmark::kMillisecond);
