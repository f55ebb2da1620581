// Document-level MS3D: samples and generated projects survive save → reload exactly; the raw
// sections of real files are reproduced; Marionette's block rides in the model comment without
// disturbing MilkShape's data; damaged blocks and images degrade to warnings, never to a failed
// load; a failed load or save changes nothing.
#include "model/document.h"
#include "model/documentcontent.h"
#include "model/io/formatregistry.h"
#include "model/io/ms3dformat.h"
#include "model/io/ms3dreader.h"
#include "model/io/ms3dweights.h"
#include "model/io/ms3dwriter.h"
#include "model/meshbuilder.h"
#include "model/meshproperties.h"

#include <QBuffer>
#include <QDir>
#include <QImage>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>

using namespace marionette;

namespace {

QString samplesDir()
{
    return QStringLiteral(MARIONETTE_SHARED_DIR "/testdata/ms3d");
}

QStringList sampleFiles()
{
    return QDir(samplesDir()).entryList({QStringLiteral("*.ms3d")}, QDir::Files, QDir::Name);
}

QByteArray pngBytes(QColor colour, int w = 8, int h = 4)
{
    QImage image(w, h, QImage::Format_RGB32);
    image.fill(colour);
    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    image.save(&buffer, "PNG");
    return bytes;
}

/// A small project using every feature Marionette adds on top of MS3D.
DocumentContent makeProject()
{
    DocumentContent c;
    MeshBuilder builder;
    for (int i = 0; i < 6; ++i)
        builder.addVertex({float(i) * 0.1f, float(i % 3) * 0.37f, float(i % 2) * 0.21f});
    builder.addTriangle(0, 1, 2);
    builder.addTriangle(2, 1, 3);
    builder.addTriangle(3, 4, 5);
    builder.addTriangle(0, 1, 4); // shares edge 0-1 the same way as the first: OpenMesh refuses it
    c.mesh = builder.finish();
    auto group = meshprops::faceGroup(c.mesh);
    for (size_t f = 0; f < c.mesh.n_faces(); ++f)
        group[f] = 0;
    c.groups.push_back(
        {QStringLiteral("body"), 0, 0, QStringLiteral("group comment"), {0, 1, 2, 3}});
    Material m;
    m.name = QStringLiteral("skin");
    m.comment = QStringLiteral("material comment");
    c.materials.push_back(m);

    std::vector<RigJoint> joints(3);
    joints[0].id = JointId{1};
    joints[0].name = QStringLiteral("humanoid_root");
    joints[0].hanimName = QStringLiteral("humanoid_root");
    joints[0].offset = {0.0, 0.824, 0.0277};
    joints[1].id = JointId{2};
    joints[1].parent = JointId{1};
    joints[1].name = QStringLiteral("l_knee");
    joints[1].hanimName = QStringLiteral("l_knee");
    joints[1].type = JointType::Hinge;
    joints[1].axis = {1, 0, 0};
    joints[1].limits.axis[0] = {0.0, 2.2689};
    joints[1].offset = {0.1 / 3.0, -0.4, 0.03}; // not a float: needs the block to survive
    joints[1].restRotation = {0.1, 0.2, 0.3};
    joints[1].pose = {0.5, 0, 0};
    joints[1].comment = QStringLiteral("joint comment");
    joints[2].id = JointId{3};
    joints[2].parent = JointId{2};
    joints[2].name = QStringLiteral("l_talocrural");
    joints[2].limits.axis[1] = {-0.5, 0.25};
    joints[2].hasColor = true;
    joints[2].color = {0.25f, 0.5f, 1.0f};
    QString error;
    if (!c.rig.setJoints(joints, &error))
        qFatal("rig: %s", qPrintable(error));
    auto weights = meshprops::weights(c.mesh);
    for (int v = 0; v < meshprops::sourceVertexCount(c.mesh); ++v) {
        const std::pair<JointId, float> pairs[] = {
            {JointId{1}, 0.65f}, {JointId{2}, 0.34f}, {JointId{3}, 0.01f}};
        weights[v] = SkinInfluences::fromPairs(v % 2 ? std::span(pairs) : std::span(pairs, 1))
                         .quantisedToPercent();
    }
    auto source = meshprops::sourceVertex(c.mesh);
    for (size_t v = meshprops::sourceVertexCount(c.mesh); v < c.mesh.n_vertices(); ++v)
        weights[v] = weights[source[v]];
    c.animation.keys.insert(JointId{2}, JointKeys{{{0.5f, {0.1f, 0.2f, 0.3f}}}, {}});
    ReferenceImage front;
    front.id = 1;
    front.view = ReferenceView::Front;
    front.name = QStringLiteral("front sketch.png");
    front.bytes = pngBytes(Qt::red);
    front.centre = {0.0, 0.875};
    front.width = 1.75 / 3.0;
    front.opacity = 0.4;
    ReferenceImage side = front;
    side.id = 2;
    side.view = ReferenceView::Side;
    side.bytes = pngBytes(Qt::blue, 4, 8);
    side.locked = true;
    side.visible = false;
    c.referenceImages = {front, side};
    c.ms3d.modelComment = QStringLiteral("The user's own\nmodel comment");
    c.ms3d.hasModelComment = true;
    c.hanimTemplate = QStringLiteral("loa1");
    c.inHanimFrame = true;
    return c;
}

/// Where two fingerprints first differ, as the name of the section (for failure messages).
QByteArray firstDifference(const QByteArray &a, const QByteArray &b)
{
    qsizetype i = 0;
    while (i < a.size() && i < b.size() && a[i] == b[i])
        ++i;
    if (i == a.size() && i == b.size())
        return "equal";
    QByteArray section = "mesh";
    qsizetype best = -1;
    for (const char *tag :
         {"weights", "source", "vflags", "fgroup", "fflags", "smoothing", "groups", "materials",
          "rig", "joint", "animation", "images", "ms3d", "hanim"}) {
        const qsizetype at = a.left(i).lastIndexOf(tag);
        if (at > best) {
            best = at;
            section = tag;
        }
    }
    return section + " at byte " + QByteArray::number(i);
}

bool saveAndReload(const DocumentContent &in, const QString &path, DocumentContent *out,
                   QStringList *warnings = nullptr, const WriteOptions &options = {})
{
    Ms3dFormat format;
    IoError error;
    if (!format.write(path, in, options, &error, warnings)) {
        qWarning() << "write:" << error.message();
        return false;
    }
    if (!format.read(path, out, &error, warnings)) {
        qWarning() << "read:" << error.message();
        return false;
    }
    return true;
}

} // namespace

