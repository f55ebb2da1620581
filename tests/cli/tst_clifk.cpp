#include "clitestutil.h"

#include <QTemporaryDir>

using clitest::maxDiff;
using clitest::numbers;

namespace {

// "b" hangs 0.5 m along y below... above "a", which sits at (1, 2, 3). Listed child first: the
// file order must not matter, and the output keeps it.
QJsonObject twoJointSkeleton(const QString &bType = QStringLiteral("hinge"))
{
    return QJsonObject{
        {"joints", QJsonArray{
                       QJsonObject{{"name", "b"},
                                   {"parent", "a"},
                                   {"offset", QJsonArray{0, 0.5, 0}},
                                   {"type", bType},
                                   {"axis", QJsonArray{1, 0, 0}}},
                       QJsonObject{{"name", "a"},
                                   {"parent", QJsonValue::Null},
                                   {"offset", QJsonArray{1, 2, 3}},
                                   {"type", "ball"},
                                   {"limits_deg", QJsonObject{{"z", QJsonArray{-45, 45}}}}},
                   }}};
}

QJsonObject pose(double aZ, double bAngle)
{
    return QJsonObject{
        {"angles_deg", QJsonObject{{"a", QJsonArray{0, 0, aZ}}, {"b", QJsonArray{bAngle}}}}};
}

} // namespace

class TestCliFk : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    QDir dir() const { return QDir(m_dir.path()); }

