// Posing in the real main window, as a person does it: pose mode (toolbar and key), the rotate
// gizmo's rings and the inspector's angle fields clamped by the limits, the skinned mesh that
// follows, one drag = one undo step back to the exact fingerprint, Escape, reset / copy / paste
// mirrored, the limit gizmos (Euler arcs, swing-twist cap, hinge arc; neutral, yellow, red) and
// their handles (Ctrl snaps to 5°), IK drags with the feet pinned.
#include "posingtesthelpers.h"

#include <QStyle>
#include <QStyleOptionSlider>

using namespace marionette;
using namespace marionette::testing;

class TestPosing : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void initTestCase()
    {
        isolateUserFolders();
        QLocale::setDefault(QLocale(QLocale::English, QLocale::UnitedStates));
    }

    void init() { openFrontViewWindow(m_window, m_prompts); }
    void cleanup() { closeCheckedWindow(m_window, m_prompts); }

    void poseModeTogglesFromToolbarAndKey()
    {
        MainWindow &w = *m_window;
        QAction *poseMode = action(w, "actionPoseMode");
        QVERIFY(poseMode);
        QToolBar *bar = w.findChild<QToolBar *>();
        QVERIFY(bar && bar->actions().contains(poseMode));
        QVERIFY(!w.editorState()->poseMode());
        // The pose panel and the timeline fit: the window keeps the size it was given.
        QCOMPARE(w.height(), 950);
        poseMode->trigger();
        QVERIFY(w.editorState()->poseMode());
        // The Rotate tool takes the Move tool's place.
        QVERIFY(action(w, "actionToolRotate")->isChecked());
        QVERIFY(!action(w, "actionToolMove")->isEnabled());
        QVERIFY(w.editorState()->rotateGizmoVisible());
        QVERIFY(w.toolText().contains(QStringLiteral("ring")));
        // P toggles it back.
        w.activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(&w));
        QTest::keyClick(w.viewport()->renderWindow(), Qt::Key_P);
        QTRY_VERIFY(!w.editorState()->poseMode());
        QVERIFY(action(w, "actionToolMove")->isEnabled());
        QVERIFY(!w.editorState()->rotateGizmoVisible());
        // Toggling is not an edit.
        QCOMPARE(w.document()->undoStack()->count(), 0);
    }

    void typedAngleIsClampedAndUndoesExactly()
    {
        MainWindow &w = *m_window;
        Document *doc = w.document();
        const JointId elbow = jointByHanim(*doc, "l_elbow");
        QVERIFY(elbow.isValid());
        DofLimits limits;
        limits.axis[0] = {0.0, 140.0 * kDeg};
        QVERIFY(pushCommand(std::make_unique<SetDofLimitsCommand>(doc, elbow, limits)));
        const QByteArray before = doc->fingerprint();
        const int steps = doc->undoStack()->count();
        const std::vector<float> meshBefore = meshPositions(w);

        action(w, "actionPoseMode")->trigger();
        w.editorState()->selectJoint(elbow);
        QDoubleSpinBox *x = w.inspector()->poseEditor()->angleBox(0);
        QVERIFY(x && x->isVisible());
        typeInto(x, QStringLiteral("170"));
        // 170° is beyond the 140° maximum: Respect Limits (the default) clamps it.
        QCOMPARE(doc->undoStack()->count(), steps + 1);
        QVERIFY(std::abs(doc->rig().joint(elbow)->pose.x() - 140.0 * kDeg) < 1e-9);
        QCOMPARE(x->value(), 140.0);
        QVERIFY(largestMove(meshBefore, meshPositions(w)) > 0.02); // the forearm swung
        // Without Respect Limits the typed angle stands.
        action(w, "actionRespectLimits")->trigger();
        QVERIFY(!w.editorState()->respectLimits());
        typeInto(x, QStringLiteral("170"));
        QVERIFY(std::abs(doc->rig().joint(elbow)->pose.x() - 170.0 * kDeg) < 1e-9);

        doc->undoStack()->undo();
        doc->undoStack()->undo();
        QCOMPARE(doc->fingerprint(), before);
        QCOMPARE(largestMove(meshBefore, meshPositions(w)), 0.0);
    }

    void ringDragTurnsOneAngleClampedAsOneStep()
    {
        MainWindow &w = *m_window;
        Document *doc = w.document();
        const JointId elbow = jointByHanim(*doc, "l_elbow");
        const JointId wrist = jointByHanim(*doc, "l_radiocarpal");
        action(w, "actionPoseMode")->trigger();
        w.editorState()->selectJoint(elbow);
        const GizmoView view = frontView(w);
        const std::vector<Eigen::Matrix4d> world = doc->rig().posedWorldMatrices();
        const std::optional<RotateGizmo> gizmo = RotateGizmo::build(doc->rig(), world, elbow, view);
        QVERIFY(gizmo);
        // The ring that faces the front camera turns the forearm in the screen plane.
        int k = 0;
        const Eigen::Vector3d look = view.directionAt(gizmo->centre());
        for (int i = 1; i < 3; ++i)
            if (std::abs(gizmo->axis(i).dot(look)) > std::abs(gizmo->axis(k).dot(look)))
                k = i;
        QVERIFY(std::abs(gizmo->axis(k).dot(look)) > 0.9);
        DofLimits limits;
        limits.axis[k] = {-25.0 * kDeg, 25.0 * kDeg};
        QVERIFY(pushCommand(std::make_unique<SetDofLimitsCommand>(doc, elbow, limits)));
        const QByteArray before = doc->fingerprint();
        const int steps = doc->undoStack()->count();
        const std::vector<float> meshBefore = meshPositions(w);
        const double angleBefore =
            screenAngle(view, posedPosition(*doc, elbow), posedPosition(*doc, wrist));

        // Grab the ring at 45° (away from the edge-on rings) and go 60° round it.
        const Eigen::Vector2d c = view.project(gizmo->centre()).head<2>();
        const double r = gizmo->radius() / view.unitsPerPixel(gizmo->centre());
        std::vector<QPoint> path;
        for (int i = 0; i <= 12; ++i) {
            const double a = (45.0 + 5.0 * i) * kDeg;
            path.push_back(windowPoint(w, c + r * Eigen::Vector2d(std::cos(a), -std::sin(a))));
        }
        const Eigen::Vector2d grab =
            c + r * Eigen::Vector2d(std::cos(45 * kDeg), -std::sin(45 * kDeg));
        const GizmoPartRef part = gizmo->hitTest(view, grab);
        QCOMPARE(part.kind, int(RotateGizmo::Axis));
        QCOMPARE(part.index, k);
        dragThrough(w.viewport()->renderWindow(), path, {}, false);
        // While dragging the mesh follows, and the preview is clamped already.
        QVERIFY(largestMove(meshBefore, meshPositions(w)) > 0.01);
        QTest::mouseRelease(w.viewport()->renderWindow(), Qt::LeftButton, {}, path.back());

        QCOMPARE(doc->undoStack()->count(), steps + 1);
        const Eigen::Vector3d pose = doc->rig().joint(elbow)->pose;
        QVERIFY2(std::abs(std::abs(pose[k]) - 25.0 * kDeg) < 1e-9,
                 qPrintable(QString::number(radiansToDegrees(pose[k]))));
        for (int i = 0; i < 3; ++i)
            if (i != k)
                QVERIFY(std::abs(pose[i]) < 1e-9);
        // Seen on screen, the forearm turned 25° counter-clockwise like the cursor.
        const double turned =
            screenAngle(view, posedPosition(*doc, elbow), posedPosition(*doc, wrist)) - angleBefore;
        QVERIFY2(std::abs(std::remainder(turned, 2 * std::numbers::pi) - 25.0 * kDeg) < 1.0 * kDeg,
                 qPrintable(QString::number(radiansToDegrees(turned))));

        doc->undoStack()->undo();
        QCOMPARE(doc->fingerprint(), before);
        QCOMPARE(largestMove(meshBefore, meshPositions(w)), 0.0);
    }

    void trackballDragTurnsFreelyAsOneStep()
    {
        MainWindow &w = *m_window;
        Document *doc = w.document();
        const JointId shoulder = jointByHanim(*doc, "l_shoulder");
        const JointId elbow = jointByHanim(*doc, "l_elbow");
        action(w, "actionPoseMode")->trigger();
        w.editorState()->selectJoint(shoulder);
        const QByteArray before = doc->fingerprint();
        const GizmoView view = frontView(w);
        const std::optional<RotateGizmo> gizmo =
            RotateGizmo::build(doc->rig(), doc->rig().posedWorldMatrices(), shoulder, view);
        QVERIFY(gizmo);
        const Eigen::Vector2d c = view.project(gizmo->centre()).head<2>();
        const double r = gizmo->radius() / view.unitsPerPixel(gizmo->centre());
        // Inside the disc, away from every ring line: the trackball.
        const Eigen::Vector2d grab = c + r * Eigen::Vector2d(0.45, -0.45);
        QCOMPARE(gizmo->hitTest(view, grab).kind, int(RotateGizmo::Trackball));
        QVERIFY(!gizmo->onRingLine(view, grab));
        const Eigen::Vector3d elbowBefore = posedPosition(*doc, elbow);
        std::vector<QPoint> path;
        for (int i = 0; i <= 10; ++i)
            path.push_back(windowPoint(w, grab + Eigen::Vector2d(0.0, -4.0 * i)));
        dragThrough(w.viewport()->renderWindow(), path);
        QCOMPARE(doc->undoStack()->count(), 1);
        // Dragging up turns about the screen's horizontal axis through the shoulder: the elbow
        // swings towards or away from the viewer and keeps its x.
        const Eigen::Vector3d moved = posedPosition(*doc, elbow) - elbowBefore;
        QVERIFY2(
            std::abs(moved.z()) > 0.05 && std::abs(moved.x()) < 0.01,
            qPrintable(QStringLiteral("%1 %2 %3").arg(moved.x()).arg(moved.y()).arg(moved.z())));
        const RigJoint *joint = doc->rig().joint(shoulder);
        QVERIFY(joint->limits.contains(joint->pose, joint->type));
        doc->undoStack()->undo();
        QCOMPARE(doc->fingerprint(), before);
    }

    void sliderDragIsOneUndoStep()
    {
        MainWindow &w = *m_window;
        Document *doc = w.document();
        const JointId elbow = jointByHanim(*doc, "l_elbow");
        action(w, "actionPoseMode")->trigger();
        w.editorState()->selectJoint(elbow);
        const QByteArray before = doc->fingerprint();
        QSlider *slider = w.inspector()->poseEditor()->slider(1);
        QVERIFY(slider->isEnabled());
        QStyleOptionSlider option;
        option.initFrom(slider);
        option.orientation = slider->orientation();
        option.minimum = slider->minimum();
        option.maximum = slider->maximum();
        option.sliderPosition = slider->value();
        option.sliderValue = slider->value();
        const QPoint handle =
            slider->style()
                ->subControlRect(QStyle::CC_Slider, &option, QStyle::SC_SliderHandle, slider)
                .center();
        QTest::mousePress(slider, Qt::LeftButton, {}, handle);
        for (int i = 1; i <= 8; ++i)
            QTest::mouseMove(slider, handle + QPoint(5 * i, 0));
        QTest::mouseRelease(slider, Qt::LeftButton, {}, handle + QPoint(40, 0));
        // Several poses along the drag, one undo step.
        QCOMPARE(doc->undoStack()->count(), 1);
        const double y = doc->rig().joint(elbow)->pose.y();
        QVERIFY2(y > 5.0 * kDeg, qPrintable(QString::number(radiansToDegrees(y))));
        QCOMPARE(w.inspector()->poseEditor()->angleBox(1)->value(),
                 std::round(radiansToDegrees(y) * 10.0) / 10.0);
        doc->undoStack()->undo();
        QCOMPARE(doc->fingerprint(), before);
    }

    void escapeCancelsARingDrag()
    {
        MainWindow &w = *m_window;
        Document *doc = w.document();
        const JointId shoulder = jointByHanim(*doc, "l_shoulder");
        action(w, "actionPoseMode")->trigger();
        w.editorState()->selectJoint(shoulder);
        const QByteArray before = doc->fingerprint();
        const GizmoView view = frontView(w);
        const std::optional<RotateGizmo> gizmo =
            RotateGizmo::build(doc->rig(), doc->rig().posedWorldMatrices(), shoulder, view);
        QVERIFY(gizmo);
        const Eigen::Vector2d c = view.project(gizmo->centre()).head<2>();
        const double r = gizmo->radius() / view.unitsPerPixel(gizmo->centre());
        std::vector<QPoint> path;
        for (int i = 0; i <= 6; ++i) {
            const double a = (45.0 + 8.0 * i) * kDeg;
            path.push_back(windowPoint(w, c + r * Eigen::Vector2d(std::cos(a), -std::sin(a))));
        }
        dragThrough(w.viewport()->renderWindow(), path, {}, false);
        QVERIFY(doc->isInteracting());
        QVERIFY(doc->fingerprint() != before);
        QTest::keyClick(w.viewport()->renderWindow(), Qt::Key_Escape);
        QTest::mouseRelease(w.viewport()->renderWindow(), Qt::LeftButton, {}, path.back());
        QCOMPARE(doc->undoStack()->count(), 0);
        QCOMPARE(doc->fingerprint(), before);
    }

    void resetCopyPasteMirrored()
    {
        MainWindow &w = *m_window;
        Document *doc = w.document();
        const JointId left = jointByHanim(*doc, "l_shoulder");
        const JointId right = jointByHanim(*doc, "r_shoulder");
        const JointId leftElbow = jointByHanim(*doc, "l_elbow");
        const JointId rightElbow = jointByHanim(*doc, "r_elbow");
        const QByteArray restPrint = doc->fingerprint();
        QVERIFY(pushCommand(std::make_unique<SetPoseCommand>(
            doc, std::vector<JointPose>{{left, Eigen::Vector3d(0.3, -0.4, 0.9)}})));
        action(w, "actionPoseMode")->trigger();
        w.editorState()->selectJoint(left);
        action(w, "actionCopyPose")->trigger();
        w.editorState()->selectJoint(right);
        action(w, "actionPastePoseMirrored")->trigger();
        QCOMPARE(doc->undoStack()->count(), 2);
        // The right shoulder turns as the left one's mirror image across X: M·R·M.
        const Eigen::Matrix3d m = Eigen::Vector3d(-1, 1, 1).asDiagonal();
        const Eigen::Matrix3d rl = ballRotation(doc->rig().joint(left)->pose);
        const Eigen::Matrix3d rr = ballRotation(doc->rig().joint(right)->pose);
        QVERIFY((rr - m * rl * m).norm() < 1e-9);
        // So the elbows' posed positions mirror as far as the sample's rest pose does.
        const Eigen::Vector3d l = posedPosition(*doc, leftElbow);
        const Eigen::Vector3d r = posedPosition(*doc, rightElbow);
        const std::vector<Eigen::Vector3d> rest = doc->rig().restWorldPositions();
        const Eigen::Vector3d restL = rest[doc->rig().indexOf(leftElbow)];
        const Eigen::Vector3d restR = rest[doc->rig().indexOf(rightElbow)];
        const double asymmetry = (restR - Eigen::Vector3d(-restL.x(), restL.y(), restL.z())).norm();
        QVERIFY((l - restL).norm() > 0.1);
        QVERIFY2((r - Eigen::Vector3d(-l.x(), l.y(), l.z())).norm() < 2.0 * asymmetry + 1e-9,
                 qPrintable(QStringLiteral("%1 %2 %3 vs %4 %5 %6")
                                .arg(l.x())
                                .arg(l.y())
                                .arg(l.z())
                                .arg(r.x())
                                .arg(r.y())
                                .arg(r.z())));
        // Plain paste onto the same joint names: the left one again (no change of the right).
        action(w, "actionResetPose")->trigger(); // resets the right shoulder (selected)
        QVERIFY(doc->rig().joint(right)->pose.isZero());
        QVERIFY(!doc->rig().joint(left)->pose.isZero());
        action(w, "actionResetAllPoses")->trigger();
        QVERIFY(doc->rig().joint(left)->pose.isZero());
        QCOMPARE(doc->fingerprint(), restPrint);
        QCOMPARE(doc->undoStack()->count(), 4);
    }

    void limitHandleDragEditsTheLimitAsOneStep()
    {
        MainWindow &w = *m_window;
        Document *doc = w.document();
        const JointId elbow = jointByHanim(*doc, "l_elbow");
        w.editorState()->selectJoint(elbow);
        const GizmoView view = frontView(w);
        // Find the axis the front camera looks along, limit it to [-30°, 40°].
        const std::optional<RotateGizmo> rings =
            RotateGizmo::build(doc->rig(), doc->rig().posedWorldMatrices(), elbow, view);
        QVERIFY(rings);
        int k = 0;
        const Eigen::Vector3d look = view.directionAt(rings->centre());
        for (int i = 1; i < 3; ++i)
            if (std::abs(rings->axis(i).dot(look)) > std::abs(rings->axis(k).dot(look)))
                k = i;
        DofLimits limits;
        limits.axis[k] = {-30.0 * kDeg, 40.0 * kDeg};
        QVERIFY(pushCommand(std::make_unique<SetDofLimitsCommand>(doc, elbow, limits)));
        const QByteArray before = doc->fingerprint();
        const int steps = doc->undoStack()->count();

        action(w, "actionToolLimits")->trigger();
        QCOMPARE(w.editorState()->limitGizmoJoints(), std::vector<JointId>{elbow});
        const std::optional<LimitGizmo> gizmo = LimitGizmo::build(
            doc->rig(), doc->rig().posedWorldMatrices(), elbow, view, LimitGizmo::kRadiusPx);
        QVERIFY(gizmo);
        QCOMPARE(gizmo->state(), LimitState::Inside);
        const LimitGizmo::Arc *arc = nullptr;
        for (const LimitGizmo::Arc &a : gizmo->arcs())
            if (a.axis == k)
                arc = &a;
        QVERIFY(arc);
        QVERIFY(std::abs(arc->angles.back() - 40.0 * kDeg) < 1e-9);
        // Drag the maximum's handle 17° further along its arc; with Ctrl it snaps to 55°.
        std::vector<QPoint> path;
        for (int i = 0; i <= 10; ++i)
            path.push_back(
                windowPoint(w, view.project(arc->point((40.0 + 1.7 * i) * kDeg)).head<2>()));
        const GizmoPartRef part =
            gizmo->hitTest(view, view.project(arc->point(40.0 * kDeg)).head<2>());
        QCOMPARE(part.kind, int(LimitGizmo::BoxMax));
        QCOMPARE(part.index, k);
        QWindow *render = w.viewport()->renderWindow();
        dragThrough(render, path, {}, false);
        // While dragging the joint shows the pose at the bound.
        QVERIFY(doc->isInteracting());
        QVERIFY2(std::abs(doc->rig().joint(elbow)->pose[k] -
                          doc->rig().joint(elbow)->limits.axis[k].max) < 1e-9,
                 "the joint is not posed at the dragged bound");
        QVERIFY(std::abs(doc->rig().joint(elbow)->limits.axis[k].max - 57.0 * kDeg) < 1.5 * kDeg);
        QTest::mouseRelease(render, Qt::LeftButton, {}, path.back());
        QCOMPARE(doc->undoStack()->count(), steps + 1);
        QVERIFY(doc->rig().joint(elbow)->pose.isZero()); // the pose went back
        const double unsnapped = doc->rig().joint(elbow)->limits.axis[k].max;
        QVERIFY(std::abs(unsnapped - 57.0 * kDeg) < 1.5 * kDeg);
        QCOMPARE(doc->rig().joint(elbow)->limits.axis[k].min, -30.0 * kDeg);
        keepScreenshot(w, QStringLiteral("posing-limit-gizmo.png"));

        doc->undoStack()->undo();
        QCOMPARE(doc->fingerprint(), before);

        // Ctrl held at the release snaps to 5°.
        dragThrough(render, path, {}, false);
        QTest::mouseRelease(render, Qt::LeftButton, Qt::ControlModifier, path.back());
        QCOMPARE(doc->undoStack()->count(), steps + 1);
        const double snapped = radiansToDegrees(doc->rig().joint(elbow)->limits.axis[k].max);
        QVERIFY2(std::abs(snapped - 55.0) < 1e-9, qPrintable(QString::number(snapped)));
        doc->undoStack()->undo();
        QCOMPARE(doc->fingerprint(), before);
    }

    void swingTwistCapAndHingeArc()
    {
        MainWindow &w = *m_window;
        Document *doc = w.document();
        const JointId elbow = jointByHanim(*doc, "l_elbow");
        w.editorState()->selectJoint(elbow);
        // Switch the elbow to swing-twist in the inspector and give it a 40° cone, ±30° twist.
        DofLimitsEditor *editor = w.inspector()->limitsEditor();
        editor->modeBox()->setFocus();
        QTest::keyClick(editor->modeBox(), Qt::Key_Down);
        QCOMPARE(doc->rig().joint(elbow)->limits.mode, LimitMode::SwingTwist);
        SwingTwistEditor *st = editor->swingTwistEditor();
        for (int d = 0; d < 4; ++d)
            typeInto(st->swingBox(d), QStringLiteral("40"));
        typeInto(st->twistMinimumBox(), QStringLiteral("-30"));
        typeInto(st->twistMaximumBox(), QStringLiteral("30"));
        const SwingTwistLimit limit = doc->rig().joint(elbow)->limits.swingTwist;
        for (int d = 0; d < 4; ++d)
            QVERIFY(std::abs(limit.swing[d] - 40.0 * kDeg) < 1e-9);
        QVERIFY(std::abs(limit.twist.max - 30.0 * kDeg) < 1e-9);

        action(w, "actionToolLimits")->trigger();
        const GizmoView view = frontView(w);
        const std::optional<LimitGizmo> gizmo = LimitGizmo::build(
            doc->rig(), doc->rig().posedWorldMatrices(), elbow, view, LimitGizmo::kRadiusPx);
        QVERIFY(gizmo);
        QVERIFY(!gizmo->rim().empty());
        QCOMPARE(gizmo->arcs().size(), std::size_t(1)); // the twist arc
        // The cap sits on the sphere around the bone (which points down): every rim point 40°
        // from the bone's rest direction.
        const Eigen::Vector3d bone =
            (posedPosition(*doc, jointByHanim(*doc, "l_radiocarpal")) - gizmo->centre())
                .normalized();
        for (const Eigen::Vector3d &p : gizmo->rim()) {
            const double angle =
                std::acos(std::clamp((p - gizmo->centre()).normalized().dot(bone), -1.0, 1.0));
            QVERIFY2(std::abs(angle - 40.0 * kDeg) < 0.5 * kDeg,
                     qPrintable(QString::number(radiansToDegrees(angle))));
        }
        // The rim handle drawn farthest sideways, dragged further out: that half-angle grows.
        const LimitGizmo::HandlePoint *handle = nullptr;
        const Eigen::Vector2d c = view.project(gizmo->centre()).head<2>();
        for (const LimitGizmo::HandlePoint &h : gizmo->handles())
            if (h.part.kind == LimitGizmo::SwingRim &&
                (!handle || std::abs(view.project(h.position).x() - c.x()) >
                                std::abs(view.project(handle->position).x() - c.x())))
                handle = &h;
        QVERIFY(handle);
        const Eigen::Vector2d from = view.project(handle->position).head<2>();
        const Eigen::Vector2d out(from.x() > c.x() ? 1.0 : -1.0, 0.0);
        std::vector<QPoint> path;
        for (int i = 0; i <= 8; ++i)
            path.push_back(windowPoint(w, from + out * (2.0 * i)));
        const QByteArray before = doc->fingerprint();
        const int steps = doc->undoStack()->count();
        dragThrough(w.viewport()->renderWindow(), path);
        QCOMPARE(doc->undoStack()->count(), steps + 1);
        const SwingTwistLimit after = doc->rig().joint(elbow)->limits.swingTwist;
        const int d = handle->part.index;
        QVERIFY2(after.swing[d] > limit.swing[d] + 5.0 * kDeg,
                 qPrintable(QString::number(radiansToDegrees(after.swing[d]))));
        for (int other = 0; other < 4; ++other)
            if (other != d)
                QCOMPARE(after.swing[other], limit.swing[other]);
        keepScreenshot(w, QStringLiteral("posing-swing-twist.png"));
        doc->undoStack()->undo();
        QCOMPARE(doc->fingerprint(), before);

        // A hinge has one arc about its axis.
        QComboBox *type = w.inspector()->typeBox();
        type->setFocus();
        QTest::keyClick(type, Qt::Key_Down);
        QCOMPARE(doc->rig().joint(elbow)->type, JointType::Hinge);
        DofLimits hinge;
        hinge.axis[0] = {-150.0 * kDeg, 0.0};
        QString error;
        QVERIFY2(pushCommand(std::make_unique<SetDofLimitsCommand>(doc, elbow, hinge), &error),
                 qPrintable(error));
        const std::optional<LimitGizmo> arc = LimitGizmo::build(
            doc->rig(), doc->rig().posedWorldMatrices(), elbow, view, LimitGizmo::kRadiusPx);
        QVERIFY(arc);
        QCOMPARE(arc->arcs().size(), std::size_t(1));
        QCOMPARE(arc->handles().size(), std::size_t(2));
        QCOMPARE(arc->state(), LimitState::AtLimit); // 0 is the maximum
    }

    void limitGizmoColoursThePose()
    {
        MainWindow &w = *m_window;
        Document *doc = w.document();
        const JointId elbow = jointByHanim(*doc, "l_elbow");
        DofLimits limits;
        limits.axis[0] = {-20.0 * kDeg, 20.0 * kDeg};
        const auto stateFor = [&](double x) {
            RigJoint joint = *doc->rig().joint(elbow);
            return poseLimitState(limits, joint.type, Eigen::Vector3d(x, 0, 0));
        };
        QCOMPARE(stateFor(0.0), LimitState::Inside);
        QCOMPARE(stateFor(20.0 * kDeg), LimitState::AtLimit);
        QCOMPARE(stateFor(35.0 * kDeg), LimitState::Beyond);
        // Drawn in the views: pose mode, limit gizmo on, a pose beyond (Respect Limits off).
        QVERIFY(pushCommand(std::make_unique<SetDofLimitsCommand>(doc, elbow, limits)));
        QVERIFY(pushCommand(std::make_unique<SetPoseCommand>(
            doc, std::vector<JointPose>{{elbow, Eigen::Vector3d(35.0 * kDeg, 0, 0)}}, false)));
        action(w, "actionPoseMode")->trigger();
        w.editorState()->selectJoint(elbow);
        action(w, "actionLimitGizmo")->trigger();
        QCOMPARE(w.editorState()->limitGizmoJoints(), std::vector<JointId>{elbow});
        // Red pixels near the joint: the needle of a pose beyond its limit.
        const QImage frame = w.viewport()->captureNextFrame();
        QVERIFY(!frame.isNull());
        const QPointF centre =
            w.viewport()->projectToWindow(ViewKind::Front, posedPosition(*doc, elbow));
        int red = 0;
        for (int y = int(centre.y()) - 80; y <= int(centre.y()) + 80; ++y)
            for (int x = int(centre.x()) - 80; x <= int(centre.x()) + 80; ++x)
                if (frame.rect().contains(x, y)) {
                    const QColor c = frame.pixelColor(x, y);
                    red += c.red() > 200 && c.green() < 80 && c.blue() < 80;
                }
        QVERIFY2(red > 10, qPrintable(QString::number(red)));
        keepScreenshot(w, QStringLiteral("posing-beyond-limit.png"));
        // Every joint's gizmo (small ones, the current joint's large), and off again.
        action(w, "actionLimitGizmoAll")->trigger();
        QCOMPARE(int(w.editorState()->limitGizmoJoints().size()), doc->rig().jointCount());
        keepScreenshot(w, QStringLiteral("posing-all-limits.png"));
        action(w, "actionLimitGizmoAll")->trigger();
        action(w, "actionLimitGizmo")->trigger();
        QVERIFY(w.editorState()->limitGizmoJoints().empty());
    }

    void ikDragMovesTheHandAndKeepsTheFeet()
    {
        MainWindow &w = *m_window;
        Document *doc = w.document();
        const JointId wrist = jointByHanim(*doc, "l_radiocarpal");
        const JointId leftAnkle = jointByHanim(*doc, "l_talocrural");
        const JointId rightAnkle = jointByHanim(*doc, "r_talocrural");
        QVERIFY(wrist.isValid() && leftAnkle.isValid());
        action(w, "actionPoseMode")->trigger();
        const QByteArray before = doc->fingerprint();
        const Eigen::Vector3d start = posedPosition(*doc, wrist);
        const Eigen::Vector3d ankleL = posedPosition(*doc, leftAnkle);
        const Eigen::Vector3d ankleR = posedPosition(*doc, rightAnkle);
        const GizmoView view = frontView(w);
        const Eigen::Vector2d from = view.project(start).head<2>();
        const double unit = view.unitsPerPixel(start);
        // Raise the hand sideways by 0.25 m (within the arm's reach), Alt: any joint drags by IK.
        const Eigen::Vector3d target = start + Eigen::Vector3d(0.12, 0.25, 0.0);
        const Eigen::Vector2d to = view.project(target).head<2>();
        std::vector<QPoint> path;
        for (int i = 0; i <= 12; ++i)
            path.push_back(windowPoint(w, from + (to - from) * i / 12.0));
        dragThrough(w.viewport()->renderWindow(), path, Qt::AltModifier);
        QCOMPARE(doc->undoStack()->count(), 1);
        const Eigen::Vector3d reached = posedPosition(*doc, wrist);
        QVERIFY2((reached - target).norm() < 3.0 * unit + 1e-3,
                 qPrintable(QStringLiteral("%1 from the target").arg((reached - target).norm())));
        QVERIFY((posedPosition(*doc, leftAnkle) - ankleL).norm() < 1e-9);
        QVERIFY((posedPosition(*doc, rightAnkle) - ankleR).norm() < 1e-9);
        doc->undoStack()->undo();
        QCOMPARE(doc->fingerprint(), before);

        // Pin the shoulder in the inspector: it may turn but nothing above it moves.
        const JointId shoulder = jointByHanim(*doc, "l_shoulder");
        w.editorState()->selectJoint(shoulder);
        QTest::mouseClick(w.inspector()->poseEditor()->pinBox(), Qt::LeftButton);
        QVERIFY(w.editorState()->isJointPinned(shoulder));
        w.editorState()->clearSelection();
        const std::vector<Eigen::Vector3d> restPoses = [&] {
            std::vector<Eigen::Vector3d> poses;
            for (const RigJoint &joint : doc->rig().joints())
                poses.push_back(joint.pose);
            return poses;
        }();
        dragThrough(w.viewport()->renderWindow(), path, Qt::AltModifier);
        QCOMPARE(doc->undoStack()->index(), 1);
        QVERIFY((posedPosition(*doc, wrist) - target).norm() < 3.0 * unit + 1e-3);
        for (const RigJoint &joint : doc->rig().joints()) {
            const bool chain = joint.id == shoulder || joint.id == jointByHanim(*doc, "l_elbow");
            if (!chain)
                QVERIFY2((joint.pose - restPoses[doc->rig().indexOf(joint.id)]).norm() < 1e-12,
                         qPrintable(joint.name));
        }
    }

private:
    std::unique_ptr<MainWindow> m_window;
    std::unique_ptr<PromptRecorder> m_prompts;
};

QTEST_MAIN(TestPosing)
#include "tst_posing.moc"
