// H-Anim templates: the generated resources against the shared H-Anim data and the seed paper,
// the loader's validation, toRig(), and the name helpers.
#include "model/hanim/hanimnames.h"
#include "model/hanim/hanimtemplate.h"
#include "tests/skiporfail.h"

#include "kinematics/rotation.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSet>
#include <QTest>

#include <cmath>
#include <numbers>

using namespace marionette;

namespace {

QString sharedHanimDir()
{
    return QStringLiteral(MARIONETTE_SHARED_DIR "/data/hanim");
}

QJsonDocument readShared(const QString &name)
{
    QFile f(sharedHanimDir() + QLatin1Char('/') + name);
    if (!f.open(QIODevice::ReadOnly))
        return {};
    return QJsonDocument::fromJson(f.readAll());
}

HanimTemplate loadOrFail(const QString &id)
{
    HanimTemplate t;
    QString error;
    if (!HanimTemplate::load(id, &t, &error))
        qWarning("%s", qPrintable(error));
    return t;
}

double deg(double rad)
{
    return rad / std::numbers::pi * 180.0;
}

/// The centre rule of docs/hanim.md, written again here: `center`, unless it is null or the
/// data flags it as suspect, then `center_symmetric`.
Eigen::Vector3d expectedCenter(const QJsonObject &j)
{
    bool suspect = false;
    for (const QJsonValue &f : j.value(QLatin1String("flags")).toArray())
        suspect = suspect || f.toString().startsWith(QLatin1String("suspect"));
    const QJsonArray c = (j.value(QLatin1String("center")).isArray() && !suspect)
                             ? j.value(QLatin1String("center")).toArray()
                             : j.value(QLatin1String("center_symmetric")).toArray();
    return Eigen::Vector3d(c.at(0).toDouble(), c.at(1).toDouble(), c.at(2).toDouble());
}

/// A valid one-joint-and-child template to break in the bad-input table.
QByteArray validJson()
{
    return R"({"format": "marionette-hanim-template", "version": 1, "id": "t", "height_m": 1.7,
 "joints": [
  {"name": "root", "parent": null, "center": [0, 1, 0], "type": "ball", "limits_deg": {}},
  {"name": "knee", "parent": "root", "center": [0, 0.5, 0], "type": "hinge", "axis": [1, 0, 0],
   "limits_deg": {"angle": [0, 130]}}
 ]})";
}

} // namespace

class TestHanimTemplate : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void loadsEachTemplate_data();
    void loadsEachTemplate();
    void matchesSharedData_data();
    void matchesSharedData();
    void paper14IsLoa1Subset();
    void limitsAreValidAndMirrored_data();
    void limitsAreValidAndMirrored();
    void limitsFollowRangeOfMotionData();
    void spineRegionsAddUpToTotals();
    void paper14Ranges();
    void toRigRestPositionsAreCentres_data();
    void toRigRestPositionsAreCentres();
    void aliasesAndSides();
    void badInput_data();
    void badInput();
    void fileErrors();
};

void TestHanimTemplate::loadsEachTemplate_data()
{
    QTest::addColumn<QString>("id");
    QTest::addColumn<int>("count");
    QTest::newRow("loa1") << "loa1" << 18;
    QTest::newRow("loa2") << "loa2" << 71;
    QTest::newRow("loa3") << "loa3" << 94;
    QTest::newRow("paper14") << "paper14" << 14;
}

void TestHanimTemplate::loadsEachTemplate()
{
    QFETCH(QString, id);
    QFETCH(int, count);
    QVERIFY(HanimTemplate::availableIds().contains(id));
    HanimTemplate t;
    QString error;
    QVERIFY2(HanimTemplate::load(id, &t, &error), qPrintable(error));
    QCOMPARE(t.id, id);
    QCOMPARE(int(t.joints.size()), count);
    QVERIFY(!t.displayName.isEmpty());
    QVERIFY(std::abs(t.height - 1.7504) < 1e-12); // the skull vertex site of the data
    QCOMPARE(t.joints.front().name, QStringLiteral("humanoid_root"));
    for (int i = 0; i < int(t.joints.size()); ++i) {
        const HanimTemplateJoint &j = t.joints[i];
        QVERIFY2(j.parentIndex < i, qPrintable(j.name)); // parents precede children
        if (i > 0)
            QCOMPARE(t.joints[j.parentIndex].name, j.parent);
        QVERIFY2(hanim::isJointName(j.name), qPrintable(j.name));
    }
}

