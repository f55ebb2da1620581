// The keyframe model on MilkShape's own files (../shared/testdata/ms3d): sampling against a
// transliteration of MilkShape's viewer (msModel::EvaluateJoint and the Half-Life mathlib it
// uses, in float, with its own quaternion formulas), key editing, the pose library, save →
// reload, SetAnimationCommand, and removing or reparenting a joint without changing the
// animation in world space.

#include "commandtestsupport.h"

#include "model/animationedit.h"
#include "model/animationsampler.h"
#include "model/commands/removejointcommand.h"
#include "model/commands/reparentjointcommand.h"
#include "model/commands/setanimationcommand.h"
#include "model/io/ms3dformat.h"

#include "kinematics/rotation.h"

#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

#include <cmath>
#include <set>

using namespace marionette;
using namespace marionette::testing;

namespace {

QString sampleDir()
{
    return QStringLiteral(MARIONETTE_SHARED_DIR "/testdata/ms3d/");
}

// The animated samples (SOURCES.md); the Bird has rest rotations on 10 of its 12 joints.
const char *const kAnimated[] = {"h3dview_Bird.ms3d", "psionic_zombie02.ms3d",
                                 "angle3d_animated_cylinder.ms3d", "javatest_mech10.ms3d",
                                 "psionic_beast.ms3d"};

/// Skips when ../shared is missing, but fails on CI, where it must be there.
#define REQUIRE_SAMPLE(path)                                                                       \
    do {                                                                                           \
        if (!QFile::exists(path)) {                                                                \
            if (qgetenv("CI") == "true")                                                           \
                QFAIL(qPrintable(QStringLiteral("%1 missing on CI").arg(path)));                   \
            QSKIP(qPrintable(                                                                      \
                QStringLiteral("%1 missing (a fresh clone has no ../shared)").arg(path)));         \
        }                                                                                          \
    } while (false)

bool load(const QString &path, DocumentContent *content)
{
    IoError error;
    QStringList warnings;
    return Ms3dFormat().read(path, content, &error, &warnings);
}

// --- MilkShape's viewer, transliterated (float, its conventions) ---------------------------

void angleQuaternion(const float *angles, float q[4])
{
    const float sy = std::sin(angles[2] * 0.5f), cy = std::cos(angles[2] * 0.5f);
    const float sp = std::sin(angles[1] * 0.5f), cp = std::cos(angles[1] * 0.5f);
    const float sr = std::sin(angles[0] * 0.5f), cr = std::cos(angles[0] * 0.5f);
    q[0] = sr * cp * cy - cr * sp * sy;
    q[1] = cr * sp * cy + sr * cp * sy;
    q[2] = cr * cp * sy - sr * sp * cy;
    q[3] = cr * cp * cy + sr * sp * sy;
}

void quaternionSlerp(const float p[4], const float qIn[4], float t, float qt[4])
{
    float q[4] = {qIn[0], qIn[1], qIn[2], qIn[3]};
    float a = 0, b = 0;
    for (int i = 0; i < 4; ++i) {
        a += (p[i] - q[i]) * (p[i] - q[i]);
        b += (p[i] + q[i]) * (p[i] + q[i]);
    }
    if (a > b)
        for (float &x : q)
            x = -x;
    const float cosom = p[0] * q[0] + p[1] * q[1] + p[2] * q[2] + p[3] * q[3];
    float sclp, sclq;
    if ((1.0f - cosom) > 0.00000001f) {
        const float omega = std::acos(cosom), sinom = std::sin(omega);
        sclp = std::sin((1.0f - t) * omega) / sinom;
        sclq = std::sin(t * omega) / sinom;
    } else {
        sclp = 1.0f - t;
        sclq = t;
    }
    for (int i = 0; i < 4; ++i)
        qt[i] = sclp * p[i] + sclq * q[i];
}

Eigen::Matrix3d quaternionMatrix(const float q[4])
{
    Eigen::Matrix3d m;
    m(0, 0) = 1.0 - 2.0 * q[1] * q[1] - 2.0 * q[2] * q[2];
    m(1, 0) = 2.0 * q[0] * q[1] + 2.0 * q[3] * q[2];
    m(2, 0) = 2.0 * q[0] * q[2] - 2.0 * q[3] * q[1];
    m(0, 1) = 2.0 * q[0] * q[1] - 2.0 * q[3] * q[2];
    m(1, 1) = 1.0 - 2.0 * q[0] * q[0] - 2.0 * q[2] * q[2];
    m(2, 1) = 2.0 * q[1] * q[2] + 2.0 * q[3] * q[0];
    m(0, 2) = 2.0 * q[0] * q[2] + 2.0 * q[3] * q[1];
    m(1, 2) = 2.0 * q[1] * q[2] - 2.0 * q[3] * q[0];
    m(2, 2) = 1.0 - 2.0 * q[0] * q[0] - 2.0 * q[1] * q[1];
    return m;
}

/// msModel::EvaluateJoint's matAnimate for one joint (keys' time already × fps in the viewer).
Eigen::Matrix4d viewerAnimate(const JointKeys &k, float fps, float frame)
{
    fps = fps < 1.0f ? 1.0f : fps;
    auto time = [&](const AnimationKey &key) { return key.time * fps; };
    float pos[3] = {0, 0, 0};
    const int np = int(k.translation.size());
    if (np > 0) {
        int i1 = -1;
        for (int i = 0; i < np - 1; ++i)
            if (frame >= time(k.translation[i]) && frame < time(k.translation[i + 1])) {
                i1 = i;
                break;
            }
        if (i1 < 0) {
            const AnimationKey &key =
                frame < time(k.translation[0]) ? k.translation[0] : k.translation[np - 1];
            std::copy(key.value.begin(), key.value.end(), pos);
        } else {
            // SetupTangents: looped, weighted by the intervals; zero with two keys or fewer.
            auto tangent = [&](int kk, float out[3], float in[3]) {
                for (int c = 0; c < 3; ++c)
                    out[c] = in[c] = 0;
                if (np <= 2)
                    return;
                const int k0 = kk == 0 ? np - 1 : kk - 1, k2 = kk + 1 >= np ? 0 : kk + 1;
                const float dt1 = time(k.translation[kk]) - time(k.translation[k0]);
                const float dt2 = time(k.translation[k2]) - time(k.translation[kk]);
                for (int c = 0; c < 3; ++c) {
                    const float t = k.translation[k2].value[c] - k.translation[k0].value[c];
                    in[c] = t * dt1 / (dt1 + dt2);
                    out[c] = t * dt2 / (dt1 + dt2);
                }
            };
            float out0[3], in0[3], out1[3], in1[3];
            tangent(i1, out0, in0);
            tangent(i1 + 1, out1, in1);
            const float t = (frame - time(k.translation[i1])) /
                            (time(k.translation[i1 + 1]) - time(k.translation[i1]));
            const float t2 = t * t, t3 = t2 * t;
            const float h1 = 2.0f * t3 - 3.0f * t2 + 1.0f, h2 = -2.0f * t3 + 3.0f * t2;
            const float h3 = t3 - 2.0f * t2 + t, h4 = t3 - t2;
            for (int c = 0; c < 3; ++c)
                pos[c] = h1 * k.translation[i1].value[c] + h3 * out0[c] +
                         h2 * k.translation[i1 + 1].value[c] + h4 * in1[c];
        }
    }
    float quat[4] = {0, 0, 0, 1};
    const int nr = int(k.rotation.size());
    if (nr > 0) {
        int i1 = -1;
        for (int i = 0; i < nr - 1; ++i)
            if (frame >= time(k.rotation[i]) && frame < time(k.rotation[i + 1])) {
                i1 = i;
                break;
            }
        if (i1 < 0) {
            angleQuaternion(frame < time(k.rotation[0]) ? k.rotation[0].value.data()
                                                        : k.rotation[nr - 1].value.data(),
                            quat);
        } else {
            const float t =
                (frame - time(k.rotation[i1])) / (time(k.rotation[i1 + 1]) - time(k.rotation[i1]));
            float q1[4], q2[4];
            angleQuaternion(k.rotation[i1].value.data(), q1);
            angleQuaternion(k.rotation[i1 + 1].value.data(), q2);
            quaternionSlerp(q1, q2, t, quat);
        }
    }
    Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
    m.topLeftCorner<3, 3>() = quaternionMatrix(quat);
    m.topRightCorner<3, 1>() = Eigen::Vector3d(pos[0], pos[1], pos[2]);
    return m;
}

/// The frames a re-expressed animation matches exactly: every whole frame up to the last key
/// and every key's own frame (between them interpolation differs slightly).
std::vector<double> checkFrames(const DocumentContent &c)
{
    std::set<double> frames;
    for (double f = 1.0; f <= std::ceil(lastKeyFrame(c.animation)); f += 1.0)
        frames.insert(f);
    for (const JointKeys &k : c.animation.keys)
        for (const auto *channel : {&k.rotation, &k.translation})
            for (const AnimationKey &key : *channel)
                frames.insert(keyFrame(key, c.animation.fps));
    return {frames.begin(), frames.end()};
}

/// Largest world-matrix difference over the joints both have, at `frames`.
double animationDifference(const DocumentContent &a, const DocumentContent &b,
                           const std::vector<double> &frames)
{
    double d = 0;
    for (double f : frames) {
        const std::vector<Eigen::Matrix4d> wa = animatedWorldMatrices(a.animation, a.rig, f);
        const std::vector<Eigen::Matrix4d> wb = animatedWorldMatrices(b.animation, b.rig, f);
        for (int i = 0; i < b.rig.jointCount(); ++i) {
            const int k = a.rig.indexOf(b.rig.joints()[i].id);
            if (k >= 0)
                d = std::max(d, (wa[k] - wb[i]).cwiseAbs().maxCoeff());
        }
    }
    return d;
}

/// A scale for tolerances: the model's rest extent.
double modelSize(const DocumentContent &c)
{
    double size = 1e-9;
    for (const Eigen::Vector3d &p : c.rig.restWorldPositions())
        size = std::max(size, p.cwiseAbs().maxCoeff());
    return size;
}

} // namespace

