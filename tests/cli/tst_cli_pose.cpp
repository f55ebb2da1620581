// marionette-cli pose (and fk --skeleton FILE.ms3d) on a two-joint rigged mesh generated here:
// bending the child 90° moves its vertices where a hand computation of
// W = T(offset)·R(rest)·R(pose) and linear blend skinning puts them; --clamp honours the
// Marionette block's limits and lists the clamped joints; the rest pose gives the input mesh
// back; unknown joints and bad usage fail with the documented exits.

#include "clitestmodels.h"
#include "clitestutil.h"

#include <QTemporaryDir>

#include <array>
#include <cmath>

namespace {

using Point = std::array<double, 3>;

/// The two-joint model's vertices (clitestmodels.h) in file order.
const Point kRest[6] = {{0, 0, 0}, {1, 0, 0}, {0, 2, 0}, {1, 1, 0}, {0, 1, 1}, {1, 1, 1}};

/// Where they go when b (at (0, 1, 0), rest rotation Rz(90°)) is posed by Rx(θ), by hand:
/// a vertex p on b has local coordinates l = Rz(-90°)·(p − (0, 1, 0)) and goes to
/// (0, 1, 0) + Rz(90°)·Rx(θ)·l. With Rz(90°)(x, y, z) = (−y, x, z) and
/// Rx(θ)(x, y, z) = (x, y·c − z·s, y·s + z·c), c = cos θ, s = sin θ:
///   v2 (0, 2, 0): l = (1, 0, 0)  → (0, 2, 0) for any θ (it lies on b's X axis);
///   v3 (1, 1, 0): l = (0, −1, 0) → (c, 1, −s);
///   v4 (0, 1, 1): l = (0, 0, 1)  → (s, 1, c);
///   v5 (1, 1, 1): half on a (stays), half on b: l = (0, −1, 1) → (c + s, 1, c − s), so the
///   blend is ((1 + c + s) / 2, 1, (1 + c − s) / 2).
/// (Were the pose applied before the rest rotation, v3 would stay at (1, 1, 0).)
std::array<Point, 6> bent(double degrees)
{
    const double t = degrees * 3.14159265358979323846 / 180.0;
    const double c = std::cos(t), s = std::sin(t);
    return {{{0, 0, 0},
             {1, 0, 0},
             {0, 2, 0},
             {c, 1, -s},
             {s, 1, c},
             {(1 + c + s) / 2, 1, (1 + c - s) / 2}}};
}

double maxError(const std::vector<std::array<double, 3>> &got, const Point *expected)
{
    if (got.size() != 6)
        return 1e300;
    double e = 0;
    for (int v = 0; v < 6; ++v)
        for (int k = 0; k < 3; ++k)
            e = std::max(e, std::abs(got[v][k] - expected[v][k]));
    return e;
}

QJsonObject pose(const QJsonObject &angles)
{
    return QJsonObject{{"angles_deg", angles}};
}

} // namespace

class TestCliPose : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    QDir dir() const { return QDir(m_dir.path()); }
    QString m_model;        ///< no limits
    QString m_limitedModel; ///< b limited to x ∈ [-45°, 45°] by the Marionette block

