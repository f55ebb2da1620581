// Texture coordinates (issue 9 §4, last bullet): Project from View fits the selection to
// [0, 1] as the view shows it; the selected corners' UVs move, scale and rotate. One undo step
// each, exact MS3D round trips, nothing but the selected corners changes.
#include "modellingtestsupport.h"

#include "model/modelling/primitives.h"
#include "model/modelling/uvoperations.h"

#include <cmath>

using namespace marionette;
using namespace marionette::testing;

namespace {

DocumentContent boxContent()
{
    DocumentContent empty;
    PrimitivePlacement p;
    p.centre = {1, 2, 3};
    p.size = {2, 4, 1};
    MeshEditResult box = addBox(empty, {}, p);
    DocumentContent c;
    c.mesh = box.part->mesh;
    c.groups = box.part->groups;
    return canonical(c);
}

OpenMesh::Vec2f uvOf(const Mesh &mesh, const FaceCorner &c)
{
    OpenMesh::HalfedgeHandle h = mesh.halfedge_handle(OpenMesh::FaceHandle(c.face));
    for (int k = 0; k < c.corner; ++k)
        h = mesh.next_halfedge_handle(h);
    return mesh.texcoord2D(h);
}

Eigen::Vector3d positionOf(const Mesh &mesh, const FaceCorner &c)
{
    OpenMesh::HalfedgeHandle h = mesh.halfedge_handle(OpenMesh::FaceHandle(c.face));
    for (int k = 0; k < c.corner; ++k)
        h = mesh.next_halfedge_handle(h);
    return point(mesh, mesh.to_vertex_handle(h).idx());
}

std::vector<FaceCorner> allCorners(const Mesh &mesh)
{
    std::vector<FaceCorner> out;
    for (int f = 0; f < int(mesh.n_faces()); ++f)
        for (int k = 0; k < 3; ++k)
            out.push_back({f, k});
    return out;
}

} // namespace

