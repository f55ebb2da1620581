// The raw MS3D codec: bytes → Ms3dFile (validated) and Ms3dFile → bytes, on the generated
// rigged torus of generateMs3dSample() (16,000 vertices, 32,000 triangles, 32 joints with keys,
// 1.8 weights, comments), which the document-level BM_Ms3dRead also uses. Set
// MARIONETTE_BENCH_MS3D=FILE to measure a real file instead (the case name keeps its size
// argument; the label names the file).

#include "model/io/ms3dreader.h"
#include "model/io/ms3dsamplegenerator.h"
#include "model/io/ms3dwriter.h"

#include "benchutil.h"

#include <QFile>

#include <cstdlib>

namespace {

using namespace marionette;

struct CodecInput
{
    QByteArray bytes;
    Ms3dFile file;
    std::string label;
};

/// The bytes and the parsed structure for a case of `vertices` generated vertices (160 rings).
const CodecInput &input(int vertices)
{
    static CodecInput cached;
    static int cachedFor = -1;
    if (cachedFor == vertices)
        return cached;
    cachedFor = vertices;
    cached = CodecInput();
    if (const char *path = std::getenv("MARIONETTE_BENCH_MS3D"); path && *path) {
        QFile f(QString::fromLocal8Bit(path));
        if (f.open(QIODevice::ReadOnly))
            cached.bytes = f.readAll();
        cached.label = path;
    } else {
        Ms3dSampleOptions options;
        options.rings = 160;
        options.segments = vertices / 160;
        cached.bytes = writeMs3d(generateMs3dSample(options));
        cached.label = "generated torus";
    }
    IoError error;
    if (!readMs3d(cached.bytes, QString::fromStdString(cached.label), &cached.file, &error,
                  nullptr))
        cached.label += " (unreadable: " + error.message().toStdString() + ")";
    return cached;
}

void BM_Ms3dRawRead(benchmark::State &state)
{
    const CodecInput &in = input(int(state.range(0)));
    const QString name = QStringLiteral("bench.ms3d");
    for (auto _ : state) {
        Ms3dFile file;
        IoError error;
        const bool ok = readMs3d(in.bytes, name, &file, &error, nullptr);
        benchmark::DoNotOptimize(ok);
        benchmark::DoNotOptimize(file.vertices.constData());
    }
    state.SetBytesProcessed(std::int64_t(state.iterations()) * in.bytes.size());
    benchsupport::setTimePerItem(state, "per_vertex", double(in.file.vertices.size()));
    state.counters["triangles"] = double(in.file.triangles.size());
    state.SetLabel(in.label);
}
BENCHMARK(BM_Ms3dRawRead)->Arg(16000)->Unit(benchmark::kMicrosecond);

void BM_Ms3dRawWrite(benchmark::State &state)
{
    const CodecInput &in = input(int(state.range(0)));
    for (auto _ : state) {
        const QByteArray bytes = writeMs3d(in.file);
        benchmark::DoNotOptimize(bytes.constData());
    }
    state.SetBytesProcessed(std::int64_t(state.iterations()) * in.bytes.size());
    benchsupport::setTimePerItem(state, "per_vertex", double(in.file.vertices.size()));
    state.counters["triangles"] = double(in.file.triangles.size());
    state.SetLabel(in.label);
}
BENCHMARK(BM_Ms3dRawWrite)->Arg(16000)->Unit(benchmark::kMicrosecond);

} // namespace
