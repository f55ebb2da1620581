// Rigging in the real main window, as a person does it: vertex selection in the views (box,
// click, Ctrl adds, Ctrl+Shift removes), the Select menu, vertex groups from the Weights panel
// (Assign, Remove, Select Assigned, the vertex-weights table), the weight brush (one stroke is
// one undo step; Escape cancels; locked joints stay; undo is locked while painting), the heat
// map, and `marionette --screenshot --weights JOINT`.

#include "guitesthelpers.h"

#include "editor/application/editorstate.h"
#include "editor/application/mainactions.h"
#include "editor/application/posedmesh.h"
#include "editor/application/weightscontroller.h"
#include "editor/panels/brushpanel.h"
#include "editor/panels/weightspanel.h"
#include "model/meshproperties.h"
#include "model/selection/documentselection.h"

#include <QAction>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QProcess>
#include <QPushButton>
#include <QTableWidget>
#include <QUndoStack>

#include <Eigen/Geometry>

using namespace marionette;
using namespace marionette::testing;

namespace {

QAction *action(MainWindow &window, const char *name)
{
    return window.findChild<QAction *>(QLatin1String(name));
}

/// Drags with the left button from `from` to `to` in the render window, in steps.
void drag(QWindow *window, QPoint from, QPoint to, Qt::KeyboardModifiers modifiers = {},
          bool release = true)
{
    QTest::mousePress(window, Qt::LeftButton, modifiers, from);
    const int steps = 12;
    for (int i = 1; i <= steps; ++i)
        QTest::mouseMove(window, from + (to - from) * i / steps);
    if (release)
        QTest::mouseRelease(window, Qt::LeftButton, modifiers, to);
}

/// Where source vertex `v` of the drawn mesh shows in `view` (render-window pixels).
QPointF vertexPixel(MainWindow &window, ViewKind view, int v)
{
    const std::span<const float> p = window.editorState()->posedMesh()->positions();
    return window.viewport()->projectToWindow(view, {p[3 * v], p[3 * v + 1], p[3 * v + 2]});
}

bool isHeat(QRgb c, bool red)
{
    const QColor color(c);
    return red ? color.red() > 120 && color.red() > color.blue() + 60
               : color.blue() > 120 && color.blue() > color.red() + 60;
}

} // namespace

