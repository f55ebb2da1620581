// Damaged-file corpus for the MS3D reader, generated here from valid hand-built files (and from
// the real samples when ../shared is present): truncations, huge counts, out-of-range indices,
// NaN/Inf, negative lengths, parent cycles, bad magic/version, random bytes and byte flips.
// Every input must either read (and then write and read back as a fixed point) or fail with
// an IoError naming the file, a section and an offset inside the file; *out stays untouched.
// Runs under the ASan preset in CI, so the sizes keep it to a few seconds.

#include "ms3dsamples.h"
#include "ms3dtestbytes.h"
#include "tests/skiporfail.h"

#include "model/io/ms3dreader.h"
#include "model/io/ms3dwriter.h"

#include <QRandomGenerator>
#include <QSet>
#include <QTest>

#include <limits>

using namespace marionette;
using namespace ms3dtest;

namespace {

const QString kName = QStringLiteral("damaged.ms3d");

const QSet<QString> &knownSections()
{
    static const QSet<QString> sections = {
        QStringLiteral("header"),      QStringLiteral("vertices"),   QStringLiteral("triangles"),
        QStringLiteral("groups"),      QStringLiteral("materials"),  QStringLiteral("keyframer"),
        QStringLiteral("joints"),      QStringLiteral("comments"),   QStringLiteral("vertex extra"),
        QStringLiteral("joint extra"), QStringLiteral("model extra")};
    return sections;
}

/// Outcome of one damaged input.
struct Outcome
{
    bool ok = false;
    IoError error;
};

/// The contract every input must meet; returns the outcome for further assertions.
Outcome check(const QByteArray &bytes, const char *label)
{
    Ms3dFile out;
    out.keyframer.totalFrames = -4242; // marker: must survive a failed read
    IoError error;
    QStringList warnings;
    Outcome outcome;
    outcome.ok = readMs3d(bytes, kName, &out, &error, &warnings);
    outcome.error = error;
    if (!outcome.ok) {
        if (error.file != kName || !knownSections().contains(error.section) || error.offset < 0 ||
            error.offset > bytes.size() || error.reason.isEmpty())
            qFatal("%s: bad error (file '%s', section '%s', offset %lld of %lld, reason '%s')",
                   label, qPrintable(error.file), qPrintable(error.section),
                   qlonglong(error.offset), qlonglong(bytes.size()), qPrintable(error.reason));
        if (out.keyframer.totalFrames != -4242 || !out.vertices.isEmpty())
            qFatal("%s: a failed read changed its output", label);
        return outcome;
    }
    // Accepted input: the writer takes it too (unless a name fills its whole field, which the
    // writer refuses rather than truncates) and the result is a fixed point.
    QStringList writeWarnings;
    const QByteArray written = writeMs3d(out, {}, &writeWarnings);
    if (written.isEmpty()) {
        if (writeWarnings.isEmpty() ||
            !writeWarnings.first().contains(QStringLiteral("bytes long")))
            qFatal("%s: read succeeded but the writer refused: %s", label,
                   qPrintable(writeWarnings.join(QLatin1Char(' '))));
        return outcome;
    }
    Ms3dFile again;
    if (!readMs3d(written, kName, &again, &error, nullptr))
        qFatal("%s: the writer produced a file the reader refuses: %s", label,
               qPrintable(error.message()));
    if (writeMs3d(again) != written)
        qFatal("%s: write → read → write is not a fixed point", label);
    return outcome;
}

/// A read-only view of the first n bytes, without copying.
QByteArray prefix(const QByteArray &bytes, qsizetype n)
{
    return QByteArray::fromRawData(bytes.constData(), n);
}

/// Section starts of a parsed file, computed from the §2 layout (independently of the reader).
QList<QPair<QString, qint64>> sectionStarts(const Ms3dFile &f)
{
    QList<QPair<QString, qint64>> starts;
    qint64 at = 0;
    starts.append({QStringLiteral("header"), at});
    at += 14;
    starts.append({QStringLiteral("vertices"), at});
    at += 2 + 15 * f.vertices.size();
    starts.append({QStringLiteral("triangles"), at});
    at += 2 + 70 * f.triangles.size();
    starts.append({QStringLiteral("groups"), at});
    at += 2;
    for (const Ms3dGroup &g : f.groups)
        at += 36 + 2 * g.triangleIndices.size();
    starts.append({QStringLiteral("materials"), at});
    at += 2 + 361 * f.materials.size();
    starts.append({QStringLiteral("keyframer"), at});
    at += 12;
    starts.append({QStringLiteral("joints"), at});
    at += 2;
    for (const Ms3dJoint &j : f.joints)
        at += 93 + 16 * (j.rotationKeys.size() + j.translationKeys.size());
    if (f.comments.present) {
        starts.append({QStringLiteral("comments"), at});
        at += 4;
        for (const auto *list :
             {&f.comments.groupComments, &f.comments.materialComments, &f.comments.jointComments}) {
            at += 4;
            for (const Ms3dComment &c : *list)
                at += 8 + c.text.size();
        }
        at += 4 + (f.comments.hasModelComment ? 4 + f.comments.modelComment.size() : 0);
    }
    if (f.vertexExtra.present) {
        starts.append({QStringLiteral("vertex extra"), at});
        at += 4 + f.vertices.size() * (f.vertexExtra.subVersion == 1   ? 6
                                       : f.vertexExtra.subVersion == 2 ? 10
                                                                       : 14);
    }
    if (f.jointExtra.present) {
        starts.append({QStringLiteral("joint extra"), at});
        at += 4 + 12 * f.joints.size();
    }
    if (f.modelExtra.present) {
        starts.append({QStringLiteral("model extra"), at});
        at += 16;
    }
    starts.append({QStringLiteral("end"), at});
    return starts;
}

/// The section holding byte `cut` (a cut at a section start belongs to that section).
QString sectionAt(const QList<QPair<QString, qint64>> &starts, qint64 cut)
{
    QString name = starts.first().first;
    for (const auto &s : starts)
        if (s.second <= cut && s.first != QLatin1String("end"))
            name = s.first;
    return name;
}

/// Offsets where the file may end cleanly: after the joints and after each whole block.
QSet<qint64> cleanEnds(const QList<QPair<QString, qint64>> &starts)
{
    QSet<qint64> ends;
    for (qsizetype i = 0; i < starts.size(); ++i) {
        const QString &name = starts[i].first;
        if (name == QLatin1String("comments") || name == QLatin1String("vertex extra") ||
            name == QLatin1String("joint extra") || name == QLatin1String("model extra") ||
            name == QLatin1String("end"))
            ends.insert(starts[i].second);
    }
    return ends;
}

Ms3dFile mustRead(const QByteArray &bytes)
{
    Ms3dFile f;
    IoError error;
    if (!readMs3d(bytes, kName, &f, &error, nullptr))
        qFatal("valid input refused: %s", qPrintable(error.message()));
    return f;
}

void expectFailure(const QByteArray &bytes, const char *label, const QString &section,
                   qint64 offset)
{
    const Outcome o = check(bytes, label);
    QVERIFY2(!o.ok, label);
    QVERIFY2(
        o.error.section == section,
        qPrintable(QStringLiteral("%1: section %2, expected %3 (%4)")
                       .arg(QLatin1String(label), o.error.section, section, o.error.message())));
    if (offset >= 0)
        QVERIFY2(o.error.offset == offset,
                 qPrintable(QStringLiteral("%1: offset %2, expected %3 (%4)")
                                .arg(QLatin1String(label))
                                .arg(o.error.offset)
                                .arg(offset)
                                .arg(o.error.message())));
}

} // namespace

