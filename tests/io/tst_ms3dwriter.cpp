// The raw MS3D writer: lossless round trips on every sample and generated model, a fixed point
// after one write, byte layout equal to an independently hand-built file, compatible export,
// refusal of what does not fit, atomic saves.

#include "ms3dsamples.h"
#include "ms3dtestbytes.h"
#include "tests/skiporfail.h"

#include "model/io/ms3dreader.h"
#include "model/io/ms3dsamplegenerator.h"
#include "model/io/ms3dweights.h"
#include "model/io/ms3dwriter.h"
#include "ms3dnormalized.h"

#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <csignal>
#include <limits>
#include <sys/resource.h>
#include <unistd.h>

using namespace marionette;
using namespace ms3dtest;

namespace {

Ms3dFile mustRead(const QByteArray &bytes)
{
    Ms3dFile file;
    IoError error;
    if (!readMs3d(bytes, QStringLiteral("test.ms3d"), &file, &error, nullptr))
        qFatal("read failed: %s", qPrintable(error.message()));
    return file;
}

/// Field-by-field report of the first difference (QCOMPARE cannot print an Ms3dFile).
QString firstDifference(const Ms3dFile &a, const Ms3dFile &b)
{
    if (a.version != b.version)
        return QStringLiteral("version");
    if (a.vertices != b.vertices)
        return QStringLiteral("vertices");
    if (a.triangles != b.triangles)
        return QStringLiteral("triangles");
    if (a.groups != b.groups)
        return QStringLiteral("groups");
    if (a.materials != b.materials)
        return QStringLiteral("materials");
    if (!(a.keyframer == b.keyframer))
        return QStringLiteral("keyframer");
    if (a.joints != b.joints)
        return QStringLiteral("joints");
    if (!(a.comments == b.comments))
        return QStringLiteral("comments");
    if (!(a.vertexExtra == b.vertexExtra))
        return QStringLiteral("vertex extra");
    if (!(a.jointExtra == b.jointExtra))
        return QStringLiteral("joint extra");
    if (!(a.modelExtra == b.modelExtra))
        return QStringLiteral("model extra");
    if (a.unparsedTail != b.unparsedTail)
        return QStringLiteral("tail");
    return QString();
}

/// read → write → read equality, influences equality, and write → read → write fixed point.
void checkRoundTrip(const QByteArray &original)
{
    const Ms3dFile first = mustRead(original);
    QStringList warnings;
    const QByteArray written = writeMs3d(first, {}, &warnings);
    QVERIFY2(!written.isEmpty(), qPrintable(warnings.join(QLatin1Char('\n'))));
    const Ms3dFile second = mustRead(written);
    const Ms3dFile expected = ms3dtest::normalized(first);
    QVERIFY2(second == expected, qPrintable(firstDifference(second, expected)));
    const int scale = ms3dWeightScale(first.vertexExtra);
    for (int i = 0; i < first.vertices.size(); ++i)
        QCOMPARE(ms3dVertexInfluences(second, i, 100), ms3dVertexInfluences(first, i, scale));
    // A fixed point: writing what was read back gives the same bytes.
    QCOMPARE(writeMs3d(second), written);
    if (first.version == 4 && (!first.vertexExtra.present || first.vertexExtra.subVersion == 2))
        QCOMPARE(written.size(), original.size() - first.unparsedTail.size());
}

QString limitProblem(const Ms3dFile &f)
{
    QString problem;
    if (checkMs3dLimits(f, &problem))
        return QString();
    return problem;
}

} // namespace

class TestMs3dWriter : public QObject
{
    Q_OBJECT

private slots:
    void samplesRoundTrip_data();
    void samplesRoundTrip();
    void generatedRoundTrip_data();
    void generatedRoundTrip();
    void tinyVariantsRoundTrip_data();
    void tinyVariantsRoundTrip();
    void bytesMatchHandBuiltFile();
    void scale255ConvertedToPercents();
    void referenceCountRecomputed();
    void unparsedTailNotWritten();
    void compatibleDropsComments();
    void limitsRefused_data();
    void limitsRefused();
    void refusedWriteLeavesFile();
    void atomicSaveKeepsOldFile();
};

void TestMs3dWriter::samplesRoundTrip_data()
{
    QTest::addColumn<QString>("path");
    for (const SampleFacts &s : kSamples)
        QTest::addRow("%s", s.file) << samplePath(s);
}

void TestMs3dWriter::samplesRoundTrip()
{
    QFETCH(QString, path);
    if (!QFile::exists(path))
        MARIONETTE_SKIP(qPrintable(QStringLiteral("%1 missing (../shared test data or Debian's "
                                                  "assimp-testmodels not there)")
                                       .arg(path)));
    checkRoundTrip(readAllBytes(path));
}

