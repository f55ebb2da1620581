// The raw MS3D reader: every real sample parses to what SOURCES.md documents, and hand-built
// files (ms3dtestbytes.h, built without Ms3dWriter) cover every feature without ../shared.

#include "ms3dsamples.h"
#include "ms3dtestbytes.h"
#include "tests/skiporfail.h"

#include "model/io/ms3dhierarchy.h"
#include "model/io/ms3dreader.h"
#include "model/io/ms3dweights.h"

#include <QMap>
#include <QTemporaryDir>
#include <QTest>

using namespace marionette;
using namespace ms3dtest;

namespace {

/// §10 of the format doc, computed here from the parsed content (independently of the
/// library's own layout code).
qint64 sizeFromIdentity(const Ms3dFile &f)
{
    qint64 size = 14 + 2 + 15 * f.vertices.size() + 2 + 70 * f.triangles.size() + 2;
    for (const Ms3dGroup &g : f.groups)
        size += 36 + 2 * g.triangleIndices.size();
    size += 2 + 361 * f.materials.size() + 12 + 2;
    for (const Ms3dJoint &j : f.joints)
        size += 93 + 16 * (j.rotationKeys.size() + j.translationKeys.size());
    if (f.comments.present) {
        size += 4;
        for (const auto *list :
             {&f.comments.groupComments, &f.comments.materialComments, &f.comments.jointComments}) {
            size += 4;
            for (const Ms3dComment &c : *list)
                size += 8 + c.text.size();
        }
        size += 4 + (f.comments.hasModelComment ? 4 + f.comments.modelComment.size() : 0);
    }
    if (f.vertexExtra.present)
        size += 4 + f.vertices.size() * (f.vertexExtra.subVersion == 1   ? 6
                                         : f.vertexExtra.subVersion == 2 ? 10
                                                                         : 14);
    if (f.jointExtra.present)
        size += 4 + 12 * f.joints.size();
    if (f.modelExtra.present)
        size += 4 + 12;
    return size + f.unparsedTail.size();
}

QString histogram(const Ms3dFile &f)
{
    const int scale = ms3dWeightScale(f.vertexExtra);
    QMap<int, int> counts;
    for (int i = 0; i < f.vertices.size(); ++i)
        ++counts[ms3dVertexInfluences(f, i, scale).count];
    QStringList parts;
    for (auto it = counts.cbegin(); it != counts.cend(); ++it)
        parts.append(QStringLiteral("%1:%2").arg(it.key()).arg(it.value()));
    return parts.join(QLatin1Char(' '));
}

Ms3dFile mustRead(const QByteArray &bytes, QStringList *warnings = nullptr)
{
    Ms3dFile file;
    IoError error;
    const bool ok = readMs3d(bytes, QStringLiteral("test.ms3d"), &file, &error, warnings);
    if (!ok)
        qWarning() << error.message();
    Q_ASSERT_X(ok, "mustRead", "read failed");
    return file;
}

} // namespace

class TestMs3dReader : public QObject
{
    Q_OBJECT

private slots:
    void samples_data();
    void samples();
    void woman4Details();
    void dwarf2TwoRoots();
    void mech10CurrentTime();
    void bonesgroupOrphan();
    void beastAndBirdDetails();

    void tinyEveryField();
    void version3();
    void cleanEndings_data();
    void cleanEndings();
    void vertexExtraSubVersions_data();
    void vertexExtraSubVersions();
    void subVersion1Scale255();
    void fullLengthName();
    void unknownSubVersionKeptAsTail();
    void bytesAfterModelExtraKept();
    void unknownParentIsWarning();
    void caseInsensitiveParent();
    void cycleFails();
    void failureLeavesOutputUntouched();
    void missingFile();
};

void TestMs3dReader::samples_data()
{
    QTest::addColumn<int>("index");
    for (int i = 0; i < int(std::size(kSamples)); ++i)
        QTest::addRow("%s", kSamples[i].file) << i;
}