void TestHanimTemplate::matchesSharedData_data()
{
    QTest::addColumn<QString>("id");
    QTest::newRow("loa1") << "loa1";
    QTest::newRow("loa2") << "loa2";
    QTest::newRow("loa3") << "loa3";
}

void TestHanimTemplate::matchesSharedData()
{
    QFETCH(QString, id);
    const QJsonDocument data = readShared(id + QStringLiteral(".json"));
    if (!data.isArray())
        MARIONETTE_SKIP(
            "no ../shared/data/hanim here: the template is only checked against itself");
    const HanimTemplate t = loadOrFail(id);
    const QJsonArray joints = data.array();
    QCOMPARE(int(t.joints.size()), joints.size());
    QSet<QString> names;
    for (const QJsonValue &v : joints) {
        const QJsonObject j = v.toObject();
        const QString name = j.value(QLatin1String("name")).toString();
        names.insert(name);
        const int index = t.indexOf(name);
        QVERIFY2(index >= 0, qPrintable(name));
        const HanimTemplateJoint &tj = t.joints[index];
        QCOMPARE(tj.parent, j.value(QLatin1String("parent")).toString());
        QCOMPARE(tj.hanim1Name, j.value(QLatin1String("hanim1_name")).toString());
        QCOMPARE(tj.segment, j.value(QLatin1String("segment")).toString());
        QVERIFY2((tj.center - expectedCenter(j)).norm() < 1e-9, qPrintable(name));
    }
    QCOMPARE(names.size(), int(t.joints.size()));
}

void TestHanimTemplate::paper14IsLoa1Subset()
{
    const HanimTemplate loa1 = loadOrFail(QStringLiteral("loa1"));
    const HanimTemplate paper = loadOrFail(QStringLiteral("paper14"));
    const QStringList expected = {"humanoid_root", "sacroiliac",   "l_hip",         "l_knee",
                                  "l_talocrural",  "r_hip",        "r_knee",        "r_talocrural",
                                  "l_shoulder",    "l_elbow",      "l_radiocarpal", "r_shoulder",
                                  "r_elbow",       "r_radiocarpal"};
    QCOMPARE(int(paper.joints.size()), int(expected.size()));
    for (const HanimTemplateJoint &j : paper.joints) {
        QVERIFY2(expected.contains(j.name), qPrintable(j.name));
        QCOMPARE(j.type, JointType::Ball); // "Every articulation was treated as a ball-and-socket"
        const int i = loa1.indexOf(j.name);
        QVERIFY(i >= 0);
        QVERIFY((loa1.joints[i].center - j.center).norm() < 1e-12);
        // The parent is the nearest LOA 1 ancestor that the preset keeps.
        QString p = loa1.joints[i].parent;
        while (!p.isEmpty() && !expected.contains(p))
            p = loa1.joints[loa1.indexOf(p)].parent;
        QCOMPARE(j.parent, p);
    }
}

void TestHanimTemplate::limitsAreValidAndMirrored_data()
{
    loadsEachTemplate_data();
}

