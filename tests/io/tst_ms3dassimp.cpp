// Cross-check of the MS3D writer against an independent reader, Assimp (libassimp-dev):
// compatible exports of the samples and of generated models load with the same groups,
// triangles (in order, with the same corner positions), joints and keys. It also pins down
// the Assimp quirks that make the compatible export necessary (format doc §7): a file with
// comments is refused, and so is one with more than 32767 triangles.

#include "ms3dsamples.h"
#include "ms3dtestbytes.h"
#include "tests/skiporfail.h"

#include "model/io/ms3dreader.h"
#include "model/io/ms3dsamplegenerator.h"
#include "model/io/ms3dwriter.h"

#include <QHash>
#include <QSet>
#include <QTest>

#ifndef MARIONETTE_NO_ASSIMP
#include <assimp/Importer.hpp>
#include <assimp/scene.h>
#endif

#include <memory>

using namespace marionette;
using namespace ms3dtest;

namespace {

#ifndef MARIONETTE_NO_ASSIMP

/// An importer and its scene (the scene belongs to the importer).
struct Loaded
{
    std::unique_ptr<Assimp::Importer> importer = std::make_unique<Assimp::Importer>();
    const aiScene *scene = nullptr;
};

Loaded load(const QByteArray &bytes)
{
    Loaded l;
    // No post-processing: what the MS3D loader itself produces.
    l.scene = l.importer->ReadFileFromMemory(bytes.constData(), size_t(bytes.size()), 0, "ms3d");
    return l;
}

int countNodes(const aiNode *node)
{
    int n = 1;
    for (unsigned i = 0; i < node->mNumChildren; ++i)
        n += countNodes(node->mChildren[i]);
    return n;
}

/// Joints Assimp keeps in its node tree: those whose parent chain reaches a joint with an empty
/// parent name, matching names exactly (it drops other subtrees, format doc §7).
int jointsReachingARoot(const Ms3dFile &f)
{
    QHash<QByteArray, int> byName;
    for (int j = 0; j < f.joints.size(); ++j)
        byName.insert(f.joints[j].name, j);
    int reachable = 0;
    for (int j = 0; j < f.joints.size(); ++j) {
        int k = j;
        for (int steps = 0; k >= 0 && steps <= f.joints.size(); ++steps) {
            if (f.joints[k].parentName.isEmpty())
                break;
            k = byName.value(f.joints[k].parentName, -1);
        }
        if (k >= 0 && f.joints[k].parentName.isEmpty())
            ++reachable;
    }
    return reachable;
}

/// Compares Assimp's scene with the structure the bytes were written from.
void compareScene(const aiScene *scene, const Ms3dFile &f)
{
    QVERIFY(scene);
    // One mesh per group, faces in the group's order, corners at the file's vertex positions
    // (Assimp duplicates vertices per corner, so positions are compared through the faces).
    QCOMPARE(int(scene->mNumMeshes), int(f.groups.size()));
    qsizetype faces = 0;
    for (unsigned g = 0; g < scene->mNumMeshes; ++g) {
        const aiMesh *mesh = scene->mMeshes[g];
        const Ms3dGroup &group = f.groups[g];
        QCOMPARE(qsizetype(mesh->mNumFaces), group.triangleIndices.size());
        QCOMPARE(mesh->mNumVertices, 3 * mesh->mNumFaces);
        for (unsigned k = 0; k < mesh->mNumFaces; ++k) {
            const aiFace &face = mesh->mFaces[k];
            QCOMPARE(face.mNumIndices, 3u);
            const Ms3dTriangle &t = f.triangles[group.triangleIndices[k]];
            for (int c = 0; c < 3; ++c) {
                const aiVector3D &p = mesh->mVertices[face.mIndices[c]];
                const float *q = f.vertices[t.vertexIndices[c]].position;
                if (p.x != q[0] || p.y != q[1] || p.z != q[2])
                    QFAIL(qPrintable(
                        QStringLiteral("group %1 face %2 corner %3 differs").arg(g).arg(k).arg(c)));
            }
        }
        faces += mesh->mNumFaces;
    }
    QCOMPARE(faces, f.triangles.size());

    // Node tree: the scene root, the joint root and every joint that hangs under a root.
    QCOMPARE(countNodes(scene->mRootNode), f.joints.isEmpty() ? 1 : jointsReachingARoot(f) + 2);
    // Animation: one channel per keyed joint, every key.
    int keyed = 0, rotationKeys = 0, translationKeys = 0;
    for (const Ms3dJoint &j : f.joints) {
        keyed += (j.rotationKeys.isEmpty() && j.translationKeys.isEmpty()) ? 0 : 1;
        rotationKeys += j.rotationKeys.size();
        translationKeys += j.translationKeys.size();
    }
    if (keyed == 0)
        return;
    QCOMPARE(scene->mNumAnimations, 1u);
    const aiAnimation *animation = scene->mAnimations[0];
    QCOMPARE(int(animation->mNumChannels), keyed);
    int aiRotationKeys = 0, aiPositionKeys = 0;
    for (unsigned c = 0; c < animation->mNumChannels; ++c) {
        aiRotationKeys += int(animation->mChannels[c]->mNumRotationKeys);
        aiPositionKeys += int(animation->mChannels[c]->mNumPositionKeys);
    }
    QCOMPARE(aiRotationKeys, rotationKeys);
    QCOMPARE(aiPositionKeys, translationKeys);
}

Ms3dFile mustRead(const QByteArray &bytes)
{
    Ms3dFile f;
    IoError error;
    if (!readMs3d(bytes, QStringLiteral("test.ms3d"), &f, &error, nullptr))
        qFatal("read failed: %s", qPrintable(error.message()));
    return f;
}

#endif

} // namespace

