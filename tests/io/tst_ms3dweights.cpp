// The §5.3 weight rules: each decoding rule on hand-made records, the recommended encoding,
// and the round-trip property decode(encode(decode(x))) == decode(x) on every vertex of every
// sample (this is what makes weights survive a save).

#include "ms3dsamples.h"
#include "tests/skiporfail.h"

#include "model/io/ms3dreader.h"
#include "model/io/ms3dsamplegenerator.h"
#include "model/io/ms3dweights.h"

#include <QRandomGenerator>
#include <QTest>

#include <limits>

using namespace marionette;
using namespace ms3dtest;

Q_DECLARE_METATYPE(marionette::Ms3dVertexExtraRecord)
Q_DECLARE_METATYPE(marionette::Ms3dInfluences)
Q_DECLARE_METATYPE(marionette::Ms3dEncodedWeights)

namespace {

Ms3dVertexExtraRecord record(std::array<int, 3> ids, std::array<int, 3> weights)
{
    Ms3dVertexExtraRecord r;
    for (int k = 0; k < 3; ++k) {
        r.boneIds[k] = qint8(ids[k]);
        r.weights[k] = quint8(weights[k]);
    }
    return r;
}

Ms3dInfluences influences(std::initializer_list<Ms3dInfluence> list)
{
    Ms3dInfluences result;
    for (const Ms3dInfluence &i : list)
        result.items[result.count++] = i;
    return result;
}

QByteArray describe(const Ms3dInfluences &in)
{
    QByteArray s;
    for (int i = 0; i < in.count; ++i)
        s += QByteArray::number(in.items[i].joint) + ':' + QByteArray::number(in.items[i].weight) +
             ' ';
    return s;
}

} // namespace

class TestMs3dWeights : public QObject
{
    Q_OBJECT

private slots:
    void decodeRules_data();
    void decodeRules();
    void scaleHeuristic();
    void encodeRecommended_data();
    void encodeRecommended();
    void encodeDrops();
    void samplesRoundTrip();
    void randomRoundTrip();
};

void TestMs3dWeights::decodeRules_data()
{
    QTest::addColumn<int>("boneId");
    QTest::addColumn<bool>("hasExtra");
    QTest::addColumn<Ms3dVertexExtraRecord>("extra");
    QTest::addColumn<int>("scale");
    QTest::addColumn<Ms3dInfluences>("expected");
    const Ms3dVertexExtraRecord none;
    QTest::addRow("no extra block: 100 %% on boneId")
        << 3 << false << none << 100 << influences({{3, 1.0f}});
    QTest::addRow("rule 3: all-zero weights = 100 %% on boneId")
        << 3 << true << record({5, 6, 7}, {0, 0, 0}) << 100 << influences({{3, 1.0f}});
    QTest::addRow("(100,0,0) single bone")
        << 2 << true << record({-1, -1, -1}, {100, 0, 0}) << 100 << influences({{2, 1.0f}});
    QTest::addRow("rule 2: an 80/20 split") << 1 << true << record({2, -1, -1}, {80, 20, 0}) << 100
                                            << influences({{1, 0.8f}, {2, 0.2f}});
    QTest::addRow("rule 4: implied 4th weight (Bird's 65/34/1)")
        << 8 << true << record({9, 3, 4}, {40, 30, 20}) << 100
        << influences({{8, 0.4f}, {9, 0.3f}, {3, 0.2f}, {4, 0.1f}});
    QTest::addRow("rule 4: no 4th when boneIds[2] is -1")
        << 8 << true << record({9, 10, -1}, {65, 34, 1}) << 100
        << influences({{8, 0.65f}, {9, 0.34f}, {10, 0.01f}});
    QTest::addRow("rule 7: boneId -1 is unskinned whatever the extras say")
        << -1 << true << record({2, 3, -1}, {0, 60, 40}) << 100 << influences({});
    QTest::addRow("rule 7: boneId -1 with all-zero weights")
        << -1 << true << record({-1, -1, -1}, {0, 0, 0}) << 100 << influences({});
    QTest::addRow("rule 5: a gap does not stop counting (viewer would give 0)")
        << 1 << true << record({2, 3, -1}, {0, 60, 40}) << 100
        << influences({{2, 0.6f}, {3, 0.4f}});
    QTest::addRow("bonesgroup's (0,0,100) with no extra bones: nothing")
        << 0 << true << record({-1, -1, -1}, {0, 0, 100}) << 100 << influences({});
    QTest::addRow("rule 8: weight on a -1 slot renormalised")
        << 4 << true << record({-1, -1, -1}, {50, 50, 0}) << 100 << influences({{4, 1.0f}});
    QTest::addRow("rule 8: duplicates merged") << 4 << true << record({4, 5, -1}, {30, 30, 40})
                                               << 100 << influences({{4, 0.6f}, {5, 0.4f}});
    QTest::addRow("rule 8: sums over 100 normalised")
        << 4 << true << record({5, -1, -1}, {150, 50, 0}) << 100
        << influences({{4, 0.75f}, {5, 0.25f}});
    QTest::addRow("rule 6: 0..255 scale with implied 4th")
        << 1 << true << record({2, -1, 3}, {102, 77, 0}) << 255
        << influences({{1, 0.4f}, {2, 0.3f}, {3, 0.3f}}); // 40.0, 30.2, 29.8 → 40/30/30
    QTest::addRow("rule 8: valid slots summing to 99 (Woman4) rounded to 100")
        << 1 << true << record({2, 11, -1}, {74, 20, 5}) << 100
        << influences({{1, 0.75f}, {2, 0.2f}, {11, 0.05f}});
    QTest::addRow("rule 8: thirds on the percent grid")
        << 1 << true << record({2, 3, -1}, {10, 10, 10}) << 100
        << influences({{1, 0.34f}, {2, 0.33f}, {3, 0.33f}});
    // Issue 10 §4: influences come out in the file's slot order, not sorted by weight.
    QTest::addRow("slot order: equal weights keep their slots")
        << 7 << true << record({2, -1, -1}, {50, 50, 0}) << 100
        << influences({{7, 0.5f}, {2, 0.5f}});
    QTest::addRow("slot order: the weaker bone in boneId stays first")
        << 3 << true << record({5, 6, -1}, {10, 70, 20}) << 100
        << influences({{3, 0.1f}, {5, 0.7f}, {6, 0.2f}});
}

