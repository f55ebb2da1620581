// The main window as a user meets it: title and modified mark, menus, shortcuts and the keys
// that trigger them, New/Save prompts, undo history, recent files, window layout kept between
// runs, status bar, Help dialogs.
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

class TestMainWindow : public QObject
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

    void opensOnTheSampleHumanoid()
    {
        MainWindow window;
        PromptRecorder windowPrompts(window.prompts());
        QVERIFY(window.document()->rig().jointCount() > 10);
        QVERIFY(window.document()->mesh().n_faces() > 100);
        QVERIFY(!window.document()->isModified());
        QVERIFY(window.document()->filePath().isEmpty());
        // Panels sit where a user expects them.
        auto *outliner = window.findChild<QDockWidget *>(QStringLiteral("outlinerDock"));
        auto *inspector = window.findChild<QDockWidget *>(QStringLiteral("inspectorDock"));
        auto *history = window.findChild<QDockWidget *>(QStringLiteral("historyDock"));
        auto *references = window.findChild<QDockWidget *>(QStringLiteral("referenceDock"));
        QVERIFY(outliner && inspector && history && references);
        QCOMPARE(window.dockWidgetArea(outliner), Qt::LeftDockWidgetArea);
        QCOMPARE(window.dockWidgetArea(inspector), Qt::RightDockWidgetArea);
        QVERIFY(window.tabifiedDockWidgets(history).contains(references));
        QCOMPARE(window.outliner()->model()->rowCount(), 1); // one root
    }

    void titleShowsFileAndModifiedMark()
    {
        MainWindow window;
        PromptRecorder prompts(window.prompts());
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QCOMPARE(window.windowHandle()->title(), QStringLiteral("Untitled"));
        const JointId root = window.document()->rig().joints().front().id;
        window.editorState()->selectJoint(root);
        typeInto(window.inspector()->offsetBox(1), QStringLiteral("0.5"));
        QVERIFY(window.document()->isModified());
        QCOMPARE(window.windowHandle()->title(), QStringLiteral("Untitled*"));
        QVERIFY(window.saveAs(m_dir.filePath("titled")));
        QCOMPARE(window.document()->filePath(),
                 QFileInfo(m_dir.filePath("titled.ms3d")).absoluteFilePath());
        QCOMPARE(window.windowHandle()->title(), QStringLiteral("titled.ms3d"));
        // Undo after saving: modified again.
        window.actions()->undo->trigger();
        QCOMPARE(window.windowHandle()->title(), QStringLiteral("titled.ms3d*"));
        // Closing asks; Cancel keeps the window open.
        prompts.answers.enqueue(PromptRecorder::kCancel);
        QVERIFY(!window.close());
        QVERIFY(window.isVisible());
        QCOMPARE(prompts.questions.size(), 1);
        prompts.answers.enqueue(QStringLiteral("Discard Changes"));
        QVERIFY(window.close());
    }

    void menusAndShortcuts()
    {
        MainWindow window;
        PromptRecorder windowPrompts(window.prompts());
        for (const char *name :
             {"menuFile", "menuEdit", "menuView", "menuSkeleton", "menuTools", "menuHelp"})
            QVERIFY2(menu(window, name), name);
        MainActions *a = window.actions();
        QCOMPARE(a->newDocument->shortcut(), QKeySequence(QStringLiteral("Ctrl+N")));
        QCOMPARE(a->open->shortcut(), QKeySequence(QStringLiteral("Ctrl+O")));
        QCOMPARE(a->save->shortcut(), QKeySequence(QStringLiteral("Ctrl+S")));
        QCOMPARE(a->saveAs->shortcut(), QKeySequence(QStringLiteral("Ctrl+Shift+S")));
        QCOMPARE(a->importMesh->shortcut(), QKeySequence(QStringLiteral("Ctrl+I")));
        QCOMPARE(a->quit->shortcut(), QKeySequence(QStringLiteral("Ctrl+Q")));
        QCOMPARE(a->undo->shortcut(), QKeySequence(QStringLiteral("Ctrl+Z")));
        QVERIFY(a->redo->shortcuts().contains(QKeySequence(QStringLiteral("Ctrl+Shift+Z"))));
        QCOMPARE(a->deleteJoint->shortcut(), QKeySequence(Qt::Key_Delete));
        QCOMPARE(a->renameJoint->shortcut(), QKeySequence(Qt::Key_F2));
        QCOMPARE(a->mirrorMode->shortcut(), QKeySequence(Qt::Key_M));
        QCOMPARE(a->toolSelect->shortcut(), QKeySequence(Qt::Key_Q));
        QCOMPARE(a->toolMove->shortcut(), QKeySequence(Qt::Key_W));
        QCOMPARE(a->maximiseView->shortcut(), QKeySequence(Qt::Key_Space));
        QCOMPARE(a->frameAll->shortcut(), QKeySequence(Qt::Key_Home));
        // Every shortcut means one thing only (an ambiguous one would trigger nothing).
        QHash<QString, QString> owner;
        for (QAction *action : window.findChildren<QAction *>()) {
            for (const QKeySequence &key : action->shortcuts()) {
                const QString k = key.toString();
                QVERIFY2(!owner.contains(k) || owner.value(k) == action->objectName(),
                         qPrintable(k + QStringLiteral(": ") + owner.value(k) +
                                    QStringLiteral(" and ") + action->objectName()));
                owner.insert(k, action->objectName());
            }
        }
        // Every menu action has an icon or is a plain text entry by design; the main ones
        // have icons for the toolbar.
        for (QAction *action :
             {a->newDocument, a->open, a->save, a->undo, a->redo, a->importMesh, a->importReference,
              a->placeAtOrigin, a->mirrorMode, a->toolSelect, a->toolMove})
            QVERIFY2(!action->icon().isNull(), qPrintable(action->objectName()));
        // Menus list the shortcuts next to the texts.
        QVERIFY(a->save->isShortcutVisibleInContextMenu());
    }

    void keyboardShortcutsWork()
    {
        MainWindow window;
        PromptRecorder windowPrompts(window.prompts());
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        window.activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(&window));
        window.outliner()->view()->setFocus();
        QTest::keyClick(window.outliner()->view(), Qt::Key_M);
        QVERIFY(window.editorState()->mirrorMode());
        QTest::keyClick(window.outliner()->view(), Qt::Key_W);
        QCOMPARE(window.toolText(), window.editorState()->activeTool()->statusText());
        QVERIFY(window.actions()->toolMove->isChecked());
        const int joints = window.document()->rig().jointCount();
        window.editorState()->selectJoint(jointByHanim(*window.document(), "l_elbow"));
        QTest::keyClick(window.outliner()->view(), Qt::Key_Delete);
        QCOMPARE(window.document()->rig().jointCount(), joints - 1);
        QTest::keyClick(window.outliner()->view(), Qt::Key_Z, Qt::ControlModifier);
        QCOMPARE(window.document()->rig().jointCount(), joints);
        QTest::keyClick(window.outliner()->view(), Qt::Key_Z,
                        Qt::ControlModifier | Qt::ShiftModifier);
        QCOMPARE(window.document()->rig().jointCount(), joints - 1);
    }

    void newAsksBeforeDiscardingAndSaveAsksForAFile()
    {
        MainWindow window;
        PromptRecorder prompts(window.prompts());
        Document *document = window.document();
        const int joints = document->rig().jointCount();
        window.editorState()->selectJoint(jointByHanim(*document, "l_knee"));
        window.actions()->addChildJoint->trigger();
        QVERIFY(document->isModified());

        prompts.answers.enqueue(PromptRecorder::kCancel);
        window.actions()->newDocument->trigger();
        QCOMPARE(document->rig().jointCount(), joints + 1);
        QCOMPARE(prompts.questions.size(), 1);

        prompts.answers.enqueue(QStringLiteral("Discard Changes"));
        window.actions()->newDocument->trigger();
        QVERIFY(document->rig().isEmpty());
        QCOMPARE(int(document->mesh().n_faces()), 0);
        QVERIFY(!document->isModified());
        QVERIFY(window.editorState()->selectedJoints().empty());
        QCOMPARE(document->undoStack()->count(), 0);

        // Save on an untitled project asks where (".ms3d" is added when left out).
        window.actions()->addChildJoint->trigger();
        prompts.files.enqueue(m_dir.filePath("fresh"));
        window.actions()->save->trigger();
        QVERIFY2(prompts.unexpected.isEmpty(), qPrintable(prompts.unexpected.join('\n')));
        QVERIFY2(!prompts.hasErrors(), qPrintable(prompts.texts().join('\n')));
        QVERIFY(QFile::exists(m_dir.filePath("fresh.ms3d")));
        QVERIFY(!document->isModified());
        // Saving again writes to the same file without asking.
        window.actions()->addChildJoint->trigger();
        window.actions()->save->trigger();
        QVERIFY(prompts.unexpected.isEmpty());
        QVERIFY(!document->isModified());
        QCOMPARE(prompts.fileRequests.size(), 1);
    }

    void shortcutsDialogListsTheKeys()
    {
        MainWindow window;
        PromptRecorder prompts(window.prompts());
        int rows = 0;
        QStringList keys;
        answerNextDialog(&window, [&](QDialog *dialog) {
            auto *table = dialog->findChild<QTableWidget *>();
            QVERIFY(table);
            rows = table->rowCount();
            for (int r = 0; r < rows; ++r)
                keys << table->item(r, 1)->text();
            dialog->reject();
        });
        window.actions()->shortcuts->trigger();
        QVERIFY(rows > 30);
        QVERIFY(keys.contains(
            QKeySequence(QStringLiteral("Ctrl+S")).toString(QKeySequence::NativeText)));
        QVERIFY(keys.contains(QStringLiteral("M")));
        // About tells the version.
        window.actions()->about->trigger();
        QVERIFY(prompts.texts(UserPrompts::Severity::Information)
                    .last()
                    .contains(QCoreApplication::applicationVersion()));
    }

    void undoHistoryListsTheSteps()
    {
        MainWindow window;
        PromptRecorder windowPrompts(window.prompts());
        Document *document = window.document();
        window.editorState()->selectJoint(jointByHanim(*document, "l_knee"));
        window.actions()->addChildJoint->trigger();
        window.actions()->addChildJoint->trigger();
        QUndoView *view = window.undoView();
        QCOMPARE(view->stack(), document->undoStack());
        QCOMPARE(view->model()->rowCount(), 3); // the opened state + two steps
        // Clicking the first row goes back to it.
        view->setCurrentIndex(view->model()->index(0, 0));
        QCOMPARE(document->undoStack()->index(), 0);
        QVERIFY(!document->isModified());
    }

    void recentFilesAreKeptAndOpened()
    {
        const QString first = m_dir.filePath("first.ms3d");
        {
            MainWindow window;
            PromptRecorder windowPrompts(window.prompts());
            QVERIFY(window.saveAs(first));
        }
        MainWindow window;
        PromptRecorder prompts(window.prompts());
        QVERIFY(window.recentFiles()->files().contains(QFileInfo(first).absoluteFilePath()));
        QMenu *recent = menu(window, "menuRecent");
        QVERIFY(recent && recent->isEnabled());
        QAction *entry = nullptr;
        for (QAction *action : recent->actions()) {
            if (action->data().toString() == QFileInfo(first).absoluteFilePath())
                entry = action;
        }
        QVERIFY(entry);
        QVERIFY(entry->text().contains(QStringLiteral("first.ms3d")));
        entry->trigger();
        QCOMPARE(window.document()->filePath(), QFileInfo(first).absoluteFilePath());

        // A recent file that went away: a message, and it leaves the list.
        QVERIFY(QFile::remove(first));
        for (QAction *action : recent->actions()) {
            if (action->data().toString() == QFileInfo(first).absoluteFilePath())
                action->trigger();
        }
        QCOMPARE(prompts.texts(UserPrompts::Severity::Error).size(), 1);
        QVERIFY(!window.recentFiles()->files().contains(QFileInfo(first).absoluteFilePath()));
    }

    void layoutIsKeptBetweenRuns()
    {
        {
            MainWindow window;
            PromptRecorder windowPrompts(window.prompts());
            window.show();
            QVERIFY(QTest::qWaitForWindowExposed(&window));
            window.findChild<QDockWidget *>(QStringLiteral("historyDock"))->hide();
            window.resize(1111, 777);
            QVERIFY(window.close());
        }
        MainWindow window;
        PromptRecorder windowPrompts(window.prompts());
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QVERIFY(!window.findChild<QDockWidget *>(QStringLiteral("historyDock"))->isVisible());
        QCOMPARE(window.size(), QSize(1111, 777));
        // Put it back for the other tests.
        window.findChild<QDockWidget *>(QStringLiteral("historyDock"))->show();
        window.resize(1400, 880);
        QVERIFY(window.close());
    }

    void statusBarShowsTheTool()
    {
        MainWindow window;
        PromptRecorder windowPrompts(window.prompts());
        QVERIFY(!window.toolText().isEmpty());
        const QString select = window.toolText();
        window.actions()->toolMove->trigger();
        QVERIFY(window.toolText() != select);
        window.actions()->toolSelect->trigger();
        QCOMPARE(window.toolText(), select);
    }

    void screenshotOfTheWindow()
    {
        MainWindow window;
        PromptRecorder windowPrompts(window.prompts());
        window.resize(1400, 880);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        window.editorState()->selectJoint(jointByHanim(*window.document(), "l_elbow"));
        keepScreenshot(window, QStringLiteral("mainwindow-en.png"));
    }
};

QTEST_MAIN(TestMainWindow)
#include "tst_mainwindow.moc"
