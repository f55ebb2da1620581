// Face edits (issue 9 §2 "Edits"): extrude, duplicate, delete faces and vertices, reverse
// winding, smoothing groups and Smooth All. Topology through OpenMesh's queries and the enclosed
// volume (an extruded box grows by exactly what was added); every edit one undo step restoring
// the exact fingerprint, every result an exact MS3D round trip.
#include "modellingtestsupport.h"

#include "model/modelling/meshedits.h"
#include "model/modelling/primitives.h"

#include <cmath>

using namespace marionette;
using namespace marionette::testing;

namespace {

/// A unit box centred on the origin, as a file would give it.
DocumentContent boxContent()
{
    DocumentContent empty;
    MeshEditResult box = addBox(empty, {}, {});
    DocumentContent c;
    c.mesh = box.part->mesh;
    c.groups = box.part->groups;
    c.materials = box.part->materials;
    return canonical(c);
}

Eigen::Vector3d faceNormal(const Mesh &mesh, OpenMesh::FaceHandle f)
{
    const auto n = mesh.calc_face_normal(f);
    return {n[0], n[1], n[2]};
}

/// Faces whose normal is (close to) `direction`.
std::vector<int> facesFacing(const Mesh &mesh, const Eigen::Vector3d &direction)
{
    std::vector<int> out;
    for (auto f : mesh.faces()) {
        if (faceNormal(mesh, f).dot(direction) > 0.999)
            out.push_back(f.idx());
    }
    return out;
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

} // namespace

class TestMeshEdits : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void extrudeTheTopOfABox()
    {
        auto doc = documentWith(boxContent());
        QCOMPARE(enclosedVolume(doc->mesh()), 1.0);
        const std::vector<int> top = facesFacing(doc->mesh(), Eigen::Vector3d::UnitY());
        QCOMPARE(top.size(), size_t(2));
        ExtrudeOptions along;
        along.distance = 0.5;
        MeshEditResult result = extrudeFaces(doc->content(), top, along);
        QCOMPARE(result.faces, top); // the top stays selected, now half a unit higher
        QCOMPARE(result.vertices.size(), size_t(4));
        checkEdit(*doc, std::move(result));
        const Mesh &mesh = doc->mesh();
        QCOMPARE(mesh.n_vertices(), size_t(12));
        QCOMPARE(mesh.n_faces(), size_t(12 + 4 * 2));
        QVERIFY(isManifold(mesh));
        QVERIFY(isClosed(mesh));
        QCOMPARE(eulerCharacteristic(mesh), 2);
        QCOMPARE(enclosedVolume(mesh), 1.5);
        for (int f : top)
            for (auto v : mesh.fv_range(OpenMesh::FaceHandle(f)))
                QCOMPARE(point(mesh, v.idx()).y(), 1.0);
        // The new walls face outwards.
        for (int f = 12; f < 20; ++f) {
            const Eigen::Vector3d n = faceNormal(mesh, OpenMesh::FaceHandle(f));
            Eigen::Vector3d centre = Eigen::Vector3d::Zero();
            for (auto v : mesh.fv_range(OpenMesh::FaceHandle(f)))
                centre += point(mesh, v.idx()) / 3.0;
            QVERIFY(n.dot(Eigen::Vector3d(centre.x(), 0, centre.z())) > 0.0);
        }
    }

    void extrudeAlongADirectionAndTwoSides()
    {
        auto doc = documentWith(boxContent());
        const std::vector<int> front = facesFacing(doc->mesh(), Eigen::Vector3d::UnitZ());
        ExtrudeOptions view;
        view.mode = ExtrudeDirection::Fixed;
        view.direction = {0, 0, 2}; // the front camera looks along −Z: towards it
        view.distance = 0.25;
        checkEdit(*doc, extrudeFaces(doc->content(), front, view));
        QCOMPARE(enclosedVolume(doc->mesh()), 1.25);

        // Two adjoining sides: their shared edge is inside the selection and gets no wall.
        auto second = documentWith(boxContent());
        std::vector<int> two = facesFacing(second->mesh(), Eigen::Vector3d::UnitX());
        const std::vector<int> up = facesFacing(second->mesh(), Eigen::Vector3d::UnitY());
        two.insert(two.end(), up.begin(), up.end());
        checkEdit(*second, extrudeFaces(second->content(), two, ExtrudeOptions{}));
        QCOMPARE(second->mesh().n_vertices(), size_t(8 + 6));
        QCOMPARE(second->mesh().n_faces(), size_t(12 + 6 * 2));
        QVERIFY(isManifold(second->mesh()));
        QVERIFY(isClosed(second->mesh()));
        QVERIFY(enclosedVolume(second->mesh()) > 1.0);
    }

