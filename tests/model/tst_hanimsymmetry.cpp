// "Place at origin (H-Anim)" on an exactly mirror-symmetric humanoid gives a mirror-symmetric
// skeleton (issue 7 §8): every l_/r_ pair mirrors across x = 0 within 5 mm and midline joints
// sit on x = 0, for LOA 1 and LOA 2 (fingers), A-pose and T-pose, whatever turn, scale and move
// the mesh had; the fitted arms, legs and spine are where the figure's own joints are. A figure
// that is not symmetric (the default mannequin on H-Anim's asymmetric centres) is not mirrored.
// The real MilkShape humanoids are measured and their asymmetry printed.
#include "model/hanim/hanimnames.h"
#include "model/hanim/hanimtemplate.h"
#include "model/hanim/mirrorsymmetry.h"
#include "model/hanim/placeatorigin.h"
#include "model/hanim/samplehumanoid.h"
#include "model/io/formatregistry.h"

#include <Eigen/Geometry>
#include <QFileInfo>
#include <QTest>

#include <cmath>
#include <numbers>

using namespace marionette;

namespace {

Mesh transformed(const Mesh &mesh, const Eigen::Matrix4d &t)
{
    Mesh m = mesh;
    for (const auto v : m.vertices()) {
        const auto p = m.point(v);
        const Eigen::Vector3d q = (t * Eigen::Vector4d(p[0], p[1], p[2], 1.0)).head<3>();
        m.set_point(v, OpenMesh::Vec3f(float(q.x()), float(q.y()), float(q.z())));
    }
    return m;
}

struct Asymmetry
{
    double worst = 0.0;
    QString joint;
};

/// The largest distance between a left joint and the mirror image of its right partner, and
/// between a midline joint and the plane x = 0.
Asymmetry asymmetry(const Rig &rig)
{
    const std::vector<Eigen::Vector3d> p = rig.restWorldPositions();
    Asymmetry a;
    for (int i = 0; i < rig.jointCount(); ++i) {
        const QString name = rig.joints()[i].hanimName;
        double d = 0.0;
        if (hanim::isLeftSide(name)) {
            const int j = rig.indexOf(rig.findByHanimName(hanim::mirrorName(name)));
            if (j < 0)
                continue;
            d = (p[i] - Eigen::Vector3d(-p[j].x(), p[j].y(), p[j].z())).norm();
        } else if (!hanim::isRightSide(name)) {
            d = std::abs(p[i].x());
        }
        if (d > a.worst) {
            a.worst = d;
            a.joint = name;
        }
    }
    return a;
}

} // namespace

class TestHanimSymmetry : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void symmetricFigureGivesSymmetricSkeleton_data();
    void symmetricFigureGivesSymmetricSkeleton();
    void asymmetricFigureIsNotMirrored();
    void realHumanoids_data();
    void realHumanoids();
};

void TestHanimSymmetry::symmetricFigureGivesSymmetricSkeleton_data()
{
    QTest::addColumn<QString>("templateId");
    QTest::addColumn<double>("arms");
    QTest::addColumn<bool>("turned");
    for (const char *id : {"loa1", "loa2"}) {
        for (double arms : {45.0, 90.0}) {
            for (bool turned : {false, true})
                QTest::addRow("%s %s%s", id, arms == 45.0 ? "A-pose" : "T-pose",
                              turned ? " turned" : "")
                    << QString::fromLatin1(id) << arms << turned;
        }
    }
}

void TestHanimSymmetry::symmetricFigureGivesSymmetricSkeleton()
{
    QFETCH(QString, templateId);
    QFETCH(double, arms);
    QFETCH(bool, turned);
    SampleHumanoidOptions figureOptions;
    figureOptions.symmetric = true;
    figureOptions.armDegrees = arms;
    const DocumentContent figure = makeSampleHumanoid(figureOptions);
    Mesh mesh = figure.mesh;
    Eigen::Matrix4d turn = Eigen::Matrix4d::Identity();
    if (turned) {
        Eigen::Affine3d t = Eigen::Affine3d::Identity();
        t.translate(Eigen::Vector3d(3.0, -1.0, 7.0));
        t.scale(40.0);
        t.rotate(Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitY()));
        turn = t.matrix();
        mesh = transformed(mesh, turn);
    }
    HanimTemplate hanimTemplate;
    QString error;
    QVERIFY2(HanimTemplate::load(templateId, &hanimTemplate, &error), qPrintable(error));
    PlaceAtOriginOptions options;
    options.scaleToMetres = true;
    const PlaceAtOriginResult r = placeAtOrigin(mesh, hanimTemplate, options);
    QVERIFY2(r.ok, qPrintable(r.error));
    const QString notes = r.notes.join(QLatin1Char('\n'));
    const Asymmetry a = asymmetry(r.rig);
    qInfo("worst asymmetry %.2f mm (%s)", 1000.0 * a.worst, qPrintable(a.joint));
    QVERIFY2(a.worst <= 0.005,
             qPrintable(QStringLiteral("%1 off by %2 m\n%3").arg(a.joint).arg(a.worst).arg(notes)));
    QVERIFY2(std::abs(r.armAngleDegrees[0] - arms) <= 10.0, qPrintable(notes));
    QCOMPARE(r.armAngleDegrees[0], r.armAngleDegrees[1]);

    // The fitted LOA 1 joints are where the figure's own are (the figure is 1.7504 m tall, the
    // template's height, so scaling to metres keeps its size).
    const Eigen::Matrix4d back = r.transform * turn;
    QVERIFY((back.topLeftCorner<3, 3>() - Eigen::Matrix3d::Identity()).norm() < 1e-4);
    const std::vector<Eigen::Vector3d> truth = figure.rig.restWorldPositions();
    const std::vector<Eigen::Vector3d> fitted = r.rig.restWorldPositions();
    for (const char *name : {"l_shoulder", "l_elbow", "l_radiocarpal", "l_hip", "l_knee",
                             "r_shoulder", "r_elbow", "r_radiocarpal", "r_hip", "r_knee"}) {
        const int f = r.rig.indexOf(r.rig.findByHanimName(QString::fromLatin1(name)));
        const int t = figure.rig.indexOf(figure.rig.findByName(QString::fromLatin1(name)));
        QVERIFY(f >= 0 && t >= 0);
        const Eigen::Vector3d expected = (back * truth[t].homogeneous()).head<3>();
        const double off = (fitted[f] - expected).norm();
        QVERIFY2(
            off < 0.04,
            qPrintable(
                QStringLiteral("%1 off by %2 m\n%3").arg(QLatin1String(name)).arg(off).arg(notes)));
    }
}

