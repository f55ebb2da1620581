// Modelling in the real main window, as a person does it: the Move, Rotate and Scale tools
// dragging a vertex or face selection (one undo step each, Escape cancels, weights stay), the
// Transform panel's numbers, the Mesh menu (mirror, flatten, extrude, weld, snap, turn edge,
// align to sketch, delete, ...), the Vertex and Face tools building a triangle over the front
// view, and the Primitives dialog (every kind, its live validation, an MS3D round trip). Refusals
// show the operation's message and change nothing.

#include "guitesthelpers.h"

#include "editor/application/editorstate.h"
#include "editor/application/mainactions.h"
#include "editor/application/modellingcontroller.h"
#include "editor/application/posedmesh.h"
#include "editor/panels/transformpanel.h"
#include "model/io/formatregistry.h"
#include "model/io/ioerror.h"
#include "model/meshproperties.h"
#include "model/modelling/groupoperations.h"
#include "model/selection/documentselection.h"

#include <QAction>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QPushButton>
#include <QSpinBox>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QUndoStack>

#include <algorithm>

using namespace marionette;
using namespace marionette::testing;

namespace {

QAction *action(MainWindow &window, const char *name)
{
    QAction *a = window.findChild<QAction *>(QLatin1String(name));
    if (!a)
        qWarning("no action %s", name);
    return a;
}

void drag(QWindow *window, QPoint from, QPoint to, Qt::KeyboardModifiers modifiers = {},
          bool release = true)
{
    QTest::mousePress(window, Qt::LeftButton, modifiers, from);
    const int steps = 10;
    for (int i = 1; i <= steps; ++i)
        QTest::mouseMove(window, from + (to - from) * i / steps);
    if (release)
        QTest::mouseRelease(window, Qt::LeftButton, modifiers, to);
}

Eigen::Vector3d point(const Document &doc, int v)
{
    const auto p = doc.mesh().point(OpenMesh::VertexHandle(v));
    return {p[0], p[1], p[2]};
}

} // namespace

