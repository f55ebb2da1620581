// DeformedMesh: FK + linear blend skinning of the document mesh, checked against a naive
// double-precision reference (Σ w·W·B⁻¹·p with Rig's own FK), the rest pose, unskinned and
// stale weights, corner normals, invalid rigs, and no allocation in update().

#include "../kinematics/allocationcounter.h"
#include "generatedmeshes.h"

#include "model/deformedmesh.h"

#include <QTest>

#include <cmath>

using namespace marionette;

namespace {

Eigen::Vector3d at(std::span<const float> values, size_t i)
{
    return {values[3 * i], values[3 * i + 1], values[3 * i + 2]};
}

// Flat shading: every corner normal is its face normal (so corners differ from vertices).
void makeFlat(Mesh &mesh)
{
    mesh.update_face_normals();
    for (auto face : mesh.faces())
        for (auto heh : mesh.fh_range(face))
            mesh.set_normal(heh, mesh.normal(face));
}

// Reference corner normals: Σ w·S·n over the corner's vertex weights (same normalisation rules
// as referenceSkinning), face order, halfedge order.
std::vector<Eigen::Vector3d> referenceCornerNormals(const Mesh &mesh, const Rig &rig)
{
    const std::vector<Eigen::Matrix4d> posed = rig.posedWorldMatrices();
    const std::vector<Eigen::Matrix4d> rest = rig.restWorldMatrices();
    const auto weights = meshprops::weights(mesh);
    std::vector<Eigen::Vector3d> out;
    for (auto face : mesh.faces()) {
        for (auto heh : mesh.fh_range(face)) {
            const int v = mesh.to_vertex_handle(heh).idx();
            const OpenMesh::Vec3f n = mesh.normal(heh);
            const Eigen::Vector4d x(n[0], n[1], n[2], 0.0);
            Eigen::Vector4d sum = Eigen::Vector4d::Zero();
            double total = 0.0;
            for (int k = 0; k < 4; ++k) {
                const int j = rig.indexOf(weights[v].joints[k]);
                if (j < 0 || !(weights[v].weights[k] > 0))
                    continue;
                sum += double(weights[v].weights[k]) * (posed[j] * rest[j].inverse() * x);
                total += weights[v].weights[k];
            }
            out.push_back(total > 0 ? Eigen::Vector3d(sum.head<3>() / total)
                                    : Eigen::Vector3d(x.head<3>()));
        }
    }
    return out;
}

} // namespace

class TestDeformedMesh : public QObject
{
    Q_OBJECT

private slots:
    void restPoseReproducesTheBindMesh()
    {
        const DocumentContent content = testmeshes::riggedBody(32, 24, false);
        DeformedMesh deformed;
        QVERIFY(deformed.rebuild(content));
        QCOMPARE(deformed.vertexCount(), int(content.mesh.n_vertices()));
        QCOMPARE(deformed.triangleCount(), int(content.mesh.n_faces()));
        for (auto vh : content.mesh.vertices()) {
            const OpenMesh::Vec3f p = content.mesh.point(vh);
            const OpenMesh::Vec3f n = content.mesh.normal(vh);
            QVERIFY((at(deformed.vertexPositions(), vh.idx()) - Eigen::Vector3d(p[0], p[1], p[2]))
                        .norm() < 1e-5);
            QVERIFY((at(deformed.vertexNormals(), vh.idx()) - Eigen::Vector3d(n[0], n[1], n[2]))
                        .norm() < 1e-5);
        }
        // Joint world matrices are the rest ones.
        const std::vector<Eigen::Matrix4d> rest = content.rig.restWorldMatrices();
        QCOMPARE(deformed.jointWorld().size(), rest.size());
        for (size_t j = 0; j < rest.size(); ++j)
            QVERIFY((deformed.jointWorld()[j] - rest[j]).norm() < 1e-12);
    }

    void matchesTheDoubleReference_data()
    {
        QTest::addColumn<double>("poseScale");
        QTest::addColumn<bool>("flat");
        QTest::newRow("small pose") << 0.3 << false;
        QTest::newRow("pose") << 1.0 << false;
        QTest::newRow("large pose") << 2.5 << false;
        QTest::newRow("pose, flat shading") << 1.0 << true;
    }

