// The scalar rules of the weight brush against Blender's documented formulas (falloff presets,
// blend modes, one-coat clamp), the pixel-to-world radius with Qt's own camera matrices, dab
// spacing, the per-vertex weight rules (locks, auto-normalise, the fifth influence, lock-keeping
// quantisation) and the heat-map colours in the viewport's packing.

#include "model/rig.h"
#include "model/weights/brushmath.h"
#include "model/weights/influenceedit.h"
#include "model/weights/weightheatmap.h"

#include <QMatrix4x4>
#include <QRandomGenerator>
#include <QTest>

#include <cmath>

using namespace marionette;

namespace {

Eigen::Matrix4d toEigen(const QMatrix4x4 &m)
{
    Eigen::Matrix4d out;
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c)
            out(r, c) = m(r, c);
    return out;
}

// Five joints a..e, all roots (the rules need ids, not a skeleton).
struct Joints
{
    Rig rig;
    JointId a, b, c, d, e;
    Joints()
    {
        JointId *ids[] = {&a, &b, &c, &d, &e};
        const char *names[] = {"a", "b", "c", "d", "e"};
        for (int i = 0; i < 5; ++i) {
            RigJoint joint;
            joint.name = QString::fromLatin1(names[i]);
            *ids[i] = rig.addJoint(joint);
        }
    }
};

SkinInfluences make(std::initializer_list<std::pair<JointId, float>> pairs)
{
    const std::vector<std::pair<JointId, float>> v(pairs);
    return SkinInfluences::fromPairs(v);
}

float sum(const SkinInfluences &s)
{
    float total = 0.0f;
    for (int k = 0; k < s.count(); ++k)
        total += s.weights[k];
    return total;
}

} // namespace

class TestWeightBrushMath : public QObject
{
    Q_OBJECT

private slots:
    void falloffMatchesBlenderPresets_data()
    {
        QTest::addColumn<int>("falloff");
        QTest::addColumn<double>("distance"); // in radii
        QTest::addColumn<double>("expected");
        // p = 1 - d/r; smooth 3p²-2p³, sphere sqrt(2p-p²), linear p, sharp p², constant 1
        // (Blender manual, brush falloff presets), worked out by hand.
        const struct
        {
            const char *name;
            BrushFalloff falloff;
            double at0, at25, at50, at75;
        } rows[] = {
            {"smooth", BrushFalloff::Smooth, 1.0, 0.84375, 0.5, 0.15625},
            {"sphere", BrushFalloff::Sphere, 1.0, 0.9682458365518543, 0.8660254037844386,
             0.6614378277661477},
            {"linear", BrushFalloff::Linear, 1.0, 0.75, 0.5, 0.25},
            {"sharp", BrushFalloff::Sharp, 1.0, 0.5625, 0.25, 0.0625},
            {"constant", BrushFalloff::Constant, 1.0, 1.0, 1.0, 1.0},
        };
        for (const auto &r : rows) {
            const int f = int(r.falloff);
            QTest::addRow("%s centre", r.name) << f << 0.0 << r.at0;
            QTest::addRow("%s 0.25", r.name) << f << 0.25 << r.at25;
            QTest::addRow("%s 0.5", r.name) << f << 0.5 << r.at50;
            QTest::addRow("%s 0.75", r.name) << f << 0.75 << r.at75;
            QTest::addRow("%s rim", r.name) << f << 1.0 << 0.0;
            QTest::addRow("%s outside", r.name) << f << 1.5 << 0.0;
        }
    }
    void falloffMatchesBlenderPresets()
    {
        QFETCH(int, falloff);
        QFETCH(double, distance);
        QFETCH(double, expected);
        const double radius = 0.2;
        QVERIFY(std::abs(brushFalloff(BrushFalloff(falloff), distance * radius, radius) -
                         expected) < 1e-12);
    }

    void falloffRefusesBadInput()
    {
        QCOMPARE(brushFalloff(BrushFalloff::Constant, 0.0, 0.0), 0.0);
        QCOMPARE(brushFalloff(BrushFalloff::Constant, 0.0, std::nan("")), 0.0);
        QCOMPARE(brushFalloff(BrushFalloff::Smooth, std::nan(""), 1.0), 0.0);
    }