void TestMs3dWriter::generatedRoundTrip_data()
{
    QTest::addColumn<int>("rings");
    QTest::addColumn<int>("segments");
    QTest::addColumn<int>("joints");
    QTest::addColumn<bool>("comments");
    QTest::addRow("benchmark model 16000 V") << 160 << 100 << 32 << true;
    QTest::addRow("small, 4 joints") << 8 << 6 << 4 << true;
    QTest::addRow("no joints, no comments") << 5 << 4 << 0 << false;
    QTest::addRow("128 joints") << 64 << 8 << 128 << false;
}

void TestMs3dWriter::generatedRoundTrip()
{
    QFETCH(int, rings);
    QFETCH(int, segments);
    QFETCH(int, joints);
    QFETCH(bool, comments);
    Ms3dSampleOptions options;
    options.rings = rings;
    options.segments = segments;
    options.joints = joints;
    options.comments = comments;
    const Ms3dFile model = generateMs3dSample(options);
    QCOMPARE(model.vertices.size(), rings * segments);
    QCOMPARE(model.triangles.size(), 2 * rings * segments);
    QString problem;
    QVERIFY2(checkMs3dLimits(model, &problem), qPrintable(problem));
    const QByteArray bytes = writeMs3d(model);
    // The generated structure itself survives (it is already normalised).
    const Ms3dFile back = mustRead(bytes);
    QVERIFY2(back == ms3dtest::normalized(model),
             qPrintable(firstDifference(back, ms3dtest::normalized(model))));
    checkRoundTrip(bytes);
}

void TestMs3dWriter::tinyVariantsRoundTrip_data()
{
    QTest::addColumn<int>("ending");
    QTest::addColumn<int>("subVersion");
    QTest::addColumn<int>("version");
    for (int e = 0; e <= int(Ending::AfterModelExtra); ++e)
        for (int sv = 1; sv <= 3; ++sv)
            QTest::addRow("ending %d, vertex extra %d", e, sv) << e << sv << 4;
    QTest::addRow("version 3") << int(Ending::AfterModelExtra) << 2 << 3;
}

void TestMs3dWriter::tinyVariantsRoundTrip()
{
    QFETCH(int, ending);
    QFETCH(int, subVersion);
    QFETCH(int, version);
    TinySpec spec;
    spec.ending = Ending(ending);
    spec.vertexExtraSubVersion = subVersion;
    spec.version = version;
    checkRoundTrip(buildTiny(spec).data);
}

void TestMs3dWriter::bytesMatchHandBuiltFile()
{
    // The hand-built file uses the layout the writer must produce, except for the garbage
    // `extra` values, which the writer zeroes.
    const Bytes b = buildTiny();
    QByteArray expected = b.data;
    for (int i = 0; i < tiny::V; ++i)
        patch32(&expected, b.at[QStringLiteral("vertex extra %1").arg(i)] + 6, 0);
    QCOMPARE(writeMs3d(mustRead(b.data)), expected);
}

void TestMs3dWriter::scale255ConvertedToPercents()
{
    TinySpec spec;
    spec.vertexExtraSubVersion = 1;
    spec.scale255Weights = true;
    const Ms3dFile first = mustRead(buildTiny(spec).data);
    const Ms3dFile second = mustRead(writeMs3d(first));
    QCOMPARE(second.vertexExtra.subVersion, 2);
    QCOMPARE(ms3dWeightScale(second.vertexExtra), 100);
    // 178/255 = 69.8 % and 77/255 = 30.2 % become 70 / 30, strongest first.
    QCOMPARE(second.vertices[2].boneId, qint8(1));
    QCOMPARE(second.vertexExtra.records[2].weights[0], quint8(70));
    QCOMPARE(second.vertexExtra.records[2].weights[1], quint8(30));
    checkRoundTrip(buildTiny(spec).data);
    // The influences as decoded on the 0..255 scale are kept exactly.
    for (int i = 0; i < tiny::V; ++i)
        QVERIFY(ms3dVertexInfluences(second, i, 100) == ms3dVertexInfluences(first, i, 255));
}

void TestMs3dWriter::referenceCountRecomputed()
{
    Ms3dFile f = mustRead(buildTiny().data);
    f.vertices[0].referenceCount = 77; // wrong on purpose
    const Ms3dTriangle t = f.triangles[0];
    for (int i = 0; i < 300; ++i) {
        f.triangles.append(t);
        f.groups[0].triangleIndices.append(quint16(f.triangles.size() - 1));
    }
    const Ms3dFile back = mustRead(writeMs3d(f));
    QCOMPARE(back.vertices[0].referenceCount, quint8(255)); // 302 corners use it: saturated
    QCOMPARE(back.vertices[3].referenceCount, quint8(1));
}