    void matchesTheDoubleReference()
    {
        QFETCH(double, poseScale);
        QFETCH(bool, flat);
        DocumentContent content = testmeshes::riggedBody(40, 30, false, 11);
        if (flat)
            makeFlat(content.mesh);
        testmeshes::setPose(content.rig, poseScale);
        DeformedMesh deformed;
        QVERIFY(deformed.rebuild(content)); // rebuild poses with the rig's current pose

        const auto check = [&] {
            const std::vector<Eigen::Vector3d> positions =
                testmeshes::referenceSkinning(content.mesh, content.rig);
            const std::vector<Eigen::Vector3d> normals =
                testmeshes::referenceSkinning(content.mesh, content.rig, true);
            double moved = 0;
            for (size_t v = 0; v < positions.size(); ++v) {
                if ((at(deformed.vertexPositions(), v) - positions[v]).norm() > 1e-5)
                    return QStringLiteral("position of vertex %1").arg(v);
                if ((at(deformed.vertexNormals(), v) - normals[v]).norm() > 1e-5)
                    return QStringLiteral("normal of vertex %1").arg(v);
                const OpenMesh::Vec3f p = content.mesh.point(OpenMesh::VertexHandle(int(v)));
                moved = std::max(moved, (positions[v] - Eigen::Vector3d(p[0], p[1], p[2])).norm());
            }
            if (!(moved > 0.01))
                return QStringLiteral("the pose moved nothing");
            const std::vector<Eigen::Vector3d> corners =
                referenceCornerNormals(content.mesh, content.rig);
            if (corners.size() * 3 != deformed.cornerNormals().size())
                return QStringLiteral("corner count");
            for (size_t c = 0; c < corners.size(); ++c) {
                if ((at(deformed.cornerNormals(), c) - corners[c]).norm() > 1e-5)
                    return QStringLiteral("normal of corner %1").arg(c);
            }
            const std::vector<Eigen::Matrix4d> world = content.rig.posedWorldMatrices();
            for (size_t j = 0; j < world.size(); ++j) {
                if ((deformed.jointWorld()[j] - world[j]).norm() > 1e-9)
                    return QStringLiteral("world matrix of joint %1").arg(j);
            }
            return QString();
        };
        QString problem = check();
        QVERIFY2(problem.isEmpty(), qPrintable(problem));

        // A new pose through update() (the real-time path), then back to the rest pose.
        testmeshes::setPose(content.rig, -0.7 * poseScale);
        deformed.update(content.rig);
        problem = check();
        QVERIFY2(problem.isEmpty(), qPrintable(problem));
        testmeshes::setPose(content.rig, 0.0);
        deformed.update(content.rig);
        for (auto vh : content.mesh.vertices()) {
            const OpenMesh::Vec3f p = content.mesh.point(vh);
            QVERIFY((at(deformed.vertexPositions(), vh.idx()) - Eigen::Vector3d(p[0], p[1], p[2]))
                        .norm() < 1e-5);
        }
    }

    void unskinnedAndStaleWeights()
    {
        DocumentContent content = testmeshes::riggedBody(16, 12, true);
        auto weights = meshprops::weights(content.mesh);
        const JointId knee = content.rig.findByName(QStringLiteral("l_knee"));
        const JointId gone{9999};                  // not in the rig
        weights[0] = SkinInfluences();             // unskinned
        weights[1] = SkinInfluences::single(gone); // only a missing joint
        weights[2] = SkinInfluences::fromPairs(std::vector<std::pair<JointId, float>>{
            {gone, 0.5f}, {knee, 0.25f}}); // renormalised onto the knee
        DeformedMesh deformed;
        QVERIFY(deformed.rebuild(content));
        for (int v : {0, 1}) {
            const OpenMesh::Vec3f p = content.mesh.point(OpenMesh::VertexHandle(v));
            QCOMPARE(at(deformed.vertexPositions(), v), Eigen::Vector3d(p[0], p[1], p[2]));
        }
        const int kneeIndex = content.rig.indexOf(knee);
        const Eigen::Matrix4d s = content.rig.posedWorldMatrices()[kneeIndex] *
                                  content.rig.restWorldMatrices()[kneeIndex].inverse();
        const OpenMesh::Vec3f p = content.mesh.point(OpenMesh::VertexHandle(2));
        const Eigen::Vector3d expected = (s * Eigen::Vector4d(p[0], p[1], p[2], 1.0)).head<3>();
        QVERIFY((at(deformed.vertexPositions(), 2) - expected).norm() < 1e-5);
    }

    void duplicatesFollowTheirSource()
    {
        // Three faces on one edge: MeshBuilder duplicates the third face's corners.
        MeshBuilder builder;
        for (const auto &p :
             {OpenMesh::Vec3f(0, 1, 0), OpenMesh::Vec3f(0, 1.4f, 0), OpenMesh::Vec3f(0.3f, 1, 0),
              OpenMesh::Vec3f(-0.3f, 1, 0), OpenMesh::Vec3f(0, 1, 0.3f)})
            builder.addVertex(p);
        builder.addTriangle(0, 1, 2);
        builder.addTriangle(1, 0, 3);
        builder.addTriangle(0, 1, 4);
        DocumentContent content;
        content.mesh = builder.finish();
        QVERIFY(content.mesh.n_vertices() > 5);
        content.rig = testmeshes::loa1Rig();
        testmeshes::weighByDistance(content.mesh, content.rig);
        testmeshes::setPose(content.rig);
        DeformedMesh deformed;
        QVERIFY(deformed.rebuild(content));
        const auto source = meshprops::sourceVertex(content.mesh);
        for (int v = 5; v < int(content.mesh.n_vertices()); ++v)
            QCOMPARE(at(deformed.vertexPositions(), v), at(deformed.vertexPositions(), source[v]));
        // The triangle list is the mesh's, face by face.
        QCOMPARE(deformed.triangleCount(), 3);
        int c = 0;
        for (auto face : content.mesh.faces())
            for (auto vh : content.mesh.fv_range(face))
                QCOMPARE(int(deformed.triangles()[c++]), vh.idx());
    }

