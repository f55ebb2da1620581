// Transforms of selected vertices (issue 9 §1): move, rotate, scale, mirror, flatten, align to a
// sketch plane, snap together, pivots and grid snapping. Each is one undo step that restores the
// exact fingerprint, and its result survives an MS3D save and reload exactly; skin weights stay
// with their vertices.
#include "modellingtestsupport.h"

#include "model/modelling/vertextransforms.h"

#include <Eigen/Geometry>

#include <cmath>

using namespace marionette;
using namespace marionette::testing;

namespace {

std::vector<int> verticesAbove(const Mesh &mesh, double y)
{
    std::vector<int> out;
    for (int v = 0; v < meshprops::sourceVertexCount(mesh); ++v) {
        if (point(mesh, v).y() > y)
            out.push_back(v);
    }
    return out;
}

std::vector<int> allVertices(const Mesh &mesh)
{
    std::vector<int> out(meshprops::sourceVertexCount(mesh));
    std::iota(out.begin(), out.end(), 0);
    return out;
}

/// Weights of the source vertices (corner copies may be renumbered by a topology edit).
std::vector<SkinInfluences> weightsOf(const Mesh &mesh)
{
    const auto w = meshprops::weights(mesh);
    return {w.begin(), w.begin() + meshprops::sourceVertexCount(mesh)};
}

OpenMesh::Vec3f expected(const Eigen::Vector3d &p)
{
    return OpenMesh::Vec3f(float(p.x()), float(p.y()), float(p.z()));
}

} // namespace

