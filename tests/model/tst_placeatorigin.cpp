// "Place at origin (H-Anim)": orientation, scale and floor placement undo arbitrary turns,
// scales and moves of the sample humanoid; fitted joints land inside the body near the true
// centres, in the I-pose and the T-pose; real humanoids from ../shared are placed upright,
// facing +Z, with every joint inside their local cross-section.
#include "model/hanim/hanimtemplate.h"
#include "model/hanim/placeatorigin.h"
#include "model/hanim/samplehumanoid.h"
#include "model/io/ms3dreader.h"
#include "model/meshbuilder.h"
#include "model/meshproperties.h"
#include "tests/skiporfail.h"

#include <Eigen/Geometry>
#include <QFileInfo>
#include <QTest>

#include <cmath>
#include <numbers>
#include <random>

using namespace marionette;

Q_DECLARE_METATYPE(Eigen::Matrix3d)
Q_DECLARE_METATYPE(Eigen::Vector3d)

namespace {

Eigen::Vector3d point(const Mesh &m, OpenMesh::VertexHandle v)
{
    const auto p = m.point(v);
    return Eigen::Vector3d(p[0], p[1], p[2]);
}

Mesh transformed(const Mesh &mesh, const Eigen::Matrix4d &t)
{
    Mesh m = mesh;
    for (const auto v : m.vertices()) {
        const Eigen::Vector3d p = (t * point(m, v).homogeneous()).head<3>();
        m.set_point(v, OpenMesh::Vec3f(float(p.x()), float(p.y()), float(p.z())));
    }
    return m;
}

Eigen::Vector3d apply(const Eigen::Matrix4d &t, const Eigen::Vector3d &p)
{
    return (t * p.homogeneous()).head<3>();
}

/// Generalised winding number (solid angles): > 0.5 inside a closed outward mesh.
double windingNumber(const Mesh &m, const Eigen::Vector3d &p)
{
    double total = 0.0;
    for (const auto f : m.faces()) {
        Eigen::Vector3d c[3];
        int k = 0;
        for (const auto v : m.fv_range(f))
            c[k++] = point(m, v) - p;
        const double la = c[0].norm(), lb = c[1].norm(), lc = c[2].norm();
        const double num = c[0].dot(c[1].cross(c[2]));
        const double den =
            la * lb * lc + c[0].dot(c[1]) * lc + c[0].dot(c[2]) * lb + c[1].dot(c[2]) * la;
        total += 2.0 * std::atan2(num, den);
    }
    return total / (4.0 * std::numbers::pi);
}

/// Independent check of "inside the mesh's local slice": the horizontal cross-section through
/// p, and the parity of its crossings along ±X and ±Z (a majority of the four, so one hole in
/// a low-poly or open mesh does not decide).
bool insideHorizontalSlice(const Mesh &m, const Eigen::Vector3d &p)
{
    std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> segments, oriented; // (x, z)
    for (const auto f : m.faces()) {
        Eigen::Vector3d c[3];
        int k = 0;
        for (const auto v : m.fv_range(f))
            c[k++] = point(m, v);
        Eigen::Vector2d ends[2];
        int n = 0;
        for (int e = 0; e < 3 && n < 2; ++e) {
            const Eigen::Vector3d &a = c[e], &b = c[(e + 1) % 3];
            if ((a.y() >= p.y()) == (b.y() >= p.y()))
                continue;
            const double t = (p.y() - a.y()) / (b.y() - a.y());
            const Eigen::Vector3d q = a + t * (b - a);
            ends[n++] = Eigen::Vector2d(q.x(), q.z());
        }
        if (n != 2)
            continue;
        segments.emplace_back(ends[0], ends[1]);
        // Outline direction up × normal, in (x, z): loops turn one way around every solid.
        const Eigen::Vector3d normal = (c[1] - c[0]).cross(c[2] - c[0]);
        const Eigen::Vector2d along(normal.z(), -normal.x());
        if ((ends[1] - ends[0]).dot(along) >= 0)
            oriented.emplace_back(ends[0], ends[1]);
        else
            oriented.emplace_back(ends[1], ends[0]);
    }
    const Eigen::Vector2d q(p.x(), p.z());
    // Overlapping pieces (a hand pushed into a forearm) make the parity even inside both; the
    // winding of the outline, oriented by the faces' normals, still sees them.
    int winding = 0;
    for (const auto &[a, b] : oriented) {
        if ((a.y() > q.y()) == (b.y() > q.y()))
            continue;
        const double x = a.x() + (q.y() - a.y()) / (b.y() - a.y()) * (b.x() - a.x());
        if (x > q.x())
            winding += b.y() < a.y() ? 1 : -1;
    }
    if (winding != 0)
        return true;
    int votes = 0;
    for (int axis = 0; axis < 2; ++axis) {
        for (double sign : {1.0, -1.0}) {
            int crossings = 0;
            const int other = 1 - axis;
            for (const auto &[a, b] : segments) {
                if ((a[other] > q[other]) == (b[other] > q[other]))
                    continue;
                const double x =
                    a[axis] + (q[other] - a[other]) / (b[other] - a[other]) * (b[axis] - a[axis]);
                if (sign * (x - q[axis]) > 0)
                    ++crossings;
            }
            votes += crossings % 2;
        }
    }
    return votes >= 3;
}

/// The mannequin posed with linear blend skinning (rest → posed joint matrices).
Mesh posed(const DocumentContent &content, const Rig &rig)
{
    const std::vector<Eigen::Matrix4d> rest = rig.restWorldMatrices();
    const std::vector<Eigen::Matrix4d> pose = rig.posedWorldMatrices();
    Mesh m = content.mesh;
    const auto weights = meshprops::weights(content.mesh);
    for (const auto v : m.vertices()) {
        const SkinInfluences &w = weights[v.idx()];
        Eigen::Vector3d sum = Eigen::Vector3d::Zero();
        for (int i = 0; i < w.count(); ++i) {
            const int j = rig.indexOf(w.joints[i]);
            sum += w.weights[i] * apply(pose[j] * rest[j].inverse(), point(m, v));
        }
        m.set_point(v, OpenMesh::Vec3f(float(sum.x()), float(sum.y()), float(sum.z())));
    }
    return m;
}

Eigen::Matrix4d affine(const Eigen::Vector3d &translation, double scale, const Eigen::Matrix3d &r)
{
    Eigen::Matrix4d t = Eigen::Matrix4d::Identity();
    t.topLeftCorner<3, 3>() = scale * r;
    t.topRightCorner<3, 1>() = translation;
    return t;
}

Eigen::Matrix3d turn(double degrees, const Eigen::Vector3d &axis)
{
    return Eigen::AngleAxisd(degrees / 180.0 * std::numbers::pi, axis).toRotationMatrix();
}

} // namespace

