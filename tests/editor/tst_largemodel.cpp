// The largest model an MS3D file holds (65,534 vertices, rigged, 4 weights a vertex) is drawn
// in the 3D views. How fast is measured by marionette-viewport-bench (BM_OpenToFirstFrame,
// BM_OrbitFrame), not here.

#include "../model/generatedmeshes.h"

#include "editor/application/editorstate.h"
#include "editor/viewport/viewportwidget.h"
#include "model/document.h"

#include <QLocale>
#include <QSignalSpy>
#include <QTest>
#include <QWindow>

#include <algorithm>
#include <cmath>
#include <memory>

using namespace marionette;

namespace {

int channelDistance(QRgb a, QRgb b)
{
    return std::max({std::abs(qRed(a) - qRed(b)), std::abs(qGreen(a) - qGreen(b)),
                     std::abs(qBlue(a) - qBlue(b))});
}

} // namespace

class TestLargeModel : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void largestMs3dSizedModelIsDrawn();
    void texturedShadingSaysWhenAMeshIsTooBigForIt();
};

void TestLargeModel::largestMs3dSizedModelIsDrawn()
{
    // 217 × 302 = 65,534 vertices, 130,634 triangles, the 18 LOA 1 joints, 4 weights a vertex.
    DocumentContent content = testmeshes::riggedBody(217, 302, false);
    QCOMPARE(int(content.mesh.n_vertices()), 65534);
    Document document;
    document.resetContent(std::move(content));
    EditorState state;
    state.setDocument(&document);

    ViewportWidget viewport(&state);
    viewport.resize(1200, 900);
    viewport.show();
    const QImage frame = viewport.captureFrame(30000);
    QVERIFY(!frame.isNull());

    // It shows the body: the middle of the front view is not the background of its corner.
    const QRect front = viewport.viewRect(ViewKind::Front);
    const QPointF middle = viewport.projectToWindow(ViewKind::Front, Eigen::Vector3d(0, 0.8, 0));
    QVERIFY(front.contains(middle.toPoint()));
    QVERIFY(channelDistance(frame.pixel(middle.toPoint()),
                            frame.pixel(front.topRight() + QPoint(-5, 40))) > 40);
}

void TestLargeModel::texturedShadingSaysWhenAMeshIsTooBigForIt()
{
    // 1,000 × 202 vertices: 402,000 triangles, above the per-corner layout's limit.
    Document document;
    DocumentContent content;
    content.mesh = testmeshes::bodyTube(1000, 202);
    QVERIFY(content.mesh.n_faces() > ViewportWidget::kTexturedTriangleLimit);
    document.resetContent(std::move(content));
    EditorState state;
    state.setDocument(&document);
    ViewportWidget viewport(&state);
    viewport.resize(800, 600);
    viewport.show();
    QVERIFY(!viewport.captureFrame(30000).isNull());
    QSignalSpy problems(&viewport, &ViewportWidget::textureProblems);
    state.setShadingMode(ShadingMode::Textured);
    QTRY_COMPARE(problems.count(), 1);
    const QString message = problems.front().front().toStringList().join(QLatin1Char(' '));
    QVERIFY2(message.contains(QLocale().toString(qulonglong(402000))) &&
                 message.contains(QStringLiteral("solid")),
             qPrintable(message));
    // Still drawn (solid), and no textured parts.
    QVERIFY(!viewport.captureFrame(30000).isNull());
    QCOMPARE(viewport.texturedPartCount(), 0);
    // A mesh under the limit says nothing.
    problems.clear();
    state.setShadingMode(ShadingMode::Solid);
    DocumentContent small;
    small.mesh = testmeshes::bodyTube(40, 20);
    document.resetContent(std::move(small));
    state.setShadingMode(ShadingMode::Textured);
    QVERIFY(!viewport.captureFrame(30000).isNull());
    QCOMPARE(problems.count(), 0);
}

QTEST_MAIN(TestLargeModel)
#include "tst_largemodel.moc"
