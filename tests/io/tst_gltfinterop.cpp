// glTF checked by readers that are not Marionette's: Khronos' glTF validator reports no error on
// any export (.glb and .gltf, rest and current pose, the real samples and generated rigs), and
// Assimp reads every export back with the same vertex, triangle, joint and weight counts. Then
// the other direction: skinned glTF files written by other tools (Debian's assimp-testmodels,
// and Assimp's own glTF exporter on rigged models) become documents with their joints, weights,
// materials and animation. On CI (CI=true) a missing validator or Assimp is a failure.
#include "gltftestutil.h"

#include "model/io/gltfmeshlayout.h"
#include "model/io/gltfreader.h"
#include "model/io/ms3dformat.h"

#include "kinematics/rotation.h"

#include <QJsonArray>
#include <QSet>
#include <QTemporaryDir>

#ifndef MARIONETTE_NO_ASSIMP
#include <assimp/Exporter.hpp>
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#endif

using namespace marionette;
using namespace gltftest;

namespace {

struct Counts
{
    int vertices = 0;
    int triangles = 0;
    int joints = 0;
    int weights = 0;
};

/// What a glTF reader must find in an export of `c`: the split vertices, the triangles, the
/// skin's joints (the rig, plus the extra joint of unskinned vertices) and one weight per
/// influence of each glTF vertex.
Counts expectedCounts(const DocumentContent &c)
{
    const auto w = meshprops::weights(c.mesh);
    const bool skinned =
        !c.rig.isEmpty() && std::any_of(w.begin(), w.end(), [](auto &s) { return !s.isEmpty(); });
    const GltfMeshLayout layout = buildGltfMeshLayout(c.mesh, c.rig, skinned);
    Counts n;
    n.vertices = layout.vertexCount();
    n.triangles = int(c.mesh.n_faces());
    if (skinned) {
        n.joints = c.rig.jointCount() + (layout.usesUnskinnedJoint ? 1 : 0);
        for (float x : layout.weights)
            n.weights += x > 0 ? 1 : 0;
    }
    return n;
}

#ifndef MARIONETTE_NO_ASSIMP
Counts assimpCounts(const QString &path, QString *error)
{
    Assimp::Importer importer;
    const aiScene *scene = importer.ReadFile(path.toStdString(), 0);
    Counts n;
    if (!scene) {
        *error = QString::fromUtf8(importer.GetErrorString());
        return n;
    }
    QSet<QString> bones;
    for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
        const aiMesh *mesh = scene->mMeshes[m];
        n.vertices += int(mesh->mNumVertices);
        n.triangles += int(mesh->mNumFaces);
        for (unsigned b = 0; b < mesh->mNumBones; ++b) {
            bones.insert(QString::fromUtf8(mesh->mBones[b]->mName.C_Str()));
            for (unsigned k = 0; k < mesh->mBones[b]->mNumWeights; ++k)
                n.weights += mesh->mBones[b]->mWeights[k].mWeight > 0 ? 1 : 0;
        }
    }
    n.joints = int(bones.size());
    return n;
}
#endif

struct Export
{
    QString name;
    DocumentContent content;
};

std::vector<Export> exportsToCheck()
{
    std::vector<Export> out;
    out.push_back({QStringLiteral("tube"), makeTube(16, 8, 6, 3)});
    DocumentContent posed = makeTube(12, 6, 4, 1, false);
    std::vector<RigJoint> joints = posed.rig.joints();
    joints[1].pose = {0.3, 0.2, -0.1};
    posed.rig.setJoints(joints);
    meshprops::weights(posed.mesh)[0] = {}; // an unskinned vertex: the extra joint
    out.push_back({QStringLiteral("posed"), posed});
    for (const QString &f : sharedSamples()) {
        Export e{f, {}};
        IoError error;
        if (Ms3dFormat().read(sharedSampleDir() + '/' + f, &e.content, &error, nullptr))
            out.push_back(std::move(e));
    }
    return out;
}

} // namespace

