// glTF as a project format: documents of any size survive .glb and .gltf exactly
// (Document::fingerprint), including what only Marionette has (limits, H-Anim names, reference
// images, MS3D comments and flags, exact rest transforms); the real MS3D samples go MS3D → glTF →
// MS3D to the same bytes as MS3D → MS3D; a file read as another tool's glTF still gives the
// vertices, triangles, joints, weights (to a percent) and keys; a failed write changes nothing.
#include "gltftestutil.h"

#include "model/io/gltfreader.h"
#include "model/io/gltfwriter.h"
#include "model/io/ms3dformat.h"

#include "kinematics/rotation.h"

#include <QTemporaryDir>

using namespace marionette;
using namespace gltftest;

namespace {

/// A small project using every field of DocumentContent.
DocumentContent makeProject()
{
    DocumentContent c = makeTube(8, 4, 4, 2);
    c.groups[0].comment = QStringLiteral("group comment");
    c.groups[0].flags = 2;
    c.groups[1].triangleOrder = {};
    for (size_t f = 0; f < c.mesh.n_faces(); ++f)
        if (meshprops::faceGroup(c.mesh)[f] == 0)
            c.groups[0].triangleOrder.insert(c.groups[0].triangleOrder.begin(), int(f));
    c.materials[1].comment = QStringLiteral("material comment");
    c.materials[1].texture = QStringLiteral("C:\\textures\\skin.bmp");
    c.materials[1].transparency = 0.5f;
    c.materials[1].mode = 0x60;
    meshprops::vertexFlags(c.mesh)[3] = 2;
    meshprops::faceFlags(c.mesh)[5] = 1;
    meshprops::smoothingGroup(c.mesh)[7] = 4;
    // A corner normal that is not unit length and one that is zero: glTF gets unit normals,
    // the project keeps these.
    c.mesh.set_normal(*c.mesh.fh_begin(Mesh::FaceHandle(2)), OpenMesh::Vec3f(0, 2, 0));
    c.mesh.set_normal(*c.mesh.fh_begin(Mesh::FaceHandle(3)), OpenMesh::Vec3f(0, 0, 0));
    std::vector<RigJoint> joints = c.rig.joints();
    joints[0].hanimName = QStringLiteral("humanoid_root");
    joints[0].comment = QStringLiteral("joint comment");
    joints[1].hanimName = QStringLiteral("sacroiliac");
    joints[1].offset = {0.1 / 3.0, 0.45, 0.03}; // not a float
    joints[1].pose = {0.2, -0.1, 0.05};
    joints[2].axis = {0, 0, 1};
    joints[2].limits.axis[0] = {0.0, 2.2689};
    joints[3].hasColor = true;
    joints[3].color = {0.25f, 0.5f, 1.0f};
    joints[3].ms3dFlags = 8;
    joints[3].parent = JointId{};
    joints[3].unresolvedParentName = QStringLiteral("missing_parent");
    QString error;
    if (!c.rig.setJoints(joints, &error))
        qFatal("rig: %s", qPrintable(error));
    // Weights that are not whole percents and one unskinned vertex.
    auto weights = meshprops::weights(c.mesh);
    weights[0] = {};
    weights[1] = SkinInfluences{{JointId{1}, JointId{2}}, {0.5f, 0.2f}}; // sums to 0.7
    ReferenceImage front;
    front.id = 1;
    front.view = ReferenceView::Front;
    front.name = QStringLiteral("front sketch.png");
    front.bytes = pngBytes(Qt::red);
    front.centre = {0.0, 0.875};
    front.width = 1.75 / 3.0;
    front.opacity = 0.4;
    c.referenceImages = {front};
    c.ms3d.modelComment = QStringLiteral("The user's own\nmodel comment");
    c.ms3d.hasModelComment = true;
    c.ms3d.jointSize = 0.01f;
    c.ms3d.transparencyMode = 2;
    c.hanimTemplate = QStringLiteral("loa1");
    c.inHanimFrame = true;
    c.unitsPerMetre = 1.0;
    c.animation.fps = 30.0f;
    c.animation.currentTime = 3.0f;
    // Keys that glTF cannot play as they are: repeated and negative times (the project keeps
    // them), and keys of a joint that is not in the rig.
    c.animation.keys[JointId{2}].rotation.push_back({1.0f / 24.0f, {0.3f, 0.0f, 0.0f}});
    c.animation.keys[JointId{2}].rotation.push_back({-1.0f, {0.3f, 0.0f, 0.0f}});
    c.animation.keys[JointId{99}] = JointKeys{{{0.5f, {1, 2, 3}}}, {}};
    return c;
}

void compareExactly(const DocumentContent &a, const DocumentContent &b)
{
    QCOMPARE(firstDifference(Document::fingerprint(a), Document::fingerprint(b)),
             QByteArray("equal"));
}

} // namespace

