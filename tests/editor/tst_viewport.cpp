// The 3D views as a user sees them: rendered pixels (QRenderCapture) of the sample humanoid in
// the quad layout, under Xvfb with the OpenGL renderer.

#include "viewporttesthelpers.h"

#include "model/commands/addreferenceimagecommand.h"
#include "model/commands/documentcommand.h"
#include "model/commands/setposecommand.h"
#include "model/commands/setreferenceimagecommand.h"
#include "model/meshgeometry.h"

#include <QBuffer>
#include <QElapsedTimer>
#include <QPainter>
#include <QSignalSpy>
#include <QUndoStack>

#include <numbers>

using namespace marionette;
using namespace marionette::testing;

namespace {

/// Extent of the rest mesh along model axes `h` (screen horizontal) and `v` (screen vertical).
Eigen::Vector2d meshExtent(const Mesh &mesh, int h, int v)
{
    Eigen::AlignedBox3d box;
    for (const auto vh : mesh.vertices()) {
        const auto &p = mesh.point(vh);
        box.extend(Eigen::Vector3d(p[0], p[1], p[2]));
    }
    return {box.sizes()[h], box.sizes()[v]};
}

bool isOrange(const QColor &c)
{
    return c.hsvSaturation() > 120 && c.value() > 120 && c.hsvHue() >= 12 && c.hsvHue() <= 45;
}

bool isBlue(const QColor &c)
{
    return c.hsvSaturation() > 90 && c.value() > 90 && c.hsvHue() >= 195 && c.hsvHue() <= 235;
}

bool isRed(const QColor &c)
{
    return c.red() > 150 && c.green() < 90 && c.blue() < 90;
}

QByteArray redSquarePng()
{
    QImage image(64, 64, QImage::Format_RGB32);
    image.fill(QColor(255, 0, 0));
    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    image.save(&buffer, "PNG");
    return bytes;
}

} // namespace

class TestViewport : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void initTestCase();
    void init();

    void mannequinFillsEachOrthographicView_data();
    void mannequinFillsEachOrthographicView();
    void viewsLookFromTheDocumentedSides();
    void selectedJointIsHighlighted();
    void maximiseAndRestore();
    void wireframeFillsFewerPixels();
    void xrayShowsJointsInsideTheMesh();
    void bonesInFrontShowsJointsOverSolid();
    void referenceImageBehindModelInItsViewOnly();
    void frameAllFitsTheModel();
    void orbitDragChangesPerspective();
    void poseChangeMovesTheSkinnedMesh();
    void hoverNamesTheJoint();
    void emptyAndMeshlessDocuments();
    void altShiftDragMovesAnUnlockedSketch();

private:
    ViewportFixture f;
};

void TestViewport::initTestCase()
{
    QVERIFY2(f.open(), "the sample humanoid or the render window is not available");
    QVERIFY(!f.capture().isNull());
}

void TestViewport::init()
{
    f.document.resetContent(makeSampleHumanoid());
    f.state.clearSelection();
    f.state.setShadingMode(ShadingMode::Solid);
    f.state.setMirrorMode(false);
    f.widget->showQuad();
    f.widget->setGridVisible(true);
    f.widget->setMeshVisible(true);
    f.widget->setBonesVisible(true);
    // Bones in front is the editor's default; these cases check what each shading hides.
    f.widget->setBonesInFront(false);
    f.widget->frameAll();
}

void TestViewport::mannequinFillsEachOrthographicView_data()
{
    QTest::addColumn<ViewKind>("view");
    QTest::addColumn<int>("horizontalAxis");
    QTest::addColumn<int>("verticalAxis");
    QTest::newRow("front") << ViewKind::Front << 0 << 1;
    QTest::newRow("side") << ViewKind::Side << 2 << 1;
    QTest::newRow("top") << ViewKind::Top << 0 << 2;
}

