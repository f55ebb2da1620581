// The Weights menu tools and MilkShape-style vertex groups on known inputs (results worked out
// by hand, on whole percents), locks, the four-influence rule, duplicates in the selection, bad
// parameters, one undo step that restores every weight, and the tools on a real MilkShape
// character.

#include "commandtestsupport.h"

#include "model/commands/setweightscommand.h"
#include "model/io/ms3dformat.h"
#include "model/weights/vertexgroups.h"
#include "model/weights/weighttools.h"

#include <QFileInfo>
#include <QTest>

#include <cmath>

using namespace marionette;

namespace {

struct Subject
{
    Document doc;
    JointId knee, hip, root, sacro, vl5, skull;
    Subject()
    {
        doc.resetContent(testing::makeContent());
        const Rig &rig = doc.rig();
        knee = rig.findByName(u"l_knee");
        hip = rig.findByName(u"l_hip");
        root = rig.findByName(u"humanoid_root");
        sacro = rig.findByName(u"sacroiliac");
        vl5 = rig.findByName(u"vl5");
        skull = rig.findByName(u"skullbase");
    }
    const Mesh &mesh() const { return doc.mesh(); }
    const Rig &rig() const { return doc.rig(); }
    SkinInfluences weightsOf(int v) const { return meshprops::weights(doc.mesh())[v]; }
    // Writes weights straight into a copy of the content (test setup, not an edit under test).
    void setWeights(const std::vector<std::pair<int, SkinInfluences>> &weights)
    {
        DocumentContent content = doc.content();
        auto target = meshprops::weights(content.mesh);
        for (const auto &[v, w] : weights)
            target[v] = w;
        const auto source = meshprops::sourceVertex(content.mesh);
        for (size_t v = meshprops::sourceVertexCount(content.mesh); v < target.size(); ++v)
            target[v] = target[source[v]];
        doc.resetContent(content);
    }
};

SkinInfluences raw(std::initializer_list<std::pair<JointId, float>> pairs)
{
    // Exactly these weights, even when they do not sum to 1 (damaged input).
    SkinInfluences s;
    int k = 0;
    for (const auto &[joint, weight] : pairs) {
        s.joints[k] = joint;
        s.weights[k++] = weight;
    }
    return s;
}

const SkinInfluences *find(const WeightEdit &edit, int v)
{
    for (int i = 0; i < edit.size(); ++i)
        if (edit.vertices[i] == v)
            return &edit.weights[i];
    return nullptr;
}

bool sharedFileMissing(const QString &path)
{
    if (QFileInfo::exists(path))
        return false;
    if (qEnvironmentVariable("CI") == QLatin1String("true"))
        qFatal("%s is missing on CI", qPrintable(path));
    return true;
}

} // namespace

class TestWeightTools : public QObject
{
    Q_OBJECT

private slots:
    void normalizeAll()
    {
        Subject s;
        s.setWeights({{0, raw({{s.knee, 0.5f}, {s.hip, 0.3f}})},
                      {2, raw({{s.root, 0.6f}, {JointId{999}, 0.4f}})},
                      {4, raw({{s.hip, 0.5f}, {s.root, 0.3f}})}});
        const WeightEdit edit = normalizeAllWeights(s.mesh(), s.rig(), allSourceVertices(s.mesh()));
        QCOMPARE(edit.size(), 3); // everything else already sums to 1
        // 0.5 / 0.8 = 62.5 %, 0.3 / 0.8 = 37.5 %: the stronger takes the tied remainder.
        QCOMPARE(find(edit, 0)->weightOf(s.knee), 0.63f);
        QCOMPARE(find(edit, 0)->weightOf(s.hip), 0.37f);
        QCOMPARE(*find(edit, 2), SkinInfluences::single(s.root)); // unknown joint dropped
        // With l_hip locked at 50 %, humanoid_root takes the other half.
        const WeightEdit locked =
            normalizeAllWeights(s.mesh(), s.rig(), std::vector<int>{4}, {s.hip});
        QCOMPARE(find(locked, 4)->weightOf(s.hip), 0.5f);
        QCOMPARE(find(locked, 4)->weightOf(s.root), 0.5f);
    }

