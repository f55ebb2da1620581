#include "openmeshtriangulation.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace marionette {
namespace {

// Ear clipping, written here because nothing installed does it: Qt's triangulator is private
// API, OpenMesh only fans, CGAL would be a large dependency for one function. The speed-ups are
// the usual ones (mapbox/earcut's idea of a z-order lookup): only reflex (or flat) corners can
// lie inside an ear (the corner of a blocking chain farthest from the cut is one), such corners
// only ever become convex as ears are cut, and they are kept sorted by a Morton key so that an
// ear looks only at the ones whose key falls in its bounding box. Tried and measured worse on
// the test outlines (tst_openmeshtriangulation, and random stars and spirals): a uniform grid
// instead of the keys, BIGMIN jumps over keys outside the box, cutting the sharpest ear first
// from a priority queue.

// Work buffers reused across calls: an import triangulates up to millions of quads.
struct Work
{
    std::vector<double> xy;
    std::vector<int> prev, next;
    std::vector<std::uint32_t> key; ///< Morton key per reflex slot (sorted)
    std::vector<int> corner;        ///< corner of each reflex slot
    std::vector<int> slotOf;        ///< reflex slot of each corner, -1 when convex
    std::vector<int> alive;         ///< "next live slot" links (union-find with path halving)
};

thread_local Work t_work;

constexpr std::uint64_t kMinimumBudget = std::uint64_t(1) << 24;
constexpr std::uint64_t kBudgetPerCorner = 256;

std::uint32_t spreadBits(std::uint32_t v)
{
    v &= 0xffff;
    v = (v | (v << 8)) & 0x00ff00ff;
    v = (v | (v << 4)) & 0x0f0f0f0f;
    v = (v | (v << 2)) & 0x33333333;
    v = (v | (v << 1)) & 0x55555555;
    return v;
}

class EarClipper
{
public:
    EarClipper(Work &w, int n, const std::atomic<bool> *cancel)
        : m_w(w), m_n(n), m_cancel(cancel),
          m_budget(kMinimumBudget + kBudgetPerCorner * std::uint64_t(n))
    {}

    Triangulation run(std::vector<std::array<int, 3>> &out)
    {
        const size_t before = out.size();
        initRing();
        initReflex();
        int ear = 0;
        int stop = ear;
        int remaining = m_n;
        while (remaining > 3) {
            if ((++m_calls & 1023) == 0 && m_cancel && m_cancel->load(std::memory_order_relaxed)) {
                out.resize(before);
                return Triangulation::Cancelled;
            }
            if (m_work > m_budget) {
                fan(ear, out);
                return Triangulation::Fanned;
            }
            const int a = m_w.prev[ear];
            const int c = m_w.next[ear];
            if (isEar(a, ear, c)) {
                out.push_back({a, ear, c});
                m_w.next[a] = c;
                m_w.prev[c] = a;
                --remaining;
                update(a);
                update(c);
                // The neighbours' angles changed; going on from c (not past it) walks runs of
                // flat corners once instead of once per ear.
                ear = c;
                stop = ear;
                continue;
            }
            ear = m_w.next[ear];
            if (ear == stop && clipFlatCorner(&ear, out)) {
                --remaining;
                stop = ear;
                continue;
            }
            if (ear == stop) { // a whole turn without an ear: not a simple outline
                fan(ear, out);
                return Triangulation::Fanned;
            }
        }
        out.push_back({m_w.prev[ear], ear, m_w.next[ear]});
        return Triangulation::EarClipped;
    }

private:
    const double *at(int i) const { return &m_w.xy[2 * size_t(i)]; }

    double cross(int a, int b, int c) const
    {
        const double *pa = at(a), *pb = at(b), *pc = at(c);
        return (pb[0] - pa[0]) * (pc[1] - pa[1]) - (pb[1] - pa[1]) * (pc[0] - pa[0]);
    }

    std::uint32_t cell(double v, double lo) const
    {
        return static_cast<std::uint32_t>(std::clamp((v - lo) * m_keyScale, 0.0, 65535.0));
    }
    std::uint32_t keyOf(double x, double y) const
    {
        return spreadBits(cell(x, m_minX)) | (spreadBits(cell(y, m_minY)) << 1);
    }

    void initRing()
    {
        m_w.prev.resize(m_n);
        m_w.next.resize(m_n);
        for (int i = 0; i < m_n; ++i) {
            m_w.prev[i] = i == 0 ? m_n - 1 : i - 1;
            m_w.next[i] = i + 1 == m_n ? 0 : i + 1;
        }
    }

    void initReflex()
    {
        m_minX = m_minY = HUGE_VAL;
        double maxX = -HUGE_VAL, maxY = -HUGE_VAL;
        for (int i = 0; i < m_n; ++i) {
            m_minX = std::min(m_minX, at(i)[0]);
            m_minY = std::min(m_minY, at(i)[1]);
            maxX = std::max(maxX, at(i)[0]);
            maxY = std::max(maxY, at(i)[1]);
        }
        const double size = std::max(maxX - m_minX, maxY - m_minY);
        m_keyScale = size > 0 ? 65535.0 / size : 0.0;
        m_w.slotOf.assign(m_n, -1);
        m_w.corner.clear();
        for (int i = 0; i < m_n; ++i) {
            if (cross(m_w.prev[i], i, m_w.next[i]) <= 0)
                m_w.corner.push_back(i);
        }
        m_w.key.resize(m_w.corner.size());
        std::vector<std::pair<std::uint32_t, int>> sorted(m_w.corner.size());
        for (size_t s = 0; s < m_w.corner.size(); ++s)
            sorted[s] = {keyOf(at(m_w.corner[s])[0], at(m_w.corner[s])[1]), m_w.corner[s]};
        std::sort(sorted.begin(), sorted.end());
        const int m = static_cast<int>(sorted.size());
        m_w.alive.resize(size_t(m) + 1);
        for (int s = 0; s < m; ++s) {
            m_w.key[s] = sorted[s].first;
            m_w.corner[s] = sorted[s].second;
            m_w.slotOf[sorted[s].second] = s;
            m_w.alive[s] = s;
        }
        m_w.alive[m] = m; // sentinel
        m_live = m;
    }

