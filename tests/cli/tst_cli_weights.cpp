// marionette-cli weights: the built-in mannequin saved without weights gets bone heat or envelope
// weights in the written .ms3d (exactly what the model library computes, every vertex 1–4 whole
// percents summing to 100) and a JSON report; --joints keeps the other joints' shares;
// --selected weighs only the vertices MS3D marks selected; a loose part is reported; a mesh
// format output warns that the weights are lost; usage and input errors use the documented exits.

#include "clitestutil.h"

#include "model/documentcontent.h"
#include "model/hanim/samplehumanoid.h"
#include "model/io/formatregistry.h"
#include "model/meshbuilder.h"
#include "model/meshproperties.h"
#include "model/weights/autoweights.h"

#include <QTemporaryDir>

#include <algorithm>
#include <cmath>

using namespace marionette;

namespace {

DocumentContent readBack(const QString &path)
{
    DocumentContent content;
    IoError error;
    if (!FormatRegistry::readFile(path, &content, &error, nullptr))
        qWarning() << error.message();
    return content;
}

bool writeContent(const QString &path, const DocumentContent &content)
{
    IoError error;
    const bool ok = FormatRegistry::writeFile(path, content, {}, &error, nullptr);
    if (!ok)
        qWarning() << error.message();
    return ok;
}

/// Whole percents of `w` summing to exactly 100, 1 to 4 of them.
bool wellFormed(const SkinInfluences &w)
{
    if (w.count() == 0)
        return false;
    int total = 0;
    for (int k = 0; k < w.count(); ++k) {
        const double p = 100.0 * w.weights[k];
        if (std::abs(p - std::round(p)) > 1e-3)
            return false;
        total += int(std::lround(p));
    }
    return total == 100;
}

} // namespace

class TestCliWeights : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    QDir dir() const { return QDir(m_dir.path()); }
    QString m_bare;     ///< the mannequin, rig kept, weights removed
    QString m_weighted; ///< the mannequin with its own weights
    DocumentContent m_bareContent;

