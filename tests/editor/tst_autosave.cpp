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

#include <QDateTime>
#include <QProcess>
#include <QSysInfo>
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
            return QDir(recoveryDir).entryList({QStringLiteral("*.glb")}, QDir::Files);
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

        // What the killed editor held, reproduced here: sample humanoid + the imported mesh.
        // The recovery format holds everything, so it comes back exactly.
        QByteArray expected;
        {
            MainWindow reference;
            PromptRecorder prompts(reference.prompts());
            QVERIFY(reference.importFile(mesh));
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

    void everyDocumentCanBeKept()
    {
        // A project MS3D cannot hold (a 40-character Cyrillic group name) autosaves all the same
        // and reads back exactly.
        QTemporaryDir dir;
        MainWindow window;
        PromptRecorder prompts(window.prompts());
        Document *document = window.document();
        DocumentContent content = document->content();
        MeshGroup group;
        group.name = QString::fromUtf8("очень_длинное_имя_группы_для_проверки_сохр");
        content.groups.push_back(group);
        document->resetContent(std::move(content));
        QVERIFY(renameFirstJoint(document, QStringLiteral("unsaved")));
        Autosave autosave(document);
        autosave.setDirectory(dir.path());
        QVERIFY(autosave.start());
        QString error;
        QVERIFY2(autosave.saveNow(&error), qPrintable(error));
        DocumentContent read;
        IoError ioError;
        QStringList warnings;
        QVERIFY2(FormatRegistry::readFile(autosave.recoveryFile(), &read, &ioError, &warnings),
                 qPrintable(ioError.message()));
        QCOMPARE(Document::fingerprint(read), document->fingerprint());
    }

    void everyOrphanIsOfferedAndDamagedOnesAreKept()
    {
        QTemporaryDir dir;
        // Three orphans made by hand (recovery files whose sessions have no living lock): two
        // good ones and a damaged one, plus a stale lock with nothing to recover.
        auto writeOrphan = [&](const char *name, const QString &jointName) {
            MainWindow source;
            PromptRecorder sourcePrompts(source.prompts());
            renameFirstJoint(source.document(), jointName);
            IoError error;
            QStringList warnings;
            return FormatRegistry::writeFile(dir.filePath(QLatin1String(name)),
                                             source.document()->content(), WriteOptions{}, &error,
                                             &warnings);
        };
        QVERIFY(writeOrphan("session-1-1.glb", QStringLiteral("first")));
        QVERIFY(writeOrphan("session-2-2.glb", QStringLiteral("second")));
        {
            QFile damaged(dir.filePath("session-3-3.glb"));
            QVERIFY(damaged.open(QIODevice::WriteOnly));
            damaged.write("glTF not really");
        }
        {
            // QLockFile's format: pid, application name, host. No process has this pid.
            QFile lock(dir.filePath("session-4-4.lock"));
            QVERIFY(lock.open(QIODevice::WriteOnly));
            lock.write(QByteArray("999999\nmarionette\n") + QSysInfo::machineHostName().toUtf8() +
                       "\n");
        }
        QCOMPARE(Autosave::findOrphans(dir.path()).size(), 3);
        QVERIFY(!QFile::exists(dir.filePath("session-4-4.lock"))); // the stale lock went

        // Newest first: the damaged one (3), then 2, then 1.
        const QDateTime now = QDateTime::currentDateTime();
        for (int i = 1; i <= 3; ++i) {
            QFile file(dir.filePath(QStringLiteral("session-%1-%1.glb").arg(i)));
            QVERIFY(file.open(QIODevice::ReadWrite));
            QVERIFY(
                file.setFileTime(now.addSecs(-100 + 10 * i), QFileDevice::FileModificationTime));
        }

        MainWindow window;
        window.autosave()->setDirectory(dir.path());
        PromptRecorder prompts(window.prompts());
        prompts.answers.enqueue(QStringLiteral("Recover")); // 3: damaged
        prompts.answers.enqueue(QStringLiteral("Recover")); // 2
        QVERIFY(window.offerRecovery());
        QVERIFY2(prompts.unexpected.isEmpty(), qPrintable(prompts.unexpected.join('\n')));
        QCOMPARE(prompts.questions.size(), 2); // 1 is kept for the next start, unasked
        QVERIFY(prompts.questions.at(0).contains(QStringLiteral("1 of 3")));
        QCOMPARE(window.document()->rig().joints().front().name, QStringLiteral("second"));
        QVERIFY(QFile::exists(dir.filePath("session-3-3.glb")));  // damaged: reported, kept
        QVERIFY(QFile::exists(dir.filePath("session-1-1.glb")));  // kept for later
        QVERIFY(!QFile::exists(dir.filePath("session-2-2.glb"))); // recovered: gone
        bool reported = false;
        for (const QString &text : prompts.texts(UserPrompts::Severity::Warning))
            reported = reported || text.contains(QStringLiteral("session-3-3.glb"));
        QVERIFY(reported);
    }

    void declinedRecoveryIsDiscarded()
    {
        QTemporaryDir dir;
        // Make an orphan by hand: a recovery file whose session has no living lock.
        const QString orphanFile = dir.filePath("session-1-1.glb");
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
