// CPU picking: Möller–Trumbore cases, the BVH against brute force on random rays (also after a
// refit to a skinned pose), rays from orthographic and perspective view-projections (built with
// Qt's own QMatrix4x4, as the editor's cameras are), joint spheres, screen-space point picks and
// the vertex k-d tree against brute force.

#include "generatedmeshes.h"

#include "model/deformedmesh.h"
#include "model/raycast.h"
#include "model/trianglebvh.h"
#include "model/vertexkdtree.h"

#include <QMatrix4x4>
#include <QRandomGenerator>
#include <QTest>

#include <set>

using namespace marionette;

namespace {

Eigen::Matrix4d toEigen(const QMatrix4x4 &m)
{
    Eigen::Matrix4d out;
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c)
            out(r, c) = m(r, c);
    return out;
}

std::vector<float> positionsOf(const Mesh &mesh)
{
    std::vector<float> out;
    for (auto vh : mesh.vertices()) {
        const OpenMesh::Vec3f p = mesh.point(vh);
        out.insert(out.end(), {p[0], p[1], p[2]});
    }
    return out;
}

std::vector<std::uint32_t> trianglesOf(const Mesh &mesh)
{
    std::vector<std::uint32_t> out;
    for (auto face : mesh.faces())
        for (auto vh : mesh.fv_range(face))
            out.push_back(std::uint32_t(vh.idx()));
    return out;
}

double uniform(QRandomGenerator &rng, double lo, double hi)
{
    return lo + (hi - lo) * rng.generateDouble();
}

Eigen::Vector3d randomUnit(QRandomGenerator &rng)
{
    for (;;) {
        const Eigen::Vector3d v(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1));
        if (v.norm() > 0.1 && v.norm() <= 1.0)
            return v.normalized();
    }
}

// The same nearest hit: equal distance, and the same triangle unless two are hit at that
// distance (a shared edge), in which case the hit point is what must agree.
QString compareHits(const TriangleHit &a, const TriangleHit &b)
{
    if (a.isValid() != b.isValid())
        return QStringLiteral("hit %1 vs %2").arg(a.isValid()).arg(b.isValid());
    if (!a.isValid())
        return {};
    if (std::abs(a.distance - b.distance) > 1e-9 * std::max(1.0, b.distance))
        return QStringLiteral("distance %1 vs %2")
            .arg(a.distance, 0, 'g', 17)
            .arg(b.distance, 0, 'g', 17);
    if (a.triangle != b.triangle && (a.point - b.point).norm() > 1e-9)
        return QStringLiteral("triangle %1 vs %2").arg(a.triangle).arg(b.triangle);
    return {};
}

} // namespace

class TestRaycast : public QObject
{
    Q_OBJECT

private slots:
    void mollerTrumbore()
    {
        const Eigen::Vector3d a(0, 0, 0), b(2, 0, 0), c(0, 2, 0);
        double u = -1, v = -1;
        const auto t = intersectTriangle({Eigen::Vector3d(0.5, 0.25, 3), -Eigen::Vector3d::UnitZ()},
                                         a, b, c, &u, &v);
        QVERIFY(t);
        QCOMPARE(*t, 3.0);
        QCOMPARE(u, 0.25); // point = (1 - u - v)·a + u·b + v·c = (0.5, 0.25, 0)
        QCOMPARE(v, 0.125);
        // From behind (back face) too.
        QVERIFY(
            intersectTriangle({Eigen::Vector3d(0.5, 0.25, -3), Eigen::Vector3d::UnitZ()}, a, b, c));
        // Outside, parallel, pointing away, degenerate triangle.
        QVERIFY(
            !intersectTriangle({Eigen::Vector3d(1.5, 1.5, 3), -Eigen::Vector3d::UnitZ()}, a, b, c));
        QVERIFY(
            !intersectTriangle({Eigen::Vector3d(0.5, 0.5, 0), Eigen::Vector3d::UnitX()}, a, b, c));
        QVERIFY(
            !intersectTriangle({Eigen::Vector3d(0.5, 0.25, 3), Eigen::Vector3d::UnitZ()}, a, b, c));
        QVERIFY(!intersectTriangle({Eigen::Vector3d(0.5, 0.25, 3), -Eigen::Vector3d::UnitZ()}, a, b,
                                   b));
        // Nearest of two stacked triangles; distance in model units for a non-unit direction.
        const std::vector<float> positions = {0, 0, 0, 2, 0, 0, 0, 2, 0, 0, 0, 1, 2, 0, 1, 0, 2, 1};
        const std::vector<std::uint32_t> triangles = {0, 1, 2, 3, 4, 5, 0, 1, 99};
        const TriangleHit hit = raycastTriangles(
            {Eigen::Vector3d(0.5, 0.5, 5), Eigen::Vector3d(0, 0, -2)}, positions, triangles);
        QCOMPARE(hit.triangle, 1);
        QCOMPARE(hit.distance, 4.0);
        QVERIFY((hit.point - Eigen::Vector3d(0.5, 0.5, 1)).norm() < 1e-12);
    }

