// How the 3D views are drawn fast without changing what they show: closed parts drawn one-sided,
// multisampling left off on a software renderer, and a frame capture that waits for the frame
// after an action (what the viewport benchmark times).

#include "viewporttesthelpers.h"

#include "editor/viewport/closedsurfaces.h"
#include "editor/viewport/viewportantialiasing.h"
#include "model/io/formatregistry.h"
#include "model/io/ioerror.h"
#include "model/meshbuilder.h"

#include <QDir>

#include <array>
#include <cmath>
#include <numbers>
#include <vector>

using namespace marionette;
using namespace marionette::testing;
using Culling = ClosedSurfaces::Culling;

namespace {

/// A unit cube around the origin: 8 vertices, 12 triangles wound counter-clockwise seen from
/// outside (`inward`: the other way).
struct Soup
{
    std::vector<float> positions;
    std::vector<std::uint32_t> triangles;
};

Soup cube(bool inward = false, float offsetX = 0.0f)
{
    Soup s;
    for (int i = 0; i < 8; ++i)
        s.positions.insert(s.positions.end(), {offsetX + ((i & 1) ? 0.5f : -0.5f),
                                               (i & 2) ? 0.5f : -0.5f, (i & 4) ? 0.5f : -0.5f});
    // Each face as a quad a b c d, counter-clockwise seen from outside.
    const std::array<std::array<std::uint32_t, 4>, 6> faces = {
        {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}}};
    for (const auto &q : faces) {
        for (const std::array<std::uint32_t, 3> t :
             {std::array{q[0], q[1], q[2]}, std::array{q[0], q[2], q[3]}}) {
            if (inward)
                s.triangles.insert(s.triangles.end(), {t[0], t[2], t[1]});
            else
                s.triangles.insert(s.triangles.end(), {t[0], t[1], t[2]});
        }
    }
    return s;
}

/// Every triangle its own three vertices (a soup split at every edge, as a flat-shaded export
/// writes it): the surface is still closed.
Soup split(const Soup &in)
{
    Soup out;
    for (std::uint32_t v : in.triangles) {
        out.positions.insert(out.positions.end(), in.positions.begin() + 3 * v,
                             in.positions.begin() + 3 * v + 3);
        out.triangles.push_back(std::uint32_t(out.triangles.size()));
    }
    return out;
}

Soup join(const Soup &a, const Soup &b)
{
    Soup out = a;
    const auto base = std::uint32_t(a.positions.size() / 3);
    out.positions.insert(out.positions.end(), b.positions.begin(), b.positions.end());
    for (std::uint32_t v : b.triangles)
        out.triangles.push_back(base + v);
    return out;
}

std::vector<Culling> cullingOf(const Soup &s)
{
    ClosedSurfaces closed;
    closed.analyse(s.positions, s.triangles);
    return {closed.culling().begin(), closed.culling().end()};
}

bool all(const std::vector<Culling> &culling, Culling expected, std::size_t from = 0,
         std::size_t to = std::size_t(-1))
{
    to = std::min(to, culling.size());
    for (std::size_t t = from; t < to; ++t) {
        if (culling[t] != expected)
            return false;
    }
    return from < to;
}