private slots:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        QVERIFY2(QFile::exists(clitest::binary()), qPrintable(clitest::binary()));
    }

    void twoJointChainMatchesHandDerivedMatrices()
    {
        const QString skel = clitest::write(dir(), "skel.json", twoJointSkeleton());
        const QString posePath = clitest::write(dir(), "pose.json", pose(90, 90));
        const clitest::Result r = clitest::run({"fk", "--skeleton", skel, "--pose", posePath});
        QCOMPARE(r.exitCode, 0);
        QVERIFY(r.err.isEmpty());
        const QJsonObject o = r.json();
        const QJsonArray joints = o.value("joints").toArray();
        QCOMPARE(joints.size(), 2);
        QCOMPARE(joints[0].toObject().value("name").toString(), QStringLiteral("b"));
        QCOMPARE(joints[1].toObject().value("name").toString(), QStringLiteral("a"));
        // a: T(1, 2, 3)·Rz(90°), row by row (translation in entries 3, 7, 11).
        const std::vector<double> a = {0, -1, 0, 1, 1, 0, 0, 2, 0, 0, 1, 3, 0, 0, 0, 1};
        // b: W_a·T(0, 0.5, 0)·Rx(90°): origin (1, 2, 3) + Rz(90°)·(0, 0.5, 0) = (0.5, 2, 3);
        // rotation Rz(90°)·Rx(90°) = [0 0 1; 1 0 0; 0 1 0].
        const std::vector<double> b = {0, 0, 1, 0.5, 1, 0, 0, 2, 0, 1, 0, 3, 0, 0, 0, 1};
        QVERIFY(maxDiff(numbers(joints[1].toObject().value("world")), a) < 1e-12);
        QVERIFY(maxDiff(numbers(joints[0].toObject().value("world")), b) < 1e-12);
        QCOMPARE(o.value("clamped").toArray(), QJsonArray());
    }

    void ballJointAnglesRotateXThenYThenZ()
    {
        // One ball joint posed (90°, 90°, 0°): R = Ry(90°)·Rx(90°) = [0 1 0; 0 0 -1; -1 0 0].
        const QJsonObject s{{"joints", QJsonArray{QJsonObject{{"name", "r"}}}}};
        const QJsonObject p{{"angles_deg", QJsonObject{{"r", QJsonArray{90, 90, 0}}}}};
        const clitest::Result r =
            clitest::run({"fk", "--skeleton", clitest::write(dir(), "ball.json", s), "--pose",
                          clitest::write(dir(), "ballpose.json", p)});
        QCOMPARE(r.exitCode, 0);
        const std::vector<double> expected = {0, 1, 0, 0, 0, 0, -1, 0, -1, 0, 0, 0, 0, 0, 0, 1};
        QVERIFY(maxDiff(numbers(r.json()["joints"].toArray()[0].toObject()["world"]), expected) <
                1e-12);
    }

    void restPoseWithoutPoseFile()
    {
        const clitest::Result r = clitest::run(
            {"fk", "--skeleton", clitest::write(dir(), "skel.json", twoJointSkeleton())});
        QCOMPARE(r.exitCode, 0);
        const QJsonArray joints = r.json().value("joints").toArray();
        const std::vector<double> b = {1, 0, 0, 1, 0, 1, 0, 2.5, 0, 0, 1, 3, 0, 0, 0, 1};
        QVERIFY(maxDiff(numbers(joints[0].toObject().value("world")), b) < 1e-12);
    }

    void clampLimitsAndListJoints()
    {
        const QString skel = clitest::write(dir(), "skel.json", twoJointSkeleton());
        const QString posePath = clitest::write(dir(), "pose.json", pose(90, 90));
        const clitest::Result r =
            clitest::run({"fk", "--skeleton", skel, "--pose", posePath, "--clamp"});
        QCOMPARE(r.exitCode, 0);
        const QJsonObject o = r.json();
        QCOMPARE(o.value("clamped").toArray(), QJsonArray({"a"}));
        // a's z is clamped to 45°: T(1, 2, 3)·Rz(45°).
        const double c = std::sqrt(0.5);
        const std::vector<double> a = {c, -c, 0, 1, c, c, 0, 2, 0, 0, 1, 3, 0, 0, 0, 1};
        QVERIFY(maxDiff(numbers(o["joints"].toArray()[1].toObject()["world"]), a) < 1e-12);
        // Within limits nothing is listed.
        const clitest::Result inside =
            clitest::run({"fk", "--skeleton", skel, "--pose",
                          clitest::write(dir(), "p2.json", pose(30, 10)), "--clamp"});
        QCOMPARE(inside.exitCode, 0);
        QCOMPARE(inside.json().value("clamped").toArray(), QJsonArray());
    }

    void badInput_data()
    {
        QTest::addColumn<QByteArray>("skeleton");
        QTest::addColumn<QByteArray>("pose"); // empty: no --pose
        QTest::addColumn<QString>("file");    // which file the message must name
        QTest::addColumn<QString>("problem");

        const QByteArray good = QJsonDocument(twoJointSkeleton()).toJson();
        QTest::newRow("malformed JSON")
            << QByteArray("{\"joints\": [ {\"name\": \"a\" ") << QByteArray() << "skel.json"
            << "malformed JSON at byte";
        QTest::newRow("not an object") << QByteArray("[1, 2]") << QByteArray() << "skel.json"
                                       << "expected a JSON object with a \"joints\" array";
        QTest::newRow("no joints") << QByteArray("{}") << QByteArray() << "skel.json"
                                   << "'joints' is missing or not an array";
        QTest::newRow("unknown parent")
            << QByteArray(R"({"joints": [{"name": "l_hip", "parent": null},
                                         {"name": "l_knee", "parent": "l_hipp"}]})")
            << QByteArray() << "skel.json"
            << "joint 'l_knee': unknown parent 'l_hipp'";
        QTest::newRow("cycle")
            << QByteArray(
                   R"({"joints": [{"name": "a", "parent": "b"}, {"name": "b", "parent": "a"}]})")
            << QByteArray() << "skel.json"
            << "joint 'a': cycle in the parent chain (a -> b -> a)";
        QTest::newRow("bad type")
            << QByteArray(R"({"joints": [{"name": "a", "type": "balll"}]})") << QByteArray()
            << "skel.json"
            << "joint 'a': unknown type 'balll' (expected ball, hinge or fixed)";
        QTest::newRow("limits min > max")
            << QByteArray(R"({"joints": [{"name": "a", "limits_deg": {"x": [10, -5]}}]})")
            << QByteArray() << "skel.json"
            << "joint 'a': 'limits_deg.x' min 10 is greater than max -5";
        QTest::newRow("limits beyond 360")
            << QByteArray(R"({"joints": [{"name": "a", "limits_deg": {"y": [-400, 0]}}]})")
            << QByteArray() << "skel.json"
            << "joint 'a': 'limits_deg.y' [-400, 0] is beyond ±360 degrees";
        QTest::newRow("limits not a pair")
            << QByteArray(R"({"joints": [{"name": "a", "limits_deg": {"z": [1]}}]})")
            << QByteArray() << "skel.json"
            << "joint 'a': 'limits_deg.z' must be [min, max] in degrees";
        QTest::newRow("duplicate name")
            << QByteArray(R"({"joints": [{"name": "a"}, {"name": "a", "parent": "a"}]})")
            << QByteArray() << "skel.json"
            << "joint 'a': duplicate name (also joint #0)";
        QTest::newRow("missing name")
            << QByteArray(R"({"joints": [{"parent": null}]})") << QByteArray() << "skel.json"
            << "joint #0: 'name' is missing or not a string";
        QTest::newRow("bad offset")
            << QByteArray(R"({"joints": [{"name": "a", "offset": [1, 2]}]})") << QByteArray()
            << "skel.json"
            << "joint 'a': 'offset' must be an array of 3 numbers (metres)";
        QTest::newRow("zero hinge axis")
            << QByteArray(R"({"joints": [{"name": "a", "type": "hinge", "axis": [0, 0, 0]}]})")
            << QByteArray() << "skel.json"
            << "joint 'a': hinge axis has zero length";
        QTest::newRow("pose: unknown joint")
            << good << QByteArray(R"({"angles_deg": {"c": [1, 2, 3]}})") << "pose.json"
            << "unknown joint 'c'";
        QTest::newRow("pose: malformed") << good << QByteArray("{\"angles_deg\": ") << "pose.json"
                                         << "malformed JSON at byte";
        QTest::newRow("pose: too many angles")
            << good << QByteArray(R"({"angles_deg": {"a": [1, 2, 3, 4]}})") << "pose.json"
            << "joint 'a': angles must be 1 to 3 numbers (degrees)";
        QTest::newRow("pose: no angles_deg")
            << good << QByteArray(R"({"angles": {}})") << "pose.json"
            << "'angles_deg' is missing or not an object";
    }

    void badInput()
    {
        QFETCH(QByteArray, skeleton);
        QFETCH(QByteArray, pose);
        QFETCH(QString, file);
        QFETCH(QString, problem);
        QStringList args = {"fk", "--skeleton", clitest::write(dir(), "skel.json", skeleton)};
        if (!pose.isEmpty())
            args << "--pose" << clitest::write(dir(), "pose.json", pose);
        const clitest::Result r = clitest::run(args);
        QCOMPARE(r.exitCode, 1);
        QVERIFY(r.out.isEmpty());
        const QString line = r.errorLine();
        QVERIFY2(!line.contains('\n'), qPrintable(line)); // one line
        const QString prefix = QStringLiteral("marionette-cli: %1: ").arg(dir().filePath(file));
        QVERIFY2(line.startsWith(prefix), qPrintable(line));
        QVERIFY2(line.mid(prefix.size()).startsWith(problem), qPrintable(line));
    }

    void missingFiles()
    {
        const QString missing = dir().filePath("nope.json");
        clitest::Result r = clitest::run({"fk", "--skeleton", missing});
        QCOMPARE(r.exitCode, 1);
        QCOMPARE(r.errorLine(), QStringLiteral("marionette-cli: %1: no such file").arg(missing));
        const QString skel = clitest::write(dir(), "skel.json", twoJointSkeleton());
        r = clitest::run({"fk", "--skeleton", skel, "--pose", missing});
        QCOMPARE(r.exitCode, 1);
        QCOMPARE(r.errorLine(), QStringLiteral("marionette-cli: %1: no such file").arg(missing));
    }

    void specialFilesAreRefused()
    {
        // Issue 10 §1: a JSON "file" that is a device or a folder is refused before reading
        // (a link to /dev/zero read for ever).
        const QString zero = dir().filePath("zero.json");
        QFile::remove(zero);
        QVERIFY(QFile::link(QStringLiteral("/dev/zero"), zero));
        const QString folder = dir().filePath("folder.json");
        QVERIFY(QDir().mkpath(folder));
        const QString skel = clitest::write(dir(), "skel.json", twoJointSkeleton());
        for (const QStringList &arguments :
             {QStringList{"fk", "--skeleton", zero}, QStringList{"fk", "--skeleton", folder},
              QStringList{"fk", "--skeleton", skel, "--pose", zero}}) {
            const clitest::Result r = clitest::run(arguments);
            QCOMPARE(r.exitCode, 1);
            QVERIFY2(r.errorLine().contains("not a file") && !r.errorLine().contains('\n'),
                     r.err.constData());
        }
    }

    void badUsage_data()
    {
        QTest::addColumn<QStringList>("arguments");
        QTest::newRow("no command") << QStringList();
        QTest::newRow("unknown command") << QStringList{"fkk"};
        QTest::newRow("fk without --skeleton") << QStringList{"fk"};
        QTest::newRow("fk unknown option") << QStringList{"fk", "--skeleton", "x.json", "--bogus"};
        QTest::newRow("fk stray argument") << QStringList{"fk", "--skeleton", "x.json", "extra"};
        QTest::newRow("fk --skeleton without value") << QStringList{"fk", "--skeleton"};
    }

    void badUsage()
    {
        QFETCH(QStringList, arguments);
        const clitest::Result r = clitest::run(arguments);
        QCOMPARE(r.exitCode, 2);
        QVERIFY(r.out.isEmpty());
        QVERIFY(r.err.startsWith("marionette-cli") || r.err.startsWith("Usage"));
    }

    void help()
    {
        clitest::Result r = clitest::run({"--help"});
        QCOMPARE(r.exitCode, 0);
        QVERIFY(r.out.contains("fk"));
        QVERIFY(r.out.contains("dh"));
        r = clitest::run({"fk", "--help"});
        QCOMPARE(r.exitCode, 0);
        QVERIFY(r.out.contains("--skeleton"));
        QVERIFY(r.out.contains("--clamp"));
    }
};

QTEST_GUILESS_MAIN(TestCliFk)
#include "tst_clifk.moc"