void TestHanimTemplate::limitsAreValidAndMirrored()
{
    QFETCH(QString, id);
    const HanimTemplate t = loadOrFail(id);
    for (const HanimTemplateJoint &j : t.joints) {
        for (const AxisLimit &a : j.limits.axis) {
            QVERIFY2(a.min <= a.max, qPrintable(j.name));
            QVERIFY2(a.min >= -2 * std::numbers::pi && a.max <= 2 * std::numbers::pi,
                     qPrintable(j.name));
        }
        if (!hanim::isLeftSide(j.name))
            continue;
        const int r = t.indexOf(hanim::mirrorName(j.name));
        QVERIFY2(r >= 0, qPrintable(j.name));
        const HanimTemplateJoint &m = t.joints[r];
        QCOMPARE(m.type, j.type);
        // rom_defaults.json: the right side's Y and Z limits are the left's negated and swapped,
        // X limits are equal; a hinge about Z mirrors like Z.
        for (int axis = 0; axis < 3; ++axis) {
            const bool mirrored =
                j.type == JointType::Hinge ? std::abs(j.axis.z()) > 0.5 : axis > 0;
            if (j.type == JointType::Hinge && axis > 0)
                break;
            const AxisLimit &l = j.limits.axis[axis], &rr = m.limits.axis[axis];
            if (mirrored) {
                QVERIFY2(std::abs(rr.min + l.max) < 1e-12 && std::abs(rr.max + l.min) < 1e-12,
                         qPrintable(j.name));
            } else {
                QVERIFY2(std::abs(rr.min - l.min) < 1e-12 && std::abs(rr.max - l.max) < 1e-12,
                         qPrintable(j.name));
            }
        }
    }
}

void TestHanimTemplate::limitsFollowRangeOfMotionData()
{
    const QJsonDocument rom = readShared(QStringLiteral("rom_defaults.json"));
    if (!rom.isObject())
        MARIONETTE_SKIP("no ../shared/data/hanim here: range-of-motion values not compared");
    const HanimTemplate loa1 = loadOrFail(QStringLiteral("loa1"));
    // Joints whose data gives all three axes: the template limits are the data's, per side.
    for (const QJsonValue &v : rom.object().value(QLatin1String("joints")).toArray()) {
        const QJsonObject entry = v.toObject();
        const QString family = entry.value(QLatin1String("joint")).toString();
        if (family != QLatin1String("hip") && family != QLatin1String("shoulder"))
            continue;
        for (const QJsonValue &sv : entry.value(QLatin1String("per_side")).toArray()) {
            const QJsonObject side = sv.toObject();
            const QString name = side.value(QLatin1String("prefix")).toString() + family;
            const HanimTemplateJoint &j = loa1.joints[loa1.indexOf(name)];
            QCOMPARE(j.type, JointType::Ball);
            for (int a = 0; a < 3; ++a) {
                const double lo =
                    side.value(QLatin1String("llimit_deg_xyz")).toArray().at(a).toDouble();
                const double hi =
                    side.value(QLatin1String("ulimit_deg_xyz")).toArray().at(a).toDouble();
                QVERIFY2(std::abs(deg(j.limits.axis[a].min) - lo) < 1e-9, qPrintable(name));
                QVERIFY2(std::abs(deg(j.limits.axis[a].max) - hi) < 1e-9, qPrintable(name));
            }
        }
    }
    // The knee has an X range only: a hinge about X with that range (0..130 in the data).
    const HanimTemplateJoint &knee = loa1.joints[loa1.indexOf(u"l_knee")];
    QCOMPARE(knee.type, JointType::Hinge);
    QVERIFY((knee.axis - Eigen::Vector3d::UnitX()).norm() < 1e-12);
    QVERIFY(std::abs(deg(knee.limits.axis[0].min)) < 1e-9);
    QVERIFY(std::abs(deg(knee.limits.axis[0].max) - 130.0) < 1e-9);
    // The ankle has X and Z ranges: a ball whose Y (no sourced motion) is locked.
    const HanimTemplateJoint &ankle = loa1.joints[loa1.indexOf(u"l_talocrural")];
    QCOMPARE(ankle.type, JointType::Ball);
    QCOMPARE(ankle.limits.axis[1].min, 0.0);
    QCOMPARE(ankle.limits.axis[1].max, 0.0);
    // The root has no sourced limits: free.
    QVERIFY(loa1.joints[0].limits.isFree());
}