/// A UV sphere (radius 0.4, 24 × 12, centre (0, 1, 0)) with smooth corner normals, every
/// triangle wound outwards (`inward`: inwards). `hole`: the triangle nearest the back pole
/// (-Z, hidden from the front view) is left out, so the surface is open.
Mesh sphere(bool inward, bool hole)
{
    const int slices = 24;
    const int stacks = 12;
    const Eigen::Vector3d centre(0, 1, 0);
    MeshBuilder builder;
    std::vector<Eigen::Vector3d> points;
    auto add = [&](const Eigen::Vector3d &p) {
        points.push_back(p);
        return builder.addVertex(OpenMesh::Vec3f(float(p.x()), float(p.y()), float(p.z())));
    };
    const int top = add(centre + Eigen::Vector3d(0, 0.4, 0));
    for (int r = 1; r < stacks; ++r) {
        const double phi = std::numbers::pi * r / stacks;
        for (int c = 0; c < slices; ++c) {
            const double theta = 2.0 * std::numbers::pi * c / slices;
            add(centre + 0.4 * Eigen::Vector3d(std::sin(phi) * std::sin(theta), std::cos(phi),
                                               std::sin(phi) * std::cos(theta)));
        }
    }
    const int bottom = add(centre - Eigen::Vector3d(0, 0.4, 0));
    auto ring = [&](int r, int c) { return 1 + (r - 1) * slices + (c % slices); };
    std::vector<std::array<int, 3>> triangles;
    for (int c = 0; c < slices; ++c) {
        triangles.push_back({top, ring(1, c), ring(1, c + 1)});
        triangles.push_back({bottom, ring(stacks - 1, c), ring(stacks - 1, c + 1)});
        for (int r = 1; r + 1 < stacks; ++r) {
            triangles.push_back({ring(r, c), ring(r + 1, c), ring(r + 1, c + 1)});
            triangles.push_back({ring(r, c), ring(r + 1, c + 1), ring(r, c + 1)});
        }
    }
    // The back-most triangle: the largest -z centroid.
    std::size_t back = 0;
    double backZ = 0;
    for (std::size_t t = 0; t < triangles.size(); ++t) {
        const double z =
            points[triangles[t][0]].z() + points[triangles[t][1]].z() + points[triangles[t][2]].z();
        if (z < backZ) {
            backZ = z;
            back = t;
        }
    }
    for (std::size_t t = 0; t < triangles.size(); ++t) {
        if (hole && t == back)
            continue;
        auto [a, b, c] = triangles[t];
        const Eigen::Vector3d normal = (points[b] - points[a]).cross(points[c] - points[a]);
        const Eigen::Vector3d middle = (points[a] + points[b] + points[c]) / 3.0 - centre;
        if ((normal.dot(middle) < 0) != inward)
            std::swap(b, c);
        std::array<OpenMesh::Vec3f, 3> normals;
        for (int k = 0; k < 3; ++k) {
            const Eigen::Vector3d n = (points[std::array{a, b, c}[k]] - centre).normalized();
            normals[k] = OpenMesh::Vec3f(float(n.x()), float(n.y()), float(n.z()));
        }
        builder.addTriangle(a, b, c, &normals, nullptr);
    }
    return builder.finish();
}

/// Pixels where `a` and `b` differ and one of them shows `background` there: what one covers
/// and the other does not.
int coverageDifference(const QImage &a, const QImage &b, const QImage &background)
{
    int count = 0;
    for (int y = 0; y < a.height(); ++y) {
        for (int x = 0; x < a.width(); ++x) {
            const QRgb under = background.pixel(x, y);
            count += a.pixel(x, y) != b.pixel(x, y) &&
                     (a.pixel(x, y) == under || b.pixel(x, y) == under);
        }
    }
    return count;
}

/// Pixels where `a` and `b` differ together with all eight neighbours: an area of difference
/// (a face that shows in one and not the other), not a line along an edge.
int areaDifference(const QImage &a, const QImage &b)
{
    auto differs = [&](int x, int y) { return a.pixel(x, y) != b.pixel(x, y); };
    int count = 0;
    for (int y = 1; y + 1 < a.height(); ++y) {
        for (int x = 1; x + 1 < a.width(); ++x) {
            bool all = true;
            for (int dy = -1; dy <= 1 && all; ++dy) {
                for (int dx = -1; dx <= 1 && all; ++dx)
                    all = differs(x + dx, y + dy);
            }
            count += all;
        }
    }
    return count;
}

int differingPixels(const QImage &a, const QImage &b)
{
    if (a.size() != b.size())
        return a.width() * a.height();
    int count = 0;
    for (int y = 0; y < a.height(); ++y) {
        for (int x = 0; x < a.width(); ++x)
            count += a.pixel(x, y) != b.pixel(x, y);
    }
    return count;
}

} // namespace

class TestViewportRendering : public QObject
{
    Q_OBJECT

private slots:
    void closedSurfacesAreFoundAndOriented();
    void closedPartsLookTheSameDrawnOneSided();
    void realCharactersLookTheSameDrawnOneSided();
    void softwareRenderersLeaveMultisamplingOff();
    void captureAfterAnActionShowsIt();

private:
    ViewportFixture f;
};