    int live(int s)
    {
        while (m_w.alive[s] != s) {
            m_w.alive[s] = m_w.alive[m_w.alive[s]];
            s = m_w.alive[s];
        }
        return s;
    }

    // A corner whose neighbours changed: once convex it leaves the set for good.
    void update(int i)
    {
        const int s = m_w.slotOf[i];
        if (s < 0 || cross(m_w.prev[i], i, m_w.next[i]) <= 0)
            return;
        m_w.slotOf[i] = -1;
        m_w.alive[s] = s + 1;
        --m_live;
    }

    bool isEar(int a, int b, int c)
    {
        ++m_work;
        if (cross(a, b, c) <= 0)
            return false; // reflex or flat: not a triangle of the inside
        if (m_live == 0)
            return true;
        const double *pa = at(a), *pb = at(b), *pc = at(c);
        const std::uint32_t lo =
            keyOf(std::min({pa[0], pb[0], pc[0]}), std::min({pa[1], pb[1], pc[1]}));
        const std::uint32_t hi =
            keyOf(std::max({pa[0], pb[0], pc[0]}), std::max({pa[1], pb[1], pc[1]}));
        const int m = static_cast<int>(m_w.key.size());
        int s = static_cast<int>(std::lower_bound(m_w.key.begin(), m_w.key.end(), lo) -
                                 m_w.key.begin());
        for (s = live(s); s < m && m_w.key[s] <= hi; s = live(s + 1)) {
            const int p = m_w.corner[s];
            if (p == a || p == c)
                continue;
            ++m_work;
            // On or inside the triangle blocks the ear (a corner at the same position as a, b
            // or c counts as inside, so slits are not cut across).
            if (cross(a, b, p) >= 0 && cross(b, c, p) >= 0 && cross(c, a, p) >= 0)
                return false;
        }
        return true;
    }

    // No ear: a corner on the line through its neighbours (a repeated point, a straight run
    // the ears cannot reach) goes as a triangle without area, so the rest can be clipped.
    bool clipFlatCorner(int *ear, std::vector<std::array<int, 3>> &out)
    {
        int i = *ear;
        do {
            const int a = m_w.prev[i], c = m_w.next[i];
            if (cross(a, i, c) == 0) {
                out.push_back({a, i, c});
                m_w.next[a] = c;
                m_w.prev[c] = a;
                if (const int s = m_w.slotOf[i]; s >= 0) {
                    m_w.slotOf[i] = -1;
                    m_w.alive[s] = s + 1;
                    --m_live;
                }
                update(a);
                update(c);
                *ear = c;
                return true;
            }
            i = m_w.next[i];
        } while (i != *ear);
        return false;
    }

    void fan(int start, std::vector<std::array<int, 3>> &out) const
    {
        for (int u = m_w.next[start]; m_w.next[u] != start; u = m_w.next[u])
            out.push_back({start, u, m_w.next[u]});
    }

    Work &m_w;
    const int m_n;
    const std::atomic<bool> *m_cancel;
    const std::uint64_t m_budget;
    std::uint64_t m_work = 0;
    std::uint64_t m_calls = 0;
    double m_minX = 0, m_minY = 0, m_keyScale = 0;
    int m_live = 0;
};

void fanAll(int n, std::vector<std::array<int, 3>> &out)
{
    for (int i = 1; i + 1 < n; ++i)
        out.push_back({0, i, i + 1});
}

} // namespace

Triangulation triangulatePolygon(std::span<const OpenMesh::Vec3f> corners,
                                 std::vector<std::array<int, 3>> &out,
                                 const std::atomic<bool> *cancel)
{
    const int n = static_cast<int>(corners.size());
    if (n < 3)
        return Triangulation::EarClipped;
    if (n == 3) {
        out.push_back({0, 1, 2});
        return Triangulation::EarClipped;
    }
    if (cancel && cancel->load(std::memory_order_relaxed))
        return Triangulation::Cancelled;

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
    if (!(std::abs(normal[drop]) > 0)) {
        fanAll(n, out);
        return Triangulation::Fanned;
    }
    // Project onto the two other axes, ordered so that the polygon is counter-clockwise.
    const int u = (drop + 1) % 3;
    const int v = (drop + 2) % 3;
    const double sign = normal[drop] > 0 ? 1.0 : -1.0;
    Work &work = t_work;
    work.xy.resize(2 * size_t(n));
    for (int i = 0; i < n; ++i) {
        work.xy[2 * size_t(i)] = corners[i][u];
        work.xy[2 * size_t(i) + 1] = sign * corners[i][v];
    }
    return EarClipper(work, n, cancel).run(out);
}

} // namespace marionette