class TestUvOperations : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void projectFromEachView_data()
    {
        QTest::addColumn<int>("view");
        QTest::newRow("front") << int(ReferenceView::Front);
        QTest::newRow("side") << int(ReferenceView::Side);
        QTest::newRow("top") << int(ReferenceView::Top);
    }

    void projectFromEachView()
    {
        QFETCH(int, view);
        auto doc = documentWith(boxContent());
        std::vector<int> all(12);
        std::iota(all.begin(), all.end(), 0);
        checkEdit(*doc, projectUvsFromView(doc->content(), all, ReferenceView(view)));
        // The box spans x 0..2, y 0..4, z 2.5..3.5; u runs to screen right, t down the image.
        for (const FaceCorner &c : allCorners(doc->mesh())) {
            const Eigen::Vector3d p = positionOf(doc->mesh(), c);
            const OpenMesh::Vec2f t = uvOf(doc->mesh(), c);
            float u = 0, v = 0;
            switch (ReferenceView(view)) {
            case ReferenceView::Front: // right +X, up +Y
                u = float(p.x() / 2.0);
                v = float((4.0 - p.y()) / 4.0);
                break;
            case ReferenceView::Side: // right +Z, up +Y
                u = float(p.z() - 2.5);
                v = float((4.0 - p.y()) / 4.0);
                break;
            case ReferenceView::Top: // right +X, up −Z
                u = float(p.x() / 2.0);
                v = float(p.z() - 2.5);
                break;
            }
            QVERIFY(std::abs(t[0] - u) < 1e-6f && std::abs(t[1] - v) < 1e-6f);
        }
    }

    void projectOnlyTheSelection()
    {
        auto doc = documentWith(boxContent());
        const Mesh before = doc->mesh();
        // The box's front side (faces 8, 9) already has exactly these UVs: nothing to do.
        QVERIFY(!projectUvsFromView(doc->content(), std::vector<int>{8, 9}, ReferenceView::Front)
                     .changes());
        // Its back side (10, 11) seen from the front is mirrored.
        checkEdit(*doc, projectUvsFromView(doc->content(), std::vector<int>{10, 11},
                                           ReferenceView::Front));
        for (const FaceCorner &c : allCorners(before)) {
            if (c.face == 10 || c.face == 11)
                QCOMPARE(uvOf(doc->mesh(), c)[0], 1.0f - uvOf(before, c)[0]);
            else
                QCOMPARE(uvOf(doc->mesh(), c), uvOf(before, c));
        }
        // The selection alone fills [0, 1].
        float lo = 1, hi = 0;
        for (int f : {10, 11})
            for (int k = 0; k < 3; ++k) {
                lo = std::min(lo, uvOf(doc->mesh(), {f, k})[0]);
                hi = std::max(hi, uvOf(doc->mesh(), {f, k})[0]);
            }
        QCOMPARE(lo, 0.0f);
        QCOMPARE(hi, 1.0f);
    }

    void edgeOnAndEmptySelectionsAreRefused()
    {
        auto doc = documentWith(boxContent());
        // Faces 0 and 1 are the +X side: edge-on from the front.
        checkRefused(
            *doc, projectUvsFromView(doc->content(), std::vector<int>{0, 1}, ReferenceView::Front),
            "edge-on");
        checkRefused(*doc,
                     projectUvsFromView(doc->content(), std::vector<int>{}, ReferenceView::Top),
                     "select");
        checkRefused(*doc, moveUvs(doc->content(), std::vector<FaceCorner>{{99, 0}}, {1, 0}),
                     "select");
        checkRefused(*doc,
                     scaleUvs(doc->content(), std::vector<FaceCorner>{{0, 0}}, {std::nan(""), 1}),
                     "finite");
    }

    void moveScaleRotateTheSelectedCorners()
    {
        auto doc = documentWith(boxContent());
        const Mesh before = doc->mesh();
        const std::vector<FaceCorner> side = cornersOfFaces(doc->content(), std::vector<int>{0, 1});
        QCOMPARE(side.size(), size_t(6));
        checkEdit(*doc, moveUvs(doc->content(), side, {0.25, -0.5}));
        for (const FaceCorner &c : side)
            QCOMPARE(uvOf(doc->mesh(), c), uvOf(before, c) + OpenMesh::Vec2f(0.25f, -0.5f));
        QCOMPARE(uvOf(doc->mesh(), {2, 0}), uvOf(before, {2, 0}));

        // A side covers the whole image: scaled by ½ about its centre it covers the middle.
        checkEdit(*doc, moveUvs(doc->content(), side, {-0.25, 0.5}));
        checkEdit(*doc, scaleUvs(doc->content(), side, {0.5, 0.5}));
        for (const FaceCorner &c : side) {
            const OpenMesh::Vec2f t = uvOf(doc->mesh(), c), t0 = uvOf(before, c);
            QVERIFY((t - (t0 - OpenMesh::Vec2f(0.5f, 0.5f)) * 0.5f - OpenMesh::Vec2f(0.5f, 0.5f))
                        .norm() < 1e-6f);
        }
        // A quarter turn counter-clockwise on the image: the corner at the bottom left of the
        // image (u 0.25, t 0.75) goes to the bottom right (0.75, 0.75).
        checkEdit(*doc, rotateUvs(doc->content(), side, M_PI / 2.0));
        bool sawBottomLeft = false;
        for (const FaceCorner &c : side) {
            const OpenMesh::Vec2f t0 = uvOf(before, c);
            if (t0 == OpenMesh::Vec2f(0, 1)) {
                sawBottomLeft = true;
                QVERIFY((uvOf(doc->mesh(), c) - OpenMesh::Vec2f(0.75f, 0.75f)).norm() < 1e-6f);
            }
        }
        QVERIFY(sawBottomLeft);
        QVERIFY(!moveUvs(doc->content(), side, {0, 0}).changes());
    }
};

QTEST_MAIN(TestUvOperations)
#include "tst_uvoperations.moc"