void TestViewportRendering::closedSurfacesAreFoundAndOriented()
{
    // Closed, outward: every triangle culls its back face; inside out: its front face.
    QVERIFY(all(cullingOf(cube()), Culling::Back));
    QVERIFY(all(cullingOf(cube(true)), Culling::Front));
    // Split at every edge (seams, flat shading): welded by position, still closed.
    QVERIFY(all(cullingOf(split(cube())), Culling::Back));

    // A missing triangle opens the part: all of it stays two-sided.
    Soup open = cube();
    open.triangles.resize(open.triangles.size() - 3);
    QVERIFY(all(cullingOf(open), Culling::None));

    // A fin on an edge makes it non-manifold (three triangles): two-sided.
    Soup fin = cube();
    fin.positions.insert(fin.positions.end(), {0.0f, 2.0f, -0.5f});
    fin.triangles.insert(fin.triangles.end(), {0, 1, 8});
    QVERIFY(all(cullingOf(fin), Culling::None));

    // One face wound the other way: inconsistent, two-sided.
    Soup flipped = cube();
    std::swap(flipped.triangles[1], flipped.triangles[2]);
    QVERIFY(all(cullingOf(flipped), Culling::None));

    // A closed sheet of no volume (two triangles back to back) cannot tell out from in.
    Soup sheet;
    sheet.positions = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    sheet.triangles = {0, 1, 2, 0, 2, 1};
    QVERIFY(all(cullingOf(sheet), Culling::None));

    // Parts are judged one by one: a closed cube, an inside-out one, an open one.
    Soup openAside = cube(false, 6.0f);
    openAside.triangles.resize(openAside.triangles.size() - 3);
    const Soup parts = join(join(cube(false, 0.0f), cube(true, 3.0f)), openAside);
    const std::vector<Culling> culling = cullingOf(parts);
    QVERIFY(all(culling, Culling::Back, 0, 12));
    QVERIFY(all(culling, Culling::Front, 12, 24));
    QVERIFY(all(culling, Culling::None, 24));

    // Mirrored (x → -x, as Mesh ▸ Mirror without a winding flip would leave it) the outward
    // side changes, and reorient() says so.
    Soup mirrored = cube();
    ClosedSurfaces closed;
    closed.analyse(mirrored.positions, mirrored.triangles);
    QVERIFY(!closed.reorient(mirrored.positions, mirrored.triangles));
    for (std::size_t v = 0; v < mirrored.positions.size(); v += 3)
        mirrored.positions[v] = -mirrored.positions[v] + 0.25f;
    QVERIFY(closed.reorient(mirrored.positions, mirrored.triangles));
    QVERIFY(all(std::vector<Culling>(closed.culling().begin(), closed.culling().end()),
                Culling::Front));
}

void TestViewportRendering::closedPartsLookTheSameDrawnOneSided()
{
    QVERIFY2(f.open(), "the render window is not available");
    f.widget->maximiseView(ViewKind::Front);
    f.widget->setBonesVisible(false);
    for (bool inward : {false, true}) {
        DocumentContent closed;
        closed.mesh = sphere(inward, false);
        const std::size_t triangles = closed.mesh.n_faces();
        f.document.resetContent(std::move(closed));
        f.widget->frameAll();
        QCOMPARE(f.widget->oneSidedTriangleCount(), triangles);
        const QImage oneSided = f.capture();

        // The same sphere with a hole at the back is open: drawn two-sided, as before culling.
        DocumentContent open;
        open.mesh = sphere(inward, true);
        f.document.resetContent(std::move(open));
        f.widget->frameAll();
        QCOMPARE(f.widget->oneSidedTriangleCount(), std::size_t(0));
        const QImage twoSided = f.capture();
        saveFrame(oneSided, inward ? QStringLiteral("sphere-inward-one-sided")
                                   : QStringLiteral("sphere-one-sided"));
        const QImage background = f.captureBackground();
        QVERIFY(!oneSided.isNull() && !twoSided.isNull() && !background.isNull());
        // The same pixels covered. Drawn two-sided, a pixel exactly on the silhouette can take
        // the back face's (darker) shade where the two faces meet at one depth; one-sided it
        // keeps the front's. A handful, nowhere else.
        QCOMPARE(coverageDifference(oneSided, twoSided, background), 0);
        QVERIFY2(differingPixels(oneSided, twoSided) < 20,
                 qPrintable(QString::number(differingPixels(oneSided, twoSided))));
    }
}

