// WeightBrushStroke on generated meshes and a real MilkShape character: which vertices a dab
// reaches (against brute-force distances), the falloff on the mesh, one coat per stroke,
// accumulate, front faces only, painting the posed mesh, blur against an OpenMesh face-corner
// average, locks and refusals, duplicates, the heat map's incremental update, and the stroke
// pushed as one SetWeightsCommand that undo takes back exactly.

#include "commandtestsupport.h"
#include "generatedmeshes.h"
#include "weighttestmeshes.h"

#include "model/commands/setweightscommand.h"
#include "model/deformedmesh.h"
#include "model/io/ms3dformat.h"
#include "model/weights/brushmath.h"
#include "model/weights/weightbrushstroke.h"
#include "model/weights/weightheatmap.h"

#include <QFileInfo>
#include <QTest>

#include <cmath>

using namespace marionette;

namespace {

Eigen::Vector3d pointOf(const Mesh &mesh, int v)
{
    const OpenMesh::Vec3f p = mesh.point(OpenMesh::VertexHandle(v));
    return {p[0], p[1], p[2]};
}

double smoothFalloff(double distance, double radius)
{
    const double p = 1.0 - distance / radius;
    return distance < radius ? 3 * p * p - 2 * p * p * p : 0.0;
}

WeightBrushSettings settings(double radius, double strength, BrushFalloff falloff)
{
    WeightBrushSettings s;
    s.radius = radius;
    s.strength = strength;
    s.falloff = falloff;
    return s;
}

const Eigen::Vector3d kView(0, 0, -1);

// The ms3d samples live in ../shared; CI must have them.
bool sharedFileMissing(const QString &path)
{
    if (QFileInfo::exists(path))
        return false;
    if (qEnvironmentVariable("CI") == QLatin1String("true"))
        qFatal("%s is missing on CI", qPrintable(path));
    return true;
}

} // namespace

class TestWeightBrushStroke : public QObject
{
    Q_OBJECT

private slots:
    void dabChangesOnlyVerticesWithinTheRadius()
    {
        const DocumentContent content = weighttest::symmetricContent();
        const JointId elbow = content.rig.findByName(u"l_elbow");
        WeightBrushStroke stroke;
        QString error;
        QVERIFY2(stroke.begin(content, {}, {}, elbow, settings(0.2, 1.0, BrushFalloff::Constant),
                              &error),
                 qPrintable(error));
        const Eigen::Vector3d centre(0.55, 1.05, 0.0);
        const WeightEdit &edit = stroke.dab(centre, kView);
        QVERIFY(!edit.isEmpty());
        const auto start = meshprops::weights(content.mesh);
        int inside = 0;
        for (int v = 0; v < int(content.mesh.n_vertices()); ++v) {
            const double d = (pointOf(content.mesh, v) - centre).norm();
            if (d < 0.2 - 1e-6) {
                ++inside;
                QCOMPARE(stroke.weights()[v], SkinInfluences::single(elbow));
            } else if (d > 0.2 + 1e-6) {
                QCOMPARE(stroke.weights()[v], start[v]);
            }
        }
        QVERIFY(inside > 20);
        for (const int v : edit.vertices)
            QVERIFY((pointOf(content.mesh, v) - centre).norm() < 0.2 + 1e-6);
    }

    void smoothFalloffOnTheMesh()
    {
        // l_eyeball has no weight on the sheet: with full strength and target 1 its new weight
        // is the falloff itself.
        const DocumentContent content = weighttest::symmetricContent();
        const JointId eye = content.rig.findByName(u"l_eyeball");
        WeightBrushStroke stroke;
        QVERIFY(stroke.begin(content, {}, {}, eye, settings(0.3, 1.0, BrushFalloff::Smooth)));
        const Eigen::Vector3d centre(0.6, 0.4, 0.0);
        const WeightEdit &edit = stroke.dab(centre, kView);
        QVERIFY(edit.size() > 20);
        for (int i = 0; i < edit.size(); ++i) {
            const double d = (pointOf(content.mesh, edit.vertices[i]) - centre).norm();
            QVERIFY(std::abs(edit.weights[i].weightOf(eye) - smoothFalloff(d, 0.3)) < 1e-5);
            float sum = 0.0f;
            for (int k = 0; k < edit.weights[i].count(); ++k)
                sum += edit.weights[i].weights[k];
            QVERIFY(std::abs(sum - 1.0f) < 1e-5f);
        }
    }

