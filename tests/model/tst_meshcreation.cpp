// Creating geometry (issue 9 §2): the Vertex and Face tools and the primitives (sphere,
// geosphere, box, cylinder, plane) with their parameter ranges. Topology is checked with
// OpenMesh's own queries (manifold, closed, Euler characteristic) and the enclosed volume; each
// creation is one undo step and survives an MS3D round trip exactly.
#include "modellingtestsupport.h"

#include "model/modelling/meshcreation.h"
#include "model/modelling/primitives.h"

#include <cmath>

using namespace marionette;
using namespace marionette::testing;

namespace {

/// V − E + F of the mesh (2 for a closed surface of genus 0).
int eulerCharacteristic(const Mesh &mesh)
{
    return int(mesh.n_vertices()) - int(mesh.n_edges()) + int(mesh.n_faces());
}

Eigen::Vector3d cornerNormal(const Mesh &mesh, OpenMesh::HalfedgeHandle h)
{
    const auto n = mesh.normal(h);
    return {n[0], n[1], n[2]};
}

/// Every corner normal of the mesh points away from `centre` (a convex closed primitive).
bool normalsPointOut(const Mesh &mesh, const Eigen::Vector3d &centre)
{
    for (auto f : mesh.faces()) {
        for (auto h : mesh.fh_range(f)) {
            const Eigen::Vector3d p = point(mesh, mesh.to_vertex_handle(h).idx());
            if (cornerNormal(mesh, h).dot(p - centre) <= 0.0)
                return false;
        }
    }
    return true;
}

bool uvsInUnitSquare(const Mesh &mesh, double slack = 0.0)
{
    for (auto f : mesh.faces()) {
        for (auto h : mesh.fh_range(f)) {
            const auto t = mesh.texcoord2D(h);
            if (t[0] < -slack || t[0] > 1.0 + slack || t[1] < -slack || t[1] > 1.0 + slack)
                return false;
        }
    }
    return true;
}

PrimitivePlacement placed(const Eigen::Vector3d &centre, const Eigen::Vector3d &size,
                          int group = -1)
{
    PrimitivePlacement p;
    p.centre = centre;
    p.size = size;
    p.group = group;
    return p;
}

} // namespace