class TestAnimation : public QObject
{
    Q_OBJECT

private slots:
    void samplesAsMilkShapePlays_data()
    {
        QTest::addColumn<QString>("file");
        for (const char *f : kAnimated)
            QTest::newRow(f) << QString::fromLatin1(f);
    }

    void samplesAsMilkShapePlays()
    {
        QFETCH(QString, file);
        const QString path = sampleDir() + file;
        REQUIRE_SAMPLE(path);
        DocumentContent c;
        QVERIFY(load(path, &c));
        QVERIFY(!c.animation.keys.isEmpty());
        const double last = lastKeyFrame(c.animation);
        QVERIFY(last > 1);
        int compared = 0;
        for (double frame = -1.0; frame <= last + 2.0; frame += 0.37) {
            const std::vector<JointSample> s = sampleAnimation(c.animation, c.rig, frame);
            for (int i = 0; i < c.rig.jointCount(); ++i) {
                const auto it = c.animation.keys.constFind(c.rig.joints()[i].id);
                if (it == c.animation.keys.cend())
                    continue;
                const Eigen::Matrix4d ref = viewerAnimate(*it, c.animation.fps, float(frame));
                const double rot = (s[i].rotation.toRotationMatrix() - ref.topLeftCorner<3, 3>())
                                       .cwiseAbs()
                                       .maxCoeff();
                const double pos = (s[i].translation - Eigen::Vector3d(ref.topRightCorner<3, 1>()))
                                       .cwiseAbs()
                                       .maxCoeff();
                QVERIFY2(rot < 2e-5,
                         qPrintable(QString("joint %1 frame %2: %3").arg(i).arg(frame).arg(rot)));
                QVERIFY2(pos < 2e-5 * std::max(1.0, modelSize(c)),
                         qPrintable(QString("joint %1 frame %2: %3").arg(i).arg(frame).arg(pos)));
                ++compared;
            }
        }
        QVERIFY(compared > 100);
        // The linear variant passes through the same keys.
        const auto it = c.animation.keys.cbegin();
        if (!it->translation.empty()) {
            const AnimationKey &k = it->translation.back();
            const Eigen::Vector3d v =
                sampleTranslation(it->translation, keyFrame(k, c.animation.fps), c.animation.fps,
                                  KeyInterpolation::Linear);
            QVERIFY((v - Eigen::Vector3d(k.value[0], k.value[1], k.value[2])).norm() < 1e-6);
        }
    }