    void limitTotal()
    {
        Subject s;
        const SkinInfluences four =
            SkinInfluences::fromPairs(std::vector<std::pair<JointId, float>>{
                {s.root, 0.4f}, {s.sacro, 0.3f}, {s.vl5, 0.2f}, {s.skull, 0.1f}});
        s.setWeights({{6, four}});
        WeightEdit edit = limitTotalWeights(s.mesh(), s.rig(), std::vector<int>{6}, 2);
        // 0.4 / 0.7 = 57.14 %, 0.3 / 0.7 = 42.86 %.
        QCOMPARE(find(edit, 6)->count(), 2);
        QCOMPARE(find(edit, 6)->weightOf(s.root), 0.57f);
        QCOMPARE(find(edit, 6)->weightOf(s.sacro), 0.43f);
        // skullbase locked: the two smallest unlocked go instead, skullbase keeps its 10 %.
        edit = limitTotalWeights(s.mesh(), s.rig(), std::vector<int>{6}, 2, {s.skull});
        QCOMPARE(find(edit, 6)->weightOf(s.skull), 0.1f);
        QCOMPARE(find(edit, 6)->weightOf(s.root), 0.9f);
        QString error;
        QVERIFY(limitTotalWeights(s.mesh(), s.rig(), std::vector<int>{6}, 0, {}, &error).isEmpty());
        QVERIFY(!error.isEmpty());
        QVERIFY(limitTotalWeights(s.mesh(), s.rig(), std::vector<int>{6}, 5).isEmpty());
    }

    void clean()
    {
        Subject s;
        s.setWeights(
            {{6, SkinInfluences::fromPairs(std::vector<std::pair<JointId, float>>{
                     {s.root, 0.4f}, {s.sacro, 0.3f}, {s.vl5, 0.2f}, {s.skull, 0.1f}})},
             {8, SkinInfluences::fromPairs(std::vector<std::pair<JointId, float>>{
                     {s.root, 0.26f}, {s.sacro, 0.25f}, {s.vl5, 0.25f}, {s.skull, 0.24f}})}});
        const WeightEdit edit = cleanWeights(s.mesh(), s.rig(), std::vector<int>{6, 8}, 0.15f);
        // 0.4 / 0.9, 0.3 / 0.9, 0.2 / 0.9 = 44.4, 33.3, 22.2 %: the spare percent to the first.
        QCOMPARE(find(edit, 6)->count(), 3);
        QCOMPARE(find(edit, 6)->weightOf(s.root), 0.45f);
        QCOMPARE(find(edit, 6)->weightOf(s.sacro), 0.33f);
        QCOMPARE(find(edit, 6)->weightOf(s.vl5), 0.22f);
        // All below 0.3: the strongest stays, alone, instead of leaving the vertex empty.
        const WeightEdit all = cleanWeights(s.mesh(), s.rig(), std::vector<int>{8}, 0.3f);
        QCOMPARE(*find(all, 8), SkinInfluences::single(s.root));
        QString error;
        QVERIFY(cleanWeights(s.mesh(), s.rig(), std::vector<int>{8}, std::nanf(""), {}, &error)
                    .isEmpty());
        QVERIFY(!error.isEmpty());
        QVERIFY(cleanWeights(s.mesh(), s.rig(), std::vector<int>{8}, 1.0f).isEmpty());
    }

    void quantize()
    {
        Subject s;
        s.setWeights({{4, SkinInfluences::fromPairs(std::vector<std::pair<JointId, float>>{
                              {s.hip, 0.3333f}, {s.root, 0.3333f}, {s.sacro, 0.3334f}})}});
        const WeightEdit edit = quantizeWeights(s.mesh(), s.rig(), allSourceVertices(s.mesh()));
        QVERIFY(find(edit, 4));
        QVERIFY(find(edit, 4)->isQuantisedToPercent());
        int percents = 0;
        for (int k = 0; k < find(edit, 4)->count(); ++k)
            percents += int(std::lround(find(edit, 4)->weights[k] * 100.0f));
        QCOMPARE(percents, 100);
        for (const int v : edit.vertices)
            QVERIFY(!s.weightsOf(v).isQuantisedToPercent());
    }

