// Select and Move joint driven like a user drives them: QTest mouse events on the viewport's
// render window, checked on the editor state, the document and its undo stack.

#include "viewporttesthelpers.h"

#include "editor/tools/movejointtool.h"
#include "editor/tools/selecttool.h"

#include <QUndoStack>

using namespace marionette;
using namespace marionette::testing;

class TestJointTools : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void initTestCase();
    void init();

    void clickSelectsCtrlClickAdds();
    void clickOnEmptySpaceClears();
    void dragMovesJointAndChildrenFollow();
    void shiftDragKeepsChildrenInPlace();
    void escapeCancelsTheDrag();
    void mirrorModeMovesThePartner();
    void undoRestoresAndRedoReapplies();
    void toolsDescribeThemselves();

private:
    /// Drags from `from` to `to` in small steps with the left button.
    void drag(QPoint from, QPoint to, Qt::KeyboardModifiers releaseModifiers = Qt::NoModifier);

    ViewportFixture f;
    std::unique_ptr<SelectTool> m_select;
    std::unique_ptr<MoveJointTool> m_move;
};

void TestJointTools::initTestCase()
{
    QVERIFY2(f.open(), "the sample humanoid or the render window is not available");
    m_select = std::make_unique<SelectTool>(&f.state);
    m_move = std::make_unique<MoveJointTool>(&f.state);
    QVERIFY(!f.capture().isNull());
}

void TestJointTools::init()
{
    f.document.resetContent(makeSampleHumanoid());
    f.state.clearSelection();
    f.state.setMirrorMode(false);
    f.state.setShadingMode(ShadingMode::XRay);
    f.state.setActiveTool(m_select.get());
    f.widget->showQuad();
    f.widget->frameAll();
    // Let the window settle (pending expose/resize events) before pixels are computed.
    QCoreApplication::processEvents();
}

void TestJointTools::drag(QPoint from, QPoint to, Qt::KeyboardModifiers releaseModifiers)
{
    QWindow *window = f.widget->renderWindow();
    QTest::mousePress(window, Qt::LeftButton, releaseModifiers, from);
    const int steps = 10;
    for (int i = 1; i <= steps; ++i)
        QTest::mouseMove(window, from + (to - from) * i / steps);
    QTest::mouseRelease(window, Qt::LeftButton, releaseModifiers, to);
}

void TestJointTools::clickSelectsCtrlClickAdds()
{
    const JointId knee = f.joint("l_knee");
    const JointId elbow = f.joint("r_elbow");
    QWindow *window = f.widget->renderWindow();
    QTest::mouseClick(window, Qt::LeftButton, Qt::NoModifier,
                      f.pixel(ViewKind::Front, f.posedPosition(knee)));
    QCOMPARE(f.state.selectedJoints(), std::vector<JointId>{knee});
    // In another view, with Ctrl: added.
    QTest::mouseClick(window, Qt::LeftButton, Qt::ControlModifier,
                      f.pixel(ViewKind::Side, f.posedPosition(elbow)));
    QCOMPARE(f.state.selectedJoints(), (std::vector<JointId>{knee, elbow}));
    // Ctrl+click on a selected joint removes it; in the perspective view too.
    QTest::mouseClick(window, Qt::LeftButton, Qt::ControlModifier,
                      f.pixel(ViewKind::Perspective, f.posedPosition(knee)));
    QCOMPARE(f.state.selectedJoints(), std::vector<JointId>{elbow});
    // A plain click replaces the selection. (From the top the arm's joints are stacked; the
    // one nearest the camera, the shoulder, is picked.)
    const JointId shoulder = f.joint("l_shoulder");
    QTest::mouseClick(window, Qt::LeftButton, Qt::NoModifier,
                      f.pixel(ViewKind::Top, f.posedPosition(shoulder)));
    QCOMPARE(f.state.selectedJoints(), std::vector<JointId>{shoulder});
}

void TestJointTools::clickOnEmptySpaceClears()
{
    f.state.selectJoint(f.joint("l_knee"));
    const QPoint empty = f.pixel(ViewKind::Front, Eigen::Vector3d(0.7, 1.6, 0.0));
    QVERIFY(f.widget->viewRect(ViewKind::Front).contains(empty));
    QTest::mouseClick(f.widget->renderWindow(), Qt::LeftButton, Qt::NoModifier, empty);
    QVERIFY2(f.state.selectedJoints().empty(),
             qPrintable(QStringLiteral("at %1,%2 still %3 selected")
                            .arg(empty.x())
                            .arg(empty.y())
                            .arg(f.state.selectedJoints().size())));
}

