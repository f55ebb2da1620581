// marionette-cli info: counts, influence histogram, comment counts, vertex-extra sub-version and
// Marionette data, on MS3D files generated with known content, on an OBJ, and on the real
// samples of ../shared/testdata/ms3d (expected values from SOURCES.md, via tests/io's table).

#include "../io/ms3dsamples.h"
#include "clitestmodels.h"
#include "clitestutil.h"
#include "tests/skiporfail.h"

#include <QTemporaryDir>

#ifdef MARIONETTE_HAVE_ASSIMP
#include <assimp/Importer.hpp>
#include <assimp/scene.h>
#endif

using clitest::InfoModelFacts;

namespace {

QJsonArray histogram(const int (&counts)[5])
{
    QJsonArray a;
    for (int n : counts)
        a.append(n);
    return a;
}

/// "1:37 2:51" (SOURCES.md style) as the five-entry histogram; unlisted counts are 0.
QJsonArray histogram(const char *text)
{
    int counts[5] = {0, 0, 0, 0, 0};
    for (const QString &item : QString::fromLatin1(text).split(' ', Qt::SkipEmptyParts)) {
        const QStringList kv = item.split(':');
        counts[kv[0].toInt()] = kv[1].toInt();
    }
    return histogram(counts);
}

} // namespace

