// marionette-cli rig: the built-in mannequin, turned and scaled, is put back in the H-Anim frame
// and the template fitted to it: the output's joints sit at the template's H-Anim centres, its
// feet on y = 0; joint counts per template; the summary's transform is the one applied; usage
// and input errors.

#include "clitestutil.h"

#include "model/documentcontent.h"
#include "model/hanim/hanimtemplate.h"
#include "model/hanim/samplehumanoid.h"
#include "model/io/formatregistry.h"

#include <Eigen/Geometry>
#include <QTemporaryDir>

#include <numbers>

using namespace marionette;

namespace {

/// Every vertex of `mesh` moved by the similarity `t` (normals are irrelevant to the test).
void transform(Mesh &mesh, const Eigen::Matrix4d &t)
{
    for (const auto v : mesh.vertices()) {
        const auto p = mesh.point(v);
        const Eigen::Vector3d q = (t * Eigen::Vector4d(p[0], p[1], p[2], 1.0)).head<3>();
        mesh.set_point(v, OpenMesh::Vec3f(float(q.x()), float(q.y()), float(q.z())));
    }
}

double minY(const Mesh &mesh)
{
    double y = 1e300;
    for (const auto v : mesh.vertices())
        y = std::min(y, double(mesh.point(v)[1]));
    return y;
}

double maxY(const Mesh &mesh)
{
    double y = -1e300;
    for (const auto v : mesh.vertices())
        y = std::max(y, double(mesh.point(v)[1]));
    return y;
}

} // namespace

class TestCliRig : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    QDir dir() const { return QDir(m_dir.path()); }
    QString m_turned; ///< the mannequin turned 90° about Y, scaled ×2, moved, as an OBJ
    Eigen::Matrix4d m_turn = Eigen::Matrix4d::Identity();

    DocumentContent readBack(const QString &path)
    {
        DocumentContent content;
        IoError error;
        if (!FormatRegistry::readFile(path, &content, &error, nullptr))
            qWarning() << error.message();
        return content;
    }