void TestMs3dReader::samples()
{
    QFETCH(int, index);
    const SampleFacts &s = kSamples[index];
    const QString path = samplePath(s);
    if (!QFile::exists(path))
        MARIONETTE_SKIP(qPrintable(
            s.debianModel
                ? QStringLiteral("%1 missing: install Debian's assimp-testmodels").arg(path)
                : QStringLiteral("%1 missing: the ../shared test data folder is not there (%2)")
                      .arg(path, sharedSampleDir())));
    const QByteArray bytes = readAllBytes(path);
    Ms3dFile f;
    IoError error;
    QStringList warnings;
    QVERIFY2(readMs3d(bytes, path, &f, &error, &warnings), qPrintable(error.message()));

    QCOMPARE(f.version, 4);
    QCOMPARE(f.vertices.size(), s.vertices);
    QCOMPARE(f.triangles.size(), s.triangles);
    QCOMPARE(f.groups.size(), s.groups);
    QCOMPARE(f.materials.size(), s.materials);
    QCOMPARE(f.joints.size(), s.joints);
    int rotationKeys = 0, translationKeys = 0;
    for (const Ms3dJoint &j : f.joints) {
        rotationKeys += j.rotationKeys.size();
        translationKeys += j.translationKeys.size();
    }
    QCOMPARE(rotationKeys, s.rotationKeys);
    QCOMPARE(translationKeys, s.translationKeys);
    if (s.fps > 0)
        QCOMPARE(f.keyframer.fps, s.fps);
    if (s.totalFrames >= 0)
        QCOMPARE(f.keyframer.totalFrames, s.totalFrames);

    QCOMPARE(f.comments.present, s.groupComments != -1);
    if (s.groupComments >= 0) {
        QCOMPARE(f.comments.groupComments.size(), s.groupComments);
        QCOMPARE(f.comments.materialComments.size(), s.materialComments);
        QCOMPARE(f.comments.jointComments.size(), s.jointComments);
        QCOMPARE(f.comments.hasModelComment, s.modelCommentLength >= 0);
        if (s.modelCommentLength >= 0)
            QCOMPARE(f.comments.modelComment.size(), s.modelCommentLength);
    }
    QCOMPARE(f.vertexExtra.present, s.vertexExtraSubVersion != 0);
    if (s.vertexExtraSubVersion != 0) {
        QCOMPARE(f.vertexExtra.subVersion, s.vertexExtraSubVersion);
        QCOMPARE(f.vertexExtra.records.size(), s.vertices);
    }
    QCOMPARE(f.jointExtra.present, s.jointExtra);
    if (s.jointExtra) {
        QCOMPARE(f.jointExtra.subVersion, 1);
        QCOMPARE(f.jointExtra.colors.size(), s.joints);
    }
    QCOMPARE(f.modelExtra.present, s.modelExtra);
    if (s.modelExtra && s.jointSize != kUnstated) {
        QCOMPARE(f.modelExtra.jointSize, s.jointSize);
        QCOMPARE(f.modelExtra.transparencyMode, s.transparencyMode);
        QCOMPARE(f.modelExtra.alphaRef, s.alphaRef);
    }
    if (*s.influences)
        QCOMPARE(histogram(f), QString::fromLatin1(s.influences));

    // Every sample parses to exactly its last byte (SOURCES.md), and §10 holds.
    QVERIFY(f.unparsedTail.isEmpty());
    QCOMPARE(sizeFromIdentity(f), bytes.size());
    // Only bonesgroup has something to warn about.
    if (QByteArray(s.file) != "h3dview_bonesgroup.ms3d")
        QVERIFY2(warnings.isEmpty(), qPrintable(warnings.join(QLatin1Char('\n'))));
}