class TestPlaceAtOrigin : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void initTestCase();
    void placesTheMannequin();
    void undoesTurnsScalesAndMoves_data();
    void undoesTurnsScalesAndMoves();
    void fitsATPose();
    void keepsScaleWhenAsked();
    void refusesEmptyMeshes();
    void realHumanoids_data();
    void realHumanoids();

private:
    DocumentContent m_mannequin;
    HanimTemplate m_loa1;
    PlaceAtOriginResult m_reference;
};

void TestPlaceAtOrigin::initTestCase()
{
    QString error;
    QVERIFY2(HanimTemplate::load(QStringLiteral("loa1"), &m_loa1, &error), qPrintable(error));
    m_mannequin = makeSampleHumanoid();
    QVERIFY(m_mannequin.mesh.n_faces() > 0);
    PlaceAtOriginOptions options;
    options.scaleToMetres = true;
    m_reference = placeAtOrigin(m_mannequin.mesh, m_loa1, options);
    QVERIFY2(m_reference.ok, qPrintable(m_reference.error));
}

void TestPlaceAtOrigin::placesTheMannequin()
{
    // Already in the H-Anim frame: no turn, no scale, only the small shift that centres it
    // between its feet (the H-Anim data's own origin is a little off the feet's middle).
    const Eigen::Matrix4d &m = m_reference.transform;
    QVERIFY2(
        ((m.topLeftCorner<3, 3>() / m_reference.scale - Eigen::Matrix3d::Identity()).norm() < 1e-9),
        qPrintable(QStringLiteral("%1 %2 %3 / %4 %5 %6 / %7 %8 %9")
                       .arg(m(0, 0))
                       .arg(m(0, 1))
                       .arg(m(0, 2))
                       .arg(m(1, 0))
                       .arg(m(1, 1))
                       .arg(m(1, 2))
                       .arg(m(2, 0))
                       .arg(m(2, 1))
                       .arg(m(2, 2))));
    QVERIFY(std::abs(m_reference.scale - 1.0) < 1e-6);
    QVERIFY((m.topRightCorner<3, 1>().norm() < 0.03));
    QVERIFY(std::abs(m(1, 3)) < 1e-6);
    QVERIFY(m_reference.frontFromFeet);
    QVERIFY((m_reference.meshUp - Eigen::Vector3d::UnitY()).norm() < 1e-12);
    QVERIFY((m_reference.meshFront - Eigen::Vector3d::UnitZ()).norm() < 1e-12);
    QCOMPARE(m_reference.rig.jointCount(), 18);
}

