// Document-level MS3D: samples and generated projects survive save → reload exactly; the raw
// sections of real files are reproduced; Marionette's block rides in the model comment without
// disturbing MilkShape's data; damaged blocks and images degrade to warnings, never to a failed
// load; a failed load or save changes nothing.
#include "model/document.h"
#include "model/documentcontent.h"
#include "model/io/formatregistry.h"
#include "model/io/ms3dformat.h"
#include "model/io/ms3dreader.h"
#include "model/io/ms3dsamplegenerator.h"
#include "model/io/ms3dweights.h"
#include "model/io/ms3dwriter.h"
#include "model/meshbuilder.h"
#include "model/meshproperties.h"
#include "tests/skiporfail.h"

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

QByteArray readAllBytes(const QString &path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

/// Index of the first byte where a and b differ (-1 when equal); prints the neighbourhood.
qsizetype firstByteDifference(const QByteArray &a, const QByteArray &b)
{
    qsizetype i = 0;
    while (i < a.size() && i < b.size() && a[i] == b[i])
        ++i;
    if (i == a.size() && i == b.size())
        return -1;
    qWarning("sizes %lld and %lld; first difference at byte %lld: %s vs %s", qint64(a.size()),
             qint64(b.size()), qint64(i), a.mid(i, 8).toHex().constData(),
             b.mid(i, 8).toHex().constData());
    return i;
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

    void influenceOrderSurvivesASave()
    {
        // Issue 10 §4: MilkShape's slot order is the user's. A vertex whose weaker bone is in
        // boneId, a single bone written the legacy way (0,0,0) and one written (100,0,0), a
        // record whose percents sum to 99: a save writes each as it was; a vertex whose weights
        // change gets the recommended encoding, and the others stay as they were.
        Ms3dSampleOptions options;
        options.rings = 4;
        options.segments = 3;
        options.joints = 4;
        options.groups = 2;
        Ms3dFile raw = generateMs3dSample(options);
        QVERIFY(raw.vertices.size() >= 4 && raw.vertexExtra.present);
        auto set = [&](int v, int boneId, std::array<int, 3> ids, std::array<int, 3> weights) {
            raw.vertices[v].boneId = qint8(boneId);
            for (int k = 0; k < 3; ++k) {
                raw.vertexExtra.records[v].boneIds[k] = qint8(ids[k]);
                raw.vertexExtra.records[v].weights[k] = quint8(weights[k]);
            }
        };
        set(0, 1, {3, -1, -1}, {30, 70, 0}); // weaker first
        set(1, 2, {-1, -1, -1}, {0, 0, 0});  // legacy single bone
        set(2, 2, {-1, -1, -1}, {100, 0, 0});
        set(3, 0, {1, 2, -1}, {60, 20, 19}); // sums to 99
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("order.ms3d"));
        IoError error;
        QVERIFY(writeMs3dFile(path, raw, {}, &error, nullptr));
        const QByteArray before = readAllBytes(path);

        DocumentContent content;
        QVERIFY2(Ms3dFormat().read(path, &content, &error, nullptr), qPrintable(error.message()));
        const SkinInfluences &w0 = meshprops::weights(content.mesh)[0];
        QCOMPARE(w0.joints[0], JointId{2}); // file joint 1, weight 30 %, stays in slot 0
        QCOMPARE(w0.weights[0], 0.3f);
        QCOMPARE(w0.joints[1], JointId{4});
        const QString again = dir.filePath(QStringLiteral("again.ms3d"));
        QVERIFY(Ms3dFormat().write(again, content, {}, &error, nullptr));
        QCOMPARE(firstByteDifference(readAllBytes(again), before), qsizetype(-1));

        // A changed vertex is re-encoded; the others keep their bytes.
        meshprops::weights(content.mesh)[3] = SkinInfluences::single(JointId{2});
        QVERIFY(Ms3dFormat().write(again, content, {}, &error, nullptr));
        Ms3dFile written;
        QVERIFY(readMs3dFile(again, &written, &error, nullptr));
        QCOMPARE(written.vertices[3].boneId, qint8(1));
        QCOMPARE(written.vertexExtra.records[3].weights[0], quint8(100));
        for (int v : {0, 1, 2}) {
            QCOMPARE(written.vertices[v].boneId, raw.vertices[v].boneId);
            QCOMPARE(written.vertexExtra.records[v], raw.vertexExtra.records[v]);
        }
    }

    void emptyFileIsWrittenBackAsItWas()
    {
        // Found by fuzz_ms3ddocument: a file without triangles and groups got a group "mesh"
        // added on save.
        Ms3dFile raw;
        raw.comments.present = true;
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("empty.ms3d"));
        IoError error;
        QVERIFY(writeMs3dFile(path, raw, {}, &error, nullptr));
        DocumentContent content;
        QVERIFY2(Ms3dFormat().read(path, &content, &error, nullptr), qPrintable(error.message()));
        const QString again = dir.filePath(QStringLiteral("again.ms3d"));
        QVERIFY2(Ms3dFormat().write(again, content, {}, &error, nullptr),
                 qPrintable(error.message()));
        QCOMPARE(firstByteDifference(readAllBytes(again), readAllBytes(path)), qsizetype(-1));
    }

    void negativeZeroJointColourIsWrittenBack()
    {
        // Found by fuzz_ms3ddocument: a joint colour of (1, 1, -0.0) compared equal to the
        // default (1, 1, 0), read as "no colour" and came back as +0.0.
        Ms3dSampleOptions options;
        options.rings = 3;
        options.segments = 3;
        options.joints = 3;
        Ms3dFile raw = generateMs3dSample(options);
        QVERIFY(raw.jointExtra.present && raw.jointExtra.colors.size() == 3);
        raw.jointExtra.colors[1] = {1.0f, 1.0f, -0.0f};
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("zero.ms3d"));
        IoError error;
        QVERIFY(writeMs3dFile(path, raw, {}, &error, nullptr));
        DocumentContent content;
        QVERIFY2(Ms3dFormat().read(path, &content, &error, nullptr), qPrintable(error.message()));
        const QString again = dir.filePath(QStringLiteral("again.ms3d"));
        QVERIFY(Ms3dFormat().write(again, content, {}, &error, nullptr));
        QCOMPARE(firstByteDifference(readAllBytes(again), readAllBytes(path)), qsizetype(-1));
    }

    void fileWithoutExtraBlocksKeepsItsLayout()
    {
        // A pre-1.8 file (no comments, vertex extra, joint extra or model extra block) is
        // written back without them while nothing needs them.
        Ms3dSampleOptions options;
        options.rings = 3;
        options.segments = 3;
        options.joints = 2;
        options.groups = 1;
        options.comments = false;
        Ms3dFile raw = generateMs3dSample(options);
        raw.comments = {};
        raw.vertexExtra = {};
        raw.jointExtra = {};
        raw.modelExtra = {};
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("old.ms3d"));
        IoError error;
        QVERIFY(writeMs3dFile(path, raw, {}, &error, nullptr));
        DocumentContent content;
        QVERIFY2(Ms3dFormat().read(path, &content, &error, nullptr), qPrintable(error.message()));
        const QString again = dir.filePath(QStringLiteral("again.ms3d"));
        QVERIFY(Ms3dFormat().write(again, content, {}, &error, nullptr));
        QCOMPARE(firstByteDifference(readAllBytes(again), readAllBytes(path)), qsizetype(-1));
        // A joint colour needs the joint extra block (and the two before it).
        RigJoint j = content.rig.joints()[0];
        j.hasColor = true;
        j.color = {0.5f, 0.25f, 1.0f};
        QVERIFY(content.rig.setJoint(j));
        QVERIFY(Ms3dFormat().write(again, content, {}, &error, nullptr));
        Ms3dFile written;
        QVERIFY(readMs3dFile(again, &written, &error, nullptr));
        QVERIFY(written.comments.present && written.vertexExtra.present &&
                written.jointExtra.present && !written.modelExtra.present);
        QCOMPARE(written.jointExtra.colors[0], j.color);
    }

    void duplicateJointNamesAreMadeUnique()
    {
        // Issue 10 §3: two joints named "B" (the file's children of "B" attach to the first,
        // as every reader does). On load the second becomes "B.001", with a warning, so a save
        // cannot attach the second one's children to the first.
        Ms3dSampleOptions options;
        options.rings = 3;
        options.segments = 3;
        options.joints = 4;
        options.groups = 1;
        Ms3dFile raw = generateMs3dSample(options);
        raw.joints[0].name = "root";
        raw.joints[0].parentName.clear();
        raw.joints[1].name = "B";
        raw.joints[1].parentName = "root";
        raw.joints[2].name = "B";
        raw.joints[2].parentName = "root";
        raw.joints[3].name = "C";
        raw.joints[3].parentName = "B";
        raw.comments.jointComments.clear();
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("dup.ms3d"));
        IoError error;
        QVERIFY(writeMs3dFile(path, raw, {}, &error, nullptr));
        DocumentContent content;
        QStringList warnings;
        QVERIFY2(Ms3dFormat().read(path, &content, &error, &warnings), qPrintable(error.message()));
        QVERIFY2(warnings.join(' ').contains(QStringLiteral("B.001")),
                 qPrintable(warnings.join('|')));
        const Rig &rig = content.rig;
        QCOMPARE(rig.joint(JointId{2})->name, QStringLiteral("B"));
        QCOMPARE(rig.joint(JointId{3})->name, QStringLiteral("B.001"));
        QCOMPARE(rig.joint(JointId{4})->parent, JointId{2});
        // Saved and read again: the same hierarchy, names unique, nothing more to rename.
        DocumentContent reloaded;
        warnings.clear();
        QVERIFY(saveAndReload(content, dir.filePath(QStringLiteral("again.ms3d")), &reloaded,
                              &warnings));
        QVERIFY2(!warnings.join(' ').contains(QStringLiteral("unique")),
                 qPrintable(warnings.join('|')));
        QCOMPARE(reloaded.rig.joint(JointId{3})->name, QStringLiteral("B.001"));
        QCOMPARE(reloaded.rig.joint(JointId{3})->parent, JointId{1});
        QCOMPARE(reloaded.rig.joint(JointId{4})->parent, JointId{2});
    }

    void unresolvedParentIsNotResolvedByARename()
    {
        // Issue 10 §3: "arm" names a parent "torso" that the file does not have: it is a root
        // that remembers the name (written back unchanged). Renaming "hip" to "torso" must not
        // make "arm" its child at the next load, nor make a cycle Save refuses.
        Ms3dSampleOptions options;
        options.rings = 3;
        options.segments = 3;
        options.joints = 3;
        options.groups = 1;
        Ms3dFile raw = generateMs3dSample(options);
        raw.joints[0].name = "arm";
        raw.joints[0].parentName = "torso";
        raw.joints[1].name = "hip";
        raw.joints[1].parentName = "arm";
        raw.joints[2].name = "knee";
        raw.joints[2].parentName = "hip";
        raw.comments.jointComments.clear();
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("arm.ms3d"));
        IoError error;
        QVERIFY(writeMs3dFile(path, raw, {}, &error, nullptr));
        DocumentContent content;
        QVERIFY2(Ms3dFormat().read(path, &content, &error, nullptr), qPrintable(error.message()));
        QVERIFY(!content.rig.joint(JointId{1})->parent.isValid());
        QCOMPARE(content.rig.joint(JointId{1})->unresolvedParentName, QStringLiteral("torso"));

        // Unchanged: the name is written back as the file had it.
        const QString same = dir.filePath(QStringLiteral("same.ms3d"));
        QVERIFY(Ms3dFormat().write(same, content, {}, &error, nullptr));
        Ms3dFile written;
        QVERIFY(readMs3dFile(same, &written, &error, nullptr));
        QCOMPARE(written.joints[0].parentName, QByteArray("torso"));

        RigJoint hip = *content.rig.joint(JointId{2});
        hip.name = QStringLiteral("Torso"); // the reader also matches ignoring case
        QVERIFY(content.rig.setJoint(hip));
        DocumentContent reloaded;
        QStringList warnings;
        QVERIFY(saveAndReload(content, dir.filePath(QStringLiteral("renamed.ms3d")), &reloaded,
                              &warnings));
        QVERIFY(!reloaded.rig.joint(JointId{1})->parent.isValid());
        QCOMPARE(reloaded.rig.joint(JointId{2})->parent, JointId{1});
        QVERIFY2(warnings.join(' ').contains(QStringLiteral("root")),
                 qPrintable(warnings.join('|')));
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
            MARIONETTE_SKIP(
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

        // Issue 10 §4: saving an unchanged file writes the same file, byte for byte, except for
        // the fields docs/ms3d-projects.md lists as garbage or recomputed, which are exactly what
        // the raw writer normalises (tst_ms3dwriter checks that part against the file itself).
        const QByteArray expected = writeMs3d(original);
        QVERIFY(!expected.isEmpty());
        const QByteArray saved = readAllBytes(dir.filePath(file));
        QCOMPARE(firstByteDifference(saved, expected), qsizetype(-1));

        // Every MilkShape section of the file is reproduced.
        Ms3dFile written;
        QVERIFY(readMs3dFile(dir.filePath(file), &written, &error, nullptr));
        QCOMPARE(written.vertices.size(), original.vertices.size());
        for (qsizetype v = 0; v < original.vertices.size(); ++v) {
            Ms3dVertex a = original.vertices[v], b = written.vertices[v];
            a.referenceCount = b.referenceCount = 0; // recomputed on write
            QVERIFY2(a == b, qPrintable(QStringLiteral("vertex %1").arg(v)));
            // Influences in MilkShape's slot order, not re-sorted by weight.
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