    void saveAndReloadKeepsKeys_data() { samplesAsMilkShapePlays_data(); }

    void saveAndReloadKeepsKeys()
    {
        QFETCH(QString, file);
        const QString path = sampleDir() + file;
        REQUIRE_SAMPLE(path);
        DocumentContent c;
        QVERIFY(load(path, &c));
        // With a pose library entry too, which only the Marionette block carries.
        std::optional<Animation> withPose =
            withNamedPose(c.animation, c.rig, QStringLiteral("held"), nextFreeFrame(c.animation));
        QVERIFY(withPose);
        c.animation = *withPose;
        QTemporaryDir dir;
        const QString out = dir.filePath("round.ms3d");
        IoError error;
        QVERIFY2(Ms3dFormat().write(out, c, {}, &error, nullptr), qPrintable(error.message()));
        DocumentContent back;
        QVERIFY(load(out, &back));
        QVERIFY(back.animation == c.animation);
        QCOMPARE(animationDifference(c, back, checkFrames(c)), 0.0);
    }

    void setAndDeleteKeys()
    {
        const QString path = sampleDir() + "psionic_zombie02.ms3d";
        REQUIRE_SAMPLE(path);
        DocumentContent c;
        QVERIFY(load(path, &c));
        const RigJoint &joint = c.rig.joints()[3];
        const int frame = 7;
        const KeyValue v{joint.id, Eigen::Vector3d(0.3, -0.2, 0.5), Eigen::Vector3d(0, 0.01, 0)};
        const Animation keyed = withKeys(c.animation, std::span(&v, 1), frame);
        const JointKeys &k = keyed.keys[joint.id];
        // Sorted, one key on the frame, and sampling the frame gives it back.
        QVERIFY(std::is_sorted(
            k.rotation.begin(), k.rotation.end(),
            [](const AnimationKey &a, const AnimationKey &b) { return a.time < b.time; }));
        const Eigen::Quaterniond q = sampleRotation(k.rotation, frame, keyed.fps);
        QVERIFY(q.angularDistance(Eigen::Quaterniond(ballRotation(v.rotation))) < 1e-6);
        QVERIFY((sampleTranslation(k.translation, frame, keyed.fps) - *v.translation).norm() <
                1e-6);
        const std::vector<Eigen::Vector3d> angles = sampledPoseAngles(keyed, c.rig, frame);
        QVERIFY((angles[3] - v.rotation).norm() < 1e-6);
        // Setting it again replaces it; deleting it leaves the other keys as they were.
        const Animation twice = withKeys(keyed, std::span(&v, 1), frame);
        QCOMPARE(twice.rotationKeyCount(), keyed.rotationKeyCount());
        const JointId ids[] = {joint.id};
        const Animation removed = withoutKeys(keyed, ids, frame);
        const bool hadKeyAtFrame = removed.rotationKeyCount() != c.animation.rotationKeyCount();
        if (!hadKeyAtFrame) {
            QCOMPARE(removed.keys, c.animation.keys);
        }

        // As an undo command.
        Document doc;
        doc.resetContent(c);
        const QByteArray before = doc.fingerprint();
        PUSH(std::make_unique<SetAnimationCommand>(&doc, keyed, QStringLiteral("Set key")));
        QVERIFY(doc.content().animation == keyed);
        checkUndoRedo(doc, before);
        Animation bad = keyed;
        bad.keys[joint.id].rotation[0].value[1] = std::numeric_limits<float>::quiet_NaN();
        REFUSE(doc, std::make_unique<SetAnimationCommand>(&doc, bad, QStringLiteral("bad")));
    }

