// The skeleton outliner and the joint inspector, driven as a user does: selection both ways,
// rename in place, drag-and-drop reparenting, typed limits (impossible ones refused), mirror mode
// editing both sides in one undo step, adding and deleting joints.
#include "guitesthelpers.h"

#include "editor/application/editorstate.h"
#include "editor/application/languagemanager.h"
#include "editor/application/mainactions.h"
#include "editor/application/mainwindow.h"
#include "editor/application/preferences.h"
#include "editor/files/recentfiles.h"
#include "editor/panels/doflimitseditor.h"
#include "editor/panels/jointinspector.h"
#include "editor/panels/outlinermodel.h"
#include "editor/panels/outlinerpanel.h"
#include "editor/tools/abstracttool.h"
#include "editor/viewport/viewportwidget.h"

#include "model/commands/jointmirror.h"
#include "model/document.h"

#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QMenuBar>
#include <QMimeData>
#include <QPushButton>
#include <QScreen>
#include <QTableWidget>
#include <QTimer>
#include <QTreeView>
#include <QUndoStack>
#include <QUndoView>
#include <QXmlStreamReader>

using namespace marionette;
using namespace marionette::testing;

namespace {
constexpr double kDeg = 3.14159265358979323846 / 180.0;
} // namespace

class TestPanels : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;

