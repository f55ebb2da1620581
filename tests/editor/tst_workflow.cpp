// The paper's workflow, done on the real main window as a person does it: import a mesh, load a
// front and a side sketch, insert H-Anim LOA 1, place at origin, drag a joint in the front view,
// undo the drag, save the project, reopen it and find everything as it was. Broken files leave
// the document untouched.
#include "guitesthelpers.h"

#include "editor/application/editorstate.h"
#include "editor/application/mainactions.h"
#include "editor/application/mainwindow.h"
#include "editor/files/fileloader.h"
#include "editor/files/recentfiles.h"
#include "editor/panels/referenceimagespanel.h"
#include "editor/tools/abstracttool.h"
#include "editor/viewport/viewportwidget.h"

#include "model/document.h"
#include "model/hanim/hanimtemplate.h"
#include "model/io/formatregistry.h"

#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QListWidget>
#include <QProgressDialog>
#include <QPushButton>
#include <QSlider>
#include <QThread>
#include <QTimer>
#include <QUndoStack>
#include <QWindow>

#include <atomic>

using namespace marionette;
using namespace marionette::testing;

namespace {

/// Field-by-field equality of what a user made, with `tol` for numbers a file stores in
/// single precision. Returns the first difference, empty when equal.
QString differences(const Document &a, const Document &b, double tol)
{
    const auto &ja = a.rig().joints();
    const auto &jb = b.rig().joints();
    if (ja.size() != jb.size())
        return QStringLiteral("joint count %1 vs %2").arg(ja.size()).arg(jb.size());
    for (size_t i = 0; i < ja.size(); ++i) {
        const RigJoint &x = ja[i];
        const RigJoint &y = jb[i];
        const RigJoint *px = a.rig().joint(x.parent);
        const RigJoint *py = b.rig().joint(y.parent);
        if (x.name != y.name || x.hanimName != y.hanimName || x.type != y.type ||
            (px ? px->name : QString()) != (py ? py->name : QString()))
            return QStringLiteral("joint %1 differs in name, H-Anim name, type or parent")
                .arg(x.name);
        if ((x.offset - y.offset).norm() > tol)
            return QStringLiteral("offset of %1").arg(x.name);
        if ((x.restRotation - y.restRotation).norm() > tol)
            return QStringLiteral("rest rotation of %1").arg(x.name);
        for (int k = 0; k < 3; ++k) {
            if (std::abs(x.limits.axis[k].min - y.limits.axis[k].min) > tol ||
                std::abs(x.limits.axis[k].max - y.limits.axis[k].max) > tol)
                return QStringLiteral("limits of %1").arg(x.name);
        }
    }
    if (a.mesh().n_vertices() != b.mesh().n_vertices() || a.mesh().n_faces() != b.mesh().n_faces())
        return QStringLiteral("mesh size");
    for (const auto vh : a.mesh().vertices()) {
        if ((a.mesh().point(vh) - b.mesh().point(vh)).norm() > tol)
            return QStringLiteral("vertex %1").arg(vh.idx());
    }
    const auto &ra = a.referenceImages();
    const auto &rb = b.referenceImages();
    if (ra.size() != rb.size())
        return QStringLiteral("sketch count");
    for (size_t i = 0; i < ra.size(); ++i) {
        if (ra[i].view != rb[i].view || ra[i].bytes != rb[i].bytes || ra[i].name != rb[i].name ||
            ra[i].visible != rb[i].visible || ra[i].locked != rb[i].locked ||
            std::abs(ra[i].width - rb[i].width) > tol ||
            std::abs(ra[i].opacity - rb[i].opacity) > tol ||
            std::abs(ra[i].centre.x() - rb[i].centre.x()) > tol ||
            std::abs(ra[i].centre.y() - rb[i].centre.y()) > tol)
            return QStringLiteral("sketch %1").arg(ra[i].name);
    }
    if (a.content().hanimTemplate != b.content().hanimTemplate ||
        a.content().inHanimFrame != b.content().inHanimFrame)
        return QStringLiteral("H-Anim information");
    return {};
}

Eigen::Vector3d restPosition(const Document &document, JointId id)
{
    const int index = document.rig().indexOf(id);
    return document.rig().restWorldPositions().at(index);
}

} // namespace

class TestWorkflow : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;

