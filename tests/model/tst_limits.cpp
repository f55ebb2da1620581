// The model side of the limit model: presets (the seed paper's table, the H-Anim ROM defaults)
// applied to rigs of other joint types, mirroring l_ ↔ r_ against the right-side values the
// H-Anim data gives independently, SetDofLimitsCommand for several joints and its swing-twist
// checks, and saving every limit field in the Marionette block (old box-only blocks still read).

#include "commandtestsupport.h"

#include "model/commands/setdoflimitscommand.h"
#include "model/hanim/hanimtemplate.h"
#include "model/io/marionetteblock.h"
#include "model/io/ms3dformat.h"
#include "model/limitpresets.h"

#include "kinematics/rotation.h"

#include <QTemporaryDir>
#include <QTest>

#include <numbers>

using namespace marionette;
using namespace marionette::testing;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

Rig templateRig(const QString &id)
{
    HanimTemplate t;
    QString error;
    if (!HanimTemplate::load(id, &t, &error))
        qFatal("%s", qPrintable(error));
    return t.toRig();
}

const DofLimits &limitsOf(const Rig &rig, const LimitsEdit &edit, const char *name)
{
    const JointId id = rig.findByName(QString::fromLatin1(name));
    for (const auto &[joint, limits] : edit.limits)
        if (joint == id)
            return limits;
    qFatal("no limits for %s", name);
}

bool near(const AxisLimit &a, double lo, double hi)
{
    return std::abs(a.min - lo * kDeg) < 1e-9 && std::abs(a.max - hi * kDeg) < 1e-9;
}

} // namespace

class TestLimits : public QObject
{
    Q_OBJECT

private slots:
    void paperPresetOnAnotherRig()
    {
        // The paper's table onto the LOA 1 rig, whose knees are hinges about X: the paper's ball
        // knee X range becomes the hinge's range; ball joints take the table as it is.
        const Rig rig = templateRig("loa1");
        LimitsEdit edit;
        QString error;
        QVERIFY2(presetLimits(rig, LimitPreset::Paper, {}, &edit, &error), qPrintable(error));
        QVERIFY(near(limitsOf(rig, edit, "l_knee").axis[0], -5, 130));
        const DofLimits &shoulder = limitsOf(rig, edit, "l_shoulder");
        QVERIFY(near(shoulder.axis[0], -180, 60));
        QVERIFY(near(shoulder.axis[1], -135, 45));
        QVERIFY(near(shoulder.axis[2], -75, 180));
        QVERIFY(near(limitsOf(rig, edit, "r_hip").axis[2], -60, 40));
        // Joints the paper does not have are left out.
        const JointId vl5 = rig.findByName(u"vl5");
        for (const auto &[joint, limits] : edit.limits)
            QVERIFY(joint != vl5);
    }

    void hanimRomPresetOnTheSeedPapersRig()
    {
        // The LOA 1 ROM defaults onto the paper's 14 joints (all ball joints): the LOA 1 knee
        // hinge (X, 0–130°) becomes a box with Y and Z locked at [0, 0].
        const Rig rig = templateRig("paper14");
        DocumentContent content;
        content.rig = rig;
        content.hanimTemplate = QStringLiteral("paper14");
        QCOMPARE(defaultRomTemplate(content), QStringLiteral("loa1"));
        LimitsEdit edit;
        QVERIFY(presetLimits(rig, LimitPreset::HanimRom, QStringLiteral("loa1"), &edit));
        const DofLimits &knee = limitsOf(rig, edit, "l_knee");
        QVERIFY(near(knee.axis[0], 0, 130));
        QVERIFY(near(knee.axis[1], 0, 0) && near(knee.axis[2], 0, 0));
        QVERIFY(near(limitsOf(rig, edit, "l_hip").axis[0], -125, 15));
        QVERIFY(edit.notes.isEmpty());
        QString error;
        QVERIFY(!presetLimits(rig, LimitPreset::HanimRom, QStringLiteral("loa9"), &edit, &error));
        QVERIFY(!error.isEmpty());
    }

    void mirroringMatchesTheRightSideOfTheData_data()
    {
        QTest::addColumn<QString>("id");
        for (const char *id : {"loa1", "loa2", "loa3", "paper14"})
            QTest::newRow(id) << QString::fromLatin1(id);
    }