void TestMs3dWeights::decodeRules()
{
    QFETCH(int, boneId);
    QFETCH(bool, hasExtra);
    QFETCH(Ms3dVertexExtraRecord, extra);
    QFETCH(int, scale);
    QFETCH(Ms3dInfluences, expected);
    const Ms3dInfluences actual =
        decodeMs3dInfluences(qint8(boneId), hasExtra ? &extra : nullptr, scale);
    QVERIFY2(actual == expected, describe(actual) + " != " + describe(expected));
}

void TestMs3dWeights::scaleHeuristic()
{
    Ms3dVertexExtra extra;
    extra.present = true;
    extra.subVersion = 1;
    extra.records = {record({1, -1, -1}, {60, 40, 0}), record({-1, -1, -1}, {0, 0, 0})};
    QCOMPARE(ms3dWeightScale(extra), 100);
    extra.records.append(record({1, 2, -1}, {100, 100, 55}));
    QCOMPARE(ms3dWeightScale(extra), 255);
    extra.subVersion = 2; // only sub-version 1 is ambiguous
    QCOMPARE(ms3dWeightScale(extra), 100);
}

void TestMs3dWeights::encodeRecommended_data()
{
    QTest::addColumn<Ms3dInfluences>("input");
    QTest::addColumn<Ms3dEncodedWeights>("expected");
    auto enc = [](int boneId, std::array<int, 3> ids, std::array<int, 3> w) {
        Ms3dEncodedWeights e;
        e.boneId = qint8(boneId);
        for (int k = 0; k < 3; ++k) {
            e.boneIds[k] = qint8(ids[k]);
            e.weights[k] = quint8(w[k]);
        }
        return e;
    };
    QTest::addRow("nothing: boneId -1") << influences({}) << enc(-1, {-1, -1, -1}, {0, 0, 0});
    QTest::addRow("single bone: (100,0,0)")
        << influences({{5, 0.3f}}) << enc(5, {-1, -1, -1}, {100, 0, 0});
    QTest::addRow("order kept: the first influence in boneId")
        << influences({{1, 0.2f}, {2, 0.8f}}) << enc(1, {2, -1, -1}, {20, 80, 0});
    QTest::addRow("largest remainder: thirds sum to 100")
        << influences({{1, 1.0f / 3}, {2, 1.0f / 3}, {3, 1.0f / 3}})
        << enc(1, {2, 3, -1}, {34, 33, 33});
    QTest::addRow("4th influence through the remainder")
        << influences({{1, 0.1f}, {2, 0.2f}, {3, 0.3f}, {4, 0.4f}})
        << enc(1, {2, 3, 4}, {10, 20, 30});
    QTest::addRow("unnormalised input renormalised")
        << influences({{1, 2.0f}, {2, 2.0f}}) << enc(1, {2, -1, -1}, {50, 50, 0});
}

void TestMs3dWeights::encodeRecommended()
{
    QFETCH(Ms3dInfluences, input);
    QFETCH(Ms3dEncodedWeights, expected);
    int dropped = -1;
    QCOMPARE(encodeMs3dInfluences(input, &dropped), expected);
    QCOMPARE(dropped, 0);
}