class TestMeshCreation : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void addVertexPutsOneUnskinnedVertex()
    {
        auto doc = documentWith(modelContent());
        const int before = meshprops::sourceVertexCount(doc->mesh());
        MeshEditResult result = addVertex(doc->content(), {0.25, 1.5, -0.125});
        QCOMPARE(result.vertices, std::vector<int>{before});
        checkEdit(*doc, std::move(result));
        QCOMPARE(meshprops::sourceVertexCount(doc->mesh()), before + 1);
        QCOMPARE(point(doc->mesh(), before), Eigen::Vector3d(0.25, 1.5, -0.125));
        QVERIFY(meshprops::weights(doc->mesh())[before].isEmpty());
        checkRefused(*doc, addVertex(doc->content(), {0, std::nan(""), 0}), "finite");
    }

    void addTriangleFacesTheView()
    {
        DocumentContent empty;
        auto doc = documentWith(empty);
        for (const Eigen::Vector3d &p : {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0),
                                         Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(1, 1, 0)})
            checkEdit(*doc, addVertex(doc->content(), p));
        // The front camera looks along −Z: the triangle must face +Z whatever the click order.
        const Eigen::Vector3d front(0, 0, -1);
        MeshEditResult result = addTriangle(doc->content(), {0, 2, 1}, front);
        QCOMPARE(result.faces, std::vector<int>{0});
        checkEdit(*doc, std::move(result));
        const Mesh &mesh = doc->mesh();
        QCOMPARE(mesh.n_faces(), size_t(1));
        mesh.calc_face_normal(OpenMesh::FaceHandle(0));
        const auto n = mesh.calc_face_normal(OpenMesh::FaceHandle(0));
        QVERIFY(n[2] > 0.99f);
        for (auto h : mesh.fh_range(OpenMesh::FaceHandle(0)))
            QVERIFY(cornerNormal(mesh, h).z() > 0.99);
        // A model without groups gets the placeholder group the MS3D writer would make; the
        // first triangle goes there.
        QCOMPARE(doc->content().groups.size(), size_t(1));
        QCOMPARE(doc->content().groups[0].name, QStringLiteral("mesh"));
        // Seen from behind (the camera looks along +Z), the next triangle is wound the other
        // way, and it joins its neighbour's group.
        checkEdit(*doc, addTriangle(doc->content(), {1, 2, 3}, -front));
        const auto m = doc->mesh().calc_face_normal(OpenMesh::FaceHandle(1));
        QVERIFY(m[2] < -0.99f);
        QCOMPARE(doc->content().groups.size(), size_t(1));
        QCOMPARE(meshprops::faceGroup(doc->mesh())[1], 0);
    }

    void badTrianglesAreRefused()
    {
        DocumentContent empty;
        auto doc = documentWith(empty);
        for (const Eigen::Vector3d &p : {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0),
                                         Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(2, 0, 0)})
            checkEdit(*doc, addVertex(doc->content(), p));
        const Eigen::Vector3d front(0, 0, -1);
        checkRefused(*doc, addTriangle(doc->content(), {0, 1, 1}, front), "three different");
        checkRefused(*doc, addTriangle(doc->content(), {0, 0, 0}, front), "three different");
        checkRefused(*doc, addTriangle(doc->content(), {0, 1, 7}, front), "existing");
        checkRefused(*doc, addTriangle(doc->content(), {0, 1, 3}, front), "line");
        checkRefused(*doc, addTriangle(doc->content(), {0, 1, 2}, {0, 1, 0}), "edge-on");
        checkRefused(*doc, addTriangle(doc->content(), {0, 1, 2}, {0, 0, 0}), "direction");
        checkRefused(*doc, addTriangle(doc->content(), {0, 1, 2}, front, 5), "group");
        checkEdit(*doc, addTriangle(doc->content(), {0, 1, 2}, front));
        checkRefused(*doc, addTriangle(doc->content(), {2, 0, 1}, -front), "already");
    }

    void thePapersSphere()
    {
        DocumentContent empty;
        auto doc = documentWith(empty);
        SphereParameters paper; // 12 × 6
        const Eigen::Vector3d centre(0.0, 1.0, 0.0);
        MeshEditResult result = addSphere(doc->content(), paper, placed(centre, {2, 2, 2}));
        QCOMPARE(result.vertices.size(), size_t(62));
        QCOMPARE(result.faces.size(), size_t(120));
        checkEdit(*doc, std::move(result));
        const Mesh &mesh = doc->mesh();
        QCOMPARE(mesh.n_vertices(), size_t(2 + 5 * 12));
        QCOMPARE(mesh.n_faces(), size_t(2 * 12 * 5));
        QVERIFY(isManifold(mesh));
        QVERIFY(isClosed(mesh));
        QCOMPARE(eulerCharacteristic(mesh), 2);
        // A polyhedron inside the unit sphere with its vertices on it.
        const double volume = enclosedVolume(mesh);
        QVERIFY2(volume > 0.7 * 4.0 / 3.0 * M_PI && volume < 4.0 / 3.0 * M_PI,
                 QByteArray::number(volume));
        for (auto v : mesh.vertices())
            QVERIFY(std::abs((point(mesh, v.idx()) - centre).norm() - 1.0) < 1e-6);
        QVERIFY(normalsPointOut(mesh, centre));
        QVERIFY(uvsInUnitSquare(mesh));
        QCOMPARE(doc->content().groups.size(), size_t(1));
        QCOMPARE(doc->content().groups[0].name, QStringLiteral("Sphere01"));
    }

    void geoSphereBoxCylinderPlane()
    {
        auto doc = documentWith(modelContent());
        const DocumentContent &c = doc->content();
        int vertices = meshprops::sourceVertexCount(c.mesh);
        int faces = int(c.mesh.n_faces());
        const size_t groups = c.groups.size();

        GeoSphereParameters geo;
        geo.subdivisions = 2;
        checkEdit(*doc, addGeoSphere(doc->content(), geo, placed({3, 0, 0}, {1, 1, 1})));
        vertices += 162;
        faces += 320;
        QCOMPARE(meshprops::sourceVertexCount(doc->mesh()), vertices);
        QCOMPARE(int(doc->mesh().n_faces()), faces);

        checkEdit(*doc, addBox(doc->content(), {}, placed({-3, 0, 0}, {1, 2, 3})));
        vertices += 8;
        faces += 12;
        QCOMPARE(int(doc->mesh().n_faces()), faces);

        CylinderParameters cylinder;
        cylinder.stacks = 2;
        checkEdit(*doc, addCylinder(doc->content(), cylinder, placed({0, 3, 0}, {1, 1, 1})));
        vertices += 3 * 12 + 2;
        faces += 2 * 12 * 2 + 2 * 12;
        QCOMPARE(meshprops::sourceVertexCount(doc->mesh()), vertices);
        QCOMPARE(int(doc->mesh().n_faces()), faces);

        PlaneParameters plane;
        plane.divisions = 4;
        plane.facing = ReferenceView::Side;
        // Into the existing group 1 ("torso"): no new group.
        checkEdit(*doc, addPlane(doc->content(), plane, placed({0, 0, 3}, {0, 2, 4}, 1)));
        QCOMPARE(int(doc->mesh().n_faces()), faces + 32);
        QCOMPARE(doc->content().groups.size(), groups + 3);
        QCOMPARE(doc->content().groups[groups].name, QStringLiteral("GeoSphere01"));
        QCOMPARE(doc->content().groups[groups + 1].name, QStringLiteral("Box01"));
        QCOMPARE(doc->content().groups[groups + 2].name, QStringLiteral("Cylinder01"));
    }

    void primitiveShapes_data()
    {
        QTest::addColumn<int>("kind");
        QTest::addColumn<int>("vertices");
        QTest::addColumn<int>("faces");
        QTest::addColumn<double>("volume");
        QTest::addColumn<double>("tolerance");
        const double size = 1.0 * 2.0 * 3.0;
        QTest::newRow("geosphere 3")
            << 0 << 642 << 1280 << 4.0 / 3.0 * M_PI * 0.5 * 1 * 1.5 << 0.02;
        QTest::newRow("box") << 1 << 8 << 12 << size << 1e-9;
        QTest::newRow("cylinder 24")
            << 2 << 3 * 24 + 2 << 4 * 24 + 2 * 24 << M_PI * 0.5 * 1.5 * 2.0 * 0.989 << 0.02;
    }

    void primitiveShapes()
    {
        QFETCH(int, kind);
        QFETCH(int, vertices);
        QFETCH(int, faces);
        QFETCH(double, volume);
        QFETCH(double, tolerance);
        DocumentContent empty;
        const PrimitivePlacement where = placed({1, 2, 3}, {1, 2, 3});
        MeshEditResult result;
        if (kind == 0)
            result = addGeoSphere(empty, GeoSphereParameters{3}, where);
        else if (kind == 1)
            result = addBox(empty, {}, where);
        else
            result = addCylinder(empty, CylinderParameters{24, 2, true}, where);
        auto doc = documentWith(empty);
        checkEdit(*doc, std::move(result));
        const Mesh &mesh = doc->mesh();
        QCOMPARE(int(mesh.n_vertices()), vertices);
        QCOMPARE(int(mesh.n_faces()), faces);
        QVERIFY(isManifold(mesh));
        QVERIFY(isClosed(mesh));
        QCOMPARE(eulerCharacteristic(mesh), 2);
        QVERIFY2(std::abs(enclosedVolume(mesh) - volume) <= tolerance * volume,
                 QByteArray::number(enclosedVolume(mesh)) + " vs " + QByteArray::number(volume));
        QVERIFY(normalsPointOut(mesh, {1, 2, 3}));
        QVERIFY(uvsInUnitSquare(mesh, kind == 0 ? 1.0 : 0.0)); // geosphere: u wraps past 1
        if (kind == 1) {
            // Flat sides: every corner normal is its triangle's normal.
            for (auto f : mesh.faces()) {
                const auto n = mesh.calc_face_normal(f);
                for (auto h : mesh.fh_range(f))
                    QVERIFY((cornerNormal(mesh, h) - Eigen::Vector3d(n[0], n[1], n[2])).norm() <
                            1e-6);
            }
        }
    }

    void openCylinderAndPlane()
    {
        DocumentContent empty;
        auto doc = documentWith(empty);
        checkEdit(*doc, addCylinder(doc->content(), CylinderParameters{8, 3, false},
                                    placed({0, 0, 0}, {1, 1, 1})));
        int boundary = 0;
        for (auto h : doc->mesh().halfedges())
            boundary += doc->mesh().is_boundary(h);
        QCOMPARE(boundary, 2 * 8);
        QCOMPARE(eulerCharacteristic(doc->mesh()), 0); // an open tube

        auto planeDoc = documentWith(empty);
        PlaneParameters top;
        top.divisions = 3;
        top.facing = ReferenceView::Top;
        checkEdit(*planeDoc, addPlane(planeDoc->content(), top, placed({0, 0.5, 0}, {2, 0, 2})));
        const Mesh &plane = planeDoc->mesh();
        QCOMPARE(plane.n_vertices(), size_t(16));
        QCOMPARE(plane.n_faces(), size_t(18));
        QVERIFY(isManifold(plane));
        QCOMPARE(eulerCharacteristic(plane), 1);
        for (auto f : plane.faces()) {
            QVERIFY(plane.calc_face_normal(f)[1] > 0.99f); // faces the top camera
            for (auto h : plane.fh_range(f))
                QVERIFY(cornerNormal(plane, h).y() > 0.99);
        }
        for (auto v : plane.vertices())
            QCOMPARE(float(point(plane, v.idx()).y()), 0.5f);
        QVERIFY(uvsInUnitSquare(plane));
    }

    void parametersOutOfRangeAreRefused()
    {
        auto doc = documentWith(modelContent());
        const DocumentContent &c = doc->content();
        const PrimitivePlacement ok = placed({0, 0, 0}, {1, 1, 1});
        checkRefused(*doc, addSphere(c, SphereParameters{2, 6}, ok), "slices");
        checkRefused(*doc, addSphere(c, SphereParameters{129, 6}, ok), "between 3 and 128");
        checkRefused(*doc, addSphere(c, SphereParameters{12, 1}, ok), "stacks");
        checkRefused(*doc, addGeoSphere(c, GeoSphereParameters{6}, ok), "subdivisions");
        checkRefused(*doc, addGeoSphere(c, GeoSphereParameters{-1}, ok), "subdivisions");
        checkRefused(*doc, addCylinder(c, CylinderParameters{2, 1, true}, ok), "sides");
        checkRefused(*doc, addCylinder(c, CylinderParameters{12, 0, true}, ok), "stacks");
        checkRefused(*doc, addPlane(c, PlaneParameters{0, ReferenceView::Front}, ok), "divisions");
        checkRefused(*doc, addBox(c, {}, placed({0, 0, 0}, {1, 0, 1})), "greater than zero");
        checkRefused(*doc, addBox(c, {}, placed({0, 0, 0}, {1, -1, 1})), "greater than zero");
        checkRefused(*doc, addBox(c, {}, placed({std::nan(""), 0, 0}, {1, 1, 1})), "finite");
        checkRefused(*doc, addBox(c, {}, placed({0, 0, 0}, {1, 1, 1}, 9)), "group");
        // A plane needs no depth, but its two sides.
        QVERIFY(
            placementProblem(placed({0, 0, 0}, {1, 1, 0}), true, ReferenceView::Front).isEmpty());
        QVERIFY(
            !placementProblem(placed({0, 0, 0}, {1, 0, 1}), true, ReferenceView::Front).isEmpty());
        QVERIFY(primitiveProblem(SphereParameters{}).isEmpty());
        QVERIFY(primitiveProblem(GeoSphereParameters{5}).isEmpty());
    }

    void ms3dLimitsAreRespected()
    {
        // Four geospheres of 20,480 triangles would pass MS3D's 65,534.
        DocumentContent empty;
        auto doc = documentWith(empty);
        for (int i = 0; i < 3; ++i)
            checkEdit(*doc, addGeoSphere(doc->content(), GeoSphereParameters{5},
                                         placed({double(i), 0, 0}, {1, 1, 1})));
        QCOMPARE(doc->mesh().n_faces(), size_t(3 * 20480));
        checkRefused(
            *doc,
            addGeoSphere(doc->content(), GeoSphereParameters{5}, placed({4, 0, 0}, {1, 1, 1})),
            "65534");
    }
};

QTEST_MAIN(TestMeshCreation)
#include "tst_meshcreation.moc"