    void bvhMatchesBruteForce_data()
    {
        QTest::addColumn<int>("mesh");
        QTest::newRow("wavy sheet") << 0;
        QTest::newRow("body tube") << 1;
        QTest::newRow("random soup") << 2;
    }

    void bvhMatchesBruteForce()
    {
        QFETCH(int, mesh);
        QRandomGenerator rng(1234 + mesh);
        std::vector<float> positions;
        std::vector<std::uint32_t> triangles;
        if (mesh == 0) {
            const Mesh m = testmeshes::wavySheet(70, 50);
            positions = positionsOf(m);
            triangles = trianglesOf(m);
        } else if (mesh == 1) {
            const Mesh m = testmeshes::bodyTube(64, 48);
            positions = positionsOf(m);
            triangles = trianglesOf(m);
        } else {
            // Overlapping random triangles of all sizes, some degenerate.
            for (int t = 0; t < 3000; ++t) {
                const Eigen::Vector3d centre(uniform(rng, -1, 1), uniform(rng, -1, 1),
                                             uniform(rng, -1, 1));
                const double size = std::pow(10.0, uniform(rng, -3, 0));
                for (int k = 0; k < 3; ++k) {
                    const Eigen::Vector3d p = centre + size * randomUnit(rng);
                    positions.insert(positions.end(), {float(p.x()), float(p.y()), float(p.z())});
                    triangles.push_back(std::uint32_t(3 * t + k));
                }
                if (t % 100 == 0)
                    triangles[3 * t + 2] = triangles[3 * t + 1];
            }
        }
        TriangleBvh bvh;
        bvh.build(positions, triangles);
        QCOMPARE(bvh.triangleCount(), int(triangles.size() / 3));
        int hits = 0;
        for (int i = 0; i < 3000; ++i) {
            Ray ray;
            if (i % 3 == 0) {
                // Aimed at a random vertex (many hits, many on shared edges and corners).
                const size_t v = rng.bounded(quint32(positions.size() / 3));
                const Eigen::Vector3d target(positions[3 * v], positions[3 * v + 1],
                                             positions[3 * v + 2]);
                ray.origin = target + 3.0 * randomUnit(rng);
                ray.direction = (target - ray.origin).normalized();
            } else if (i % 3 == 1) {
                ray.origin =
                    Eigen::Vector3d(uniform(rng, -3, 3), uniform(rng, -3, 3), uniform(rng, -3, 3));
                ray.direction = randomUnit(rng) * uniform(rng, 0.1, 10);
            } else {
                // Axis-parallel rays (zero direction components).
                ray.origin = Eigen::Vector3d(uniform(rng, -1, 1), uniform(rng, -1, 1), 5);
                ray.direction = -Eigen::Vector3d::UnitZ();
            }
            const TriangleHit expected = raycastTriangles(ray, positions, triangles);
            const TriangleHit actual = bvh.raycast(ray, positions);
            const QString problem = compareHits(actual, expected);
            QVERIFY2(problem.isEmpty(),
                     qPrintable(QStringLiteral("ray %1: %2").arg(i).arg(problem)));
            hits += expected.isValid();
        }
        QVERIFY2(hits > 500, "too few rays hit anything to test the BVH");
    }

