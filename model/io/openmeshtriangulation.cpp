#include "openmeshtriangulation.h"

#include <cmath>

namespace marionette {
namespace {

constexpr size_t kMaxEarClippingCorners = 4096;

void fan(int n, const std::vector<int> &order, std::vector<std::array<int, 3>> &out)
{
    for (int i = 1; i + 1 < n; ++i)
        out.push_back({order[0], order[i], order[i + 1]});
}

double cross2(const double *a, const double *b, const double *c)
{
    return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
}

} // namespace

void triangulatePolygon(std::span<const OpenMesh::Vec3f> corners,
                        std::vector<std::array<int, 3>> &out)
{
    const int n = static_cast<int>(corners.size());
    if (n < 3)
        return;
    if (n == 3) {
        out.push_back({0, 1, 2});
        return;
    }
    std::vector<int> order(n);
    for (int i = 0; i < n; ++i)
        order[i] = i;
    if (corners.size() > kMaxEarClippingCorners) {
        fan(n, order, out);
        return;
    }

    // Newell normal: robust plane orientation even for concave or slightly non-planar polygons.
    double normal[3] = {0, 0, 0};
    for (int i = 0; i < n; ++i) {
        const auto &p = corners[i];
        const auto &q = corners[(i + 1) % n];
        normal[0] += (double(p[1]) - q[1]) * (double(p[2]) + q[2]);
        normal[1] += (double(p[2]) - q[2]) * (double(p[0]) + q[0]);
        normal[2] += (double(p[0]) - q[0]) * (double(p[1]) + q[1]);
    }
    int drop = 0;
    for (int k = 1; k < 3; ++k) {
        if (std::abs(normal[k]) > std::abs(normal[drop]))
            drop = k;
    }
    if (normal[drop] == 0) {
        fan(n, order, out);
        return;
    }
    // Project onto the two other axes, ordered so that the polygon is counter-clockwise.
    const int u = (drop + 1) % 3;
    const int v = (drop + 2) % 3;
    const double sign = normal[drop] > 0 ? 1.0 : -1.0;
    std::vector<double> xy(2 * n);
    for (int i = 0; i < n; ++i) {
        xy[2 * i] = corners[i][u];
        xy[2 * i + 1] = sign * corners[i][v];
    }
    auto at = [&xy](int i) { return &xy[2 * i]; };

    std::vector<int> ring = order;
    const size_t before = out.size();
    int guard = 0;
    int i = 0;
    while (ring.size() > 3) {
        const int m = static_cast<int>(ring.size());
        const int a = ring[(i + m - 1) % m], b = ring[i % m], c = ring[(i + 1) % m];
        bool ear = cross2(at(a), at(b), at(c)) > 0;
        for (int k = 0; ear && k < m; ++k) {
            const int p = ring[k];
            if (p == a || p == b || p == c)
                continue;
            // A corner on or inside the candidate triangle blocks the ear (shared positions of
            // different corners count as inside, so slits are not cut across).
            const double d1 = cross2(at(a), at(b), at(p));
            const double d2 = cross2(at(b), at(c), at(p));
            const double d3 = cross2(at(c), at(a), at(p));
            if (d1 >= 0 && d2 >= 0 && d3 >= 0)
                ear = false;
        }
        if (ear) {
            out.push_back({a, b, c});
            ring.erase(ring.begin() + (i % m));
            guard = 0;
            i = i % static_cast<int>(ring.size());
            continue;
        }
        i = (i + 1) % m;
        if (++guard > m) {
            // No ear left: self-intersecting or degenerate outline. Undo and fan the polygon.
            out.resize(before);
            fan(n, order, out);
            return;
        }
    }
    out.push_back({ring[0], ring[1], ring[2]});
}

} // namespace marionette
