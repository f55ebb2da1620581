// marionette-cli convert: MS3D → OBJ (mesh kept, rig dropped with a warning), MS3D → MS3D
// --compatible (Assimp, an independent reader, loads it), OBJ → MS3D, the real samples, and the
// error and usage exits.

#include "../io/ms3dsamples.h"
#include "clitestmodels.h"
#include "clitestutil.h"
#include "tests/skiporfail.h"

#include <QFileInfo>
#include <QTemporaryDir>

#ifdef MARIONETTE_HAVE_ASSIMP
#include <assimp/Importer.hpp>
#include <assimp/scene.h>
#endif

using clitest::InfoModelFacts;

class TestCliConvert : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    QDir dir() const { return QDir(m_dir.path()); }

    QJsonObject info(const QString &path)
    {
        const clitest::Result r = clitest::run({"info", path, "--json"});
        return r.exitCode == 0 ? r.json() : QJsonObject();
    }

private slots:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        QVERIFY2(QFile::exists(clitest::binary()), qPrintable(clitest::binary()));
    }

    void ms3dToObjKeepsTheMeshAndWarnsAboutTheRig()
    {
        const marionette::Ms3dFile model = clitest::infoModel();
        const QString in = clitest::writeModel(dir(), "rigged.ms3d", model);
        const QString out = dir().filePath("rigged.obj");
        const clitest::Result r = clitest::run({"convert", in, out});
        QCOMPARE(r.exitCode, 0);
        QVERIFY(r.out.isEmpty());
        // Exactly one warning, naming the output and the rig.
        const QString err = r.errorLine();
        QVERIFY2(err.startsWith("marionette-cli: warning: " + out + ": "), r.err.constData());
        QVERIFY2(err.contains("rig (4 joints)"), r.err.constData());
        QVERIFY(!err.contains('\n'));

        // The OBJ itself: the file's vertices in order, every triangle.
        const auto vertices = clitest::objVertices(out);
        QCOMPARE(int(vertices.size()), InfoModelFacts::vertices);
        for (int v = 0; v < InfoModelFacts::vertices; ++v)
            for (int k = 0; k < 3; ++k)
                QCOMPARE(float(vertices[v][k]), model.vertices[v].position[k]);
        QCOMPARE(clitest::objFaceCount(out), InfoModelFacts::triangles);
        const QJsonObject o = info(out);
        QCOMPARE(o["vertices"].toInt(), InfoModelFacts::vertices);
        QCOMPARE(o["triangles"].toInt(), InfoModelFacts::triangles);
        QCOMPARE(o["joints"].toInt(), 0);
    }

    void compatibleMs3dLoadsInAssimp()
    {
        const QString in = clitest::writeModel(dir(), "commented.ms3d", clitest::infoModel());
        const QString out = dir().filePath("compatible.ms3d");
        const clitest::Result r = clitest::run({"convert", in, out, "--compatible"});
        QCOMPARE(r.exitCode, 0);
        // The writer says what it left out (7 comments), as a warning naming the output.
        QVERIFY2(r.errorLine().startsWith("marionette-cli: warning: " + out + ": "),
                 r.err.constData());
        const QJsonObject o = info(out);
        QCOMPARE(o["vertices"].toInt(), InfoModelFacts::vertices);
        QCOMPARE(o["joints"].toInt(), InfoModelFacts::joints);
        const QJsonObject c = o["comments"].toObject();
        QCOMPARE(c["group"].toInt() + c["material"].toInt() + c["joint"].toInt() +
                     c["model"].toInt(),
                 0);
        // Weights stay for every other reader.
        QCOMPARE(o["influences"].toArray(), QJsonArray({1, 2, 1, 1, 2}));
#ifdef MARIONETTE_HAVE_ASSIMP
        Assimp::Importer importer;
        const aiScene *scene = importer.ReadFile(out.toStdString(), 0);
        QVERIFY2(scene, importer.GetErrorString());
        QCOMPARE(int(scene->mNumMeshes), InfoModelFacts::groups);
        unsigned faces = 0;
        for (unsigned m = 0; m < scene->mNumMeshes; ++m)
            faces += scene->mMeshes[m]->mNumFaces;
        QCOMPARE(int(faces), InfoModelFacts::triangles);
        QVERIFY(scene->mRootNode->FindNode("head"));
        // ...and the file with comments is what Assimp refuses (why --compatible exists).
        Assimp::Importer refusing;
        QVERIFY(!refusing.ReadFile(in.toStdString(), 0));
#else
        MARIONETTE_SKIP("built without Assimp (libassimp-dev): only Marionette's side was checked");
#endif
    }

    void objToMs3d()
    {
        const QString in = clitest::write(dir(), "tri.obj",
                                          QByteArray("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
                                                     "f 1 2 3 4\n"));
        const QString out = dir().filePath("tri.ms3d");
        const clitest::Result r = clitest::run({"convert", in, out});
        QCOMPARE(r.exitCode, 0);
        // The reader says that it split the quad, as a note (a normal step, issue 10 §6);
        // nothing else is reported.
        QVERIFY2(r.errorLine().startsWith("marionette-cli: note: " + in + ": ") &&
                     r.errorLine().contains("split"),
                 r.err.constData());
        QVERIFY(!r.errorLine().contains('\n'));
        const QJsonObject o = info(out);
        QCOMPARE(o["format"].toString(), QStringLiteral("ms3d"));
        QCOMPARE(o["vertices"].toInt(), 4);
        QCOMPARE(o["triangles"].toInt(), 2); // the quad, triangulated
        QCOMPARE(o["joints"].toInt(), 0);
        QCOMPARE(o["influences"].toArray(), QJsonArray({4, 0, 0, 0, 0}));
    }

    void samples_data()
    {
        QTest::addColumn<int>("index");
        for (int i = 0; i < int(std::size(ms3dtest::kSamples)); ++i)
            QTest::newRow(ms3dtest::kSamples[i].file) << i;
    }

    void samples()
    {
        QFETCH(int, index);
        const ms3dtest::SampleFacts &s = ms3dtest::kSamples[index];
        const QString in = ms3dtest::samplePath(s);
        if (!QFile::exists(in))
            MARIONETTE_SKIP(
                qPrintable(QStringLiteral("%1 is not there (needs ../shared/testdata/ms3d or "
                                          "Debian's assimp-testmodels)")
                               .arg(in)));
        const QString obj = dir().filePath(QFileInfo(in).baseName() + ".obj");
        QCOMPARE(clitest::run({"convert", in, obj}).exitCode, 0);
        QCOMPARE(int(clitest::objVertices(obj).size()), s.vertices);
        QCOMPARE(clitest::objFaceCount(obj), s.triangles);
        // MS3D → MS3D keeps every count.
        const QString ms3d = dir().filePath(QFileInfo(in).baseName() + ".copy.ms3d");
        QCOMPARE(clitest::run({"convert", in, ms3d}).exitCode, 0);
        const QJsonObject a = info(in), b = info(ms3d);
        for (const char *key : {"vertices", "triangles", "groups", "materials", "joints",
                                "rotation_keys", "position_keys", "influences", "comments"})
            QCOMPARE(b[key], a[key]);
    }

    void errors()
    {
        const QString in = clitest::writeModel(dir(), "ok.ms3d", clitest::infoModel());

        const QString missing = dir().filePath("missing.ms3d");
        const clitest::Result r1 = clitest::run({"convert", missing, dir().filePath("a.obj")});
        QCOMPARE(r1.exitCode, 1);
        QCOMPARE(r1.errorLine(), "marionette-cli: " + missing + ": no such file");

        const QString badType = dir().filePath("out.xyz");
        const clitest::Result r2 = clitest::run({"convert", in, badType});
        QCOMPARE(r2.exitCode, 1);
        QVERIFY2(r2.errorLine().startsWith("marionette-cli: " + badType + ": "),
                 r2.err.constData());
        QVERIFY(!QFile::exists(badType));

        const QString badInput = clitest::write(dir(), "in.xyz", QByteArray("x"));
        const clitest::Result r3 = clitest::run({"convert", badInput, dir().filePath("b.obj")});
        QCOMPARE(r3.exitCode, 1);
        QVERIFY(r3.errorLine().startsWith("marionette-cli: " + badInput + ": "));

        const QString unwritable = dir().filePath("no/such/folder/out.obj");
        const clitest::Result r4 = clitest::run({"convert", in, unwritable});
        QCOMPARE(r4.exitCode, 1);
        QVERIFY2(r4.errorLine().startsWith("marionette-cli: " + unwritable + ": "),
                 r4.err.constData());
        QVERIFY(!r4.errorLine().contains('\n'));

        const QString damaged = clitest::write(dir(), "damaged.ms3d", QByteArray("MS3D000000\4"));
        const clitest::Result r5 = clitest::run({"convert", damaged, dir().filePath("c.obj")});
        QCOMPARE(r5.exitCode, 1);
        QVERIFY(r5.errorLine().startsWith("marionette-cli: " + damaged + ": "));
        QVERIFY(!QFile::exists(dir().filePath("c.obj")));

        QCOMPARE(clitest::run({"convert"}).exitCode, 2);
        QCOMPARE(clitest::run({"convert", in}).exitCode, 2);
        QCOMPARE(clitest::run({"convert", in, "a.obj", "b.obj"}).exitCode, 2);
        const clitest::Result usage = clitest::run({"convert", in, "a.obj", "--frobnicate"});
        QCOMPARE(usage.exitCode, 2);
        QVERIFY(usage.err.contains("Usage: marionette-cli convert IN OUT [--compatible]"));
    }
};

QTEST_GUILESS_MAIN(TestCliConvert)
#include "tst_cli_convert.moc"