void TestViewport::mannequinFillsEachOrthographicView()
{
    QFETCH(ViewKind, view);
    QFETCH(int, horizontalAxis);
    QFETCH(int, verticalAxis);
    f.widget->setBonesVisible(false);
    const QImage background = f.captureBackground();
    const QImage frame = f.capture();
    f.widget->setBonesVisible(true);
    saveFrame(frame, QStringLiteral("ortho-%1").arg(QTest::currentDataTag()));

    const QRect rect = f.widget->viewRect(view);
    const Coverage c = coverage(frame, background, rect);
    QVERIFY2(c.count > 2000, qPrintable(QString::number(c.count)));
    // The silhouette has the mesh's proportions in the plane of the view (independent of the
    // camera: the ratio of the mesh's own extents).
    const Eigen::Vector2d extent = meshExtent(f.document.mesh(), horizontalAxis, verticalAxis);
    const double expected = extent.y() / extent.x();
    const double measured = double(c.bounds.height()) / c.bounds.width();
    QVERIFY2(std::abs(measured / expected - 1.0) < 0.06,
             qPrintable(QStringLiteral("silhouette %1 x %2 px, ratio %3, mesh ratio %4")
                            .arg(c.bounds.width())
                            .arg(c.bounds.height())
                            .arg(measured)
                            .arg(expected)));
    // And it stands where the camera projects the mesh's bounds.
    Eigen::AlignedBox2d projected;
    for (const auto vh : f.document.mesh().vertices()) {
        const auto &p = f.document.mesh().point(vh);
        const QPointF q = f.widget->projectToWindow(view, Eigen::Vector3d(p[0], p[1], p[2]));
        projected.extend(Eigen::Vector2d(q.x(), q.y()));
    }
    QVERIFY(std::abs(c.bounds.left() - projected.min().x()) < 3);
    QVERIFY(std::abs(c.bounds.right() - projected.max().x()) < 3);
    QVERIFY(std::abs(c.bounds.top() - projected.min().y()) < 3);
    QVERIFY(std::abs(c.bounds.bottom() - projected.max().y()) < 3);
}

void TestViewport::viewsLookFromTheDocumentedSides()
{
    // Front: +X (the humanoid's left) on screen right. Side (right profile): the humanoid faces
    // screen right. Top: the face (+Z) towards the bottom of the screen.
    const Eigen::Vector3d leftWrist = f.restPosition(f.joint("l_radiocarpal"));
    const Eigen::Vector3d rightWrist = f.restPosition(f.joint("r_radiocarpal"));
    QVERIFY(leftWrist.x() > rightWrist.x());
    QVERIFY(f.pixel(ViewKind::Front, leftWrist).x() > f.pixel(ViewKind::Front, rightWrist).x());

    // The feet point forward (+Z): in the side view the mesh near the floor reaches further right
    // of the ankle than left of it; in the top view further down than up.
    f.widget->setBonesVisible(false);
    const QImage background = f.captureBackground();
    const QImage frame = f.capture();
    f.widget->setBonesVisible(true);
    const Eigen::Vector3d ankle = f.restPosition(f.joint("l_talocrural"));
    const QPoint sideAnkle = f.pixel(ViewKind::Side, ankle);
    const QPoint floor = f.pixel(ViewKind::Side, Eigen::Vector3d(ankle.x(), 0.01, ankle.z()));
    const QRect sideRect = f.widget->viewRect(ViewKind::Side);
    const Coverage feet = coverage(
        frame, background,
        QRect(QPoint(sideRect.left(), floor.y() - 2), QPoint(sideRect.right(), floor.y())));
    QVERIFY(feet.count > 0);
    QVERIFY2(feet.bounds.right() - sideAnkle.x() > 2 * (sideAnkle.x() - feet.bounds.left()),
             "the toes should point to the right of the side view");

    const QPoint topAnkle = f.pixel(ViewKind::Top, ankle);
    const QPoint toesAhead = f.pixel(ViewKind::Top, ankle + Eigen::Vector3d(0, 0, 0.1));
    QVERIFY(toesAhead.y() > topAnkle.y() + 5);
}

void TestViewport::selectedJointIsHighlighted()
{
    f.state.setShadingMode(ShadingMode::XRay); // joints are inside the mesh
    const JointId knee = f.joint("l_knee");
    const QPoint at = f.pixel(ViewKind::Front, f.posedPosition(knee));
    const QImage before = f.capture();
    QVERIFY(anyPixelNear(before, at, 2, isBlue));
    QVERIFY(!anyPixelNear(before, at, 2, isOrange));
    f.state.selectJoint(knee);
    const QImage after = f.capture();
    saveFrame(after, QStringLiteral("selected-knee"));
    QVERIFY(anyPixelNear(after, at, 2, isOrange));
    // Selection shows in the other views too (the perspective camera sees the left knee; from
    // the side and the top other joints are in front of it).
    QVERIFY(
        anyPixelNear(after, f.pixel(ViewKind::Perspective, f.posedPosition(knee)), 2, isOrange));
}