    void blendModesOnKnownInputs_data()
    {
        QTest::addColumn<int>("mode");
        QTest::addColumn<float>("weight");
        QTest::addColumn<float>("target");
        QTest::addColumn<float>("alpha");
        QTest::addColumn<bool>("invert");
        QTest::addColumn<float>("expected");
        const int mix = int(BrushMode::Mix), add = int(BrushMode::Add),
                  sub = int(BrushMode::Subtract), light = int(BrushMode::Lighten),
                  dark = int(BrushMode::Darken), blur = int(BrushMode::Blur);
        QTest::newRow("mix") << mix << 0.2f << 1.0f << 0.5f << false << 0.6f;
        QTest::newRow("mix full") << mix << 0.2f << 0.7f << 1.0f << false << 0.7f;
        QTest::newRow("mix inverted paints 1 - weight")
            << mix << 0.6f << 1.0f << 0.5f << true << 0.3f;
        QTest::newRow("add") << add << 0.2f << 0.5f << 0.5f << false << 0.45f;
        QTest::newRow("add clamps at 1") << add << 0.9f << 1.0f << 0.5f << false << 1.0f;
        QTest::newRow("add inverted subtracts") << add << 0.5f << 0.5f << 0.5f << true << 0.25f;
        QTest::newRow("subtract") << sub << 0.7f << 0.5f << 0.4f << false << 0.5f;
        QTest::newRow("subtract clamps at 0") << sub << 0.2f << 0.5f << 0.5f << false << 0.0f;
        QTest::newRow("lighten below target") << light << 0.2f << 0.5f << 0.5f << false << 0.35f;
        QTest::newRow("lighten above target") << light << 0.7f << 0.5f << 1.0f << false << 0.7f;
        QTest::newRow("lighten inverted darkens") << light << 0.7f << 0.5f << 0.5f << true << 0.6f;
        QTest::newRow("darken above target") << dark << 0.7f << 0.5f << 0.5f << false << 0.6f;
        QTest::newRow("darken below target") << dark << 0.2f << 0.5f << 1.0f << false << 0.2f;
        QTest::newRow("blur mixes towards the average")
            << blur << 1.0f << 0.25f << 0.5f << false << 0.625f;
        QTest::newRow("blur ignores invert") << blur << 1.0f << 0.25f << 0.5f << true << 0.625f;
    }
    void blendModesOnKnownInputs()
    {
        QFETCH(int, mode);
        QFETCH(float, weight);
        QFETCH(float, target);
        QFETCH(float, alpha);
        QFETCH(bool, invert);
        QFETCH(float, expected);
        QVERIFY2(std::abs(blendWeight(BrushMode(mode), weight, target, alpha, invert) - expected) <
                     1e-6f,
                 QByteArray::number(blendWeight(BrushMode(mode), weight, target, alpha, invert)));
    }

    void clampMonotonicKeepsOneCoat()
    {
        // Painting up from 0.2: a weaker dab (0.4) cannot undo a stronger one (current 0.6).
        QCOMPARE(clampMonotonic(0.2f, 0.6f, 0.4f), 0.6f);
        QCOMPARE(clampMonotonic(0.2f, 0.3f, 0.4f), 0.4f);
        // Painting down from 0.8.
        QCOMPARE(clampMonotonic(0.8f, 0.5f, 0.6f), 0.5f);
        QCOMPARE(clampMonotonic(0.8f, 0.7f, 0.6f), 0.6f);
        QCOMPARE(clampMonotonic(0.5f, 0.9f, 0.5f), 0.5f);
    }