void TestPlaceAtOrigin::undoesTurnsScalesAndMoves_data()
{
    QTest::addColumn<Eigen::Matrix3d>("rotation");
    QTest::addColumn<int>("seed");
    QTest::newRow("no turn") << Eigen::Matrix3d(Eigen::Matrix3d::Identity()) << 1;
    QTest::newRow("90 about Y") << turn(90, Eigen::Vector3d::UnitY()) << 2;
    QTest::newRow("180 about Y") << turn(180, Eigen::Vector3d::UnitY()) << 3;
    QTest::newRow("270 about Y") << turn(270, Eigen::Vector3d::UnitY()) << 4;
    QTest::newRow("Z-up (90 about X)") << turn(90, Eigen::Vector3d::UnitX()) << 5;
    QTest::newRow("Z-up, turned 90 about Z")
        << Eigen::Matrix3d(turn(90, Eigen::Vector3d::UnitZ()) * turn(90, Eigen::Vector3d::UnitX()))
        << 6;
    QTest::newRow("upside down") << turn(180, Eigen::Vector3d::UnitX()) << 7;
}

void TestPlaceAtOrigin::undoesTurnsScalesAndMoves()
{
    QFETCH(Eigen::Matrix3d, rotation);
    QFETCH(int, seed);
    std::mt19937 rng(seed);
    const double scale = std::pow(10.0, std::uniform_real_distribution<double>(-2.0, 2.0)(rng));
    std::uniform_real_distribution<double> offset(-50.0, 50.0);
    const Eigen::Vector3d translation(offset(rng), offset(rng), offset(rng));
    const Eigen::Matrix4d t = affine(translation * scale, scale, rotation);
    const Mesh moved = transformed(m_mannequin.mesh, t);

    PlaceAtOriginOptions options;
    options.scaleToMetres = true;
    const PlaceAtOriginResult r = placeAtOrigin(moved, m_loa1, options);
    QVERIFY2(r.ok, qPrintable(r.error));
    // Back to where the unmoved mannequin goes: same turn (so it faces +Z, +Y up), metres.
    const Eigen::Matrix4d back = r.transform * t;
    QVERIFY2(
        ((back.topLeftCorner<3, 3>() - m_reference.transform.topLeftCorner<3, 3>()).norm() < 1e-5),
        qPrintable(r.notes.join(QLatin1Char('\n'))));
    QVERIFY(((back.topRightCorner<3, 1>() - m_reference.transform.topRightCorner<3, 1>()).norm() <
             0.001));
    QVERIFY(std::abs(r.scale * scale - 1.0) < 1e-5);

    const Mesh placed = transformed(moved, r.transform);
    Eigen::AlignedBox3d box;
    for (const auto v : placed.vertices())
        box.extend(point(placed, v));
    QVERIFY2(std::abs(box.min().y()) < 0.001, "feet on y = 0");
    QVERIFY(std::abs(box.sizes().y() - m_loa1.height) < 1e-4);
    QVERIFY(std::abs(r.height - m_loa1.height) < 1e-6);

    // Fitted joints: inside the body, near the true centres (the toe joints, which H-Anim puts
    // on the floor, are lifted into the middle of the foot by design).
    const std::vector<Eigen::Vector3d> fitted = r.rig.restWorldPositions();
    for (const HanimTemplateJoint &j : m_loa1.joints) {
        const int i = r.rig.indexOf(r.rig.findByHanimName(j.name));
        QVERIFY(i >= 0);
        const double w = windingNumber(placed, fitted[i]);
        QVERIFY2(w > 0.5, qPrintable(QStringLiteral("%1 outside (winding %2)").arg(j.name).arg(w)));
        const double error = (fitted[i] - apply(back, j.center)).norm();
        const double tolerance = j.center.y() < 0.001 ? 0.05 : 0.02;
        QVERIFY2(error < tolerance,
                 qPrintable(QStringLiteral("%1 off by %2 m").arg(j.name).arg(error)));
    }
}

