// Speed of the 3D views, measured (printed), never asserted: the time from creating the viewport
// on a 65,534-vertex rigged document (the most vertices an MS3D file holds) to its first
// captured frame, and the frame time while orbiting a 1M-triangle mesh. The first check runs
// in every test run (and asserts that the big model is drawn); the orbit measurement takes a
// while under llvmpipe and runs only with MARIONETTE_MEASURE=1:
//   MARIONETTE_MEASURE=1 ctest --test-dir <build> -R tst_viewportspeed -V

#include "../model/generatedmeshes.h"

#include "editor/editorstate.h"
#include "editor/viewport/navigationproxy.h"
#include "editor/viewport/viewportwidget.h"
#include "model/document.h"

#include <QElapsedTimer>

#include <sys/resource.h>
#include <QTest>
#include <QWindow>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

using namespace marionette;

namespace {

/// CPU time of the whole process (all threads, llvmpipe's included), in milliseconds: on a
/// shared machine the wall-clock time depends on the load, this does much less.
double processCpuMs()
{
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return (usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) * 1e3 +
           (usage.ru_utime.tv_usec + usage.ru_stime.tv_usec) / 1e3;
}

int channelDistance(QRgb a, QRgb b)
{
    return std::max({std::abs(qRed(a) - qRed(b)), std::abs(qGreen(a) - qGreen(b)),
                     std::abs(qBlue(a) - qBlue(b))});
}

} // namespace

class TestViewportSpeed : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void firstFrameOfLargestMs3dSizedModel();
    void orbitMillionTriangles_data();
    void orbitMillionTriangles();
    void cleanupTestCase();

private:
    std::unique_ptr<Document> m_document;
    std::unique_ptr<EditorState> m_state;
    std::unique_ptr<ViewportWidget> m_viewport;
};

void TestViewportSpeed::cleanupTestCase()
{
    m_viewport.reset();
    m_state.reset();
    m_document.reset();
}

void TestViewportSpeed::firstFrameOfLargestMs3dSizedModel()
{
    // 217 × 302 = 65,534 vertices, 130,634 triangles, the 18 LOA 1 joints, 4 weights a vertex.
    DocumentContent content = testmeshes::riggedBody(217, 302, false);
    QCOMPARE(int(content.mesh.n_vertices()), 65534);
    Document document;
    document.resetContent(std::move(content));
    EditorState state;
    state.setDocument(&document);

    QElapsedTimer timer;
    timer.start();
    const double cpuStart = processCpuMs();
    ViewportWidget viewport(&state);
    viewport.resize(1200, 900);
    viewport.show();
    const qint64 createdMs = timer.elapsed();
    const QImage first = viewport.captureNextFrame(30000);
    const qint64 firstMs = timer.elapsed();
    const QImage frame = viewport.captureFrame(30000);
    const qint64 completeMs = timer.elapsed();
    const double cpuMs = processCpuMs() - cpuStart;
    QVERIFY(!frame.isNull());
    qInfo("65,534-vertex rigged model, %d x %d window: widget created and shown in %lld ms, first "
          "frame drawn at %lld ms, complete frame (everything in it) at %lld ms; %.0f ms of CPU",
          frame.width(), frame.height(), createdMs, firstMs, completeMs, cpuMs);

    // It shows the body: the middle of the front view is not the background of its corner.
    const QRect front = viewport.viewRect(ViewKind::Front);
    const QPointF middle = viewport.projectToWindow(ViewKind::Front, Eigen::Vector3d(0, 0.8, 0));
    QVERIFY(front.contains(middle.toPoint()));
    QVERIFY(channelDistance(frame.pixel(middle.toPoint()),
                            frame.pixel(front.topRight() + QPoint(-5, 40))) > 40);
}

void TestViewportSpeed::orbitMillionTriangles_data()
{
    QTest::addColumn<bool>("maximised");
    QTest::newRow("quad") << false;
    QTest::newRow("perspective maximised") << true;

}

void TestViewportSpeed::orbitMillionTriangles()
{
    if (qEnvironmentVariableIntValue("MARIONETTE_MEASURE") != 1)
        QSKIP("a measurement: set MARIONETTE_MEASURE=1 to run it");
    QFETCH(bool, maximised);
    std::unique_ptr<Document> &document = m_document;
    std::unique_ptr<EditorState> &state = m_state;
    std::unique_ptr<ViewportWidget> &viewport = m_viewport;
    if (!viewport) {
        QElapsedTimer build;
        build.start();
        DocumentContent content;
        content.mesh = testmeshes::bodyTube(1000, 501); // 1,000,000 triangles, 501,000 vertices
        QCOMPARE(int(content.mesh.n_faces()), 1000000);
        {
            std::vector<float> positions;
            std::vector<std::uint32_t> triangles;
            for (const auto v : content.mesh.vertices())
                for (int k = 0; k < 3; ++k)
                    positions.push_back(content.mesh.point(v)[k]);
            for (const auto face : content.mesh.faces())
                for (const auto v : content.mesh.fv_range(face))
                    triangles.push_back(std::uint32_t(v.idx()));
            QElapsedTimer proxyTimer;
            proxyTimer.start();
            const size_t proxy = clusteredTriangles(positions, triangles, 60000).size() / 3;
            qInfo("navigation proxy: %zu triangles, built in %lld ms", proxy, proxyTimer.elapsed());
        }
        document = std::make_unique<Document>();
        document->resetContent(std::move(content));
        state = std::make_unique<EditorState>();
        state->setDocument(document.get());
        const qint64 buildMs = build.elapsed();
        QElapsedTimer first;
        first.start();
        viewport = std::make_unique<ViewportWidget>(state.get());
        viewport->resize(1200, 900);
        viewport->show();
        QVERIFY(!viewport->captureFrame(60000).isNull());
        qInfo("1M triangles: mesh generated in %lld ms, first frame %lld ms", buildMs,
              first.elapsed());
    }
    if (maximised)
        viewport->maximiseView(ViewKind::Perspective);
    else
        viewport->showQuad();
    viewport->frameAll();
    QVERIFY(!viewport->captureFrame(60000).isNull());

    // Orbit with the mouse like a user, one frame per mouse move: each move changes the camera,
    // the on-demand renderer draws, the capture waits for that frame.
    QWindow *window = viewport->renderWindow();
    const QPoint start = viewport->viewRect(ViewKind::Perspective).center();
    QTest::mousePress(window, Qt::LeftButton, Qt::NoModifier, start);
    constexpr int kFrames = 20;
    QElapsedTimer timer;
    timer.start();
    const double cpuStart = processCpuMs();
    for (int i = 1; i <= kFrames; ++i) {
        QTest::mouseMove(window, start + QPoint(6 * i, 0));
        QVERIFY(!viewport->captureNextFrame(60000).isNull());
    }
    const double msPerFrame = double(timer.elapsed()) / kFrames;
    const double cpuPerFrame = (processCpuMs() - cpuStart) / kFrames;
    QTest::mouseRelease(window, Qt::LeftButton, Qt::NoModifier, start + QPoint(6 * kFrames, 0));
    qInfo("orbiting 1M triangles (%s): %.1f ms per frame (%.1f frames per second), %.1f ms of "
          "CPU per frame",
          QTest::currentDataTag(), msPerFrame, 1000.0 / msPerFrame, cpuPerFrame);
}

QTEST_MAIN(TestViewportSpeed)
#include "tst_viewportspeed.moc"