class TestMs3dFormat : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void generatedProjectSurvivesExactly()
    {
        QTemporaryDir dir;
        const DocumentContent project = makeProject();
        DocumentContent reloaded;
        QStringList warnings;
        QVERIFY(saveAndReload(project, dir.filePath("p.ms3d"), &reloaded, &warnings));
        for (size_t m = 0; m < project.materials.size(); ++m)
            QVERIFY2(reloaded.materials[m] == project.materials[m],
                     qPrintable(reloaded.materials[m].name));
        QCOMPARE(firstDifference(Document::fingerprint(reloaded), Document::fingerprint(project)),
                 QByteArray("equal"));
        // Spot checks of what only the block carries.
        const RigJoint *knee = reloaded.rig.joint(JointId{2});
        QVERIFY(knee);
        QCOMPARE(knee->type, JointType::Hinge);
        QCOMPARE(knee->offset.x(), 0.1 / 3.0);
        QCOMPARE(knee->limits.axis[0].max, 2.2689);
        QCOMPARE(reloaded.referenceImages.size(), size_t(2));
        QCOMPARE(reloaded.referenceImages[1].bytes, project.referenceImages[1].bytes);
        QCOMPARE(reloaded.ms3d.modelComment, project.ms3d.modelComment);
        // Saving the reloaded project again gives the same bytes (a fixed point).
        Ms3dFormat format;
        IoError error;
        QVERIFY(format.write(dir.filePath("q.ms3d"), reloaded, {}, &error, nullptr));
        QFile a(dir.filePath("p.ms3d")), b(dir.filePath("q.ms3d"));
        QVERIFY(a.open(QIODevice::ReadOnly) && b.open(QIODevice::ReadOnly));
        QCOMPARE(a.readAll(), b.readAll());
    }

    void blockKeepsMilkShapeDataReadable()
    {
        // Other readers see a normal model comment: the raw file has the user's text first and
        // every MilkShape section intact.
        QTemporaryDir dir;
        const DocumentContent project = makeProject();
        Ms3dFormat format;
        IoError error;
        QVERIFY(format.write(dir.filePath("p.ms3d"), project, {}, &error, nullptr));
        Ms3dFile raw;
        QVERIFY(readMs3dFile(dir.filePath("p.ms3d"), &raw, &error, nullptr));
        QVERIFY(raw.comments.modelComment.startsWith(
            "The user's own\nmodel comment\n-----BEGIN MARIONETTE"));
        QCOMPARE(raw.joints.size(), 3);
        QCOMPARE(raw.joints[1].parentName, QByteArray("humanoid_root"));
        QCOMPARE(raw.vertices.size(), 6); // duplicates made for OpenMesh are not written
        QCOMPARE(raw.triangles.size(), 4);
        QCOMPARE(raw.triangles[3].vertexIndices[0], quint16(0));
        QCOMPARE(raw.triangles[3].vertexIndices[2], quint16(4));
        QCOMPARE(raw.comments.jointComments.size(), 1);
    }

    void compatibleExportHasNoComments()
    {
        QTemporaryDir dir;
        Ms3dFormat format;
        IoError error;
        WriteOptions options;
        options.compatible = true;
        QVERIFY(format.write(dir.filePath("c.ms3d"), makeProject(), options, &error, nullptr));
        Ms3dFile raw;
        QVERIFY(readMs3dFile(dir.filePath("c.ms3d"), &raw, &error, nullptr));
        QVERIFY(raw.comments.isEmpty());
        QCOMPARE(raw.joints.size(), 3);
    }

    void damagedBlockIsAWarning_data()
    {
        QTest::addColumn<QByteArray>("from");
        QTest::addColumn<QByteArray>("to");
        QTest::newRow("json") << QByteArray("\"joints\":[") << QByteArray("\"joints\":[[[");
        QTest::newRow("image data") << QByteArray("\"data\":\"") << QByteArray("\"data\":\"***");
        QTest::newRow("limits") << QByteArray("\"limits_rad\":[[")
                                << QByteArray("\"limits_rad\":[[9,");
    }
    void damagedBlockIsAWarning()
    {
        QFETCH(QByteArray, from);
        QFETCH(QByteArray, to);
        QTemporaryDir dir;
        Ms3dFormat format;
        IoError error;
        QVERIFY(format.write(dir.filePath("p.ms3d"), makeProject(), {}, &error, nullptr));
        Ms3dFile raw;
        QVERIFY(readMs3dFile(dir.filePath("p.ms3d"), &raw, &error, nullptr));
        QVERIFY(raw.comments.modelComment.contains(from));
        raw.comments.modelComment.replace(raw.comments.modelComment.indexOf(from), from.size(), to);
        QVERIFY(writeMs3dFile(dir.filePath("d.ms3d"), raw, {}, &error, nullptr));
        DocumentContent content;
        QStringList warnings;
        QVERIFY2(format.read(dir.filePath("d.ms3d"), &content, &error, &warnings),
                 qPrintable(error.message()));
        QVERIFY2(!warnings.isEmpty(), "a damaged block must be reported");
        QCOMPARE(content.rig.jointCount(), 3); // the MilkShape data is all there
        QCOMPARE(content.mesh.n_faces(), size_t(4));
    }

    void undecodableImageIsKeptWithAWarning()
    {
        QTemporaryDir dir;
        DocumentContent project = makeProject();
        project.referenceImages[0].bytes = "not an image at all";
        DocumentContent reloaded;
        QStringList warnings;
        QVERIFY(saveAndReload(project, dir.filePath("p.ms3d"), &reloaded, &warnings));
        QVERIFY(warnings.join('\n').contains(QStringLiteral("front sketch.png")));
        QCOMPARE(reloaded.referenceImages.size(), size_t(2));
        QCOMPARE(reloaded.referenceImages[0].bytes, QByteArray("not an image at all"));
    }

    void failedReadLeavesTargetUntouched()
    {
        QTemporaryDir dir;
        QFile bad(dir.filePath("bad.ms3d"));
        QVERIFY(bad.open(QIODevice::WriteOnly));
        bad.write("MS3D000000\x04\0\0\0\xff\xff", 16);
        bad.close();
        DocumentContent content = makeProject();
        const QByteArray before = Document::fingerprint(content);
        IoError error;
        QVERIFY(!Ms3dFormat().read(dir.filePath("bad.ms3d"), &content, &error, nullptr));
        QVERIFY(error.message().contains(QStringLiteral("bad.ms3d")));
        QCOMPARE(Document::fingerprint(content), before);
    }

    void beyondTheFormatIsRefusedBeforeWriting()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath("p.ms3d");
        QFile old(path);
        QVERIFY(old.open(QIODevice::WriteOnly));
        old.write("previous contents");
        old.close();
        DocumentContent project = makeProject();
        RigJoint j = *project.rig.joint(JointId{3});
        j.name = QStringLiteral("a_joint_name_that_is_far_too_long_for_ms3d");
        QVERIFY(project.rig.setJoint(j));
        IoError error;
        QVERIFY(!Ms3dFormat().write(path, project, {}, &error, nullptr));
        QVERIFY2(error.message().contains(QStringLiteral("31")), qPrintable(error.message()));
        QVERIFY(old.open(QIODevice::ReadOnly));
        QCOMPARE(old.readAll(), QByteArray("previous contents"));

        DocumentContent unquantised = makeProject();
        meshprops::weights(unquantised.mesh)[1] = SkinInfluences::fromPairs(
            std::vector<std::pair<JointId, float>>{{JointId{1}, 1.0f}, {JointId{2}, 2.0f}});
        QVERIFY(!Ms3dFormat().write(path, unquantised, {}, &error, nullptr));
        QVERIFY2(error.message().contains(QStringLiteral("percent")), qPrintable(error.message()));
    }

    void samplesSurviveThroughTheDocument_data()
    {
        QTest::addColumn<QString>("file");
        if (sampleFiles().isEmpty())
            QTest::newRow("none") << QString();
        for (const QString &f : sampleFiles())
            QTest::newRow(qPrintable(f)) << f;
    }
    void samplesSurviveThroughTheDocument()
    {
        QFETCH(QString, file);
        if (file.isEmpty())
            QSKIP(
                qPrintable(QStringLiteral("no MS3D samples in %1 (a fresh clone has no ../shared)")
                               .arg(samplesDir())));
        const QString path = samplesDir() + QLatin1Char('/') + file;
        DocumentContent content;
        IoError error;
        QStringList warnings;
        QVERIFY2(Ms3dFormat().read(path, &content, &error, &warnings), qPrintable(error.message()));
        Ms3dFile original;
        QVERIFY(readMs3dFile(path, &original, &error, nullptr));

        QTemporaryDir dir;
        DocumentContent reloaded;
        QVERIFY(saveAndReload(content, dir.filePath(file), &reloaded));
        QCOMPARE(firstDifference(Document::fingerprint(reloaded), Document::fingerprint(content)),
                 QByteArray("equal"));

        // Every MilkShape section of the file is reproduced.
        Ms3dFile written;
        QVERIFY(readMs3dFile(dir.filePath(file), &written, &error, nullptr));
        QCOMPARE(written.vertices.size(), original.vertices.size());
        for (qsizetype v = 0; v < original.vertices.size(); ++v) {
            Ms3dVertex a = original.vertices[v], b = written.vertices[v];
            a.referenceCount = b.referenceCount = 0; // recomputed on write
            a.boneId = b.boneId = 0;                 // compared as decoded influences below
            QVERIFY2(a == b, qPrintable(QStringLiteral("vertex %1").arg(v)));
            QCOMPARE(ms3dVertexInfluences(written, int(v), 100),
                     ms3dVertexInfluences(original, int(v), ms3dWeightScale(original.vertexExtra)));
        }
        QCOMPARE(written.triangles, original.triangles);
        QCOMPARE(written.groups, original.groups);
        QCOMPARE(written.materials, original.materials);
        QCOMPARE(written.keyframer, original.keyframer);
        QCOMPARE(written.joints, original.joints);
        QCOMPARE(written.comments.groupComments, original.comments.groupComments);
        QCOMPARE(written.comments.materialComments, original.comments.materialComments);
        QCOMPARE(written.comments.jointComments, original.comments.jointComments);
        QCOMPARE(written.comments.hasModelComment, original.comments.hasModelComment);
        QCOMPARE(written.comments.modelComment, original.comments.modelComment);
        if (original.jointExtra.present)
            QCOMPARE(written.jointExtra.colors, original.jointExtra.colors);
        if (original.modelExtra.present) {
            QCOMPARE(written.modelExtra.jointSize, original.modelExtra.jointSize);
            QCOMPARE(written.modelExtra.transparencyMode, original.modelExtra.transparencyMode);
            QCOMPARE(written.modelExtra.alphaRef, original.modelExtra.alphaRef);
        }
        QCOMPARE(written.vertexExtra.subVersion, 2);
    }
};

QTEST_GUILESS_MAIN(TestMs3dFormat)
#include "tst_ms3dformat.moc"