class TestRigging : public QObject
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

    void boxSelectsTheVerticesInside()
    {
        MainWindow &w = *m_window;
        Document *doc = w.document();
        action(w, "actionModeVertices")->trigger();
        QCOMPARE(w.editorState()->selectionMode(), SelectionMode::Vertices);
        QWindow *render = w.viewport()->renderWindow();
        const QRect front = w.viewport()->viewRect(ViewKind::Front);
        // A box over the left half of the figure's legs.
        const QRect box(front.center() + QPoint(5, 60), front.center() + QPoint(140, 300));
        drag(render, box.topLeft(), box.bottomRight());
        const std::vector<int> selected = DocumentSelection::selectedVertices(doc->mesh());
        QVERIFY(selected.size() > 10);
        for (int v : selected)
            QVERIFY2(
                QRectF(box).adjusted(-1, -1, 1, 1).contains(vertexPixel(w, ViewKind::Front, v)),
                qPrintable(QString::number(v)));
        QVERIFY(w.selectionText().contains(QString::number(selected.size())));
        QVERIFY(doc->undoStack()->count() == 0); // selecting is not an undo step
        QVERIFY(!doc->isModified());

        // Ctrl adds a second box, Ctrl+Shift removes the first again.
        const QRect second(front.center() + QPoint(-140, 60), front.center() + QPoint(-5, 300));
        drag(render, second.topLeft(), second.bottomRight(), Qt::ControlModifier);
        const int both = DocumentSelection::selectedVertexCount(doc->mesh());
        QVERIFY(both > int(selected.size()));
        drag(render, box.topLeft(), box.bottomRight(), Qt::ControlModifier | Qt::ShiftModifier);
        const std::vector<int> left = DocumentSelection::selectedVertices(doc->mesh());
        QCOMPARE(int(left.size()), both - int(selected.size()));
        for (int v : selected)
            QVERIFY(!DocumentSelection::isVertexSelected(doc->mesh(), v));

        // Escape abandons a box in progress.
        drag(render, box.topLeft(), box.bottomRight(), {}, false);
        QTest::keyClick(render, Qt::Key_Escape);
        QTest::mouseRelease(render, Qt::LeftButton, {}, box.bottomRight());
        QCOMPARE(DocumentSelection::selectedVertices(doc->mesh()), left);

        // The Select menu: all, none, invert, grow.
        action(w, "actionSelectNone")->trigger();
        QCOMPARE(DocumentSelection::selectedVertexCount(doc->mesh()), 0);
        action(w, "actionSelectAll")->trigger();
        QCOMPARE(DocumentSelection::selectedVertexCount(doc->mesh()),
                 meshprops::sourceVertexCount(doc->mesh()));
        action(w, "actionSelectInvert")->trigger();
        QCOMPARE(DocumentSelection::selectedVertexCount(doc->mesh()), 0);
        keepScreenshot(w, QStringLiteral("rigging-box-select.png"));
    }

    void clickPicksTheNearestVertex()
    {
        MainWindow &w = *m_window;
        Document *doc = w.document();
        action(w, "actionModeVertices")->trigger();
        // Some vertex facing the camera: the front-most of the mesh near the chest.
        const std::span<const float> p = w.editorState()->posedMesh()->positions();
        int target = -1;
        double best = -1e9;
        for (int v = 0; v < meshprops::sourceVertexCount(doc->mesh()); ++v) {
            if (std::abs(p[3 * v]) < 0.05 && std::abs(p[3 * v + 1] - 1.25) < 0.05 &&
                p[3 * v + 2] > best) {
                best = p[3 * v + 2];
                target = v;
            }
        }
        QVERIFY(target >= 0);
        const QPointF at = vertexPixel(w, ViewKind::Front, target);
        QTest::mouseClick(w.viewport()->renderWindow(), Qt::LeftButton, {}, at.toPoint());
        const std::vector<int> selected = DocumentSelection::selectedVertices(doc->mesh());
        QCOMPARE(selected.size(), size_t(1));
        // The picked vertex is at most a pixel from the click on screen.
        QVERIFY((vertexPixel(w, ViewKind::Front, selected.front()) - at).manhattanLength() <= 2.0);
    }

    void assignRemoveAndSelectAssigned()
    {
        MainWindow &w = *m_window;
        Document *doc = w.document();
        const JointId knee = jointByHanim(*doc, "l_knee");
        QVERIFY(knee.isValid());
        action(w, "actionModeVertices")->trigger();
        const QRect front = w.viewport()->viewRect(ViewKind::Front);
        drag(w.viewport()->renderWindow(), front.center() + QPoint(5, 60),
             front.center() + QPoint(140, 200));
        const std::vector<int> selected = DocumentSelection::selectedVertices(doc->mesh());
        QVERIFY(!selected.empty());
        const QByteArray before = doc->fingerprint();
        w.editorState()->selectJoint(knee);

        // Assign at 100 %: those vertices belong to the knee alone.
        auto *assign = w.weightsPanel()->findChild<QPushButton *>(QStringLiteral("assignButton"));
        QVERIFY(assign && assign->isEnabled());
        QTest::mouseClick(assign, Qt::LeftButton);
        QCOMPARE(doc->undoStack()->count(), 1);
        const std::span<const SkinInfluences> weights = meshprops::weights(doc->mesh());
        for (int v : selected)
            QCOMPARE(weights[v], SkinInfluences::single(knee));

        // The vertex-weights table shows the knee with every selected vertex at 100 %.
        QTRY_VERIFY(w.weightsPanel()->table()->rowCount() == 1);
        QCOMPARE(w.weightsPanel()->table()->item(0, 0)->text(), doc->rig().joint(knee)->name);
        QCOMPARE(w.weightsPanel()->table()->item(0, 1)->text(), QString::number(selected.size()));
        QCOMPARE(w.weightsPanel()->table()->item(0, 2)->text(), QStringLiteral("100"));

        // Assign 40 % of the hip to them: MilkShape's partial assign, the knee makes room.
        const JointId hip = jointByHanim(*doc, "l_hip");
        w.editorState()->selectJoint(hip);
        auto *weight =
            w.weightsPanel()->findChild<QDoubleSpinBox *>(QStringLiteral("assignWeight"));
        typeInto(weight, QStringLiteral("40"));
        QTest::mouseClick(assign, Qt::LeftButton);
        QCOMPARE(doc->undoStack()->count(), 2);
        for (int v : selected) {
            QCOMPARE(meshprops::weights(doc->mesh())[v].weightOf(hip), 0.4f);
            QCOMPARE(meshprops::weights(doc->mesh())[v].weightOf(knee), 0.6f);
        }
        // Select Assigned of the knee above 50 %: exactly those vertices.
        action(w, "actionSelectNone")->trigger();
        w.editorState()->selectJoint(knee);
        auto *threshold =
            w.weightsPanel()->findChild<QDoubleSpinBox *>(QStringLiteral("selectThreshold"));
        typeInto(threshold, QStringLiteral("50"));
        QTest::mouseClick(
            w.weightsPanel()->findChild<QPushButton *>(QStringLiteral("selectAssignedButton")),
            Qt::LeftButton);
        const std::vector<int> assigned = DocumentSelection::selectedVertices(doc->mesh());
        for (int v : selected)
            QVERIFY(std::binary_search(assigned.begin(), assigned.end(), v));
        // Remove the knee from them: the hip is all that is left.
        DocumentSelection::selectVertices(*doc, selected, SelectionOp::Replace);
        QTest::mouseClick(
            w.weightsPanel()->findChild<QPushButton *>(QStringLiteral("removeButton")),
            Qt::LeftButton);
        for (int v : selected)
            QCOMPARE(meshprops::weights(doc->mesh())[v], SkinInfluences::single(hip));
        // Three steps, each undone exactly.
        QCOMPARE(doc->undoStack()->count(), 3);
        for (int i = 0; i < 3; ++i)
            doc->undoStack()->undo();
        // (Selecting is not undone: the selection of the start is put back to compare.)
        DocumentSelection::selectVertices(*doc, selected, SelectionOp::Replace);
        QVERIFY(doc->fingerprint() == before);
    }

    void brushStrokeIsOneUndoStep()
    {
        MainWindow &w = *m_window;
        Document *doc = w.document();
        const JointId hip = jointByHanim(*doc, "l_hip");
        w.editorState()->selectJoint(hip);
        action(w, "actionToolPaintWeights")->trigger();
        QCOMPARE(w.editorState()->weightDisplay(), WeightDisplay::ActiveJoint);
        WeightBrushSettings settings = w.editorState()->brushSettings();
        settings.mode = BrushMode::Mix;
        settings.weight = 1.0;
        settings.strength = 1.0;
        w.editorState()->setBrushSettings(settings);
        w.editorState()->setBrushPixelRadius(30);
        const QByteArray before = doc->fingerprint();
        const std::vector<SkinInfluences> old(meshprops::weights(doc->mesh()).begin(),
                                              meshprops::weights(doc->mesh()).end());
        // Across the left shin, well below the hip.
        const Eigen::Vector3d knee =
            doc->rig().restWorldPositions()[doc->rig().indexOf(jointByHanim(*doc, "l_knee"))];
        const QPoint from =
            w.viewport()
                ->projectToWindow(ViewKind::Front, knee + Eigen::Vector3d(-0.02, -0.12, 0.1))
                .toPoint();
        const QPoint to = from + QPoint(0, 60);
        QWindow *render = w.viewport()->renderWindow();
        // Red pixels of the heat map around the stroke, before and after it.
        const QRect rect = w.viewport()->viewRect(ViewKind::Front);
        const QRect around = QRect(from, to).adjusted(-25, -10, 25, 10).translated(-rect.topLeft());
        auto redPixels = [&] {
            const QImage frame = w.viewport()->captureFrame(); // the maximised view alone
            int red = 0;
            for (int y = around.top(); y <= around.bottom(); ++y) {
                for (int x = around.left(); x <= around.right(); ++x)
                    red += isHeat(frame.pixel(x, y), true);
            }
            return red;
        };
        const int redBefore = redPixels();
        drag(render, from, to, {}, false);
        // While painting: a preview, undo and save wait.
        QVERIFY(doc->isInteracting());
        QVERIFY(!action(w, "actionUndo")->isEnabled());
        QVERIFY(!action(w, "actionSave")->isEnabled());
        QTest::mouseRelease(render, Qt::LeftButton, {}, to);
        QVERIFY(!doc->isInteracting());
        QVERIFY(action(w, "actionUndo")->isEnabled());
        QCOMPARE(doc->undoStack()->count(), 1);
        const std::span<const SkinInfluences> now = meshprops::weights(doc->mesh());
        int raised = 0;
        for (size_t v = 0; v < now.size(); ++v) {
            if (now[v].weightOf(hip) > old[v].weightOf(hip) + 0.05f)
                ++raised;
            QVERIFY(now[v].weightOf(hip) >= old[v].weightOf(hip) - 1e-6f); // mix to 100 %
            QVERIFY(now[v].isQuantisedToPercent());
        }
        QVERIFY2(raised > 5, qPrintable(QString::number(raised)));
        // The heat map shows the painted shin red now (it was blue: the hip did not move it).
        const int redAfter = redPixels();
        keepScreenshot(w, QStringLiteral("rigging-weight-paint.png"));
        QVERIFY2(redAfter > redBefore + 300,
                 qPrintable(QStringLiteral("%1 -> %2").arg(redBefore).arg(redAfter)));
        doc->undoStack()->undo();
        QVERIFY(doc->fingerprint() == before);
    }

    void escapeCancelsAStrokeAndLocksHold()
    {
        MainWindow &w = *m_window;
        Document *doc = w.document();
        const JointId hip = jointByHanim(*doc, "l_hip");
        const JointId knee = jointByHanim(*doc, "l_knee");
        w.editorState()->selectJoint(hip);
        action(w, "actionToolPaintWeights")->trigger();
        const QByteArray before = doc->fingerprint();
        const Eigen::Vector3d kneeAt = doc->rig().restWorldPositions()[doc->rig().indexOf(knee)];
        const QPoint from =
            w.viewport()
                ->projectToWindow(ViewKind::Front, kneeAt + Eigen::Vector3d(0, 0.05, 0.1))
                .toPoint();
        QWindow *render = w.viewport()->renderWindow();
        drag(render, from, from + QPoint(0, 40), {}, false);
        QVERIFY(doc->fingerprint() != before); // the preview shows the stroke
        QTest::keyClick(render, Qt::Key_Escape);
        QTest::mouseRelease(render, Qt::LeftButton, {}, from + QPoint(0, 40));
        QVERIFY(doc->fingerprint() == before);
        QCOMPARE(doc->undoStack()->count(), 0);

        // The ankle locked: a stroke down the lower shin, which the knee and the ankle share,
        // takes the hip's weight from the knee only.
        const JointId ankle = jointByHanim(*doc, "l_talocrural");
        w.editorState()->setJointLocked(ankle, true);
        const std::vector<SkinInfluences> old(meshprops::weights(doc->mesh()).begin(),
                                              meshprops::weights(doc->mesh()).end());
        const Eigen::Vector3d ankleAt = doc->rig().restWorldPositions()[doc->rig().indexOf(ankle)];
        const QPoint shin = w.viewport()
                                ->projectToWindow(ViewKind::Front, (kneeAt + ankleAt) / 2 +
                                                                       Eigen::Vector3d(0, 0, 0.1))
                                .toPoint();
        drag(render, shin - QPoint(0, 30), shin + QPoint(0, 30));
        QCOMPARE(doc->undoStack()->count(), 1);
        const std::span<const SkinInfluences> now = meshprops::weights(doc->mesh());
        int changed = 0;
        for (size_t v = 0; v < now.size(); ++v) {
            QCOMPARE(now[v].weightOf(ankle), old[v].weightOf(ankle));
            changed += !(now[v] == old[v]);
        }
        QVERIFY(changed > 0);
    }

    void weightsScreenshotFromTheCommandLine()
    {
        const QString exe = QStringLiteral(MARIONETTE_BINARY_DIR "/editor/marionette");
        QTemporaryDir dir;
        const QString out = dir.filePath(QStringLiteral("weights.png"));
        QProcess process;
        process.start(exe,
                      {QStringLiteral("--screenshot"), out, QStringLiteral("--weights"),
                       QStringLiteral("l_hip"), QStringLiteral("--view"), QStringLiteral("front"),
                       QStringLiteral("--size"), QStringLiteral("400x600")});
        QVERIFY(process.waitForFinished(60000));
        QCOMPARE(process.exitCode(), 0);
        const QImage image(out);
        QVERIFY(!image.isNull());
        // The left thigh (image right: the figure faces the viewer) is red, the right one blue.
        int red = 0, blue = 0;
        for (int y = 0; y < image.height(); ++y) {
            for (int x = 0; x < image.width(); ++x) {
                red += isHeat(image.pixel(x, y), true);
                blue += isHeat(image.pixel(x, y), false);
            }
        }
        QVERIFY2(red > 200 && blue > 2000, qPrintable(QStringLiteral("%1 %2").arg(red).arg(blue)));
        // An unknown joint is a clear error, exit 1.
        process.start(exe, {QStringLiteral("--screenshot"), out, QStringLiteral("--weights"),
                            QStringLiteral("no_such_joint")});
        QVERIFY(process.waitForFinished(60000));
        QCOMPARE(process.exitCode(), 1);
        QVERIFY(process.readAllStandardError().contains("no_such_joint"));
    }

private:
    std::unique_ptr<MainWindow> m_window;
    std::unique_ptr<PromptRecorder> m_prompts;
};

QTEST_MAIN(TestRigging)
#include "tst_rigging.moc"