    void bvhRefitFollowsThePose()
    {
        const DocumentContent content = testmeshes::riggedBody(48, 40, true);
        DeformedMesh deformed;
        QVERIFY(deformed.rebuild(content));
        const std::vector<float> rest = positionsOf(content.mesh);
        const std::vector<std::uint32_t> triangles(deformed.triangles().begin(),
                                                   deformed.triangles().end());
        TriangleBvh bvh;
        bvh.build(rest, triangles);
        bvh.refit(deformed.vertexPositions());
        QRandomGenerator rng(77);
        int hits = 0;
        for (int i = 0; i < 1000; ++i) {
            const size_t v = rng.bounded(quint32(deformed.vertexCount()));
            const Eigen::Vector3d target(deformed.vertexPositions()[3 * v],
                                         deformed.vertexPositions()[3 * v + 1],
                                         deformed.vertexPositions()[3 * v + 2]);
            Ray ray{target + 2.0 * randomUnit(rng), Eigen::Vector3d::Zero()};
            ray.direction = (target - ray.origin).normalized();
            const TriangleHit expected =
                raycastTriangles(ray, deformed.vertexPositions(), triangles);
            const QString problem =
                compareHits(bvh.raycast(ray, deformed.vertexPositions()), expected);
            QVERIFY2(problem.isEmpty(), qPrintable(problem));
            hits += expected.isValid();
        }
        QVERIFY(hits > 900);
    }

    void picksThroughCameras_data()
    {
        QTest::addColumn<bool>("perspective");
        QTest::newRow("orthographic") << false;
        QTest::newRow("perspective") << true;
    }