void TestViewport::maximiseAndRestore()
{
    const QRect quadFront = f.widget->viewRect(ViewKind::Front);
    const QRect window(QPoint(0, 0), f.widget->renderWindow()->size());
    QVERIFY(quadFront.width() < window.width() * 0.6);
    const QImage background = f.captureBackground();
    const Coverage quad = coverage(f.capture(), background, quadFront);

    f.widget->maximiseView(ViewKind::Front);
    f.widget->frameAll();
    QVERIFY(f.widget->isMaximised());
    QCOMPARE(f.widget->maximisedView(), ViewKind::Front);
    QCOMPARE(f.widget->viewRect(ViewKind::Front), window);
    QVERIFY(f.widget->viewRect(ViewKind::Side).isEmpty());
    QVERIFY(f.widget->viewRect(ViewKind::Perspective).isEmpty());
    const QImage maxBackground = f.captureBackground();
    const QImage maximised = f.capture();
    saveFrame(maximised, QStringLiteral("maximised-front"));
    const Coverage big = coverage(maximised, maxBackground, window);
    // The window is about twice the height of a quad view: the mannequin is drawn about twice
    // as tall, and only once (no side view beside it).
    QVERIFY2(
        big.bounds.height() > 1.7 * quad.bounds.height(),
        qPrintable(QStringLiteral("%1 vs %2").arg(big.bounds.height()).arg(quad.bounds.height())));

    f.widget->toggleMaximised(ViewKind::Front);
    QVERIFY(!f.widget->isMaximised());
    QCOMPARE(f.widget->viewRect(ViewKind::Front), quadFront);
    QVERIFY(!f.widget->viewRect(ViewKind::Perspective).isEmpty());
}

void TestViewport::wireframeFillsFewerPixels()
{
    // Maximised, so the mannequin's edges are several pixels apart.
    f.widget->maximiseView(ViewKind::Front);
    f.widget->frameAll();
    f.widget->setBonesVisible(false);
    const QImage background = f.captureBackground();
    const QRect rect = f.widget->viewRect(ViewKind::Front);
    // The middle of the chest, between the shoulders and above vl5: all surface in solid.
    const Eigen::Vector3d l = f.restPosition(f.joint("l_shoulder"));
    const Eigen::Vector3d r = f.restPosition(f.joint("r_shoulder"));
    const Eigen::Vector3d v = f.restPosition(f.joint("vl5"));
    const double top = l.y() - 0.06;
    const double bottom = v.y() + 0.45 * (l.y() - v.y());
    const QRect chest = QRect(f.pixel(ViewKind::Front, Eigen::Vector3d(0.4 * r.x(), top, 0)),
                              f.pixel(ViewKind::Front, Eigen::Vector3d(0.4 * l.x(), bottom, 0)))
                            .normalized();
    QVERIFY(chest.width() > 20 && chest.height() > 20);

    const QImage solidImage = f.capture();
    f.state.setShadingMode(ShadingMode::Wireframe);
    const QImage wireImage = f.capture();
    saveFrame(wireImage, QStringLiteral("wireframe"));
    f.state.setShadingMode(ShadingMode::SolidWireframe);
    const QImage solidWireImage = f.capture();
    saveFrame(solidWireImage, QStringLiteral("solid-wireframe"));
    f.widget->setBonesVisible(true);

    const int area = chest.width() * chest.height();
    const int solid = coverage(solidImage, background, chest).count;
    const int wire = coverage(wireImage, background, chest).count;
    QVERIFY2(solid > 0.98 * area,
             qPrintable(QStringLiteral("solid %1 of %2").arg(solid).arg(area)));
    QVERIFY2(wire > 0.05 * area && wire < 0.6 * solid,
             qPrintable(QStringLiteral("wire %1, solid %2").arg(wire).arg(solid)));
    // Solid + wireframe covers about what solid covers (dark edges on the dim rim can come
    // close to the background), darker where the edges are drawn.
    const Coverage solidWire = coverage(solidWireImage, background, rect);
    const Coverage solidAll = coverage(solidImage, background, rect);
    QVERIFY2(std::abs(solidWire.count - solidAll.count) < solidAll.count * 0.1,
             qPrintable(QStringLiteral("%1 vs %2").arg(solidWire.count).arg(solidAll.count)));
    QVERIFY(coverage(solidWireImage, solidImage, chest).count > area / 10);
}