void TestHanimTemplate::spineRegionsAddUpToTotals()
{
    // rom_defaults' trunk and neck totals (APTI2023), degrees, min and max per axis x, y, z.
    const double trunk[3][2] = {{-40.0, 69.9}, {-38.4, 38.6}, {-36.2, 36.3}};
    const double neck[3][2] = {{-59.1, 57.7}, {-71.1, 70.2}, {-41.4, 42.1}};
    for (const QString &id :
         {QStringLiteral("loa1"), QStringLiteral("loa2"), QStringLiteral("loa3")}) {
        const HanimTemplate t = loadOrFail(id);
        double sumTrunk[3][2] = {}, sumNeck[3][2] = {};
        for (const HanimTemplateJoint &j : t.joints) {
            const bool isTrunk =
                j.name.startsWith(QLatin1String("vl")) || j.name.startsWith(QLatin1String("vt"));
            const bool isNeck =
                j.name.startsWith(QLatin1String("vc")) || j.name == QLatin1String("skullbase");
            for (int a = 0; a < 3; ++a) {
                double(*sum)[2] = isTrunk ? sumTrunk : (isNeck ? sumNeck : nullptr);
                if (!sum)
                    continue;
                sum[a][0] += deg(j.limits.axis[a].min);
                sum[a][1] += deg(j.limits.axis[a].max);
            }
        }
        for (int a = 0; a < 3; ++a) {
            for (int k = 0; k < 2; ++k) {
                QVERIFY2(std::abs(sumTrunk[a][k] - trunk[a][k]) < 1e-6, qPrintable(id));
                QVERIFY2(std::abs(sumNeck[a][k] - neck[a][k]) < 1e-6, qPrintable(id));
            }
        }
    }
}

void TestHanimTemplate::paper14Ranges()
{
    // Section 4.5 of the seed paper: total ranges in degrees.
    const HanimTemplate t = loadOrFail(QStringLiteral("paper14"));
    const auto range = [&](const char *name, int axis) {
        const AxisLimit &a = t.joints[t.indexOf(QString::fromLatin1(name))].limits.axis[axis];
        return deg(a.max - a.min);
    };
    for (const char *side : {"l_", "r_"}) {
        const auto n = [&](const char *base) { return QByteArray(side) + base; };
        QCOMPARE(qRound(range(n("shoulder"), 2) * 1000), 255000); // abduction / h-adduction
        QCOMPARE(qRound(range(n("shoulder"), 0) * 1000), 240000); // flexion / h-extension
        QCOMPARE(qRound(range(n("shoulder"), 1) * 1000), 180000); // extension / horizontal flexion
        QCOMPARE(qRound(range(n("elbow"), 0) * 1000), 160000);
        QCOMPARE(qRound(range(n("hip"), 0) * 1000), 150000);
        QCOMPARE(qRound(range(n("hip"), 2) * 1000), 100000);
        QCOMPARE(qRound(range(n("hip"), 1) * 1000), 180000);
        QCOMPARE(qRound(range(n("knee"), 0) * 1000), 135000);
        // Axes the paper does not give for the elbow and knee are locked.
        QCOMPARE(range(n("elbow"), 1), 0.0);
        QCOMPARE(range(n("knee"), 2), 0.0);
    }
    // Signs follow rom_defaults: flexion of the shoulder, elbow and hip is −X, of the knee +X.
    const auto at = [&](const char *name) {
        return t.joints[t.indexOf(QString::fromLatin1(name))].limits;
    };
    QVERIFY(deg(at("l_shoulder").axis[0].min) <= -179.0);
    QVERIFY(deg(at("l_elbow").axis[0].min) <= -149.0);
    QVERIFY(deg(at("l_knee").axis[0].max) >= 129.0);
    QVERIFY(deg(at("l_shoulder").axis[2].max) >= 179.0);  // left abduction +Z
    QVERIFY(deg(at("r_shoulder").axis[2].min) <= -179.0); // right abduction −Z
}

void TestHanimTemplate::toRigRestPositionsAreCentres_data()
{
    loadsEachTemplate_data();
}

