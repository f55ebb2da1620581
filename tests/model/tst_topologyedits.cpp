// Weld Together, Unweld, Turn Edge and Subdivide (issue 9 §2 "Edits"), the last two through
// OpenMesh's flip and split operations. Checked with OpenMesh's topology queries, areas and UVs
// that must not change, and the exact undo / MS3D round-trip rules of every operation.
#include "modellingtestsupport.h"

#include "model/modelling/meshcreation.h"
#include "model/modelling/primitives.h"
#include "model/modelling/topologyedits.h"
#include "model/modelling/weldoperations.h"

#include <cmath>
#include <set>

using namespace marionette;
using namespace marionette::testing;

namespace {

DocumentContent contentOf(MeshEditResult result)
{
    DocumentContent c;
    c.mesh = result.part->mesh;
    c.groups = result.part->groups;
    c.materials = result.part->materials;
    return canonical(c);
}

/// Two triangles side by side that do not share their edge: vertices 1/3 and 2/4 coincide.
/// Vertex 0 is weighted to joint 1, 5 to joint 2.
DocumentContent twoTriangles()
{
    DocumentContent c;
    std::vector<RigJoint> joints(2);
    joints[0].id = JointId{1};
    joints[0].name = QStringLiteral("a");
    joints[1].id = JointId{2};
    joints[1].name = QStringLiteral("b");
    joints[1].parent = JointId{1};
    QString error;
    c.rig.setJoints(joints, &error);
    MeshBuilder b;
    for (const OpenMesh::Vec3f &p :
         {OpenMesh::Vec3f(0, 0, 0), OpenMesh::Vec3f(1, 0, 0), OpenMesh::Vec3f(0, 1, 0),
          OpenMesh::Vec3f(1, 0, 0), OpenMesh::Vec3f(0, 1, 0), OpenMesh::Vec3f(1, 1, 0)})
        b.addVertex(p);
    b.addTriangle(0, 1, 2);
    b.addTriangle(3, 5, 4);
    c.mesh = b.finish();
    auto weights = meshprops::weights(c.mesh);
    weights[0] = SkinInfluences::single(JointId{1});
    weights[1] = SkinInfluences::single(JointId{1});
    weights[3] = SkinInfluences::single(JointId{2});
    weights[5] = SkinInfluences::single(JointId{2});
    c.groups.push_back({QStringLiteral("quad"), 0, -1, QString(), {}});
    return canonical(c);
}

PrimitivePlacement at(const Eigen::Vector3d &centre, const Eigen::Vector3d &size)
{
    PrimitivePlacement p;
    p.centre = centre;
    p.size = size;
    return p;
}

double area(const Mesh &mesh)
{
    double total = 0.0;
    for (auto f : mesh.faces()) {
        Eigen::Vector3d p[3];
        int k = 0;
        for (auto v : mesh.fv_range(f))
            p[k++] = point(mesh, v.idx());
        total += 0.5 * (p[1] - p[0]).cross(p[2] - p[0]).norm();
    }
    return total;
}

int boundaryHalfedges(const Mesh &mesh)
{
    int n = 0;
    for (auto h : mesh.halfedges())
        n += mesh.is_boundary(h);
    return n;
}

int eulerCharacteristic(const Mesh &mesh)
{
    return int(mesh.n_vertices()) - int(mesh.n_edges()) + int(mesh.n_faces());
}

/// Each face's vertex set, for comparing triangulations.
std::multiset<std::set<int>> triangleSets(const Mesh &mesh)
{
    std::multiset<std::set<int>> out;
    for (auto f : mesh.faces()) {
        std::set<int> s;
        for (auto v : mesh.fv_range(f))
            s.insert(v.idx());
        out.insert(s);
    }
    return out;
}

} // namespace