void TestPlaceAtOrigin::fitsATPose()
{
    // Pose the mannequin's arms horizontal (shoulder abduction 90°: +Z on the left, −Z on the
    // right, rom_defaults' signs), skin it, turn it, and let the fit find the arms.
    Rig rig = m_mannequin.rig;
    for (const char *name : {"l_shoulder", "r_shoulder"}) {
        RigJoint j = *rig.joint(rig.findByName(QString::fromLatin1(name)));
        j.pose = Eigen::Vector3d(0, 0, (name[0] == 'l' ? 1 : -1) * std::numbers::pi / 2);
        QVERIFY(rig.setJoint(j));
    }
    const Mesh tPose = posed(m_mannequin, rig);
    const std::vector<Eigen::Matrix4d> world = rig.posedWorldMatrices();
    const Eigen::Matrix4d t =
        affine(Eigen::Vector3d(4, 1, -2), 3.0, turn(90, Eigen::Vector3d::UnitY()));
    PlaceAtOriginOptions options;
    options.scaleToMetres = true;
    const PlaceAtOriginResult r = placeAtOrigin(transformed(tPose, t), m_loa1, options);
    QVERIFY2(r.ok, qPrintable(r.error));
    QVERIFY2(std::abs(r.armAngleDegrees[0] - 90.0) <= 10.0 &&
                 std::abs(r.armAngleDegrees[1] - 90.0) <= 10.0,
             qPrintable(r.notes.join(QLatin1Char('\n'))));
    const Eigen::Matrix4d back = r.transform * t;
    QVERIFY(((back.topLeftCorner<3, 3>() - Eigen::Matrix3d::Identity()).norm() < 1e-5));
    const Mesh placed = transformed(tPose, back);
    const std::vector<Eigen::Vector3d> fitted = r.rig.restWorldPositions();
    for (const char *name :
         {"l_shoulder", "l_elbow", "l_radiocarpal", "r_shoulder", "r_elbow", "r_radiocarpal"}) {
        const int i = r.rig.indexOf(r.rig.findByName(QString::fromLatin1(name)));
        const Eigen::Vector3d truth = apply(
            back,
            world[rig.indexOf(rig.findByName(QString::fromLatin1(name)))].topRightCorner<3, 1>());
        const double error = (fitted[i] - truth).norm();
        QVERIFY2(error < 0.03,
                 qPrintable(QStringLiteral("%1 off by %2 m").arg(QLatin1String(name)).arg(error)));
        QVERIFY2(windingNumber(placed, fitted[i]) > 0.5, name);
    }
}

void TestPlaceAtOrigin::keepsScaleWhenAsked()
{
    const double scale = 25.0;
    const Mesh big = transformed(
        m_mannequin.mesh, affine(Eigen::Vector3d(1, 2, 3), scale, Eigen::Matrix3d::Identity()));
    PlaceAtOriginOptions options; // scaleToMetres false: model units stay
    PlaceAtOriginResult r = placeAtOrigin(big, m_loa1, options);
    QVERIFY(r.ok);
    QCOMPARE(r.scale, 1.0);
    QVERIFY(std::abs(r.height - scale * m_loa1.height) < 1e-3);
    // The template is scaled to the mesh: the skull base sits at the mesh's skull base.
    const int i = r.rig.indexOf(r.rig.findByName(u"skullbase"));
    QVERIFY(std::abs(r.rig.restWorldPositions()[i].y() - scale * 1.6209) < 0.01 * scale);

    options.fitJoints = false;
    options.scaleToMetres = true;
    options.targetHeightMetres = 1.80;
    r = placeAtOrigin(big, m_loa1, options);
    QVERIFY(std::abs(r.height - 1.80) < 1e-6);
    // Without fitting, the rig is the template scaled to the height, nothing else.
    const std::vector<Eigen::Vector3d> w = r.rig.restWorldPositions();
    for (const HanimTemplateJoint &j : m_loa1.joints) {
        const int k = r.rig.indexOf(r.rig.findByName(j.name));
        QVERIFY((w[k] - j.center * (1.80 / m_loa1.height)).norm() < 1e-9);
    }
}