class TestMs3dCorpus : public QObject
{
    Q_OBJECT

private slots:
    void truncatedAtEveryByte_data();
    void truncatedAtEveryByte();
    void truncatedSamples();
    void hugeCounts();
    void indicesOutOfRange();
    void nonFiniteFloats();
    void negativeAndBadCommentFields();
    void parentCycles();
    void badMagicAndVersion();
    void unknownSubVersionsRead();
    void randomBytes();
    void byteFlips();
    void byteFlipsOnSamples();
};

void TestMs3dCorpus::truncatedAtEveryByte_data()
{
    QTest::addColumn<int>("subVersion");
    QTest::addColumn<bool>("comments");
    QTest::addRow("vertex extra 1, comments") << 1 << true;
    QTest::addRow("vertex extra 2, comments") << 2 << true;
    QTest::addRow("vertex extra 3, no comments") << 3 << false;
}

void TestMs3dCorpus::truncatedAtEveryByte()
{
    QFETCH(int, subVersion);
    QFETCH(bool, comments);
    TinySpec spec;
    spec.vertexExtraSubVersion = subVersion;
    spec.comments = comments;
    const QByteArray full = buildTiny(spec).data;
    const auto starts = sectionStarts(mustRead(full));
    QCOMPARE(starts.last().second, full.size());
    const QSet<qint64> clean = cleanEnds(starts);
    for (qsizetype n = 0; n <= full.size(); ++n) {
        const QByteArray cut = prefix(full, n);
        const QByteArray label = "cut at " + QByteArray::number(n);
        const Outcome o = check(cut, label.constData());
        if (clean.contains(n)) {
            QVERIFY2(o.ok, qPrintable(o.error.message()));
            continue;
        }
        QVERIFY2(!o.ok, label.constData());
        QCOMPARE(o.error.section, sectionAt(starts, n));
        QVERIFY(o.error.offset <= n);
        QVERIFY2(o.error.reason.contains(QStringLiteral("truncated")),
                 qPrintable(o.error.message()));
    }
}