    void accumulateOffIsOneCoatPerStroke()
    {
        const DocumentContent content = weighttest::symmetricContent();
        const JointId eye = content.rig.findByName(u"l_eyeball");
        const std::vector<Eigen::Vector3d> centres = {
            {0.5, 0.5, 0}, {0.55, 0.5, 0},  {0.6, 0.5, 0}, {0.55, 0.52, 0},
            {0.5, 0.5, 0}, {0.52, 0.48, 0}, {0.6, 0.5, 0}, {0.5, 0.5, 0}};
        for (const bool accumulate : {false, true}) {
            WeightBrushSettings s = settings(0.2, 0.5, BrushFalloff::Smooth);
            s.accumulate = accumulate;
            WeightBrushStroke stroke;
            QVERIFY(stroke.begin(content, {}, {}, eye, s));
            for (const Eigen::Vector3d &c : centres)
                stroke.dab(c, kView);
            float highest = 0.0f;
            for (int v = 0; v < int(content.mesh.n_vertices()); ++v) {
                const float w = stroke.weights()[v].weightOf(eye);
                const double start = meshprops::weights(content.mesh)[v].weightOf(eye);
                if (start == 0.0)
                    highest = std::max(highest, w);
                if (accumulate)
                    continue;
                // Blender's rule: the strongest dab the vertex met, applied once to its
                // stroke-start weight: mix(start, 1, 0.5 · max falloff).
                double strongest = 0.0;
                for (const Eigen::Vector3d &c : centres)
                    strongest = std::max(strongest,
                                         smoothFalloff((pointOf(content.mesh, v) - c).norm(), 0.2));
                const double expected = start + (1.0 - start) * 0.5 * strongest;
                QVERIFY2(std::abs(w - expected) < 1e-5,
                         qPrintable(
                             QStringLiteral("vertex %1: %2, not %3").arg(v).arg(w).arg(expected)));
            }
            if (accumulate)
                QVERIFY2(highest > 0.75f, QByteArray::number(highest)); // coats add up
            else
                QVERIFY(highest <= 0.5f && highest > 0.45f);
        }
    }

    void frontFacesOnly()
    {
        // Two sheets 2 cm apart, back to back: the one at z = 0 faces +z (the viewer), the one
        // behind faces -z. The brush reaches both; only the front one is painted.
        MeshBuilder builder;
        const int n = 11;
        for (int sheet = 0; sheet < 2; ++sheet)
            for (int r = 0; r < n; ++r)
                for (int c = 0; c < n; ++c)
                    builder.addVertex(OpenMesh::Vec3f(0.02f * (c - 5), 0.02f * (r - 5),
                                                      sheet == 0 ? 0.0f : -0.02f));
        for (int sheet = 0; sheet < 2; ++sheet)
            for (int r = 0; r + 1 < n; ++r)
                for (int c = 0; c + 1 < n; ++c) {
                    const int a = sheet * n * n + r * n + c, b = a + 1, d = a + n, e = d + 1;
                    if (sheet == 0) {
                        builder.addTriangle(a, b, e);
                        builder.addTriangle(a, e, d);
                    } else {
                        builder.addTriangle(a, e, b);
                        builder.addTriangle(a, d, e);
                    }
                }
        DocumentContent content;
        content.mesh = builder.finish();
        content.rig = weighttest::symmetricRig();
        const JointId root = content.rig.findByName(u"humanoid_root");
        const JointId knee = content.rig.findByName(u"l_knee");
        auto weights = meshprops::weights(content.mesh);
        for (auto &w : weights)
            w = SkinInfluences::single(root);
        std::vector<float> normals;
        for (auto vh : content.mesh.vertices()) {
            const OpenMesh::Vec3f nv = content.mesh.normal(vh);
            normals.insert(normals.end(), {nv[0], nv[1], nv[2]});
        }
        WeightBrushSettings s = settings(0.1, 1.0, BrushFalloff::Constant);
        s.frontFacesOnly = true;
        WeightBrushStroke stroke;
        QString error;
        QVERIFY(!stroke.begin(content, {}, {}, knee, s, &error)); // needs the normals
        QVERIFY(!error.isEmpty());
        QVERIFY2(stroke.begin(content, {}, normals, knee, s, &error), qPrintable(error));
        const WeightEdit &edit = stroke.dab({0, 0, -0.01}, kView);
        QVERIFY(edit.size() > 10);
        for (const int v : edit.vertices)
            QVERIFY2(v < n * n, "a back-facing vertex was painted");
        QVERIFY(stroke.dab({0, 0, -0.01}, {0, 0, 0}).isEmpty()); // no view direction
        s.frontFacesOnly = false;
        QVERIFY(stroke.begin(content, {}, {}, knee, s));
        int back = 0;
        for (const int v : stroke.dab({0, 0, -0.01}, kView).vertices)
            back += v >= n * n;
        QVERIFY(back > 10);
    }