    void picksThroughCameras()
    {
        QFETCH(bool, perspective);
        const Mesh mesh = testmeshes::bodyTube(40, 30);
        const std::vector<float> positions = positionsOf(mesh);
        const std::vector<std::uint32_t> triangles = trianglesOf(mesh);
        TriangleBvh bvh;
        bvh.build(positions, triangles);

        const Eigen::Vector2d viewport(800, 600);
        QMatrix4x4 projection, view;
        if (perspective)
            projection.perspective(45.0f, 800.0f / 600.0f, 0.1f, 100.0f);
        else
            projection.ortho(-1.2f, 1.2f, -0.9f, 0.9f, 0.1f, 100.0f);
        view.lookAt(QVector3D(0.4f, 1.2f, 3.0f), QVector3D(0.0f, 0.85f, 0.0f), QVector3D(0, 1, 0));
        const Eigen::Matrix4d viewProjection = toEigen(projection * view);
        const Eigen::Vector3d eye(0.4, 1.2, 3.0);

        // Pick the centre of front-facing triangles through their own pixel: the ray must come
        // back to that triangle (or one touching the same point), at that point.
        int checked = 0;
        for (int t = 0; t < int(triangles.size() / 3); t += 7) {
            Eigen::Vector3d corner[3];
            for (int k = 0; k < 3; ++k) {
                const std::uint32_t i = triangles[3 * t + k];
                corner[k] =
                    Eigen::Vector3d(positions[3 * i], positions[3 * i + 1], positions[3 * i + 2]);
            }
            const Eigen::Vector3d centre = (corner[0] + corner[1] + corner[2]) / 3.0;
            const Eigen::Vector4d clip = viewProjection * centre.homogeneous();
            const Eigen::Vector2d ndc = clip.head<2>() / clip.w();
            const Eigen::Vector2d pixel((ndc.x() + 1) * 0.5 * viewport.x(),
                                        (1 - ndc.y()) * 0.5 * viewport.y());
            QVERIFY((ndcFromPixel(pixel, viewport) - ndc).norm() < 1e-12);
            const std::optional<Ray> ray =
                rayFromNdc(viewProjection, ndcFromPixel(pixel, viewport));
            QVERIFY(ray);
            QVERIFY(std::abs(ray->direction.norm() - 1.0) < 1e-12);
            // The ray passes through the triangle centre.
            const Eigen::Vector3d toCentre = centre - ray->origin;
            QVERIFY((toCentre - toCentre.dot(ray->direction) * ray->direction).norm() < 1e-6);
            const TriangleHit hit = bvh.raycast(*ray, positions);
            QVERIFY(hit.isValid());
            const TriangleHit brute = raycastTriangles(*ray, positions, triangles);
            QVERIFY(compareHits(hit, brute).isEmpty());
            // Visible triangles (nothing nearer on the ray) are hit at their centre.
            if ((hit.point - centre).norm() < 1e-6) {
                QVERIFY(hit.triangle == t || (hit.point - centre).norm() < 1e-9);
                ++checked;
            } else {
                QVERIFY2(hit.distance < toCentre.dot(ray->direction),
                         "hit behind the picked point");
            }
        }
        QVERIFY(checked > 50);
        if (!perspective) {
            // Orthographic rays are all parallel to the view direction.
            const Ray a = *rayFromNdc(viewProjection, {-0.5, 0.3});
            const Ray b = *rayFromNdc(viewProjection, {0.7, -0.2});
            QVERIFY((a.direction - b.direction).norm() < 1e-12);
            QVERIFY(std::abs(a.direction.dot((Eigen::Vector3d(0, 0.85, 0) - eye).normalized()) -
                             1.0) < 1e-9);
        } else {
            // Perspective rays start on the near plane, on the line from the eye.
            const Ray a = *rayFromNdc(viewProjection, {-0.5, 0.3});
            const Eigen::Vector3d fromEye = a.origin - eye;
            QVERIFY((fromEye.normalized() - a.direction).norm() < 1e-6);
        }
        QVERIFY(!rayFromNdc(Eigen::Matrix4d::Zero(), {0, 0}));
    }