void TestMs3dReader::woman4Details()
{
    const QString path = sharedSampleDir() + QStringLiteral("glscene_Woman4.ms3d");
    if (!QFile::exists(path))
        MARIONETTE_SKIP(
            qPrintable(QStringLiteral("%1 missing (no ../shared test data)").arg(path)));
    const Ms3dFile f = mustRead(readAllBytes(path));
    int hiddenVertices = 0, hiddenTriangles = 0;
    for (const Ms3dVertex &v : f.vertices)
        hiddenVertices += (v.flags & 2) ? 1 : 0;
    for (const Ms3dTriangle &t : f.triangles)
        hiddenTriangles += (t.flags & 2) ? 1 : 0;
    QCOMPARE(hiddenVertices, 213);
    QCOMPARE(hiddenTriangles, 412);
    // The hair material: transparency 0.95, mode 0x60.
    bool hair = false;
    for (const Ms3dMaterial &m : f.materials)
        hair = hair || (m.transparency == 0.95f && m.mode == 0x60);
    QVERIFY(hair);
    // All 31 joints keyed; root "Hips"; keys from frame 0 (time 0).
    int roots = 0;
    for (const Ms3dJoint &j : f.joints) {
        QVERIFY(!j.rotationKeys.isEmpty());
        if (j.parentName.isEmpty()) {
            ++roots;
            QCOMPARE(j.name, QByteArray("Hips"));
        }
    }
    QCOMPARE(roots, 1);
    float first = 1e9f;
    for (const Ms3dJoint &j : f.joints) {
        for (const Ms3dKey &k : j.rotationKeys)
            first = std::min(first, k.time);
        for (const Ms3dKey &k : j.translationKeys)
            first = std::min(first, k.time);
    }
    QCOMPARE(first, 0.0f);
    // Torque exporter settings in the comments.
    QVERIFY(!f.comments.modelComment.isEmpty());
    // 108 vertices shared between groups.
    QList<int> owner(f.vertices.size(), -1);
    QSet<int> shared;
    for (int g = 0; g < f.groups.size(); ++g)
        for (quint16 t : f.groups[g].triangleIndices)
            for (quint16 v : f.triangles[t].vertexIndices) {
                if (owner[v] >= 0 && owner[v] != g)
                    shared.insert(v);
                owner[v] = g;
            }
    QCOMPARE(shared.size(), 108);
}

void TestMs3dReader::dwarf2TwoRoots()
{
    const QString path = sharedSampleDir() + QStringLiteral("psionic_dwarf2.ms3d");
    if (!QFile::exists(path))
        MARIONETTE_SKIP(
            qPrintable(QStringLiteral("%1 missing (no ../shared test data)").arg(path)));
    const Ms3dFile f = mustRead(readAllBytes(path));
    QList<int> parents;
    QVERIFY(resolveMs3dParents(f, path, &parents, nullptr, nullptr));
    QStringList roots;
    for (int j = 0; j < f.joints.size(); ++j)
        if (parents[j] < 0)
            roots.append(QString::fromLatin1(f.joints[j].name));
    roots.sort();
    QCOMPARE(roots, QStringList({QStringLiteral("base"), QStringLiteral("cam")}));
    // Absolute Windows material paths are kept byte for byte.
    QVERIFY(f.materials[0].texture.startsWith("C:/work packs/fantasy 1/dwarf/animated/"));
}

void TestMs3dReader::mech10CurrentTime()
{
    const QString path = sharedSampleDir() + QStringLiteral("javatest_mech10.ms3d");
    if (!QFile::exists(path))
        MARIONETTE_SKIP(
            qPrintable(QStringLiteral("%1 missing (no ../shared test data)").arg(path)));
    const Ms3dFile f = mustRead(readAllBytes(path));
    QCOMPARE(f.keyframer.currentTime, 32.0f);
    // Garbage in `extra` is read as it is (1044 vertices) and duplicated material names kept.
    int garbage = 0;
    for (const Ms3dVertexExtraRecord &r : f.vertexExtra.records)
        garbage += r.extra != 0 ? 1 : 0;
    QCOMPARE(garbage, 1044);
    for (const Ms3dMaterial &m : f.materials)
        QCOMPARE(m.name, QByteArray("Material_etex.png"));
}

void TestMs3dReader::bonesgroupOrphan()
{
    const QString path = sharedSampleDir() + QStringLiteral("h3dview_bonesgroup.ms3d");
    if (!QFile::exists(path))
        MARIONETTE_SKIP(
            qPrintable(QStringLiteral("%1 missing (no ../shared test data)").arg(path)));
    QStringList warnings;
    const Ms3dFile f = mustRead(readAllBytes(path), &warnings);
    QCOMPARE(warnings,
             QStringList(QStringLiteral("joint '<MS3DRoot>': parent 'none' not found; treated as "
                                        "a root")));
    QList<int> parents;
    QVERIFY(resolveMs3dParents(f, path, &parents, nullptr, nullptr));
    for (int j = 0; j < f.joints.size(); ++j)
        if (f.joints[j].name == "<MS3DRoot>") {
            QCOMPARE(f.joints[j].parentName, QByteArray("none"));
            QCOMPARE(parents[j], -1);
        }
    // V runs in [-1, 0].
    for (const Ms3dTriangle &t : f.triangles)
        for (float v : t.t)
            QVERIFY(v >= -1.0f && v <= 0.0f);
}