private slots:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        QVERIFY2(QFile::exists(clitest::binary()), qPrintable(clitest::binary()));
        m_model = clitest::writeModel(dir(), "arm.ms3d", clitest::twoJointModel(false));
        m_limitedModel = clitest::writeModel(dir(), "limited.ms3d", clitest::twoJointModel(true));
        QVERIFY(!m_model.isEmpty() && !m_limitedModel.isEmpty());
    }

    void bendChildMatchesHandComputation_data()
    {
        QTest::addColumn<double>("degrees");
        QTest::addColumn<QString>("extension");
        QTest::newRow("90 obj") << 90.0 << "obj";
        QTest::newRow("30 obj") << 30.0 << "obj";
        QTest::newRow("90 ply") << 90.0 << "ply";
    }

    void bendChildMatchesHandComputation()
    {
        QFETCH(double, degrees);
        QFETCH(QString, extension);
        const QString posePath =
            clitest::write(dir(), "bend.json", pose({{"b", QJsonArray{degrees, 0, 0}}}));
        const QString out = dir().filePath("bent." + extension);
        const clitest::Result r = clitest::run({"pose", m_model, out, "--pose", posePath});
        QCOMPARE(r.exitCode, 0);
        QVERIFY2(r.err.isEmpty(), r.err.constData());
        const QJsonObject o = r.json();
        QCOMPARE(o["vertices"].toInt(), 6);
        QCOMPARE(o["joints"].toInt(), 2);
        QCOMPARE(o["clamped"].toArray(), QJsonArray());
        const std::array<Point, 6> expected = bent(degrees);
        std::vector<std::array<double, 3>> got;
        if (extension == QLatin1String("obj")) {
            got = clitest::objVertices(out);
            QCOMPARE(clitest::objFaceCount(out), 4);
        } else {
            // PLY is binary: read it back through `convert` to OBJ.
            const QString obj = dir().filePath("bent-ply.obj");
            QCOMPARE(clitest::run({"convert", out, obj}).exitCode, 0);
            got = clitest::objVertices(obj);
        }
        const double error = maxError(got, expected.data());
        QVERIFY2(error < 1e-6, qPrintable(QString::number(error)));
    }

    void restPoseReproducesTheInput()
    {
        const QString posePath = clitest::write(dir(), "rest.json", pose({}));
        const QString out = dir().filePath("rest.obj");
        QCOMPARE(clitest::run({"pose", m_model, out, "--pose", posePath}).exitCode, 0);
        QVERIFY(maxError(clitest::objVertices(out), kRest) < 1e-6);
        // Also with the ball joint's other angles at zero and the root named explicitly.
        const QString zero = clitest::write(
            dir(), "zero.json", pose({{"a", QJsonArray{0, 0, 0}}, {"b", QJsonArray{0, 0, 0}}}));
        QCOMPARE(clitest::run({"pose", m_model, out, "--pose", zero}).exitCode, 0);
        QVERIFY(maxError(clitest::objVertices(out), kRest) < 1e-6);
    }

    void clampUsesTheJointLimits()
    {
        const QString posePath =
            clitest::write(dir(), "far.json", pose({{"b", QJsonArray{90, 0, 0}}}));
        const QString out = dir().filePath("clamped.obj");
        const clitest::Result r =
            clitest::run({"pose", m_limitedModel, out, "--pose", posePath, "--clamp"});
        QCOMPARE(r.exitCode, 0);
        QCOMPARE(r.json()["clamped"].toArray(), QJsonArray({"b"}));
        QVERIFY(maxError(clitest::objVertices(out), bent(45).data()) < 1e-6);
        // Without --clamp the limits are not applied.
        const clitest::Result free =
            clitest::run({"pose", m_limitedModel, out, "--pose", posePath});
        QCOMPARE(free.exitCode, 0);
        QCOMPARE(free.json()["clamped"].toArray(), QJsonArray());
        QVERIFY(maxError(clitest::objVertices(out), bent(90).data()) < 1e-6);
        // Within the limits nothing is listed.
        const QString inside =
            clitest::write(dir(), "inside.json", pose({{"b", QJsonArray{30, 0, 0}}}));
        const clitest::Result in =
            clitest::run({"pose", m_limitedModel, out, "--pose", inside, "--clamp"});
        QCOMPARE(in.json()["clamped"].toArray(), QJsonArray());
    }

    void fkReadsTheRigOfAnMs3d()
    {
        // W_b = T(0, 1, 0)·Rz(90°)·Rx(90°) = [0 0 1 0; 1 0 0 1; 0 1 0 0; 0 0 0 1] (row by row).
        const QString posePath =
            clitest::write(dir(), "fkpose.json", pose({{"b", QJsonArray{90, 0, 0}}}));
        const clitest::Result r = clitest::run({"fk", "--skeleton", m_model, "--pose", posePath});
        QCOMPARE(r.exitCode, 0);
        const QJsonArray joints = r.json()["joints"].toArray();
        QCOMPARE(joints.size(), 2);
        QCOMPARE(joints[0].toObject()["name"].toString(), QStringLiteral("a"));
        QCOMPARE(joints[1].toObject()["name"].toString(), QStringLiteral("b"));
        const std::vector<double> b = {0, 0, 1, 0, 1, 0, 0, 1, 0, 1, 0, 0, 0, 0, 0, 1};
        // The MS3D rest rotation is a float (π/2 rounded): about 4e-8 from the exact matrix.
        QVERIFY(clitest::maxDiff(clitest::numbers(joints[1].toObject()["world"]), b) < 1e-6);
        // The Marionette block's limits reach fk too.
        const clitest::Result clamped =
            clitest::run({"fk", "--skeleton", m_limitedModel, "--pose", posePath, "--clamp"});
        QCOMPARE(clamped.exitCode, 0);
        QCOMPARE(clamped.json()["clamped"].toArray(), QJsonArray({"b"}));
        // A file without a rig is an input error naming it.
        const QString obj = clitest::write(dir(), "norig.obj",
                                           QByteArray("v 0 0 0\nv 1 0 0\n"
                                                      "v 0 1 0\nf 1 2 3\n"));
        const clitest::Result norig = clitest::run({"fk", "--skeleton", obj});
        QCOMPARE(norig.exitCode, 1);
        QVERIFY(norig.errorLine().startsWith("marionette-cli: " + obj + ": "));
    }

    void errors()
    {
        const QString unknown =
            clitest::write(dir(), "unknown.json", pose({{"elbow", QJsonArray{10}}}));
        const QString out = dir().filePath("never.obj");
        const clitest::Result r = clitest::run({"pose", m_model, out, "--pose", unknown});
        QCOMPARE(r.exitCode, 1);
        QCOMPARE(r.errorLine(), "marionette-cli: " + unknown + ": unknown joint 'elbow'");
        QVERIFY(!QFile::exists(out));

        const QString ok = clitest::write(dir(), "ok.json", pose({}));
        // A mesh without a rig has nothing to pose.
        const QString obj = clitest::write(dir(), "plain.obj",
                                           QByteArray("v 0 0 0\nv 1 0 0\n"
                                                      "v 0 1 0\nf 1 2 3\n"));
        const clitest::Result norig = clitest::run({"pose", obj, out, "--pose", ok});
        QCOMPARE(norig.exitCode, 1);
        QVERIFY(norig.errorLine().startsWith("marionette-cli: " + obj + ": "));
        // The output is a mesh, not a project.
        const QString project = dir().filePath("posed.ms3d");
        const clitest::Result toMs3d = clitest::run({"pose", m_model, project, "--pose", ok});
        QCOMPARE(toMs3d.exitCode, 1);
        QVERIFY(toMs3d.errorLine().startsWith("marionette-cli: " + project + ": "));
        // Missing pose file, malformed pose file.
        const QString missing = dir().filePath("missing.json");
        const clitest::Result m = clitest::run({"pose", m_model, out, "--pose", missing});
        QCOMPARE(m.exitCode, 1);
        QVERIFY(m.errorLine().startsWith("marionette-cli: " + missing + ": "));
        const QString broken = clitest::write(dir(), "broken.json", QByteArray("{\"angles_deg\":"));
        QCOMPARE(clitest::run({"pose", m_model, out, "--pose", broken}).exitCode, 1);

        QCOMPARE(clitest::run({"pose", m_model, out}).exitCode, 2); // --pose is required
        QCOMPARE(clitest::run({"pose", m_model, "--pose", ok}).exitCode, 2);
        QCOMPARE(clitest::run({"pose", m_model, out, "--pose", ok, "--wat"}).exitCode, 2);
    }
};

QTEST_GUILESS_MAIN(TestCliPose)
#include "tst_cli_pose.moc"