private Q_SLOTS:
    void initTestCase()
    {
        isolateUserFolders();
        // Spin boxes parse what is typed in the default locale: make it one with a '.' decimal.
        QLocale::setDefault(QLocale(QLocale::English, QLocale::UnitedStates));
    }

    void outlinerFollowsTheSelectionBothWays()
    {
        MainWindow window;
        PromptRecorder windowPrompts(window.prompts());
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        OutlinerModel *model = window.outliner()->model();
        QTreeView *view = window.outliner()->view();
        const JointId knee = jointByHanim(*window.document(), "l_knee");
        QVERIFY(knee.isValid());
        window.editorState()->selectJoint(knee);
        QCOMPARE(model->jointAt(view->selectionModel()->currentIndex()), knee);
        QCOMPARE(view->selectionModel()->selectedRows().size(), 1);

        // A click in the outliner selects in the editor (and so in every view and the inspector).
        const JointId hip = jointByHanim(*window.document(), "l_hip");
        const QModelIndex hipIndex = model->indexOf(hip);
        view->scrollTo(hipIndex);
        QTest::mouseClick(view->viewport(), Qt::LeftButton, Qt::NoModifier,
                          view->visualRect(hipIndex).center());
        QCOMPARE(window.editorState()->selectedJoints(), std::vector<JointId>{hip});
        QCOMPARE(window.inspector()->joint(), hip);
        QCOMPARE(window.inspector()->nameEdit()->text(), window.document()->rig().joint(hip)->name);
        // Ctrl+click adds.
        const QModelIndex kneeIndex = model->indexOf(knee);
        QTest::mouseClick(view->viewport(), Qt::LeftButton, Qt::ControlModifier,
                          view->visualRect(kneeIndex).center());
        QCOMPARE(window.editorState()->selectedJoints().size(), size_t(2));
        QCOMPARE(window.editorState()->currentJoint(), knee);
    }

    void renameInTheOutliner()
    {
        MainWindow window;
        PromptRecorder prompts(window.prompts());
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        const JointId knee = jointByHanim(*window.document(), "l_knee");
        window.editorState()->selectJoint(knee);
        const int steps = window.document()->undoStack()->count();
        window.actions()->renameJoint->trigger(); // F2
        // The in-place editor the tree opened on the current joint's name.
        auto *editor = window.outliner()->view()->viewport()->findChild<QLineEdit *>();
        QVERIFY(editor);
        QCOMPARE(editor->text(), QStringLiteral("l_knee"));
        editor->selectAll();
        QTest::keyClicks(editor, QStringLiteral("left_knee"));
        QTest::keyClick(editor, Qt::Key_Return);
        // The delegate commits the edit from the event loop.
        QTRY_COMPARE(window.document()->rig().joint(knee)->name, QStringLiteral("left_knee"));
        QCOMPARE(window.document()->undoStack()->count(), steps + 1);

        // A name another joint has is refused with a message; nothing changes.
        const JointId hip = jointByHanim(*window.document(), "l_hip");
        const QString hipName = window.document()->rig().joint(hip)->name;
        QVERIFY(!window.outliner()->model()->setData(window.outliner()->model()->indexOf(knee),
                                                     hipName));
        QCOMPARE(window.document()->rig().joint(knee)->name, QStringLiteral("left_knee"));
        QCOMPARE(prompts.texts(UserPrompts::Severity::Warning).size(), 1);
        QVERIFY(prompts.texts().last().contains(hipName));
    }

    void mirrorModeRenamesThePartner()
    {
        MainWindow window;
        PromptRecorder prompts(window.prompts());
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        Document *document = window.document();
        const JointId left = jointByHanim(*document, "l_knee");
        const JointId right = jointByHanim(*document, "r_knee");
        window.actions()->mirrorMode->trigger();
        QVERIFY(window.editorState()->mirrorMode());
        window.editorState()->selectJoint(left);
        QUndoStack *undo = document->undoStack();
        const int steps = undo->count();

        // In the outliner (F2) ...
        window.actions()->renameJoint->trigger();
        auto *editor = window.outliner()->view()->viewport()->findChild<QLineEdit *>();
        QVERIFY(editor);
        editor->selectAll();
        QTest::keyClicks(editor, QStringLiteral("l_knee_joint"));
        QTest::keyClick(editor, Qt::Key_Return);
        QTRY_COMPARE(document->rig().joint(left)->name, QStringLiteral("l_knee_joint"));
        QCOMPARE(document->rig().joint(right)->name, QStringLiteral("r_knee_joint"));
        QCOMPARE(undo->count(), steps + 1); // both sides, one step

        // ... and the H-Anim name in the inspector.
        QLineEdit *hanim =
            window.inspector()->findChild<QLineEdit *>(QStringLiteral("jointHanimName"));
        QVERIFY(hanim);
        // setText: typing would open the H-Anim name completer, which takes the Return key.
        hanim->setFocus();
        hanim->setText(QStringLiteral("l_knee_custom"));
        QTest::keyClick(hanim, Qt::Key_Return);
        QCOMPARE(document->rig().joint(left)->hanimName, QStringLiteral("l_knee_custom"));
        QCOMPARE(document->rig().joint(right)->hanimName, QStringLiteral("r_knee_custom"));
        QCOMPARE(undo->count(), steps + 2);

        // A name without a side prefix has no mirror image: only the edited joint changes.
        QVERIFY(window.outliner()->model()->setData(window.outliner()->model()->indexOf(left),
                                                    QStringLiteral("knee")));
        QCOMPARE(document->rig().joint(left)->name, QStringLiteral("knee"));
        QCOMPARE(document->rig().joint(right)->name, QStringLiteral("r_knee_joint"));
        QVERIFY(prompts.texts(UserPrompts::Severity::Warning).isEmpty());
    }

    void reparentByDragAndDrop()
    {
        // The drop goes through the model's dropMimeData with the MIME data the view would
        // drag (QTest cannot drive QDrag's own event loop).
        MainWindow window;
        PromptRecorder prompts(window.prompts());
        OutlinerModel *model = window.outliner()->model();
        Document *document = window.document();
        const JointId hand = jointByHanim(*document, "l_wrist").isValid()
                                 ? jointByHanim(*document, "l_wrist")
                                 : jointByHanim(*document, "l_radiocarpal");
        const JointId elbow = jointByHanim(*document, "l_elbow");
        const JointId shoulder = jointByHanim(*document, "l_shoulder");
        QVERIFY(hand.isValid() && elbow.isValid() && shoulder.isValid());
        const Eigen::Vector3d handWorld =
            document->rig().restWorldPositions().at(document->rig().indexOf(hand));
        std::unique_ptr<QMimeData> data(model->mimeData({model->indexOf(hand)}));
        const QModelIndex target = model->indexOf(shoulder);
        QVERIFY(model->canDropMimeData(data.get(), Qt::MoveAction, -1, -1, target));
        const int steps = document->undoStack()->count();
        QVERIFY(model->dropMimeData(data.get(), Qt::MoveAction, -1, -1, target));
        QCOMPARE(document->rig().joint(hand)->parent, shoulder);
        QCOMPARE(document->undoStack()->count(), steps + 1);
        // The joint stays where it was in the world.
        const Eigen::Vector3d after =
            document->rig().restWorldPositions().at(document->rig().indexOf(hand));
        QVERIFY((after - handWorld).norm() < 1e-9);
        // The tree shows it under its new parent.
        QCOMPARE(model->parent(model->indexOf(hand)), model->indexOf(shoulder));

        // A joint cannot go under its own child.
        std::unique_ptr<QMimeData> up(model->mimeData({model->indexOf(shoulder)}));
        QVERIFY(!model->canDropMimeData(up.get(), Qt::MoveAction, -1, -1, model->indexOf(elbow)));
        QVERIFY(!model->dropMimeData(up.get(), Qt::MoveAction, -1, -1, model->indexOf(elbow)));
        QCOMPARE(document->undoStack()->count(), steps + 1);
        QCOMPARE(prompts.texts(UserPrompts::Severity::Warning).size(), 1);
        document->undoStack()->undo();
        QCOMPARE(document->rig().joint(hand)->parent, elbow);
    }

    void inspectorEditsLimitsAndRefusesImpossibleOnes()
    {
        MainWindow window;
        PromptRecorder windowPrompts(window.prompts());
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        Document *document = window.document();
        JointInspector *inspector = window.inspector();
        QVERIFY(!inspector->isEnabled()); // nothing selected
        const JointId shoulder = jointByHanim(*document, "l_shoulder");
        window.editorState()->selectJoint(shoulder);
        QVERIFY(inspector->isEnabled());
        QCOMPARE(inspector->joint(), shoulder);
        DofLimitsEditor *limits = inspector->limitsEditor();
        QUndoStack *undo = document->undoStack();
        int steps = undo->count();
        if (limits->freeBox(0)->isChecked()) {
            QTest::mouseClick(limits->freeBox(0), Qt::LeftButton);
            QCOMPARE(undo->count(), ++steps);
        }
        QVERIFY(limits->minimumBox(0)->isEnabled());
        typeInto(limits->minimumBox(0), QStringLiteral("-30"));
        QCOMPARE(undo->count(), ++steps);
        QVERIFY(std::abs(document->rig().joint(shoulder)->limits.axis[0].min + 30 * kDeg) < 1e-9);
        typeInto(limits->maximumBox(0), QStringLiteral("75.5"));
        QCOMPARE(undo->count(), ++steps);
        QVERIFY(std::abs(document->rig().joint(shoulder)->limits.axis[0].max - 75.5 * kDeg) < 1e-9);

        // Max below min: refused next to the fields, never applied.
        const DofLimits kept = document->rig().joint(shoulder)->limits;
        typeInto(limits->maximumBox(0), QStringLiteral("-45"));
        QCOMPARE(undo->count(), steps);
        QCOMPARE(document->rig().joint(shoulder)->limits, kept);
        QVERIFY2(!limits->errorText().isEmpty(), "no message for min > max");
        QVERIFY(limits->findChild<QLabel *>(QStringLiteral("limitsError"))->isVisible());
        // Fixing it clears the message and applies.
        typeInto(limits->maximumBox(0), QStringLiteral("45"));
        QCOMPARE(undo->count(), ++steps);
        QVERIFY(limits->errorText().isEmpty());
        // Undo goes back one edit at a time.
        window.actions()->undo->trigger();
        QCOMPARE(document->rig().joint(shoulder)->limits, kept);
        QCOMPARE(limits->maximumBox(0)->value(), 75.5);
    }

    void inspectorEditsNameOffsetAndRotation()
    {
        MainWindow window;
        PromptRecorder prompts(window.prompts());
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        Document *document = window.document();
        JointInspector *inspector = window.inspector();
        const JointId knee = jointByHanim(*document, "l_knee");
        window.editorState()->selectJoint(knee);
        QUndoStack *undo = document->undoStack();
        const int steps = undo->count();

        inspector->nameEdit()->setFocus();
        inspector->nameEdit()->selectAll();
        QTest::keyClicks(inspector->nameEdit(), QStringLiteral("knee_L"));
        QTest::keyClick(inspector->nameEdit(), Qt::Key_Return);
        QCOMPARE(document->rig().joint(knee)->name, QStringLiteral("knee_L"));

        const Eigen::Vector3d offset = document->rig().joint(knee)->offset;
        typeInto(inspector->offsetBox(2), QStringLiteral("0.125"));
        QCOMPARE(document->rig().joint(knee)->offset.z(), 0.125);
        QCOMPARE(document->rig().joint(knee)->offset.x(), offset.x()); // untouched: exact
        typeInto(inspector->rotationBox(0), QStringLiteral("15"));
        QVERIFY(std::abs(document->rig().joint(knee)->restRotation.x() - 15 * kDeg) < 1e-12);
        QCOMPARE(undo->count(), steps + 3);

        // An empty name is refused with a message; the field shows the name again.
        inspector->nameEdit()->setFocus();
        inspector->nameEdit()->selectAll();
        QTest::keyClick(inspector->nameEdit(), Qt::Key_Delete);
        QTest::keyClick(inspector->nameEdit(), Qt::Key_Return);
        QCOMPARE(document->rig().joint(knee)->name, QStringLiteral("knee_L"));
        QVERIFY(!inspector->errorText().isEmpty());
        QCOMPARE(inspector->nameEdit()->text(), QStringLiteral("knee_L"));
        QCOMPARE(undo->count(), steps + 3);
    }

    void mirrorModeEditsBothSidesInOneStep()
    {
        MainWindow window;
        PromptRecorder windowPrompts(window.prompts());
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        Document *document = window.document();
        JointInspector *inspector = window.inspector();
        const JointId left = jointByHanim(*document, "l_shoulder");
        const JointId right = jointByHanim(*document, "r_shoulder");
        QCOMPARE(mirrorPartner(document->rig(), left), right);
        window.actions()->mirrorMode->trigger();
        QVERIFY(window.editorState()->mirrorMode());
        window.editorState()->selectJoint(left);
        QUndoStack *undo = document->undoStack();
        const QByteArray before = document->fingerprint();
        const int steps = undo->count();

        DofLimitsEditor *limits = inspector->limitsEditor();
        // Y limits of a ball joint: [a, b] on the left is [-b, -a] on the right.
        if (limits->freeBox(1)->isChecked())
            QTest::mouseClick(limits->freeBox(1), Qt::LeftButton);
        typeInto(limits->minimumBox(1), QStringLiteral("-20"));
        typeInto(limits->maximumBox(1), QStringLiteral("60"));
        const AxisLimit leftY = document->rig().joint(left)->limits.axis[1];
        const AxisLimit rightY = document->rig().joint(right)->limits.axis[1];
        QVERIFY(std::abs(leftY.min + 20 * kDeg) < 1e-9 && std::abs(leftY.max - 60 * kDeg) < 1e-9);
        QVERIFY(std::abs(rightY.min + 60 * kDeg) < 1e-9 && std::abs(rightY.max - 20 * kDeg) < 1e-9);

        // Offset: the partner's pivot is the mirror image across X.
        typeInto(inspector->offsetBox(1), QStringLiteral("0.05"));
        const auto world = document->rig().restWorldPositions();
        const Eigen::Vector3d l = world.at(document->rig().indexOf(left));
        const Eigen::Vector3d r = world.at(document->rig().indexOf(right));
        QVERIFY2((r - mirroredAcrossX(l)).norm() < 1e-9, "partner not mirrored");

        // Rest rotation about Z turns the other way on the other side.
        typeInto(inspector->rotationBox(2), QStringLiteral("10"));
        QVERIFY(std::abs(document->rig().joint(right)->restRotation.z() + 10 * kDeg) < 1e-9);
        QVERIFY(std::abs(document->rig().joint(left)->restRotation.z() - 10 * kDeg) < 1e-9);

        // Each edit of both sides is one undo step.
        const int edits = undo->count() - steps;
        QVERIFY(edits >= 4 && edits <= 5); // (+1 when Y had to be unfreed first)
        for (int i = 0; i < edits; ++i)
            window.actions()->undo->trigger();
        QCOMPARE(document->fingerprint(), before);

        // Mirror off: only the edited side changes.
        window.actions()->mirrorMode->trigger();
        QVERIFY(!window.editorState()->mirrorMode());
        const RigJoint rightBefore = *document->rig().joint(right);
        typeInto(inspector->rotationBox(2), QStringLiteral("10"));
        QVERIFY(std::abs(document->rig().joint(left)->restRotation.z() - 10 * kDeg) < 1e-9);
        QCOMPARE(*document->rig().joint(right), rightBefore);
        window.actions()->undo->trigger();
        QCOMPARE(document->fingerprint(), before);
    }

    void addAndDeleteJoints()
    {
        MainWindow window;
        PromptRecorder windowPrompts(window.prompts());
        Document *document = window.document();
        const JointId knee = jointByHanim(*document, "l_knee");
        const std::vector<JointId> kneeChildren = document->rig().children(knee);
        QVERIFY(!kneeChildren.empty());
        const int joints = document->rig().jointCount();
        window.editorState()->selectJoint(knee);
        window.actions()->addChildJoint->trigger();
        QCOMPARE(document->rig().jointCount(), joints + 1);
        const JointId added = window.editorState()->currentJoint();
        QVERIFY(added.isValid() && added != knee);
        QCOMPARE(document->rig().joint(added)->parent, knee);
        QCOMPARE(window.inspector()->joint(), added);

        window.editorState()->selectJoint(knee);
        window.actions()->deleteJoint->trigger();
        QCOMPARE(document->rig().jointCount(), joints);
        QVERIFY(!document->rig().joint(knee));
        const JointId hip = jointByHanim(*document, "l_hip");
        for (JointId child : kneeChildren)
            QCOMPARE(document->rig().joint(child)->parent, hip);
        QCOMPARE(document->rig().joint(added)->parent, hip);
        window.actions()->undo->trigger();
        QCOMPARE(document->rig().joint(added)->parent, knee);
    }
};

QTEST_MAIN(TestPanels)
#include "tst_panels.moc"
