// The rest of posing in the real main window: the Move tool picks posed joints, the timeline
// (keys, scrub, play), the DH chain panel, random poses, range of motion, the reach envelope, and
// `marionette --screenshot --pose --limits`.
#include "posingtesthelpers.h"

#include "editor/panels/dhpanel.h"

#include <QCheckBox>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>

#include <cmath>

using namespace marionette;
using namespace marionette::testing;

class TestPosingTools : public QObject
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

    void moveToolPicksThePosedJoint()
    {
        MainWindow &w = *m_window;
        Document *doc = w.document();
        const JointId shoulder = jointByHanim(*doc, "l_shoulder");
        const JointId elbow = jointByHanim(*doc, "l_elbow");
        QVERIFY(pushCommand(std::make_unique<SetPoseCommand>(
            doc, std::vector<JointPose>{{shoulder, Eigen::Vector3d(0, 0, 1.2)}}, false)));
        action(w, "actionToolMove")->trigger();
        const Eigen::Vector3d posed = posedPosition(*doc, elbow);
        QVERIFY((posed - doc->rig().restWorldPositions()[doc->rig().indexOf(elbow)]).norm() > 0.1);
        QTest::mouseClick(w.viewport()->renderWindow(), Qt::LeftButton, {},
                          windowPoint(w, frontView(w).project(posed).head<2>()));
        QCOMPARE(w.editorState()->selectedJoints(), std::vector<JointId>{elbow});
        // Dragging it moves it where it is drawn: the posed elbow ends under the cursor (its
        // rest pivot moves by the drag turned back through the shoulder's pose).
        const GizmoView view = frontView(w);
        const Eigen::Vector2d from = view.project(posed).head<2>();
        const Eigen::Vector2d to = from + Eigen::Vector2d(30.0, 20.0);
        std::vector<QPoint> path;
        for (int i = 0; i <= 10; ++i)
            path.push_back(windowPoint(w, from + (to - from) * i / 10.0));
        dragThrough(w.viewport()->renderWindow(), path);
        QCOMPARE(doc->undoStack()->count(), 2);
        const Eigen::Vector2d now = view.project(posedPosition(*doc, elbow)).head<2>();
        QVERIFY2(
            (now - view.project(posed).head<2>() - Eigen::Vector2d(30.0, 20.0)).norm() < 1.5,
            qPrintable(QStringLiteral("%1 %2").arg(now.x() - from.x()).arg(now.y() - from.y())));
    }

    void timelineKeysScrubsAndPlays()
    {
        MainWindow &w = *m_window;
        Document *doc = w.document();
        const JointId shoulder = jointByHanim(*doc, "l_shoulder");
        const Eigen::Vector3d first(0.0, 0.0, 0.2), second(0.4, -0.3, 1.1);
        action(w, "actionPoseMode")->trigger();
        w.editorState()->selectJoint(shoulder);
        TimelinePanel *timeline = w.posing()->timeline();
        QVERIFY(timeline->isVisible());
        QCOMPARE(w.posing()->animation()->currentFrame(), 1);
        QVERIFY(pushCommand(
            std::make_unique<SetPoseCommand>(doc, std::vector<JointPose>{{shoulder, first}})));
        action(w, "actionSetKey")->trigger();
        typeInto(timeline->frameBox(), QStringLiteral("10"));
        QCOMPARE(w.posing()->animation()->currentFrame(), 10);
        QVERIFY(pushCommand(
            std::make_unique<SetPoseCommand>(doc, std::vector<JointPose>{{shoulder, second}})));
        action(w, "actionSetKey")->trigger();
        QCOMPARE(doc->content().animation.rotationKeyCount(), 2);
        QVERIFY(timeline->keysLabel()->text().contains(QLatin1Char('1')));
        const int steps = doc->undoStack()->count();

        // Scrub to frame 5: the shoulder is 4/9 of the way along the shorter arc (MilkShape).
        timeline->frameSlider()->setValue(5);
        QCOMPARE(w.posing()->animation()->currentFrame(), 5);
        QCOMPARE(doc->undoStack()->count(), steps + 1);
        const Eigen::Quaterniond a(ballRotation(first)), b(ballRotation(second));
        const Eigen::Matrix3d expected = a.slerp(4.0 / 9.0, b).toRotationMatrix();
        QVERIFY((ballRotation(doc->rig().joint(shoulder)->pose) - expected).norm() < 1e-5);
        doc->undoStack()->undo();
        QVERIFY((doc->rig().joint(shoulder)->pose - second).norm() < 1e-12);

        // Play previews (the document is busy), stopping puts everything back.
        const QByteArray before = doc->fingerprint();
        action(w, "actionPlay")->trigger();
        QVERIFY(w.posing()->animation()->isPlaying());
        QVERIFY(doc->isInteracting());
        QTRY_VERIFY(w.posing()->animation()->currentFrame() != 5);
        QVERIFY((doc->rig().joint(shoulder)->pose - second).norm() > 1e-3); // a frame before 10
        action(w, "actionPlay")->trigger();
        QVERIFY(!w.posing()->animation()->isPlaying());
        QCOMPARE(doc->fingerprint(), before);
        QCOMPARE(doc->undoStack()->index(), steps);

        // The pose library: store the pose under a name (a frame after every key), recall it.
        QVERIFY(pushCommand(std::make_unique<SetPoseCommand>(
            doc, std::vector<JointPose>{{shoulder, Eigen::Vector3d(0.1, 0.2, 0.5)}})));
        timeline->poseLibraryBox()->lineEdit()->setText(QStringLiteral("Wave"));
        QTest::mouseClick(timeline->storePoseButton(), Qt::LeftButton);
        const NamedPose *wave = findNamedPose(doc->content().animation, QStringLiteral("Wave"));
        QVERIFY(wave);
        QCOMPARE(wave->frame, 11);
        QCOMPARE(timeline->poseLibraryBox()->count(), 1);
        action(w, "actionResetAllPoses")->trigger();
        QVERIFY(doc->rig().joint(shoulder)->pose.isZero());
        QVERIFY(w.posing()->animation()->recallNamedPose(QStringLiteral("Wave")));
        QCOMPARE(w.posing()->animation()->currentFrame(), 11);
        QVERIFY((doc->rig().joint(shoulder)->pose - Eigen::Vector3d(0.1, 0.2, 0.5)).norm() < 1e-6);

        // Delete the key at frame 10 (one step), undo brings it back.
        w.posing()->animation()->setCurrentFrame(10);
        const int keys = doc->content().animation.rotationKeyCount();
        action(w, "actionDeleteKey")->trigger();
        QCOMPARE(doc->content().animation.rotationKeyCount(), keys - 1);
        doc->undoStack()->undo();
        QCOMPARE(doc->content().animation.rotationKeyCount(), keys);
    }

    void dhChainOfTheSelectionMatchesTheSkeleton()
    {
        MainWindow &w = *m_window;
        Document *doc = w.document();
        const JointId shoulder = jointByHanim(*doc, "l_shoulder");
        const JointId wrist = jointByHanim(*doc, "l_radiocarpal");
        QVERIFY(pushCommand(std::make_unique<SetPoseCommand>(
            doc, std::vector<JointPose>{
                     {shoulder, Eigen::Vector3d(0.2, -0.3, 0.7)},
                     {jointByHanim(*doc, "l_elbow"), Eigen::Vector3d(-0.8, 0.1, 0)}})));
        // Selected end first: the panel orders the chain itself.
        w.editorState()->selectJoint(wrist);
        w.editorState()->selectJoint(shoulder, true);
        action(w, "actionDhChain")->trigger();
        const std::optional<DhChain> &chain = w.posing()->dhPanel()->chain();
        QVERIFY(chain);
        QCOMPARE(chain->root, shoulder);
        QCOMPARE(chain->end, wrist);
        QCOMPARE(w.posing()->dhPanel()->table()->rowCount(), int(chain->table.links.size()));
        QVERIFY(chain->table.links.size() >= 6); // two ball joints: 3 revolute links each
        // T = A1…An is the wrist's posed world matrix in the frame of the shoulder's parent.
        const Rig &rig = doc->rig();
        const std::vector<Eigen::Matrix4d> world = rig.posedWorldMatrices();
        const Eigen::Matrix4d expected =
            world[rig.indexOf(rig.joint(shoulder)->parent)].inverse() * world[rig.indexOf(wrist)];
        QVERIFY((chain->t - expected).cwiseAbs().maxCoeff() < 1e-9);
        // The frames are drawn and the last one sits at the wrist; they follow the pose.
        const std::vector<Eigen::Matrix4d> &frames = w.editorState()->dhFrames();
        QCOMPARE(frames.size(), chain->table.links.size() + 1);
        QVERIFY((frames.back().topRightCorner<3, 1>() - posedPosition(*doc, wrist)).norm() < 1e-9);
        doc->undoStack()->undo();
        QVERIFY(
            (w.editorState()->dhFrames().back().topRightCorner<3, 1>() - posedPosition(*doc, wrist))
                .norm() < 1e-9);
        keepScreenshot(w, QStringLiteral("posing-dh.png"));
        action(w, "actionDhClear")->trigger();
        QVERIFY(w.editorState()->dhFrames().empty());
    }

    void dhTableEditsAsARobotChain()
    {
        // Issue 8 §7: the table can be edited for a robot-style chain; T follows the table (the
        // seed paper's A_i, written out here independently), the skeleton stays as it was.
        MainWindow &w = *m_window;
        Document *doc = w.document();
        const QByteArray before = doc->fingerprint();
        w.editorState()->selectJoint(jointByHanim(*doc, "l_radiocarpal"));
        w.editorState()->selectJoint(jointByHanim(*doc, "l_shoulder"), true);
        action(w, "actionDhChain")->trigger();
        DhPanel *panel = w.posing()->dhPanel();
        QVERIFY(panel->chain());
        auto *robot = panel->findChild<QCheckBox *>(QStringLiteral("dhRobotMode"));
        QVERIFY(robot && robot->isEnabled() && robot->isVisible());
        const QPoint box(8, robot->height() / 2); // the check box itself, not the row's end
        QTest::mouseClick(robot, Qt::LeftButton, {}, box);
        QVERIFY(panel->robotMode());
        // Down to two links: θ1 = 90°, a1 = 0.3; d2 = 0.2, α2 = -90°, q2 = 30°.
        auto *remove = panel->findChild<QPushButton *>(QStringLiteral("dhRemoveLink"));
        while (panel->table()->rowCount() > 2)
            QTest::mouseClick(remove, Qt::LeftButton);
        QTableWidget *table = panel->table();
        const auto type = [&](int row, int column, const QString &text) {
            table->setCurrentCell(row, column);
            table->editItem(table->item(row, column));
            QWidget *editor = table->viewport()->focusWidget();
            QVERIFY(editor);
            QTest::keyClick(editor, Qt::Key_A, Qt::ControlModifier);
            QTest::keyClicks(editor, text);
            QTest::keyClick(editor, Qt::Key_Return);
            QCoreApplication::processEvents();
        };
        for (int row = 0; row < 2; ++row)
            for (int column : {2, 3, 4, 5, 6})
                type(row, column, QStringLiteral("0"));
        type(0, 2, QStringLiteral("90"));
        type(0, 4, QStringLiteral("0.3"));
        type(1, 3, QStringLiteral("0.2"));
        type(1, 5, QStringLiteral("-90"));
        type(1, 6, QStringLiteral("30"));
        QCOMPARE(table->item(1, 6)->text(), QStringLiteral("30.00"));
        QCOMPARE(table->item(0, 4)->text(), QStringLiteral("0.3000"));
        const auto paperA = [](double theta, double d, double a, double alpha) {
            const double ct = std::cos(theta), st = std::sin(theta);
            const double ca = std::cos(alpha), sa = std::sin(alpha);
            Eigen::Matrix4d m;
            m << ct, -st * ca, st * sa, a * ct, st, ct * ca, -ct * sa, a * st, 0, sa, ca, d, 0, 0,
                0, 1;
            return m;
        };
        const double deg = M_PI / 180.0;
        const Eigen::Matrix4d expected =
            paperA(90 * deg, 0, 0.3, 0) * paperA(30 * deg, 0.2, 0, -90 * deg);
        QVERIFY2((panel->chain()->t - expected).cwiseAbs().maxCoeff() < 1e-9,
                 qPrintable(panel->findChild<QLabel *>(QStringLiteral("dhMatrices"))->text()));
        QCOMPARE(w.editorState()->dhFrames().size(), size_t(3));
        // A bad number is put back with a message; nothing else changes.
        type(0, 3, QStringLiteral("abc"));
        QVERIFY(panel->findChild<QLabel *>(QStringLiteral("dhProblem"))->isVisible());
        QVERIFY((panel->chain()->t - expected).cwiseAbs().maxCoeff() < 1e-9);
        // The skeleton was never touched; leaving the mode derives the table again.
        QCOMPARE(doc->fingerprint(), before);
        QCOMPARE(doc->undoStack()->count(), 0);
        QTest::mouseClick(robot, Qt::LeftButton, {}, box);
        QVERIFY(!panel->robotMode());
        QVERIFY(table->rowCount() >= 6);
        QVERIFY((panel->chain()->t - panel->chain()->fk).cwiseAbs().maxCoeff() < 1e-9);
    }

    void randomPoseRangeOfMotionAndReachStayWithinTheLimits()
    {
        MainWindow &w = *m_window;
        Document *doc = w.document();
        const QByteArray before = doc->fingerprint();
        action(w, "actionRandomPose")->trigger();
        QCOMPARE(doc->undoStack()->count(), 1);
        int moved = 0;
        for (const RigJoint &joint : doc->rig().joints()) {
            QVERIFY2(joint.limits.contains(joint.pose, joint.type), qPrintable(joint.name));
            moved += !joint.pose.isZero();
        }
        QVERIFY(moved > 5);
        // The next one takes the next seed: another pose.
        const QByteArray first = doc->fingerprint();
        action(w, "actionRandomPose")->trigger();
        QVERIFY(doc->fingerprint() != first);
        doc->undoStack()->undo();
        doc->undoStack()->undo();
        QCOMPARE(doc->fingerprint(), before);

        // Range of motion: a preview that sweeps one axis and puts the pose back.
        const JointId elbow = jointByHanim(*doc, "l_elbow");
        QVERIFY(w.posing()->controller()->previewRangeOfMotion(elbow, int(RomAxis::X), 6));
        QVERIFY(w.posing()->controller()->isPlayingRangeOfMotion());
        QVERIFY(doc->isInteracting());
        const RigJoint *joint = doc->rig().joint(elbow);
        QVERIFY(joint->limits.contains(joint->pose, joint->type));
        QTRY_VERIFY(!w.posing()->controller()->isPlayingRangeOfMotion());
        QCOMPARE(doc->fingerprint(), before);
        // Or as keys: one undo step.
        QVERIFY(w.posing()->controller()->keyRangeOfMotion(elbow, int(RomAxis::X), 6));
        QCOMPARE(doc->content().animation.rotationKeyCount(), 11); // 2 × 6 − 1 poses
        doc->undoStack()->undo();
        QCOMPARE(doc->fingerprint(), before);

        // Reach envelope of the left wrist: every sample within the arm's length of the shoulder.
        const JointId wrist = jointByHanim(*doc, "l_radiocarpal");
        w.editorState()->selectJoint(wrist);
        QVERIFY(w.posing()->controller()->showReachEnvelope(true, 3000));
        const std::vector<Eigen::Vector3f> &cloud = w.editorState()->reachCloud();
        QCOMPARE(int(cloud.size()), 3000);
        // With the feet pinned the chain turns at vl5 at most: the wrist stays within the
        // straightened arm's length (vl5 → shoulder → elbow → wrist) of vl5's pivot.
        const JointId vl5 = jointByHanim(*doc, "vl5");
        QCOMPARE(doc->rig().joint(jointByHanim(*doc, "l_shoulder"))->parent, vl5);
        double reach = 0.0;
        for (const char *name : {"l_shoulder", "l_elbow", "l_radiocarpal"})
            reach += doc->rig().joint(jointByHanim(*doc, name))->offset.norm();
        const Eigen::Vector3d pivot = posedPosition(*doc, vl5);
        double farthest = 0.0;
        for (const Eigen::Vector3f &p : cloud)
            farthest = std::max(farthest, (p.cast<double>() - pivot).norm());
        QVERIFY2(farthest <= reach + 1e-5 && farthest > 0.5 * reach,
                 qPrintable(QStringLiteral("%1 of %2").arg(farthest).arg(reach)));
        keepScreenshot(w, QStringLiteral("posing-reach.png"));
        // As a voxel hull: triangles drawn instead of the cloud, every corner on the grid's
        // voxels around the samples (within one voxel of a sample's box).
        action(w, "actionReachHull")->trigger();
        const std::vector<Eigen::Vector3f> &hull = w.editorState()->reachHull();
        QVERIFY(!hull.empty() && hull.size() % 3 == 0);
        Eigen::AlignedBox3f box;
        for (const Eigen::Vector3f &p : w.editorState()->reachCloud())
            box.extend(p);
        const float voxel = box.sizes().maxCoeff() / 24.0f;
        for (const Eigen::Vector3f &p : hull)
            QVERIFY(box.exteriorDistance(p) <= 1.01f * std::sqrt(3.0f) * voxel);
        keepScreenshot(w, QStringLiteral("posing-reach-hull.png"));
        action(w, "actionReachHull")->trigger();
        QVERIFY(w.editorState()->reachHull().empty());
        // A new file clears it.
        doc->resetContent(doc->content());
        QVERIFY(w.editorState()->reachCloud().empty());
        QVERIFY(w.posing()->controller()->showReachEnvelope(true, 100));
        QVERIFY(w.posing()->controller()->showReachEnvelope(false));
        QVERIFY(w.editorState()->reachCloud().empty());
        QCOMPARE(doc->fingerprint(), before);
    }

    void screenshotRendersThePoseAndTheLimits()
    {
        const QString exe = QStringLiteral(MARIONETTE_BINARY_DIR "/editor/marionette");
        QTemporaryDir dir;
        const auto writeJson = [&](const char *name, const QByteArray &json) {
            QFile file(dir.filePath(QLatin1String(name)));
            QVERIFY(file.open(QIODevice::WriteOnly));
            file.write(json);
        };
        // The left arm raised sideways, the left elbow bent forwards beyond its limit.
        writeJson("pose.json", R"({"angles_deg": {"l_shoulder": [0, 0, 85], "l_elbow": [40]}})");
        writeJson("unknown.json", R"({"angles_deg": {"no_such_joint": [10]}})");
        writeJson("infinite.json", R"({"angles_deg": {"l_elbow": [1e999]}})");
        const auto render = [&](const QString &out, const QStringList &extra) {
            QProcess process;
            process.start(exe, QStringList{QStringLiteral("--screenshot"), out,
                                           QStringLiteral("--view"), QStringLiteral("front"),
                                           QStringLiteral("--size"), QStringLiteral("500x600")} +
                                   extra);
            if (!process.waitForFinished(60000))
                return -1;
            m_stderr = process.readAllStandardError();
            return process.exitCode();
        };
        const QString rest = dir.filePath(QStringLiteral("rest.png"));
        const QString posed = dir.filePath(QStringLiteral("posed.png"));
        const QString limits = dir.filePath(QStringLiteral("limits.png"));
        const QString pose = dir.filePath(QStringLiteral("pose.json"));
        QCOMPARE(render(rest, {}), 0);
        QCOMPARE(render(posed, {QStringLiteral("--pose"), pose}), 0);
        QCOMPARE(render(limits, {QStringLiteral("--pose"), pose, QStringLiteral("--limits"),
                                 QStringLiteral("l_elbow")}),
                 0);
        // The figure (light pixels) is wider for its height with an arm out.
        const auto aspect = [](const QImage &image) {
            QRect box;
            for (int y = 0; y < image.height(); ++y)
                for (int x = 0; x < image.width(); ++x) {
                    const QColor c = image.pixelColor(x, y);
                    if (c.red() > 150 && c.green() > 150 && c.blue() > 150)
                        box |= QRect(x, y, 1, 1);
                }
            return double(box.width()) / std::max(box.height(), 1);
        };
        const auto reds = [](const QImage &image) {
            int n = 0;
            for (int y = 0; y < image.height(); ++y)
                for (int x = 0; x < image.width(); ++x) {
                    const QColor c = image.pixelColor(x, y);
                    n += c.red() > 200 && c.green() < 60 && c.blue() < 60;
                }
            return n;
        };
        const QImage restImage(rest), posedImage(posed), limitsImage(limits);
        QVERIFY(!restImage.isNull() && !posedImage.isNull() && !limitsImage.isNull());
        QVERIFY2(
            aspect(posedImage) > 1.25 * aspect(restImage),
            qPrintable(QStringLiteral("%1 vs %2").arg(aspect(posedImage)).arg(aspect(restImage))));
        // The elbow's gizmo shows its pose beyond the limit in red; without --limits none.
        QVERIFY2(reds(limitsImage) > 20 && reds(posedImage) < 5,
                 qPrintable(QStringLiteral("%1 %2").arg(reds(limitsImage)).arg(reds(posedImage))));
        if (const QString keep = qEnvironmentVariable("MARIONETTE_SCREENSHOT_DIR"); !keep.isEmpty())
            limitsImage.save(QDir(keep).filePath(QStringLiteral("posing-screenshot-limits.png")));

        // Bad input: exit 1, one line naming the file and the problem.
        QCOMPARE(
            render(rest, {QStringLiteral("--pose"), dir.filePath(QStringLiteral("unknown.json"))}),
            1);
        QVERIFY(m_stderr.contains("unknown.json") && m_stderr.contains("no_such_joint"));
        QCOMPARE(
            render(rest, {QStringLiteral("--pose"), dir.filePath(QStringLiteral("infinite.json"))}),
            1);
        QVERIFY(m_stderr.contains("infinite.json") && m_stderr.contains("finite"));
        QCOMPARE(render(rest, {QStringLiteral("--limits"), QStringLiteral("no_such_joint")}), 1);
        QVERIFY(m_stderr.contains("no_such_joint"));
        QCOMPARE(render(rest, {QStringLiteral("--pose")}), 2);
    }

private:
    QByteArray m_stderr;
    std::unique_ptr<MainWindow> m_window;
    std::unique_ptr<PromptRecorder> m_prompts;
};

QTEST_MAIN(TestPosingTools)
#include "tst_posingtools.moc"
