// Polygon triangulation on import (issue 10 §1): concave polygons with thousands of corners are
// ear-clipped, not fanned (a fan puts triangles outside the outline), every corner of the
// outline is used, and a cancel stops the work.

#include "model/io/openmeshtriangulation.h"

#include <QTest>

#include <atomic>
#include <cmath>
#include <vector>

using namespace marionette;

namespace {

// A comb: a bar of height 1 along x with `teeth` triangular teeth of height 2 on top, corners
// counter-clockwise in z = 0. Area: teeth (bar) + teeth (teeth). Every valley is a reflex
// corner, so no corner sees the whole outline and a fan from any corner is wrong.
std::vector<OpenMesh::Vec3f> comb(int teeth)
{
    std::vector<OpenMesh::Vec3f> corners;
    corners.emplace_back(0.f, 0.f, 0.f);
    corners.emplace_back(float(teeth), 0.f, 0.f);
    for (int i = teeth; i > 0; --i) {
        corners.emplace_back(float(i), 1.f, 0.f);
        corners.emplace_back(float(i) - 0.5f, 3.f, 0.f);
    }
    corners.emplace_back(0.f, 1.f, 0.f);
    return corners;
}

double signedArea(const std::vector<OpenMesh::Vec3f> &p, const std::array<int, 3> &t)
{
    const OpenMesh::Vec3f &a = p[t[0]], &b = p[t[1]], &c = p[t[2]];
    return 0.5 * ((double(b[0]) - a[0]) * (double(c[1]) - a[1]) -
                  (double(b[1]) - a[1]) * (double(c[0]) - a[0]));
}

} // namespace

class TestOpenMeshTriangulation : public QObject
{
    Q_OBJECT

private slots:
    void largeConcavePolygonIsClippedNotFanned_data()
    {
        QTest::addColumn<int>("teeth");
        QTest::newRow("small") << 4;
        QTest::newRow("thousands of corners") << 3000; // 6,003 corners
        QTest::newRow("tens of thousands") << 20000;   // 40,003 corners
    }

    void largeConcavePolygonIsClippedNotFanned()
    {
        QFETCH(int, teeth);
        const std::vector<OpenMesh::Vec3f> corners = comb(teeth);
        std::vector<std::array<int, 3>> triangles;
        QCOMPARE(triangulatePolygon(corners, triangles), Triangulation::EarClipped);
        QCOMPARE(triangles.size(), corners.size() - 2);
        double area = 0;
        std::vector<int> used(corners.size(), 0);
        for (const auto &t : triangles) {
            const double a = signedArea(corners, t);
            QVERIFY2(a > 0, "a triangle is flipped or empty: the polygon was not clipped");
            area += a;
            for (int k : t)
                ++used[k];
        }
        QVERIFY2(std::abs(area - 2.0 * teeth) < 1e-6 * teeth, qPrintable(QString::number(area)));
        for (size_t k = 0; k < used.size(); ++k)
            QVERIFY2(used[k] > 0, qPrintable(QStringLiteral("corner %1 unused").arg(k)));
    }

    void polygonInAnyPlaneKeepsItsWinding()
    {
        // The comb stood up in the y-z plane, facing -x: triangles wind like the outline.
        std::vector<OpenMesh::Vec3f> corners = comb(50);
        for (auto &p : corners)
            p = OpenMesh::Vec3f(0.f, p[1], p[0]);
        std::vector<std::array<int, 3>> triangles;
        QCOMPARE(triangulatePolygon(corners, triangles), Triangulation::EarClipped);
        QCOMPARE(triangles.size(), corners.size() - 2);
        for (const auto &t : triangles) {
            const OpenMesh::Vec3f n =
                (corners[t[1]] - corners[t[0]]) % (corners[t[2]] - corners[t[0]]);
            QVERIFY(n[0] < 0);
        }
    }

    void outlinesThatCannotBeClippedStillGiveTriangles()
    {
        // A bow tie (self-intersecting) and a polygon with all corners on one line: no ear
        // clipping is possible; the result is still n - 2 triangles over the corners.
        const std::vector<OpenMesh::Vec3f> bowTie = {
            {0, 0, 0}, {2, 2, 0}, {2, 0, 0}, {0, 2, 0}, {-1, 1, 0}};
        const std::vector<OpenMesh::Vec3f> line = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}};
        for (const auto *corners : {&bowTie, &line}) {
            std::vector<std::array<int, 3>> triangles;
            QVERIFY(triangulatePolygon(*corners, triangles) != Triangulation::Cancelled);
            QCOMPARE(triangles.size(), corners->size() - 2);
            for (const auto &t : triangles)
                for (int k : t)
                    QVERIFY(k >= 0 && k < int(corners->size()));
        }
    }

    void cancelStopsTheWork()
    {
        const std::vector<OpenMesh::Vec3f> corners = comb(20000);
        std::vector<std::array<int, 3>> triangles;
        const std::atomic<bool> cancel{true};
        QCOMPARE(triangulatePolygon(corners, triangles, &cancel), Triangulation::Cancelled);
        QVERIFY(triangles.empty());
    }
};

QTEST_GUILESS_MAIN(TestOpenMeshTriangulation)
#include "tst_openmeshtriangulation.moc"