    void jointSpheres()
    {
        const std::vector<Eigen::Vector3d> joints = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {1, 0, -3}};
        // Along +X from the left: joint 0 first.
        JointHit hit =
            pickJointSphere({Eigen::Vector3d(-5, 0.05, 0), Eigen::Vector3d::UnitX()}, joints, 0.1);
        QCOMPARE(hit.joint, 0);
        QVERIFY(std::abs(hit.distance - (5 - std::sqrt(0.01 - 0.0025))) < 1e-12);
        // Down -Z through joint 1 and joint 3 behind it: joint 1.
        hit = pickJointSphere({Eigen::Vector3d(1, 0, 5), -Eigen::Vector3d::UnitZ()}, joints, 0.1);
        QCOMPARE(hit.joint, 1);
        // Missing by more than the radius; a sphere behind the ray.
        QVERIFY(
            !pickJointSphere({Eigen::Vector3d(1, 0.2, 5), -Eigen::Vector3d::UnitZ()}, joints, 0.1)
                 .isValid());
        QVERIFY(!pickJointSphere({Eigen::Vector3d(5, 0, 0), Eigen::Vector3d::UnitX()}, joints, 0.1)
                     .isValid());
        // Starting inside a sphere: distance 0.
        hit = pickJointSphere({Eigen::Vector3d(2.01, 0, 0), Eigen::Vector3d::UnitY()}, joints, 0.1);
        QCOMPARE(hit.joint, 2);
        QCOMPARE(hit.distance, 0.0);
    }

    void screenPoints()
    {
        QMatrix4x4 projection, view;
        projection.perspective(60.0f, 1.0f, 0.1f, 50.0f);
        view.lookAt(QVector3D(0, 0, 5), QVector3D(0, 0, 0), QVector3D(0, 1, 0));
        const Eigen::Matrix4d vp = toEigen(projection * view);
        const Eigen::Vector2d viewport(400, 400);
        // Point 0 at the centre, point 1 right behind it (same pixel), point 2 up-right, point 3
        // behind the camera.
        const std::vector<Eigen::Vector3d> points = {{0, 0, 1}, {0, 0, -1}, {1, 1, 0}, {0, 0, 8}};
        ScreenPick pick = pickScreenPoint(vp, viewport, points, {201, 199}, 10);
        QCOMPARE(pick.index, 0);
        QVERIFY(std::abs(pick.pixelDistance - std::sqrt(2.0)) < 1e-3);
        // Point 2's pixel, computed independently from the camera geometry: x = y = 1 at depth
        // 5 with a 60° field of view over 400 px.
        const double f = 200.0 / std::tan(M_PI / 6.0);
        const Eigen::Vector2d pixel2(200 + f * 1.0 / 5.0, 200 - f * 1.0 / 5.0);
        pick = pickScreenPoint(vp, viewport, points, pixel2 + Eigen::Vector2d(3, 0), 5);
        QCOMPARE(pick.index, 2);
        QVERIFY(std::abs(pick.pixelDistance - 3.0) < 1e-3); // QMatrix4x4 is single precision
        QVERIFY(
            !pickScreenPoint(vp, viewport, points, pixel2 + Eigen::Vector2d(30, 0), 5).isValid());
        // The point behind the camera never wins, even when it would project under the cursor.
        const std::vector<Eigen::Vector3d> behind = {{0, 0, 8}};
        QVERIFY(!pickScreenPoint(vp, viewport, behind, {200, 200}, 1000).isValid());
    }

    void vertexKdTreeMatchesBruteForce()
    {
        QRandomGenerator rng(99);
        std::vector<float> positions;
        for (int i = 0; i < 20000; ++i)
            positions.insert(positions.end(),
                             {float(uniform(rng, -1, 1)), float(uniform(rng, -1, 1)),
                              float(uniform(rng, -0.1, 0.1))});
        VertexKdTree tree;
        QVERIFY(tree.isEmpty());
        tree.build(positions);
        QCOMPARE(tree.vertexCount(), 20000);
        std::vector<std::pair<int, double>> found;
        for (int q = 0; q < 200; ++q) {
            const Eigen::Vector3d centre(uniform(rng, -1.2, 1.2), uniform(rng, -1.2, 1.2),
                                         uniform(rng, -0.2, 0.2));
            const double radius = uniform(rng, 0.0, 0.2);
            std::set<int> expected;
            int nearest = -1;
            double nearestDistance = 1e300;
            for (int i = 0; i < 20000; ++i) {
                const Eigen::Vector3d p(positions[3 * i], positions[3 * i + 1],
                                        positions[3 * i + 2]);
                const double d = (p - centre.cast<float>().cast<double>()).norm();
                if (d <= radius * (1 - 1e-6))
                    expected.insert(i);
                if (d < nearestDistance) {
                    nearestDistance = d;
                    nearest = i;
                }
            }
            tree.withinRadius(centre, radius, found);
            std::set<int> got;
            for (size_t k = 0; k < found.size(); ++k) {
                got.insert(found[k].first);
                QVERIFY(found[k].second <= radius * (1 + 1e-6));
                if (k > 0)
                    QVERIFY(found[k - 1].second <= found[k].second);
            }
            for (int i : expected)
                QVERIFY2(got.count(i), "a vertex inside the radius was not found");
            double distance = 0;
            QCOMPARE(tree.nearest(centre, &distance), nearest);
            QVERIFY(std::abs(distance - nearestDistance) < 1e-6);
        }
    }
};

QTEST_GUILESS_MAIN(TestRaycast)
#include "tst_raycast.moc"