void TestPlaceAtOrigin::refusesEmptyMeshes()
{
    const PlaceAtOriginResult r = placeAtOrigin(Mesh(), m_loa1);
    QVERIFY(!r.ok);
    QVERIFY(!r.error.isEmpty());
    MeshBuilder flat;
    for (int i = 0; i < 3; ++i)
        flat.addVertex(OpenMesh::Vec3f(0, 0, 0));
    flat.addTriangle(0, 1, 2);
    QVERIFY(!placeAtOrigin(flat.finish(), m_loa1).ok);
}

void TestPlaceAtOrigin::realHumanoids_data()
{
    QTest::addColumn<QString>("file");
    QTest::addColumn<Eigen::Vector3d>("front");
    QTest::addColumn<double>("armAngle");
    // Fronts and poses checked by eye on renders of the files (docs/hanim.md): the ninja and the
    // zombie stand with hanging arms, the woman in a T-pose with spread legs.
    QTest::newRow("ninja") << "psionic_ninja_commented.ms3d" << Eigen::Vector3d(0, 0, -1) << 0.0;
    QTest::newRow("zombie") << "psionic_zombie02.ms3d" << Eigen::Vector3d(0, 0, 1) << 0.0;
    QTest::newRow("woman") << "glscene_Woman4.ms3d" << Eigen::Vector3d(0, 0, 1) << 90.0;
}

void TestPlaceAtOrigin::realHumanoids()
{
    QFETCH(QString, file);
    QFETCH(Eigen::Vector3d, front);
    QFETCH(double, armAngle);
    const QString path = QStringLiteral(MARIONETTE_SHARED_DIR "/testdata/ms3d/") + file;
    if (!QFileInfo::exists(path))
        MARIONETTE_SKIP("no ../shared/testdata/ms3d here: real humanoids not tested");
    Ms3dFile ms3d;
    IoError error;
    QVERIFY(readMs3dFile(path, &ms3d, &error, nullptr));
    MeshBuilder builder;
    for (const Ms3dVertex &v : ms3d.vertices)
        builder.addVertex(OpenMesh::Vec3f(v.position[0], v.position[1], v.position[2]));
    for (const Ms3dTriangle &t : ms3d.triangles)
        builder.addTriangle(t.vertexIndices[0], t.vertexIndices[1], t.vertexIndices[2]);
    const Mesh mesh = builder.finish();

    PlaceAtOriginOptions options;
    options.scaleToMetres = true;
    const PlaceAtOriginResult r = placeAtOrigin(mesh, m_loa1, options);
    QVERIFY2(r.ok, qPrintable(r.error));
    const QString notes = r.notes.join(QLatin1Char('\n'));
    QVERIFY2((r.meshUp - Eigen::Vector3d::UnitY()).norm() < 1e-9, qPrintable(notes));
    QVERIFY2((r.meshFront - front).norm() < 1e-9, qPrintable(notes));
    QVERIFY(r.frontFromFeet);
    QVERIFY2(std::abs(r.armAngleDegrees[0] - armAngle) <= 15.0, qPrintable(notes));
    QVERIFY2(std::abs(r.armAngleDegrees[1] - armAngle) <= 15.0, qPrintable(notes));

    const Mesh placed = transformed(mesh, r.transform);
    Eigen::AlignedBox3d box;
    for (const auto v : placed.vertices())
        box.extend(point(placed, v));
    QVERIFY(std::abs(box.min().y()) < 0.001);
    QVERIFY(std::abs(box.sizes().y() - m_loa1.height) < 1e-4);
    // Every fitted joint is inside its horizontal slice of the mesh, except at most one that the
    // fit itself reports as not found (the zombie's bent right forearm ends in a low-poly hand
    // the wrist fit misses; docs/hanim.md lists this limit).
    const std::vector<Eigen::Vector3d> fitted = r.rig.restWorldPositions();
    int reported = 0;
    for (int i = 0; i < r.rig.jointCount(); ++i) {
        if (insideHorizontalSlice(placed, fitted[i]))
            continue;
        const QString name = r.rig.joints()[i].name;
        QVERIFY2(notes.contains(name + QStringLiteral(": no limb found")),
                 qPrintable(QStringLiteral("%1 at (%2, %3, %4)\n%5")
                                .arg(name)
                                .arg(fitted[i].x())
                                .arg(fitted[i].y())
                                .arg(fitted[i].z())
                                .arg(notes)));
        ++reported;
    }
    QVERIFY(reported <= 1);
}

QTEST_GUILESS_MAIN(TestPlaceAtOrigin)
#include "tst_placeatorigin.moc"