    void paintsThePosedMeshWritesRestIndices()
    {
        const DocumentContent content = weighttest::symmetricContent();
        const JointId eye = content.rig.findByName(u"l_eyeball");
        std::vector<float> posed;
        for (auto vh : content.mesh.vertices()) {
            const OpenMesh::Vec3f p = content.mesh.point(vh);
            posed.insert(posed.end(), {p[0] + 5.0f, p[1], p[2]});
        }
        WeightBrushStroke stroke;
        QVERIFY(stroke.begin(content, posed, {}, eye, settings(0.1, 1.0, BrushFalloff::Smooth)));
        QVERIFY(stroke.dab(pointOf(content.mesh, 300), kView).isEmpty()); // rest spot: nothing
        const WeightEdit &edit =
            stroke.dab(pointOf(content.mesh, 300) + Eigen::Vector3d(5, 0, 0), kView);
        QVERIFY(std::find(edit.vertices.begin(), edit.vertices.end(), 300) != edit.vertices.end());
        QVERIFY(std::abs(stroke.weights()[300].weightOf(eye) - 1.0f) < 1e-6f);
    }

    void blurAveragesTheFaceCorners()
    {
        // Left half of a small sheet on l_hip, right half on r_hip: blur at the seam.
        weighttest::SymmetricMesh subject = weighttest::symmetricMesh(9, 9, false);
        DocumentContent content;
        content.rig = weighttest::symmetricRig();
        content.mesh = subject.mesh;
        const JointId left = content.rig.findByName(u"l_hip");
        const JointId right = content.rig.findByName(u"r_hip");
        auto weights = meshprops::weights(content.mesh);
        for (auto vh : content.mesh.vertices())
            weights[vh.idx()] =
                SkinInfluences::single(content.mesh.point(vh)[0] > 0.0f ? left : right);
        // Independent reference: OpenMesh face and face-vertex circulators.
        const int v = 4 * 9 + 4; // centre vertex, on the right_hip side (x = 0)
        double sum = 0.0;
        int corners = 0;
        for (const auto face : content.mesh.vf_range(OpenMesh::VertexHandle(v)))
            for (const auto corner : content.mesh.fv_range(face)) {
                sum += weights[corner.idx()].weightOf(left);
                ++corners;
            }
        const double average = sum / corners;
        QVERIFY(average > 0.0 && average < 1.0);
        WeightBrushSettings s = settings(0.05, 0.5, BrushFalloff::Constant);
        s.mode = BrushMode::Blur;
        WeightBrushStroke stroke;
        QVERIFY(stroke.begin(content, {}, {}, left, s));
        stroke.dab(pointOf(content.mesh, v), kView);
        const float expected = 0.5f * float(average); // mix(0, average, 0.5)
        QVERIFY2(std::abs(stroke.weights()[v].weightOf(left) - expected) < 1e-6f,
                 QByteArray::number(stroke.weights()[v].weightOf(left)));
        QVERIFY(std::abs(stroke.weights()[v].weightOf(right) - (1.0f - expected)) < 1e-6f);
    }