    void smooth()
    {
        // A strip of rows: rows 0-3 on l_knee, rows 4-7 on vl5.
        Subject s;
        std::vector<std::pair<int, SkinInfluences>> step;
        for (int v = 0; v < 16; ++v)
            step.emplace_back(v, SkinInfluences::single(v < 8 ? s.knee : s.vl5));
        s.setWeights(step);
        const Mesh &mesh = s.mesh();
        const WeightEdit edit = smoothWeights(mesh, s.rig(), allSourceVertices(mesh), 1, 0.5f);
        // Reference: w' = w/2 + mean of the vertex-vertex ring / 2, by OpenMesh's circulator
        // (duplicates stand for their source).
        const auto sourceOf = meshprops::sourceVertex(mesh);
        auto source = [&](int v) { return v >= 16 ? sourceOf[v] : v; };
        for (const int v : {6, 7, 8, 9}) {
            std::vector<int> ring;
            for (int u = 0; u < int(mesh.n_vertices()); ++u) {
                if (source(u) != v)
                    continue;
                for (const auto nb : mesh.vv_range(OpenMesh::VertexHandle(u)))
                    if (source(nb.idx()) != v)
                        ring.push_back(source(nb.idx()));
            }
            double knee = 0.0;
            for (const int u : ring)
                knee += s.weightsOf(u).weightOf(s.knee);
            const double expected =
                0.5 * s.weightsOf(v).weightOf(s.knee) + 0.5 * knee / ring.size();
            QVERIFY(find(edit, v));
            QVERIFY2(std::abs(find(edit, v)->weightOf(s.knee) - expected) <= 0.005 + 1e-6,
                     qPrintable(QStringLiteral("vertex %1: %2 vs %3")
                                    .arg(v)
                                    .arg(find(edit, v)->weightOf(s.knee))
                                    .arg(expected)));
        }
        QVERIFY(!find(edit, 0) && !find(edit, 15)); // far from the step: nothing to smooth
        // Locked l_knee: no vertex changes its l_knee weight; a subset changes only itself.
        const WeightEdit locked =
            smoothWeights(mesh, s.rig(), allSourceVertices(mesh), 3, 0.5f, {s.knee});
        for (int i = 0; i < locked.size(); ++i)
            QCOMPARE(locked.weights[i].weightOf(s.knee),
                     s.weightsOf(locked.vertices[i]).weightOf(s.knee));
        const WeightEdit subset = smoothWeights(mesh, s.rig(), std::vector<int>{8}, 2, 0.5f);
        QCOMPARE(subset.vertices, std::vector<int>{8});
        QString error;
        QVERIFY(smoothWeights(mesh, s.rig(), std::vector<int>{8}, 0, 0.5f, {}, nullptr, &error)
                    .isEmpty());
        QVERIFY(!error.isEmpty());
        QVERIFY(smoothWeights(mesh, s.rig(), std::vector<int>{8}, 1, std::nanf("")).isEmpty());
    }

    void assignAndRemove()
    {
        Subject s;
        s.setWeights({{0, SkinInfluences::fromPairs(std::vector<std::pair<JointId, float>>{
                              {s.hip, 0.6f}, {s.root, 0.4f}})},
                      {2, SkinInfluences{}},
                      {6, SkinInfluences::fromPairs(std::vector<std::pair<JointId, float>>{
                              {s.root, 0.4f}, {s.sacro, 0.3f}, {s.vl5, 0.2f}, {s.skull, 0.1f}})}});
        // 100 %: the vertex belongs to the joint alone. Vertex 16 is a copy of vertex 0.
        WeightEdit edit = assignToJoint(s.mesh(), s.rig(), std::vector<int>{16, 2}, s.knee);
        QCOMPARE(edit.vertices, (std::vector<int>{0, 2}));
        QCOMPARE(edit.weights[0], SkinInfluences::single(s.knee));
        // 50 %: the others are scaled to make room (60:40 of the rest).
        edit = assignToJoint(s.mesh(), s.rig(), std::vector<int>{0, 2, 6}, s.knee, 0.5f);
        QCOMPARE(find(edit, 0)->weightOf(s.knee), 0.5f);
        QCOMPARE(find(edit, 0)->weightOf(s.hip), 0.3f);
        QCOMPARE(find(edit, 0)->weightOf(s.root), 0.2f);
        QCOMPARE(*find(edit, 2), SkinInfluences::single(s.knee)); // nothing else to share with
        QCOMPARE(find(edit, 6)->count(), 4);                      // the fifth pushed out skullbase
        QCOMPARE(find(edit, 6)->weightOf(s.skull), 0.0f);
        QCOMPARE(find(edit, 6)->weightOf(s.knee), 0.5f);
        QString error;
        QVERIFY(assignToJoint(s.mesh(), s.rig(), std::vector<int>{0}, JointId{999}, 1.0f, &error)
                    .isEmpty());
        QVERIFY(!error.isEmpty());
        for (const float bad : {0.0f, 1.5f, std::nanf("")})
            QVERIFY(assignToJoint(s.mesh(), s.rig(), std::vector<int>{0}, s.knee, bad).isEmpty());
        // Remove: the rest renormalised; a vertex left with nothing becomes unweighted.
        edit = removeFromJoint(s.mesh(), s.rig(), std::vector<int>{0}, s.hip);
        QCOMPARE(*find(edit, 0), SkinInfluences::single(s.root));
        s.setWeights({{0, SkinInfluences::single(s.hip)}});
        edit = removeFromJoint(s.mesh(), s.rig(), std::vector<int>{0, 4}, s.hip);
        QVERIFY(find(edit, 0)->isEmpty());
        QVERIFY(
            !removeFromJoint(s.mesh(), s.rig(), std::vector<int>{0}, JointId{999}, &error).size());
    }