    void extrudeKeepsWeightsOnTheCopies()
    {
        auto doc = documentWith(modelContent());
        const Mesh before = doc->mesh();
        const auto group = meshprops::faceGroup(before);
        std::vector<int> torso;
        for (int f = 0; f < int(before.n_faces()); ++f) {
            if (group[f] == 1)
                torso.push_back(f);
        }
        ExtrudeOptions out;
        out.mode = ExtrudeDirection::Fixed;
        out.direction = {1, 0, 0};
        out.distance = 0.05;
        MeshEditResult result = extrudeFaces(doc->content(), torso, out);
        const std::vector<int> copies = result.vertices;
        checkEdit(*doc, std::move(result));
        // Every copy sits 0.05 along X from the vertex it left, with that vertex's weights.
        const auto weights = meshprops::weights(doc->mesh());
        const int oldCount = meshprops::sourceVertexCount(before);
        int checked = 0;
        for (int v : copies) {
            if (v < oldCount)
                continue;
            const OpenMesh::Vec3f p = doc->mesh().point(OpenMesh::VertexHandle(v));
            int from = -1;
            for (int w = 0; w < oldCount && from < 0; ++w) {
                if (before.point(OpenMesh::VertexHandle(w)) + OpenMesh::Vec3f(0.05f, 0, 0) == p)
                    from = w;
            }
            QVERIFY(from >= 0);
            QVERIFY(weights[v] == meshprops::weights(before)[from]);
            QVERIFY(!weights[v].isEmpty());
            ++checked;
        }
        QVERIFY(checked > 0);
    }

    void badExtrusionsAreRefused()
    {
        auto doc = documentWith(boxContent());
        const std::vector<int> top = facesFacing(doc->mesh(), Eigen::Vector3d::UnitY());
        checkRefused(*doc, extrudeFaces(doc->content(), std::vector<int>{}), "select");
        checkRefused(*doc, extrudeFaces(doc->content(), std::vector<int>{99}), "select");
        ExtrudeOptions zero;
        zero.distance = 0.0;
        checkRefused(*doc, extrudeFaces(doc->content(), top, zero), "zero");
        ExtrudeOptions nan;
        nan.distance = std::nan("");
        checkRefused(*doc, extrudeFaces(doc->content(), top, nan), "zero");
        ExtrudeOptions sideways;
        sideways.mode = ExtrudeDirection::Fixed;
        sideways.direction = {1, 0, 0}; // in the plane of the top: walls collapse
        checkRefused(*doc, extrudeFaces(doc->content(), top, sideways), "collapse");
        sideways.direction = {0, 0, 0};
        checkRefused(*doc, extrudeFaces(doc->content(), top, sideways), "direction");
        // A two-sided triangle (the same corners both ways): its normals cancel out.
        DocumentContent pillow;
        MeshBuilder builder;
        builder.addVertex({0, 0, 0});
        builder.addVertex({1, 0, 0});
        builder.addVertex({0, 1, 0});
        builder.addTriangle(0, 1, 2);
        builder.addTriangle(0, 2, 1);
        pillow.mesh = builder.finish();
        pillow.groups.push_back({QStringLiteral("pillow"), 0, -1, QString(), {}});
        auto twoSided = documentWith(canonical(pillow));
        checkRefused(*twoSided, extrudeFaces(twoSided->content(), std::vector<int>{0, 1}),
                     "opposite directions");
        std::vector<int> all(12);
        std::iota(all.begin(), all.end(), 0);
        // The whole box inflates (no border, every vertex moves): allowed.
        checkEdit(*doc, extrudeFaces(doc->content(), all, ExtrudeOptions{}));
        QCOMPARE(doc->mesh().n_faces(), size_t(12));
    }

    void duplicateAndDelete()
    {
        auto doc = documentWith(boxContent());
        const std::vector<int> top = facesFacing(doc->mesh(), Eigen::Vector3d::UnitY());
        MeshEditResult copy = duplicateFaces(doc->content(), top, {0, 2, 0});
        QCOMPARE(copy.faces, (std::vector<int>{12, 13}));
        checkEdit(*doc, std::move(copy));
        QCOMPARE(doc->mesh().n_vertices(), size_t(12));
        QCOMPARE(doc->mesh().n_faces(), size_t(14));
        for (int f : {12, 13})
            for (auto v : doc->mesh().fv_range(OpenMesh::FaceHandle(f)))
                QCOMPARE(point(doc->mesh(), v.idx()).y(), 2.5);
        QCOMPARE(meshprops::faceGroup(doc->mesh())[12], meshprops::faceGroup(doc->mesh())[top[0]]);

        // Deleting the copies takes their vertices along; deleting the top leaves a hole.
        checkEdit(*doc, deleteFaces(doc->content(), std::vector<int>{12, 13}));
        QCOMPARE(doc->mesh().n_vertices(), size_t(8));
        QCOMPARE(doc->mesh().n_faces(), size_t(12));
        checkEdit(*doc, deleteFaces(doc->content(), top));
        QCOMPARE(doc->mesh().n_vertices(), size_t(8));
        QCOMPARE(doc->mesh().n_faces(), size_t(10));
        QCOMPARE(boundaryHalfedges(doc->mesh()), 4);
        checkRefused(*doc, deleteFaces(doc->content(), std::vector<int>{}), "select");
    }