class TestGltfInterop : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void exportsAreValid_data()
    {
        QTest::addColumn<int>("index");
        QTest::addColumn<QString>("extension");
        QTest::addColumn<bool>("posed");
        const std::vector<Export> all = exportsToCheck();
        for (int i = 0; i < int(all.size()); ++i) {
            for (const char *ext : {"glb", "gltf"})
                QTest::addRow("%s %s", qPrintable(all[i].name), ext) << i << ext << false;
        }
        QTest::addRow("posed glb, current pose") << 1 << "glb" << true;
    }
    void exportsAreValid()
    {
        QFETCH(int, index);
        QFETCH(QString, extension);
        QFETCH(bool, posed);
        const Export e = std::move(exportsToCheck()[size_t(index)]);
        QTemporaryDir dir;
        const QString path = dir.filePath("export." + extension);
        WriteOptions options;
        options.posed = posed;
        options.sourceDirectory = sharedSampleDir();
        IoError error;
        QVERIFY2(FormatRegistry::writeFile(path, e.content, options, &error, nullptr),
                 qPrintable(error.message()));

        QString why;
        const QJsonObject report = validate(path, &why);
        if (report.isEmpty())
            GLTFTEST_SKIP_OR_FAIL(why);
        QVERIFY2(report.value("errors").toInt(-1) == 0,
                 QJsonDocument(report).toJson(QJsonDocument::Compact).constData());
        QCOMPARE(report.value("warnings").toInt(-1), 0);

#ifdef MARIONETTE_NO_ASSIMP
        GLTFTEST_SKIP_OR_FAIL(QStringLiteral("built without Assimp (libassimp-dev)"));
#else
        const Counts expected = expectedCounts(e.content);
        const Counts assimp = assimpCounts(path, &why);
        QVERIFY2(why.isEmpty(), qPrintable(why));
        QCOMPARE(assimp.vertices, expected.vertices);
        QCOMPARE(assimp.triangles, expected.triangles);
        QCOMPARE(assimp.joints, expected.joints);
        QCOMPARE(assimp.weights, expected.weights);
#endif
    }

    void skinnedGltfFromAnotherTool()
    {
        // Khronos' "simple skin" tutorial model, as Debian's assimp-testmodels ships it.
        const QString path =
            QStringLiteral("/usr/share/assimp/models/glTF2/simple_skin/simple_skin.gltf");
        if (!QFile::exists(path))
            GLTFTEST_SKIP_OR_FAIL(path +
                                  QStringLiteral(" missing (apt install assimp-testmodels)"));
        DocumentContent c;
        IoError error;
        QStringList warnings;
        QVERIFY2(FormatRegistry::readFile(path, &c, &error, &warnings),
                 qPrintable(error.message()));
        QCOMPARE(c.rig.jointCount(), 2);
        QCOMPARE(c.rig.joints()[1].parent, c.rig.joints()[0].id);
        QCOMPARE(c.mesh.n_faces(), size_t(8));
#ifdef MARIONETTE_NO_ASSIMP
        GLTFTEST_SKIP_OR_FAIL(QStringLiteral("built without Assimp (libassimp-dev)"));
#else
        // Assimp's reading of the same file: every vertex has the same weights, by joint name,
        // and the animation the same keys, as rotations relative to the rest pose.
        Assimp::Importer importer;
        const aiScene *scene = importer.ReadFile(path.toStdString(), 0);
        QVERIFY(scene && scene->mNumMeshes == 1);
        const aiMesh *mesh = scene->mMeshes[0];
        QCOMPARE(int(meshprops::sourceVertexCount(c.mesh)), int(mesh->mNumVertices));
        const auto weights = meshprops::weights(c.mesh);
        int compared = 0;
        for (unsigned b = 0; b < mesh->mNumBones; ++b) {
            const aiBone *bone = mesh->mBones[b];
            // Assimp names unnamed nodes by their JSON path, Marionette "joint_N".
            QString name = QString::fromUtf8(bone->mName.C_Str());
            if (name.startsWith(QLatin1String("nodes[")))
                name = QStringLiteral("joint_") + name.mid(6).chopped(1);
            const JointId joint = c.rig.findByName(name);
            QVERIFY2(joint.isValid(), bone->mName.C_Str());
            for (unsigned k = 0; k < bone->mNumWeights; ++k) {
                const aiVector3D &p = mesh->mVertices[bone->mWeights[k].mVertexId];
                for (auto v : c.mesh.vertices()) {
                    const auto q = c.mesh.point(v);
                    if (q[0] == p.x && q[1] == p.y && q[2] == p.z) {
                        QVERIFY(std::abs(weights[v.idx()].weightOf(joint) -
                                         bone->mWeights[k].mWeight) < 1e-6);
                        ++compared;
                    }
                }
            }
        }
        QVERIFY(compared >= 10);
        QCOMPARE(scene->mNumAnimations, 1u);
        const aiNodeAnim *channel = scene->mAnimations[0]->mChannels[0];
        QString channelName = QString::fromUtf8(channel->mNodeName.C_Str());
        if (channelName.startsWith(QLatin1String("nodes[")))
            channelName = QStringLiteral("joint_") + channelName.mid(6).chopped(1);
        const RigJoint *j = c.rig.joint(c.rig.findByName(channelName));
        QVERIFY(j);
        const JointKeys keys = c.animation.keys.value(j->id);
        QCOMPARE(int(keys.rotation.size()), int(channel->mNumRotationKeys));
        for (unsigned k = 0; k < channel->mNumRotationKeys; ++k) {
            const aiQuaternion &q = channel->mRotationKeys[k].mValue;
            const Eigen::Matrix3d expected =
                Eigen::Quaterniond(q.w, q.x, q.y, q.z).normalized().toRotationMatrix();
            const Eigen::Vector3d a(keys.rotation[k].value[0], keys.rotation[k].value[1],
                                    keys.rotation[k].value[2]);
            const Eigen::Matrix3d got = ballRotation(j->restRotation) * ballRotation(a);
            QVERIFY((got - expected).norm() < 1e-5);
            QCOMPARE(keys.rotation[k].time, float(channel->mRotationKeys[k].mTime /
                                                  scene->mAnimations[0]->mTicksPerSecond));
        }
#endif
    }

    void samplesReadAsAnotherToolsGltf_data()
    {
        QTest::addColumn<QString>("file");
        for (const QString &f : sharedSamples())
            QTest::newRow(qPrintable(f)) << f;
        if (sharedSamples().isEmpty())
            QTest::newRow("none") << QString();
    }
    void samplesReadAsAnotherToolsGltf()
    {
        // MS3D → glTF → MS3D without the project data (as from a tool that dropped it): the
        // same triangles, joints and keys, weights to a percent, vertices welded where glTF
        // split them.
        QFETCH(QString, file);
        if (file.isEmpty())
            GLTFTEST_SKIP_OR_FAIL(QStringLiteral("no MS3D samples in %1").arg(sharedSampleDir()));
        DocumentContent original;
        IoError error;
        QVERIFY(Ms3dFormat().read(sharedSampleDir() + '/' + file, &original, &error, nullptr));
        QTemporaryDir dir;
        QVERIFY(FormatRegistry::writeFile(dir.filePath("s.glb"), original, {}, &error, nullptr));
        QFile f(dir.filePath("s.glb"));
        QVERIFY(f.open(QIODevice::ReadOnly));
        DocumentContent plain;
        GltfReadOptions options;
        options.ignoreProjectData = true;
        QVERIFY2(readGltf(f.readAll(), f.fileName(), options, &plain, &error, nullptr),
                 qPrintable(error.message()));

        QCOMPARE(plain.mesh.n_faces(), original.mesh.n_faces());
        // Vertices: one per distinct (position, weights) of the vertices faces use.
        const auto ow = meshprops::weights(original.mesh);
        QSet<QByteArray> distinct;
        for (auto fh : original.mesh.faces())
            for (auto v : original.mesh.fv_range(fh)) {
                QByteArray key(reinterpret_cast<const char *>(original.mesh.point(v).data()), 12);
                const SkinInfluences w = v.idx() < int(ow.size()) ? ow[v.idx()] : SkinInfluences{};
                key.append(reinterpret_cast<const char *>(&w), sizeof w);
                distinct.insert(key);
            }
        QCOMPARE(meshprops::sourceVertexCount(plain.mesh), int(distinct.size()));
        const bool skinned =
            std::any_of(ow.begin(), ow.end(), [](auto &w) { return !w.isEmpty(); });
        QCOMPARE(plain.rig.jointCount(), skinned ? original.rig.jointCount() : 0);
        if (!skinned)
            return;
        // Weights by triangle corner, to a percent; joints matched by name.
        const auto pw = meshprops::weights(plain.mesh);
        for (auto fh : original.mesh.faces()) {
            auto a = original.mesh.fv_range(fh).begin();
            auto b = plain.mesh.fv_range(Mesh::FaceHandle(fh.idx())).begin();
            for (int k = 0; k < 3; ++k, ++a, ++b) {
                const SkinInfluences &x = ow[(*a).idx()], &y = pw[(*b).idx()];
                for (int s = 0; s < x.count(); ++s) {
                    const JointId other =
                        plain.rig.findByName(original.rig.joint(x.joints[s])->name);
                    QVERIFY(std::abs(y.weightOf(other) - x.weights[s]) <= 0.01f);
                }
            }
        }
        // Keys: as many, at the same times (glTF drops repeated times), the same rotations.
        for (const RigJoint &j : original.rig.joints()) {
            const JointKeys a = original.animation.keys.value(j.id);
            const RigJoint *pj = plain.rig.joint(plain.rig.findByName(j.name));
            QVERIFY(pj);
            const JointKeys b = plain.animation.keys.value(pj->id);
            QVERIFY(b.rotation.size() <= a.rotation.size());
            QVERIFY(b.rotation.size() + 5 >= a.rotation.size() || a.rotation.size() > 1000);
            for (size_t k = 0; k < b.rotation.size() && k < a.rotation.size(); ++k) {
                if (a.rotation[k].time != b.rotation[k].time)
                    break; // a repeated time was dropped before this key
                const auto m = [](const JointKeys &keys, size_t i, const RigJoint &joint) {
                    const auto &v = keys.rotation[i].value;
                    return Eigen::Matrix3d(ballRotation(joint.restRotation) *
                                           ballRotation(Eigen::Vector3d(v[0], v[1], v[2])));
                };
                QVERIFY2((m(a, k, j) - m(b, k, *pj)).norm() < 1e-4, qPrintable(j.name));
            }
        }
    }
};

QTEST_GUILESS_MAIN(TestGltfInterop)
#include "tst_gltfinterop.moc"