class TestMs3dAssimp : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();
    void compatibleSamples_data();
    void compatibleSamples();
    void compatibleGenerated_data();
    void compatibleGenerated();
    void commentsRefusedByAssimp();
    void tooManyTrianglesForAssimp();
};

void TestMs3dAssimp::initTestCase()
{
#ifdef MARIONETTE_NO_ASSIMP
    MARIONETTE_SKIP("built without Assimp (install libassimp-dev and re-run cmake)");
#endif
}

void TestMs3dAssimp::compatibleSamples_data()
{
    QTest::addColumn<QString>("path");
    for (const SampleFacts &s : kSamples)
        QTest::addRow("%s", s.file) << samplePath(s);
}

void TestMs3dAssimp::compatibleSamples()
{
#ifndef MARIONETTE_NO_ASSIMP
    QFETCH(QString, path);
    if (!QFile::exists(path))
        MARIONETTE_SKIP(qPrintable(QStringLiteral("%1 missing (../shared test data or Debian's "
                                                  "assimp-testmodels not there)")
                                       .arg(path)));
    const Ms3dFile f = mustRead(readAllBytes(path));
    QStringList warnings;
    const QByteArray bytes = writeMs3d(f, Ms3dWriteOptions{true}, &warnings);
    QVERIFY(!bytes.isEmpty());
    const Loaded l = load(bytes);
    QVERIFY2(l.scene, l.importer->GetErrorString());
    compareScene(l.scene, f);
    // The 1.8 blocks after the (empty) comment block are still in the file for other readers.
    const Ms3dFile back = mustRead(bytes);
    QCOMPARE(back.vertexExtra.present, f.vertexExtra.present);
    QCOMPARE(back.modelExtra.present, f.modelExtra.present);
    QVERIFY(!back.comments.present || back.comments.isEmpty());
#endif
}

void TestMs3dAssimp::compatibleGenerated_data()
{
    QTest::addColumn<int>("rings");
    QTest::addColumn<int>("segments");
    QTest::addColumn<int>("joints");
    QTest::addColumn<int>("groups");
    QTest::addRow("torus 40x20, 8 joints, 4 groups") << 40 << 20 << 8 << 4;
    QTest::addRow("torus 128x64, 128 joints, 16 groups") << 128 << 64 << 128 << 16;
    QTest::addRow("no joints") << 6 << 5 << 0 << 1;
    QTest::addRow("tiny hand-built file") << 0 << 0 << 0 << 0;
}

void TestMs3dAssimp::compatibleGenerated()
{
#ifndef MARIONETTE_NO_ASSIMP
    QFETCH(int, rings);
    QFETCH(int, segments);
    QFETCH(int, joints);
    QFETCH(int, groups);
    Ms3dFile f;
    if (rings == 0) {
        f = mustRead(buildTiny().data);
    } else {
        Ms3dSampleOptions options;
        options.rings = rings;
        options.segments = segments;
        options.joints = joints;
        options.groups = groups;
        f = generateMs3dSample(options);
    }
    // The tiny file's group lists triangle 1 twice; Assimp follows the lists.
    const Loaded l = load(writeMs3d(f, Ms3dWriteOptions{true}));
    QVERIFY2(l.scene, l.importer->GetErrorString());
    if (rings == 0) {
        QCOMPARE(l.scene->mMeshes[0]->mNumFaces, 3u);
        QCOMPARE(countNodes(l.scene->mRootNode), tiny::J + 2);
        return;
    }
    compareScene(l.scene, f);
#endif
}

void TestMs3dAssimp::commentsRefusedByAssimp()
{
#ifndef MARIONETTE_NO_ASSIMP
    // Why compatible export exists: Assimp 5.2 reads the 32-bit comment counts as 16-bit
    // values and refuses any file holding a comment. If this starts to pass, Assimp was
    // fixed and the compatible export could keep comments.
    const Ms3dFile f = mustRead(buildTiny().data);
    QVERIFY(f.comments.present && !f.comments.isEmpty());
    const Loaded full = load(writeMs3d(f));
    QVERIFY(!full.scene);
    QVERIFY2(QByteArray(full.importer->GetErrorString()).contains("comment"),
             full.importer->GetErrorString());
    Ms3dSampleOptions options;
    options.rings = 10;
    options.segments = 6;
    const Ms3dFile generated = generateMs3dSample(options);
    QVERIFY(!load(writeMs3d(generated)).scene);
    const Loaded compatible = load(writeMs3d(generated, Ms3dWriteOptions{true}));
    QVERIFY2(compatible.scene, compatible.importer->GetErrorString());
#endif
}

void TestMs3dAssimp::tooManyTrianglesForAssimp()
{
#ifndef MARIONETTE_NO_ASSIMP
    Ms3dSampleOptions options;
    options.rings = 165;
    options.segments = 100; // 33,000 triangles: valid MS3D, too many for Assimp
    options.joints = 4;
    const Ms3dFile f = generateMs3dSample(options);
    QStringList warnings;
    const QByteArray bytes = writeMs3d(f, Ms3dWriteOptions{true}, &warnings);
    QVERIFY(!bytes.isEmpty());
    QVERIFY2(warnings.join(QLatin1Char(' ')).contains(QStringLiteral("32767")),
             qPrintable(warnings.join(QLatin1Char(' '))));
    QVERIFY(!load(bytes).scene);
    QVERIFY(mustRead(bytes).triangles.size() == 33000); // our reader takes it
#endif
}

QTEST_GUILESS_MAIN(TestMs3dAssimp)
#include "tst_ms3dassimp.moc"
