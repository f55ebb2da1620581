#include "primitives.h"

#include "meshsoup.h"
#include "modellingtr.h"
#include "smoothingnormals.h"

#include "model/documentcontent.h"
#include "model/io/ms3dfile.h"

#include <QCoreApplication>

#include <cmath>
#include <map>
#include <vector>

namespace marionette {

namespace {

QString rangeProblem(const char *what, int value, int lo, int hi)
{
    if (value >= lo && value <= hi)
        return {};
    return QCoreApplication::translate("Modelling", "%1 must be between %2 and %3 (it is %4).")
        .arg(Modelling::tr(what))
        .arg(lo)
        .arg(hi)
        .arg(value);
}

OpenMesh::Vec2f uv(double u, double t)
{
    return OpenMesh::Vec2f(float(u), float(t));
}

/// Puts a primitive's vertices and triangles into a soup of the document, placed and grouped.
class PrimitiveBuilder
{
public:
    PrimitiveBuilder(const DocumentContent &content, const PrimitivePlacement &placement)
        : m_soup(content), m_placement(placement)
    {}

    /// Vertex at `p` of the unit primitive (centred on the origin, extent 1 along each axis).
    int vertex(const Eigen::Vector3d &p)
    {
        const Eigen::Vector3d q = m_placement.centre + m_placement.size.cwiseProduct(p);
        SoupVertex v;
        v.position = OpenMesh::Vec3f(float(q.x()), float(q.y()), float(q.z()));
        const int index = m_soup.addVertex(v);
        m_vertices.push_back(index);
        return index;
    }

    /// Triangle (a, b, c) with corner UVs; `outwards`: rewound if its normal points towards the
    /// centre (every closed primitive here is convex).
    void triangle(int a, int b, int c, OpenMesh::Vec2f ua, OpenMesh::Vec2f ub, OpenMesh::Vec2f uc,
                  std::uint8_t smoothing, bool outwards = true)
    {
        const OpenMesh::Vec3f &pa = m_soup.vertices[a].position;
        const OpenMesh::Vec3f &pb = m_soup.vertices[b].position;
        const OpenMesh::Vec3f &pc = m_soup.vertices[c].position;
        if (outwards) {
            const OpenMesh::Vec3f n = triangleNormal(pa, pb, pc);
            const OpenMesh::Vec3f centre(float(m_placement.centre.x()),
                                         float(m_placement.centre.y()),
                                         float(m_placement.centre.z()));
            if ((n | ((pa + pb + pc) / 3.0f - centre)) < 0.0f) {
                std::swap(b, c);
                std::swap(ub, uc);
            }
        }
        SoupTriangle t;
        t.corners[0] = {a, {0, 0, 0}, ua};
        t.corners[1] = {b, {0, 0, 0}, ub};
        t.corners[2] = {c, {0, 0, 0}, uc};
        t.smoothing = smoothing;
        m_triangles.push_back(m_soup.addTriangle(t));
    }

    /// Refusal for a model that would not fit MS3D with `vertices` and `triangles` more.
    QString fitProblem(int vertices, int triangles, const char *hint) const
    {
        const int v = m_soup.liveVertexCount() + vertices;
        const int t = m_soup.liveTriangleCount() + triangles;
        if (v <= Ms3dLimits::MaxVertices && t <= Ms3dLimits::MaxTriangles)
            return {};
        return QCoreApplication::translate("Modelling",
                                           "The model would have %1 vertices and %2 triangles; "
                                           "MS3D files hold at most %3 of each. %4")
            .arg(v)
            .arg(t)
            .arg(Ms3dLimits::MaxVertices)
            .arg(Modelling::tr(hint));
    }

    QString groupProblem() const
    {
        if (m_placement.group < -1 || m_placement.group >= static_cast<int>(m_soup.groups.size()))
            return Modelling::tr("The group for the new primitive does not exist.");
        return {};
    }

