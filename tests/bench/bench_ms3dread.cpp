// MS3D at the document level, side by side with Assimp on the same bytes:
// * BM_Ms3dRead: file → complete Document (raw parse, OpenMesh mesh with per-corner normals
//   and UVs, rig, weights, keys, Marionette block; then the Document takes it over).
// * BM_Ms3dWrite: Document content → file (contentToMs3d, the writer, QSaveFile).
// * BM_AssimpMs3dRead: Assimp::Importer::ReadFile with no post-processing (libassimp-dev).
// The file is MARIONETTE_BENCH_MS3D when set, else generateMs3dSample()'s rigged torus
// (16,000 vertices, 32,000 triangles, 32 joints with keys, 1.8 weights) written once, in
// compatible form (Assimp refuses comments), to a temporary folder. Every case reads that one
// file, so both readers parse exactly the same bytes. (Assimp also refuses files with more than
// 32,767 triangles; Marionette reads the format's 65,534.)

#include "model/document.h"
#include "model/documentcontent.h"
#include "model/io/formatregistry.h"
#include "model/io/ms3dsamplegenerator.h"
#include "model/io/ms3dwriter.h"
#include "model/meshproperties.h"

#include "benchutil.h"

#include <QFile>
#include <QFileInfo>
#include <QTemporaryDir>

#ifdef MARIONETTE_BENCH_HAVE_ASSIMP
#include <assimp/Importer.hpp>
#include <assimp/scene.h>
#endif

#include <cstdlib>
#include <memory>

namespace {

using namespace marionette;

struct BenchFile
{
    QString path;
    std::string label;
    std::int64_t bytes = 0;
    int vertices = 0;
    int triangles = 0;
    QString error; ///< why the file is unusable, empty when it is fine
};

const BenchFile &benchFile()
{
    static std::unique_ptr<QTemporaryDir> dir;
    static BenchFile file;
    static bool made = false;
    if (made)
        return file;
    made = true;
    if (const char *env = std::getenv("MARIONETTE_BENCH_MS3D"); env && *env) {
        file.path = QString::fromLocal8Bit(env);
        file.label = QFileInfo(file.path).fileName().toStdString();
    } else {
        dir = std::make_unique<QTemporaryDir>();
        file.path = dir->filePath(QStringLiteral("torus16000.ms3d"));
        file.label = "generated torus, compatible";
        Ms3dWriteOptions options;
        options.compatible = true;
        IoError error;
        if (!writeMs3dFile(file.path, generateMs3dSample(), options, &error, nullptr))
            file.error = error.message();
    }
    DocumentContent content;
    IoError error;
    if (file.error.isEmpty() && !FormatRegistry::readFile(file.path, &content, &error, nullptr))
        file.error = error.message();
    file.bytes = QFileInfo(file.path).size();
    file.vertices = meshprops::sourceVertexCount(content.mesh);
    file.triangles = static_cast<int>(content.mesh.n_faces());
    return file;
}

bool skipIfUnusable(benchmark::State &state, const BenchFile &file)
{
    if (file.error.isEmpty())
        return false;
    state.SkipWithError(file.error.toStdString().c_str());
    return true;
}

void setCounters(benchmark::State &state, const BenchFile &file)
{
    state.SetBytesProcessed(std::int64_t(state.iterations()) * file.bytes);
    benchsupport::setTimePerItem(state, "per_vertex", double(file.vertices));
    state.counters["triangles"] = double(file.triangles);
    state.SetLabel(file.label);
}

void BM_Ms3dRead(benchmark::State &state)
{
    const BenchFile &file = benchFile();
    if (skipIfUnusable(state, file))
        return;
    // Each iteration opens the file into a new Document, which then replaces the previous one,
    // as the editor does (the open document stays until the new one has loaded) and as the
    // Assimp case does (the importer keeps its scene until the next ReadFile frees it). Freeing
    // everything every time instead would measure glibc returning the heap to the kernel and
    // faulting it in again, not the reader.
    std::unique_ptr<Document> open;
    for (auto _ : state) {
        // As FileLoader and FileController do: the content is read into its final place and
        // handed to the Document by pointer (no mesh copy).
        auto content = std::make_unique<DocumentContent>();
        IoError error;
        const bool ok = FormatRegistry::readFile(file.path, content.get(), &error, nullptr);
        auto document = std::make_unique<Document>();
        document->resetContent(std::move(content), file.path);
        open = std::move(document);
        benchmark::DoNotOptimize(ok);
        benchmark::DoNotOptimize(open->mesh().n_faces());
    }
    setCounters(state, file);
}
BENCHMARK(BM_Ms3dRead)->Arg(16000)->Unit(benchmark::kMicrosecond);

/// The same without the Document: file → DocumentContent (mesh, rig, weights, keys), to show
/// what making it the open Document adds.
void BM_Ms3dReadContent(benchmark::State &state)
{
    const BenchFile &file = benchFile();
    if (skipIfUnusable(state, file))
        return;
    std::unique_ptr<DocumentContent> open;
    for (auto _ : state) {
        auto content = std::make_unique<DocumentContent>();
        IoError error;
        const bool ok = FormatRegistry::readFile(file.path, content.get(), &error, nullptr);
        open = std::move(content);
        benchmark::DoNotOptimize(ok);
        benchmark::DoNotOptimize(open->mesh.n_faces());
    }
    setCounters(state, file);
}
BENCHMARK(BM_Ms3dReadContent)->Arg(16000)->Unit(benchmark::kMicrosecond);

void BM_Ms3dWrite(benchmark::State &state)
{
    const BenchFile &file = benchFile();
    if (skipIfUnusable(state, file))
        return;
    Document document;
    {
        DocumentContent content;
        FormatRegistry::readFile(file.path, &content, nullptr, nullptr);
        document.resetContent(std::move(content), file.path);
    }
    QTemporaryDir dir;
    const QString out = dir.filePath(QStringLiteral("written.ms3d"));
    for (auto _ : state) {
        IoError error;
        const bool ok = FormatRegistry::writeFile(out, document.content(), {}, &error, nullptr);
        benchmark::DoNotOptimize(ok);
    }
    setCounters(state, file);
}
BENCHMARK(BM_Ms3dWrite)->Arg(16000)->Unit(benchmark::kMicrosecond);

#ifdef MARIONETTE_BENCH_HAVE_ASSIMP
void BM_AssimpMs3dRead(benchmark::State &state)
{
    const BenchFile &file = benchFile();
    if (skipIfUnusable(state, file))
        return;
    // One importer for every iteration (its loaders are registered once, as our registry is);
    // each ReadFile frees the previous scene.
    Assimp::Importer importer;
    const std::string path = QFile::encodeName(file.path).toStdString();
    if (!importer.ReadFile(path, 0)) {
        state.SkipWithError(importer.GetErrorString());
        return;
    }
    for (auto _ : state) {
        const aiScene *scene = importer.ReadFile(path, 0);
        benchmark::DoNotOptimize(scene);
    }
    setCounters(state, file);
}
BENCHMARK(BM_AssimpMs3dRead)->Arg(16000)->Unit(benchmark::kMicrosecond);
#endif

} // namespace