    void poseLibrary()
    {
        Document doc;
        doc.resetContent(makeContent());
        Rig rig = doc.rig();
        std::vector<RigJoint> joints = rig.joints();
        for (std::size_t i = 0; i < joints.size(); ++i)
            joints[i].pose = Eigen::Vector3d(0.1 * i, -0.05 * i, 0.02);
        QVERIFY(rig.setJoints(joints));
        QString error;
        QVERIFY(!withNamedPose(doc.content().animation, rig, QString(), 3, &error));
        QVERIFY(!error.isEmpty());
        QVERIFY(!withNamedPose(doc.content().animation, rig, "wave", 0, &error));
        const int frame = nextFreeFrame(doc.content().animation);
        QVERIFY(frame > lastKeyFrame(doc.content().animation));
        const std::optional<Animation> stored =
            withNamedPose(doc.content().animation, rig, "wave", frame, &error);
        QVERIFY(stored);
        QCOMPARE(findNamedPose(*stored, "wave")->frame, frame);
        const std::vector<Eigen::Vector3d> recalled = sampledPoseAngles(*stored, rig, frame);
        for (std::size_t i = 0; i < joints.size(); ++i)
            QVERIFY((recalled[i] - joints[i].pose).norm() < 1e-6);
        PUSH(std::make_unique<SetAnimationCommand>(&doc, *stored, QStringLiteral("Store pose")));
        // Saved in the Marionette block, next to MilkShape's keys.
        QTemporaryDir dir;
        const QString out = dir.filePath("poses.ms3d");
        IoError ioError;
        QVERIFY(Ms3dFormat().write(out, doc.content(), {}, &ioError, nullptr));
        DocumentContent back;
        QVERIFY(load(out, &back));
        QCOMPARE(back.animation.namedPoses, stored->namedPoses);
        // Removing it (and its keys) gives the animation back as it was.
        const Animation without = withoutNamedPose(*stored, rig, "wave", true);
        QVERIFY(without.namedPoses.empty());
        QCOMPARE(without.keys, makeContent().animation.keys);
        Animation duplicate = *stored;
        duplicate.namedPoses.push_back({"wave", 2});
        REFUSE(doc, std::make_unique<SetAnimationCommand>(&doc, duplicate, "dup"));
    }