    void selectAssignedAndCounts()
    {
        Subject s;
        // makeContent(): rows 0-1 (vertices 0-3) on l_knee 75 % / l_hip 25 %; 16-18 copy 0, 1, 3.
        QCOMPARE(verticesOfJoint(s.mesh(), s.knee), (std::vector<int>{0, 1, 2, 3, 16, 17, 18}));
        QCOMPARE(verticesOfJoint(s.mesh(), s.hip, 0.3f), (std::vector<int>{4, 5, 6, 7}));
        QVERIFY(verticesOfJoint(s.mesh(), s.knee, 0.75f).empty());
        const QHash<JointId, int> counts = jointVertexCounts(s.mesh());
        const int sources = meshprops::sourceVertexCount(s.mesh());
        for (const RigJoint &joint : s.rig().joints()) {
            int expected = 0;
            for (int v = 0; v < sources; ++v)
                expected += s.weightsOf(v).weightOf(joint.id) > 0.0f;
            QCOMPARE(counts.value(joint.id), expected);
        }
        QCOMPARE(counts.value(s.knee), 4);
    }

    void oneUndoStepRestoresEveryWeight()
    {
        Subject s;
        const QByteArray before = s.doc.fingerprint();
        const WeightEdit edit =
            assignToJoint(s.mesh(), s.rig(), allSourceVertices(s.mesh()), s.skull, 0.35f);
        auto command = makeSetWeightsCommand(&s.doc, edit, QStringLiteral("Assign to skullbase"));
        QVERIFY(command);
        QCOMPARE(command->text(), QStringLiteral("Assign to skullbase"));
        QVERIFY(pushCommand(std::move(command)));
        QCOMPARE(s.doc.undoStack()->count(), 1);
        for (int i = 0; i < edit.size(); ++i)
            QCOMPARE(s.weightsOf(edit.vertices[i]), edit.weights[i]); // stored as returned
        testing::checkUndoRedo(s.doc, before);
        QVERIFY(!makeSetWeightsCommand(&s.doc, WeightEdit{}));
    }

    void toolsOnARealCharacter()
    {
        const QString path =
            QStringLiteral(MARIONETTE_SHARED_DIR "/testdata/ms3d/glscene_Woman4.ms3d");
        if (sharedFileMissing(path))
            QSKIP("no ../shared/testdata/ms3d here: the real character is not edited");
        auto content = std::make_unique<DocumentContent>();
        IoError ioError;
        QVERIFY2(Ms3dFormat().read(path, content.get(), &ioError, nullptr),
                 qPrintable(ioError.message()));
        Document doc;
        doc.resetContent(std::move(content));
        const std::vector<int> all = allSourceVertices(doc.mesh());
        // The reader's weights are already whole percents summing to 100.
        QVERIFY(normalizeAllWeights(doc.mesh(), doc.rig(), all).isEmpty());
        QVERIFY(quantizeWeights(doc.mesh(), doc.rig(), all).isEmpty());
        const QByteArray before = doc.fingerprint();
        const WeightEdit limited = limitTotalWeights(doc.mesh(), doc.rig(), all, 1);
        QVERIFY(limited.size() > 100); // Woman4 has 664 vertices with 2 or 3 influences
        QVERIFY(pushCommand(makeSetWeightsCommand(&doc, limited)));
        for (const int v : all)
            QVERIFY(meshprops::weights(doc.mesh())[v].count() <= 1);
        testing::checkUndoRedo(doc, before);
        const WeightEdit smoothed = smoothWeights(doc.mesh(), doc.rig(), all, 2);
        for (const SkinInfluences &w : smoothed.weights)
            QVERIFY(w.count() <= 4 && w.isQuantisedToPercent());
    }
};

QTEST_GUILESS_MAIN(TestWeightTools)
#include "tst_weighttools.moc"