    void worldRadiusOrthographic()
    {
        // 4 model units across 800 pixels: 20 pixels are 0.1 units, wherever the hit is.
        QMatrix4x4 projection, view;
        projection.ortho(-2.0f, 2.0f, -1.0f, 1.0f, 0.1f, 100.0f);
        view.lookAt(QVector3D(0, 0, 10), QVector3D(0, 0, 0), QVector3D(0, 1, 0));
        const Eigen::Matrix4d vp = toEigen(projection * view);
        for (const Eigen::Vector3d &hit : {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0.5, -3)}) {
            const std::optional<double> r = brushWorldRadius(20.0, vp, 800.0, 400.0, hit);
            QVERIFY(r);
            QVERIFY2(std::abs(*r - 0.1) < 1e-6, QByteArray::number(*r));
        }
    }

    void worldRadiusPerspective()
    {
        // 90° vertical field of view, square 1000 px viewport: at depth 5 the view is 10 units
        // across, so 50 pixels are 0.5 units; at depth 10 they are 1 unit.
        QMatrix4x4 projection, view;
        projection.perspective(90.0f, 1.0f, 0.1f, 100.0f);
        view.lookAt(QVector3D(0, 0, 5), QVector3D(0, 0, 0), QVector3D(0, 1, 0));
        const Eigen::Matrix4d vp = toEigen(projection * view);
        const std::optional<double> near = brushWorldRadius(50.0, vp, 1000.0, 1000.0, {0, 0, 0});
        const std::optional<double> far = brushWorldRadius(50.0, vp, 1000.0, 1000.0, {0, 0, -5});
        QVERIFY(near && far);
        QVERIFY2(std::abs(*near - 0.5) < 1e-4, QByteArray::number(*near));
        QVERIFY2(std::abs(*far - 1.0) < 1e-4, QByteArray::number(*far));
        // Bad input is refused rather than giving a NaN or negative radius.
        QVERIFY(!brushWorldRadius(std::nan(""), vp, 1000.0, 1000.0, {0, 0, 0}));
        QVERIFY(!brushWorldRadius(-5.0, vp, 1000.0, 1000.0, {0, 0, 0}));
        QVERIFY(!brushWorldRadius(50.0, vp, 0.0, 1000.0, {0, 0, 0}));
        QVERIFY(!brushWorldRadius(50.0, vp, 1000.0, 1000.0, {0, 0, 20})); // behind the camera
        QVERIFY(!brushWorldRadius(50.0, Eigen::Matrix4d::Zero(), 1000.0, 1000.0, {0, 0, 0}));
    }

    void dabSpacingCarriesOver()
    {
        auto centres = spacedDabCentres({0, 0, 0}, {1, 0, 0}, 0.3);
        QCOMPARE(int(centres.size()), 3);
        QVERIFY((centres[2] - Eigen::Vector3d(0.9, 0, 0)).norm() < 1e-12);
        // The leftover 0.1 carries over: from 0.9 the next dab is at 1.2.
        centres = spacedDabCentres(centres.back(), {1.25, 0, 0}, 0.3);
        QCOMPARE(int(centres.size()), 1);
        QVERIFY((centres[0] - Eigen::Vector3d(1.2, 0, 0)).norm() < 1e-12);
        QVERIFY(spacedDabCentres({0, 0, 0}, {0.2, 0, 0}, 0.3).empty());
        QVERIFY(spacedDabCentres({0, 0, 0}, {1, 0, 0}, 0.0).empty());
        QVERIFY(spacedDabCentres({0, 0, 0}, {std::nan(""), 0, 0}, 0.3).empty());
        QCOMPARE(int(spacedDabCentres({0, 0, 0}, {1e9, 0, 0}, 1e-3, 50).size()), 50);
    }

    void settingsRefuseBadValues()
    {
        WeightBrushSettings good;
        QVERIFY(good.validate().isEmpty());
        auto refused = [](auto change) {
            WeightBrushSettings s;
            change(s);
            return !s.validate().isEmpty();
        };
        QVERIFY(refused([](WeightBrushSettings &s) { s.radius = std::nan(""); }));
        QVERIFY(refused([](WeightBrushSettings &s) { s.radius = 0.0; }));
        QVERIFY(refused([](WeightBrushSettings &s) { s.radius = -1.0; }));
        QVERIFY(refused([](WeightBrushSettings &s) { s.radius = INFINITY; }));
        QVERIFY(refused([](WeightBrushSettings &s) { s.strength = 1.5; }));
        QVERIFY(refused([](WeightBrushSettings &s) { s.weight = -0.1; }));
        QVERIFY(refused([](WeightBrushSettings &s) { s.spacing = 0.0; }));
        QVERIFY(refused([](WeightBrushSettings &s) { s.spacing = std::nan(""); }));
    }

    void autoNormalizeKeepsOthersInProportion()
    {
        Joints j;
        const JointTable table(j.rig);
        SkinInfluences s = make({{j.a, 0.4f}, {j.b, 0.3f}, {j.c, 0.3f}});
        const PinnedWeight pin{j.a, 0.7f};
        QVERIFY(setJointWeights(s, {&pin, 1}, table, true));
        QCOMPARE(s.weightOf(j.a), 0.7f);
        QVERIFY(std::abs(s.weightOf(j.b) - 0.15f) < 1e-6f);
        QVERIFY(std::abs(s.weightOf(j.c) - 0.15f) < 1e-6f);
        QVERIFY(std::abs(sum(s) - 1.0f) < 1e-6f);
        QCOMPARE(s.joints[0], j.a); // canonical order: strongest first
    }

    void withoutAutoNormalizeThePaintedJointResists()
    {
        Joints j;
        const JointTable table(j.rig);
        SkinInfluences s = make({{j.a, 0.5f}, {j.b, 0.5f}});
        const PinnedWeight pin{j.a, 1.0f};
        QVERIFY(setJointWeights(s, {&pin, 1}, table, false));
        // Raw 1.0 next to 0.5, renormalised: 2/3 and 1/3.
        QVERIFY(std::abs(s.weightOf(j.a) - 2.0f / 3.0f) < 1e-6f);
        QVERIFY(std::abs(s.weightOf(j.b) - 1.0f / 3.0f) < 1e-6f);
        // Painting the only joint to 0 empties the vertex; with auto-normalise it cannot.
        SkinInfluences only = SkinInfluences::single(j.a);
        const PinnedWeight zero{j.a, 0.0f};
        QVERIFY(!setJointWeights(only, {&zero, 1}, table, true));
        QCOMPARE(only, SkinInfluences::single(j.a));
        QVERIFY(setJointWeights(only, {&zero, 1}, table, false));
        QVERIFY(only.isEmpty());
    }

    void lockedJointsNeverChange()
    {
        Joints j;
        const JointTable table(j.rig, {j.b});
        const SkinInfluences before = make({{j.a, 0.5f}, {j.b, 0.3f}, {j.c, 0.2f}});
        SkinInfluences s = before;
        const PinnedWeight pin{j.a, 0.6f};
        QVERIFY(setJointWeights(s, {&pin, 1}, table, true));
        QCOMPARE(s.weightOf(j.b), before.weightOf(j.b)); // bit for bit
        QCOMPARE(s.weightOf(j.a), 0.6f);
        QVERIFY(std::abs(s.weightOf(j.c) - 0.1f) < 1e-6f);
        // Pinned and locked above 1: the pinned joint takes what is left, the others nothing.
        s = before;
        const PinnedWeight big{j.a, 0.9f};
        QVERIFY(setJointWeights(s, {&big, 1}, table, true));
        QCOMPARE(s.weightOf(j.b), before.weightOf(j.b));
        QVERIFY(std::abs(s.weightOf(j.a) - 0.7f) < 1e-6f);
        QCOMPARE(s.weightOf(j.c), 0.0f);
        // A locked joint cannot be pinned; locks filling the vertex refuse any paint.
        s = before;
        const PinnedWeight onLocked{j.b, 0.5f};
        QVERIFY(!setJointWeights(s, {&onLocked, 1}, table, true));
        QCOMPARE(s, before);
        const JointTable allLocked(j.rig, {j.a, j.b, j.c});
        const PinnedWeight newJoint{j.d, 0.5f};
        QVERIFY(!setJointWeights(s, {&newJoint, 1}, allLocked, true));
        QCOMPARE(s, before);
        const PinnedWeight nan{j.a, std::nanf("")};
        QVERIFY(!setJointWeights(s, {&nan, 1}, table, true));
    }

    void fifthInfluencePushesOutTheSmallestUnlocked()
    {
        Joints j;
        const SkinInfluences before = make({{j.a, 0.4f}, {j.b, 0.3f}, {j.c, 0.2f}, {j.d, 0.1f}});
        const PinnedWeight pin{j.e, 0.5f};
        SkinInfluences s = before;
        QVERIFY(setJointWeights(s, {&pin, 1}, JointTable(j.rig), true));
        QCOMPARE(s.count(), 4);
        QCOMPARE(s.weightOf(j.d), 0.0f);
        QCOMPARE(s.weightOf(j.e), 0.5f);
        QVERIFY(std::abs(s.weightOf(j.a) - 0.5f * 4.0f / 9.0f) < 1e-6f);
        // With d locked, c (the smallest unlocked) goes and d keeps its weight.
        s = before;
        QVERIFY(setJointWeights(s, {&pin, 1}, JointTable(j.rig, {j.d}), true));
        QCOMPARE(s.weightOf(j.c), 0.0f);
        QCOMPARE(s.weightOf(j.d), before.weightOf(j.d));
        QCOMPARE(s.weightOf(j.e), 0.5f);
        QVERIFY(std::abs(sum(s) - 1.0f) < 1e-6f);
    }

    void quantisationKeepsLockedPercents()
    {
        Joints j;
        const JointId ids[] = {j.a, j.b, j.c, j.d};
        QRandomGenerator random(7);
        for (int round = 0; round < 2000; ++round) {
            std::vector<std::pair<JointId, float>> pairs;
            const int n = 1 + int(random.bounded(4));
            for (int k = 0; k < n; ++k)
                pairs.emplace_back(ids[k], float(random.bounded(1.0)) + 1e-3f);
            const SkinInfluences raw = SkinInfluences::fromPairs(pairs);
            // No locks: exactly the MS3D rounding SetWeightsCommand applies.
            QCOMPARE(quantisedKeepingLocks(raw, JointTable(j.rig)), raw.quantisedToPercent());
            // A locked joint on a whole percent keeps it; the result is stored as it is.
            const SkinInfluences start = raw.quantisedToPercent();
            if (start.count() < 2)
                continue;
            const JointId locked = start.joints[start.count() - 1];
            std::vector<std::pair<JointId, float>> others;
            for (int k = 0; k < start.count() - 1; ++k)
                others.emplace_back(start.joints[k], float(random.bounded(1.0)) + 1e-3f);
            SkinInfluences s = start;
            QVERIFY(composeWithLocks(s, others, JointTable(j.rig, {locked})));
            const SkinInfluences q = quantisedKeepingLocks(s, JointTable(j.rig, {locked}));
            QCOMPARE(q.weightOf(locked), start.weightOf(locked));
            QVERIFY(q.isQuantisedToPercent());
        }
    }

    void centreVerticesKeepBalancedPairsEqual()
    {
        // l_x and r_x, equal on a vertex that is its own mirror image.
        Rig rig;
        RigJoint joint;
        joint.name = QStringLiteral("l_x");
        const JointId l = rig.addJoint(joint);
        joint.name = QStringLiteral("r_x");
        const JointId r = rig.addJoint(joint);
        joint.name = QStringLiteral("c");
        const JointId c = rig.addJoint(joint);
        joint.name = QStringLiteral("d");
        const JointId d = rig.addJoint(joint);
        joint.name = QStringLiteral("e");
        const JointId e = rig.addJoint(joint);
        const JointTable table(rig);
        const SkinInfluences s = make({{l, 0.335f}, {r, 0.335f}, {c, 0.33f}});
        // Plain largest remainder gives one side the extra percent: 34 / 33 / 33.
        QVERIFY(s.quantisedToPercent().weightOf(l) != s.quantisedToPercent().weightOf(r));
        // A balanced pair rounds in steps of two: 33 / 33 and the single percent goes to c.
        const SkinInfluences q = quantisedKeepingLocks(s, table, MirrorRole::Centre);
        QCOMPARE(q.weightOf(l), 0.33f);
        QCOMPARE(q.weightOf(r), 0.33f);
        QCOMPARE(q.weightOf(c), 0.34f);
        QVERIFY(q.isQuantisedToPercent());
        // The four-slot budget drops a balanced pair together on a centre vertex.
        SkinInfluences full = make({{c, 0.4f}, {d, 0.3f}, {l, 0.15f}, {r, 0.15f}});
        const PinnedWeight pin{e, 0.2f};
        SkinInfluences plain = full;
        QVERIFY(setJointWeights(plain, {&pin, 1}, table, true));
        QCOMPARE(plain.count(), 4);
        QVERIFY(setJointWeights(full, {&pin, 1}, table, true, MirrorRole::Centre));
        QCOMPARE(full.count(), 3);
        QCOMPARE(full.weightOf(l), 0.0f);
        QCOMPARE(full.weightOf(r), 0.0f);
        QCOMPARE(full.weightOf(e), 0.2f);
    }

    void cleanNeverEmptiesAWeightedVertex()
    {
        Joints j;
        SkinInfluences s = make({{j.a, 0.5f}, {j.b, 0.45f}, {j.c, 0.05f}});
        QVERIFY(cleanInfluences(s, 0.1f, JointTable(j.rig)));
        QCOMPARE(s.count(), 2);
        QVERIFY(std::abs(s.weightOf(j.a) - 0.5f / 0.95f) < 1e-6f);
        SkinInfluences low = make({{j.a, 0.26f}, {j.b, 0.25f}, {j.c, 0.25f}, {j.d, 0.24f}});
        QVERIFY(cleanInfluences(low, 0.3f, JointTable(j.rig)));
        QCOMPARE(low, SkinInfluences::single(j.a));
    }

    void heatMapColours()
    {
        // packColor's layout: red in the low byte, alpha in the high byte.
        QCOMPARE(WeightHeatMap::packRgba8(1, 0, 0), 0xff0000ffu);
        QCOMPARE(WeightHeatMap::packRgba8(0, 0, 1, 0.5f), 0x80ff0000u);
        QCOMPARE(WeightHeatMap::weightColor(0.0f), 0xffff0000u);  // blue
        QCOMPARE(WeightHeatMap::weightColor(0.25f), 0xffffff00u); // cyan
        QCOMPARE(WeightHeatMap::weightColor(0.5f), 0xff00ff00u);  // green
        QCOMPARE(WeightHeatMap::weightColor(0.75f), 0xff00ffffu); // yellow
        QCOMPARE(WeightHeatMap::weightColor(1.0f), 0xff0000ffu);  // red
        QCOMPARE(WeightHeatMap::weightColor(2.0f), 0xff0000ffu);
        QCOMPARE(WeightHeatMap::weightColor(std::nanf("")), 0xffff0000u);
        // Half way from green to yellow: red channel 0.5 -> 128.
        QCOMPARE(WeightHeatMap::weightColor(0.625f), 0xff00ff80u);
        const std::uint32_t unweighted = WeightHeatMap::unweightedColor();
        QCOMPARE(unweighted, 0xffff00ffu); // magenta
        for (int i = 0; i <= 100; ++i)
            QVERIFY(WeightHeatMap::weightColor(i / 100.0f) != unweighted);
        QCOMPARE(WeightHeatMap::influenceCountColor(0), unweighted);
        QCOMPARE(WeightHeatMap::influenceCountColor(1), 0xffff0000u);
        QCOMPARE(WeightHeatMap::influenceCountColor(4), 0xff0000ffu);
        QVERIFY(WeightHeatMap::influenceCountColor(2) != WeightHeatMap::influenceCountColor(3));
    }
};

QTEST_GUILESS_MAIN(TestWeightBrushMath)
#include "tst_weightbrushmath.moc"
