// marionette-viewport-bench: how fast the 3D views are, as a user feels it (Google Benchmark;
// needs a display: tools/dev.sh bench runs it under xvfb-run with QT3D_RENDERER=opengl).
//   BM_OpenToFirstFrame/65534   the largest MS3D file the format allows: 65,534 vertices and
//                               65,534 triangles, rigged (32 joints with keys, 1.8 weights):
//                               .ms3d file → Document → viewport shown → first complete frame.
//                               Issue 4 asks for ≤ 2 s after launch.
//   BM_OpenObjToFirstFrame/1000000  a 1M-vertex, 2M-triangle OBJ (about 80 MB): file →
//                               Document → the first complete quad frame. Issue 10 asks for
//                               ≤ 5 s and ≤ 1.2 GB; peak_rss_mb is the process's high-water mark
//                               (run this case alone for it to mean this case).
//   BM_PaintStrokeFrame/65534   one dab of a weight-paint stroke on the largest rig, through the
//                               real main window (mouse move → brush dab → heat-map colours →
//                               the frame that shows them), front view maximised. Issue 7 asks
//                               for ≤ 33 ms.
//   BM_MoveSelectionFrame/65534 dragging all 65,534 vertices of that rigged model with the Move
//                               tool in the maximised front view: one mouse move → the frame
//                               that shows it (the preview re-skins, it does not rebuild).
//                               Issue 9 asks for ≤ 33 ms. Counter idle_frame_ms: a frame of
//                               the same scene with nothing moved (the renderer's own share).
//   BM_OrbitFrame/1000000/Q     one orbit step of the perspective view (mouse move → the frame
//                               that shows it) on a 1M-triangle mesh; Q = 1: quad layout (four
//                               views drawn), Q = 0: the perspective view maximised.
//   BM_RotateDragFrame/65534    one mouse move of a rotate-gizmo drag (the Rotate tool turning the
//                               left shoulder's ring in pose mode) on a 65,534-vertex rigged body,
//                               front view maximised: preview pose, FK + skinning, gizmo rebuilt,
//                               the frame that shows it. Issue 8 asks for ≤ 33 ms.
//   BM_NavigationProxy/1000000/M building the navigation proxy (60k triangles) of a 1M-triangle
//                               mesh: M = 0 our vertex clustering (navigationproxy.h), 1
//                               meshoptimizer's meshopt_simplify (quadric collapses), 2
//                               meshopt_simplifySloppy (its clustering). All keep the original
//                               vertices, so any of them could draw from the skinned buffer.
// Real (wall) time is reported: llvmpipe rasterises on other threads, CPU time of the main thread
// would hide it. A timed frame asks for a capture, then makes the mouse move, and ends when the
// first frame after the move has been drawn, shown and a 64-pixel square of it read back
// (ViewportWidget::captureNextFrame with an action and a region).

#include "../../model/generatedmeshes.h"

#include "model/io/ms3dfile.h"
#include "model/io/ms3dsamplegenerator.h"
#include "model/io/ms3dwriter.h"

#include "editor/application/application.h"
#include "editor/application/editorstate.h"
#include "editor/application/mainwindow.h"
#include "editor/application/modellingcontroller.h"
#include "editor/tools/gizmoview.h"
#include "editor/tools/posetool.h"
#include "editor/tools/rotategizmo.h"
#include "editor/tools/transformtool.h"
#include "editor/viewport/navigationproxy.h"
#include "editor/viewport/viewportwidget.h"
#include "model/document.h"
#include "model/io/formatregistry.h"
#include "model/io/ioerror.h"
#include "model/selection/documentselection.h"
#include "model/weights/weightbrushsettings.h"

#include <QAction>
#include <QApplication>
#include <QElapsedTimer>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>
#include <QWindow>

#include <benchmark/benchmark.h>

#ifdef MARIONETTE_BENCH_HAVE_MESHOPTIMIZER
#include <meshoptimizer.h>
#endif

#include <memory>
#include <string>

using namespace marionette;