void TestViewport::xrayShowsJointsInsideTheMesh()
{
    const QPoint hip = f.pixel(ViewKind::Front, f.posedPosition(f.joint("l_hip")));
    const QImage solid = f.capture();
    f.state.setShadingMode(ShadingMode::XRay);
    const QImage xray = f.capture();
    saveFrame(xray, QStringLiteral("xray"));
    QVERIFY2(!anyPixelNear(solid, hip, 1, isBlue), "solid shading hides the hip joint");
    QVERIFY2(anyPixelNear(xray, hip, 1, isBlue), "X-ray shows the hip joint");
    QVERIFY(colorDistance(solid.pixel(hip), xray.pixel(hip)) > 40);
}

void TestViewport::bonesInFrontShowsJointsOverSolid()
{
    const QPoint hip = f.pixel(ViewKind::Front, f.posedPosition(f.joint("l_hip")));
    QVERIFY2(!anyPixelNear(f.capture(), hip, 1, isBlue), "solid shading hides the hip joint");
    f.widget->setBonesInFront(true);
    const QImage inFront = f.capture();
    saveFrame(inFront, QStringLiteral("bones-in-front"));
    QVERIFY2(anyPixelNear(inFront, hip, 1, isBlue), "bones in front show the hip joint");
    f.widget->setBonesInFront(false);
    QVERIFY2(!anyPixelNear(f.capture(), hip, 1, isBlue), "turning it off hides the joint again");
}

void TestViewport::referenceImageBehindModelInItsViewOnly()
{
    ReferenceImage image;
    image.view = ReferenceView::Front;
    image.name = QStringLiteral("red.png");
    image.bytes = redSquarePng();
    image.centre = QPointF(0.0, 1.0); // a 1.4 m square behind the chest
    image.width = 1.4;
    image.opacity = 1.0;
    const QImage background = f.capture();
    QVERIFY(pushCommand(std::make_unique<AddReferenceImageCommand>(&f.document, image)));
    const QImage frame = f.capture();
    saveFrame(frame, QStringLiteral("reference-front"));

    // Beside the chest, inside the square: red. On the chest: the model, in front of it.
    const QPoint beside = f.pixel(ViewKind::Front, Eigen::Vector3d(0.6, 1.0, 0.0));
    const QPoint chest =
        f.pixel(ViewKind::Front, f.posedPosition(f.joint("vl5")) + Eigen::Vector3d(0.0, 0.12, 0.0));
    QVERIFY(isRed(QColor(frame.pixel(beside))));
    QVERIFY(!isRed(QColor(frame.pixel(chest))));
    // No other view changed.
    for (ViewKind view : {ViewKind::Side, ViewKind::Top, ViewKind::Perspective})
        QCOMPARE(coverage(frame, background, f.widget->viewRect(view), 8).count, 0);
    // Opacity blends it with what is behind.
    const ReferenceImage *added = &f.document.referenceImages().front();
    ReferenceImage faint = *added;
    faint.opacity = 0.3;
    QVERIFY(pushCommand(std::make_unique<SetReferenceImageCommand>(&f.document, faint)));
    const QImage faintFrame = f.capture();
    const QColor full(frame.pixel(beside));
    const QColor blended(faintFrame.pixel(beside));
    const QColor none(background.pixel(beside));
    QVERIFY(!isRed(blended));
    QVERIFY(blended.red() > none.red() + 30);
    QVERIFY(blended.red() < full.red() - 60);
    // Hidden: gone.
    faint.visible = false;
    QVERIFY(pushCommand(std::make_unique<SetReferenceImageCommand>(&f.document, faint)));
    QVERIFY(colorDistance(f.capture().pixel(beside), background.pixel(beside)) < 8);
}