void TestMs3dCorpus::truncatedSamples()
{
    const QStringList paths = presentSamplePaths();
    if (paths.isEmpty())
        MARIONETTE_SKIP(qPrintable(QStringLiteral("no sample found in %1").arg(sharedSampleDir())));
    QRandomGenerator rng(4711);
    for (const QString &path : paths) {
        const QByteArray full = readAllBytes(path);
        const auto starts = sectionStarts(mustRead(full));
        QCOMPARE(starts.last().second, full.size());
        const QSet<qint64> clean = cleanEnds(starts);
        QList<qint64> cuts;
        for (const auto &s : starts)
            for (qint64 d = -2; d <= 2; ++d)
                if (s.second + d >= 0 && s.second + d <= full.size())
                    cuts.append(s.second + d);
        for (int i = 0; i < 120; ++i)
            cuts.append(rng.bounded(qint64(full.size())));
        for (qint64 n : cuts) {
            const QByteArray label = path.toUtf8() + " cut at " + QByteArray::number(n);
            const Outcome o = check(prefix(full, n), label.constData());
            QVERIFY2(o.ok == clean.contains(n), label.constData());
            if (!o.ok) {
                QCOMPARE(o.error.section, sectionAt(starts, n));
                QVERIFY(o.error.offset <= n);
            }
        }
    }
}

void TestMs3dCorpus::hugeCounts()
{
    const Bytes b = buildTiny();
    struct Case
    {
        const char *field;
        int bits;
        quint32 value;
        const char *section;
    };
    const Case cases[] = {
        {"vertices", 16, 0xFFFF, "vertices"},
        {"vertices", 16, 65534, "vertices"},
        {"triangles", 16, 0xFFFF, "triangles"},
        {"triangles", 16, 60000, "triangles"},
        {"groups", 16, 0xFFFF, "groups"},
        {"groups", 16, 255, "groups"},
        {"group 0 count", 16, 0xFFFF, "groups"},
        {"materials", 16, 129, "materials"},
        {"materials", 16, 128, "materials"},
        {"joints", 16, 0xFFFF, "joints"},
        {"joints", 16, 128, "joints"},
        {"joint 0 key counts", 16, 0xFFFF, "joints"},
        {"group comment count", 32, 0x7FFFFFFF, "comments"},
        {"material comment count", 32, 0x10000000, "comments"},
        {"joint comment count", 32, 3, "comments"},
        {"group comment length", 32, 0x7FFFFFFF, "comments"},
        {"model comment length", 32, 0x7FFFFFF0, "comments"},
    };
    for (const Case &c : cases) {
        QByteArray bytes = b.data;
        const qint64 at = b.at.value(QString::fromLatin1(c.field), -1);
        QVERIFY2(at >= 0, c.field);
        if (c.bits == 16)
            patch16(&bytes, at, quint16(c.value));
        else
            patch32(&bytes, at, c.value);
        const QByteArray label = QByteArray(c.field) + " = " + QByteArray::number(c.value);
        expectFailure(bytes, label.constData(), QString::fromLatin1(c.section), -1);
    }
}