void TestHanimTemplate::toRigRestPositionsAreCentres()
{
    QFETCH(QString, id);
    const HanimTemplate t = loadOrFail(id);
    const Rig rig = t.toRig();
    QCOMPARE(rig.jointCount(), int(t.joints.size()));
    QString error;
    QVERIFY2(rig.buildSkeleton(&error).has_value(), qPrintable(error));
    const std::vector<Eigen::Vector3d> world = rig.restWorldPositions();
    for (int i = 0; i < rig.jointCount(); ++i) {
        const RigJoint &j = rig.joints()[i];
        const int k = t.indexOf(j.hanimName);
        QVERIFY(k >= 0);
        // The joint's own name is what MS3D stores: the 2.0 name, or the 1.1 name when the
        // 2.0 name is longer than MS3D's 31 characters.
        QVERIFY2(j.name.size() <= 31, qPrintable(j.name));
        QCOMPARE(j.name, t.joints[k].name.size() <= 31 ? t.joints[k].name : t.joints[k].hanim1Name);
        QVERIFY2((world[i] - t.joints[k].center).norm() < 1e-9, qPrintable(j.name));
        QVERIFY(j.restRotation.isZero());
        QCOMPARE(j.type, t.joints[k].type);
        QVERIFY(j.limits == t.joints[k].limits);
        const RigJoint *parent = rig.joint(j.parent);
        QCOMPARE(parent ? parent->hanimName : QString(), t.joints[k].parent);
    }
}

void TestHanimTemplate::aliasesAndSides()
{
    QCOMPARE(hanim::jointNameForAlias(u"l_ankle"), QStringLiteral("l_talocrural"));
    QCOMPARE(hanim::jointNameForAlias(u"r_wrist"), QStringLiteral("r_radiocarpal"));
    QCOMPARE(hanim::jointNameForAlias(u"HumanoidRoot"), QStringLiteral("humanoid_root"));
    QCOMPARE(hanim::jointNameForAlias(u"l_subtalar"), QStringLiteral("l_tarsometatarsal_2"));
    QCOMPARE(hanim::jointNameForAlias(u"r_index1"), QStringLiteral("r_metacarpophalangeal_2"));
    QCOMPARE(hanim::jointNameForAlias(u"l_metatarsal"),
             QStringLiteral("l_tarsal_distal_interphalangeal_2"));
    QCOMPARE(hanim::jointNameForAlias(u"l_knee"), QStringLiteral("l_knee")); // a 2.0 name
    QVERIFY(hanim::jointNameForAlias(u"L_ANKLE").isEmpty());                 // case-sensitive
    QVERIFY(hanim::jointNameForAlias(u"not_a_joint").isEmpty());
    QCOMPARE(hanim::jointLoa(u"l_talocalcaneonavicular"), 4);
    QCOMPARE(hanim::jointLoa(u"vl5"), 1);

    const HanimTemplate loa1 = loadOrFail(QStringLiteral("loa1"));
    const HanimTemplateJoint &ankle = loa1.joints[loa1.indexOf(u"l_talocrural")];
    QCOMPARE(ankle.hanim1Name, QStringLiteral("l_ankle"));
    QVERIFY(ankle.aliases.contains(QStringLiteral("l_ankle")));

    QVERIFY(hanim::isLeftSide(u"l_hip") && !hanim::isRightSide(u"l_hip"));
    QVERIFY(hanim::isRightSide(u"r_shoulder"));
    QVERIFY(!hanim::isLeftSide(u"vl5") && !hanim::isRightSide(u"vl5"));
    QCOMPARE(hanim::mirrorName(u"l_hip"), QStringLiteral("r_hip"));
    QCOMPARE(hanim::mirrorName(u"r_carpal_distal_interphalangeal_5"),
             QStringLiteral("l_carpal_distal_interphalangeal_5"));
    QCOMPARE(hanim::mirrorName(u"skullbase"), QStringLiteral("skullbase"));
}

