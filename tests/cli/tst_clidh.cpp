#include "clitestutil.h"

#include <QTemporaryDir>

#include <cmath>
#include <numbers>

using clitest::maxDiff;
using clitest::numbers;

class TestCliDh : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    QDir dir() const { return QDir(m_dir.path()); }

private slots:
    void initTestCase() { QVERIFY(m_dir.isValid()); }

    void singleLinkIsThePapersMatrix()
    {
        // θ = 30° + q 60° = 90°, d = 0.5, a = 2, α = 90°: the paper's A with Cθ = 0, Sθ = 1,
        // Cα = 0, Sα = 1 is [0 0 1 0; 1 0 0 2; 0 1 0 0.5; 0 0 0 1].
        const QJsonObject table{{"links", QJsonArray{QJsonObject{{"theta_deg", 30},
                                                                 {"d", 0.5},
                                                                 {"a", 2},
                                                                 {"alpha_deg", 90},
                                                                 {"type", "revolute"},
                                                                 {"q", 60}}}}};
        const clitest::Result r =
            clitest::run({"dh", "--table", clitest::write(dir(), "dh.json", table)});
        QCOMPARE(r.exitCode, 0);
        const std::vector<double> expected = {0, 0, 1, 0, 1, 0, 0, 2, 0, 1, 0, 0.5, 0, 0, 0, 1};
        const QJsonObject o = r.json();
        QCOMPARE(o.value("A").toArray().size(), 1);
        QVERIFY(maxDiff(numbers(o["A"].toArray()[0]), expected) < 1e-12);
        QVERIFY(maxDiff(numbers(o["T"]), expected) < 1e-12);
    }

    void planarArmAndPrismaticLink()
    {
        // Two revolute links (a = 0.4, 0.3; q = 30°, 45°) then a prismatic one along z
        // (d = 0.1 + q 0.2). Tip: (0.4·cos30° + 0.3·cos75°, 0.4·sin30° + 0.3·sin75°, 0.3).
        const QJsonObject table{
            {"links",
             QJsonArray{QJsonObject{{"a", 0.4}, {"q", 30}}, QJsonObject{{"a", 0.3}, {"q", 45}},
                        QJsonObject{{"d", 0.1}, {"type", "prismatic"}, {"q", 0.2}}}}};
        const clitest::Result r =
            clitest::run({"dh", "--table", clitest::write(dir(), "arm.json", table)});
        QCOMPARE(r.exitCode, 0);
        const std::vector<double> t = numbers(r.json()["T"]);
        QCOMPARE(t.size(), std::size_t(16));
        const double d = std::numbers::pi / 180;
        QVERIFY(std::abs(t[3] - (0.4 * std::cos(30 * d) + 0.3 * std::cos(75 * d))) < 1e-12);
        QVERIFY(std::abs(t[7] - (0.4 * std::sin(30 * d) + 0.3 * std::sin(75 * d))) < 1e-12);
        QVERIFY(std::abs(t[11] - 0.3) < 1e-12);
        QVERIFY(std::abs(t[0] - std::cos(75 * d)) < 1e-12);
        // The prismatic A_3 is a pure translation by 0.3 along z.
        const std::vector<double> a3 = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0.3, 0, 0, 0, 1};
        QVERIFY(maxDiff(numbers(r.json()["A"].toArray()[2]), a3) < 1e-12);
    }

    void emptyTableIsIdentity()
    {
        const clitest::Result r = clitest::run(
            {"dh", "--table",
             clitest::write(dir(), "empty.json", QJsonObject{{"links", QJsonArray()}})});
        QCOMPARE(r.exitCode, 0);
        QCOMPARE(r.json()["A"].toArray().size(), 0);
        QVERIFY(maxDiff(numbers(r.json()["T"]), {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}) ==
                0);
    }

    void badInput_data()
    {
        QTest::addColumn<QByteArray>("content");
        QTest::addColumn<QString>("problem");
        QTest::newRow("malformed") << QByteArray("{\"links\": [") << "malformed JSON at byte";
        QTest::newRow("no links") << QByteArray("{\"link\": []}")
                                  << "'links' is missing or not an array";
        QTest::newRow("bad type") << QByteArray(R"({"links": [{"type": "ball"}]})")
                                  << "link #0: 'type' must be \"revolute\" or \"prismatic\"";
        QTest::newRow("not a number")
            << QByteArray(R"({"links": [{}, {"d": "0.5"}]})") << "link #1: 'd' must be a number";
        QTest::newRow("not an object")
            << QByteArray(R"({"links": [3]})") << "link #0: not an object";
    }

    void badInput()
    {
        QFETCH(QByteArray, content);
        QFETCH(QString, problem);
        const QString path = clitest::write(dir(), "bad.json", content);
        const clitest::Result r = clitest::run({"dh", "--table", path});
        QCOMPARE(r.exitCode, 1);
        QVERIFY(r.out.isEmpty());
        const QString prefix = QStringLiteral("marionette-cli: %1: ").arg(path);
        QVERIFY2(r.errorLine().startsWith(prefix + problem), qPrintable(r.errorLine()));
        QVERIFY(!r.errorLine().contains('\n'));
    }

    void missingFileAndUsage()
    {
        const QString missing = dir().filePath("missing.json");
        clitest::Result r = clitest::run({"dh", "--table", missing});
        QCOMPARE(r.exitCode, 1);
        QCOMPARE(r.errorLine(), QStringLiteral("marionette-cli: %1: no such file").arg(missing));
        QCOMPARE(clitest::run({"dh"}).exitCode, 2);
        QCOMPARE(clitest::run({"dh", "--tabel", "x.json"}).exitCode, 2);
        QCOMPARE(clitest::run({"dh", "--help"}).exitCode, 0);
    }
};

QTEST_GUILESS_MAIN(TestCliDh)
#include "tst_clidh.moc"