    void refusesBadInputAndHonoursLocks()
    {
        const DocumentContent content = weighttest::symmetricContent();
        const JointId hip = content.rig.findByName(u"l_hip");
        const JointId knee = content.rig.findByName(u"l_knee");
        WeightBrushStroke stroke;
        QString error;
        QVERIFY(!stroke.begin(content, {}, {}, JointId{999}, WeightBrushSettings{}, &error));
        QVERIFY(!error.isEmpty() && !stroke.isActive());
        WeightBrushSettings bad;
        bad.radius = std::nan("");
        error.clear();
        QVERIFY(!stroke.begin(content, {}, {}, hip, bad, &error));
        QVERIFY(!error.isEmpty());
        WeightBrushSettings locked;
        locked.lockedJoints = {hip};
        QVERIFY(!stroke.begin(content, {}, {}, hip, locked));
        locked.lockedJoints = {content.rig.findByName(u"r_hip")};
        locked.xMirror = true;
        QVERIFY(!stroke.begin(content, {}, {}, hip, locked)); // the mirror joint is locked
        std::vector<float> tooFew(30, 0.0f);
        QVERIFY(!stroke.begin(content, tooFew, {}, hip, WeightBrushSettings{}, &error));
        std::vector<float> nan(3 * content.mesh.n_vertices(), 0.0f);
        nan[7] = std::nanf("");
        QVERIFY(!stroke.begin(content, nan, {}, hip, WeightBrushSettings{}));
        // Painting with the knee locked leaves every knee weight exactly as it was.
        WeightBrushSettings s = settings(0.4, 1.0, BrushFalloff::Smooth);
        s.lockedJoints = {knee};
        QVERIFY(stroke.begin(content, {}, {}, hip, s));
        QVERIFY(stroke.dab({std::nan(""), 0, 0}, kView).isEmpty());
        for (const double x : {0.3, 0.4, 0.5, 0.6})
            stroke.dab({x, 0.3, 0.0}, kView);
        const auto start = meshprops::weights(content.mesh);
        int changed = 0;
        for (int v = 0; v < int(start.size()); ++v) {
            QCOMPARE(stroke.weights()[v].weightOf(knee), start[v].weightOf(knee));
            changed += stroke.weights()[v] != start[v];
        }
        QVERIFY(changed > 20);
        for (const SkinInfluences &w : stroke.result().weights)
            QVERIFY(w.count() <= 4 && w.isQuantisedToPercent());
    }

    void dabToSpacesTheDabs()
    {
        const DocumentContent content = weighttest::symmetricContent();
        WeightBrushSettings s = settings(0.1, 0.5, BrushFalloff::Smooth);
        s.spacing = 0.25; // every 0.025
        WeightBrushStroke stroke;
        QVERIFY(stroke.begin(content, {}, {}, content.rig.findByName(u"l_hip"), s));
        stroke.dabTo({0.3, 0.5, 0}, kView);
        QCOMPARE(stroke.dabCount(), 1);
        stroke.dabTo({0.31, 0.5, 0}, kView); // closer than the spacing
        QCOMPARE(stroke.dabCount(), 1);
        const WeightEdit &edit = stroke.dabTo({0.41, 0.5, 0}, kView);
        QCOMPARE(stroke.dabCount(), 5); // 0.325, 0.35, 0.375, 0.4
        QVERIFY((*stroke.lastDab() - Eigen::Vector3d(0.4, 0.5, 0)).norm() < 1e-12);
        // The union lists each vertex once, with its latest weights.
        std::vector<int> sorted = edit.vertices;
        std::sort(sorted.begin(), sorted.end());
        QVERIFY(std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end());
        for (int i = 0; i < edit.size(); ++i)
            QCOMPARE(edit.weights[i], stroke.weights()[edit.vertices[i]]);
    }

    void strokeIsOneUndoStepThatRestoresEveryWeight()
    {
        Document doc;
        doc.resetContent(weighttest::symmetricContent());
        const QByteArray before = doc.fingerprint();
        WeightBrushSettings s = settings(0.25, 0.7, BrushFalloff::Sphere);
        s.xMirror = true;
        WeightBrushStroke stroke;
        QVERIFY(stroke.begin(doc.content(), {}, {}, doc.rig().findByName(u"l_shoulder"), s));
        for (double x = 0.1; x < 0.8; x += 0.05)
            stroke.dabTo({x, 1.4, 0.0}, kView);
        const WeightEdit result = stroke.result();
        QVERIFY(result.size() > 50);
        // The revert holds exactly the document's weights of those vertices.
        const WeightEdit revert = stroke.revert();
        QCOMPARE(revert.vertices, result.vertices);
        for (int i = 0; i < revert.size(); ++i)
            QCOMPARE(revert.weights[i], meshprops::weights(doc.mesh())[revert.vertices[i]]);
        QVERIFY(pushCommand(stroke.makeCommand(&doc)));
        QCOMPARE(doc.undoStack()->count(), 1);
        for (int i = 0; i < result.size(); ++i)
            QCOMPARE(meshprops::weights(doc.mesh())[result.vertices[i]], result.weights[i]);
        testing::checkUndoRedo(doc, before);
        stroke.end();
        QVERIFY(!stroke.isActive());
    }