class TestModelling : public QObject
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

    void moveToolDragsTheSelectionAsOneStep()
    {
        MainWindow &w = *m_window;
        Document *doc = w.document();
        action(w, "actionModeVertices")->trigger();
        QWindow *render = w.viewport()->renderWindow();
        const QRect front = w.viewport()->viewRect(ViewKind::Front);
        // The left leg (screen right of the figure's centre, below the hips).
        const QRect box(front.center() + QPoint(5, 60), front.center() + QPoint(140, 300));
        drag(render, box.topLeft(), box.bottomRight());
        const std::vector<int> selected = DocumentSelection::selectedVertices(doc->mesh());
        QVERIFY(selected.size() > 10);
        const int v = selected.front();
        const Eigen::Vector3d before = point(*doc, v);
        const auto weightsBefore = meshprops::weights(doc->mesh())[v];
        const QByteArray original = doc->fingerprint();
        const int steps = doc->undoStack()->count();

        action(w, "actionToolMove")->trigger(); // W: in vertex mode, the mesh Move tool
        QVERIFY(w.toolText().contains(QStringLiteral("move the selected")));
        const QPointF pixel = w.viewport()->projectToWindow(ViewKind::Front, before);
        // Escape in the middle of a drag puts everything back.
        drag(render, front.center(), front.center() + QPoint(60, 0), {}, false);
        QVERIFY(doc->isInteracting());
        QVERIFY(point(*doc, v).x() != before.x()); // the preview moved it
        QTest::keyClick(render, Qt::Key_Escape);
        QTest::mouseRelease(render, Qt::LeftButton, {}, front.center() + QPoint(60, 0));
        QCOMPARE(doc->fingerprint(), original);
        QCOMPARE(doc->undoStack()->count(), steps);

        drag(render, front.center(), front.center() + QPoint(60, -20));
        QCOMPARE(doc->undoStack()->count(), steps + 1);
        const Eigen::Vector3d after = point(*doc, v);
        // The front view looks along -Z: the vertex stays at its depth and follows the cursor.
        QCOMPARE(after.z(), before.z());
        const QPointF moved = w.viewport()->projectToWindow(ViewKind::Front, after);
        QVERIFY2(
            std::abs(moved.x() - pixel.x() - 60) < 1.5 &&
                std::abs(moved.y() - pixel.y() + 20) < 1.5,
            qPrintable(
                QStringLiteral("%1,%2").arg(moved.x() - pixel.x()).arg(moved.y() - pixel.y())));
        QVERIFY(meshprops::weights(doc->mesh())[v] == weightsBefore); // weights stay
        // The drawn (skinned) mesh followed without a rebuild.
        const std::span<const float> drawn = w.editorState()->posedMesh()->positions();
        QVERIFY(std::abs(drawn[3 * v] - after.x()) < 1e-4);
        action(w, "actionUndo")->trigger();
        QCOMPARE(doc->fingerprint(), original);

        // Rotate (E) a quarter turn about the selection centre in the front view: about Z.
        action(w, "actionToolRotate")->trigger();
        drag(render, front.center() + QPoint(150, 0), front.center() + QPoint(0, -150));
        QCOMPARE(doc->undoStack()->count(), steps + 1);
        QVERIFY(point(*doc, v).z() == before.z());
        QVERIFY((point(*doc, v) - before).norm() > 1e-3);
        action(w, "actionUndo")->trigger();
        QCOMPARE(doc->fingerprint(), original);

        // Scale (R): dragging from 50 to 100 pixels right of the pivot (the selection's centre)
        // doubles every offset from it in the view's plane; the depth stays.
        Eigen::AlignedBox3d box3;
        for (int s : selected)
            box3.extend(point(*doc, s));
        const Eigen::Vector3d centre = box3.center();
        const QPoint pivot = w.viewport()->projectToWindow(ViewKind::Front, centre).toPoint();
        action(w, "actionToolScale")->trigger();
        drag(render, pivot + QPoint(50, 0), pivot + QPoint(100, 0));
        QCOMPARE(doc->undoStack()->count(), steps + 1);
        const Eigen::Vector3d scaled = point(*doc, v);
        QVERIFY2(std::abs((scaled.x() - centre.x()) - 2.0 * (before.x() - centre.x())) <
                         0.05 * box3.sizes().norm() &&
                     std::abs((scaled.y() - centre.y()) - 2.0 * (before.y() - centre.y())) <
                         0.05 * box3.sizes().norm(),
                 qPrintable(QStringLiteral("%1,%2").arg(scaled.x()).arg(scaled.y())));
        QCOMPARE(scaled.z(), before.z());
        action(w, "actionUndo")->trigger();
        QCOMPARE(doc->fingerprint(), original);
    }

    void transformPanelAppliesNumbers()
    {
        MainWindow &w = *m_window;
        Document *doc = w.document();
        action(w, "actionModeVertices")->trigger();
        const std::vector<int> some{0, 1, 2, 3};
        DocumentSelection::selectVertices(*doc, some, SelectionOp::Replace);
        const std::vector<int> selected = DocumentSelection::selectedVertices(doc->mesh());
        const Eigen::Vector3d p0 = point(*doc, selected[0]);
        TransformPanel *panel = w.transformPanel();
        auto *moveX = panel->findChild<QDoubleSpinBox *>(QStringLiteral("moveX"));
        auto *moveY = panel->findChild<QDoubleSpinBox *>(QStringLiteral("moveY"));
        QVERIFY(moveX && moveY);
        typeInto(moveX, QStringLiteral("0.25"));
        typeInto(moveY, QStringLiteral("-0.5"));
        const int steps = doc->undoStack()->count();
        QTest::mouseClick(panel->findChild<QPushButton *>(QStringLiteral("applyMove")),
                          Qt::LeftButton);
        QCOMPARE(doc->undoStack()->count(), steps + 1);
        const Eigen::Vector3d p1 = point(*doc, selected[0]);
        QVERIFY(std::abs(p1.x() - p0.x() - 0.25) < 1e-6);
        QVERIFY(std::abs(p1.y() - p0.y() + 0.5) < 1e-6);

        // Scale 2 about the origin (pivot combo), snapping off: the point doubles.
        auto *pivot = panel->findChild<QComboBox *>(QStringLiteral("pivot"));
        pivot->setCurrentIndex(1);
        QCOMPARE(w.editorState()->transformSettings().pivot, TransformPivot::Origin);
        for (const char *name : {"scaleX", "scaleY", "scaleZ"})
            typeInto(panel->findChild<QDoubleSpinBox *>(QLatin1String(name)), QStringLiteral("2"));
        QTest::mouseClick(panel->findChild<QPushButton *>(QStringLiteral("applyScale")),
                          Qt::LeftButton);
        QVERIFY((point(*doc, selected[0]) - 2.0 * p1).norm() < 1e-5);
        w.findChild<QDockWidget *>(QStringLiteral("transformDock"))->raise();
        keepScreenshot(w, QStringLiteral("modelling-transform-panel.png"));
        // Undo twice: back where it was, exactly.
        action(w, "actionUndo")->trigger();
        action(w, "actionUndo")->trigger();
        QCOMPARE(point(*doc, selected[0]), p0);

        // Nothing selected: the Apply button says so and changes nothing.
        DocumentSelection::clearVertices(*doc);
        const QByteArray before = doc->fingerprint();
        QTest::mouseClick(panel->findChild<QPushButton *>(QStringLiteral("applyMove")),
                          Qt::LeftButton);
        QCOMPARE(doc->fingerprint(), before);
        QVERIFY(w.statusBar()->currentMessage().contains(QStringLiteral("Select")));
    }

    void meshMenuEditsAndRefusals()
    {
        MainWindow &w = *m_window;
        Document *doc = w.document();
        action(w, "actionModeFaces")->trigger();
        const QByteArray original = doc->fingerprint();
        // Extrude of nothing: refused with the reason, nothing changes.
        DocumentSelection::clearFaces(*doc);
        DocumentSelection::clearVertices(*doc);
        action(w, "actionExtrude")->trigger();
        QCOMPARE(doc->fingerprint(), original);
        QVERIFY(!w.statusBar()->currentMessage().isEmpty());

        const int faces = int(doc->mesh().n_faces());
        DocumentSelection::selectFaces(*doc, std::vector<int>{0, 1}, SelectionOp::Replace);
        // Selecting is not an undo step: undo returns to the document as it was selected.
        const QByteArray selected = doc->fingerprint();
        action(w, "actionExtrude")->trigger();
        QVERIFY(int(doc->mesh().n_faces()) > faces);
        QVERIFY(doc->undoStack()->undoText().contains(QStringLiteral("xtrude")));
        action(w, "actionUndo")->trigger();
        QCOMPARE(doc->fingerprint(), selected);

        // Subdivide in 4: two faces become eight (their neighbours split to close the cracks).
        DocumentSelection::selectFaces(*doc, std::vector<int>{0, 1}, SelectionOp::Replace);
        action(w, "actionSubdivide4")->trigger();
        QVERIFY(int(doc->mesh().n_faces()) >= faces + 6);
        action(w, "actionUndo")->trigger();

        // Delete (the Delete key's action) in face mode deletes the faces, not a joint, and
        // says so.
        QVERIFY(action(w, "actionDeleteJoint")->text().contains(QStringLiteral("Faces")));
        const int joints = doc->rig().jointCount();
        DocumentSelection::selectFaces(*doc, std::vector<int>{0}, SelectionOp::Replace);
        action(w, "actionDeleteJoint")->trigger();
        QCOMPARE(int(doc->mesh().n_faces()), faces - 1);
        QCOMPARE(doc->rig().jointCount(), joints);
        action(w, "actionUndo")->trigger();

        // Mirror across X about the origin: a vertex goes to -x.
        action(w, "actionModeVertices")->trigger();
        TransformSettings settings = w.editorState()->transformSettings();
        settings.pivot = TransformPivot::Origin;
        w.editorState()->setTransformSettings(settings);
        DocumentSelection::selectVertices(*doc, std::vector<int>{5}, SelectionOp::Replace);
        const int v = DocumentSelection::selectedVertices(doc->mesh()).front();
        const Eigen::Vector3d p = point(*doc, v);
        action(w, "actionMirrorX")->trigger();
        QCOMPARE(point(*doc, v).x(), -p.x());
        action(w, "actionUndo")->trigger();
        // Weld a single vertex: refused, the message names the problem, nothing changes.
        const QByteArray beforeWeld = doc->fingerprint();
        action(w, "actionWeld")->trigger();
        QVERIFY(w.statusBar()->currentMessage().contains(QStringLiteral("2")));
        QCOMPARE(doc->fingerprint(), beforeWeld);
        QCOMPARE(doc->undoStack()->index(), 0);
    }

    void meshMenuActionIsOneStep_data()
    {
        QTest::addColumn<QString>("actionName");
        QTest::addColumn<bool>("topology"); // adds or rewires triangles
        QTest::newRow("duplicate") << "actionDuplicate" << true;
        // Faces rewound against their neighbours are rebuilt with corner copies (MeshBuilder).
        QTest::newRow("reverse winding") << "actionReverseWinding" << true;
        QTest::newRow("unweld") << "actionUnweld" << true;
        QTest::newRow("subdivide at centres") << "actionSubdivide3" << true;
        QTest::newRow("flatten along Z") << "actionFlattenZ" << false;
        QTest::newRow("smoothing group 3") << "actionSmoothingGroup3" << false;
        QTest::newRow("smooth all") << "actionSmoothAll" << false;
    }

    void meshMenuActionIsOneStep()
    {
        // Each Mesh menu edit on a face selection: one undo step that changes the document,
        // undone exactly.
        QFETCH(QString, actionName);
        QFETCH(bool, topology);
        MainWindow &w = *m_window;
        Document *doc = w.document();
        action(w, "actionModeFaces")->trigger();
        // Selecting is not an undo step: the same selection before and after, from none.
        auto select = [doc] {
            DocumentSelection::clearVertices(*doc);
            DocumentSelection::clearFaces(*doc);
            DocumentSelection::selectFaces(*doc, std::vector<int>{0, 1, 2}, SelectionOp::Replace);
        };
        select();
        const QByteArray before = doc->fingerprint();
        const int faces = int(doc->mesh().n_faces());
        const int vertices = int(doc->mesh().n_vertices());
        QAction *a = w.findChild<QAction *>(actionName);
        QVERIFY(a);
        a->trigger();
        QVERIFY2(doc->undoStack()->count() == 1, qPrintable(w.statusBar()->currentMessage()));
        QVERIFY(doc->fingerprint() != before);
        const bool grew =
            int(doc->mesh().n_faces()) != faces || int(doc->mesh().n_vertices()) != vertices;
        QCOMPARE(grew, topology);
        action(w, "actionUndo")->trigger();
        select();
        QCOMPARE(doc->fingerprint(), before);
    }

    void vertexAndFaceToolsMakeATriangle()
    {
        MainWindow &w = *m_window;
        Document *doc = w.document();
        action(w, "actionNew")->trigger();
        QCOMPARE(int(doc->mesh().n_vertices()), 0);
        w.editorState()->setCursor3d({0.0, 0.0, 0.3});
        action(w, "actionToolVertex")->trigger();
        QWindow *render = w.viewport()->renderWindow();
        const QRect front = w.viewport()->viewRect(ViewKind::Front);
        const QPoint c = front.center();
        const QPoint clicks[] = {c + QPoint(-80, 60), c + QPoint(80, 60), c + QPoint(0, -80)};
        for (const QPoint &p : clicks)
            QTest::mouseClick(render, Qt::LeftButton, {}, p);
        QCOMPARE(int(doc->mesh().n_vertices()), 3);
        QCOMPARE(doc->undoStack()->count(), 3);
        for (int v = 0; v < 3; ++v) {
            QCOMPARE(float(point(*doc, v).z()), 0.3f); // the 3D cursor's depth (stored as float)
            const QPointF at = w.viewport()->projectToWindow(ViewKind::Front, point(*doc, v));
            QVERIFY((at - QPointF(clicks[v])).manhattanLength() < 2.0);
        }
        // The cursor followed the last vertex.
        QVERIFY((w.editorState()->cursor3d() - point(*doc, 2)).norm() < 1e-6); // float storage

        action(w, "actionToolFace")->trigger();
        QTest::mouseClick(render, Qt::LeftButton, {}, clicks[0]);
        // The same vertex twice: refused, said in the status bar.
        QTest::mouseClick(render, Qt::LeftButton, {}, clicks[0]);
        QVERIFY(w.toolText().contains(QStringLiteral("three distinct")));
        QTest::mouseClick(render, Qt::LeftButton, {}, clicks[2]);
        QTest::mouseClick(render, Qt::LeftButton, {}, clicks[1]);
        QCOMPARE(int(doc->mesh().n_faces()), 1);
        QCOMPARE(doc->undoStack()->count(), 4);
        // Clicked clockwise on screen, yet it faces the front view's camera (+Z).
        const Mesh &mesh = doc->mesh();
        const auto fh = OpenMesh::FaceHandle(0);
        std::vector<Eigen::Vector3d> corners;
        for (auto vh : mesh.fv_range(fh))
            corners.push_back(point(*doc, vh.idx()));
        const Eigen::Vector3d normal = (corners[1] - corners[0]).cross(corners[2] - corners[0]);
        QVERIFY(normal.z() > 0.0);
        keepScreenshot(w, QStringLiteral("modelling-face-tool.png"));
        action(w, "actionUndo")->trigger();
        QCOMPARE(int(doc->mesh().n_faces()), 0);
    }

    void primitiveDialogValidatesAsTyped()
    {
        MainWindow &w = *m_window;
        Document *doc = w.document();
        const int faces = int(doc->mesh().n_faces());
        const int groups = int(doc->content().groups.size());
        bool checked = false;
        answerNextDialog(&w, [&](QDialog *dialog) {
            auto *slices = dialog->findChild<QSpinBox *>(QStringLiteral("slices"));
            auto *stacks = dialog->findChild<QSpinBox *>(QStringLiteral("stacks"));
            auto *ok = dialog->findChild<QDialogButtonBox *>()->button(QDialogButtonBox::Ok);
            auto *problem = dialog->findChild<QLabel *>(QStringLiteral("problem"));
            QCOMPARE(slices->value(), 12); // the paper's 12 x 6
            QCOMPARE(stacks->value(), 6);
            QVERIFY(ok->isEnabled());
            typeInto(slices, QStringLiteral("2"));
            QVERIFY(!ok->isEnabled());
            QVERIFY(problem->text().contains(QStringLiteral("3")));
            typeInto(slices, QStringLiteral("12"));
            typeInto(dialog->findChild<QDoubleSpinBox *>(QStringLiteral("sizeX")),
                     QStringLiteral("0"));
            QVERIFY(!ok->isEnabled());
            typeInto(dialog->findChild<QDoubleSpinBox *>(QStringLiteral("sizeX")),
                     QStringLiteral("0.4"));
            QVERIFY(ok->isEnabled());
            checked = true;
            QTest::mouseClick(ok, Qt::LeftButton);
        });
        action(w, "actionAddPrimitive")->trigger();
        QVERIFY(checked);
        // 12 slices x 6 stacks: 12 x 4 quads and two fans of 12.
        QCOMPARE(int(doc->mesh().n_faces()), faces + 12 * 4 * 2 + 2 * 12);
        QCOMPARE(int(doc->content().groups.size()), groups + 1);
        QCOMPARE(doc->content().groups.back().name, QStringLiteral("Sphere01"));
        QCOMPARE(doc->undoStack()->count(), 1);

        // The Primitive tool drags the same sphere out in the front view.
        action(w, "actionToolPrimitive")->trigger();
        const QRect front = w.viewport()->viewRect(ViewKind::Front);
        drag(w.viewport()->renderWindow(), front.center(), front.center() + QPoint(80, 80));
        QCOMPARE(int(doc->content().groups.size()), groups + 2);
        QCOMPARE(doc->undoStack()->count(), 2);
    }

    void weldSnapTurnEdgeAndAlignFromTheMeshMenu()
    {
        MainWindow &w = *m_window;
        Document *doc = w.document();
        const Mesh &mesh = doc->mesh();

        // Turn Edge: two faces that share an edge that can be flipped; the quad's other
        // diagonal replaces it, as one undo step, the face count unchanged.
        int faceA = -1;
        int faceB = -1;
        for (const auto eh : mesh.edges()) {
            if (mesh.is_boundary(eh) || !mesh.is_flip_ok(eh))
                continue;
            faceA = mesh.face_handle(mesh.halfedge_handle(eh, 0)).idx();
            faceB = mesh.face_handle(mesh.halfedge_handle(eh, 1)).idx();
            break;
        }
        QVERIFY(faceA >= 0 && faceB >= 0);
        auto cornersOf = [doc](int f) {
            std::vector<int> v;
            for (const auto vh : doc->mesh().fv_range(OpenMesh::FaceHandle(f)))
                v.push_back(vh.idx());
            std::sort(v.begin(), v.end());
            return v;
        };
        action(w, "actionModeFaces")->trigger();
        DocumentSelection::selectFaces(*doc, std::vector<int>{faceA, faceB}, SelectionOp::Replace);
        const QByteArray beforeTurn = doc->fingerprint();
        const std::vector<int> a0 = cornersOf(faceA);
        const int faces = int(mesh.n_faces());
        action(w, "actionTurnEdge")->trigger();
        QVERIFY2(doc->undoStack()->count() == 1, qPrintable(w.statusBar()->currentMessage()));
        QCOMPARE(int(doc->mesh().n_faces()), faces);
        const std::vector<std::vector<int>> turned = [&] {
            std::vector<std::vector<int>> all;
            for (int f : DocumentSelection::selectedFaces(doc->mesh()))
                all.push_back(cornersOf(f));
            return all;
        }();
        QCOMPARE(int(turned.size()), 2);
        QVERIFY(turned[0] != a0 && turned[1] != a0);
        action(w, "actionUndo")->trigger();
        DocumentSelection::selectFaces(*doc, std::vector<int>{faceA, faceB}, SelectionOp::Replace);
        QCOMPARE(doc->fingerprint(), beforeTurn);

        // Weld Together: a vertex unwelded into one copy per triangle, the copies welded back
        // into one vertex, at their (shared) position.
        action(w, "actionModeVertices")->trigger();
        const int vertices = int(doc->mesh().n_vertices());
        const int facesBefore = int(doc->mesh().n_faces());
        DocumentSelection::selectVertices(*doc, std::vector<int>{7}, SelectionOp::Replace);
        const Eigen::Vector3d where = point(*doc, 7);
        action(w, "actionUnweld")->trigger();
        QCOMPARE(doc->undoStack()->index(), 1); // the turn was undone: the unweld replaces it
        const std::vector<int> copies = DocumentSelection::selectedVertices(doc->mesh());
        QVERIFY(copies.size() >= 3);
        QCOMPARE(int(doc->mesh().n_vertices()), vertices + int(copies.size()) - 1);
        action(w, "actionWeld")->trigger();
        QVERIFY2(doc->undoStack()->index() == 2, qPrintable(w.statusBar()->currentMessage()));
        QCOMPARE(int(doc->mesh().n_vertices()), vertices);
        QCOMPARE(int(doc->mesh().n_faces()), facesBefore);
        const std::vector<int> welded = DocumentSelection::selectedVertices(doc->mesh());
        QCOMPARE(int(welded.size()), 1);
        QCOMPARE(point(*doc, welded.front()), where);
        action(w, "actionUndo")->trigger();
        action(w, "actionUndo")->trigger();
        QCOMPARE(int(doc->mesh().n_vertices()), vertices);

        // Snap Together: three vertices far apart (no triangle has two of them, or it would
        // collapse and be refused) to their mean, still three vertices.
        const int n = int(doc->mesh().n_faces());
        const std::vector<int> three{cornersOf(0).front(), cornersOf(n / 3).front(),
                                     cornersOf(2 * n / 3).front()};
        DocumentSelection::selectVertices(*doc, three, SelectionOp::Replace);
        const Eigen::Vector3d mean =
            (point(*doc, three[0]) + point(*doc, three[1]) + point(*doc, three[2])) / 3.0;
        const int before = int(doc->mesh().n_vertices());
        action(w, "actionSnapTogether")->trigger();
        QCOMPARE(int(doc->mesh().n_vertices()), before);
        for (int v : three)
            QVERIFY2((point(*doc, v) - mean).norm() < 1e-6,
                     qPrintable(QStringLiteral("%1 off by %2; %3")
                                    .arg(v)
                                    .arg((point(*doc, v) - mean).norm())
                                    .arg(w.statusBar()->currentMessage())));
        action(w, "actionUndo")->trigger();

        // Align to Sketch: the selection into the front sketch's plane through the 3D cursor
        // (z = the cursor's z), the other coordinates kept.
        w.editorState()->setCursor3d(Eigen::Vector3d(0, 0, 0.05));
        const int one = three[0];
        const Eigen::Vector3d p1 = point(*doc, one);
        DocumentSelection::selectVertices(*doc, three, SelectionOp::Replace);
        QTest::mouseMove(w.viewport()->renderWindow(),
                         w.viewport()->viewRect(ViewKind::Front).center());
        action(w, "actionAlignToSketch")->trigger();
        for (int v : three)
            QCOMPARE(float(point(*doc, v).z()), 0.05f);
        QCOMPARE(point(*doc, one).x(), p1.x());
        QCOMPARE(point(*doc, one).y(), p1.y());
        action(w, "actionUndo")->trigger();
        QCOMPARE(point(*doc, one), p1);
    }

    void primitiveDialogMakesEachKind_data()
    {
        QTest::addColumn<int>("kind"); // the dialog's list: sphere, geosphere, box, cylinder, plane
        QTest::addColumn<QString>("group");
        QTest::addColumn<int>("faces");
        QTest::newRow("box") << 2 << "Box01" << 12;
        QTest::newRow("cylinder") << 3 << "Cylinder01" << -1; // sides x stacks x 2 + caps
        QTest::newRow("plane") << 4 << "Plane01" << 2;
        QTest::newRow("geosphere") << 1 << "GeoSphere01" << 20 * 16;
    }

    void primitiveDialogMakesEachKind()
    {
        QFETCH(int, kind);
        QFETCH(QString, group);
        QFETCH(int, faces);
        MainWindow &w = *m_window;
        Document *doc = w.document();
        const int before = int(doc->mesh().n_faces());
        bool answered = false;
        answerNextDialog(&w, [&](QDialog *dialog) {
            auto *kinds = dialog->findChild<QComboBox *>(QStringLiteral("kind"));
            QVERIFY(kinds);
            kinds->setCurrentIndex(kind);
            auto *ok = dialog->findChild<QDialogButtonBox *>()->button(QDialogButtonBox::Ok);
            QVERIFY(ok->isEnabled());
            answered = true;
            QTest::mouseClick(ok, Qt::LeftButton);
        });
        action(w, "actionAddPrimitive")->trigger();
        QVERIFY(answered);
        QCOMPARE(doc->undoStack()->count(), 1);
        QCOMPARE(doc->content().groups.back().name, group);
        const int added = int(doc->mesh().n_faces()) - before;
        if (faces >= 0)
            QCOMPARE(added, faces);
        else
            QVERIFY(added >= 12 * 2 + 2 * 10); // 12 sides, one stack, two capped ends
        // What it made saves to MS3D and reads back as the same document.
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("primitive.ms3d"));
        IoError error;
        QStringList warnings;
        QVERIFY2(FormatRegistry::writeFile(path, doc->content(), {}, &error, &warnings),
                 qPrintable(error.message()));
        DocumentContent back;
        QVERIFY2(FormatRegistry::readFile(path, &back, &error, &warnings),
                 qPrintable(error.message()));
        QCOMPARE(int(back.mesh.n_faces()), int(doc->mesh().n_faces()));
        QCOMPARE(back.groups.back().name, group);
    }

private:
    std::unique_ptr<MainWindow> m_window;
    std::unique_ptr<PromptRecorder> m_prompts;
};

QTEST_MAIN(TestModelling)
#include "tst_modelling.moc"