void TestMs3dWriter::unparsedTailNotWritten()
{
    TinySpec spec;
    spec.trailing = "future data";
    const Ms3dFile f = mustRead(buildTiny(spec).data);
    QStringList warnings;
    const QByteArray bytes = writeMs3d(f, {}, &warnings);
    QCOMPARE(bytes.size(), buildTiny().data.size());
    QCOMPARE(warnings.size(), 1);
    QVERIFY2(warnings[0].contains(QStringLiteral("11 bytes")), qPrintable(warnings[0]));
}

void TestMs3dWriter::compatibleDropsComments()
{
    const Ms3dFile f = mustRead(buildTiny().data);
    QStringList warnings;
    const QByteArray bytes = writeMs3d(f, Ms3dWriteOptions{true}, &warnings);
    QCOMPARE(warnings.size(), 1);
    QVERIFY2(warnings[0].contains(QStringLiteral("4 comment")), qPrintable(warnings[0]));
    const Ms3dFile back = mustRead(bytes);
    QVERIFY(back.comments.present);
    QVERIFY(back.comments.isEmpty());
    // Weights, colours and model extras stay.
    QVERIFY(back.vertexExtra == ms3dtest::normalized(f).vertexExtra);
    QVERIFY(back.jointExtra == f.jointExtra);
    QVERIFY(back.modelExtra == f.modelExtra);
    // The comment block is exactly sub-version 1 and four zero ints (20 bytes).
    const Bytes b = buildTiny();
    QCOMPARE(bytes.mid(b.at["comments"], 20), QByteArray("\x01\0\0\0", 4) + QByteArray(16, '\0'));
}

void TestMs3dWriter::limitsRefused_data()
{
    QTest::addColumn<int>("mutation");
    QTest::addColumn<QString>("message");
    const char *rows[][2] = {
        {"70000 vertices", "70000 vertices: MS3D holds at most 65534"},
        {"65535 triangles", "65535 triangles: MS3D holds at most 65534"},
        {"256 groups", "256 groups: MS3D holds at most 255"},
        {"129 materials", "129 materials: MS3D holds at most 128"},
        {"129 joints", "129 joints: MS3D holds at most 128"},
        {"long joint name",
         "joint name 'arm_with_a_name_of_32_characters' is 32 bytes long: MS3D holds at most 31"},
        {"long texture", "is 128 bytes long: MS3D holds at most 127"},
        {"NUL in name", "contains a NUL byte"},
        {"bad vertex index", "triangle 1 vertex: index 4 is out of range (4 vertices)"},
        {"bad group index", "triangle 0 group: index 1 is out of range (1 groups)"},
        {"bad material", "group 0 material: index 1 is out of range (1 materials)"},
        {"bad bone", "vertex 2 joint: index 2 is out of range (2 joints)"},
        {"bad extra bone", "vertex 3 extra joint: index -5 is out of range (2 joints)"},
        {"bad comment index", "joint comment 0: index 2 is out of range (2 joints)"},
        {"missing extra records", "the vertex extra block has 3 records for 4 vertices"},
        {"missing colours", "the joint extra block has 1 colours for 2 joints"},
        {"block gap", "the joint extra block is present but the vertex extra block"},
        {"NaN position", "vertex 1: the position is not a finite number"},
        {"Inf key", "joint 'arm': a rest value or key is not a finite number"},
        {"cycle", "joint 'root' is its own ancestor"},
    };
    for (int i = 0; i < int(std::size(rows)); ++i)
        QTest::addRow("%s", rows[i][0]) << i << QString::fromUtf8(rows[i][1]);
}

