// Mesh import: file → DocumentContent for a 1M-triangle OBJ with normals and UVs, generated once
// into a temporary folder at the first run; and the triangulation of one large concave polygon
// (a comb: the case a fan gets wrong and a naive ear clipper takes quadratic time on).

#include "model/documentcontent.h"
#include "model/io/formatregistry.h"
#include "model/io/openmeshtriangulation.h"

#include <benchmark/benchmark.h>

#include <QDir>
#include <QFile>
#include <QStringList>
#include <QTemporaryDir>

#include <cmath>
#include <cstdio>
#include <map>
#include <memory>

using namespace marionette;

namespace {

// A wavy grid with at least `triangles` triangles, written as OBJ text with v/vt/vn.
QString objWithTriangles(int triangles)
{
    static std::unique_ptr<QTemporaryDir> dir;
    static std::map<int, QString> made;
    if (made.count(triangles))
        return made[triangles];
    if (!dir)
        dir = std::make_unique<QTemporaryDir>();
    const int cells = int(std::ceil(std::sqrt(triangles / 2.0)));
    const int n = cells + 1;
    const QString path = dir->filePath(QStringLiteral("grid%1.obj").arg(triangles));
    FILE *out = std::fopen(QFile::encodeName(path).constData(), "w");
    if (!out)
        return {};
    std::fprintf(out, "# %d x %d grid\n", n, n);
    for (int r = 0; r < n; ++r) {
        for (int c = 0; c < n; ++c) {
            const double u = double(c) / cells, v = double(r) / cells;
            const double z = 0.05 * std::sin(20.0 * u) * std::cos(15.0 * v);
            std::fprintf(out, "v %.6f %.6f %.6f\nvt %.6f %.6f\n", u, v, z, u, v);
            const double nx = -0.05 * 20.0 * std::cos(20.0 * u) * std::cos(15.0 * v);
            const double ny = 0.05 * 15.0 * std::sin(20.0 * u) * std::sin(15.0 * v);
            const double len = std::sqrt(nx * nx + ny * ny + 1.0);
            std::fprintf(out, "vn %.6f %.6f %.6f\n", nx / len, ny / len, 1.0 / len);
        }
    }
    for (int r = 0; r < cells; ++r) {
        for (int c = 0; c < cells; ++c) {
            const int a = r * n + c + 1, b = a + 1, d = a + n, e = d + 1;
            std::fprintf(out, "f %d/%d/%d %d/%d/%d %d/%d/%d\nf %d/%d/%d %d/%d/%d %d/%d/%d\n", a, a,
                         a, b, b, b, e, e, e, a, a, a, e, e, e, d, d, d);
        }
    }
    std::fclose(out);
    made[triangles] = path;
    return path;
}

void BM_ObjImport(benchmark::State &state)
{
    const QString path = objWithTriangles(int(state.range(0)));
    if (path.isEmpty()) {
        state.SkipWithError("cannot write the OBJ file");
        return;
    }
    size_t faces = 0;
    for (auto _ : state) {
        DocumentContent content;
        IoError error;
        QStringList warnings;
        if (!FormatRegistry::readFile(path, &content, &error, &warnings)) {
            state.SkipWithError(error.message().toStdString().c_str());
            return;
        }
        faces = content.mesh.n_faces();
        benchmark::DoNotOptimize(content.mesh.n_vertices());
    }
    state.counters["triangles"] = double(faces);
    state.counters["MB"] = double(QFile(path).size()) / 1e6;
    state.SetItemsProcessed(int64_t(state.iterations()) * int64_t(faces));
}

void BM_TriangulateComb(benchmark::State &state)
{
    const int corners = int(state.range(0));
    const int teeth = (corners - 3) / 2;
    std::vector<OpenMesh::Vec3f> outline;
    outline.emplace_back(0.f, 0.f, 0.f);
    outline.emplace_back(float(teeth), 0.f, 0.f);
    for (int i = teeth; i > 0; --i) {
        outline.emplace_back(float(i), 1.f, 0.f);
        outline.emplace_back(float(i) - 0.5f, 3.f, 0.f);
    }
    outline.emplace_back(0.f, 1.f, 0.f);
    std::vector<std::array<int, 3>> triangles;
    for (auto _ : state) {
        triangles.clear();
        if (triangulatePolygon(outline, triangles) != Triangulation::EarClipped) {
            state.SkipWithError("the comb was not ear-clipped");
            return;
        }
        benchmark::DoNotOptimize(triangles.data());
    }
    state.SetItemsProcessed(int64_t(state.iterations()) * int64_t(outline.size()));
}

} // namespace

BENCHMARK(BM_TriangulateComb)->Arg(1003)->Arg(100003)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ObjImport)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond)->Iterations(3);
