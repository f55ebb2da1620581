// Quality of automatic weights on humanoids (issue 7 §10): on exactly mirror-symmetric
// mannequins in the I-, A- and T-pose, mid-limb vertices are dominated by the limb's own joint,
// every vertex is weighted with at most four whole percents summing to 100, and mirror pairs
// agree within one percent; on the real MilkShape characters in ../shared, bone heat computed on
// the artist's own skeleton chooses the artist's dominant joint for most vertices.
#include "weightquality.h"

#include "model/hanim/samplehumanoid.h"
#include "model/io/formatregistry.h"
#include "model/io/ms3dsamplegenerator.h"
#include "model/io/ms3dwriter.h"
#include "model/weights/autoweights.h"

#include <QFileInfo>
#include <QTemporaryDir>

#include <QTest>
#include <algorithm>

using namespace marionette;

Q_DECLARE_METATYPE(marionette::AutoWeightsMethod)

namespace {

const char *const kLimbs[][2] = {
    {"l_hip", "l_knee"},          {"r_hip", "r_knee"},          {"l_knee", "l_talocrural"},
    {"r_knee", "r_talocrural"},   {"l_shoulder", "l_elbow"},    {"r_shoulder", "r_elbow"},
    {"l_elbow", "l_radiocarpal"}, {"r_elbow", "r_radiocarpal"},
};

/// Weights of every vertex of `mesh` after `result` (vertices it does not list keep theirs).
std::vector<SkinInfluences> weightsAfter(const Mesh &mesh, const AutoWeightsResult &result)
{
    const auto current = meshprops::weights(mesh);
    std::vector<SkinInfluences> all(current.begin(), current.end());
    all.resize(mesh.n_vertices());
    for (size_t i = 0; i < result.vertices.size(); ++i)
        all[result.vertices[i]] = result.weights[i];
    return all;
}

} // namespace

class TestAutoWeightsQuality : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void symmetricMannequin_data();
    void symmetricMannequin();
    void realCharacters_data();
    void realCharacters();
    void largestMs3dKeepsItsWeights();
};

void TestAutoWeightsQuality::symmetricMannequin_data()
{
    QTest::addColumn<double>("arms");
    QTest::addColumn<AutoWeightsMethod>("method");
    for (const auto &[name, degrees] :
         {std::pair{"I-pose", 0.0}, {"A-pose", 45.0}, {"T-pose", 90.0}}) {
        QTest::addRow("%s heat", name) << degrees << AutoWeightsMethod::Heat;
        QTest::addRow("%s envelope", name) << degrees << AutoWeightsMethod::Envelope;
    }
}

void TestAutoWeightsQuality::symmetricMannequin()
{
    QFETCH(double, arms);
    QFETCH(AutoWeightsMethod, method);
    SampleHumanoidOptions options;
    options.symmetric = true;
    options.armDegrees = arms;
    const DocumentContent figure = makeSampleHumanoid(options);
    QVERIFY(figure.mesh.n_vertices() > 0);
    AutoWeightsOptions weightOptions;
    weightOptions.method = method;
    const AutoWeightsResult result = computeAutoWeights(figure.mesh, figure.rig, weightOptions);
    QVERIFY2(result.ok, qPrintable(result.error));
    qInfo("%d vertices, %.3f s, %s, no bone seen by %d, fallback islands %d",
          int(figure.mesh.n_vertices()), result.report.seconds, qPrintable(result.report.solver),
          result.report.verticesSeeingNoBone, int(result.report.fallbackIslands.size()));
    QCOMPARE(int(result.vertices.size()), int(figure.mesh.n_vertices()));
    const std::vector<SkinInfluences> weights = weightsAfter(figure.mesh, result);
    for (int v = 0; v < int(weights.size()); ++v) {
        const QString problem = weightquality::problemWith(weights[v]);
        QVERIFY2(problem.isEmpty(),
                 qPrintable(QStringLiteral("vertex %1: %2").arg(v).arg(problem)));
    }
    for (const auto &limb : kLimbs) {
        const weightquality::Agreement a = weightquality::midLimbAgreement(
            figure.mesh, figure.rig, weights, QLatin1String(limb[0]), QLatin1String(limb[1]));
        qInfo("%s: %d of %d mid-limb vertices (%.1f %%)", limb[0], a.agreeing, a.vertices,
              100.0 * a.fraction());
        QVERIFY2(a.vertices > 20, limb[0]);
        QVERIFY2(a.fraction() >= 0.95, limb[0]);
    }
    int pairs = 0;
    int worstVertex = -1;
    const double mirror = weightquality::mirrorDifference(figure.mesh, figure.rig, weights, 1e-5,
                                                          &pairs, &worstVertex);
    qInfo("mirror pairs %d, worst difference %.4f", pairs, mirror);
    QCOMPARE(pairs, int(figure.mesh.n_vertices()));
    QVERIFY2(mirror <= 0.01 + 1e-6,
             qPrintable(QStringLiteral("vertex %1 and its mirror image differ by %2")
                            .arg(worstVertex)
                            .arg(mirror)));
}

