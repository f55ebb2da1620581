// marionette-viewport-bench: how fast the 3D views are, as a user feels it (Google Benchmark;
// needs a display: tools/dev.sh bench runs it under xvfb-run with QT3D_RENDERER=opengl).
//   BM_OpenToFirstFrame/65534   the largest vertex count an MS3D file holds (rigged, 4 weights
//                               a vertex): .ms3d file → Document → viewport shown → first
//                               complete frame. Issue 4 asks for ≤ 2 s after launch.
//   BM_OrbitFrame/1000000       one orbit step of the perspective view (mouse move → the frame
//                               that shows it) on a 1M-triangle mesh, quad layout.
// Real (wall) time is reported: llvmpipe renders on other threads, CPU time of the main thread
// would hide it.

#include "../../model/generatedmeshes.h"

#include "editor/application.h"
#include "editor/editorstate.h"
#include "editor/viewport/viewportwidget.h"
#include "model/document.h"
#include "model/io/formatregistry.h"
#include "model/io/ioerror.h"

#include <QApplication>
#include <QTemporaryDir>
#include <QTest>
#include <QWindow>

#include <benchmark/benchmark.h>

#include <memory>

using namespace marionette;

namespace {

void BM_OpenToFirstFrame(benchmark::State &state)
{
    // 217 × 302 = 65,534 vertices, 130,634 triangles, the 18 LOA 1 joints.
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("largest.ms3d"));
    {
        DocumentContent content = testmeshes::riggedBody(217, 302, false);
        if (int(content.mesh.n_vertices()) != state.range(0)) {
            state.SkipWithError("generated model has the wrong size");
            return;
        }
        IoError error;
        QStringList warnings;
        if (!FormatRegistry::writeFile(path, content, WriteOptions{}, &error, &warnings)) {
            state.SkipWithError(error.message().toStdString().c_str());
            return;
        }
    }
    for (auto _ : state) {
        DocumentContent content;
        IoError error;
        QStringList warnings;
        if (!FormatRegistry::readFile(path, &content, &error, &warnings)) {
            state.SkipWithError(error.message().toStdString().c_str());
            return;
        }
        Document document;
        document.resetContent(std::move(content), path);
        EditorState editorState;
        editorState.setDocument(&document);
        ViewportWidget viewport(&editorState);
        viewport.resize(1200, 900);
        viewport.show();
        // captureFrame renders until two frames agree: everything (mesh, bones, grid) is in it.
        if (viewport.captureFrame(30000).isNull()) {
            state.SkipWithError("no frame rendered");
            return;
        }
    }
}
BENCHMARK(BM_OpenToFirstFrame)
    ->Arg(65534)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(3);

void BM_OrbitFrame(benchmark::State &state)
{
    Document document;
    {
        DocumentContent content;
        content.mesh = testmeshes::bodyTube(1000, 501); // 1,000,000 triangles, 501,000 vertices
        if (int(content.mesh.n_faces()) != state.range(0)) {
            state.SkipWithError("generated mesh has the wrong size");
            return;
        }
        document.resetContent(std::move(content));
    }
    EditorState editorState;
    editorState.setDocument(&document);
    ViewportWidget viewport(&editorState);
    viewport.resize(1200, 900);
    viewport.show();
    viewport.frameAll();
    if (viewport.captureFrame(60000).isNull()) {
        state.SkipWithError("no frame rendered");
        return;
    }
    // Orbit with the mouse like a user: each move changes the camera, the on-demand renderer
    // draws, the capture waits for that frame.
    QWindow *window = viewport.renderWindow();
    const QPoint start = viewport.viewRect(ViewKind::Perspective).center();
    QTest::mousePress(window, Qt::LeftButton, Qt::NoModifier, start);
    int step = 0;
    for (auto _ : state) {
        ++step;
        QTest::mouseMove(window, start + QPoint(4 * (step % 60), 0));
        if (viewport.captureNextFrame(60000).isNull()) {
            state.SkipWithError("no frame rendered");
            break;
        }
    }
    QTest::mouseRelease(window, Qt::LeftButton, Qt::NoModifier, start);
    state.counters["fps"] =
        benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_OrbitFrame)
    ->Arg(1000000)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(20);

} // namespace

int main(int argc, char **argv)
{
    qputenv("QT3D_RENDERER",
            qgetenv("QT3D_RENDERER").isEmpty() ? "opengl" : qgetenv("QT3D_RENDERER"));
    QApplication app(argc, argv);
    Application::initResources();
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv))
        return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
