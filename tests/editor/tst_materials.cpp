// Groups, materials and textures in the real main window: the Groups panel (regroup, rename
// with MS3D's rules as typed, hide, assign a material, delete), the Materials panel (new,
// colours through the colour dialog seam, texture files stored relative to the project), the
// textured shading mode on the real MilkShape characters of ../shared (textures found beside
// them, a missing one reported once), and texture coordinates (Project from View, the UV
// editor's drag). One undo step each; undo returns the exact fingerprint.

#include "guitesthelpers.h"

#include "editor/application/editorstate.h"
#include "editor/application/mainactions.h"
#include "editor/application/modellingcontroller.h"
#include "editor/panels/groupspanel.h"
#include "editor/panels/materialspanel.h"
#include "editor/panels/outlinerpanel.h"
#include "editor/panels/uvcanvas.h"
#include "editor/panels/uveditorpanel.h"
#include "model/meshproperties.h"
#include "model/modelling/groupoperations.h"
#include "model/modelling/ms3dnames.h"
#include "model/selection/documentselection.h"

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QKeyEvent>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QStatusBar>
#include <QTreeWidget>
#include <QUndoStack>

using namespace marionette;
using namespace marionette::testing;

namespace {

QAction *action(MainWindow &window, const char *name)
{
    return window.findChild<QAction *>(QLatin1String(name));
}

QString sampleDir()
{
    return QStringLiteral(MARIONETTE_SHARED_DIR "/testdata/ms3d/");
}

#define REQUIRE_SAMPLE(path)                                                                       \
    do {                                                                                           \
        if (!QFile::exists(path)) {                                                                \
            if (qgetenv("CI") == "true")                                                           \
                QFAIL(qPrintable(QStringLiteral("%1 missing on CI").arg(path)));                   \
            QSKIP(qPrintable(                                                                      \
                QStringLiteral("%1 missing (a fresh clone has no ../shared)").arg(path)));         \
        }                                                                                          \
    } while (false)

/// Shows a dock tabbed behind another, so its buttons take clicks.
void raiseDock(MainWindow &window, const char *name)
{
    auto *dock = window.findChild<QDockWidget *>(QLatin1String(name));
    QVERIFY(dock);
    dock->show();
    dock->raise();
    QTRY_VERIFY(dock->widget()->isVisible());
}

/// How many of the image's pixels (every third) are the solid mode's lit clay: light grey.
int clayPixels(const QImage &image)
{
    int n = 0;
    for (int y = 0; y < image.height(); y += 3) {
        for (int x = 0; x < image.width(); x += 3) {
            const QColor c(image.pixel(x, y));
            const int lo = std::min({c.red(), c.green(), c.blue()});
            const int hi = std::max({c.red(), c.green(), c.blue()});
            if (lo > 140 && hi - lo < 30)
                ++n;
        }
    }
    return n;
}

/// How many pixels (every third) differ clearly between two frames of the same view.
int changedPixels(const QImage &a, const QImage &b)
{
    int n = 0;
    for (int y = 0; y < std::min(a.height(), b.height()); y += 3) {
        for (int x = 0; x < std::min(a.width(), b.width()); x += 3) {
            const QColor p(a.pixel(x, y)), q(b.pixel(x, y));
            if (std::max({std::abs(p.red() - q.red()), std::abs(p.green() - q.green()),
                          std::abs(p.blue() - q.blue())}) > 40)
                ++n;
        }
    }
    return n;
}

/// How many of the image's pixels (every third) show the generated skin texture's red.
int skinRedPixels(const QImage &image)
{
    int n = 0;
    for (int y = 0; y < image.height(); y += 3) {
        for (int x = 0; x < image.width(); x += 3) {
            const QColor c(image.pixel(x, y));
            if (c.red() > 90 && c.red() > 3 * c.green() && c.red() > 3 * c.blue())
                ++n;
        }
    }
    return n;
}

} // namespace