void TestMs3dReader::beastAndBirdDetails()
{
    const QString beast = sharedSampleDir() + QStringLiteral("psionic_beast.ms3d");
    const QString bird = sharedSampleDir() + QStringLiteral("h3dview_Bird.ms3d");
    if (!QFile::exists(beast) || !QFile::exists(bird))
        MARIONETTE_SKIP(
            qPrintable(QStringLiteral("%1 missing (no ../shared test data)").arg(beast)));
    const Ms3dFile b = mustRead(readAllBytes(beast));
    for (const Ms3dVertex &v : b.vertices)
        QCOMPARE(v.flags, quint8(1));
    for (const Ms3dTriangle &t : b.triangles)
        QCOMPARE(t.flags, quint16(1));
    const Ms3dFile bird3d = mustRead(readAllBytes(bird));
    int withRest = 0;
    for (const Ms3dJoint &j : bird3d.joints)
        withRest += (j.rotation[0] != 0 || j.rotation[1] != 0 || j.rotation[2] != 0) ? 1 : 0;
    QCOMPARE(withRest, 10);
}

void TestMs3dReader::tinyEveryField()
{
    const Bytes b = buildTiny();
    QStringList warnings;
    const Ms3dFile f = mustRead(b.data, &warnings);
    QVERIFY(warnings.isEmpty());
    QCOMPARE(f.version, 4);
    QCOMPARE(f.vertices.size(), tiny::V);
    for (int i = 0; i < tiny::V; ++i) {
        for (int k = 0; k < 3; ++k)
            QCOMPARE(f.vertices[i].position[k], tiny::positions[i][k]);
        QCOMPARE(int(f.vertices[i].boneId), tiny::boneIds[i]);
    }
    QCOMPARE(f.vertices[3].flags, quint8(2));
    QCOMPARE(f.vertices[0].referenceCount, quint8(2));
    QCOMPARE(f.triangles.size(), tiny::T);
    for (int t = 0; t < tiny::T; ++t)
        for (int k = 0; k < 3; ++k)
            QCOMPARE(int(f.triangles[t].vertexIndices[k]), tiny::triangles[t][k]);
    QCOMPARE(f.triangles[1].flags, quint16(2));
    QCOMPARE(f.triangles[1].s[2], 0.5f);
    QCOMPARE(f.triangles[1].t[2], -1.0f);
    QCOMPARE(f.triangles[1].normals[2][2], 1.0f);
    QCOMPARE(f.triangles[1].smoothingGroup, quint8(2));
    QCOMPARE(f.groups.size(), 1);
    QCOMPARE(f.groups[0].name, tiny::groupName);
    QCOMPARE(f.groups[0].triangleIndices, QList<quint16>({0, 1, 1}));
    QCOMPARE(f.groups[0].materialIndex, qint8(0));
    QCOMPARE(f.materials.size(), 1);
    QCOMPARE(f.materials[0].name, tiny::materialName);
    QCOMPARE(f.materials[0].ambient[1], 0.1f);
    QCOMPARE(f.materials[0].emissive[3], 0.3f);
    QCOMPARE(f.materials[0].shininess, 32.0f);
    QCOMPARE(f.materials[0].transparency, 0.95f);
    QCOMPARE(f.materials[0].mode, quint8(0x60));
    QCOMPARE(f.materials[0].texture, tiny::texture);
    QCOMPARE(f.materials[0].alphaMap, QByteArray());
    QCOMPARE(f.keyframer.fps, tiny::fps);
    QCOMPARE(f.keyframer.currentTime, tiny::currentTime);
    QCOMPARE(f.keyframer.totalFrames, tiny::totalFrames);
    QCOMPARE(f.joints.size(), tiny::J);
    QCOMPARE(f.joints[0].name, tiny::jointNames[0]);
    QCOMPARE(f.joints[0].parentName, QByteArray());
    QCOMPARE(f.joints[1].parentName, tiny::jointNames[0]);
    QCOMPARE(f.joints[0].flags, quint8(8));
    QCOMPARE(f.joints[1].rotation[0], 0.5f);
    QCOMPARE(f.joints[1].position[1], 1.0f);
    QCOMPARE(f.joints[0].rotationKeys.size(), 2);
    QCOMPARE(f.joints[0].translationKeys.size(), 1);
    QCOMPARE(f.joints[1].rotationKeys.size(), 1);
    QCOMPARE(f.joints[1].translationKeys.size(), 0);
    QCOMPARE(f.joints[0].rotationKeys[1].time, 2 / tiny::fps);
    QCOMPARE(f.joints[0].rotationKeys[1].v[0], 0.1f);
    QCOMPARE(f.joints[0].translationKeys[0].v[1], 0.5f);

    QVERIFY(f.comments.present);
    QCOMPARE(f.comments.groupComments, QList<Ms3dComment>({{0, "group comment"}}));
    QCOMPARE(f.comments.materialComments, QList<Ms3dComment>({{0, "material comment"}}));
    QCOMPARE(f.comments.jointComments, QList<Ms3dComment>({{1, "joint comment"}}));
    QVERIFY(f.comments.hasModelComment);
    QCOMPARE(f.comments.modelComment, tiny::modelComment); // NUL inside kept

    QVERIFY(f.vertexExtra.present);
    QCOMPARE(f.vertexExtra.subVersion, 2);
    QCOMPARE(f.vertexExtra.records[2].boneIds[0], qint8(0));
    QCOMPARE(f.vertexExtra.records[2].weights[0], quint8(70));
    QCOMPARE(f.vertexExtra.records[3].extra, 0xDEADBEEFu);
    QVERIFY(f.jointExtra.present);
    QCOMPARE(f.jointExtra.colors[1][1], 0.5f);
    QVERIFY(f.modelExtra.present);
    QCOMPARE(f.modelExtra.jointSize, 0.25f);
    QCOMPARE(f.modelExtra.transparencyMode, 2);
    QCOMPARE(f.modelExtra.alphaRef, 0.75f);
    QCOMPARE(sizeFromIdentity(f), b.data.size());

    // Influences: 0 unskinned, 1 legacy 100 %, 2 a 70/30 split, 3 duplicates merged 50/50.
    QCOMPARE(ms3dVertexInfluences(f, 0, 100).count, 0);
    QCOMPARE(ms3dVertexInfluences(f, 1, 100).count, 1);
    QCOMPARE(ms3dVertexInfluences(f, 1, 100).items[0], (Ms3dInfluence{0, 1.0f}));
    const Ms3dInfluences v2 = ms3dVertexInfluences(f, 2, 100);
    QCOMPARE(v2.count, 2);
    QCOMPARE(v2.items[0], (Ms3dInfluence{1, 0.7f}));
    QCOMPARE(v2.items[1], (Ms3dInfluence{0, 0.3f}));
    const Ms3dInfluences v3 = ms3dVertexInfluences(f, 3, 100);
    QCOMPARE(v3.count, 2);
    QCOMPARE(v3.items[0], (Ms3dInfluence{0, 0.5f}));
    QCOMPARE(v3.items[1], (Ms3dInfluence{1, 0.5f}));
}