void TestAutoWeightsQuality::realCharacters_data()
{
    QTest::addColumn<QString>("file");
    QTest::addColumn<double>("floor");
    // Floors well under what bone heat reaches (docs/weights.md lists the figures: 68–80 % on
    // the characters): an artist draws sharp borders at the joints where heat blends, so most
    // vertices, not all, agree. The robot (mech10) is rigid plates, not skin.
    QTest::newRow("ninja") << "psionic_ninja_commented.ms3d" << 0.6;
    QTest::newRow("zombie") << "psionic_zombie02.ms3d" << 0.6;
    QTest::newRow("dwarf") << "psionic_dwarf_h3dview.ms3d" << 0.6;
    QTest::newRow("dwarf2") << "psionic_dwarf2.ms3d" << 0.6;
    QTest::newRow("woman") << "glscene_Woman4.ms3d" << 0.6;
    QTest::newRow("beast") << "psionic_beast.ms3d" << 0.6;
    QTest::newRow("bird") << "h3dview_Bird.ms3d" << 0.6;
    QTest::newRow("mech") << "javatest_mech10.ms3d" << 0.5;
    QTest::newRow("cylinder") << "angle3d_animated_cylinder.ms3d" << 0.9;
}

void TestAutoWeightsQuality::realCharacters()
{
    QFETCH(QString, file);
    QFETCH(double, floor);
    const QString path = QStringLiteral(MARIONETTE_SHARED_DIR "/testdata/ms3d/") + file;
    if (!QFileInfo::exists(path)) {
        if (qEnvironmentVariable("CI") == QLatin1String("true"))
            QFAIL("CI=true but ../shared/testdata/ms3d is missing");
        QSKIP("no ../shared/testdata/ms3d here: real characters not tested");
    }
    DocumentContent content;
    IoError error;
    QVERIFY2(FormatRegistry::readFile(path, &content, &error, nullptr),
             qPrintable(error.message()));
    const auto artistWeights = meshprops::weights(content.mesh);
    const std::vector<SkinInfluences> artist(artistWeights.begin(), artistWeights.end());
    // The artist's skeleton, without the artist's weights.
    std::fill(artistWeights.begin(), artistWeights.end(), SkinInfluences{});
    for (AutoWeightsMethod method : {AutoWeightsMethod::Heat, AutoWeightsMethod::Envelope}) {
        AutoWeightsOptions options;
        options.method = method;
        const AutoWeightsResult r = computeAutoWeights(content.mesh, content.rig, options);
        QVERIFY2(r.ok, qPrintable(r.error));
        int compared = 0, agreeing = 0;
        for (size_t i = 0; i < r.vertices.size(); ++i) {
            QVERIFY(weightquality::problemWith(r.weights[i]).isEmpty());
            const SkinInfluences &a = artist[r.vertices[i]];
            if (a.isEmpty())
                continue; // the artist left it unbound
            ++compared;
            if (r.weights[i].joints[0] == a.joints[0])
                ++agreeing;
        }
        const double agreement = double(agreeing) / std::max(1, compared);
        qInfo("%s: the artist's dominant joint on %d of %d vertices (%.1f %%), %.3f s, %d "
              "fallback islands",
              qPrintable(autoWeightsMethodId(method)), agreeing, compared, 100.0 * agreement,
              r.report.seconds, int(r.report.fallbackIslands.size()));
        if (method == AutoWeightsMethod::Heat)
            QVERIFY2(agreement >= floor, qPrintable(QString::number(agreement)));
    }
}