void TestViewportRendering::realCharactersLookTheSameDrawnOneSided()
{
    // Meshes made by others in MilkShape (../shared/testdata): whatever of them is closed draws
    // one-sided, and every view shows what it showed two-sided.
    const QDir folder(QStringLiteral(MARIONETTE_SHARED_DIR "/testdata/ms3d"));
    const QStringList files = folder.entryList({QStringLiteral("*.ms3d")}, QDir::Files);
    if (files.isEmpty()) {
        if (qgetenv("CI") == "true")
            QFAIL(qPrintable(folder.path() + QStringLiteral(" has no MS3D files on CI")));
        QSKIP(qPrintable(folder.path() +
                         QStringLiteral(" missing (a fresh clone has no ../shared)")));
    }
    QVERIFY2(f.widget || f.open(), "the render window is not available");
    f.widget->showQuad();
    f.widget->setBonesVisible(false);
    std::size_t oneSidedAnywhere = 0;
    for (const QString &name : files) {
        DocumentContent content;
        IoError error;
        QStringList warnings;
        QVERIFY2(FormatRegistry::readFile(folder.filePath(name), &content, &error, &warnings),
                 qPrintable(name + QStringLiteral(": ") + error.message()));
        f.document.resetContent(std::move(content));
        f.widget->frameAll();
        const std::size_t oneSided = f.widget->oneSidedTriangleCount();
        oneSidedAnywhere += oneSided;
        const QImage culled = f.capture();
        f.widget->setOneSidedDrawing(false);
        const QImage twoSided = f.capture();
        f.widget->setOneSidedDrawing(true);
        const QImage background = f.captureBackground();
        int covered = 0;
        for (int y = 0; y < twoSided.height(); ++y) {
            for (int x = 0; x < twoSided.width(); ++x)
                covered += twoSided.pixel(x, y) != background.pixel(x, y);
        }
        const int differing = differingPixels(culled, twoSided);
        saveFrame(culled, name + QStringLiteral("-one-sided"));
        saveFrame(twoSided, name + QStringLiteral("-two-sided"));
        qInfo("%s: %zu of %zu triangles one-sided, %d of %d covered pixels differ, on edges",
              qPrintable(name), oneSided, std::size_t(f.document.mesh().n_faces()), differing,
              covered);
        QCOMPARE(coverageDifference(culled, twoSided, background), 0);
        // Only along edges, as lines: where a surface turns away (a wing seen edge-on, the rim
        // of a plate in front of another) its front and back meet at one depth, and drawn
        // two-sided a pixel there can take the back's darker shade; one-sided it keeps the
        // front's. No area shows something else (where two such lines cross they can fill a
        // 3 × 3 spot: a few pixels at most).
        const int area = areaDifference(culled, twoSided);
        QVERIFY2(
            area <= covered / 10000,
            qPrintable(QStringLiteral("%1: %2 pixels of areas that differ").arg(name).arg(area)));
    }
    QVERIFY2(oneSidedAnywhere > 0, "no closed part in any character: the case is not tested");
}

void TestViewportRendering::softwareRenderersLeaveMultisamplingOff()
{
    QVERIFY(isSoftwareRenderer(QStringLiteral("llvmpipe (LLVM 15.0.6, 256 bits)")));
    QVERIFY(isSoftwareRenderer(QStringLiteral("softpipe")));
    QVERIFY(isSoftwareRenderer(QStringLiteral("Microsoft Basic Render Driver")));
    QVERIFY(!isSoftwareRenderer(QStringLiteral("Mesa Intel(R) UHD Graphics 620 (KBL GT2)")));
    QVERIFY(!isSoftwareRenderer(QStringLiteral("NVIDIA GeForce RTX 3060/PCIe/SSE2")));
    QVERIFY(!isSoftwareRenderer(QStringLiteral("AMD Radeon RX 6600 (radeonsi, navi23)")));

    const Antialiasing before = viewportAntialiasing();
    setViewportAntialiasing(Antialiasing::On);
    QCOMPARE(viewportSampleCount(), 4);
    setViewportAntialiasing(Antialiasing::Off);
    QCOMPARE(viewportSampleCount(), 0);
    setViewportAntialiasing(Antialiasing::Automatic);
    const QString renderer = openGlRendererName();
    QVERIFY2(!renderer.isEmpty(), "no OpenGL context could be made");
    QCOMPARE(viewportSampleCount(), isSoftwareRenderer(renderer) ? 0 : 4);
    setViewportAntialiasing(before);

    // The views of this test run on the renderer the suite runs on (llvmpipe under Xvfb): the
    // window asked for what the automatic choice says.
    QVERIFY2(f.widget || f.open(), "the render window is not available");
    QCOMPARE(f.widget->renderWindow()->requestedFormat().samples(),
             isSoftwareRenderer(renderer) ? 0 : 4);
}

void TestViewportRendering::captureAfterAnActionShowsIt()
{
    QVERIFY2(f.widget || f.open(), "the render window is not available");
    f.document.resetContent(makeSampleHumanoid());
    f.widget->showQuad();
    f.widget->setBonesVisible(true);
    f.widget->setMeshVisible(true);
    f.widget->frameAll();
    const QImage withMesh = f.capture();
    // The frame captured after hiding the mesh is the first one without it, complete.
    const QImage next =
        f.widget->captureNextFrame(10000, [this] { f.widget->setMeshVisible(false); });
    const QImage settled = f.capture();
    QVERIFY(!next.isNull());
    QCOMPARE(differingPixels(next, settled), 0);
    QVERIFY(differingPixels(next, withMesh) > 1000);
    // A region reads back just that part of the same frame.
    const QRect region(100, 80, 64, 48);
    const QImage part = f.widget->captureNextFrame(
        10000, [this] { f.widget->setMeshVisible(true); }, region);
    QCOMPARE(part.size(), region.size());
    f.widget->setMeshVisible(true);
}

QTEST_MAIN(TestViewportRendering)
#include "tst_viewportrendering.moc"