void TestMs3dReader::version3()
{
    TinySpec spec;
    spec.version = 3;
    const Ms3dFile f = mustRead(buildTiny(spec).data);
    QCOMPARE(f.version, 3);
    QVERIFY(f.modelExtra.present);
}

void TestMs3dReader::cleanEndings_data()
{
    QTest::addColumn<int>("ending");
    QTest::addRow("after joints") << int(Ending::AfterJoints);
    QTest::addRow("after comments") << int(Ending::AfterComments);
    QTest::addRow("after vertex extra") << int(Ending::AfterVertexExtra);
    QTest::addRow("after joint extra") << int(Ending::AfterJointExtra);
    QTest::addRow("after model extra") << int(Ending::AfterModelExtra);
}

void TestMs3dReader::cleanEndings()
{
    QFETCH(int, ending);
    TinySpec spec;
    spec.ending = Ending(ending);
    const Bytes b = buildTiny(spec);
    QStringList warnings;
    const Ms3dFile f = mustRead(b.data, &warnings);
    QVERIFY(warnings.isEmpty());
    QCOMPARE(f.comments.present, ending >= int(Ending::AfterComments));
    QCOMPARE(f.vertexExtra.present, ending >= int(Ending::AfterVertexExtra));
    QCOMPARE(f.jointExtra.present, ending >= int(Ending::AfterJointExtra));
    QCOMPARE(f.modelExtra.present, ending >= int(Ending::AfterModelExtra));
    QCOMPARE(f.joints.size(), tiny::J);
    QCOMPARE(sizeFromIdentity(f), b.data.size());
    // Without a vertex extra block every bound vertex has one influence at 100 %.
    if (!f.vertexExtra.present)
        QCOMPARE(ms3dVertexInfluences(f, 2, 100).items[0], (Ms3dInfluence{1, 1.0f}));
}