class TestVertexTransforms : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void moveMovesOnlyTheSelection()
    {
        auto doc = documentWith(modelContent());
        const Mesh before = doc->mesh();
        const std::vector<int> torso = verticesAbove(before, 0.8);
        QVERIFY(!torso.empty());
        const Eigen::Vector3d delta(0.1, -0.05, 0.02);
        MeshEditResult result = moveVertices(doc->content(), torso, delta);
        QVERIFY2(result.ok(), qPrintable(result.error));
        QVERIFY2(result.geometry && !result.part, "a move is a positions-only edit");
        QCOMPARE(result.vertices, torso);
        checkEdit(*doc, std::move(result));
        const Mesh &after = doc->mesh();
        QCOMPARE(after.n_vertices(), before.n_vertices());
        QCOMPARE(after.n_faces(), before.n_faces());
        std::vector<bool> moved(before.n_vertices(), false);
        for (int v : torso)
            moved[v] = true;
        const auto source = meshprops::sourceVertex(after);
        for (int v = 0; v < int(after.n_vertices()); ++v) {
            const Eigen::Vector3d p = point(before, v);
            const auto q = after.point(OpenMesh::VertexHandle(v));
            QCOMPARE(q, moved[source[v]] ? expected(p + delta) : expected(p));
        }
        QVERIFY(weightsOf(after) == weightsOf(before));
    }

    void moveOfEverythingKeepsNormalsBitForBit()
    {
        auto doc = documentWith(modelContent());
        const Mesh before = doc->mesh();
        checkEdit(*doc, moveVertices(doc->content(), allVertices(before), {0.5, 0.25, -1.0}));
        for (auto h : before.halfedges())
            QCOMPARE(doc->mesh().normal(h), before.normal(h));
    }

    void rotateTurnsPositionsAndCornerNormals()
    {
        auto doc = documentWith(modelContent());
        const Mesh before = doc->mesh();
        TransformOptions origin;
        origin.pivot = TransformPivot::Origin;
        const Eigen::Vector3d angles(0.0, M_PI / 3.0, 0.0);
        checkEdit(*doc, rotateVertices(doc->content(), allVertices(before), angles, origin));
        const Eigen::Matrix3d r = Eigen::AngleAxisd(M_PI / 3.0, Eigen::Vector3d::UnitY()).matrix();
        for (int v = 0; v < int(before.n_vertices()); ++v)
            QVERIFY((point(doc->mesh(), v) - r * point(before, v)).norm() < 1e-6);
        for (auto h : before.halfedges()) {
            if (before.is_boundary(h))
                continue;
            const auto n0 = before.normal(h), n1 = doc->mesh().normal(h);
            const Eigen::Vector3d want = r * Eigen::Vector3d(n0[0], n0[1], n0[2]);
            QVERIFY((Eigen::Vector3d(n1[0], n1[1], n1[2]) - want).norm() < 1e-6);
        }
    }

    void partialRotateRecomputesTheSeam()
    {
        // Rotating the torso bends the tube: corners on the seam get smoothing-group normals,
        // which differ from the old ones, and the file still reloads exactly.
        auto doc = documentWith(modelContent());
        const Mesh before = doc->mesh();
        checkEdit(*doc, rotateVertices(doc->content(), verticesAbove(before, 0.8), {0.4, 0, 0}));
        int changed = 0;
        for (auto h : before.halfedges())
            changed += before.normal(h) != doc->mesh().normal(h);
        QVERIFY(changed > 0);
    }

    void scaleAboutTheSelectionCentre()
    {
        auto doc = documentWith(modelContent());
        const std::vector<int> torso = verticesAbove(doc->mesh(), 0.8);
        auto box = [&](const Mesh &mesh) {
            Eigen::AlignedBox3d b;
            for (int v : torso)
                b.extend(point(mesh, v));
            return b;
        };
        const Eigen::AlignedBox3d before = box(doc->mesh());
        checkEdit(*doc, scaleVertices(doc->content(), torso, {2.0, 1.0, 0.5}));
        const Eigen::AlignedBox3d after = box(doc->mesh());
        QVERIFY((after.center() - before.center()).norm() < 1e-6);
        QVERIFY(std::abs(after.sizes().x() - 2.0 * before.sizes().x()) < 1e-5);
        QVERIFY(std::abs(after.sizes().y() - before.sizes().y()) < 1e-5);
        QVERIFY(std::abs(after.sizes().z() - 0.5 * before.sizes().z()) < 1e-5);
    }

    void gridSnapPutsVerticesOnTheGrid()
    {
        auto doc = documentWith(modelContent());
        const Mesh before = doc->mesh();
        const std::vector<int> torso = verticesAbove(before, 0.8);
        TransformOptions snap;
        snap.gridStep = 0.125;
        snap.snapAxes = {true, true, false}; // the front view's screen axes
        checkEdit(*doc, moveVertices(doc->content(), torso, {0.01, 0.0, 0.0}, snap));
        for (int v : torso) {
            const Eigen::Vector3d p = point(doc->mesh(), v);
            QCOMPARE(std::remainder(p.x(), 0.125), 0.0);
            QCOMPARE(std::remainder(p.y(), 0.125), 0.0);
            QCOMPARE(float(p.z()), float(point(before, v).z()));
        }
    }

    void mirrorRewindsFacesSoTheyStillFaceOut()
    {
        auto doc = documentWith(modelContent());
        const Mesh before = doc->mesh();
        // The tube is open, but the signed volume still measures how its triangles are wound:
        // a mirror alone would negate it; rewound, it stays.
        const double volume = enclosedVolume(before);
        QVERIFY(std::abs(volume) > 1e-3);
        MeshEditResult result = mirrorVertices(doc->content(), allVertices(before), Axis::X);
        QVERIFY2(result.ok(), qPrintable(result.error));
        QVERIFY2(result.part, "a mirror rewinds triangles: a topology edit");
        checkEdit(*doc, std::move(result));
        const Mesh &after = doc->mesh();
        QCOMPARE(after.n_faces(), before.n_faces());
        QVERIFY(std::abs(enclosedVolume(after) - volume) < 1e-6 * std::abs(volume));
        QVERIFY(weightsOf(after) == weightsOf(before));
        // Corner normals that pointed away from the axis still do.
        auto outwards = [](const Mesh &mesh, OpenMesh::FaceHandle f) {
            int out = 0;
            for (auto h : mesh.fh_range(f)) {
                const Eigen::Vector3d p = point(mesh, mesh.to_vertex_handle(h).idx());
                const auto n = mesh.normal(h);
                out += Eigen::Vector3d(n[0], 0, n[2]).dot(Eigen::Vector3d(p.x(), 0, p.z())) > 0.0;
            }
            return out;
        };
        for (auto f : after.faces())
            QCOMPARE(outwards(after, f), outwards(before, f));
    }

    void flattenAndAlignToTheSketchPlane()
    {
        auto doc = documentWith(modelContent());
        // The top ring of the tube: flattened along Z it becomes a line across the opening.
        const std::vector<int> top = verticesAbove(doc->mesh(), 1.6);
        QCOMPARE(top.size(), size_t(12));
        checkEdit(*doc, flattenVertices(doc->content(), top, Axis::Z));
        const float z = float(point(doc->mesh(), top.front()).z());
        for (int v : top)
            QCOMPARE(float(point(doc->mesh(), v).z()), z);
        // Flattening two rings along Y would fold the band between them: refused.
        checkRefused(*doc,
                     flattenVertices(doc->content(), verticesAbove(doc->mesh(), 1.3), Axis::Y),
                     "collapse");
        checkEdit(*doc, alignToSketchPlane(doc->content(), top, ReferenceView::Front, 0.3));
        for (int v : top)
            QCOMPARE(float(point(doc->mesh(), v).z()), 0.3f);
        QCOMPARE(doc->undoStack()->count(), 2);
    }

    void snapTogetherMovesToTheMean()
    {
        auto doc = documentWith(modelContent());
        // Two vertices on opposite sides of the tube share no triangle.
        const std::vector<int> pair = {0, 6};
        const Eigen::Vector3d mean = 0.5 * (point(doc->mesh(), 0) + point(doc->mesh(), 6));
        checkEdit(*doc, snapTogether(doc->content(), pair));
        QVERIFY((point(doc->mesh(), 0) - mean).norm() < 1e-6);
        QCOMPARE(point(doc->mesh(), 0), point(doc->mesh(), 6));
    }

    void collapsingTrianglesIsRefused()
    {
        auto doc = documentWith(modelContent());
        const Mesh &mesh = doc->mesh();
        std::vector<int> corners;
        for (auto v : mesh.fv_range(OpenMesh::FaceHandle(5)))
            corners.push_back(v.idx());
        checkRefused(*doc, snapTogether(doc->content(), corners), "collapse");
        // A coarse grid puts all three corners of a small triangle on one grid point.
        TransformOptions coarse;
        coarse.gridStep = 100.0;
        checkRefused(*doc, moveVertices(doc->content(), corners, {0, 0, 0}, coarse), "collapse");
        checkRefused(*doc, scaleVertices(doc->content(), allVertices(mesh), {0, 0, 0}), "collapse");
    }

    void badInputIsRefused()
    {
        auto doc = documentWith(modelContent());
        checkRefused(*doc, moveVertices(doc->content(), std::vector<int>{}, {1, 0, 0}), "select");
        checkRefused(*doc, moveVertices(doc->content(), std::vector<int>{-1, 100000}, {1, 0, 0}),
                     "select");
        checkRefused(*doc, moveVertices(doc->content(), {{0}}, {std::nan(""), 0, 0}), "finite");
        TransformOptions badGrid;
        badGrid.gridStep = -1.0;
        checkRefused(*doc, moveVertices(doc->content(), {{0}}, {1, 0, 0}, badGrid), "grid");
        checkRefused(*doc, moveVertices(doc->content(), {{0}}, {1e39, 0, 0}), "range");
        checkRefused(*doc, snapTogether(doc->content(), {{3}}), "two");
        // A move by nothing changes nothing: no undo step.
        MeshEditResult none = moveVertices(doc->content(), {{0}}, {0, 0, 0});
        QVERIFY(none.ok());
        QVERIFY(!none.changes());
        QString error;
        QVERIFY(
            !pushCommand(std::make_unique<EditMeshCommand>(doc.get(), std::move(none)), &error));
        QVERIFY(error.isEmpty());
    }

    void aMoveComputedOnAnotherMeshIsRefused()
    {
        auto doc = documentWith(modelContent());
        MeshEditResult stale = moveVertices(doc->content(), {{0, 1, 2}}, {0.1, 0, 0});
        QVERIFY(stale.changes());
        // Pushed on a document whose mesh has other element counts, the patch does not fit.
        auto other = documentWith(modelContent(10, 4));
        auto command = std::make_unique<EditMeshCommand>(other.get(), std::move(stale));
        QVERIFY(command->errorString().contains(QStringLiteral("another version")));
        REFUSE(*other, std::move(command));
    }

    void realSampleRoundTripsAfterTransforms()
    {
        REQUIRE_SHARED_MS3D(dir);
        DocumentContent bird;
        QVERIFY(readSample(dir, QStringLiteral("h3dview_Bird.ms3d"), &bird));
        auto doc = documentWith(bird);
        const std::vector<int> all = allVertices(doc->mesh());
        checkEdit(*doc, rotateVertices(doc->content(), all, {0.1, 0.2, 0.3}));
        checkEdit(*doc, mirrorVertices(doc->content(), all, Axis::Z));
        const std::vector<int> half = verticesAbove(doc->mesh(), 0.0);
        checkEdit(*doc, scaleVertices(doc->content(), half, {1.5, 1.5, 1.5}));
    }
};

QTEST_MAIN(TestVertexTransforms)
#include "tst_vertextransforms.moc"