private slots:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        QVERIFY2(QFile::exists(clitest::binary()), qPrintable(clitest::binary()));
        DocumentContent mannequin = makeSampleHumanoid();
        QVERIFY(mannequin.mesh.n_faces() > 0);
        Eigen::Affine3d turn = Eigen::Affine3d::Identity();
        turn.translate(Eigen::Vector3d(3.0, -1.0, 7.0));
        turn.scale(2.0);
        turn.rotate(Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitY()));
        m_turn = turn.matrix();
        transform(mannequin.mesh, m_turn);
        m_turned = dir().filePath("turned.obj");
        IoError error;
        QVERIFY2(FormatRegistry::writeFile(m_turned, mannequin, {}, &error, nullptr),
                 qPrintable(error.message()));
    }

    void fitsLoa1AtTheHanimCentres()
    {
        const QString out = dir().filePath("rigged.ms3d");
        const clitest::Result r =
            clitest::run({"rig", m_turned, out, "--template", "loa1", "--scale-to-metres"});
        QCOMPARE(r.exitCode, 0);
        const QJsonObject o = r.json();
        QCOMPARE(o["template"].toString(), QStringLiteral("loa1"));
        QCOMPARE(o["joints"].toInt(), 18);
        QVERIFY(std::abs(o["scale"].toDouble() - 0.5) < 1e-3); // undoes the ×2
        QVERIFY(o["notes"].isArray());

        HanimTemplate loa1;
        QVERIFY(HanimTemplate::load("loa1", &loa1, nullptr));
        // The summary's transform undoes the test's turn: T·turn is the identity.
        const std::vector<double> t = clitest::numbers(o["transform"]);
        QCOMPARE(int(t.size()), 16);
        Eigen::Matrix4d applied;
        for (int i = 0; i < 16; ++i)
            applied(i / 4, i % 4) = t[i];
        const Eigen::Matrix4d back = applied * m_turn;
        QVERIFY2((back.topLeftCorner<3, 3>() - Eigen::Matrix3d::Identity()).norm() < 1e-3,
                 "the rotation and scale are not undone");
        // The origin goes between the feet, and the mannequin's right foot stands 1.5 cm
        // closer to the midline than its left (H-Anim's asymmetric default centres).
        QVERIFY2(back.col(3).head<3>().norm() < 0.025,
                 qPrintable(QStringLiteral("the translation is not undone: %1 %2 %3")
                                .arg(back(0, 3))
                                .arg(back(1, 3))
                                .arg(back(2, 3))));

        const DocumentContent rigged = readBack(out);
        QCOMPARE(rigged.rig.jointCount(), 18);
        QCOMPARE(rigged.hanimTemplate, QStringLiteral("loa1"));
        QVERIFY(rigged.inHanimFrame);
        QVERIFY2(std::abs(minY(rigged.mesh)) < 1e-4, "feet not on y = 0");
        QVERIFY(std::abs(maxY(rigged.mesh) - loa1.height) < 1e-3);
        const std::vector<Eigen::Vector3d> world = rigged.rig.restWorldPositions();
        for (const HanimTemplateJoint &j : loa1.joints) {
            const JointId id = rigged.rig.findByHanimName(j.name);
            QVERIFY2(id.isValid(), qPrintable(j.name));
            const double error = (world[rigged.rig.indexOf(id)] - j.center).norm();
            // The fitter lifts the toe joints (on the floor in H-Anim) into the foot: 5 cm.
            const double tolerance = j.center.y() < 0.001 ? 0.05 : 0.02;
            QVERIFY2(error < tolerance,
                     qPrintable(QStringLiteral("%1 is %2 m off").arg(j.name).arg(error)));
        }
        // The limits came along and fk reads the rig back from the .ms3d.
        const clitest::Result fk = clitest::run({"fk", "--skeleton", out});
        QCOMPARE(fk.exitCode, 0);
        const QJsonArray joints = fk.json()["joints"].toArray();
        QCOMPARE(joints.size(), 18);
        for (const QJsonValue &j : joints) {
            const JointId id = rigged.rig.findByName(j.toObject()["name"].toString());
            QVERIFY(id.isValid());
            const std::vector<double> m = clitest::numbers(j.toObject()["world"]);
            const Eigen::Vector3d p = world[rigged.rig.indexOf(id)];
            QVERIFY(std::abs(m[3] - p.x()) + std::abs(m[7] - p.y()) + std::abs(m[11] - p.z()) <
                    1e-9);
        }
        const clitest::Result info = clitest::run({"info", out, "--json"});
        const QJsonObject block = info.json()["marionette"].toObject();
        QCOMPARE(block["template"].toString(), QStringLiteral("loa1"));
        QCOMPARE(block["joints"].toInt(), 18);
        QVERIFY(block["joints_with_limits"].toInt() > 0);
    }

    void jointCountPerTemplate_data()
    {
        QTest::addColumn<QString>("id");
        QTest::addColumn<int>("joints");
        QTest::newRow("loa1") << "loa1" << 18;
        QTest::newRow("loa2") << "loa2" << 71;
        QTest::newRow("loa3") << "loa3" << 94;
        QTest::newRow("paper14") << "paper14" << 14;
    }

    void jointCountPerTemplate()
    {
        QFETCH(QString, id);
        QFETCH(int, joints);
        const QString out = dir().filePath(id + ".ms3d");
        const clitest::Result r = clitest::run({"rig", m_turned, out, "--template", id});
        QCOMPARE(r.exitCode, 0);
        QCOMPARE(r.json()["joints"].toInt(), joints);
        const DocumentContent rigged = readBack(out);
        QCOMPARE(rigged.rig.jointCount(), joints);
        // Every template joint is there by its H-Anim 2.0 name (MS3D joint names hold 31
        // characters; HanimTemplate::toRig() names longer ones after H-Anim 1.1).
        HanimTemplate t;
        QVERIFY(HanimTemplate::load(id, &t, nullptr));
        for (const HanimTemplateJoint &j : t.joints)
            QVERIFY2(rigged.rig.findByHanimName(j.name).isValid(), qPrintable(j.name));
        // Not scaled: the figure keeps its (doubled) height, feet on the floor.
        QVERIFY(std::abs(r.json()["scale"].toDouble() - 1.0) < 1e-12);
        QVERIFY(std::abs(minY(rigged.mesh)) < 1e-4);
        QVERIFY(std::abs(maxY(rigged.mesh) - 2 * t.height) < 2e-3);
    }

    void meshFormatGetsThePlacedMeshOnly()
    {
        const QString out = dir().filePath("placed.obj");
        const clitest::Result r =
            clitest::run({"rig", m_turned, out, "--template", "paper14", "--height", "1.2"});
        QCOMPARE(r.exitCode, 0);
        QVERIFY2(r.errorLine().startsWith("marionette-cli: warning: " + out + ": "),
                 r.err.constData());
        QVERIFY(r.errorLine().contains("rig (14 joints)"));
        const DocumentContent placed = readBack(out);
        QVERIFY(placed.rig.isEmpty());
        QVERIFY(std::abs(minY(placed.mesh)) < 1e-4);
        QVERIFY(std::abs(maxY(placed.mesh) - 1.2) < 1e-3);
        // Vertex order is kept, so the summary's transform maps input vertices onto output ones.
        const std::vector<double> t = clitest::numbers(r.json()["transform"]);
        Eigen::Matrix4d applied;
        for (int i = 0; i < 16; ++i)
            applied(i / 4, i % 4) = t[i];
        const DocumentContent in = readBack(m_turned);
        QCOMPARE(placed.mesh.n_vertices(), in.mesh.n_vertices());
        for (int v = 0; v < int(in.mesh.n_vertices()); v += 997) {
            const auto p = in.mesh.point(Mesh::VertexHandle(v));
            const auto q = placed.mesh.point(Mesh::VertexHandle(v));
            const Eigen::Vector3d expected =
                (applied * Eigen::Vector4d(p[0], p[1], p[2], 1.0)).head<3>();
            QVERIFY((expected - Eigen::Vector3d(q[0], q[1], q[2])).norm() < 1e-5);
        }
    }

    void errors()
    {
        const clitest::Result unknown =
            clitest::run({"rig", m_turned, dir().filePath("x.ms3d"), "--template", "loa9"});
        QCOMPARE(unknown.exitCode, 2); // an unknown option value is bad usage
        QVERIFY(unknown.err.contains("loa9"));
        QVERIFY(!QFile::exists(dir().filePath("x.ms3d")));
        QCOMPARE(clitest::run({"rig", m_turned, dir().filePath("x.ms3d")}).exitCode, 2);
        QCOMPARE(clitest::run({"rig", m_turned, "--template", "loa1"}).exitCode, 2);
        QCOMPARE(clitest::run({"rig", m_turned, dir().filePath("x.ms3d"), "--template", "loa1",
                               "--height", "-3"})
                     .exitCode,
                 2);
        const QString missing = dir().filePath("missing.obj");
        const clitest::Result r =
            clitest::run({"rig", missing, dir().filePath("x.ms3d"), "--template", "loa1"});
        QCOMPARE(r.exitCode, 1);
        QCOMPARE(r.errorLine(), "marionette-cli: " + missing + ": no such file");
        // A file with no triangles cannot be placed.
        const QString empty = clitest::write(dir(), "points.obj", QByteArray("v 0 0 0\n"));
        const clitest::Result e =
            clitest::run({"rig", empty, dir().filePath("y.ms3d"), "--template", "loa1"});
        QCOMPARE(e.exitCode, 1);
        QVERIFY(e.errorLine().startsWith("marionette-cli: " + empty + ": "));
    }
};

QTEST_GUILESS_MAIN(TestCliRig)
#include "tst_cli_rig.moc"