void TestMs3dReader::vertexExtraSubVersions_data()
{
    QTest::addColumn<int>("subVersion");
    QTest::addRow("1 (6-byte records)") << 1;
    QTest::addRow("2 (10-byte records)") << 2;
    QTest::addRow("3 (14-byte records)") << 3;
}

void TestMs3dReader::vertexExtraSubVersions()
{
    QFETCH(int, subVersion);
    TinySpec spec;
    spec.vertexExtraSubVersion = subVersion;
    const Bytes b = buildTiny(spec);
    const Ms3dFile f = mustRead(b.data);
    QCOMPARE(f.vertexExtra.subVersion, subVersion);
    QCOMPARE(f.vertexExtra.records[3].boneIds[1], qint8(1));
    QCOMPARE(f.vertexExtra.records[3].weights[2], quint8(20));
    QCOMPARE(f.vertexExtra.records[3].extra, subVersion >= 2 ? 0xDEADBEEFu : 0u);
    QCOMPARE(f.vertexExtra.records[3].extra2, subVersion >= 3 ? 0x3F800000u : 0u);
    // The blocks after it are found at the right place, so the stride was right.
    QVERIFY(f.jointExtra.present);
    QCOMPARE(f.modelExtra.alphaRef, 0.75f);
    QCOMPARE(ms3dWeightScale(f.vertexExtra), 100);
}

void TestMs3dReader::subVersion1Scale255()
{
    TinySpec spec;
    spec.vertexExtraSubVersion = 1;
    spec.scale255Weights = true;
    const Ms3dFile f = mustRead(buildTiny(spec).data);
    QCOMPARE(ms3dWeightScale(f.vertexExtra), 255);
    const Ms3dInfluences v2 = ms3dVertexInfluences(f, 2, 255);
    QCOMPARE(v2.count, 2);
    // 178/255 = 69.8 % and 77/255 = 30.2 %, on the whole-percent grid.
    QCOMPARE(v2.items[0], (Ms3dInfluence{1, 0.7f}));
    QCOMPARE(v2.items[1], (Ms3dInfluence{0, 0.3f}));
    const Ms3dInfluences v3 = ms3dVertexInfluences(f, 3, 255);
    QCOMPARE(v3.count, 2); // joint 0: 102 + implied 25 = 49.8 %; joint 1: 77 + 51 = 50.2 %
    QCOMPARE(v3.items[0], (Ms3dInfluence{0, 0.5f}));
    QCOMPARE(v3.items[1], (Ms3dInfluence{1, 0.5f}));
}

void TestMs3dReader::fullLengthName()
{
    TinySpec spec;
    spec.name32 = true;
    const Ms3dFile f = mustRead(buildTiny(spec).data);
    QCOMPARE(f.joints[1].name, tiny::longJointName);
    QCOMPARE(f.joints[1].name.size(), 32);
    QCOMPARE(f.joints[1].parentName, QByteArray("root")); // the next field is intact
}

void TestMs3dReader::unknownSubVersionKeptAsTail()
{
    TinySpec spec;
    spec.vertexExtraSubVersion = 7;
    const Bytes b = buildTiny(spec);
    QStringList warnings;
    const Ms3dFile f = mustRead(b.data, &warnings);
    QVERIFY(f.comments.present);
    QVERIFY(!f.vertexExtra.present);
    QVERIFY(!f.jointExtra.present);
    QVERIFY(!f.modelExtra.present);
    QCOMPARE(f.unparsedTailOffset, b.at["vertex extra"]);
    QCOMPARE(f.unparsedTail, b.data.mid(b.at["vertex extra"]));
    QCOMPARE(warnings.size(), 1);
    QVERIFY2(warnings[0].contains(QStringLiteral("unknown sub-version 7")),
             qPrintable(warnings[0]));
    QCOMPARE(sizeFromIdentity(f), b.data.size());
}