void TestMs3dWriter::limitsRefused()
{
    QFETCH(int, mutation);
    QFETCH(QString, message);
    Ms3dFile f = mustRead(buildTiny().data);
    QVERIFY(limitProblem(f).isEmpty());
    const float nan = std::numeric_limits<float>::quiet_NaN();
    switch (mutation) {
    case 0:
        f.vertices.resize(70000);
        break;
    case 1:
        f.triangles.resize(65535);
        break;
    case 2:
        f.groups.resize(256);
        break;
    case 3:
        f.materials.resize(129);
        break;
    case 4:
        f.joints.resize(129);
        break;
    case 5:
        f.joints[1].name = tiny::longJointName;
        break;
    case 6:
        f.materials[0].texture = QByteArray(128, 'x');
        break;
    case 7:
        f.groups[0].name = QByteArray("a\0b", 3);
        break;
    case 8:
        f.triangles[1].vertexIndices[2] = 4;
        break;
    case 9:
        f.triangles[0].groupIndex = 1;
        break;
    case 10:
        f.groups[0].materialIndex = 1;
        break;
    case 11:
        f.vertices[2].boneId = 2;
        break;
    case 12:
        f.vertexExtra.records[3].boneIds[2] = -5;
        break;
    case 13:
        f.comments.jointComments[0].index = 2;
        break;
    case 14:
        f.vertexExtra.records.removeLast();
        break;
    case 15:
        f.jointExtra.colors.removeLast();
        break;
    case 16:
        f.vertexExtra.present = false;
        break;
    case 17:
        f.vertices[1].position[1] = nan;
        break;
    case 18:
        f.joints[1].rotationKeys[0].v[2] = std::numeric_limits<float>::infinity();
        break;
    case 19:
        f.joints[0].parentName = "arm";
        break;
    }
    const QString problem = limitProblem(f);
    QVERIFY2(problem.contains(message), qPrintable(problem));
    // writeMs3d refuses too, and says why.
    QStringList warnings;
    QVERIFY(writeMs3d(f, {}, &warnings).isEmpty());
    QCOMPARE(warnings, QStringList(problem));
}

void TestMs3dWriter::refusedWriteLeavesFile()
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("model.ms3d"));
    const Ms3dFile good = mustRead(buildTiny().data);
    IoError error;
    QVERIFY2(writeMs3dFile(path, good, {}, &error, nullptr), qPrintable(error.message()));
    const QByteArray before = readAllBytes(path);
    Ms3dFile bad = good;
    bad.vertices.resize(70000);
    QVERIFY(!writeMs3dFile(path, bad, {}, &error, nullptr));
    QCOMPARE(error.file, path);
    QVERIFY2(error.reason.contains(QStringLiteral("70000 vertices")), qPrintable(error.reason));
    QCOMPARE(readAllBytes(path), before);
}

void TestMs3dWriter::atomicSaveKeepsOldFile()
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("model.ms3d"));
    const Ms3dFile small = mustRead(buildTiny().data);
    IoError error;
    QVERIFY2(writeMs3dFile(path, small, {}, &error, nullptr), qPrintable(error.message()));
    const QByteArray before = readAllBytes(path);
    QCOMPARE(before, writeMs3d(small));
    Ms3dSampleOptions options;
    options.rings = 40;
    options.segments = 20;
    const Ms3dFile big = generateMs3dSample(options);

    // An I/O failure in the middle of the save: a file size limit makes write() fail with
    // EFBIG (this works for root too, unlike a read-only directory).
    struct rlimit old;
    QCOMPARE(getrlimit(RLIMIT_FSIZE, &old), 0);
    const auto oldHandler = std::signal(SIGXFSZ, SIG_IGN);
    struct rlimit limited = old;
    limited.rlim_cur = rlim_t(before.size() + 100);
    QCOMPARE(setrlimit(RLIMIT_FSIZE, &limited), 0);
    const bool saved = writeMs3dFile(path, big, {}, &error, nullptr);
    QCOMPARE(setrlimit(RLIMIT_FSIZE, &old), 0);
    std::signal(SIGXFSZ, oldHandler);
    QVERIFY(!saved);
    QCOMPARE(error.file, path);
    QVERIFY(!error.reason.isEmpty());
    QCOMPARE(readAllBytes(path), before);
    // No temporary file left behind.
    QCOMPARE(QDir(dir.path()).entryList(QDir::Files), QStringList(QStringLiteral("model.ms3d")));

    // A directory that cannot be written (only meaningful when not root).
    if (geteuid() != 0) {
        QFile::setPermissions(dir.path(), QFileDevice::ReadOwner | QFileDevice::ExeOwner);
        QVERIFY(!writeMs3dFile(path, big, {}, &error, nullptr));
        QFile::setPermissions(dir.path(), QFileDevice::ReadOwner | QFileDevice::WriteOwner |
                                              QFileDevice::ExeOwner);
        QCOMPARE(readAllBytes(path), before);
    }
    // An impossible path fails cleanly too.
    QVERIFY(!writeMs3dFile(dir.filePath(QStringLiteral("no/such/dir/model.ms3d")), small, {},
                           &error, nullptr));
    // And a save that works replaces the file.
    QVERIFY2(writeMs3dFile(path, big, {}, &error, nullptr), qPrintable(error.message()));
    QCOMPARE(readAllBytes(path), writeMs3d(big));
}

QTEST_GUILESS_MAIN(TestMs3dWriter)
#include "tst_ms3dwriter.moc"