    void emptyAndInvalidRigs()
    {
        DocumentContent content;
        content.mesh = testmeshes::wavySheet(5, 4);
        DeformedMesh deformed;
        QVERIFY(deformed.rebuild(content)); // no rig: the rest mesh
        QVERIFY(!deformed.isEmpty());
        Rig someRig = testmeshes::loa1Rig();
        testmeshes::setPose(someRig);
        deformed.update(someRig); // a different structure: ignored
        for (auto vh : content.mesh.vertices()) {
            const OpenMesh::Vec3f p = content.mesh.point(vh);
            QCOMPARE(at(deformed.vertexPositions(), vh.idx()), Eigen::Vector3d(p[0], p[1], p[2]));
        }
        QVERIFY(deformed.jointWorld().empty());

        RigJoint broken;
        broken.name = QStringLiteral("broken");
        broken.offset = Eigen::Vector3d(std::nan(""), 0, 0);
        content.rig.addJoint(broken);
        QVERIFY(!deformed.rebuild(content));
        QVERIFY(deformed.isEmpty());
        QCOMPARE(deformed.vertexCount(), 0);
        QVERIFY(deformed.vertexPositions().empty());

        DocumentContent nothing;
        QVERIFY(deformed.rebuild(nothing));
        QVERIFY(deformed.isEmpty());
    }

    void movedRestVerticesMatchARebuild_data()
    {
        QTest::addColumn<bool>("flat");
        QTest::addColumn<bool>("posed");
        QTest::newRow("smooth, rest pose") << false << false;
        QTest::newRow("smooth, posed") << false << true;
        QTest::newRow("flat, posed") << true << true;
    }

    void movedRestVerticesMatchARebuild()
    {
        // A vertex drag moves rest positions: the cheap path must skin exactly what a full
        // rebuild of the moved mesh skins.
        QFETCH(bool, flat);
        QFETCH(bool, posed);
        DocumentContent content = testmeshes::riggedBody(30, 20, false, 5);
        if (flat)
            makeFlat(content.mesh);
        if (posed)
            testmeshes::setPose(content.rig, 0.8);
        DeformedMesh cheap;
        QVERIFY(cheap.rebuild(content));
        std::vector<int> moved;
        for (int v = 0; v < int(content.mesh.n_vertices()); v += 7) {
            const OpenMesh::VertexHandle vh(v);
            content.mesh.set_point(vh,
                                   content.mesh.point(vh) + OpenMesh::Vec3f(0.05f, -0.02f, 0.1f));
            moved.push_back(v);
        }
        QVERIFY(cheap.updateBindGeometry(content, moved));
        DeformedMesh full;
        QVERIFY(full.rebuild(content));
        for (int v = 0; v < full.vertexCount(); ++v)
            QVERIFY2((at(cheap.vertexPositions(), v) - at(full.vertexPositions(), v)).norm() < 1e-5,
                     qPrintable(QString::number(v)));
        for (size_t c = 0; c < full.cornerNormals().size() / 3; ++c)
            QVERIFY((at(cheap.cornerNormals(), c) - at(full.cornerNormals(), c)).norm() < 1e-5);
        // The cheap path is allocation-free.
        QCOMPARE(testsupport::allocationsDuring([&] { cheap.updateBindGeometry(content, moved); }),
                 0L);

        // Another topology: refused, so the caller rebuilds.
        DocumentContent other = testmeshes::riggedBody(20, 10, false, 5);
        QVERIFY(!cheap.updateBindGeometry(other, {}));
    }

    void updateDoesNotAllocate()
    {
        DocumentContent small = testmeshes::riggedBody(30, 20, true);
        makeFlat(small.mesh); // the corner pass too
        DeformedMesh deformed;
        QVERIFY(deformed.rebuild(small));
        testmeshes::setPose(small.rig, 0.5);
        QCOMPARE(testsupport::allocationsDuring([&] { deformed.update(small.rig); }), 0L);

        // Big meshes are split over threads by runSkinningThreaded(): starting the threads is
        // the only allocation, the same few whatever the size.
        DocumentContent big = testmeshes::riggedBody(300, 240, true);
        QVERIFY(deformed.rebuild(big));
        testmeshes::setPose(big.rig, 0.5);
        const long allocations = testsupport::allocationsDuring([&] { deformed.update(big.rig); });
        QVERIFY2(allocations <= 4 * 8, qPrintable(QString::number(allocations)));
    }
};

QTEST_GUILESS_MAIN(TestDeformedMesh)
#include "tst_deformedmesh.moc"