    void duplicatesFollowTheirSourceAndTheHeatMap()
    {
        // makeContent(): vertices 16..18 are corner copies of 0, 1 and 3.
        Document doc;
        doc.resetContent(testing::makeContent());
        const JointId vl5 = doc.rig().findByName(u"vl5");
        WeightHeatMap heat;
        heat.rebuild(doc.mesh(), WeightHeatMap::Mode::JointWeight, vl5);
        WeightBrushStroke stroke;
        QVERIFY(
            stroke.begin(doc.content(), {}, {}, vl5, settings(0.3, 1.0, BrushFalloff::Constant)));
        const WeightEdit &edit = stroke.dab(pointOf(doc.mesh(), 0), kView);
        for (const int v : edit.vertices)
            QVERIFY(v < 16); // source vertices only
        heat.update(edit);
        QCOMPARE(heat.colors()[16], heat.colors()[0]);
        QCOMPARE(heat.colors()[0], WeightHeatMap::weightColor(1.0f));
        QVERIFY(pushCommand(stroke.makeCommand(&doc)));
        QCOMPARE(meshprops::weights(doc.mesh())[16], meshprops::weights(doc.mesh())[0]);
        WeightHeatMap rebuilt;
        rebuilt.rebuild(doc.mesh(), WeightHeatMap::Mode::JointWeight, vl5);
        QCOMPARE(heat.colors(), rebuilt.colors());
        rebuilt.rebuild(doc.mesh(), WeightHeatMap::Mode::InfluenceCount);
        QCOMPARE(rebuilt.colors()[0], WeightHeatMap::influenceCountColor(1));
    }

    void dabOnARealCharacter()
    {
        const QString path =
            QStringLiteral(MARIONETTE_SHARED_DIR "/testdata/ms3d/glscene_Woman4.ms3d");
        if (sharedFileMissing(path))
            QSKIP("no ../shared/testdata/ms3d here: the real character is not painted");
        auto content = std::make_unique<DocumentContent>();
        IoError ioError;
        QVERIFY2(Ms3dFormat().read(path, content.get(), &ioError, nullptr),
                 qPrintable(ioError.message()));
        testmeshes::setPose(content->rig, 0.5); // paint the posed mesh
        DeformedMesh deformed;
        QVERIFY(deformed.rebuild(*content));
        const std::span<const float> posed = deformed.vertexPositions();
        Eigen::AlignedBox3d box;
        for (int v = 0; v < deformed.vertexCount(); ++v)
            box.extend(Eigen::Vector3d(posed[3 * v], posed[3 * v + 1], posed[3 * v + 2]));
        const double radius = 0.05 * box.sizes().maxCoeff();
        const int hit = deformed.vertexCount() / 3;
        const Eigen::Vector3d centre(posed[3 * hit], posed[3 * hit + 1], posed[3 * hit + 2]);
        const JointId joint = content->rig.joints()[content->rig.jointCount() / 2].id;

        Document doc;
        doc.resetContent(std::move(content));
        const QByteArray before = doc.fingerprint();
        WeightBrushStroke stroke;
        QString error;
        QVERIFY2(stroke.begin(doc.content(), posed, deformed.vertexNormals(), joint,
                              settings(radius, 0.8, BrushFalloff::Smooth), &error),
                 qPrintable(error));
        const WeightEdit &edit = stroke.dab(centre, kView);
        QVERIFY(edit.size() > 5);
        const int sources = meshprops::sourceVertexCount(doc.mesh());
        const auto start = meshprops::weights(doc.mesh());
        for (int v = 0; v < sources; ++v) {
            const double d =
                (Eigen::Vector3d(posed[3 * v], posed[3 * v + 1], posed[3 * v + 2]) - centre).norm();
            if (d >= radius)
                QCOMPARE(stroke.weights()[v], start[v]);
            else if (stroke.weights()[v] != start[v])
                QVERIFY(stroke.weights()[v].weightOf(joint) > start[v].weightOf(joint));
        }
        QVERIFY(pushCommand(stroke.makeCommand(&doc)));
        testing::checkUndoRedo(doc, before);
    }
};

QTEST_GUILESS_MAIN(TestWeightBrushStroke)
#include "tst_weightbrushstroke.moc"