void TestViewport::frameAllFitsTheModel()
{
    // Send every view somewhere else first: zoom far in at a corner.
    for (ViewKind view : {ViewKind::Front, ViewKind::Side, ViewKind::Top, ViewKind::Perspective}) {
        const QRect rect = f.widget->viewRect(view);
        const QPoint corner = rect.topLeft() + QPoint(10, 10);
        for (int i = 0; i < 6; ++i) {
            QWheelEvent wheel(corner, f.widget->renderWindow()->mapToGlobal(corner), QPoint(),
                              QPoint(0, 120), Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase,
                              false);
            QCoreApplication::sendEvent(f.widget->renderWindow(), &wheel);
        }
    }
    f.widget->frameAll();
    const QImage background = f.captureBackground();
    const QImage frame = f.capture();
    saveFrame(frame, QStringLiteral("frame-all"));
    for (ViewKind view : {ViewKind::Front, ViewKind::Side, ViewKind::Top, ViewKind::Perspective}) {
        const QRect rect = f.widget->viewRect(view);
        const Coverage c = coverage(frame, background, rect);
        QVERIFY(c.count > 1000);
        // Inside with a margin on every side, and large: it fills most of the view's height or
        // width.
        const QRect inner = rect.adjusted(3, 3, -3, -3);
        QVERIFY2(inner.contains(c.bounds), qPrintable(QStringLiteral("view %1: %2,%3 %4x%5")
                                                          .arg(int(view))
                                                          .arg(c.bounds.x())
                                                          .arg(c.bounds.y())
                                                          .arg(c.bounds.width())
                                                          .arg(c.bounds.height())));
        if (view != ViewKind::Top)
            QVERIFY(c.bounds.height() > 0.5 * rect.height() ||
                    c.bounds.width() > 0.5 * rect.width());
    }
    // The orthographic views share one scale: the model is as wide from the top as from the
    // front (both show its X extent).
    const Coverage front = coverage(frame, background, f.widget->viewRect(ViewKind::Front));
    const Coverage top = coverage(frame, background, f.widget->viewRect(ViewKind::Top));
    QVERIFY2(
        std::abs(front.bounds.width() - top.bounds.width()) <= 3,
        qPrintable(QStringLiteral("%1 vs %2").arg(front.bounds.width()).arg(top.bounds.width())));
}

void TestViewport::orbitDragChangesPerspective()
{
    const QRect persp = f.widget->viewRect(ViewKind::Perspective);
    const QRect front = f.widget->viewRect(ViewKind::Front);
    const QImage before = f.capture();
    QWindow *window = f.widget->renderWindow();
    const QPoint start = persp.center();
    QTest::mousePress(window, Qt::LeftButton, Qt::NoModifier, start);
    for (int i = 1; i <= 8; ++i)
        QTest::mouseMove(window, start + QPoint(12 * i, 3 * i));
    QTest::mouseRelease(window, Qt::LeftButton, Qt::NoModifier, start + QPoint(96, 24));
    const QImage after = f.capture();
    saveFrame(after, QStringLiteral("orbited"));
    const int changed = coverage(after, before, persp).count;
    QVERIFY2(changed > persp.width() * persp.height() / 50, qPrintable(QString::number(changed)));
    QCOMPARE(coverage(after, before, front.adjusted(0, 30, 0, 0)).count, 0);
    // A drag is not a click: nothing got selected.
    QVERIFY(f.state.selectedJoints().empty());
}

void TestViewport::poseChangeMovesTheSkinnedMesh()
{
    f.widget->setBonesVisible(false);
    const QImage background = f.captureBackground();
    const JointId shoulder = f.joint("l_shoulder");
    const Eigen::Vector3d s = f.restPosition(shoulder);
    // The region above the left shoulder, out to an arm's length: empty in the rest pose.
    const QPoint a = f.pixel(ViewKind::Front, s + Eigen::Vector3d(0.08, 0.15, 0));
    const QPoint b = f.pixel(ViewKind::Front, s + Eigen::Vector3d(0.45, 0.55, 0));
    const QRect above = QRect(a, b).normalized() & f.widget->viewRect(ViewKind::Front);
    QVERIFY(above.height() > 20);
    QCOMPARE(coverage(f.capture(), background, above).count, 0);

    // Raise the left arm: 150 degrees about Z turns the hanging arm (−Y) up and out (+X).
    RigJoint raised = *f.document.rig().joint(shoulder);
    raised.pose = Eigen::Vector3d(0.0, 0.0, 150.0 / 180.0 * std::numbers::pi);
    QVERIFY(pushCommand(std::make_unique<SetPoseCommand>(
        &f.document, std::vector<JointPose>{{shoulder, raised.pose}}, false)));
    const QImage posed = f.capture();
    f.widget->setBonesVisible(true);
    saveFrame(posed, QStringLiteral("arm-raised"));
    const int count = coverage(posed, background, above).count;
    QVERIFY2(count > above.width() * above.height() / 20, qPrintable(QString::number(count)));
}

void TestViewport::hoverNamesTheJoint()
{
    QSignalSpy hover(f.widget.get(), &ViewportWidget::hoverTextChanged);
    const JointId knee = f.joint("l_knee");
    const QPoint at = f.pixel(ViewKind::Front, f.posedPosition(knee));
    QTest::mouseMove(f.widget->renderWindow(), at);
    QTRY_COMPARE(f.state.hoveredJoint(), knee);
    QVERIFY(!hover.isEmpty());
    const QString text = hover.last().first().toString();
    QVERIFY2(text.startsWith(f.document.rig().joint(knee)->name), qPrintable(text));
    QTest::mouseMove(f.widget->renderWindow(),
                     f.pixel(ViewKind::Front, Eigen::Vector3d(0.7, 1.7, 0.0)));
    QTRY_VERIFY(!f.state.hoveredJoint().isValid());
}