class TestTopologyEdits : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void weldJoinsTwoTrianglesIntoAQuad()
    {
        auto doc = documentWith(twoTriangles());
        QCOMPARE(boundaryHalfedges(doc->mesh()), 6);
        checkEdit(*doc, weldVertices(doc->content(), std::vector<int>{1, 3}));
        MeshEditResult second = weldVertices(doc->content(), std::vector<int>{2, 3});
        QCOMPARE(second.vertices, std::vector<int>{2});
        checkEdit(*doc, std::move(second));
        const Mesh &mesh = doc->mesh();
        QCOMPARE(mesh.n_vertices(), size_t(4));
        QCOMPARE(mesh.n_faces(), size_t(2));
        QVERIFY(isManifold(mesh));
        QCOMPARE(boundaryHalfedges(mesh), 4); // one interior edge now
        // The welded vertices carry both sides' weights, half each.
        const SkinInfluences w = meshprops::weights(mesh)[1];
        QCOMPARE(w.weightOf(JointId{1}), 0.5f);
        QCOMPARE(w.weightOf(JointId{2}), 0.5f);
        QCOMPARE(meshprops::weights(mesh)[2].weightOf(JointId{2}), 0.0f); // both unskinned → none
        QCOMPARE(point(mesh, 1), Eigen::Vector3d(1, 0, 0));
    }

    void weldThatCollapsesTrianglesIsRefusedUnlessAsked()
    {
        auto doc = documentWith(twoTriangles());
        checkRefused(*doc, weldVertices(doc->content(), std::vector<int>{0, 1}), "collapse");
        checkRefused(*doc, weldVertices(doc->content(), std::vector<int>{0}), "two");
        WeldOptions remove;
        remove.removeCollapsedTriangles = true;
        MeshEditResult result = weldVertices(doc->content(), std::vector<int>{0, 1}, remove);
        QVERIFY(!result.note.isEmpty());
        checkEdit(*doc, std::move(result));
        QCOMPARE(doc->mesh().n_faces(), size_t(1));
        QCOMPARE(meshprops::sourceVertexCount(doc->mesh()), 5);
    }

    void weldMakingALineIsRefused()
    {
        // Welded with a vertex at (1, 1), vertex 0 moves onto the line 1-2: its triangle flattens.
        auto doc = documentWith(twoTriangles());
        checkEdit(*doc, addVertex(doc->content(), {1, 1, 0})); // the mean of it and 0 lies on 1-2
        checkRefused(*doc, weldVertices(doc->content(), std::vector<int>{0, 6}), "line");
    }

    void unweldThenWeldGivesTheBoxBack()
    {
        DocumentContent empty;
        auto doc = documentWith(contentOf(addBox(empty, {}, {})));
        const QByteArray original = doc->fingerprint();
        int faces0 = 0;
        for (auto f : doc->mesh().vf_range(OpenMesh::VertexHandle(0)))
            faces0 += f.is_valid();
        MeshEditResult result = unweldVertices(doc->content(), std::vector<int>{0});
        QCOMPARE(int(result.vertices.size()), faces0);
        const std::vector<int> copies = result.vertices;
        checkEdit(*doc, std::move(result));
        QCOMPARE(int(doc->mesh().n_vertices()), 8 + faces0 - 1);
        QCOMPARE(doc->mesh().n_faces(), size_t(12));
        QVERIFY(!isClosed(doc->mesh()));
        for (int v : copies)
            QCOMPARE(point(doc->mesh(), v), point(doc->mesh(), 0));
        checkEdit(*doc, weldVertices(doc->content(), copies));
        QCOMPARE(firstDifference(doc->fingerprint(), original), QByteArray("equal"));
        // A vertex in one triangle only: nothing to do.
        auto single = documentWith(twoTriangles());
        QVERIFY(!unweldVertices(single->content(), std::vector<int>{0}).changes());
        checkRefused(*single, unweldVertices(single->content(), std::vector<int>{}), "select");
    }

    void turnEdgeFlipsTheDiagonal()
    {
        DocumentContent empty;
        PlaneParameters plane; // one cell: two triangles
        auto doc = documentWith(contentOf(addPlane(empty, plane, at({0, 0, 0}, {2, 2, 0}))));
        const Mesh before = doc->mesh();
        auto diagonal = [](const Mesh &mesh) {
            std::set<int> a, b, common;
            for (auto v : mesh.fv_range(OpenMesh::FaceHandle(0)))
                a.insert(v.idx());
            for (auto v : mesh.fv_range(OpenMesh::FaceHandle(1)))
                b.insert(v.idx());
            std::set_intersection(a.begin(), a.end(), b.begin(), b.end(),
                                  std::inserter(common, common.begin()));
            return common;
        };
        const std::set<int> old = diagonal(before);
        QCOMPARE(old.size(), size_t(2));
        checkEdit(*doc, turnEdge(doc->content(), 0, 1));
        const Mesh &after = doc->mesh();
        const std::set<int> turned = diagonal(after);
        QCOMPARE(turned.size(), size_t(2));
        std::set<int> both;
        std::set_union(old.begin(), old.end(), turned.begin(), turned.end(),
                       std::inserter(both, both.begin()));
        QCOMPARE(both.size(), size_t(4)); // the other two corners
        QCOMPARE(area(after), area(before));
        // Corner UVs stay with their vertices (the plane's UVs follow the position).
        for (auto f : after.faces())
            for (auto h : after.fh_range(f)) {
                const Eigen::Vector3d p = point(after, after.to_vertex_handle(h).idx());
                const auto t = after.texcoord2D(h);
                QCOMPARE(t[0], float(p.x() / 2.0 + 0.5));
                QCOMPARE(t[1], float(0.5 - p.y() / 2.0));
                QVERIFY(after.normal(h)[2] > 0.99f);
            }
        checkEdit(*doc, turnEdge(doc->content(), 1, 0));
        QVERIFY(triangleSets(doc->mesh()) == triangleSets(before));
    }

    void impossibleTurnsAreRefused()
    {
        DocumentContent empty;
        // A tetrahedron: every other diagonal is already an edge.
        MeshBuilder b;
        b.addVertex({0, 0, 0});
        b.addVertex({1, 0, 0});
        b.addVertex({0, 1, 0});
        b.addVertex({0, 0, 1});
        b.addTriangle(0, 2, 1);
        b.addTriangle(0, 1, 3);
        b.addTriangle(1, 2, 3);
        b.addTriangle(2, 0, 3);
        DocumentContent tetra;
        tetra.mesh = b.finish();
        auto doc = documentWith(canonical(tetra));
        checkRefused(*doc, turnEdge(doc->content(), 0, 1), "already an edge");
        checkRefused(*doc, turnEdge(doc->content(), 0, 0), "select");
        checkRefused(*doc, turnEdge(doc->content(), 0, 9), "select");

        auto apart = documentWith(twoTriangles());
        checkRefused(*apart, turnEdge(apart->content(), 0, 1), "do not share");
        // The fixture's last triangle repeats face 0 on corner copies: a non-manifold spot.
        auto model = documentWith(modelContent());
        checkRefused(*model, turnEdge(model->content(), 0, int(model->mesh().n_faces()) - 1),
                     "non-manifold");

        // A dart: turning its edge would lay one triangle flat along the other diagonal.
        MeshBuilder d;
        d.addVertex({0, 0, 0});
        d.addVertex({1, 0, 0});
        d.addVertex({2, 0, 0});
        d.addVertex({1, 1, 0});
        d.addTriangle(0, 1, 3);
        d.addTriangle(1, 2, 3);
        DocumentContent dart;
        dart.mesh = d.finish();
        auto flat = documentWith(canonical(dart));
        checkRefused(*flat, turnEdge(flat->content(), 0, 1), "collapse");
    }

    void subdivideAPlaneInFours()
    {
        DocumentContent empty;
        PlaneParameters plane;
        auto doc = documentWith(contentOf(addPlane(empty, plane, at({0, 0, 0}, {2, 2, 0}))));
        const double before = area(doc->mesh());
        MeshEditResult all = subdivideFaces(doc->content(), std::vector<int>{0, 1});
        QCOMPARE(all.faces.size(), size_t(8));
        QCOMPARE(all.vertices.size(), size_t(5));
        checkEdit(*doc, std::move(all));
        const Mesh &mesh = doc->mesh();
        QCOMPARE(mesh.n_vertices(), size_t(9));
        QCOMPARE(mesh.n_faces(), size_t(8));
        QVERIFY(isManifold(mesh));
        QCOMPARE(eulerCharacteristic(mesh), 1);
        QVERIFY(std::abs(area(mesh) - before) < 1e-6);
        // No sliver: each new triangle is a quarter of an old one.
        for (auto f : mesh.faces()) {
            Eigen::Vector3d p[3];
            int k = 0;
            for (auto v : mesh.fv_range(f))
                p[k++] = point(mesh, v.idx());
            QVERIFY(std::abs(0.5 * (p[1] - p[0]).cross(p[2] - p[0]).norm() - before / 8.0) < 1e-6);
        }
        for (auto f : mesh.faces())
            for (auto h : mesh.fh_range(f)) {
                const Eigen::Vector3d p = point(mesh, mesh.to_vertex_handle(h).idx());
                const auto t = mesh.texcoord2D(h);
                QCOMPARE(t[0], float(p.x() / 2.0 + 0.5));
                QCOMPARE(t[1], float(0.5 - p.y() / 2.0));
            }
    }

    void subdivideOneFaceLeavesNoCrack()
    {
        DocumentContent empty;
        PlaneParameters plane;
        auto doc = documentWith(contentOf(addPlane(empty, plane, at({0, 0, 0}, {2, 2, 0}))));
        checkEdit(*doc, subdivideFaces(doc->content(), std::vector<int>{0}));
        const Mesh &mesh = doc->mesh();
        QCOMPARE(mesh.n_vertices(), size_t(7));
        QCOMPARE(mesh.n_faces(), size_t(6)); // four from the face, two from its neighbour
        QVERIFY(isManifold(mesh));
        QCOMPARE(eulerCharacteristic(mesh), 1);
        QCOMPARE(boundaryHalfedges(mesh), 6); // the outline: 4 edges, two of them halved
    }

    void subdivideASphereAndABox()
    {
        DocumentContent empty;
        auto doc = documentWith(contentOf(addSphere(empty, {}, at({0, 0, 0}, {1, 1, 1}))));
        std::vector<int> all(120);
        std::iota(all.begin(), all.end(), 0);
        checkEdit(*doc, subdivideFaces(doc->content(), all));
        const Mesh &mesh = doc->mesh();
        QCOMPARE(mesh.n_faces(), size_t(480));
        QCOMPARE(mesh.n_vertices(), size_t(62 + 180));
        QVERIFY(isManifold(mesh));
        QVERIFY(isClosed(mesh));
        QCOMPARE(eulerCharacteristic(mesh), 2);
        for (auto f : mesh.faces())
            for (auto h : mesh.fh_range(f)) {
                const auto n = mesh.normal(h);
                QVERIFY(std::abs(n.norm() - 1.0f) < 1e-5f);
                QVERIFY(Eigen::Vector3d(n[0], n[1], n[2])
                            .dot(point(mesh, mesh.to_vertex_handle(h).idx())) > 0.0);
            }

        auto box = documentWith(contentOf(addBox(empty, {}, {})));
        MeshEditResult centre =
            subdivideFaces(box->content(), std::vector<int>{4, 5}, SubdivideMode::Centre);
        QCOMPARE(centre.faces.size(), size_t(6));
        checkEdit(*box, std::move(centre));
        QCOMPARE(box->mesh().n_faces(), size_t(16));
        QCOMPARE(box->mesh().n_vertices(), size_t(10));
        QVERIFY(isClosed(box->mesh()));
        QCOMPARE(enclosedVolume(box->mesh()), 1.0);
        checkRefused(*box, subdivideFaces(box->content(), std::vector<int>{}), "select");
    }

    void subdivideAMeshBuiltWithoutMeshBuilder()
    {
        // Straight from OpenMesh's add_face: no source-vertex map on the mesh at all.
        DocumentContent c;
        Mesh &mesh = c.mesh;
        std::vector<Mesh::VertexHandle> v;
        for (const OpenMesh::Vec3f &p : {OpenMesh::Vec3f(0, 0, 0), OpenMesh::Vec3f(1, 0, 0),
                                         OpenMesh::Vec3f(1, 1, 0), OpenMesh::Vec3f(0, 1, 0)})
            v.push_back(mesh.add_vertex(p));
        mesh.add_face(v[0], v[1], v[2]);
        mesh.add_face(v[0], v[2], v[3]);
        for (auto h : mesh.halfedges()) { // add_face leaves corner data unset
            mesh.set_normal(h, OpenMesh::Vec3f(0, 0, 1));
            mesh.set_texcoord2D(h, OpenMesh::Vec2f(0, 0));
        }
        QVERIFY(meshprops::sourceVertex(std::as_const(mesh)).empty());
        c.groups.push_back({QStringLiteral("quad"), 0, -1, QString(), {}});
        auto doc = documentWith(c);
        checkEdit(*doc, subdivideFaces(doc->content(), std::vector<int>{0, 1}));
        QCOMPARE(doc->mesh().n_vertices(), size_t(9));
        QCOMPARE(doc->mesh().n_faces(), size_t(8));
        QVERIFY(isManifold(doc->mesh()));
    }

    void subdivideBlendsTheWeights()
    {
        auto doc = documentWith(modelContent());
        const Mesh before = doc->mesh();
        const int oldCount = meshprops::sourceVertexCount(before);
        MeshEditResult result = subdivideFaces(doc->content(), std::vector<int>{30});
        checkEdit(*doc, std::move(result));
        // Each new vertex is the midpoint of two old ones and has their mean weights.
        const Mesh &mesh = doc->mesh();
        int checked = 0;
        for (int v = oldCount; v < meshprops::sourceVertexCount(mesh); ++v) {
            for (int a = 0; a < oldCount; ++a)
                for (int b = a + 1; b < oldCount; ++b) {
                    const OpenMesh::Vec3f mid = (before.point(OpenMesh::VertexHandle(a)) +
                                                 before.point(OpenMesh::VertexHandle(b))) /
                                                2.0f;
                    if (mid != mesh.point(OpenMesh::VertexHandle(v)))
                        continue;
                    const SkinInfluences wa = meshprops::weights(before)[a];
                    const SkinInfluences wb = meshprops::weights(before)[b];
                    std::vector<std::pair<JointId, float>> pairs;
                    for (int k = 0; k < wa.count(); ++k)
                        pairs.emplace_back(wa.joints[k], wa.weights[k] / 2.0f);
                    for (int k = 0; k < wb.count(); ++k)
                        pairs.emplace_back(wb.joints[k], wb.weights[k] / 2.0f);
                    QVERIFY(meshprops::weights(mesh)[v] ==
                            SkinInfluences::fromPairs(pairs).quantisedToPercent());
                    ++checked;
                }
        }
        QCOMPARE(checked, 3); // the face's three edge midpoints
    }
};

QTEST_MAIN(TestTopologyEdits)
#include "tst_topologyedits.moc"