class TestCliInfo : public QObject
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

    void generatedMs3dCountsAndHistogram()
    {
        const QString path = clitest::writeModel(dir(), "info.ms3d", clitest::infoModel());
        QVERIFY(!path.isEmpty());
        const clitest::Result r = clitest::run({"info", path, "--json"});
        QCOMPARE(r.exitCode, 0);
        QVERIFY2(r.err.isEmpty(), r.err.constData());
        const QJsonObject o = r.json();
        QCOMPARE(o["file"].toString(), path);
        QCOMPARE(o["format"].toString(), QStringLiteral("ms3d"));
        QCOMPARE(o["vertices"].toInt(), InfoModelFacts::vertices);
        QCOMPARE(o["triangles"].toInt(), InfoModelFacts::triangles);
        QCOMPARE(o["groups"].toInt(), InfoModelFacts::groups);
        QCOMPARE(o["materials"].toInt(), InfoModelFacts::materials);
        QCOMPARE(o["joints"].toInt(), InfoModelFacts::joints);
        QCOMPARE(o["rotation_keys"].toInt(), InfoModelFacts::rotationKeys);
        QCOMPARE(o["position_keys"].toInt(), InfoModelFacts::positionKeys);
        QCOMPARE(o["influences"].toArray(), histogram(InfoModelFacts::influences));
        const QJsonObject c = o["comments"].toObject();
        QCOMPARE(c["group"].toInt(), InfoModelFacts::comments[0]);
        QCOMPARE(c["material"].toInt(), InfoModelFacts::comments[1]);
        QCOMPARE(c["joint"].toInt(), InfoModelFacts::comments[2]);
        QCOMPARE(c["model"].toInt(), InfoModelFacts::comments[3]);
        QCOMPARE(o["ms3d_version"].toInt(), 4);
        // Our writer always writes sub-version 2 (ms3dwriter.h).
        QCOMPARE(o["vertex_extra_subversion"].toInt(), 2);
        QCOMPARE(o["marionette_data"].toBool(), false);
        QVERIFY(o["marionette"].isNull());
    }

    void textSummaryWithoutJson()
    {
        const QString path = clitest::writeModel(dir(), "text.ms3d", clitest::infoModel());
        const clitest::Result r = clitest::run({"info", path});
        QCOMPARE(r.exitCode, 0);
        const QString text = QString::fromUtf8(r.out);
        QVERIFY2(QJsonDocument::fromJson(r.out).isNull(), r.out.constData());
        QVERIFY2(text.contains("vertices 7, triangles 4, groups 2, materials 3, joints 4"),
                 r.out.constData());
        QVERIFY2(text.contains("0: 1, 1: 2, 2: 1, 3: 1, 4: 2"), r.out.constData());
        QVERIFY2(text.contains("2 group, 1 material, 3 joint, 1 model"), r.out.constData());
    }

    void preOneEightFileHasNoExtensions()
    {
        // Only the base sections, as old MilkShape versions wrote them: weights are the base
        // boneId alone (rule 3 of ms3dweights.h), so every skinned vertex has one influence.
        marionette::Ms3dFile f = clitest::infoModel();
        f.comments = {};
        f.vertexExtra = {};
        f.jointExtra = {};
        f.modelExtra = {};
        const QString path = clitest::writeModel(dir(), "old.ms3d", f);
        QVERIFY(!path.isEmpty());
        const clitest::Result r = clitest::run({"info", path, "--json"});
        QCOMPARE(r.exitCode, 0);
        const QJsonObject o = r.json();
        QCOMPARE(o["influences"].toArray(), QJsonArray({1, 6, 0, 0, 0}));
        QVERIFY(o["vertex_extra_subversion"].isNull());
        const QJsonObject c = o["comments"].toObject();
        QCOMPARE(c["group"].toInt() + c["material"].toInt() + c["joint"].toInt() +
                     c["model"].toInt(),
                 0);
    }

    void marionetteBlockIsDescribed()
    {
        marionette::Ms3dFile f = clitest::twoJointModel(/*limits=*/true);
        // Add a template, the H-Anim frame flag and an H-Anim name to the block.
        marionette::MarionetteBlock block;
        QByteArray user;
        QVERIFY(
            marionette::MarionetteBlock::extract(f.comments.modelComment, &user, &block, nullptr));
        block.hanimTemplate = QStringLiteral("paper14");
        block.inHanimFrame = true;
        block.joints[0].hanimName = QStringLiteral("humanoid_root");
        f.comments.modelComment = marionette::MarionetteBlock::join("my notes", block.encode());
        const QString path = clitest::writeModel(dir(), "project.ms3d", f);
        const clitest::Result r = clitest::run({"info", path, "--json"});
        QCOMPARE(r.exitCode, 0);
        const QJsonObject o = r.json();
        QCOMPARE(o["marionette_data"].toBool(), true);
        const QJsonObject m = o["marionette"].toObject();
        QCOMPARE(m["version"].toInt(), marionette::MarionetteBlock::kVersion);
        QCOMPARE(m["template"].toString(), QStringLiteral("paper14"));
        QCOMPARE(m["hanim_frame"].toBool(), true);
        QCOMPARE(m["joints"].toInt(), 2);
        QCOMPARE(m["joints_with_limits"].toInt(), 1);
        QCOMPARE(m["joints_with_hanim_names"].toInt(), 1);
        QCOMPARE(m["reference_images"].toInt(), 0);
        // The comment holding the block is the file's one model comment.
        QCOMPARE(o["comments"].toObject()["model"].toInt(), 1);
        const clitest::Result text = clitest::run({"info", path});
        QVERIFY2(QString::fromUtf8(text.out).contains("template paper14"), text.out.constData());
    }

    void objHasNoMs3dFields()
    {
        // A unit square as two triangles plus one more triangle: 5 vertices, 3 triangles.
        const QString path = clitest::write(dir(), "square.obj",
                                            QByteArray("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
                                                       "v 2 0 0\nf 1 2 3\nf 1 3 4\nf 2 5 3\n"));
        const clitest::Result r = clitest::run({"info", path, "--json"});
        QCOMPARE(r.exitCode, 0);
        const QJsonObject o = r.json();
        QCOMPARE(o["format"].toString(), QStringLiteral("obj"));
        QCOMPARE(o["vertices"].toInt(), 5);
        QCOMPARE(o["triangles"].toInt(), 3);
        QCOMPARE(o["joints"].toInt(), 0);
        QCOMPARE(o["rotation_keys"].toInt(), 0);
        QCOMPARE(o["influences"].toArray(), QJsonArray({5, 0, 0, 0, 0}));
        for (const char *key :
             {"ms3d_version", "comments", "vertex_extra_subversion", "marionette"})
            QVERIFY2(o[key].isNull(), key);
        QCOMPARE(o["marionette_data"].toBool(), false);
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
        const QString path = ms3dtest::samplePath(s);
        if (!QFile::exists(path))
            MARIONETTE_SKIP(
                qPrintable(QStringLiteral("%1 is not there (needs ../shared/testdata/ms3d or "
                                          "Debian's assimp-testmodels)")
                               .arg(path)));
        const clitest::Result r = clitest::run({"info", path, "--json"});
        QCOMPARE(r.exitCode, 0);
        const QJsonObject o = r.json();
        QCOMPARE(o["vertices"].toInt(), s.vertices);
        QCOMPARE(o["triangles"].toInt(), s.triangles);
        QCOMPARE(o["groups"].toInt(), s.groups);
        QCOMPARE(o["materials"].toInt(), s.materials);
        QCOMPARE(o["joints"].toInt(), s.joints);
        QCOMPARE(o["rotation_keys"].toInt(), s.rotationKeys);
        QCOMPARE(o["position_keys"].toInt(), s.translationKeys);
        if (*s.influences)
            QCOMPARE(o["influences"].toArray(), histogram(s.influences));
        const QJsonObject c = o["comments"].toObject();
        if (s.groupComments != -2) { // -2: a block whose counts SOURCES.md does not state
            QCOMPARE(c["group"].toInt(), std::max(0, s.groupComments));
            QCOMPARE(c["material"].toInt(), std::max(0, s.materialComments));
            QCOMPARE(c["joint"].toInt(), std::max(0, s.jointComments));
        }
        if (s.modelCommentLength != -2)
            QCOMPARE(c["model"].toInt(), s.modelCommentLength >= 0 ? 1 : 0);
        if (s.vertexExtraSubVersion > 0)
            QCOMPARE(o["vertex_extra_subversion"].toInt(), s.vertexExtraSubVersion);
        else
            QVERIFY(o["vertex_extra_subversion"].isNull());
        QCOMPARE(o["marionette_data"].toBool(), false);

#ifdef MARIONETTE_HAVE_ASSIMP
        // Independent reader, where it can read the file (it refuses any comment): the same
        // number of triangles over its meshes, no post-processing.
        Assimp::Importer importer;
        const aiScene *scene = importer.ReadFile(path.toStdString(), 0);
        const bool hasComments =
            c["group"].toInt() + c["material"].toInt() + c["joint"].toInt() + c["model"].toInt() >
            0;
        if (scene && !hasComments) {
            unsigned faces = 0;
            for (unsigned m = 0; m < scene->mNumMeshes; ++m)
                faces += scene->mMeshes[m]->mNumFaces;
            QCOMPARE(int(faces), o["triangles"].toInt());
        }
#endif
    }

    void errors()
    {
        const clitest::Result missing = clitest::run({"info", dir().filePath("none.ms3d")});
        QCOMPARE(missing.exitCode, 1);
        QVERIFY(missing.errorLine().contains(dir().filePath("none.ms3d")));
        QVERIFY(!missing.errorLine().contains('\n'));

        const QString truncated = clitest::write(dir(), "short.ms3d", QByteArray("MS3D000000"));
        const clitest::Result bad = clitest::run({"info", truncated});
        QCOMPARE(bad.exitCode, 1);
        QVERIFY2(bad.errorLine().startsWith("marionette-cli: " + truncated + ": "),
                 bad.err.constData());
        QVERIFY(!bad.errorLine().contains('\n'));

        const QString unknown = clitest::write(dir(), "thing.xyz", QByteArray("hello"));
        const clitest::Result type = clitest::run({"info", unknown});
        QCOMPARE(type.exitCode, 1);
        QVERIFY(type.errorLine().contains(unknown));

        // Issue 10 §1: the OBJ face line that aborted `info` in OpenMesh's reader, and special
        // files: exit 1 with one line naming the file, never a crash or a hang.
        const QString stray = clitest::write(
            dir(), "stray.obj",
            QByteArray("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf \x80\x7f\x801 2/2/1 3/3/1\n"));
        const clitest::Result strayResult = clitest::run({"info", stray});
        QCOMPARE(strayResult.exitCode, 1);
        QVERIFY2(strayResult.errorLine().startsWith("marionette-cli: " + stray + ": ") &&
                     strayResult.errorLine().contains("line 5"),
                 strayResult.err.constData());
        const QString zero = dir().filePath("zero.ms3d");
        QFile::remove(zero);
        QVERIFY(QFile::link(QStringLiteral("/dev/zero"), zero));
        const clitest::Result zeroResult = clitest::run({"info", zero});
        QCOMPARE(zeroResult.exitCode, 1);
        QVERIFY2(zeroResult.errorLine().contains("not a file"), zeroResult.err.constData());
        const QString folder = dir().filePath("folder.ms3d");
        QVERIFY(QDir().mkpath(folder));
        const clitest::Result folderResult = clitest::run({"info", folder});
        QCOMPARE(folderResult.exitCode, 1);
        QVERIFY2(folderResult.errorLine().contains("not a file"), folderResult.err.constData());

        QCOMPARE(clitest::run({"info"}).exitCode, 2);
        QCOMPARE(clitest::run({"info", truncated, truncated}).exitCode, 2);
        QCOMPARE(clitest::run({"info", truncated, "--bogus"}).exitCode, 2);
        const clitest::Result help = clitest::run({"info", "--help"});
        QCOMPARE(help.exitCode, 0);
        QVERIFY(help.out.contains("marionette-cli info FILE [--json]"));
    }
};

QTEST_GUILESS_MAIN(TestCliInfo)
#include "tst_cli_info.moc"