    void mirroringMatchesTheRightSideOfTheData()
    {
        // rom_defaults.json lists the right side's limits itself (its sign convention: "for
        // RIGHT-side joints the Y and Z limits are mirrored"); mirroring each left joint's
        // limits across x = 0 must give exactly them.
        QFETCH(QString, id);
        const Rig rig = templateRig(id);
        std::vector<JointId> left;
        for (const RigJoint &j : rig.joints())
            if (j.name.startsWith(QLatin1String("l_")))
                left.push_back(j.id);
        QVERIFY(!left.empty());
        const LimitsEdit edit = mirroredLimitsToPartners(rig, left);
        QCOMPARE(int(edit.limits.size()), int(left.size()));
        int limited = 0;
        for (const auto &[partner, limits] : edit.limits) {
            const RigJoint *right = rig.joint(partner);
            QVERIFY(right->name.startsWith(QLatin1String("r_")));
            for (int k = 0; k < 3; ++k) {
                QVERIFY2(std::abs(limits.axis[k].min - right->limits.axis[k].min) < 1e-12 &&
                             std::abs(limits.axis[k].max - right->limits.axis[k].max) < 1e-12,
                         qPrintable(QString("%1 axis %2").arg(right->name).arg(k)));
            }
            limited += !limits.isFree();
        }
        QVERIFY(limited > 0);
    }

    void setLimitsOfSeveralJointsIsOneStep()
    {
        auto doc = makeDocument();
        const QByteArray before = doc->fingerprint();
        const int steps = doc->undoStack()->count();
        DofLimits st;
        st.mode = LimitMode::SwingTwist;
        st.swingTwist = SwingTwistLimit::aroundAxis({0, -1, 0});
        st.swingTwist.swing = {1.0, 0.5, 0.4, 0.8};
        st.swingTwist.twist = {-0.5, 0.5};
        DofLimits box;
        box.axis[0] = {-1, 1};
        box.locked[2] = true;
        const JointId hip = idOf(*doc, "l_hip"), knee = idOf(*doc, "l_knee");
        PUSH(std::make_unique<SetDofLimitsCommand>(
            doc.get(), std::vector<std::pair<JointId, DofLimits>>{{hip, st}, {knee, box}},
            QStringLiteral("Apply preset")));
        QCOMPARE(doc->undoStack()->count(), steps + 1);
        QCOMPARE(doc->undoStack()->text(steps), QStringLiteral("Apply preset"));
        QCOMPARE(doc->rig().joint(hip)->limits, st);
        QCOMPARE(doc->rig().joint(knee)->limits, box);
        checkUndoRedo(*doc, before);
        // fromDegrees changes the ranges only: the mode, locks and swing-twist part stay.
        PUSH(SetDofLimitsCommand::fromDegrees(doc.get(), hip, {{{-10, 10}, {-20, 20}, {0, 5}}}));
        QCOMPARE(doc->rig().joint(hip)->limits.mode, LimitMode::SwingTwist);
        QCOMPARE(doc->rig().joint(hip)->limits.swingTwist, st.swingTwist);
    }

    void impossibleSwingTwistIsRefused_data()
    {
        QTest::addColumn<int>("variant");
        QTest::addColumn<QString>("message");
        QTest::newRow("twist axis") << 0 << "the twist axis must be a unit vector";
        QTest::newRow("swing axis") << 1 << "perpendicular to the twist axis";
        QTest::newRow("half-angle") << 2 << "half-angles must lie between 0° and 180°";
        QTest::newRow("twist min > max") << 3 << "is greater than the maximum";
        QTest::newRow("box min > max") << 4 << "is greater than the maximum";
    }

    void impossibleSwingTwistIsRefused()
    {
        QFETCH(int, variant);
        QFETCH(QString, message);
        auto doc = makeDocument();
        DofLimits l;
        l.mode = LimitMode::SwingTwist;
        switch (variant) {
        case 0:
            l.swingTwist.twistAxis = {0, 0, 0};
            break;
        case 1:
            l.swingTwist.swingAxis = l.swingTwist.twistAxis;
            break;
        case 2:
            l.swingTwist.swing[1] = 4.0;
            break;
        case 3:
            l.swingTwist.twist = {0.5, -0.5};
            break;
        case 4:
            l.axis[1] = {0.5, -0.5};
            break;
        }
        const QString problem = SetDofLimitsCommand::validate(l);
        QVERIFY2(problem.contains(message), qPrintable(problem));
        REFUSE(*doc, std::make_unique<SetDofLimitsCommand>(doc.get(), idOf(*doc, "l_hip"), l));
    }