    void deleteVerticesTakesTheirFaces()
    {
        auto doc = documentWith(boxContent());
        int using0 = 0;
        for (auto f : doc->mesh().vf_range(OpenMesh::VertexHandle(0)))
            using0 += f.is_valid();
        checkEdit(*doc, deleteVertices(doc->content(), std::vector<int>{0}));
        QCOMPARE(doc->mesh().n_vertices(), size_t(7));
        QCOMPARE(int(doc->mesh().n_faces()), 12 - using0);
        checkRefused(*doc, deleteVertices(doc->content(), std::vector<int>{-4}), "select");
        // Every vertex: an empty mesh whose groups stay (and still save).
        std::vector<int> all(7);
        std::iota(all.begin(), all.end(), 0);
        checkEdit(*doc, deleteVertices(doc->content(), all));
        QCOMPARE(doc->mesh().n_faces(), size_t(0));
        QCOMPARE(doc->content().groups.size(), size_t(1));
    }

    void reverseWindingTwiceIsTheOriginal()
    {
        auto doc = documentWith(boxContent());
        const QByteArray original = doc->fingerprint();
        std::vector<int> all(12);
        std::iota(all.begin(), all.end(), 0);
        checkEdit(*doc, reverseWinding(doc->content(), all));
        QCOMPARE(enclosedVolume(doc->mesh()), -1.0);
        for (auto f : doc->mesh().faces())
            for (auto h : doc->mesh().fh_range(f)) {
                const auto n = doc->mesh().normal(h);
                QVERIFY(Eigen::Vector3d(n[0], n[1], n[2])
                            .dot(point(doc->mesh(), doc->mesh().to_vertex_handle(h).idx())) < 0);
            }
        checkEdit(*doc, reverseWinding(doc->content(), all));
        QCOMPARE(firstDifference(doc->fingerprint(), original), QByteArray("equal"));
        checkRefused(*doc, reverseWinding(doc->content(), std::vector<int>{}), "select");
    }

    void smoothingGroups()
    {
        auto doc = documentWith(boxContent());
        std::vector<int> all(12);
        std::iota(all.begin(), all.end(), 0);
        // One smoothing group: corners are no longer their faces' normals, and still point out.
        checkEdit(*doc, setSmoothingGroup(doc->content(), all, 1));
        int smooth = 0;
        for (auto f : doc->mesh().faces()) {
            const Eigen::Vector3d n = faceNormal(doc->mesh(), f);
            for (auto h : doc->mesh().fh_range(f)) {
                const auto c = doc->mesh().normal(h);
                const Eigen::Vector3d corner(c[0], c[1], c[2]);
                QVERIFY(std::abs(corner.norm() - 1.0) < 1e-6);
                QVERIFY(corner.dot(point(doc->mesh(), doc->mesh().to_vertex_handle(h).idx())) > 0);
                smooth += (corner - n).norm() > 1e-3;
            }
        }
        QCOMPARE(smooth, 36);
        // Group 0 is flat.
        checkEdit(*doc, setSmoothingGroup(doc->content(), all, 0));
        for (auto f : doc->mesh().faces()) {
            const Eigen::Vector3d n = faceNormal(doc->mesh(), f);
            for (auto h : doc->mesh().fh_range(f)) {
                const auto c = doc->mesh().normal(h);
                QVERIFY((Eigen::Vector3d(c[0], c[1], c[2]) - n).norm() < 1e-6);
            }
        }
        checkRefused(*doc, setSmoothingGroup(doc->content(), all, 33), "1 to 32");
        checkRefused(*doc, setSmoothingGroup(doc->content(), all, -1), "1 to 32");
        checkRefused(*doc, setSmoothingGroup(doc->content(), std::vector<int>{}, 2), "select");
    }

    void smoothAllMatchesOpenMeshVertexNormals()
    {
        // A tube in one smoothing group without corner copies: Smooth All must give every
        // corner OpenMesh's own vertex normal (the normalised sum of the face normals).
        DocumentContent tube = testmeshes::riggedBody(10, 6, false);
        for (SkinInfluences &w : meshprops::weights(tube.mesh))
            w = w.quantisedToPercent();
        for (int &g : meshprops::faceGroup(tube.mesh))
            g = 0;
        auto doc = documentWith(canonical(tube));
        MeshEditResult result = smoothAll(doc->content());
        QVERIFY2(result.geometry && !result.part, "normals only: a geometry patch");
        checkEdit(*doc, std::move(result));
        Mesh reference = doc->mesh();
        reference.update_face_normals();
        reference.update_vertex_normals();
        for (auto f : reference.faces())
            for (auto h : reference.fh_range(f)) {
                const auto a = doc->mesh().normal(h);
                const auto b = reference.normal(reference.to_vertex_handle(h));
                QVERIFY((a - b).norm() < 1e-6f);
            }
        // Again: nothing left to change.
        QVERIFY(!smoothAll(doc->content()).changes());
        checkRefused(*doc, smoothAll(DocumentContent{}), "no faces");
    }
};

QTEST_MAIN(TestMeshEdits)
#include "tst_meshedits.moc"