void TestMs3dReader::bytesAfterModelExtraKept()
{
    TinySpec spec;
    spec.trailing = "xyz";
    const Bytes b = buildTiny(spec);
    QStringList warnings;
    const Ms3dFile f = mustRead(b.data, &warnings);
    QVERIFY(f.modelExtra.present);
    QCOMPARE(f.unparsedTail, QByteArray("xyz"));
    QCOMPARE(f.unparsedTailOffset, b.data.size() - 3);
    QCOMPARE(warnings.size(), 1);
}

void TestMs3dReader::unknownParentIsWarning()
{
    Bytes b = buildTiny();
    std::memcpy(b.data.data() + b.at["joint 1 parent"], "none\0", 5);
    QStringList warnings;
    const Ms3dFile f = mustRead(b.data, &warnings);
    QCOMPARE(f.joints[1].parentName, QByteArray("none"));
    QCOMPARE(warnings, QStringList(QStringLiteral(
                           "joint 'arm': parent 'none' not found; treated as a root")));
}

void TestMs3dReader::caseInsensitiveParent()
{
    Bytes b = buildTiny();
    std::memcpy(b.data.data() + b.at["joint 1 parent"], "ROOT", 4);
    QStringList warnings;
    const Ms3dFile f = mustRead(b.data, &warnings);
    QList<int> parents;
    QVERIFY(resolveMs3dParents(f, QString(), &parents, nullptr, nullptr));
    QCOMPARE(parents, QList<int>({-1, 0}));
    QCOMPARE(warnings.size(), 1);
    QCOMPARE(f.joints[1].parentName, QByteArray("ROOT")); // kept as written
}

void TestMs3dReader::cycleFails()
{
    Bytes b = buildTiny();
    // root's parent = arm, arm's parent = root.
    const qint64 rootParent = b.at["joint 0 parent"];
    std::memcpy(b.data.data() + rootParent, "arm", 3);
    Ms3dFile f;
    IoError error;
    QVERIFY(!readMs3d(b.data, QStringLiteral("cycle.ms3d"), &f, &error, nullptr));
    QCOMPARE(error.file, QStringLiteral("cycle.ms3d"));
    QCOMPARE(error.section, QStringLiteral("joints"));
    QCOMPARE(error.offset, b.at["joint 0 parent"] - 33); // the record of joint 0
    QVERIFY2(error.reason.contains(QStringLiteral("'root'")), qPrintable(error.reason));
    // A joint that is its own parent is a cycle too.
    b = buildTiny();
    std::memcpy(b.data.data() + b.at["joint 1 parent"], "arm\0", 4);
    QVERIFY(!readMs3d(b.data, QStringLiteral("self.ms3d"), &f, &error, nullptr));
    QCOMPARE(error.offset, b.at["joint 1 parent"] - 33);
}

void TestMs3dReader::failureLeavesOutputUntouched()
{
    Ms3dFile out;
    out.keyframer.fps = 99;
    out.vertices.resize(7);
    const Ms3dFile before = out;
    QByteArray bytes = buildTiny().data;
    bytes.chop(5); // truncated inside the model extra block
    IoError error;
    QStringList warnings;
    QVERIFY(!readMs3d(bytes, QStringLiteral("short.ms3d"), &out, &error, &warnings));
    QVERIFY(out == before);
    QCOMPARE(error.section, QStringLiteral("model extra"));
    QVERIFY(error.message().startsWith(QStringLiteral("short.ms3d: model extra at byte ")));
}

void TestMs3dReader::missingFile()
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("nothing.ms3d"));
    Ms3dFile f;
    IoError error;
    QVERIFY(!readMs3dFile(path, &f, &error, nullptr));
    QCOMPARE(error.file, path);
    QVERIFY(!error.reason.isEmpty());
    // And a file that does exist goes through the same parser.
    QFile file(path);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write(buildTiny().data);
    file.close();
    QVERIFY(readMs3dFile(path, &f, &error, nullptr));
    QCOMPARE(f.joints.size(), tiny::J);
}

QTEST_GUILESS_MAIN(TestMs3dReader)
#include "tst_ms3dreader.moc"