    MeshEditResult finish(const char *groupBase, const QString &text)
    {
        const int group =
            m_placement.group >= 0 ? m_placement.group : m_soup.addGroup(Modelling::tr(groupBase));
        for (int t : m_triangles) {
            m_soup.triangles[t].group = group;
            m_soup.recomputeNormalsOf(t);
        }
        return m_soup.finish(text, m_vertices, m_triangles);
    }

private:
    MeshSoup m_soup;
    PrimitivePlacement m_placement;
    std::vector<int> m_vertices;
    std::vector<int> m_triangles;
};

/// The common checks; empty when the primitive can be made.
QString refusal(const PrimitiveBuilder &builder, const QString &parameters,
                const PrimitivePlacement &placement, bool plane = false,
                ReferenceView facing = ReferenceView::Front)
{
    if (!parameters.isEmpty())
        return parameters;
    if (const QString p = placementProblem(placement, plane, facing); !p.isEmpty())
        return p;
    return builder.groupProblem();
}

} // namespace

QString primitiveProblem(const SphereParameters &p)
{
    QString problem =
        rangeProblem(QT_TRANSLATE_NOOP("Modelling", "The number of slices"), p.slices, 3, 128);
    if (problem.isEmpty())
        problem =
            rangeProblem(QT_TRANSLATE_NOOP("Modelling", "The number of stacks"), p.stacks, 2, 128);
    return problem;
}

QString primitiveProblem(const GeoSphereParameters &p)
{
    return rangeProblem(QT_TRANSLATE_NOOP("Modelling", "The number of subdivisions"),
                        p.subdivisions, 0, 5);
}

QString primitiveProblem(const CylinderParameters &p)
{
    QString problem =
        rangeProblem(QT_TRANSLATE_NOOP("Modelling", "The number of sides"), p.sides, 3, 128);
    if (problem.isEmpty())
        problem =
            rangeProblem(QT_TRANSLATE_NOOP("Modelling", "The number of stacks"), p.stacks, 1, 128);
    return problem;
}

QString primitiveProblem(const PlaneParameters &p)
{
    return rangeProblem(QT_TRANSLATE_NOOP("Modelling", "The number of divisions"), p.divisions, 1,
                        128);
}

QString placementProblem(const PrimitivePlacement &placement, bool plane, ReferenceView facing)
{
    if (!placement.centre.allFinite() || !placement.size.allFinite())
        return Modelling::tr("The position or size of the primitive is not a finite number.");
    for (int axis = 0; axis < 3; ++axis) {
        const bool depth = plane && axis == (facing == ReferenceView::Front  ? 2
                                             : facing == ReferenceView::Side ? 0
                                                                             : 1);
        if (!depth && !(placement.size[axis] > 0.0))
            return Modelling::tr(
                "The size of the primitive must be greater than zero along each axis.");
    }
    return {};
}

MeshEditResult addSphere(const DocumentContent &content, const SphereParameters &p,
                         const PrimitivePlacement &placement)
{
    PrimitiveBuilder b(content, placement);
    if (const QString r = refusal(b, primitiveProblem(p), placement); !r.isEmpty())
        return MeshEditResult::refused(r);
    const int vertices = 2 + (p.stacks - 1) * p.slices;
    const int triangles = 2 * p.slices * (p.stacks - 1);
    if (const QString r = b.fitProblem(
            vertices, triangles, QT_TRANSLATE_NOOP("Modelling", "Use fewer slices or stacks."));
        !r.isEmpty())
        return MeshEditResult::refused(r);
    // Rings from the top (t = 0, the top of the image) down; u once around.
    const int top = b.vertex({0, 0.5, 0});
    std::vector<int> ring((p.stacks - 1) * p.slices);
    for (int i = 1; i < p.stacks; ++i) {
        const double phi = M_PI * i / p.stacks;
        for (int j = 0; j < p.slices; ++j) {
            const double theta = 2.0 * M_PI * j / p.slices;
            ring[(i - 1) * p.slices + j] =
                b.vertex(0.5 * Eigen::Vector3d(std::sin(phi) * std::cos(theta), std::cos(phi),
                                               -std::sin(phi) * std::sin(theta)));
        }
    }
    const int bottom = b.vertex({0, -0.5, 0});
    auto at = [&](int i, int j) { return ring[(i - 1) * p.slices + j % p.slices]; };
    for (int j = 0; j < p.slices; ++j) {
        const double u0 = double(j) / p.slices, u1 = double(j + 1) / p.slices;
        const double tFirst = 1.0 / p.stacks, tLast = double(p.stacks - 1) / p.stacks;
        b.triangle(top, at(1, j), at(1, j + 1), uv(0.5 * (u0 + u1), 0), uv(u0, tFirst),
                   uv(u1, tFirst), 1);
        for (int i = 1; i + 1 < p.stacks; ++i) {
            const double t0 = double(i) / p.stacks, t1 = double(i + 1) / p.stacks;
            b.triangle(at(i, j), at(i + 1, j), at(i + 1, j + 1), uv(u0, t0), uv(u0, t1), uv(u1, t1),
                       1);
            b.triangle(at(i, j), at(i + 1, j + 1), at(i, j + 1), uv(u0, t0), uv(u1, t1), uv(u1, t0),
                       1);
        }
        b.triangle(bottom, at(p.stacks - 1, j + 1), at(p.stacks - 1, j), uv(0.5 * (u0 + u1), 1),
                   uv(u1, tLast), uv(u0, tLast), 1);
    }
    return b.finish(QT_TRANSLATE_NOOP("Modelling", "Sphere"), Modelling::tr("Add sphere"));
}

MeshEditResult addGeoSphere(const DocumentContent &content, const GeoSphereParameters &p,
                            const PrimitivePlacement &placement)
{
    PrimitiveBuilder b(content, placement);
    if (const QString r = refusal(b, primitiveProblem(p), placement); !r.isEmpty())
        return MeshEditResult::refused(r);
    const int faces = 20 << (2 * p.subdivisions);
    if (const QString r = b.fitProblem(faces / 2 + 2, faces,
                                       QT_TRANSLATE_NOOP("Modelling", "Use fewer subdivisions."));
        !r.isEmpty())
        return MeshEditResult::refused(r);
    // The icosahedron, then each triangle split in four at its edge midpoints (shared through
    // an edge map), every point pushed out onto the sphere.
    const double g = (1.0 + std::sqrt(5.0)) / 2.0;
    std::vector<Eigen::Vector3d> points = {{-1, g, 0}, {1, g, 0}, {-1, -g, 0}, {1, -g, 0},
                                           {0, -1, g}, {0, 1, g}, {0, -1, -g}, {0, 1, -g},
                                           {g, 0, -1}, {g, 0, 1}, {-g, 0, -1}, {-g, 0, 1}};
    std::vector<std::array<int, 3>> tris = {
        {0, 11, 5},  {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
        {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
        {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
    for (Eigen::Vector3d &q : points)
        q.normalize();
    for (int s = 0; s < p.subdivisions; ++s) {
        std::map<std::pair<int, int>, int> midpoint;
        auto mid = [&](int a, int c) {
            const auto key = std::minmax(a, c);
            const auto it = midpoint.find(key);
            if (it != midpoint.end())
                return it->second;
            points.push_back((points[a] + points[c]).normalized());
            return midpoint[key] = static_cast<int>(points.size()) - 1;
        };
        std::vector<std::array<int, 3>> next;
        next.reserve(4 * tris.size());
        for (const auto &t : tris) {
            const int ab = mid(t[0], t[1]), bc = mid(t[1], t[2]), ca = mid(t[2], t[0]);
            next.push_back({t[0], ab, ca});
            next.push_back({t[1], bc, ab});
            next.push_back({t[2], ca, bc});
            next.push_back({ab, bc, ca});
        }
        tris = std::move(next);
    }
    std::vector<int> index(points.size());
    for (size_t i = 0; i < points.size(); ++i)
        index[i] = b.vertex(0.5 * points[i]);
    // Spherical UVs per corner; a triangle across the seam gets its small u's wrapped by one,
    // a pole corner the mean u of the other two.
    for (const auto &t : tris) {
        double u[3], tt[3];
        for (int k = 0; k < 3; ++k) {
            const Eigen::Vector3d &q = points[t[k]];
            u[k] = 0.5 + std::atan2(-q.z(), q.x()) / (2.0 * M_PI);
            tt[k] = std::acos(std::clamp(q.y(), -1.0, 1.0)) / M_PI;
        }
        const double lo = std::min({u[0], u[1], u[2]}), hi = std::max({u[0], u[1], u[2]});
        for (int k = 0; k < 3 && hi - lo > 0.5; ++k) {
            if (u[k] < 0.5)
                u[k] += 1.0;
        }
        for (int k = 0; k < 3; ++k) {
            if (std::abs(points[t[k]].y()) > 1.0 - 1e-9)
                u[k] = 0.5 * (u[(k + 1) % 3] + u[(k + 2) % 3]);
        }
        b.triangle(index[t[0]], index[t[1]], index[t[2]], uv(u[0], tt[0]), uv(u[1], tt[1]),
                   uv(u[2], tt[2]), 1);
    }
    return b.finish(QT_TRANSLATE_NOOP("Modelling", "GeoSphere"), Modelling::tr("Add geosphere"));
}

MeshEditResult addBox(const DocumentContent &content, const BoxParameters &,
                      const PrimitivePlacement &placement)
{
    PrimitiveBuilder b(content, placement);
    if (const QString r = refusal(b, QString(), placement); !r.isEmpty())
        return MeshEditResult::refused(r);
    if (const QString r =
            b.fitProblem(8, 12, QT_TRANSLATE_NOOP("Modelling", "Delete triangles first."));
        !r.isEmpty())
        return MeshEditResult::refused(r);
    int corner[8];
    for (int i = 0; i < 8; ++i)
        corner[i] = b.vertex({i & 1 ? 0.5 : -0.5, i & 2 ? 0.5 : -0.5, i & 4 ? 0.5 : -0.5});
    auto at = [&](const Eigen::Vector3d &p) {
        return corner[(p.x() > 0 ? 1 : 0) | (p.y() > 0 ? 2 : 0) | (p.z() > 0 ? 4 : 0)];
    };
    // Each side seen from outside: screen right, screen up; normal = right × up.
    const Eigen::Vector3d X = Eigen::Vector3d::UnitX(), Y = Eigen::Vector3d::UnitY(),
                          Z = Eigen::Vector3d::UnitZ();
    const std::array<std::pair<Eigen::Vector3d, Eigen::Vector3d>, 6> sides = {
        {{-Z, Y}, {Z, Y}, {X, -Z}, {X, Z}, {X, Y}, {-X, Y}}};
    std::uint8_t smoothing = 1;
    for (const auto &[right, up] : sides) {
        const Eigen::Vector3d n = right.cross(up);
        const int bottomLeft = at(n - right - up), bottomRight = at(n + right - up),
                  topRight = at(n + right + up), topLeft = at(n - right + up);
        b.triangle(bottomLeft, bottomRight, topRight, uv(0, 1), uv(1, 1), uv(1, 0), smoothing);
        b.triangle(bottomLeft, topRight, topLeft, uv(0, 1), uv(1, 0), uv(0, 0), smoothing);
        ++smoothing;
    }
    return b.finish(QT_TRANSLATE_NOOP("Modelling", "Box"), Modelling::tr("Add box"));
}

MeshEditResult addCylinder(const DocumentContent &content, const CylinderParameters &p,
                           const PrimitivePlacement &placement)
{
    PrimitiveBuilder b(content, placement);
    if (const QString r = refusal(b, primitiveProblem(p), placement); !r.isEmpty())
        return MeshEditResult::refused(r);
    const int vertices = (p.stacks + 1) * p.sides + (p.caps ? 2 : 0);
    const int triangles = 2 * p.sides * p.stacks + (p.caps ? 2 * p.sides : 0);
    if (const QString r = b.fitProblem(
            vertices, triangles, QT_TRANSLATE_NOOP("Modelling", "Use fewer sides or stacks."));
        !r.isEmpty())
        return MeshEditResult::refused(r);
    std::vector<int> ring((p.stacks + 1) * p.sides);
    std::vector<Eigen::Vector2d> around(p.sides);
    for (int j = 0; j < p.sides; ++j) {
        const double theta = 2.0 * M_PI * j / p.sides;
        around[j] = {std::cos(theta), -std::sin(theta)};
    }
    for (int k = 0; k <= p.stacks; ++k) {
        const double y = 0.5 - double(k) / p.stacks; // from the top down
        for (int j = 0; j < p.sides; ++j)
            ring[k * p.sides + j] = b.vertex({0.5 * around[j].x(), y, 0.5 * around[j].y()});
    }
    auto at = [&](int k, int j) { return ring[k * p.sides + j % p.sides]; };
    for (int k = 0; k < p.stacks; ++k) {
        const double t0 = double(k) / p.stacks, t1 = double(k + 1) / p.stacks;
        for (int j = 0; j < p.sides; ++j) {
            const double u0 = double(j) / p.sides, u1 = double(j + 1) / p.sides;
            b.triangle(at(k, j), at(k + 1, j), at(k + 1, j + 1), uv(u0, t0), uv(u0, t1), uv(u1, t1),
                       1);
            b.triangle(at(k, j), at(k + 1, j + 1), at(k, j + 1), uv(u0, t0), uv(u1, t1), uv(u1, t0),
                       1);
        }
    }
    if (p.caps) {
        // Flat caps (their own smoothing groups), fanned from a centre vertex; planar UVs.
        const int cap[2] = {b.vertex({0, 0.5, 0}), b.vertex({0, -0.5, 0})};
        for (int side = 0; side < 2; ++side) {
            const int k = side == 0 ? 0 : p.stacks;
            for (int j = 0; j < p.sides; ++j) {
                const Eigen::Vector2d &a = around[j], &c = around[(j + 1) % p.sides];
                b.triangle(cap[side], at(k, j), at(k, j + 1), uv(0.5, 0.5),
                           uv(0.5 + 0.5 * a.x(), 0.5 + 0.5 * a.y()),
                           uv(0.5 + 0.5 * c.x(), 0.5 + 0.5 * c.y()), std::uint8_t(2 + side));
            }
        }
    }
    return b.finish(QT_TRANSLATE_NOOP("Modelling", "Cylinder"), Modelling::tr("Add cylinder"));
}

MeshEditResult addPlane(const DocumentContent &content, const PlaneParameters &p,
                        const PrimitivePlacement &placement)
{
    PrimitiveBuilder b(content, placement);
    if (const QString r = refusal(b, primitiveProblem(p), placement, true, p.facing); !r.isEmpty())
        return MeshEditResult::refused(r);
    const int n = p.divisions;
    if (const QString r = b.fitProblem((n + 1) * (n + 1), 2 * n * n,
                                       QT_TRANSLATE_NOOP("Modelling", "Use fewer divisions."));
        !r.isEmpty())
        return MeshEditResult::refused(r);
    // The view's screen axes (as the editor's cameras have them); the plane faces the camera.
    Eigen::Vector3d right = Eigen::Vector3d::UnitX(), up = Eigen::Vector3d::UnitY();
    if (p.facing == ReferenceView::Side)
        right = Eigen::Vector3d::UnitZ();
    else if (p.facing == ReferenceView::Top)
        up = -Eigen::Vector3d::UnitZ();
    std::vector<int> grid((n + 1) * (n + 1));
    for (int r = 0; r <= n; ++r) {
        for (int c = 0; c <= n; ++c)
            grid[r * (n + 1) + c] =
                b.vertex((double(c) / n - 0.5) * right + (double(r) / n - 0.5) * up);
    }
    auto at = [&](int r, int c) { return grid[r * (n + 1) + c]; };
    auto corner = [&](int r, int c) { return uv(double(c) / n, 1.0 - double(r) / n); };
    for (int r = 0; r < n; ++r) {
        for (int c = 0; c < n; ++c) {
            b.triangle(at(r, c), at(r, c + 1), at(r + 1, c + 1), corner(r, c), corner(r, c + 1),
                       corner(r + 1, c + 1), 1, false);
            b.triangle(at(r, c), at(r + 1, c + 1), at(r + 1, c), corner(r, c), corner(r + 1, c + 1),
                       corner(r + 1, c), 1, false);
        }
    }
    return b.finish(QT_TRANSLATE_NOOP("Modelling", "Plane"), Modelling::tr("Add plane"));
}

} // namespace marionette