private slots:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        QVERIFY2(QFile::exists(clitest::binary()), qPrintable(clitest::binary()));
        DocumentContent mannequin = makeSampleHumanoid();
        auto weights = meshprops::weights(mannequin.mesh);
        for (SkinInfluences &w : weights)
            w = w.quantisedToPercent(); // as MS3D stores them
        m_weighted = dir().filePath("weighted.ms3d");
        QVERIFY(writeContent(m_weighted, mannequin));
        std::fill(weights.begin(), weights.end(), SkinInfluences{});
        m_bare = dir().filePath("bare.ms3d");
        QVERIFY(writeContent(m_bare, mannequin));
        m_bareContent = readBack(m_bare);
    }

    void heatWeighsEveryVertex()
    {
        const QString out = dir().filePath("heat.ms3d");
        const clitest::Result r = clitest::run({"weights", m_bare, out, "--auto", "heat"});
        QCOMPARE(r.exitCode, 0);
        QVERIFY2(r.err.isEmpty(), r.err.constData());
        const QJsonObject o = r.json();
        QCOMPARE(o["output"].toString(), out);
        QCOMPARE(o["method"].toString(), QStringLiteral("heat"));
        QVERIFY(o["seconds"].toDouble() > 0.0);
        const int vertices = int(m_bareContent.mesh.n_vertices());
        QCOMPARE(o["vertices"].toInt(), vertices);
        QCOMPARE(o["joints"].toInt(), 18);
        QVERIFY(o["fallback_islands"].toArray().isEmpty());
        const QJsonObject perCount = o["vertices_per_influence_count"].toObject();
        int counted = 0;
        for (const char *k : {"1", "2", "3", "4"})
            counted += perCount[k].toInt();
        QCOMPARE(counted, vertices);

        // The file holds exactly what the model library computes for the same input.
        const DocumentContent written = readBack(out);
        const AutoWeightsResult expected =
            computeAutoWeights(m_bareContent.mesh, m_bareContent.rig);
        QVERIFY(expected.ok);
        const auto weights = meshprops::weights(written.mesh);
        QCOMPARE(int(weights.size()), vertices);
        int histogram[5] = {};
        for (int v = 0; v < vertices; ++v) {
            QVERIFY2(wellFormed(weights[v]), qPrintable(QString::number(v)));
            ++histogram[weights[v].count()];
            for (int k = 0; k < weights[v].count(); ++k) {
                QCOMPARE(written.rig.joint(weights[v].joints[k])->name,
                         m_bareContent.rig.joint(expected.weights[v].joints[k])->name);
                QCOMPARE(weights[v].weights[k], expected.weights[v].weights[k]);
            }
        }
        for (int k = 1; k <= 4; ++k)
            QCOMPARE(perCount[QString::number(k)].toInt(), histogram[k]);
    }

    void envelopeToAMeshFormatWarns()
    {
        const QString out = dir().filePath("envelope.obj");
        const clitest::Result r = clitest::run({"weights", m_bare, out, "--auto", "envelope"});
        QCOMPARE(r.exitCode, 0);
        QCOMPARE(r.json()["method"].toString(), QStringLiteral("envelope"));
        QVERIFY(QFile::exists(out));
        QVERIFY2(r.errorLine().contains("warning"), r.err.constData()); // weights not kept
    }

    void onlyTheChosenJoints()
    {
        const QString out = dir().filePath("forearm.ms3d");
        const clitest::Result r = clitest::run(
            {"weights", m_weighted, out, "--auto", "heat", "--joints", "l_elbow, l_radiocarpal"});
        QCOMPARE(r.exitCode, 0);
        const DocumentContent before = readBack(m_weighted);
        const DocumentContent after = readBack(out);
        const auto w0 = meshprops::weights(before.mesh);
        const auto w1 = meshprops::weights(after.mesh);
        const JointId elbow = after.rig.findByName(u"l_elbow");
        const JointId wrist = after.rig.findByName(u"l_radiocarpal");
        int changed = 0;
        for (size_t v = 0; v < w0.size(); ++v) {
            if (!(w0[v] == w1[v]))
                ++changed;
            for (int k = 0; k < w0[v].count(); ++k) {
                const JointId j = w0[v].joints[k];
                if (j != elbow && j != wrist)
                    QCOMPARE(w1[v].weightOf(j), w0[v].weights[k]);
            }
        }
        QVERIFY(changed > 0);
    }

    void onlyTheSelectedVertices()
    {
        // Mark the left hand's and forearm's vertices selected (MS3D vertex flag 1).
        DocumentContent content = m_bareContent;
        auto flags = meshprops::vertexFlags(content.mesh);
        int selected = 0;
        for (const auto v : content.mesh.vertices()) {
            const bool left = content.mesh.point(v)[0] > 0.15f;
            flags[v.idx()] = left ? 1 : 0;
            selected += left ? 1 : 0;
        }
        const QString in = dir().filePath("selection.ms3d");
        QVERIFY(writeContent(in, content));
        const QString out = dir().filePath("selection-weighed.ms3d");
        const clitest::Result r =
            clitest::run({"weights", in, out, "--auto", "heat", "--selected"});
        QCOMPARE(r.exitCode, 0);
        QCOMPARE(r.json()["vertices"].toInt(), selected);
        const DocumentContent after = readBack(out);
        const auto weights = meshprops::weights(after.mesh);
        for (const auto v : after.mesh.vertices()) {
            const bool left = after.mesh.point(v)[0] > 0.15f;
            QCOMPARE(weights[v.idx()].isEmpty(), !left);
        }
        // Nothing selected: nothing to do, said so.
        std::fill(flags.begin(), flags.end(), 0);
        const QString none = dir().filePath("none-selected.ms3d");
        QVERIFY(writeContent(none, content));
        const clitest::Result empty =
            clitest::run({"weights", none, out, "--auto", "heat", "--selected"});
        QCOMPARE(empty.exitCode, 1);
        QVERIFY(empty.errorLine().startsWith("marionette-cli: " + none + ": "));
    }

    void looseIslandIsReported()
    {
        // The mannequin with a hat floating over its head: the hat goes whole to the skull base.
        DocumentContent content = m_bareContent;
        MeshBuilder builder;
        for (const auto v : content.mesh.vertices())
            builder.addVertex(content.mesh.point(v));
        const int hat = builder.vertexCount();
        for (float y : {1.80f, 1.86f})
            for (float x : {-0.1f, 0.1f})
                for (float z : {-0.1f, 0.1f})
                    builder.addVertex(OpenMesh::Vec3f(x, y, z));
        for (const auto f : content.mesh.faces()) {
            int c[3], k = 0;
            for (const auto v : content.mesh.fv_range(f))
                c[k++] = v.idx();
            builder.addTriangle(c[0], c[1], c[2]);
        }
        // A closed box, wound outwards: corners (x, y, z) → index hat + 4·y + 2·x + z.
        const int quads[6][4] = {{0, 1, 3, 2}, {4, 6, 7, 5}, {0, 4, 5, 1},
                                 {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 5, 7, 3}};
        for (const auto &q : quads) {
            builder.addTriangle(hat + q[0], hat + q[1], hat + q[2]);
            builder.addTriangle(hat + q[0], hat + q[2], hat + q[3]);
        }
        builder.finish(&content.mesh);
        content.groups.clear();
        const QString in = dir().filePath("hat.ms3d");
        QVERIFY(writeContent(in, content));
        const clitest::Result r =
            clitest::run({"weights", in, dir().filePath("hat-out.ms3d"), "--auto", "heat"});
        QCOMPARE(r.exitCode, 0);
        const QJsonArray islands = r.json()["fallback_islands"].toArray();
        QCOMPARE(islands.size(), 1);
        QCOMPARE(islands[0].toObject()["vertices"].toInt(), 8);
        QCOMPARE(islands[0].toObject()["joint"].toString(), QStringLiteral("skullbase"));
        QVERIFY2(r.errorLine().contains("skullbase"), r.err.constData());
    }

    void errors()
    {
        const QString out = dir().filePath("never.ms3d");
        QCOMPARE(clitest::run({"weights", m_bare, out}).exitCode, 2); // --auto is required
        QCOMPARE(clitest::run({"weights", m_bare, out, "--auto", "magic"}).exitCode, 2);
        QCOMPARE(clitest::run({"weights", m_bare, "--auto", "heat"}).exitCode, 2);
        QCOMPARE(clitest::run({"weights", m_bare, out, "--auto", "heat", "--wat"}).exitCode, 2);
        QCOMPARE(
            clitest::run({"weights", m_bare, out, "--auto", "heat", "--joints", "a,,b"}).exitCode,
            2);
        const clitest::Result help = clitest::run({"weights", "--help"});
        QCOMPARE(help.exitCode, 0);
        QVERIFY(help.out.contains("--auto"));

        const clitest::Result unknown =
            clitest::run({"weights", m_bare, out, "--auto", "heat", "--joints", "l_elbow,tail"});
        QCOMPARE(unknown.exitCode, 1);
        QCOMPARE(unknown.errorLine(), "marionette-cli: " + m_bare + ": unknown joint 'tail'");
        // A mesh without a rig has nothing to weigh to.
        const QString obj = clitest::write(dir(), "plain.obj",
                                           QByteArray("v 0 0 0\nv 1 0 0\n"
                                                      "v 0 1 0\nf 1 2 3\n"));
        const clitest::Result norig = clitest::run({"weights", obj, out, "--auto", "heat"});
        QCOMPARE(norig.exitCode, 1);
        QVERIFY(norig.errorLine().startsWith("marionette-cli: " + obj + ": "));
        const QString missing = dir().filePath("missing.ms3d");
        const clitest::Result m = clitest::run({"weights", missing, out, "--auto", "heat"});
        QCOMPARE(m.exitCode, 1);
        QVERIFY(m.errorLine().startsWith("marionette-cli: " + missing + ": "));
        const QString badOut = dir().filePath("out.xyz");
        const clitest::Result b = clitest::run({"weights", m_bare, badOut, "--auto", "heat"});
        QCOMPARE(b.exitCode, 1);
        QVERIFY(b.errorLine().startsWith("marionette-cli: " + badOut + ": "));
        QVERIFY(!QFile::exists(out));
    }
};

QTEST_GUILESS_MAIN(TestCliWeights)
#include "tst_cli_weights.moc"
