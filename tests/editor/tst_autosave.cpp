// Autosave and crash recovery: the recovery file follows unsaved changes, a clean exit leaves
// nothing behind, a live session is never offered, and after `kill -9` of the real editor the
// next start offers the autosaved work and recovers it exactly.
#include "guitesthelpers.h"

#include "editor/application/mainwindow.h"
#include "editor/files/autosave.h"
#include "editor/files/filecontroller.h"

#include "model/commands/renamejointcommand.h"
#include "model/document.h"
#include "model/io/formatregistry.h"

#include <QProcess>
#include <QUndoStack>

using namespace marionette;
using namespace marionette::testing;

class TestAutosave : public QObject
{
    Q_OBJECT

private:
    QString m_root;

    static bool renameFirstJoint(Document *document, const QString &name)
    {
        const JointId first = document->rig().joints().front().id;
        return pushCommand(std::make_unique<RenameJointCommand>(document, first, name));
    }

private Q_SLOTS:
    void initTestCase() { m_root = isolateUserFolders(); }

    void recoveryFileFollowsUnsavedChanges()
    {
        QTemporaryDir dir;
        MainWindow window;
        PromptRecorder windowPrompts(window.prompts());
        Document *document = window.document();
        Autosave autosave(document);
        autosave.setDirectory(dir.path());
        QVERIFY(autosave.start());

        // Nothing unsaved: no recovery file.
        QVERIFY(autosave.saveNow());
        QVERIFY(!QFile::exists(autosave.recoveryFile()));

        QVERIFY(renameFirstJoint(document, QStringLiteral("autosaved_root")));
        QString saveError;
        QVERIFY2(autosave.saveNow(&saveError), qPrintable(saveError));
        QVERIFY(QFile::exists(autosave.recoveryFile()));
        DocumentContent read;
        IoError error;
        QStringList warnings;
        QVERIFY2(FormatRegistry::readFile(autosave.recoveryFile(), &read, &error, &warnings),
                 qPrintable(error.message()));
        QCOMPARE(read.rig.joints().front().name, QStringLiteral("autosaved_root"));

        // Undo back to the saved state: nothing to recover any more.
        document->undoStack()->undo();
        QVERIFY(autosave.saveNow());
        QVERIFY(!QFile::exists(autosave.recoveryFile()));

        // A live session is not an orphan, even with a recovery file.
        QVERIFY(renameFirstJoint(document, QStringLiteral("again")));
        QVERIFY(autosave.saveNow());
        QVERIFY(Autosave::findOrphans(dir.path()).isEmpty());

        // A clean stop removes everything.
        autosave.stop();
        QVERIFY(QDir(dir.path()).entryList(QDir::Files).isEmpty());
        QVERIFY(Autosave::findOrphans(dir.path()).isEmpty());
    }

    void timerAutosaves()
    {
        QTemporaryDir dir;
        MainWindow window;
        PromptRecorder windowPrompts(window.prompts());
        Autosave autosave(window.document());
        autosave.setDirectory(dir.path());
        autosave.setInterval(50);
        QVERIFY(autosave.start());
        QVERIFY(renameFirstJoint(window.document(), QStringLiteral("timed")));
        QTRY_VERIFY_WITH_TIMEOUT(QFile::exists(autosave.recoveryFile()), 5000);
    }