void TestMs3dCorpus::indicesOutOfRange()
{
    const Bytes b = buildTiny();
    struct Case
    {
        const char *field;
        int bits;
        qint32 value;
        const char *section;
    };
    const Case cases[] = {
        {"triangle 0 index 0", 16, 4, "triangles"}, {"triangle 1 index 2", 16, 0xFFFF, "triangles"},
        {"triangle 1 group", 8, 1, "triangles"},    {"group 0 triangle 2", 16, 2, "groups"},
        {"group 0 material", 8, 1, "groups"},       {"group 0 material", 8, -2, "groups"},
        {"vertex 1 bone", 8, 2, "vertices"},        {"vertex 2 bone", 8, -7, "vertices"},
        {"vertex extra 2", 8, 2, "vertex extra"},   {"vertex extra 3", 8, -128, "vertex extra"},
        {"group comment index", 32, 1, "comments"}, {"material comment index", 32, -1, "comments"},
        {"joint comment index", 32, 2, "comments"},
    };
    for (const Case &c : cases) {
        QByteArray bytes = b.data;
        const qint64 at = b.at.value(QString::fromLatin1(c.field), -1);
        QVERIFY2(at >= 0, c.field);
        if (c.bits == 8)
            bytes[at] = char(c.value);
        else if (c.bits == 16)
            patch16(&bytes, at, quint16(c.value));
        else
            patch32(&bytes, at, quint32(c.value));
        const QByteArray label = QByteArray(c.field) + " = " + QByteArray::number(c.value);
        expectFailure(bytes, label.constData(), QString::fromLatin1(c.section), at);
    }
}

void TestMs3dCorpus::nonFiniteFloats()
{
    const Bytes b = buildTiny();
    struct Case
    {
        const char *field;
        int index; // float number within the field
        const char *section;
    };
    const Case cases[] = {
        {"vertex 2 position", 1, "vertices"},
        {"triangle 1 normal", 5, "triangles"},
        {"triangle 0 s", 2, "triangles"},
        {"triangle 1 t", 0, "triangles"},
        {"material 0 ambient", 13, "materials"},
        {"material 0 ambient", 17, "materials"},
        {"keyframer", 0, "keyframer"},
        {"keyframer", 1, "keyframer"},
        {"joint 1 rotation", 1, "joints"},
        {"joint 0 rotation", 4, "joints"},
        {"joint 0 rotation key 1 time", 0, "joints"},
        {"joint 1 rotation key 0 value", 2, "joints"},
        {"joint 0 translation key 0 time", 0, "joints"},
        {"joint 0 translation key 0 value", 1, "joints"},
        {"joint extra 1", 2, "joint extra"},
        {"model extra joint size", 0, "model extra"},
        {"model extra alpha ref", 0, "model extra"},
    };
    const quint32 patterns[] = {0x7FC00000u /* NaN */, 0xFF800000u /* -Inf */,
                                0x7F800000u /* +Inf */, 0x7F800001u /* signalling NaN */};
    for (const Case &c : cases)
        for (quint32 pattern : patterns) {
            QByteArray bytes = b.data;
            const qint64 at = b.at.value(QString::fromLatin1(c.field), -1) + 4 * c.index;
            QVERIFY2(at >= 4 * c.index, c.field);
            patch32(&bytes, at, pattern);
            const QByteArray label = QByteArray(c.field) + " float " + QByteArray::number(c.index) +
                                     " = 0x" + QByteArray::number(pattern, 16);
            expectFailure(bytes, label.constData(), QString::fromLatin1(c.section), at);
        }
}

void TestMs3dCorpus::negativeAndBadCommentFields()
{
    const Bytes b = buildTiny();
    for (const char *field :
         {"group comment length", "material comment length", "joint comment length",
          "model comment length", "group comment count", "joint comment count"}) {
        QByteArray bytes = b.data;
        patch32(&bytes, b.at[QString::fromLatin1(field)], quint32(-1));
        expectFailure(bytes, field, QStringLiteral("comments"), b.at[QString::fromLatin1(field)]);
    }
    QByteArray bytes = b.data;
    patch32(&bytes, b.at["model comment flag"], 2);
    expectFailure(bytes, "model comment flag 2", QStringLiteral("comments"),
                  b.at["model comment flag"]);
}

void TestMs3dCorpus::parentCycles()
{
    Bytes b = buildTiny();
    QByteArray bytes = b.data;
    std::memcpy(bytes.data() + b.at["joint 0 parent"], "arm", 3);
    expectFailure(bytes, "two-joint cycle", QStringLiteral("joints"), b.at["joint 0 parent"] - 33);
    bytes = b.data;
    std::memcpy(bytes.data() + b.at["joint 1 parent"], "arm\0", 4);
    expectFailure(bytes, "self parent", QStringLiteral("joints"), b.at["joint 1 parent"] - 33);
    // A case-insensitive match can close a cycle too.
    bytes = b.data;
    std::memcpy(bytes.data() + b.at["joint 0 parent"], "ARM", 3);
    expectFailure(bytes, "case-insensitive cycle", QStringLiteral("joints"),
                  b.at["joint 0 parent"] - 33);
}

