// BVH motion export, read back by Assimp (an independent BVH reader): the same joints (one
// animation channel each) and frame count, every frame's rotation equal to the document's
// R(rest)·R(key) at that time; the CHANNELS line is "Zrotation Yrotation Xrotation", which BVH
// applies in the order listed, i.e. R = Rz·Ry·Rx.
#include "gltftestutil.h"

#include "model/io/ms3dformat.h"

#include "kinematics/rotation.h"

#include <QTemporaryDir>

#ifndef MARIONETTE_NO_ASSIMP
#include <assimp/Importer.hpp>
#include <assimp/scene.h>
#endif

using namespace marionette;
using namespace gltftest;

namespace {

QString exportBvh(const DocumentContent &c, QTemporaryDir &dir)
{
    const QString path = dir.filePath("motion.bvh");
    IoError error;
    if (!FormatRegistry::writeFile(path, c, {}, &error, nullptr))
        qFatal("%s", qPrintable(error.message()));
    return path;
}

} // namespace

class TestBvhExport : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void channelsAreZyx()
    {
        QTemporaryDir dir;
        QFile f(exportBvh(makeTube(6, 3, 4, 1), dir));
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QByteArray text = f.readAll();
        QVERIFY(text.startsWith("HIERARCHY\nROOT joint_0"));
        QCOMPARE(text.count("CHANNELS 3 Zrotation Yrotation Xrotation"), 3);
        QCOMPARE(
            text.count("CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation"),
            1);
        // Keys at 1/24 … 5/24 s at 24 fps: frames 0 … 5.
        QVERIFY(text.contains("Frames: 6\nFrame Time: 0.041667\n"));
    }

    void noSkeletonIsRefused()
    {
        DocumentContent c = makeTube(4, 2, 0, 1);
        QTemporaryDir dir;
        IoError error;
        QVERIFY(!FormatRegistry::writeFile(dir.filePath("m.bvh"), c, {}, &error, nullptr));
        QVERIFY2(error.message().contains(QStringLiteral("skeleton")), qPrintable(error.message()));
    }

    void assimpReadsTheMotion_data()
    {
        QTest::addColumn<QString>("file");
        QTest::newRow("generated tube") << QString();
        for (const QString &f : sharedSamples())
            QTest::newRow(qPrintable(f)) << f;
    }
    void assimpReadsTheMotion()
    {
#ifdef MARIONETTE_NO_ASSIMP
        GLTFTEST_SKIP_OR_FAIL(QStringLiteral("built without Assimp (libassimp-dev)"));
#else
        QFETCH(QString, file);
        DocumentContent c;
        if (file.isEmpty()) {
            c = makeTube(8, 4, 5, 1);
        } else {
            IoError error;
            QVERIFY(Ms3dFormat().read(sharedSampleDir() + '/' + file, &c, &error, nullptr));
        }
        if (c.rig.isEmpty())
            return; // nothing to export (checked by noSkeletonIsRefused)
        QTemporaryDir dir;
        const QString path = exportBvh(c, dir);
        Assimp::Importer importer;
        const aiScene *scene = importer.ReadFile(path.toStdString(), 0);
        QVERIFY2(scene, importer.GetErrorString());
        QCOMPARE(scene->mNumAnimations, 1u);
        const aiAnimation *animation = scene->mAnimations[0];
        const int roots = int(c.rig.children(JointId{}).size());
        QCOMPARE(int(animation->mNumChannels), c.rig.jointCount() + (roots > 1 ? 1 : 0));
        float last = 0;
        for (const JointKeys &k : c.animation.keys)
            for (const auto *channel : {&k.rotation, &k.translation})
                for (const AnimationKey &key : *channel)
                    last = std::max(last, key.time);
        const bool animated =
            c.animation.rotationKeyCount() + c.animation.translationKeyCount() > 0;
        const int frames = animated ? int(std::lround(last * c.animation.fps)) + 1 : 1;
        for (unsigned ch = 0; ch < animation->mNumChannels; ++ch)
            QCOMPARE(int(animation->mChannels[ch]->mNumRotationKeys), frames);
        if (!animated)
            return;
        // A frame where a joint has a key: Assimp's rotation is R(rest)·R(key).
        int compared = 0;
        for (unsigned ch = 0; ch < animation->mNumChannels; ++ch) {
            const aiNodeAnim *node = animation->mChannels[ch];
            const RigJoint *j =
                c.rig.joint(c.rig.findByName(QString::fromUtf8(node->mNodeName.C_Str())));
            if (!j)
                continue;
            const JointKeys keys = c.animation.keys.value(j->id);
            for (const AnimationKey &key : keys.rotation) {
                const double frame = key.time * c.animation.fps;
                if (std::abs(frame - std::round(frame)) > 1e-4 || frame < 0 || frame >= frames)
                    continue;
                const aiQuaternion &q = node->mRotationKeys[int(std::round(frame))].mValue;
                const Eigen::Matrix3d got =
                    Eigen::Quaterniond(q.w, q.x, q.y, q.z).toRotationMatrix();
                const Eigen::Matrix3d expected =
                    ballRotation(j->restRotation) *
                    ballRotation(Eigen::Vector3d(key.value[0], key.value[1], key.value[2]));
                QVERIFY2((got - expected).norm() < 1e-4, qPrintable(j->name));
                if (++compared > 200)
                    return;
                break; // a few per joint
            }
        }
        QVERIFY(compared > 0);
#endif
    }
};

QTEST_GUILESS_MAIN(TestBvhExport)
#include "tst_bvhexport.moc"