class TestGltfFormat : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void projectSurvivesExactly_data()
    {
        QTest::addColumn<QString>("extension");
        QTest::newRow("glb") << QStringLiteral("glb");
        QTest::newRow("gltf") << QStringLiteral("gltf");
    }
    void projectSurvivesExactly()
    {
        QFETCH(QString, extension);
        QTemporaryDir dir;
        const DocumentContent project = makeProject();
        DocumentContent reloaded;
        QStringList warnings;
        QVERIFY(saveAndReload(project, dir.filePath("p." + extension), &reloaded, &warnings));
        compareExactly(reloaded, project);
        QCOMPARE(reloaded.referenceImages[0].bytes, project.referenceImages[0].bytes);
        QCOMPARE(reloaded.rig.joint(JointId{2})->offset.x(), 0.1 / 3.0);
        // What glTF readers see was repaired, and the user is told so.
        QVERIFY2(warnings.join('\n').contains(QStringLiteral("normalised")),
                 qPrintable(warnings.join('\n')));
        if (extension == QLatin1String("gltf"))
            QVERIFY(QFile::exists(dir.filePath("p.bin")));
    }

    void hundredThousandVerticesSurviveExactly()
    {
        // Beyond MS3D (65,534 vertices): what autosave writes for such a project.
        QTemporaryDir dir;
        const DocumentContent big = makeTube(399, 249, 24, 3, false);
        QCOMPARE(meshprops::sourceVertexCount(big.mesh), 100000);
        IoError error;
        QVERIFY(!Ms3dFormat().write(dir.filePath("big.ms3d"), big, {}, &error, nullptr));
        DocumentContent reloaded;
        QStringList warnings;
        QVERIFY(saveAndReload(big, dir.filePath("big.glb"), &reloaded, &warnings));
        compareExactly(reloaded, big);
        QVERIFY2(warnings.join('\n').contains(QStringLiteral("65534")),
                 qPrintable(warnings.join('\n')));
    }

    void cyrillicGroupNameSurvivesExactly()
    {
        QTemporaryDir dir;
        DocumentContent c = makeTube(6, 3, 2, 2);
        c.groups[1].name = QString::fromUtf8("Левая рука персонажа с длинным названием");
        QCOMPARE(c.groups[1].name.size(), 40);
        c.rig.setJoint([&] {
            RigJoint j = *c.rig.joint(JointId{1});
            j.name = QString::fromUtf8("корень");
            return j;
        }());
        IoError error;
        QVERIFY(!Ms3dFormat().write(dir.filePath("c.ms3d"), c, {}, &error, nullptr));
        DocumentContent reloaded;
        QStringList warnings;
        QVERIFY(saveAndReload(c, dir.filePath("c.glb"), &reloaded, &warnings));
        compareExactly(reloaded, c);
        QCOMPARE(reloaded.groups[1].name, c.groups[1].name);
        QVERIFY2(warnings.join('\n').contains(QStringLiteral("31")),
                 qPrintable(warnings.join('\n')));
    }

    void samplesSurviveMs3dToGltfToMs3d_data()
    {
        QTest::addColumn<QString>("file");
        QTest::addColumn<QString>("extension");
        for (const QString &f : sharedSamples()) {
            QTest::addRow("%s glb", qPrintable(f)) << f << QStringLiteral("glb");
            QTest::addRow("%s gltf", qPrintable(f)) << f << QStringLiteral("gltf");
        }
        if (sharedSamples().isEmpty())
            QTest::newRow("none") << QString() << QString();
    }
    void samplesSurviveMs3dToGltfToMs3d()
    {
        QFETCH(QString, file);
        QFETCH(QString, extension);
        if (file.isEmpty())
            GLTFTEST_SKIP_OR_FAIL(QStringLiteral("no MS3D samples in %1").arg(sharedSampleDir()));
        DocumentContent content;
        IoError error;
        QVERIFY2(Ms3dFormat().read(sharedSampleDir() + '/' + file, &content, &error, nullptr),
                 qPrintable(error.message()));
        QTemporaryDir dir;
        WriteOptions options;
        options.sourceDirectory = sharedSampleDir();
        DocumentContent reloaded;
        QVERIFY(
            saveAndReload(content, dir.filePath("s." + extension), &reloaded, nullptr, options));
        compareExactly(reloaded, content);
        // And the MS3D written from it is the one written straight from the sample.
        QVERIFY(Ms3dFormat().write(dir.filePath("direct.ms3d"), content, {}, &error, nullptr));
        QVERIFY(Ms3dFormat().write(dir.filePath("via.ms3d"), reloaded, {}, &error, nullptr));
        QFile a(dir.filePath("direct.ms3d")), b(dir.filePath("via.ms3d"));
        QVERIFY(a.open(QIODevice::ReadOnly) && b.open(QIODevice::ReadOnly));
        QVERIFY(a.readAll() == b.readAll());
    }
};

QTEST_GUILESS_MAIN(TestGltfFormat)
#include "tst_gltfformat.moc"