    void everyLimitFieldSurvivesAnMs3dRoundTrip()
    {
        DocumentContent content = makeContent();
        std::vector<RigJoint> joints = content.rig.joints();
        joints[1].limits.axis = {AxisLimit{-1, 1}, AxisLimit{0.2, 0.4}, AxisLimit{}};
        joints[1].limits.locked = {false, true, false};
        DofLimits &st = joints[4].limits;
        st.mode = LimitMode::SwingTwist;
        st.axis[0] = {-0.3, 0.3}; // kept for when the mode goes back to the box
        st.swingTwist = SwingTwistLimit::aroundAxis({0.1, -1, 0.05});
        st.swingTwist.twist = {-0.7, 0.2};
        st.swingTwist.swing = {1.1, 0.6, 0.3, 0.9};
        st.swingTwist.twistLocked = true;
        joints[5].type = JointType::Hinge;
        joints[5].limits.axis[0] = {0, 2.2};
        joints[5].limits.locked[0] = true;
        QVERIFY(content.rig.setJoints(joints));
        QTemporaryDir dir;
        const QString path = dir.filePath("limits.ms3d");
        IoError error;
        QVERIFY2(Ms3dFormat().write(path, content, {}, &error, nullptr),
                 qPrintable(error.message()));
        DocumentContent back;
        QStringList warnings;
        QVERIFY(Ms3dFormat().read(path, &back, &error, &warnings));
        for (const QString &w :
             warnings) // (the fixture's deliberately non-manifold triangle warns)
            QVERIFY2(!w.contains(QLatin1String("Marionette")), qPrintable(w));
        QCOMPARE(back.rig.jointCount(), content.rig.jointCount());
        for (const RigJoint &j : content.rig.joints()) {
            const RigJoint *b = back.rig.joint(back.rig.findByName(j.name));
            QVERIFY(b);
            QVERIFY2(b->limits == j.limits, qPrintable(j.name));
            QCOMPARE(b->type, j.type);
        }
        QCOMPARE(back.rig.joint(back.rig.findByName(joints[4].name))->limits, st);
    }

    void versionOneBlocksStillRead()
    {
        // A block as version 1 wrote it: box ranges only, no modes, locks or poses.
        const QByteArray comment =
            "my notes\n-----BEGIN MARIONETTE PROJECT DATA v1-----\n"
            R"({"format":"marionette","version":1,"template":"","hanim_frame":false,)"
            R"("units_per_metre":1,"joints":[{"name":"knee","type":"hinge","axis":[1,0,0],)"
            R"("limits_rad":[[0,2.2689],[-6.283185307179586,6.283185307179586],)"
            R"([-6.283185307179586,6.283185307179586]],"pose_rad":[0,0,0],"offset":[0,0,0],)"
            R"("rest_rotation_rad":[0,0,0]}],"reference_images":[]})"
            "\n-----END MARIONETTE PROJECT DATA-----";
        QByteArray user;
        MarionetteBlock block;
        QStringList warnings;
        QVERIFY(MarionetteBlock::extract(comment, &user, &block, &warnings));
        QVERIFY2(warnings.isEmpty(), qPrintable(warnings.join('\n')));
        QCOMPARE(user, QByteArray("my notes"));
        QCOMPARE(int(block.joints.size()), 1);
        const DofLimits &l = block.joints[0].limits;
        QCOMPARE(l.mode, LimitMode::EulerBox);
        QCOMPARE(l.locked, (std::array<bool, 3>{false, false, false}));
        QCOMPARE(l.axis[0].max, 2.2689);
        QVERIFY(l.swingTwist == SwingTwistLimit());
        QVERIFY(block.namedPoses.empty());
        // Damaged new fields are reported and the joint's data ignored, the rest read.
        QByteArray bad = block.encode();
        bad.replace(R"("limits_rad")", R"("locks":["w"],"limits_rad")");
        MarionetteBlock damaged;
        warnings.clear();
        QVERIFY(MarionetteBlock::extract(bad, &user, &damaged, &warnings));
        QCOMPARE(warnings.size(), 1);
        QVERIFY(damaged.joints.empty());
    }
};

QTEST_GUILESS_MAIN(TestLimits)
#include "tst_limits.moc"