class TestMaterials : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void initTestCase()
    {
        isolateUserFolders();
        QLocale::setDefault(QLocale(QLocale::English, QLocale::UnitedStates));
    }

    void init()
    {
        m_window = std::make_unique<MainWindow>();
        m_prompts = std::make_unique<PromptRecorder>(m_window->prompts());
        m_window->resize(1500, 950);
        m_window->show();
        QVERIFY(QTest::qWaitForWindowExposed(m_window.get()));
        QVERIFY(!m_window->viewport()->captureFrame().isNull());
    }

    void cleanup()
    {
        QVERIFY2(m_prompts->unexpected.isEmpty(), qPrintable(m_prompts->unexpected.join('\n')));
        m_window.reset();
    }

    void groupsPanelRegroupsRenamesHides()
    {
        MainWindow &w = *m_window;
        Document *doc = w.document();
        GroupsPanel *panel = w.groupsPanel();
        auto *list = panel->findChild<QTreeWidget *>(QStringLiteral("groupsList"));
        const int groups = int(doc->content().groups.size());
        QCOMPARE(list->topLevelItemCount(), groups);
        const QByteArray original = doc->fingerprint();

        raiseDock(w, "groupsDock");
        action(w, "actionModeFaces")->trigger();
        DocumentSelection::selectFaces(*doc, std::vector<int>{0, 1, 2, 3}, SelectionOp::Replace);
        QTest::mouseClick(panel->findChild<QPushButton *>(QStringLiteral("groupRegroup")),
                          Qt::LeftButton);
        QCOMPARE(list->topLevelItemCount(), int(doc->content().groups.size()));
        QCOMPARE(list->topLevelItemCount(), groups + 1);
        const int g = panel->currentGroup();
        QCOMPARE(g, groups);
        QCOMPARE(doc->content().groups[g].name, QStringLiteral("Regroup01"));
        QCOMPARE(list->topLevelItem(g)->text(1), QStringLiteral("4"));
        QCOMPARE(doc->undoStack()->count(), 1);

        // Rename: a character MS3D cannot store is not even accepted as typed.
        auto *name = panel->findChild<QLineEdit *>(QStringLiteral("groupName"));
        name->setFocus();
        name->selectAll();
        QTest::keyClicks(name, QStringLiteral("Head"));
        // QTest types ASCII only: the euro sign comes as the key event a keyboard sends.
        QKeyEvent euro(QEvent::KeyPress, Qt::Key_unknown, Qt::NoModifier, QStringLiteral("€"));
        QApplication::sendEvent(name, &euro);
        QCOMPARE(name->text(), QStringLiteral("Head"));
        QTest::keyClick(name, Qt::Key_Return);
        QCOMPARE(doc->content().groups[g].name, QStringLiteral("Head"));
        QCOMPARE(doc->undoStack()->count(), 2);
        // 32 characters: the 32nd is refused.
        name->selectAll();
        QTest::keyClicks(name, QString(32, QLatin1Char('a')));
        QCOMPARE(name->text().size(), 31);
        name->setText(doc->content().groups[g].name);
        // The comment, one step (undone below with the rest).
        auto *comment = panel->findChild<QLineEdit *>(QStringLiteral("groupComment"));
        comment->setFocus();
        QTest::keyClicks(comment, QStringLiteral("the head"));
        QTest::keyClick(comment, Qt::Key_Return);
        QCOMPARE(doc->content().groups[g].comment, QStringLiteral("the head"));
        QCOMPARE(doc->undoStack()->count(), 3);

        // Hide: the Visible tick is the MS3D hidden flag, one undo step.
        list->topLevelItem(g)->setCheckState(3, Qt::Unchecked);
        QVERIFY(doc->content().groups[g].flags & kGroupHidden);
        QCOMPARE(doc->undoStack()->count(), 4);
        // Select: its faces.
        DocumentSelection::clearFaces(*doc);
        QTest::mouseClick(panel->findChild<QPushButton *>(QStringLiteral("groupSelect")),
                          Qt::LeftButton);
        QCOMPARE(DocumentSelection::selectedFaceCount(doc->mesh()), 0); // hidden: not selectable
        list->topLevelItem(g)->setCheckState(3, Qt::Checked);
        QTest::mouseClick(panel->findChild<QPushButton *>(QStringLiteral("groupSelect")),
                          Qt::LeftButton);
        QCOMPARE(DocumentSelection::selectedFaceCount(doc->mesh()), 4);
        keepScreenshot(w, QStringLiteral("groups-panel.png"));

        // Delete it with its faces, then undo everything: the exact original.
        const int faces = int(doc->mesh().n_faces());
        QTest::mouseClick(panel->findChild<QPushButton *>(QStringLiteral("groupDelete")),
                          Qt::LeftButton);
        QCOMPARE(int(doc->mesh().n_faces()), faces - 4);
        while (doc->undoStack()->canUndo())
            doc->undoStack()->undo();
        // Selecting is not an undo step (MilkShape's flags): put back the original none.
        DocumentSelection::clearFaces(*doc);
        DocumentSelection::clearVertices(*doc);
        QCOMPARE(doc->fingerprint(), original);
        QCOMPARE(list->topLevelItemCount(), groups);

        // An imported name MS3D cannot store (Cyrillic, too long): the field offers the
        // storable one and says why; Enter renames the group to it.
        DocumentContent imported = doc->content();
        const QString bad = QStringLiteral("Тело ") + QString(40, QLatin1Char('x'));
        imported.groups[0].name = bad;
        doc->resetContent(std::move(imported));
        panel->setCurrentGroup(0);
        QCOMPARE(name->text(), storableMs3dName(bad));
        QVERIFY(name->text().size() <= 31);
        auto *problem = panel->findChild<QLabel *>(QStringLiteral("groupNameProblem"));
        QVERIFY(problem->isVisible() && !problem->text().isEmpty());
        name->setFocus();
        QTest::keyClick(name, Qt::Key_Backspace); // editable: the field holds a storable name
        QTest::keyClick(name, Qt::Key_Return);
        QCOMPARE(doc->content().groups[0].name, storableMs3dName(bad).chopped(1));
    }

    void materialsPanelEditsOneStepEach()
    {
        MainWindow &w = *m_window;
        Document *doc = w.document();
        QTemporaryDir dir;
        const QString project = dir.filePath(QStringLiteral("figure.ms3d"));
        QVERIFY(w.saveAs(project));
        QDir(dir.path()).mkdir(QStringLiteral("textures"));
        const QString image = dir.filePath(QStringLiteral("textures/skin.png"));
        QImage skin(64, 64, QImage::Format_RGB32);
        skin.fill(QColor(200, 40, 40));
        QVERIFY(skin.save(image));

        raiseDock(w, "materialsDock");
        MaterialsPanel *panel = w.materialsPanel();
        const int materials = int(doc->content().materials.size());
        QTest::mouseClick(panel->findChild<QPushButton *>(QStringLiteral("materialAdd")),
                          Qt::LeftButton);
        QCOMPARE(int(doc->content().materials.size()), materials + 1);
        const int m = panel->currentMaterial();
        QCOMPARE(m, materials);
        const int steps = doc->undoStack()->count();

        m_prompts->colors.enqueue(QColor(255, 128, 0));
        QTest::mouseClick(panel->findChild<QPushButton *>(QStringLiteral("materialDiffuse")),
                          Qt::LeftButton);
        QCOMPARE(doc->undoStack()->count(), steps + 1);
        QCOMPARE(doc->content().materials[m].diffuse[0], 1.0f);
        QVERIFY(std::abs(doc->content().materials[m].diffuse[1] - 128 / 255.0f) < 1e-3);
        // Cancelling the colour dialog changes nothing.
        m_prompts->colors.enqueue(QColor());
        QTest::mouseClick(panel->findChild<QPushButton *>(QStringLiteral("materialAmbient")),
                          Qt::LeftButton);
        QCOMPARE(doc->undoStack()->count(), steps + 1);

        typeInto(panel->findChild<QDoubleSpinBox *>(QStringLiteral("materialShininess")),
                 QStringLiteral("64"));
        QCOMPARE(doc->content().materials[m].shininess, 64.0f);

        // A folder is not a texture: said, nothing changes.
        m_prompts->files.enqueue(dir.filePath(QStringLiteral("textures")));
        QTest::mouseClick(panel->findChild<QPushButton *>(QStringLiteral("materialTextureChoose")),
                          Qt::LeftButton);
        QVERIFY(w.statusBar()->currentMessage().contains(QStringLiteral("folder")));
        QVERIFY(doc->content().materials[m].texture.isEmpty());
        m_prompts->files.enqueue(image);
        QTest::mouseClick(panel->findChild<QPushButton *>(QStringLiteral("materialTextureChoose")),
                          Qt::LeftButton);
        // Stored relative to the project, as MilkShape keeps it.
        QCOMPARE(doc->content().materials[m].texture, QStringLiteral("textures/skin.png"));

        // Give the material to a group and look at it textured (key 0).
        DocumentSelection::selectFaces(*doc, std::vector<int>{0}, SelectionOp::Replace);
        const int g = meshprops::faceGroup(doc->mesh())[0];
        w.groupsPanel()->setCurrentGroup(g);
        auto *combo = w.groupsPanel()->findChild<QComboBox *>(QStringLiteral("groupMaterial"));
        combo->setCurrentIndex(combo->findData(m));
        Q_EMIT combo->activated(combo->currentIndex());
        QCOMPARE(doc->content().groups[g].materialIndex, m);
        const int redBefore = skinRedPixels(w.viewport()->captureFrame());
        action(w, "actionShadingTextured")->trigger();
        QCOMPARE(w.editorState()->shadingMode(), ShadingMode::Textured);
        QVERIFY(w.viewport()->texturedPartCount() >= 1);
        // The texture's red shows on the mannequin, which the solid mode draws in clay (the
        // material's own orange diffuse gives way to the texture, as in MilkShape).
        const int redAfter = skinRedPixels(w.viewport()->captureFrame());
        QVERIFY2(redBefore < 50 && redAfter > 1000,
                 qPrintable(QStringLiteral("%1 -> %2").arg(redBefore).arg(redAfter)));
        keepScreenshot(w, QStringLiteral("materials-panel.png"));

        // An alpha map (MilkShape's: grey levels are opacity), all black: the textured faces
        // become see-through, one undo step, the path kept relative like the texture's.
        const QString alphaPath = dir.filePath(QStringLiteral("textures/clear.png"));
        QImage clear(64, 64, QImage::Format_RGB32);
        clear.fill(Qt::black);
        QVERIFY(clear.save(alphaPath));
        const int beforeAlpha = doc->undoStack()->count();
        m_prompts->files.enqueue(alphaPath);
        QTest::mouseClick(panel->findChild<QPushButton *>(QStringLiteral("materialAlphaMapChoose")),
                          Qt::LeftButton);
        QCOMPARE(doc->undoStack()->count(), beforeAlpha + 1);
        QCOMPARE(doc->content().materials[m].alphaMap, QStringLiteral("textures/clear.png"));
        const int redSeeThrough = skinRedPixels(w.viewport()->captureFrame());
        QVERIFY2(redSeeThrough < redAfter / 4,
                 qPrintable(QStringLiteral("%1 -> %2").arg(redAfter).arg(redSeeThrough)));
        // Cleared: the faces show again.
        QTest::mouseClick(panel->findChild<QPushButton *>(QStringLiteral("materialAlphaMapClear")),
                          Qt::LeftButton);
        QVERIFY(doc->content().materials[m].alphaMap.isEmpty());
        QVERIFY(skinRedPixels(w.viewport()->captureFrame()) > redAfter / 2);

        // Rename: typed as MS3D stores it (31 characters at most), one step.
        auto *name = panel->findChild<QLineEdit *>(QStringLiteral("materialName"));
        name->setFocus();
        name->selectAll();
        QTest::keyClicks(name, QString(40, QLatin1Char('s')));
        QCOMPARE(name->text().size(), 31);
        name->selectAll();
        QTest::keyClicks(name, QStringLiteral("Skin"));
        QTest::keyClick(name, Qt::Key_Return);
        QCOMPARE(doc->content().materials[m].name, QStringLiteral("Skin"));
        // Opacity (MS3D's transparency), one step.
        const int beforeOpacity = doc->undoStack()->count();
        typeInto(panel->findChild<QDoubleSpinBox *>(QStringLiteral("materialTransparency")),
                 QStringLiteral("0.5"));
        QCOMPARE(doc->content().materials[m].transparency, 0.5f);
        QCOMPARE(doc->undoStack()->count(), beforeOpacity + 1);
        // Delete: the group that used it is left without a material; undo gives it back.
        const QByteArray beforeDelete = doc->fingerprint();
        panel->setCurrentMaterial(m);
        QTest::mouseClick(panel->findChild<QPushButton *>(QStringLiteral("materialDelete")),
                          Qt::LeftButton);
        QCOMPARE(int(doc->content().materials.size()), materials);
        QCOMPARE(doc->content().groups[g].materialIndex, -1);
        action(w, "actionUndo")->trigger();
        QCOMPARE(doc->fingerprint(), beforeDelete);
    }

    void realCharactersDrawTextured_data()
    {
        QTest::addColumn<QString>("file");
        QTest::addColumn<QString>("screenshot");
        QTest::newRow("dwarf") << "psionic_dwarf2.ms3d"
                               << "textured-dwarf.png";
        QTest::newRow("woman4 (hair alpha)") << "glscene_Woman4.ms3d"
                                             << "textured-woman4.png";
        QTest::newRow("zombie") << "psionic_zombie02.ms3d"
                                << "textured-zombie.png";
        QTest::newRow("beast") << "psionic_beast.ms3d"
                               << "textured-beast.png";
        // Stored as "Textures\dwarf.jpg": a Windows separator, a folder in another case.
        QTest::newRow("dwarf (H3DView)") << "psionic_dwarf_h3dview.ms3d"
                                         << "textured-dwarf-h3dview.png";
        QTest::newRow("bird") << "h3dview_Bird.ms3d"
                              << "textured-bird.png";
    }

    void realCharactersDrawTextured()
    {
        QFETCH(QString, file);
        QFETCH(QString, screenshot);
        const QString path = sampleDir() + file;
        REQUIRE_SAMPLE(path);
        MainWindow &w = *m_window;
        QStringList reports;
        connect(w.viewport(), &ViewportWidget::textureProblems, this,
                [&](const QStringList &problems) { reports << problems; });
        QVERIFY(w.openFile(path));
        w.viewport()->maximiseView(ViewKind::Perspective);
        w.viewport()->frameAll();
        const QImage solid = w.viewport()->captureFrame();
        // Key 0, the textured shading shortcut, as a user presses it.
        w.activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(&w));
        w.outliner()->view()->setFocus();
        QTest::keyClick(w.outliner()->view(), Qt::Key_0);
        QCOMPARE(w.editorState()->shadingMode(), ShadingMode::Textured);
        const QImage textured = w.viewport()->captureFrame();
        const QString dir = qEnvironmentVariable("MARIONETTE_SCREENSHOT_DIR");
        if (!dir.isEmpty())
            textured.save(QDir(dir).filePath(screenshot));
        QCoreApplication::processEvents();
        QVERIFY2(reports.isEmpty(), qPrintable(reports.join('\n')));
        QVERIFY(w.viewport()->texturedPartCount() >= 1);
        // The textures show: most of the light clay of the solid mode is gone (the zombie's
        // shirt is light grey itself), and most of the body's pixels changed.
        const int clayBefore = clayPixels(solid), clayAfter = clayPixels(textured);
        const int changed = changedPixels(solid, textured);
        QVERIFY2(clayBefore > 300 && clayAfter < clayBefore * 3 / 4 && changed > clayBefore / 2,
                 qPrintable(QStringLiteral("clay %1 -> %2, %3 changed")
                                .arg(clayBefore)
                                .arg(clayAfter)
                                .arg(changed)));
    }

    void missingTextureReportedOnce()
    {
        const QString source = sampleDir() + QStringLiteral("psionic_zombie02.ms3d");
        REQUIRE_SAMPLE(source);
        // The zombie alone in a folder: its texture is nowhere to be found.
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("zombie.ms3d"));
        QVERIFY(QFile::copy(source, path));
        MainWindow &w = *m_window;
        QStringList reports;
        connect(w.viewport(), &ViewportWidget::textureProblems, this,
                [&](const QStringList &problems) { reports << problems; });
        QVERIFY(w.openFile(path));
        action(w, "actionShadingTextured")->trigger();
        QVERIFY(!w.viewport()->captureFrame().isNull());
        QTRY_COMPARE(reports.size(), 1);
        QVERIFY(reports.front().contains(QStringLiteral("Zombie"), Qt::CaseInsensitive));
        QVERIFY(w.statusBar()->currentMessage().contains(QStringLiteral("Zombie"),
                                                         Qt::CaseInsensitive));
        // Switching modes and back, or editing, does not report it again.
        action(w, "actionShadingSolid")->trigger();
        action(w, "actionShadingTextured")->trigger();
        w.viewport()->captureFrame();
        QCoreApplication::processEvents();
        QCOMPARE(reports.size(), 1);
        QVERIFY(!m_prompts->hasErrors());
    }

    void projectFromViewAndUvDrag()
    {
        MainWindow &w = *m_window;
        Document *doc = w.document();
        action(w, "actionModeFaces")->trigger();
        DocumentSelection::selectFaces(*doc, std::vector<int>{0, 1, 2, 3}, SelectionOp::Replace);
        const QByteArray original = doc->fingerprint();
        action(w, "actionProjectFront")->trigger();
        QCOMPARE(doc->undoStack()->count(), 1);
        // Fitted to [0, 1] on both axes.
        float lo = 1, hi = 0;
        for (int f : {0, 1, 2, 3}) {
            for (auto heh : doc->mesh().fh_range(OpenMesh::FaceHandle(f))) {
                lo = std::min(lo, doc->mesh().texcoord2D(heh)[0]);
                hi = std::max(hi, doc->mesh().texcoord2D(heh)[0]);
            }
        }
        QVERIFY(std::abs(lo) < 1e-5 && std::abs(hi - 1) < 1e-5);

        UvCanvas *canvas = w.uvEditor()->canvas();
        w.findChild<QDockWidget *>(QStringLiteral("uvEditorDock"))->show();
        w.findChild<QDockWidget *>(QStringLiteral("uvEditorDock"))->raise();
        QTRY_VERIFY(canvas->isVisible());
        keepScreenshot(w, QStringLiteral("uv-editor.png"));
        const QPoint from = canvas->toPixel({0.5, 0.5}).toPoint();
        const QPoint to = canvas->toPixel({0.6, 0.5}).toPoint();
        QTest::mousePress(canvas, Qt::LeftButton, {}, from);
        QTest::mouseMove(canvas, to);
        QTest::mouseRelease(canvas, Qt::LeftButton, {}, to);
        QCOMPARE(doc->undoStack()->count(), 2);
        float lo2 = 1;
        for (auto heh : doc->mesh().fh_range(OpenMesh::FaceHandle(0)))
            lo2 = std::min(lo2, doc->mesh().texcoord2D(heh)[0]);
        QVERIFY(lo2 > 0.05f);
        doc->undoStack()->undo();
        doc->undoStack()->undo();
        QCOMPARE(doc->fingerprint(), original);
    }

private:
    std::unique_ptr<MainWindow> m_window;
    std::unique_ptr<PromptRecorder> m_prompts;
};

QTEST_MAIN(TestMaterials)
#include "tst_materials.moc"