void TestMs3dCorpus::badMagicAndVersion()
{
    const QByteArray good = buildTiny().data;
    for (int i = 0; i < 10; ++i) {
        QByteArray bytes = good;
        bytes[i] = char(bytes[i] ^ 0x20);
        expectFailure(bytes, "bad magic", QStringLiteral("header"), 0);
    }
    for (qint32 version : {0, 1, 2, 5, -1, 0x34000000}) {
        QByteArray bytes = good;
        patch32(&bytes, 10, quint32(version));
        expectFailure(bytes, "bad version", QStringLiteral("header"), 10);
    }
    expectFailure(QByteArray(), "empty file", QStringLiteral("header"), 0);
    expectFailure(QByteArray("MS3D000000"), "magic only", QStringLiteral("header"), 0);
}

void TestMs3dCorpus::unknownSubVersionsRead()
{
    const Bytes b = buildTiny();
    for (const char *block : {"comments", "vertex extra", "joint extra", "model extra"})
        for (qint32 subVersion : {0, 4, -1, 2560}) {
            QByteArray bytes = b.data;
            patch32(&bytes, b.at[QString::fromLatin1(block)], quint32(subVersion));
            const Outcome o = check(bytes, block);
            QVERIFY2(o.ok, qPrintable(o.error.message()));
        }
}

void TestMs3dCorpus::randomBytes()
{
    QRandomGenerator rng(1234567);
    const QByteArray tinyFile = buildTiny().data;
    TinySpec jointsOnly;
    jointsOnly.ending = Ending::AfterJoints;
    const qint64 jointsEnd = buildTiny(jointsOnly).data.size();
    for (int i = 0; i < 3000; ++i) {
        const int length = int(rng.bounded(600));
        QByteArray bytes(length, '\0');
        for (char &c : bytes)
            c = char(rng.bounded(256));
        switch (i % 3) {
        case 0: // pure noise
            break;
        case 1: // a valid header, then noise
            bytes.prepend(tinyFile.left(14));
            break;
        case 2: // everything up to the joints valid, noise in the extension blocks
            bytes.prepend(tinyFile.left(jointsEnd));
            break;
        }
        check(bytes, "random bytes");
    }
}

void TestMs3dCorpus::byteFlips()
{
    QRandomGenerator rng(99);
    for (int variant = 0; variant < 3; ++variant) {
        TinySpec spec;
        spec.vertexExtraSubVersion = variant + 1;
        const QByteArray good = buildTiny(spec).data;
        // Every byte set to 0x00, 0xFF and flipped in its top bit.
        for (qsizetype at = 0; at < good.size(); ++at)
            for (int pattern = 0; pattern < 3; ++pattern) {
                QByteArray bytes = good;
                bytes[at] = pattern == 0   ? '\0'
                            : pattern == 1 ? char(0xFF)
                                           : char(bytes[at] ^ 0x80);
                check(bytes, "single byte");
            }
        // Then random multi-byte flips.
        for (int i = 0; i < 1500; ++i) {
            QByteArray bytes = good;
            const int flips = 1 + int(rng.bounded(4));
            for (int k = 0; k < flips; ++k)
                bytes[rng.bounded(qint64(bytes.size()))] ^= char(1 << rng.bounded(8));
            check(bytes, "random flips");
        }
    }
}

void TestMs3dCorpus::byteFlipsOnSamples()
{
    const QStringList paths = presentSamplePaths();
    if (paths.isEmpty())
        MARIONETTE_SKIP(qPrintable(QStringLiteral("no sample found in %1").arg(sharedSampleDir())));
    QRandomGenerator rng(2024);
    for (const QString &path : paths) {
        QByteArray bytes = readAllBytes(path);
        // Small files get more flips, the 1.4 MB Woman4 fewer (ASan time budget). The bytes
        // are flipped in place and flipped back, so a big file is not copied each time.
        const int count = bytes.size() > 1000000 ? 40 : 160;
        for (int i = 0; i < count; ++i) {
            qint64 at[3];
            char mask[3];
            const int flips = 1 + int(rng.bounded(3));
            for (int k = 0; k < flips; ++k) {
                at[k] = rng.bounded(qint64(bytes.size()));
                mask[k] = char(1 << rng.bounded(8));
                bytes[at[k]] ^= mask[k];
            }
            check(bytes, qPrintable(path));
            for (int k = flips - 1; k >= 0; --k)
                bytes[at[k]] ^= mask[k];
        }
    }
}

QTEST_GUILESS_MAIN(TestMs3dCorpus)
#include "tst_ms3dcorpus.moc"