namespace {

/// Writes the largest rigged MS3D the format holds into `dir` and returns its path (empty, with
/// `error` set, when it cannot). A rigged torus of 151 × 217 = 32,767 vertices and 65,534
/// triangles, every vertex then doubled and every other triangle moved to the copies (a seam at
/// each edge, as MilkShape writes flat-shaded or UV-split parts): 65,534 vertices.
QString writeLargestRig(const QTemporaryDir &dir, QString *error)
{
    const QString path = dir.filePath(QStringLiteral("largest.ms3d"));
    Ms3dSampleOptions options;
    options.rings = 151;
    options.segments = 217;
    Ms3dFile file = generateMs3dSample(options);
    const int shared = int(file.vertices.size());
    file.vertices.append(QList<Ms3dVertex>(file.vertices));
    if (!file.vertexExtra.records.isEmpty())
        file.vertexExtra.records.append(QList<Ms3dVertexExtraRecord>(file.vertexExtra.records));
    for (int t = 1; t < file.triangles.size(); t += 2) {
        for (quint16 &index : file.triangles[t].vertexIndices)
            index = quint16(index + shared);
    }
    if (file.vertices.size() != 65534 || file.triangles.size() != 65534) {
        *error = QStringLiteral("generated model has the wrong size");
        return {};
    }
    IoError ioError;
    QStringList warnings;
    if (!writeMs3dFile(path, file, Ms3dWriteOptions{}, &ioError, &warnings)) {
        *error = ioError.message();
        return {};
    }
    return path;
}

/// The part of each timed frame read back as proof that it was drawn: 64 pixels square around
/// `centre`. The frame is drawn and shown whole either way; reading all of a 1500 × 950 window
/// back (and converting it) cost about 8 ms of CPU a frame, which no user's frame pays.
QRect proofRegion(const QPoint &centre)
{
    return QRect(centre - QPoint(32, 32), QSize(64, 64));
}

/// Renders until two frames in a row agree, like ViewportWidget::captureFrame, and returns how
/// long after `since` the first of them was delivered: when the user saw the complete frame
/// (the second one only proves it was complete). -1 when no frame came.
double firstCompleteFrameMs(ViewportWidget &viewport, const QElapsedTimer &since, int timeoutMs)
{
    QImage previous = viewport.captureNextFrame(timeoutMs);
    double previousAt = double(since.nsecsElapsed()) / 1e6;
    while (!previous.isNull() && since.elapsed() < timeoutMs) {
        QImage image = viewport.captureNextFrame(timeoutMs);
        if (image.isNull())
            break;
        if (image == previous)
            return previousAt;
        previous = std::move(image);
        previousAt = double(since.nsecsElapsed()) / 1e6;
    }
    return -1;
}

/// writeLargestRig() read back as a document's content; false with `problem` when either fails.
bool readLargestRig(const QTemporaryDir &dir, QString *path, DocumentContent *content,
                    std::string *problem)
{
    QString written;
    *path = writeLargestRig(dir, &written);
    if (path->isEmpty()) {
        *problem = written.toStdString();
        return false;
    }
    IoError error;
    QStringList warnings;
    if (!FormatRegistry::readFile(*path, content, &error, &warnings)) {
        *problem = error.message().toStdString();
        return false;
    }
    return true;
}

void BM_OpenToFirstFrame(benchmark::State &state)
{
    QTemporaryDir dir;
    QString problem;
    const QString path = writeLargestRig(dir, &problem);
    if (path.isEmpty()) {
        state.SkipWithError(problem.toStdString().c_str());
        return;
    }
    for (auto _ : state) {
        auto content = std::make_unique<DocumentContent>(); // as FileLoader: no mesh copies
        IoError error;
        QStringList warnings;
        if (!FormatRegistry::readFile(path, content.get(), &error, &warnings)) {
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

/// The process's peak resident memory (VmHWM) in MiB, or 0 when /proc is not there.
double peakResidentMiB()
{
    QFile status(QStringLiteral("/proc/self/status"));
    if (!status.open(QIODevice::ReadOnly))
        return 0;
    for (const QByteArray &line : status.readAll().split('\n')) {
        if (line.startsWith("VmHWM:"))
            return line.mid(6).trimmed().split(' ').value(0).toDouble() / 1024.0;
    }
    return 0;
}

void BM_OpenObjToFirstFrame(benchmark::State &state)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("large.obj"));
    {
        DocumentContent content;
        content.mesh = testmeshes::bodyTube(1000, 1000); // 1,000,000 vertices, ~2M triangles
        if (int(content.mesh.n_vertices()) != state.range(0)) {
            state.SkipWithError("generated mesh has the wrong size");
            return;
        }
        IoError error;
        QStringList warnings;
        if (!FormatRegistry::writeFile(path, content, {}, &error, &warnings)) {
            state.SkipWithError(error.message().toStdString().c_str());
            return;
        }
    }
    QElapsedTimer phase;
    double readMs = 0, documentMs = 0, viewsMs = 0;
    for (auto _ : state) {
        phase.start();
        // As the editor opens a file (FileLoader): the content on the heap, handed over whole;
        // a DocumentContent moved by value deep-copies its OpenMesh mesh (no move constructor).
        auto content = std::make_unique<DocumentContent>();
        IoError error;
        QStringList warnings;
        if (!FormatRegistry::readFile(path, content.get(), &error, &warnings)) {
            state.SkipWithError(error.message().toStdString().c_str());
            return;
        }
        const double read = double(phase.nsecsElapsed()) / 1e6;
        Document document;
        document.resetContent(std::move(content), path);
        EditorState editorState;
        editorState.setDocument(&document);
        const double documented = double(phase.nsecsElapsed()) / 1e6;
        ViewportWidget viewport(&editorState);
        viewport.resize(1200, 900);
        viewport.show();
        const double shown = firstCompleteFrameMs(viewport, phase, 120000);
        if (shown < 0) {
            state.SkipWithError("no frame rendered");
            return;
        }
        // The time is up to the frame the user saw, not the one that checked it.
        state.SetIterationTime(shown / 1000.0);
        readMs += read;
        documentMs += documented - read;
        viewsMs += shown - documented;
    }
    // Where the time goes: the file read, the document and its posed mesh, the views up to
    // their first complete frame.
    const double runs = double(state.iterations());
    state.counters["read_ms"] = readMs / runs;
    state.counters["document_ms"] = documentMs / runs;
    state.counters["views_ms"] = viewsMs / runs;
    state.counters["peak_rss_mb"] = peakResidentMiB();
}
BENCHMARK(BM_OpenObjToFirstFrame)
    ->Arg(1000000)
    ->Unit(benchmark::kMillisecond)
    ->UseManualTime()
    ->Iterations(1);

void BM_PaintStrokeFrame(benchmark::State &state)
{
    QTemporaryDir dir;
    QString path;
    DocumentContent content;
    if (std::string problem; !readLargestRig(dir, &path, &content, &problem)) {
        state.SkipWithError(problem.c_str());
        return;
    }
    if (int(content.mesh.n_vertices()) != state.range(0)) {
        state.SkipWithError("the rig has the wrong size");
        return;
    }
    MainWindow window;
    window.document()->resetContent(std::move(content), path);
    window.resize(1500, 950);
    window.show();
    if (!QTest::qWaitForWindowExposed(&window)) {
        state.SkipWithError("the window was not shown");
        return;
    }
    ViewportWidget *viewport = window.viewport();
    viewport->maximiseView(ViewKind::Front);
    viewport->frameAll();
    // Paint the first joint (the torus's root bone moves every ring) at 100 % with a 40-pixel
    // brush: every dab changes weights, so every frame has new colours to upload.
    const Rig &rig = window.document()->rig();
    window.editorState()->selectJoint(rig.joints().front().id);
    window.findChild<QAction *>(QStringLiteral("actionToolPaintWeights"))->trigger();
    WeightBrushSettings settings = window.editorState()->brushSettings();
    settings.weight = 1.0;
    settings.strength = 0.5;
    settings.accumulate = true; // each dab paints again, as long strokes over one spot do
    window.editorState()->setBrushSettings(settings);
    window.editorState()->setBrushPixelRadius(40);
    if (viewport->captureFrame(60000).isNull()) {
        state.SkipWithError("no frame rendered");
        return;
    }
    QWindow *render = viewport->renderWindow();
    const QPoint centre = viewport->viewRect(ViewKind::Front).center();
    const QRect proof = proofRegion(centre);
    QTest::mousePress(render, Qt::LeftButton, Qt::NoModifier, centre);
    int step = 0;
    for (auto _ : state) {
        ++step;
        // Back and forth over the mesh, 12 px a move: more than the spacing, one dab per move.
        const int offset = 12 * ((step % 40) < 20 ? step % 20 : 20 - step % 20) - 120;
        const auto move = [&] { QTest::mouseMove(render, centre + QPoint(offset, 0)); };
        if (viewport->captureNextFrame(60000, move, proof).isNull()) {
            state.SkipWithError("no frame rendered");
            break;
        }
    }
    QTest::mouseRelease(render, Qt::LeftButton, Qt::NoModifier, centre);
    if (window.document()->undoStack()->count() != 1)
        state.SkipWithError("the stroke did not end as one undo step");
    state.counters["fps"] =
        benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PaintStrokeFrame)
    ->Arg(65534)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(40);

void BM_MoveSelectionFrame(benchmark::State &state)
{
    QTemporaryDir dir;
    QString path;
    DocumentContent content;
    if (std::string problem; !readLargestRig(dir, &path, &content, &problem)) {
        state.SkipWithError(problem.c_str());
        return;
    }
    Document document;
    document.resetContent(std::move(content), path);
    if (int(document.mesh().n_vertices()) != state.range(0)) {
        state.SkipWithError("the model has the wrong size");
        return;
    }
    EditorState editorState;
    editorState.setDocument(&document);
    ModellingController modelling(&editorState);
    TransformTool move(TransformTool::Mode::Move, &editorState, &modelling);
    editorState.setSelectionMode(SelectionMode::Vertices);
    editorState.setActiveTool(&move);
    DocumentSelection::selectAllVertices(document);
    ViewportWidget viewport(&editorState);
    viewport.resize(1200, 900);
    viewport.show();
    viewport.maximiseView(ViewKind::Front);
    viewport.frameAll();
    if (viewport.captureFrame(60000).isNull()) {
        state.SkipWithError("no frame rendered");
        return;
    }
    QWindow *window = viewport.renderWindow();
    const QPoint start = viewport.viewRect(ViewKind::Front).center();
    const QRect proof = proofRegion(start);
    // For reference: a frame of the same scene with nothing changed (the renderer's share; a
    // capture makes Qt3D draw the frame even though nothing moved).
    QElapsedTimer idle;
    idle.start();
    constexpr int kIdleFrames = 5;
    for (int i = 0; i < kIdleFrames; ++i)
        viewport.captureNextFrame(60000, {}, proof);
    state.counters["idle_frame_ms"] = double(idle.elapsed()) / kIdleFrames;
    QTest::mousePress(window, Qt::LeftButton, Qt::NoModifier, start);
    int step = 0;
    for (auto _ : state) {
        ++step;
        const auto move = [&] {
            QTest::mouseMove(window, start + QPoint(2 * (step % 80), step % 7));
        };
        if (viewport.captureNextFrame(60000, move, proof).isNull()) {
            state.SkipWithError("no frame rendered");
            break;
        }
    }
    QTest::mouseRelease(window, Qt::LeftButton, Qt::NoModifier, start + QPoint(10, 0));
    if (document.undoStack()->count() != 1)
        state.SkipWithError("the drag did not end as one undo step");
    state.counters["fps"] =
        benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_MoveSelectionFrame)
    ->Arg(65534)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(30);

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
    if (state.range(1) == 0)
        viewport.maximiseView(ViewKind::Perspective);
    viewport.frameAll();
    if (viewport.captureFrame(60000).isNull()) {
        state.SkipWithError("no frame rendered");
        return;
    }
    // Orbit with the mouse like a user: each move changes the camera, the on-demand renderer
    // draws, the capture waits for that frame.
    QWindow *window = viewport.renderWindow();
    const QPoint start = viewport.viewRect(ViewKind::Perspective).center();
    const QRect proof = proofRegion(start);
    QTest::mousePress(window, Qt::LeftButton, Qt::NoModifier, start);
    int step = 0;
    for (auto _ : state) {
        ++step;
        const auto move = [&] { QTest::mouseMove(window, start + QPoint(4 * (step % 60), 0)); };
        if (viewport.captureNextFrame(60000, move, proof).isNull()) {
            state.SkipWithError("no frame rendered");
            break;
        }
    }
    QTest::mouseRelease(window, Qt::LeftButton, Qt::NoModifier, start);
    state.counters["fps"] =
        benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_OrbitFrame)
    ->Args({1000000, 1})
    ->Args({1000000, 0})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(20);

void BM_RotateDragFrame(benchmark::State &state)
{
    const int around = 217; // 217 × 302 = 65,534 vertices
    Document document;
    document.resetContent(testmeshes::riggedBody(around, int(state.range(0)) / around, false));
    if (int(document.mesh().n_vertices()) != state.range(0)) {
        state.SkipWithError("generated mesh has the wrong size");
        return;
    }
    EditorState editorState;
    editorState.setDocument(&document);
    PoseTool tool(&editorState);
    editorState.setPoseMode(true);
    editorState.setActiveTool(&tool);
    JointId shoulder = document.rig().findByHanimName(QStringLiteral("l_shoulder"));
    if (!shoulder.isValid())
        shoulder = document.rig().joints().back().id;
    editorState.selectJoint(shoulder);
    ViewportWidget viewport(&editorState);
    viewport.resize(1200, 900);
    viewport.show();
    viewport.maximiseView(ViewKind::Front);
    viewport.frameAll();
    if (viewport.captureFrame(60000).isNull()) {
        state.SkipWithError("no frame rendered");
        return;
    }
    GizmoView view;
    view.viewProjection = viewport.viewProjection(ViewKind::Front);
    const QRect rect = viewport.viewRect(ViewKind::Front);
    view.size = Eigen::Vector2d(rect.width(), rect.height());
    const std::optional<RotateGizmo> gizmo =
        RotateGizmo::build(document.rig(), document.rig().posedWorldMatrices(), shoulder, view);
    if (!gizmo) {
        state.SkipWithError("no rotate gizmo");
        return;
    }
    // Grab the ring at 45° and go round it, one step of 2° per frame.
    const Eigen::Vector2d centre = view.project(gizmo->centre()).head<2>();
    const double radius = gizmo->radius() / view.unitsPerPixel(gizmo->centre());
    const auto at = [&](double degrees) {
        const double a = degrees * 3.14159265358979 / 180.0;
        return QPoint(int(centre.x() + radius * std::cos(a)),
                      int(centre.y() - radius * std::sin(a))) +
               rect.topLeft();
    };
    QWindow *window = viewport.renderWindow();
    const QRect proof = proofRegion(rect.center());
    QTest::mousePress(window, Qt::LeftButton, Qt::NoModifier, at(45.0));
    if (!tool.isDragging()) {
        state.SkipWithError("the press did not grab a ring");
        return;
    }
    int step = 0;
    for (auto _ : state) {
        ++step;
        const auto move = [&] { QTest::mouseMove(window, at(45.0 + 2.0 * (step % 60))); };
        if (viewport.captureNextFrame(60000, move, proof).isNull()) {
            state.SkipWithError("no frame rendered");
            break;
        }
    }
    QTest::mouseRelease(window, Qt::LeftButton, Qt::NoModifier, at(45.0));
    state.counters["fps"] =
        benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RotateDragFrame)
    ->Arg(65534)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(30);

void BM_NavigationProxy(benchmark::State &state)
{
    const Mesh mesh = testmeshes::bodyTube(1000, 501); // 1,000,000 triangles
    std::vector<float> positions;
    for (auto vh : mesh.vertices()) {
        const auto p = mesh.point(vh);
        positions.insert(positions.end(), {p[0], p[1], p[2]});
    }
    std::vector<std::uint32_t> triangles;
    for (auto fh : mesh.faces()) {
        for (auto vh : mesh.fv_range(fh))
            triangles.push_back(std::uint32_t(vh.idx()));
    }
    if (int(triangles.size() / 3) != state.range(0)) {
        state.SkipWithError("generated mesh has the wrong size");
        return;
    }
    const std::size_t target = 60000;
    std::size_t kept = 0;
    for (auto _ : state) {
        if (state.range(1) == 0) {
            kept = clusteredTriangles(positions, triangles, target).size() / 3;
        } else {
#ifdef MARIONETTE_BENCH_HAVE_MESHOPTIMIZER
            std::vector<std::uint32_t> out(triangles.size());
            const std::size_t vertices = positions.size() / 3;
            kept = (state.range(1) == 1
                        ? meshopt_simplify(out.data(), triangles.data(), triangles.size(),
                                           positions.data(), vertices, 3 * sizeof(float),
                                           3 * target, 1.0f)
                        : meshopt_simplifySloppy(out.data(), triangles.data(), triangles.size(),
                                                 positions.data(), vertices, 3 * sizeof(float),
                                                 3 * target, 1.0f, nullptr)) /
                   3;
#else
            state.SkipWithError("built without meshoptimizer");
            return;
#endif
        }
        benchmark::DoNotOptimize(kept);
    }
    state.counters["triangles"] = double(kept);
}
BENCHMARK(BM_NavigationProxy)
    ->Args({1000000, 0})
    ->Args({1000000, 1})
    ->Args({1000000, 2})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

} // namespace

int main(int argc, char **argv)
{
    qputenv("QT3D_RENDERER",
            qgetenv("QT3D_RENDERER").isEmpty() ? "opengl" : qgetenv("QT3D_RENDERER"));
    // The main window reads and writes settings and autosaves: keep the user's own out of it.
    QStandardPaths::setTestModeEnabled(true);
    QApplication app(argc, argv);
    Application::initResources();
    Application::setIdentity();
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv))
        return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