private Q_SLOTS:
    void initTestCase() { isolateUserFolders(); }

    void paperWorkflow()
    {
        const QString mesh = m_dir.filePath("actor.obj");
        const QString front = m_dir.filePath("front.png");
        const QString side = m_dir.filePath("side.jpg");
        const QString project = m_dir.filePath("actor.ms3d");
        // A figure 1.7 units tall standing away from the origin.
        QVERIFY(writeFigureObj(mesh, QVector3D(0.8f, 0.25f, -0.4f), 1.7f));
        QVERIFY(writeSketchPng(front, 300, 600));
        QVERIFY(writeSketchPng(side, 240, 600, "JPEG"));

        MainWindow window;
        PromptRecorder prompts(window.prompts());
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        Document *document = window.document();
        QUndoStack *undo = document->undoStack();
        MainActions *actions = window.actions();

        // File ▸ Import Mesh…
        prompts.files.enqueue(mesh);
        actions->importMesh->trigger();
        QVERIFY2(prompts.unexpected.isEmpty(), qPrintable(prompts.unexpected.join('\n')));
        QVERIFY2(!prompts.hasErrors(), qPrintable(prompts.texts().join('\n')));
        QCOMPARE(int(document->mesh().n_faces()), 8 * 12);
        QCOMPARE(undo->count(), 1);

        // File ▸ Import Reference Image… twice: front and side.
        prompts.files.enqueue(front);
        prompts.answers.enqueue(QStringLiteral("Front"));
        actions->importReference->trigger();
        prompts.files.enqueue(side);
        prompts.answers.enqueue(QStringLiteral("Side"));
        actions->importReference->trigger();
        QVERIFY2(prompts.unexpected.isEmpty(), qPrintable(prompts.unexpected.join('\n')));
        QCOMPARE(int(document->referenceImages().size()), 2);
        QCOMPARE(document->referenceImages()[0].view, ReferenceView::Front);
        QCOMPARE(document->referenceImages()[1].view, ReferenceView::Side);
        QCOMPARE(window.referenceImagesPanel()->list()->count(), 2);
        // Placed on the model: as tall as the figure, centred on it.
        const ReferenceImage &frontSketch = document->referenceImages()[0];
        QVERIFY(std::abs(frontSketch.width - 1.7 * 300.0 / 600.0) < 1e-3);
        QVERIFY(std::abs(frontSketch.centre.y() - (0.25 + 0.85)) < 1e-3);
        QCOMPARE(undo->count(), 3);

        // Skeleton ▸ Insert H-Anim Template ▸ LOA 1 (replacing the sample's skeleton).
        QAction *loa1 = window.findChild<QAction *>(QStringLiteral("actionInsertTemplate_loa1"));
        QVERIFY(loa1);
        prompts.answers.enqueue(QStringLiteral("Replace"));
        loa1->trigger();
        QVERIFY2(prompts.unexpected.isEmpty(), qPrintable(prompts.unexpected.join('\n')));
        QVERIFY2(!prompts.hasErrors(), qPrintable(prompts.texts().join('\n')));
        HanimTemplate loa1Template;
        QVERIFY(HanimTemplate::load(QStringLiteral("loa1"), &loa1Template, nullptr));
        QCOMPARE(document->rig().jointCount(), int(loa1Template.joints.size()));
        QCOMPARE(document->content().hanimTemplate, QStringLiteral("loa1"));
        QCOMPARE(undo->count(), 4);

        // Skeleton ▸ Place at Origin (H-Anim): feet on the ground, between them the origin.
        actions->placeAtOrigin->trigger();
        QVERIFY2(!prompts.hasErrors() && prompts.texts(UserPrompts::Severity::Warning).isEmpty(),
                 qPrintable(prompts.texts().join('\n')));
        QCOMPARE(undo->count(), 5);
        float minY = 1e9f, minX = 1e9f, maxX = -1e9f;
        for (const auto vh : document->mesh().vertices()) {
            const auto &p = document->mesh().point(vh);
            minY = std::min(minY, p[1]);
            minX = std::min(minX, p[0]);
            maxX = std::max(maxX, p[0]);
        }
        QVERIFY2(std::abs(minY) < 1e-3, qPrintable(QString::number(minY)));
        QVERIFY2(std::abs((minX + maxX) / 2) < 1e-2, qPrintable(QString::number(minX + maxX)));
        QVERIFY(document->content().inHanimFrame);
        window.resize(1400, 880);
        window.findChild<QDockWidget *>(QStringLiteral("referenceDock"))->raise();
        keepScreenshot(window, QStringLiteral("workflow-placed.png"));

        // Tools ▸ Move Joint, then drag l_elbow (or the first left joint) in the front view.
        actions->toolMove->trigger();
        QVERIFY(window.editorState()->activeTool() != nullptr);
        QCOMPARE(window.toolText(), window.editorState()->activeTool()->statusText());
        ViewportWidget *viewport = window.viewport();
        actions->viewFront->trigger();
        actions->frameAll->trigger();
        QWindow *render = viewport->renderWindow();
        QVERIFY(render);
        QVERIFY(!viewport->captureFrame().isNull()); // the view is up and drawn
        JointId elbow = document->rig().findByHanimName(QStringLiteral("l_elbow"));
        if (!elbow.isValid())
            elbow = document->rig().findByName(QStringLiteral("l_elbow"));
        QVERIFY(elbow.isValid());
        const Eigen::Vector3d before = restPosition(*document, elbow);
        const QByteArray beforeDrag = document->fingerprint();
        const QPoint start = viewport->projectToWindow(ViewKind::Front, before).toPoint();
        QVERIFY2(viewport->viewRect(ViewKind::Front).contains(start),
                 qPrintable(QStringLiteral("%1,%2").arg(start.x()).arg(start.y())));
        const QPoint end = start + QPoint(25, -30);
        QTest::mouseMove(render, start);
        QTest::mousePress(render, Qt::LeftButton, Qt::NoModifier, start);
        for (int i = 1; i <= 5; ++i)
            QTest::mouseMove(render, start + (end - start) * i / 5);
        QTest::mouseRelease(render, Qt::LeftButton, Qt::NoModifier, end);
        QTRY_COMPARE(undo->count(), 6);
        const Eigen::Vector3d after = restPosition(*document, elbow);
        QVERIFY((after - before).norm() > 1e-3);
        // The joint is where it was dropped, in the view plane (depth unchanged).
        const QPointF dropped = viewport->projectToWindow(ViewKind::Front, after);
        QVERIFY2((dropped - QPointF(end)).manhattanLength() < 4.0,
                 qPrintable(QStringLiteral("%1,%2").arg(dropped.x()).arg(dropped.y())));
        QVERIFY(std::abs(after.z() - before.z()) < 1e-9);
        QVERIFY(window.editorState()->isSelected(elbow));

        // Edit ▸ Undo puts it back exactly.
        QVERIFY(actions->undo->isEnabled());
        actions->undo->trigger();
        QCOMPARE(document->fingerprint(), beforeDrag);
        QCOMPARE(undo->index(), 5);

        // File ▸ Save As…
        QVERIFY(window.isWindowModified());
        prompts.files.enqueue(project);
        actions->saveAs->trigger();
        QVERIFY2(!prompts.hasErrors(), qPrintable(prompts.texts().join('\n')));
        QVERIFY(QFile::exists(project));
        QVERIFY(!window.isWindowModified());
        QCOMPARE(QFileInfo(window.windowFilePath()).fileName(), QStringLiteral("actor.ms3d"));
        QVERIFY(window.recentFiles()->files().contains(QFileInfo(project).absoluteFilePath()));

        // Tomorrow: a new window, File ▸ Open…, and the work is all there.
        MainWindow tomorrow;
        PromptRecorder prompts2(tomorrow.prompts());
        prompts2.files.enqueue(project);
        tomorrow.actions()->open->trigger();
        QVERIFY2(prompts2.unexpected.isEmpty(), qPrintable(prompts2.unexpected.join('\n')));
        QVERIFY2(!prompts2.hasErrors(), qPrintable(prompts2.texts().join('\n')));
        const QString diff = differences(*document, *tomorrow.document(), 1e-5);
        QVERIFY2(diff.isEmpty(), qPrintable(diff));
        QCOMPARE(tomorrow.referenceImagesPanel()->list()->count(), 2);
        QVERIFY(!tomorrow.isWindowModified());
        // Saving what was read and reading it again changes nothing at all.
        const QString again = m_dir.filePath("again.ms3d");
        QVERIFY(tomorrow.saveAs(again));
        const QByteArray once = tomorrow.document()->fingerprint();
        QVERIFY(tomorrow.openFile(again));
        QCOMPARE(tomorrow.document()->fingerprint(), once);

        // Any step done tomorrow can be undone: delete the elbow (its children go to its
        // parent), then Edit ▸ Undo.
        const JointId elbow2 =
            tomorrow.document()->rig().findByName(document->rig().joint(elbow)->name);
        QVERIFY(elbow2.isValid());
        const int joints = tomorrow.document()->rig().jointCount();
        tomorrow.editorState()->selectJoint(elbow2);
        QVERIFY(tomorrow.actions()->deleteJoint->isEnabled());
        tomorrow.actions()->deleteJoint->trigger();
        QCOMPARE(tomorrow.document()->rig().jointCount(), joints - 1);
        QVERIFY(tomorrow.isWindowModified());
        tomorrow.actions()->undo->trigger();
        QCOMPARE(tomorrow.document()->fingerprint(), once);
        QVERIFY(!tomorrow.isWindowModified());
    }

    void brokenFilesLeaveTheDocumentAlone()
    {
        MainWindow window;
        PromptRecorder prompts(window.prompts());
        const QString good = m_dir.filePath("good.ms3d");
        QVERIFY(window.saveAs(good));
        const QByteArray before = window.document()->fingerprint();

        // A file that claims to be MS3D and is not.
        const QString broken = m_dir.filePath("broken.ms3d");
        {
            QFile f(broken);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write("MS3D000000\x04\x00\x00\x00garbage that ends too soon", 40);
        }
        QVERIFY(!window.openFile(broken));
        QCOMPARE(prompts.texts(UserPrompts::Severity::Error).size(), 1);
        QVERIFY(prompts.texts().last().contains(QStringLiteral("broken.ms3d")));
        QCOMPARE(window.document()->fingerprint(), before);
        QCOMPARE(window.document()->filePath(), QFileInfo(good).absoluteFilePath());
        QVERIFY(!window.recentFiles()->files().contains(QFileInfo(broken).absoluteFilePath()));

        // A mesh with an index past the vertices.
        const QString badObj = m_dir.filePath("bad.obj");
        {
            QFile f(badObj);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write("v 0 0 0\nv 1 0 0\nf 1 2 7\n");
        }
        const int undoCount = window.document()->undoStack()->count();
        QVERIFY(!window.importFile(badObj));
        QCOMPARE(prompts.texts(UserPrompts::Severity::Error).size(), 2);
        QVERIFY(prompts.texts().last().contains(QStringLiteral("bad.obj")));
        QCOMPARE(window.document()->fingerprint(), before);
        QCOMPARE(window.document()->undoStack()->count(), undoCount);

        // Not an image at all, as a sketch.
        QVERIFY(!window.importReferenceImage(badObj, ReferenceView::Front));
        QVERIFY(prompts.texts().last().contains(QStringLiteral("bad.obj")));
        QCOMPARE(window.document()->fingerprint(), before);

        // A missing file.
        QVERIFY(!window.openFile(m_dir.filePath("nowhere.ms3d")));
        QVERIFY(prompts.texts().last().contains(QStringLiteral("nowhere.ms3d")));
        QCOMPARE(window.document()->fingerprint(), before);
    }

    void brokenSketchInAProjectStillOpens()
    {
        // A project whose sketch data was damaged: it opens, the sketch is listed as broken.
        MainWindow window;
        PromptRecorder prompts(window.prompts());
        const QString png = m_dir.filePath("sketch.png");
        QVERIFY(writeSketchPng(png, 64, 128));
        QVERIFY(window.importReferenceImage(png, ReferenceView::Front));
        DocumentContent content = window.document()->content();
        QCOMPARE(int(content.referenceImages.size()), 1);
        content.referenceImages[0].bytes = QByteArray("\x89PNG\r\n\x1a\n then nothing useful", 30);
        const QString project = m_dir.filePath("damaged.ms3d");
        IoError error;
        QStringList warnings;
        QVERIFY2(FormatRegistry::writeFile(project, content, WriteOptions{}, &error, &warnings),
                 qPrintable(error.message()));

        MainWindow reopened;
        PromptRecorder prompts2(reopened.prompts());
        QVERIFY(reopened.openFile(project));
        QVERIFY(!prompts2.hasErrors());
        QCOMPARE(reopened.document()->rig().jointCount(), window.document()->rig().jointCount());
        QCOMPARE(int(reopened.document()->referenceImages().size()), 1);
        QListWidget *list = reopened.referenceImagesPanel()->list();
        QCOMPARE(list->count(), 1);
        QVERIFY2(list->item(0)->text().contains(QStringLiteral("cannot be shown")),
                 qPrintable(list->item(0)->text()));
    }

    void referencePanelEditsSketches()
    {
        MainWindow window;
        PromptRecorder prompts(window.prompts());
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        const QString a = m_dir.filePath("a.png");
        const QString b = m_dir.filePath("b.png");
        QVERIFY(writeSketchPng(a, 100, 200));
        QVERIFY(writeSketchPng(b, 200, 100));
        QVERIFY(window.importReferenceImage(a, ReferenceView::Front));
        QVERIFY(window.importReferenceImage(b, ReferenceView::Front)); // two in one view
        ReferenceImagesPanel *panel = window.referenceImagesPanel();
        Document *document = window.document();
        QUndoStack *undo = document->undoStack();
        QCOMPARE(panel->list()->count(), 2);
        QCOMPARE(panel->currentImageId(), document->referenceImages()[1].id); // the new one
        const std::uint32_t id = panel->currentImageId();
        auto image = [&] { return *document->referenceImage(id); };
        const ReferenceImage original = image();
        int steps = undo->count();

        // Width and centre typed in; each is one step.
        panel->widthBox()->setFocus();
        QTest::keyClick(panel->widthBox(), Qt::Key_A, Qt::ControlModifier);
        QTest::keyClicks(panel->widthBox(), QStringLiteral("1.25"));
        QTest::keyClick(panel->widthBox(), Qt::Key_Return);
        QCOMPARE(image().width, 1.25);
        panel->centreXBox()->setFocus();
        QTest::keyClick(panel->centreXBox(), Qt::Key_A, Qt::ControlModifier);
        QTest::keyClicks(panel->centreXBox(), QStringLiteral("-0.5"));
        QTest::keyClick(panel->centreXBox(), Qt::Key_Return);
        QCOMPARE(image().centre.x(), -0.5);
        QCOMPARE(undo->count(), steps += 2);

        // Move the sketch to the side view.
        panel->viewBox()->setCurrentIndex(1);
        Q_EMIT panel->viewBox()->activated(1);
        QCOMPARE(image().view, ReferenceView::Side);
        QCOMPARE(undo->count(), ++steps);

        // A slider drag is one undo step however many values it passes.
        QSlider *opacity = panel->opacitySlider();
        opacity->setSliderDown(true);
        Q_EMIT opacity->sliderPressed();
        for (int v : {40, 30, 20})
            opacity->setValue(v);
        opacity->setSliderDown(false);
        Q_EMIT opacity->sliderReleased();
        QCOMPARE(image().opacity, 0.2);
        QCOMPARE(undo->count(), ++steps);

        // Hide, then lock: a locked sketch's placement fields are disabled.
        QTest::mouseClick(panel->visibleBox(), Qt::LeftButton);
        QVERIFY(!image().visible);
        QTest::mouseClick(panel->lockedBox(), Qt::LeftButton);
        QVERIFY(image().locked);
        QCOMPARE(undo->count(), steps += 2);
        QVERIFY(!panel->widthBox()->isEnabled());
        QVERIFY(!panel->centreXBox()->isEnabled());
        QVERIFY(panel->opacitySlider()->isEnabled());

        // Remove it, then undo everything back to the two fresh sketches.
        QTest::mouseClick(panel->removeButton(), Qt::LeftButton);
        QCOMPARE(int(document->referenceImages().size()), 1);
        QCOMPARE(panel->list()->count(), 1);
        undo->setIndex(2);
        QCOMPARE(int(document->referenceImages().size()), 2);
        QVERIFY(image() == original);
        QVERIFY(std::abs(panel->widthBox()->value() - original.width) < 1e-3);
        // Entering and leaving a field without typing changes nothing.
        panel->widthBox()->setFocus();
        QTest::keyClick(panel->widthBox(), Qt::Key_Return);
        QVERIFY(image() == original);
        QCOMPARE(undo->index(), 2);
        QVERIFY(prompts.unexpected.isEmpty());
    }

    void exportWritesCopiesAndKeepsTheProject()
    {
        MainWindow window;
        PromptRecorder prompts(window.prompts());
        const QString project = m_dir.filePath("exported-from.ms3d");
        QVERIFY(window.saveAs(project));
        const QByteArray before = window.document()->fingerprint();
        const struct
        {
            QAction *action;
            const char *file;
        } exports[] = {{window.actions()->exportMs3d, "compatible.ms3d"},
                       {window.actions()->exportObj, "mesh.obj"},
                       {window.actions()->exportPly, "mesh.ply"},
                       {window.actions()->exportObjPosed, "posed.obj"},
                       {window.actions()->exportPlyPosed, "posed.ply"}};
        for (const auto &e : exports) {
            const QString path = m_dir.filePath(QLatin1String(e.file));
            prompts.files.enqueue(path);
            e.action->trigger();
            QVERIFY2(!prompts.hasErrors(), qPrintable(prompts.texts().join('\n')));
            DocumentContent read;
            IoError error;
            QStringList warnings;
            QVERIFY2(FormatRegistry::readFile(path, &read, &error, &warnings),
                     qPrintable(error.message()));
            QCOMPARE(read.mesh.n_faces(), window.document()->mesh().n_faces());
        }
        QVERIFY2(prompts.unexpected.isEmpty(), qPrintable(prompts.unexpected.join('\n')));
        // The project is still the project: same file, nothing unsaved, unchanged.
        QCOMPARE(window.document()->filePath(), QFileInfo(project).absoluteFilePath());
        QVERIFY(!window.document()->isModified());
        QCOMPARE(window.document()->fingerprint(), before);
        // Save As is for projects only; other formats go through Export.
        QVERIFY(!window.saveAs(m_dir.filePath("not-a-project.obj")));
        QVERIFY(prompts.texts().last().contains(QStringLiteral("Export")));
        QVERIFY(!QFile::exists(m_dir.filePath("not-a-project.obj")));
    }

    void projectBeyondMs3dLimitsIsNotSavedAndKept()
    {
        // MS3D counts vertices in 16 bits: 70,000 separate triangles' corners cannot be saved.
        const QString soup = m_dir.filePath("soup.obj");
        {
            QFile f(soup);
            QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Text));
            QTextStream out(&f);
            const int triangles = 23400;
            for (int t = 0; t < triangles; ++t) {
                const double x = t % 200, y = t / 200;
                out << "v " << x << ' ' << y << " 0\nv " << x + 0.5 << ' ' << y << " 0\nv " << x
                    << ' ' << y + 0.5 << " 0\n";
            }
            for (int t = 0; t < triangles; ++t)
                out << "f " << 3 * t + 1 << ' ' << 3 * t + 2 << ' ' << 3 * t + 3 << '\n';
        }
        MainWindow window;
        PromptRecorder prompts(window.prompts());
        QVERIFY(window.importFile(soup));
        QVERIFY(window.document()->mesh().n_vertices() > 65535);
        const QByteArray before = window.document()->fingerprint();
        const QString target = m_dir.filePath("too-big.ms3d");
        // Save says what does not fit and offers the way out; the user cancels.
        prompts.answers.enqueue(PromptRecorder::kCancel);
        QVERIFY(!window.saveAs(target));
        QVERIFY2(prompts.unexpected.isEmpty(), qPrintable(prompts.unexpected.join('\n')));
        QCOMPARE(prompts.questions.size(), 1);
        const QString message = prompts.questions.last();
        QVERIFY2(message.contains(QStringLiteral("too-big.ms3d")) &&
                     message.contains(QStringLiteral("MS3D")) &&
                     message.contains(QStringLiteral("65534")),
                 qPrintable(message));
        QVERIFY(!QFile::exists(target));
        QCOMPARE(window.document()->fingerprint(), before);
        QVERIFY(window.document()->isModified());
        QVERIFY(window.document()->filePath().isEmpty());
    }

    void longReadShowsProgressAndCanBeCancelled()
    {
        // The read is made to last until it is cancelled (FileLoader's test seam), so the
        // progress dialog must appear whatever the machine's speed, and its Cancel must stop
        // the read and leave the document as it was.
        const QString file = m_dir.filePath("slow.obj");
        QVERIFY(writeBoxObj(file, QVector3D(0, 0, 0), QVector3D(1, 1, 1)));
        std::atomic<bool> sawCancel{false};
        FileLoader::setReadFunctionForTests([&sawCancel](const QString &, DocumentContent *,
                                                         IoError *error, QStringList *,
                                                         const ReadOptions &options) {
            QElapsedTimer waited;
            waited.start();
            for (int percent = 0; waited.elapsed() < 60000; percent = (percent + 1) % 100) {
                if (options.cancel && options.cancel->load()) {
                    sawCancel = true;
                    error->reason = QStringLiteral("cancelled");
                    return false;
                }
                options.progress(percent);
                QThread::msleep(5);
            }
            error->reason = QStringLiteral("never cancelled");
            return false;
        });
        struct Restore
        {
            ~Restore() { FileLoader::setReadFunctionForTests({}); }
        } restore;

        MainWindow window;
        PromptRecorder prompts(window.prompts());
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        const QByteArray before = window.document()->fingerprint();
        // While the file is read the event loop runs (the window stays responsive); once the
        // progress dialog shows, press its Cancel button.
        int ticks = 0;
        bool cancelled = false;
        QTimer poll;
        connect(&poll, &QTimer::timeout, &window, [&] {
            ++ticks;
            for (QProgressDialog *dialog : window.findChildren<QProgressDialog *>()) {
                if (dialog->isVisible() && !cancelled) {
                    cancelled = true;
                    QTest::mouseClick(dialog->findChild<QPushButton *>(), Qt::LeftButton);
                }
            }
        });
        poll.start(20);
        const bool imported = window.importFile(file);
        poll.stop();
        QVERIFY(ticks > 0);
        QVERIFY2(cancelled, "the progress dialog never appeared");
        QVERIFY(sawCancel);
        QVERIFY(!imported);
        QVERIFY2(!prompts.hasErrors(), qPrintable(prompts.texts().join('\n')));
        QCOMPARE(window.document()->fingerprint(), before);
        QCOMPARE(window.document()->undoStack()->count(), 0);
    }

    void droppedFilesAreImported()
    {
        MainWindow window;
        PromptRecorder prompts(window.prompts());
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        const QString mesh = m_dir.filePath("dropped.obj");
        const QString image = m_dir.filePath("dropped.bmp");
        QVERIFY(writeBoxObj(mesh, QVector3D(0, 0, 0), QVector3D(1, 2, 1)));
        QVERIFY(writeSketchPng(image, 50, 100, "BMP"));
        prompts.answers.enqueue(QStringLiteral("Top"));

        QMimeData data;
        data.setUrls({QUrl::fromLocalFile(mesh), QUrl::fromLocalFile(image)});
        const QPoint pos = window.rect().center();
        QDragEnterEvent enter(pos, Qt::CopyAction, &data, Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(&window, &enter);
        QVERIFY(enter.isAccepted());
        QDropEvent drop(pos, Qt::CopyAction, &data, Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(&window, &drop);
        QVERIFY(drop.isAccepted());
        QTRY_COMPARE(int(window.document()->referenceImages().size()), 1);
        QCOMPARE(int(window.document()->mesh().n_faces()), 12);
        QCOMPARE(window.document()->referenceImages()[0].view, ReferenceView::Top);
        QCOMPARE(window.document()->undoStack()->count(), 2);
        QVERIFY(prompts.unexpected.isEmpty());
    }

    void filesDroppedOnTheViewsAreImported()
    {
        // Over the 3D views a drop reaches their native render window, not the main window.
        MainWindow window;
        PromptRecorder prompts(window.prompts());
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        const QString mesh = m_dir.filePath("dropped-on-view.obj");
        QVERIFY(writeBoxObj(mesh, QVector3D(0, 0, 0), QVector3D(1, 2, 1)));

        QWindow *views = window.viewport()->renderWindow();
        QMimeData data;
        data.setUrls({QUrl::fromLocalFile(mesh)});
        const QPointF pos(views->width() / 2.0, views->height() / 2.0);
        QDragEnterEvent enter(pos.toPoint(), Qt::CopyAction, &data, Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(views, &enter);
        QVERIFY(enter.isAccepted());
        QDropEvent drop(pos, Qt::CopyAction, &data, Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(views, &drop);
        QVERIFY(drop.isAccepted());
        QTRY_COMPARE(int(window.document()->mesh().n_faces()), 12);
        QCOMPARE(window.document()->undoStack()->count(), 1);
        QVERIFY(prompts.unexpected.isEmpty());
    }
};

QTEST_MAIN(TestWorkflow)
#include "tst_workflow.moc"