void TestViewport::emptyAndMeshlessDocuments()
{
    // Nothing at all: the views still draw (background, grid, labels), and frame a default box.
    f.document.resetContent(DocumentContent{});
    f.widget->frameAll();
    const QImage empty = f.capture();
    QVERIFY(!empty.isNull());
    // A skeleton without a mesh: its joints are drawn, in every shading mode.
    DocumentContent skeletonOnly = makeSampleHumanoid();
    skeletonOnly.mesh = Mesh();
    f.document.resetContent(std::move(skeletonOnly));
    const QPoint knee = f.pixel(ViewKind::Front, f.posedPosition(f.joint("l_knee")));
    QVERIFY(anyPixelNear(f.capture(), knee, 1, isBlue));
    f.state.setShadingMode(ShadingMode::Wireframe);
    QVERIFY(anyPixelNear(f.capture(), knee, 1, isBlue));
}

void TestViewport::altShiftDragMovesAnUnlockedSketch()
{
    ReferenceImage image;
    image.view = ReferenceView::Front;
    image.bytes = redSquarePng();
    image.centre = QPointF(0.7, 1.0); // beside the mannequin
    image.width = 0.4;
    QVERIFY(pushCommand(std::make_unique<AddReferenceImageCommand>(&f.document, image)));
    const std::uint32_t id = f.document.referenceImages().back().id;
    const int commands = f.document.undoStack()->count();
    const double unit = f.unitsPerPixel(ViewKind::Front);
    QWindow *window = f.widget->renderWindow();
    const Qt::KeyboardModifiers keys = Qt::AltModifier | Qt::ShiftModifier;
    auto dragBy = [&](QPoint offset) {
        const QPoint from = f.pixel(ViewKind::Front, Eigen::Vector3d(0.7, 1.0, 0.0));
        QTest::mousePress(window, Qt::LeftButton, keys, from);
        for (int i = 1; i <= 5; ++i)
            QTest::mouseMove(window, from + offset * i / 5);
        QTest::mouseRelease(window, Qt::LeftButton, keys, from + offset);
    };
    dragBy(QPoint(50, -20));
    QCOMPARE(f.document.undoStack()->count(), commands + 1);
    const QPointF centre = f.document.referenceImage(id)->centre;
    QVERIFY(std::abs(centre.x() - (0.7 + 50 * unit)) <= unit);
    QVERIFY(std::abs(centre.y() - (1.0 + 20 * unit)) <= unit);
    f.document.undoStack()->undo();
    QCOMPARE(f.document.referenceImage(id)->centre, QPointF(0.7, 1.0));

    // Escape in the middle of a drag puts the sketch back and pushes nothing.
    {
        const QPoint from = f.pixel(ViewKind::Front, Eigen::Vector3d(0.7, 1.0, 0.0));
        QTest::mousePress(window, Qt::LeftButton, keys, from);
        QTest::mouseMove(window, from + QPoint(30, 0));
        QVERIFY(f.document.isInteracting());
        QVERIFY(f.document.referenceImage(id)->centre != QPointF(0.7, 1.0));
        QTest::keyClick(window, Qt::Key_Escape);
        QTest::mouseRelease(window, Qt::LeftButton, keys, from + QPoint(30, 0));
        QVERIFY(!f.document.isInteracting());
        QCOMPARE(f.document.referenceImage(id)->centre, QPointF(0.7, 1.0));
        QCOMPARE(f.document.undoStack()->index(), commands);
    }

    // A locked sketch does not move (the drag pans the view instead: no command).
    ReferenceImage locked = *f.document.referenceImage(id);
    locked.locked = true;
    QVERIFY(pushCommand(std::make_unique<SetReferenceImageCommand>(&f.document, locked)));
    const int withLock = f.document.undoStack()->count();
    dragBy(QPoint(50, 0));
    QCOMPARE(f.document.undoStack()->count(), withLock);
    QCOMPARE(f.document.referenceImage(id)->centre, QPointF(0.7, 1.0));
}

QTEST_MAIN(TestViewport)
#include "tst_viewport.moc"
