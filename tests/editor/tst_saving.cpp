// Saving a project MS3D cannot hold, as a user meets it: Save says what does not fit and offers
// the ways out (make it fit as one undo step, or save as glTF, which holds everything), a
// project beyond MS3D's counts can only go to glTF, Cancel writes nothing; and the File menu
// exports glTF, X3D and BVH.

#include "guitesthelpers.h"

#include "editor/application/mainactions.h"
#include "editor/application/mainwindow.h"
#include "model/io/formatregistry.h"
#include "model/meshbuilder.h"

#include <QAction>
#include <QUndoStack>

using namespace marionette;
using namespace marionette::testing;

namespace {

/// The sample humanoid with a group and a joint whose names MS3D cannot store.
DocumentContent withLongNames(DocumentContent content)
{
    if (!content.groups.empty())
        content.groups.front().name =
            QString::fromUtf8("группа_с_очень_длинным_именем_для_сохранения");
    RigJoint joint = content.rig.joints().front();
    joint.name = QStringLiteral("a_joint_name_that_is_far_too_long_for_ms3d");
    content.rig.setJoint(joint);
    return content;
}

bool fitsMs3d(const QString &name)
{
    if (name.size() > 31)
        return false;
    for (QChar c : name) {
        if (c.unicode() > 0xff)
            return false;
    }
    return true;
}

} // namespace

class TestSaving : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void initTestCase() { isolateUserFolders(); }

    void makeItFitIsOneUndoStep()
    {
        QTemporaryDir dir;
        MainWindow window;
        PromptRecorder prompts(window.prompts());
        Document *doc = window.document();
        doc->resetContent(withLongNames(doc->content()));
        const QByteArray before = doc->fingerprint();
        const QString path = dir.filePath("rig.ms3d");
        prompts.answers.enqueue(QStringLiteral("Make It Fit and Save"));
        QVERIFY(window.saveAs(path));
        QVERIFY2(prompts.unexpected.isEmpty(), qPrintable(prompts.unexpected.join('\n')));
        // The question said what does not fit.
        QCOMPARE(prompts.questions.size(), 1);
        QVERIFY(prompts.questions.front().contains(QStringLiteral("31")));
        QVERIFY(QFile::exists(path));
        QCOMPARE(doc->filePath(), QFileInfo(path).absoluteFilePath());
        for (const MeshGroup &g : doc->content().groups)
            QVERIFY2(fitsMs3d(g.name), qPrintable(g.name));
        for (const RigJoint &j : doc->rig().joints())
            QVERIFY2(fitsMs3d(j.name), qPrintable(j.name));
        // The report of what changed was shown; the change is one step that Undo takes back.
        QVERIFY(!prompts.texts(UserPrompts::Severity::Information).isEmpty());
        QCOMPARE(doc->undoStack()->count(), 1);
        doc->undoStack()->undo();
        QVERIFY(doc->fingerprint() == before);
        // What was saved reads back with the fitted names.
        DocumentContent read;
        IoError error;
        QStringList warnings;
        QVERIFY2(FormatRegistry::readFile(path, &read, &error, &warnings),
                 qPrintable(error.message()));
        QCOMPARE(read.rig.jointCount(), doc->rig().jointCount());
    }

    void saveAsGltfKeepsEverything()
    {
        QTemporaryDir dir;
        MainWindow window;
        PromptRecorder prompts(window.prompts());
        Document *doc = window.document();
        doc->resetContent(withLongNames(doc->content()));
        const QByteArray before = doc->fingerprint();
        prompts.answers.enqueue(QStringLiteral("Save as glTF"));
        QVERIFY(window.saveAs(dir.filePath("rig.ms3d")));
        const QString glb = dir.filePath("rig.glb");
        QVERIFY(QFile::exists(glb));
        QVERIFY(!QFile::exists(dir.filePath("rig.ms3d")));
        QCOMPARE(doc->filePath(), QFileInfo(glb).absoluteFilePath());
        QVERIFY(!doc->isModified());
        QCOMPARE(doc->undoStack()->count(), 0); // nothing was changed to save it
        QVERIFY(window.openFile(glb));
        QVERIFY(doc->fingerprint() == before);
        QVERIFY2(prompts.unexpected.isEmpty(), qPrintable(prompts.unexpected.join('\n')));
    }

    void beyondMs3dCountsOnlyGltfIsOffered()
    {
        QTemporaryDir dir;
        MainWindow window;
        PromptRecorder prompts(window.prompts());
        Document *doc = window.document();
        // 70,000 vertices: more than MS3D's 65,534.
        MeshBuilder builder;
        for (int i = 0; i < 70000; ++i)
            builder.addVertex({float(i % 300) * 0.01f, float(i / 300) * 0.01f, 0.0f});
        for (int i = 0; i + 301 < 70000; i += 2)
            builder.addTriangle(i, i + 1, i + 300);
        DocumentContent content;
        content.mesh = builder.finish();
        doc->resetContent(std::move(content));
        // Cancel first: nothing is written.
        prompts.answers.enqueue(PromptRecorder::kCancel);
        QVERIFY(!window.saveAs(dir.filePath("big.ms3d")));
        QVERIFY(QDir(dir.path()).entryList(QDir::Files).isEmpty());
        // "Make It Fit" is not a choice (a fit is impossible), glTF is.
        prompts.answers.enqueue(QStringLiteral("Make It Fit and Save"));
        QVERIFY(!window.saveAs(dir.filePath("big.ms3d")));
        QVERIFY(!prompts.unexpected.isEmpty()); // that choice did not exist
        prompts.unexpected.clear();
        prompts.answers.enqueue(QStringLiteral("Save as glTF"));
        QVERIFY(window.saveAs(dir.filePath("big.ms3d")));
        QVERIFY(QFile::exists(dir.filePath("big.glb")));
        QVERIFY2(prompts.unexpected.isEmpty(), qPrintable(prompts.unexpected.join('\n')));
    }

    void exportMenuWritesGltfX3dAndBvh()
    {
        QTemporaryDir dir;
        MainWindow window;
        PromptRecorder prompts(window.prompts());
        struct Case
        {
            const char *action;
            const char *file;
        };
        for (const Case &c :
             {Case{"actionExportGlb", "out.glb"}, Case{"actionExportGltf", "out.gltf"},
              Case{"actionExportX3d", "out.x3d"}, Case{"actionExportBvh", "out.bvh"}}) {
            prompts.files.enqueue(dir.filePath(QLatin1String(c.file)));
            window.findChild<QAction *>(QLatin1String(c.action))->trigger();
            QVERIFY2(QFileInfo(dir.filePath(QLatin1String(c.file))).size() > 100, c.file);
        }
        QVERIFY(QFile::exists(dir.filePath("out.bin"))); // .gltf writes its buffer beside it
        QVERIFY2(prompts.unexpected.isEmpty(), qPrintable(prompts.unexpected.join('\n')));
        QVERIFY(!prompts.hasErrors());
        // The export leaves the project as it was: still unsaved, same file.
        QVERIFY(window.document()->filePath().isEmpty());
    }
};

QTEST_MAIN(TestSaving)
#include "tst_saving.moc"