void TestAutoWeightsQuality::largestMs3dKeepsItsWeights()
{
    // The largest file MS3D holds, as marionette-viewport-bench builds it: a rigged torus of
    // 32,767 vertices and 65,534 triangles, every vertex doubled and every other triangle moved
    // to the copies (a seam at every edge): 65,534 vertices. Bone heat weighs every vertex, and
    // a save and reload gives every weight back exactly.
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("largest.ms3d"));
    Ms3dSampleOptions sample;
    sample.rings = 151;
    sample.segments = 217;
    Ms3dFile file = generateMs3dSample(sample);
    const int shared = int(file.vertices.size());
    file.vertices.append(QList<Ms3dVertex>(file.vertices));
    if (!file.vertexExtra.records.isEmpty())
        file.vertexExtra.records.append(QList<Ms3dVertexExtraRecord>(file.vertexExtra.records));
    for (int t = 1; t < file.triangles.size(); t += 2) {
        for (quint16 &index : file.triangles[t].vertexIndices)
            index = quint16(index + shared);
    }
    QCOMPARE(int(file.vertices.size()), 65534);
    IoError error;
    QVERIFY2(writeMs3dFile(path, file, Ms3dWriteOptions{}, &error, nullptr),
             qPrintable(error.message()));
    DocumentContent content;
    QVERIFY2(FormatRegistry::readFile(path, &content, &error, nullptr),
             qPrintable(error.message()));

    const AutoWeightsResult r = computeAutoWeights(content.mesh, content.rig);
    QVERIFY2(r.ok, qPrintable(r.error));
    qInfo("%d vertices in %.2f s, %d islands, %d fallback", int(r.vertices.size()),
          r.report.seconds, r.report.islandCount, int(r.report.fallbackIslands.size()));
    QCOMPARE(int(r.vertices.size()), meshprops::sourceVertexCount(content.mesh));
    auto weights = meshprops::weights(content.mesh);
    for (size_t i = 0; i < r.vertices.size(); ++i) {
        QVERIFY(weightquality::problemWith(r.weights[i]).isEmpty());
        weights[r.vertices[i]] = r.weights[i];
    }
    const QString again = dir.filePath(QStringLiteral("weighed.ms3d"));
    QVERIFY2(FormatRegistry::writeFile(again, content, {}, &error, nullptr),
             qPrintable(error.message()));
    DocumentContent back;
    QVERIFY2(FormatRegistry::readFile(again, &back, &error, nullptr), qPrintable(error.message()));
    const auto read = meshprops::weights(back.mesh);
    for (size_t i = 0; i < r.vertices.size(); ++i) {
        const SkinInfluences &w = read[r.vertices[i]];
        QCOMPARE(w.count(), r.weights[i].count());
        for (int k = 0; k < w.count(); ++k) {
            QCOMPARE(back.rig.joint(w.joints[k])->name,
                     content.rig.joint(r.weights[i].joints[k])->name);
            QCOMPARE(w.weights[k], r.weights[i].weights[k]);
        }
    }
}

QTEST_GUILESS_MAIN(TestAutoWeightsQuality)
#include "tst_autoweightsquality.moc"