void TestMs3dWeights::encodeDrops()
{
    // Five influences: the weakest goes, the rest is renormalised to 100 and keeps its order.
    const Ms3dInfluence five[] = {{0, 0.3f}, {1, 0.25f}, {2, 0.2f}, {3, 0.15f}, {4, 0.1f}};
    int dropped = 0;
    Ms3dEncodedWeights e = encodeMs3dInfluences(five, 5, &dropped);
    QCOMPARE(dropped, 1);
    QCOMPARE(e.boneId, qint8(0));
    QCOMPARE(e.boneIds[0], qint8(1));
    QCOMPARE(e.boneIds[2], qint8(3));
    QCOMPARE(int(e.weights[0]) + e.weights[1] + e.weights[2], 100 - 17); // 0.15/0.9 = 16.7 → 17
    // A weight that rounds to 0 % is dropped.
    const Ms3dInfluence tiny[] = {{0, 0.996f}, {1, 0.004f}};
    e = encodeMs3dInfluences(tiny, 2, &dropped);
    QCOMPARE(dropped, 1);
    QCOMPARE(e, encodeMs3dInfluences(tiny, 1));
    // Invalid joints and weights are ignored; duplicates merge.
    const Ms3dInfluence odd[] = {
        {-1, 0.5f}, {200, 0.5f}, {3, std::numeric_limits<float>::quiet_NaN()},
        {3, -1.0f}, {6, 0.25f},  {6, 0.25f}};
    e = encodeMs3dInfluences(odd, 6, &dropped);
    QCOMPARE(e.boneId, qint8(6));
    QCOMPARE(e.weights[0], quint8(100));
}

void TestMs3dWeights::samplesRoundTrip()
{
    const QStringList paths = presentSamplePaths();
    if (paths.isEmpty())
        MARIONETTE_SKIP(qPrintable(QStringLiteral("no sample found in %1").arg(sharedSampleDir())));
    qsizetype checked = 0;
    for (const QString &path : paths) {
        Ms3dFile f;
        IoError error;
        QVERIFY2(readMs3d(readAllBytes(path), path, &f, &error, nullptr),
                 qPrintable(error.message()));
        const int scale = ms3dWeightScale(f.vertexExtra);
        for (int i = 0; i < f.vertices.size(); ++i) {
            const Ms3dInfluences decoded = ms3dVertexInfluences(f, i, scale);
            const Ms3dEncodedWeights encoded = encodeMs3dInfluences(decoded);
            Ms3dVertexExtraRecord r;
            std::copy(encoded.boneIds, encoded.boneIds + 3, r.boneIds);
            std::copy(encoded.weights, encoded.weights + 3, r.weights);
            const Ms3dInfluences again = decodeMs3dInfluences(encoded.boneId, &r, 100);
            QVERIFY2(again == decoded, qPrintable(QStringLiteral("%1 vertex %2: %3 became %4")
                                                      .arg(path)
                                                      .arg(i)
                                                      .arg(QString::fromLatin1(describe(decoded)),
                                                           QString::fromLatin1(describe(again)))));
            ++checked;
        }
    }
    QVERIFY(checked > 0);
}

void TestMs3dWeights::randomRoundTrip()
{
    // For any input, one encode reaches a fixed point: encode(decode(e)) == e.
    QRandomGenerator rng(20240501);
    for (int trial = 0; trial < 20000; ++trial) {
        Ms3dInfluence in[6];
        const int n = rng.bounded(7);
        for (int i = 0; i < n; ++i)
            in[i] = Ms3dInfluence{rng.bounded(12), float(rng.generateDouble())};
        const Ms3dEncodedWeights e = encodeMs3dInfluences(in, n);
        Ms3dVertexExtraRecord r;
        std::copy(e.boneIds, e.boneIds + 3, r.boneIds);
        std::copy(e.weights, e.weights + 3, r.weights);
        const Ms3dInfluences decoded = decodeMs3dInfluences(e.boneId, &r, 100);
        QVERIFY(decoded.count <= 4);
        float sum = 0;
        for (int i = 0; i < decoded.count; ++i)
            sum += decoded.items[i].weight;
        if (decoded.count > 0)
            QVERIFY(std::abs(sum - 1.0f) < 1e-5f);
        QCOMPARE(encodeMs3dInfluences(decoded), e);
        // Stored percents sum to 100 (with the implied 4th) and no gaps.
        if (e.boneId >= 0) {
            const int stored = e.weights[0] + e.weights[1] + e.weights[2];
            QVERIFY(stored <= 100);
            QVERIFY(stored == 100 || e.boneIds[2] >= 0);
        }
    }
    // The benchmark model has multi-influence vertices.
    Ms3dSampleOptions options;
    options.rings = 20;
    options.segments = 8;
    const Ms3dFile f = generateMs3dSample(options);
    int multi = 0;
    for (int i = 0; i < f.vertices.size(); ++i)
        multi += ms3dVertexInfluences(f, i, 100).count > 1 ? 1 : 0;
    QVERIFY(multi > 0);
}

QTEST_GUILESS_MAIN(TestMs3dWeights)
#include "tst_ms3dweights.moc"