    void removingAJointKeepsTheAnimation_data() { samplesAsMilkShapePlays_data(); }

    void removingAJointKeepsTheAnimation()
    {
        QFETCH(QString, file);
        const QString path = sampleDir() + file;
        REQUIRE_SAMPLE(path);
        DocumentContent c;
        QVERIFY(load(path, &c));
        // An animated joint with children (the case that needs re-expressing).
        JointId victim;
        for (const RigJoint &j : c.rig.joints()) {
            if (c.animation.keys.contains(j.id) && !c.rig.children(j.id).empty() &&
                j.parent.isValid()) {
                victim = j.id;
                break;
            }
        }
        if (!victim.isValid())
            QSKIP("no animated joint with children and a parent");
        Document doc;
        doc.resetContent(c);
        const QByteArray before = doc.fingerprint();
        PUSH(std::make_unique<RemoveJointCommand>(&doc, victim));
        const double d = animationDifference(c, doc.content(), checkFrames(c));
        QVERIFY2(d < 1e-4 * modelSize(c), qPrintable(QString::number(d)));
        checkUndoRedo(doc, before);
    }

    void reparentingAJointKeepsTheAnimation_data() { samplesAsMilkShapePlays_data(); }

    void reparentingAJointKeepsTheAnimation()
    {
        QFETCH(QString, file);
        const QString path = sampleDir() + file;
        REQUIRE_SAMPLE(path);
        DocumentContent c;
        QVERIFY(load(path, &c));
        // A joint under an animated parent moves to a root (if the parent is one) or to its
        // grandparent: both change what its keys are relative to.
        JointId moved, target;
        for (const RigJoint &j : c.rig.joints()) {
            const RigJoint *parent = c.rig.joint(j.parent);
            if (parent && c.animation.keys.contains(parent->id)) {
                moved = j.id;
                target = parent->parent;
                break;
            }
        }
        if (!moved.isValid())
            QSKIP("no joint under an animated parent");
        Document doc;
        doc.resetContent(c);
        const QByteArray before = doc.fingerprint();
        PUSH(std::make_unique<ReparentJointCommand>(&doc, moved, target));
        QCOMPARE(doc.rig().joint(moved)->parent, target);
        const double d = animationDifference(c, doc.content(), checkFrames(c));
        QVERIFY2(d < 1e-4 * modelSize(c), qPrintable(QString::number(d)));
        checkUndoRedo(doc, before);
    }
};

QTEST_GUILESS_MAIN(TestAnimation)
#include "tst_animation.moc"