void TestHanimTemplate::badInput_data()
{
    QTest::addColumn<QByteArray>("json");
    QTest::addColumn<QString>("expected"); // a word the message must contain
    const QByteArray valid = validJson();
    const auto replace = [&](const char *from, const char *to) {
        QByteArray b = valid;
        const int at = b.indexOf(from);
        Q_ASSERT(at >= 0);
        return b.replace(at, int(qstrlen(from)), to);
    };
    QTest::newRow("not json") << QByteArray("{\"format\": ") << "JSON";
    QTest::newRow("nan token") << replace("[0, 1, 0]", "[0, NaN, 0]") << "JSON";
    QTest::newRow("top-level array") << QByteArray("[1, 2]") << "object";
    QTest::newRow("wrong format") << replace("marionette-hanim-template", "x") << "format";
    QTest::newRow("wrong version") << replace("\"version\": 1", "\"version\": 7") << "version";
    QTest::newRow("no height") << replace("\"height_m\": 1.7", "\"height\": 1.7") << "height_m";
    QTest::newRow("joints not array")
        << QByteArray(R"({"format": "marionette-hanim-template", "version": 1, "id": "t",
                         "height_m": 1.7, "joints": {"root": 1}})")
        << "joints";
    QTest::newRow("name wrong type") << replace("\"name\": \"knee\"", "\"name\": 5") << "name";
    QTest::newRow("centre wrong type") << replace("[0, 0.5, 0]", "\"here\"") << "center";
    QTest::newRow("centre two numbers") << replace("[0, 0.5, 0]", "[0, 0.5]") << "center";
    QTest::newRow("huge number") << replace("[0, 0.5, 0]", "[0, 1e300, 0]") << "range";
    QTest::newRow("overflowing number") << replace("[0, 0.5, 0]", "[0, 1e999, 0]") << "JSON";
    QTest::newRow("unknown parent")
        << replace("\"parent\": \"root\"", "\"parent\": \"hip\"") << "unknown parent";
    QTest::newRow("cycle") << replace("\"parent\": null", "\"parent\": \"knee\"") << "cycle";
    QTest::newRow("duplicate name")
        << replace("\"name\": \"knee\"", "\"name\": \"root\"") << "duplicate";
    QTest::newRow("two roots") << replace("\"parent\": \"root\"", "\"parent\": null") << "root";
    QTest::newRow("unknown type") << replace("\"type\": \"ball\"", "\"type\": \"socket\"")
                                  << "socket";
    QTest::newRow("hinge without axis") << replace("\"axis\": [1, 0, 0],", "") << "axis";
    QTest::newRow("zero axis") << replace("[1, 0, 0]", "[0, 0, 0]") << "axis";
    QTest::newRow("min > max") << replace("[0, 130]", "[130, 0]") << "greater";
    QTest::newRow("beyond a turn") << replace("[0, 130]", "[0, 400]") << "360";
    QTest::newRow("limit key of a ball on a hinge") << replace("\"angle\"", "\"y\"") << "hinge";
    QTest::newRow("limit not a pair") << replace("[0, 130]", "[0]") << "min, max";
}

void TestHanimTemplate::badInput()
{
    QFETCH(QByteArray, json);
    QFETCH(QString, expected);
    HanimTemplate t;
    t.id = QStringLiteral("untouched");
    QString error;
    QVERIFY(!HanimTemplate::parse(json, QStringLiteral("bad.json"), &t, &error));
    QVERIFY2(error.startsWith(QLatin1String("bad.json: ")), qPrintable(error));
    QVERIFY2(error.contains(expected, Qt::CaseInsensitive), qPrintable(error));
    QCOMPARE(t.id, QStringLiteral("untouched")); // *out is untouched on failure
}

void TestHanimTemplate::fileErrors()
{
    HanimTemplate t;
    QString error;
    QVERIFY(HanimTemplate::parse(validJson(), QStringLiteral("ok.json"), &t, &error));
    QCOMPARE(int(t.joints.size()), 2);
    QVERIFY(!HanimTemplate::loadFromFile(QStringLiteral("/nonexistent/t.json"), &t, &error));
    QVERIFY2(error.contains(QLatin1String("/nonexistent/t.json")), qPrintable(error));
    QVERIFY(!HanimTemplate::load(QStringLiteral("loa9"), &t, &error));
    QVERIFY2(error.contains(QLatin1String("loa9")), qPrintable(error));
}

QTEST_GUILESS_MAIN(TestHanimTemplate)
#include "tst_hanimtemplate.moc"