void TestHanimSymmetry::asymmetricFigureIsNotMirrored()
{
    // The default mannequin stands on H-Anim's centres (its right leg 1–3 cm nearer the
    // midline): it is not mirror-symmetric, so each side is fitted on its own and the right
    // hip stays where the right thigh is.
    const DocumentContent figure = makeSampleHumanoid();
    HanimTemplate loa1;
    QVERIFY(HanimTemplate::load(QStringLiteral("loa1"), &loa1, nullptr));
    const PlaceAtOriginResult r = placeAtOrigin(figure.mesh, loa1);
    QVERIFY(r.ok);
    const QString notes = r.notes.join(QLatin1Char('\n'));
    QVERIFY2(!notes.contains(QStringLiteral("mirror")), qPrintable(notes));
    const std::vector<Eigen::Vector3d> truth = figure.rig.restWorldPositions();
    const std::vector<Eigen::Vector3d> fitted = r.rig.restWorldPositions();
    const int hip = r.rig.indexOf(r.rig.findByName(u"r_hip"));
    const Eigen::Vector3d expected =
        (r.transform * truth[figure.rig.indexOf(figure.rig.findByName(u"r_hip"))].homogeneous())
            .head<3>();
    QVERIFY((fitted[hip] - expected).norm() < 0.02);
}

void TestHanimSymmetry::realHumanoids_data()
{
    QTest::addColumn<QString>("file");
    QTest::newRow("ninja") << "psionic_ninja_commented.ms3d";
    QTest::newRow("zombie") << "psionic_zombie02.ms3d";
    QTest::newRow("dwarf") << "psionic_dwarf_h3dview.ms3d";
    QTest::newRow("woman") << "glscene_Woman4.ms3d";
}

void TestHanimSymmetry::realHumanoids()
{
    QFETCH(QString, file);
    const QString path = QStringLiteral(MARIONETTE_SHARED_DIR "/testdata/ms3d/") + file;
    if (!QFileInfo::exists(path)) {
        if (qEnvironmentVariable("CI") == QLatin1String("true"))
            QFAIL("CI=true but ../shared/testdata/ms3d is missing");
        QSKIP("no ../shared/testdata/ms3d here: real humanoids not measured");
    }
    DocumentContent content;
    IoError error;
    QVERIFY2(FormatRegistry::readFile(path, &content, &error, nullptr),
             qPrintable(error.message()));
    {
        // How symmetric the mesh itself is, placed and scaled to 1.75 m.
        HanimTemplate loa1;
        QVERIFY(HanimTemplate::load(QStringLiteral("loa1"), &loa1, nullptr));
        PlaceAtOriginOptions options;
        options.scaleToMetres = true;
        options.fitJoints = false;
        const PlaceAtOriginResult placed = placeAtOrigin(content.mesh, loa1, options);
        std::vector<Eigen::Vector3f> points;
        for (const auto v : content.mesh.vertices()) {
            const auto p = content.mesh.point(v);
            points.push_back((placed.transform * Eigen::Vector4d(p[0], p[1], p[2], 1.0))
                                 .head<3>()
                                 .cast<float>());
        }
        for (double mm : {3.5, 10.0, 30.0})
            qInfo("%.1f mm: %.1f %% of the vertices have a mirror image", mm,
                  100.0 * findMirrorPlaneX(points, mm / 1000.0).matched);
    }
    for (const char *id : {"loa1", "loa2"}) {
        HanimTemplate hanimTemplate;
        QVERIFY(HanimTemplate::load(QLatin1String(id), &hanimTemplate, nullptr));
        PlaceAtOriginOptions options;
        options.scaleToMetres = true;
        const PlaceAtOriginResult r = placeAtOrigin(content.mesh, hanimTemplate, options);
        QVERIFY2(r.ok, qPrintable(r.error));
        const Asymmetry a = asymmetry(r.rig);
        const bool mirrored = r.notes.join(QLatin1Char('\n')).contains(QStringLiteral("mirror"));
        qInfo("%s: worst asymmetry %.1f mm (%s)%s", id, 1000.0 * a.worst, qPrintable(a.joint),
              mirrored ? ", mirrored" : "");
    }
}

QTEST_GUILESS_MAIN(TestHanimSymmetry)
#include "tst_hanimsymmetry.moc"