void TestJointTools::dragMovesJointAndChildrenFollow()
{
    f.state.setActiveTool(m_move.get());
    const JointId elbow = f.joint("l_elbow");
    const JointId wrist = f.joint("l_radiocarpal");
    const Eigen::Vector3d elbowBefore = f.restPosition(elbow);
    const Eigen::Vector3d wristBefore = f.restPosition(wrist);
    const Eigen::Vector3d shoulderBefore = f.restPosition(f.joint("l_shoulder"));
    const int commands = f.document.undoStack()->count();
    const double unit = f.unitsPerPixel(ViewKind::Front);

    const QPoint from = f.pixel(ViewKind::Front, elbowBefore);
    const QPoint offset(40, -30); // right and up on screen: +X and +Y in the front view
    drag(from, from + offset);

    QCOMPARE(f.document.undoStack()->count(), commands + 1);
    QCOMPARE(f.state.selectedJoints(), std::vector<JointId>{elbow});
    const Eigen::Vector3d moved = f.restPosition(elbow) - elbowBefore;
    QVERIFY2(std::abs(moved.x() - 40 * unit) <= unit && std::abs(moved.y() - 30 * unit) <= unit &&
                 std::abs(moved.z()) < 1e-9,
             qPrintable(QStringLiteral("moved (%1, %2, %3), pixel %4")
                            .arg(moved.x())
                            .arg(moved.y())
                            .arg(moved.z())
                            .arg(unit)));
    // Children follow by the same amount; the parent stays.
    QVERIFY((f.restPosition(wrist) - wristBefore - moved).norm() < 1e-9);
    QVERIFY((f.restPosition(f.joint("l_shoulder")) - shoulderBefore).norm() < 1e-12);
}

void TestJointTools::shiftDragKeepsChildrenInPlace()
{
    f.state.setActiveTool(m_move.get());
    // The side view looks from the humanoid's right: the right knee is the one in front.
    const JointId knee = f.joint("r_knee");
    const JointId ankle = f.joint("r_talocrural");
    const Eigen::Vector3d kneeBefore = f.restPosition(knee);
    const Eigen::Vector3d ankleBefore = f.restPosition(ankle);
    const double unit = f.unitsPerPixel(ViewKind::Side);

    // In the side view screen right is +Z (the humanoid faces right).
    const QPoint from = f.pixel(ViewKind::Side, kneeBefore);
    drag(from, from + QPoint(25, 0), Qt::ShiftModifier);

    QCOMPARE(f.document.undoStack()->count(), 1);
    const Eigen::Vector3d moved = f.restPosition(knee) - kneeBefore;
    QVERIFY(std::abs(moved.z() - 25 * unit) <= unit);
    QVERIFY(std::abs(moved.x()) < 1e-9 && std::abs(moved.y()) <= unit);
    QVERIFY((f.restPosition(ankle) - ankleBefore).norm() < 1e-9);
}

void TestJointTools::escapeCancelsTheDrag()
{
    f.state.setActiveTool(m_move.get());
    const QByteArray before = f.document.fingerprint();
    const JointId elbow = f.joint("l_elbow");
    const Eigen::Vector3d start = f.restPosition(elbow);
    const QPoint from = f.pixel(ViewKind::Front, start);
    QWindow *window = f.widget->renderWindow();
    QTest::mousePress(window, Qt::LeftButton, Qt::NoModifier, from);
    for (int i = 1; i <= 5; ++i)
        QTest::mouseMove(window, from + QPoint(8 * i, 0));
    QVERIFY(m_move->isDragging());
    QVERIFY(f.restPosition(elbow).x() > start.x() + 0.01); // the preview moved it
    QTest::keyClick(window, Qt::Key_Escape);
    QVERIFY(!m_move->isDragging());
    QTest::mouseRelease(window, Qt::LeftButton, Qt::NoModifier, from + QPoint(40, 0));
    QCOMPARE(f.document.undoStack()->count(), 0);
    QCOMPARE(f.document.fingerprint(), before);
}

void TestJointTools::mirrorModeMovesThePartner()
{
    f.state.setActiveTool(m_move.get());
    f.state.setMirrorMode(true);
    const JointId left = f.joint("l_elbow");
    const JointId right = f.joint("r_elbow");
    const QPoint from = f.pixel(ViewKind::Front, f.restPosition(left));
    drag(from, from + QPoint(30, 20));
    QCOMPARE(f.document.undoStack()->count(), 1);
    const Eigen::Vector3d l = f.restPosition(left);
    const Eigen::Vector3d r = f.restPosition(right);
    QVERIFY((r - Eigen::Vector3d(-l.x(), l.y(), l.z())).norm() < 1e-9);
}

void TestJointTools::undoRestoresAndRedoReapplies()
{
    f.state.setActiveTool(m_move.get());
    const QByteArray before = f.document.fingerprint();
    const JointId elbow = f.joint("l_elbow");
    const QPoint from = f.pixel(ViewKind::Front, f.restPosition(elbow));
    drag(from, from + QPoint(-20, 25));
    const QByteArray after = f.document.fingerprint();
    QVERIFY(after != before);
    f.document.undoStack()->undo();
    QCOMPARE(f.document.fingerprint(), before);
    f.document.undoStack()->redo();
    QCOMPARE(f.document.fingerprint(), after);
}

void TestJointTools::toolsDescribeThemselves()
{
    QVERIFY(!m_select->name().isEmpty());
    QVERIFY(m_move->statusText().contains(QStringLiteral("Shift")));
    f.state.setActiveTool(m_move.get());
    m_move->activate();
    QCOMPARE(f.state.statusMessage(), m_move->statusText());
}

QTEST_MAIN(TestJointTools)
#include "tst_jointtools.moc"
