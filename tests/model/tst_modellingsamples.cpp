// Every modelling operation on every real MilkShape sample in ../shared/testdata/ms3d (hidden
// flags, smoothing group 0, groups without materials, vertices shared between groups, corner
// copies, orphan joints, sub-version 1 and 3 weights): one undo step restoring the exact
// fingerprint, and an exact MS3D round trip of what it made.
#include "modellingtestsupport.h"

#include "model/modelling/groupoperations.h"
#include "model/modelling/materialoperations.h"
#include "model/modelling/meshcreation.h"
#include "model/modelling/meshedits.h"
#include "model/modelling/primitives.h"
#include "model/modelling/topologyedits.h"
#include "model/modelling/uvoperations.h"
#include "model/modelling/vertextransforms.h"
#include "model/modelling/weldoperations.h"

using namespace marionette;
using namespace marionette::testing;

namespace {

/// A few faces of the first group with faces, spread over it.
std::vector<int> someFaces(const DocumentContent &c, int count)
{
    for (int g = 0; g < int(c.groups.size()); ++g) {
        const std::vector<int> faces = facesOfGroup(c, g);
        if (faces.empty())
            continue;
        std::vector<int> out;
        for (int i = 0; i < count && i < int(faces.size()); ++i)
            out.push_back(faces[(i * 7919) % faces.size()]);
        std::sort(out.begin(), out.end());
        out.erase(std::unique(out.begin(), out.end()), out.end());
        return out;
    }
    return {};
}

std::vector<int> verticesOf(const DocumentContent &c, const std::vector<int> &faces)
{
    std::vector<int> out;
    for (int f : faces)
        for (auto v : c.mesh.fv_range(OpenMesh::FaceHandle(f)))
            out.push_back(v.idx());
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
}

} // namespace

class TestModellingSamples : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void everyOperationOnEverySample_data()
    {
        QTest::addColumn<QString>("file");
        const QDir dir(QStringLiteral(MARIONETTE_SHARED_DIR "/testdata/ms3d"));
        for (const QString &name : dir.entryList({QStringLiteral("*.ms3d")}, QDir::Files))
            QTest::newRow(qPrintable(name)) << name;
    }

    void everyOperationOnEverySample()
    {
        REQUIRE_SHARED_MS3D(dir);
        QFETCH(QString, file);
        DocumentContent sample;
        QVERIFY(readSample(dir, file, &sample));
        checkRoundTrip(sample); // the file itself first
        if (QTest::currentTestFailed())
            return;
        const std::vector<int> faces = someFaces(sample, 6);
        QVERIFY(!faces.empty());
        const std::vector<int> vertices = verticesOf(sample, faces);
        auto run = [&](const char *what, auto operation) {
            auto doc = documentWith(sample);
            MeshEditResult result = operation(doc->content());
            QVERIFY2(result.ok(), qPrintable(QString::fromLatin1(what) + ": " + result.error));
            checkEdit(*doc, std::move(result));
            QVERIFY2(!QTest::currentTestFailed(), what);
        };
        run("move", [&](const DocumentContent &c) {
            return moveVertices(c, vertices, {0.01, 0.02, -0.03});
        });
        run("rotate", [&](const DocumentContent &c) {
            return rotateVertices(c, vertices, {0.1, 0.2, 0.3});
        });
        run("mirror",
            [&](const DocumentContent &c) { return mirrorVertices(c, vertices, Axis::X); });
        run("extrude", [&](const DocumentContent &c) {
            ExtrudeOptions o;
            o.mode = ExtrudeDirection::Fixed;
            o.direction = {0.3, 0.5, 0.8};
            o.distance = 0.05;
            return extrudeFaces(c, faces, o);
        });
        run("duplicate", [&](const DocumentContent &c) { return duplicateFaces(c, faces); });
        run("delete faces", [&](const DocumentContent &c) { return deleteFaces(c, faces); });
        run("delete vertices",
            [&](const DocumentContent &c) { return deleteVertices(c, {{vertices.front()}}); });
        run("reverse", [&](const DocumentContent &c) { return reverseWinding(c, faces); });
        run("smoothing group",
            [&](const DocumentContent &c) { return setSmoothingGroup(c, faces, 7); });
        run("subdivide", [&](const DocumentContent &c) { return subdivideFaces(c, faces); });
        run("subdivide centre", [&](const DocumentContent &c) {
            return subdivideFaces(c, faces, SubdivideMode::Centre);
        });
        run("unweld", [&](const DocumentContent &c) { return unweldVertices(c, vertices); });
        run("regroup", [&](const DocumentContent &c) { return regroupFaces(c, faces); });
        run("duplicate group", [&](const DocumentContent &c) {
            return duplicateGroup(c, meshprops::faceGroup(c.mesh)[faces.front()]);
        });
        run("delete group", [&](const DocumentContent &c) {
            return deleteGroup(c, meshprops::faceGroup(c.mesh)[faces.front()]);
        });
        run("add material", [&](const DocumentContent &c) { return addMaterial(c); });
        run("project", [&](const DocumentContent &c) {
            return projectUvsFromView(c, faces, ReferenceView::Front);
        });
        run("rotate uvs",
            [&](const DocumentContent &c) { return rotateUvs(c, cornersOfFaces(c, faces), 0.5); });
        run("sphere", [&](const DocumentContent &c) { return addSphere(c, {}, {}); });
        run("weld", [&](const DocumentContent &c) {
            WeldOptions remove;
            remove.removeCollapsedTriangles = true;
            return weldVertices(c, {{vertices[0], vertices.back()}}, remove);
        });
        // Smooth All changes nothing on a file whose normals are MilkShape's own; run it only
        // when it does.
        {
            auto doc = documentWith(sample);
            MeshEditResult smooth = smoothAll(doc->content());
            if (smooth.changes())
                checkEdit(*doc, std::move(smooth));
        }
        // Turn Edge: the first interior edge that can turn (mech10's parts share few edges).
        {
            auto doc = documentWith(sample);
            const Mesh &mesh = doc->mesh();
            bool turned = false;
            for (int f = 0; f < int(mesh.n_faces()) && !turned; ++f) {
                for (auto h : mesh.fh_range(OpenMesh::FaceHandle(f))) {
                    const auto other = mesh.face_handle(mesh.opposite_halfedge_handle(h));
                    if (turned || !other.is_valid())
                        continue;
                    MeshEditResult result = turnEdge(doc->content(), f, other.idx());
                    if (!result.ok())
                        continue;
                    checkEdit(*doc, std::move(result));
                    turned = true;
                }
            }
            QVERIFY(turned);
        }
    }
};

QTEST_MAIN(TestModellingSamples)
#include "tst_modellingsamples.moc"