    void killedEditorIsRecovered()
    {
        // A mesh to import in the child editor: its unsaved import is what must come back.
        QTemporaryDir dir;
        const QString mesh = dir.filePath("crate.obj");
        QVERIFY(writeBoxObj(mesh, QVector3D(0.2f, 0.0f, -0.1f), QVector3D(0.4f, 1.5f, 0.3f)));

        const QString recoveryDir = Autosave::defaultDirectory();
        QDir(recoveryDir).removeRecursively();

        QProcess editor;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert(QStringLiteral("MARIONETTE_AUTOSAVE_INTERVAL_MS"), QStringLiteral("200"));
        editor.setProcessEnvironment(env);
        editor.setProcessChannelMode(QProcess::ForwardedErrorChannel);
        editor.start(QStringLiteral(MARIONETTE_BINARY_DIR "/editor/marionette"),
                     {QStringLiteral("--import"), mesh});
        QVERIFY2(editor.waitForStarted(10000), qPrintable(editor.errorString()));

        auto recoveryFiles = [&recoveryDir] {
            return QDir(recoveryDir).entryList({QStringLiteral("*.ms3d")}, QDir::Files);
        };
        auto infoFiles = [&recoveryDir] {
            return QDir(recoveryDir).entryList({QStringLiteral("*.json")}, QDir::Files);
        };
        QTRY_VERIFY_WITH_TIMEOUT(recoveryFiles().size() == 1 && infoFiles().size() == 1, 60000);
        // While it runs, its session is alive: nothing to offer.
        QVERIFY(Autosave::findOrphans(recoveryDir).isEmpty());

        editor.kill(); // SIGKILL: no clean exit
        QVERIFY(editor.waitForFinished(10000));
        QCOMPARE(editor.exitStatus(), QProcess::CrashExit);
        QCOMPARE(Autosave::findOrphans(recoveryDir).size(), 1);

        // What the killed editor held, reproduced here: sample humanoid + the imported mesh,
        // through the same project format the recovery file uses.
        QByteArray expected;
        {
            MainWindow reference;
            PromptRecorder prompts(reference.prompts());
            QVERIFY(reference.importFile(mesh));
            const QString saved = dir.filePath("expected.ms3d");
            QVERIFY(reference.saveAs(saved));
            QVERIFY(reference.openFile(saved));
            expected = reference.document()->fingerprint();
            QVERIFY(prompts.unexpected.isEmpty());
        }

        MainWindow window;
        PromptRecorder prompts(window.prompts());
        const QByteArray sample = window.document()->fingerprint();
        prompts.answers.enqueue(QStringLiteral("Recover"));
        window.offerRecovery();
        QVERIFY2(prompts.unexpected.isEmpty(), qPrintable(prompts.unexpected.join('\n')));
        QCOMPARE(prompts.questions.size(), 1);
        QVERIFY(prompts.questions.first().contains(QStringLiteral("did not close properly")));
        QVERIFY(!prompts.hasErrors());
        QVERIFY(window.document()->fingerprint() != sample);
        QCOMPARE(window.document()->fingerprint(), expected);
        QCOMPARE(int(window.document()->mesh().n_faces()), 12);
        // Recovered work is unsaved work.
        QVERIFY(window.document()->isModified());
        QVERIFY(window.isWindowModified());
        // Offered once: the orphan is gone.
        QVERIFY(Autosave::findOrphans(recoveryDir).isEmpty());
    }

    void declinedRecoveryIsDiscarded()
    {
        QTemporaryDir dir;
        // Make an orphan by hand: a recovery file whose session has no living lock.
        const QString orphanFile = dir.filePath("session-1-1.ms3d");
        {
            MainWindow source;
            PromptRecorder sourcePrompts(source.prompts());
            QVERIFY(source.saveAs(orphanFile));
        }
        QCOMPARE(Autosave::findOrphans(dir.path()).size(), 1);

        MainWindow window;
        PromptRecorder windowPrompts(window.prompts());
        window.autosave()->setDirectory(dir.path());
        PromptRecorder prompts(window.prompts());
        const QByteArray before = window.document()->fingerprint();
        prompts.answers.enqueue(QStringLiteral("Discard"));
        window.offerRecovery();
        QCOMPARE(prompts.questions.size(), 1);
        QCOMPARE(window.document()->fingerprint(), before);
        QVERIFY(Autosave::findOrphans(dir.path()).isEmpty());
        QVERIFY(!QFile::exists(orphanFile));
    }
};

QTEST_MAIN(TestAutosave)
#include "tst_autosave.moc"
