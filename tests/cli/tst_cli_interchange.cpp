// marionette-cli convert to and from glTF, and to X3D and BVH: an MS3D project goes to .glb and
// back to the same MS3D bytes as MS3D → MS3D; .gltf writes its .bin beside it; a skinned glTF
// from another tool converts to MS3D (weights rounded to percents, with a warning); X3D and BVH
// are written with a warning naming what they cannot hold; a damaged glTF is exit 1 with one
// line naming the file.

#include "clitestmodels.h"
#include "clitestutil.h"

#include <QFileInfo>
#include <QTemporaryDir>

class TestCliInterchange : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    QDir dir() const { return QDir(m_dir.path()); }

    static QByteArray bytes(const QString &path)
    {
        QFile f(path);
        return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
    }

private slots:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        QVERIFY2(QFile::exists(clitest::binary()), qPrintable(clitest::binary()));
    }

    void ms3dToGlbAndBack()
    {
        const QString in = clitest::writeModel(dir(), "rigged.ms3d", clitest::infoModel());
        const QString glb = dir().filePath("rigged.glb");
        clitest::Result r = clitest::run({"convert", in, glb});
        QCOMPARE(r.exitCode, 0);
        QVERIFY2(r.err.isEmpty(), r.err.constData());
        QVERIFY(bytes(glb).startsWith("glTF"));
        const QString direct = dir().filePath("direct.ms3d"), back = dir().filePath("back.ms3d");
        QCOMPARE(clitest::run({"convert", in, direct}).exitCode, 0);
        r = clitest::run({"convert", glb, back});
        QCOMPARE(r.exitCode, 0);
        QVERIFY2(r.err.isEmpty(), r.err.constData());
        QCOMPARE(bytes(back), bytes(direct));
    }

    void gltfWritesItsBuffer()
    {
        const QString in = clitest::writeModel(dir(), "g.ms3d", clitest::infoModel());
        const QString out = dir().filePath("g.gltf");
        QCOMPARE(clitest::run({"convert", in, out}).exitCode, 0);
        QVERIFY(QFileInfo(dir().filePath("g.bin")).size() > 0);
        QVERIFY(bytes(out).contains("\"uri\": \"g.bin\""));
    }

    void x3dAndBvh()
    {
        const QString in = clitest::writeModel(dir(), "m.ms3d", clitest::infoModel());
        for (const char *ext : {"x3d", "bvh"}) {
            const QString out = dir().filePath(QStringLiteral("m.") + ext);
            const clitest::Result r = clitest::run({"convert", in, out});
            QCOMPARE(r.exitCode, 0);
            QVERIFY(QFileInfo(out).size() > 0);
            if (QLatin1String(ext) == QLatin1String("bvh")) {
                QVERIFY(bytes(out).startsWith("HIERARCHY\nROOT "));
                QVERIFY2(r.errorLine().contains("the mesh"), r.err.constData());
            } else {
                QVERIFY(bytes(out).contains("<HAnimHumanoid"));
            }
        }
    }

    void foreignGltfToMs3d()
    {
        const QString in =
            QStringLiteral("/usr/share/assimp/models/glTF2/simple_skin/simple_skin.gltf");
        if (!QFile::exists(in)) {
            if (qEnvironmentVariable("CI") == QLatin1String("true"))
                QFAIL("CI=true: assimp-testmodels is not installed");
            QSKIP("assimp-testmodels is not installed");
        }
        const QString out = dir().filePath("simple.ms3d");
        const clitest::Result r = clitest::run({"convert", in, out});
        QCOMPARE(r.exitCode, 0);
        QVERIFY(bytes(out).startsWith("MS3D000000"));
        const clitest::Result info = clitest::run({"info", out, "--json"});
        QCOMPARE(info.exitCode, 0);
        QVERIFY2(info.out.contains("\"joints\": 2") || info.out.contains("\"joints\":2"),
                 info.out.constData());
    }

    void damagedGltfIsBadInput()
    {
        const QString in =
            clitest::write(dir(), "broken.glb", QByteArray("glTF\x02\0\0\0\xff\xff\0\0", 12));
        const clitest::Result r = clitest::run({"convert", in, dir().filePath("x.ms3d")});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.errorLine().startsWith("marionette-cli: " + in + ": "), r.err.constData());
        QVERIFY(!r.err.trimmed().contains('\n'));
        QVERIFY(!QFile::exists(dir().filePath("x.ms3d")));
    }
};

QTEST_GUILESS_MAIN(TestCliInterchange)
#include "tst_cli_interchange.moc"
