#include "meshslicer.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <unordered_map>

namespace marionette {

namespace {

constexpr int kBuckets = 512;

float cross2(const Eigen::Vector2f &a, const Eigen::Vector2f &b)
{
    return a.x() * b.y() - a.y() * b.x();
}

struct UnionFind
{
    std::vector<int> parent;
    explicit UnionFind(int n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
    int find(int x)
    {
        while (parent[x] != x)
            x = parent[x] = parent[parent[x]];
        return x;
    }
    void unite(int a, int b) { parent[find(a)] = find(b); }
};

} // namespace

int MeshSection::winding(const Eigen::Vector2f &p) const
{
    int w = 0;
    for (size_t i = 0; i < from.size(); ++i) {
        const Eigen::Vector2f &a = from[i];
        const Eigen::Vector2f &b = to[i];
        if (a.y() <= p.y() && b.y() > p.y()) {
            if (cross2(b - a, p - a) > 0.0f)
                ++w; // upward edge with p on its left
        } else if (a.y() > p.y() && b.y() <= p.y()) {
            if (cross2(b - a, p - a) < 0.0f)
                --w;
        }
    }
    return w;
}

bool MeshSection::contains(const Eigen::Vector2f &p) const
{
    const int w = winding(p);
    if (w > 0)
        return true;
    if (w < 0)
        return false;
    int crossings = 0;
    for (size_t i = 0; i < from.size(); ++i) {
        const Eigen::Vector2f &a = from[i];
        const Eigen::Vector2f &b = to[i];
        if ((a.y() <= p.y()) != (b.y() <= p.y())) {
            const float x = a.x() + (p.y() - a.y()) / (b.y() - a.y()) * (b.x() - a.x());
            if (x > p.x())
                ++crossings;
        }
    }
    return crossings % 2 == 1;
}

float MeshSection::exitDistance(const Eigen::Vector2f &p, const Eigen::Vector2f &dir) const
{
    // Axis-aligned rays only (the callers' directions are ±u, ±v): the crossing test is then an
    // exact half-open comparison, so a ray through a shared outline vertex counts it once.
    const int along = std::abs(dir.x()) >= std::abs(dir.y()) ? 0 : 1;
    const int across = 1 - along;
    const float sign = dir[along] >= 0.0f ? 1.0f : -1.0f;
    Eigen::Vector2f unit = Eigen::Vector2f::Zero();
    unit[along] = sign;
    std::vector<std::pair<float, int>> hits;
    for (size_t i = 0; i < from.size(); ++i) {
        const Eigen::Vector2f &a = from[i];
        const Eigen::Vector2f &b = to[i];
        if ((a[across] <= p[across]) == (b[across] <= p[across]))
            continue;
        const float x =
            a[along] + (p[across] - a[across]) / (b[across] - a[across]) * (b[along] - a[along]);
        const float t = sign * (x - p[along]);
        if (t <= 0.0f)
            continue;
        // Entering (+1) when the ray passes to the segment's left, where the solid is.
        hits.emplace_back(t, cross2(b - a, unit) > 0.0f ? 1 : -1);
    }
    std::sort(hits.begin(), hits.end());
    int w = 0;
    for (const auto &h : hits)
        w -= h.second; // the winding at p is what the crossings to infinity undo
    if (w <= 0) {
        // Not inside by winding (open or flipped parts): fall back to parity.
        return hits.size() % 2 == 1 ? hits.front().first : 0.0f;
    }
    for (const auto &h : hits) {
        w += h.second;
        if (w <= 0)
            return h.first;
    }
    return std::numeric_limits<float>::infinity();
}

Eigen::Vector2f MeshSection::closestOutlinePoint(const Eigen::Vector2f &p) const
{
    Eigen::Vector2f best = p;
    float bestDistance = std::numeric_limits<float>::infinity();
    for (size_t i = 0; i < from.size(); ++i) {
        const Eigen::Vector2f seg = to[i] - from[i];
        const float len2 = seg.squaredNorm();
        const float t = len2 > 0.0f ? std::clamp((p - from[i]).dot(seg) / len2, 0.0f, 1.0f) : 0.0f;
        const Eigen::Vector2f q = from[i] + t * seg;
        const float d = (q - p).squaredNorm();
        if (d < bestDistance) {
            bestDistance = d;
            best = q;
        }
    }
    return best;
}

std::vector<MeshSection::Cluster> MeshSection::clusters(float cell) const
{
    std::vector<Cluster> result;
    if (from.empty() || !(cell > 0.0f))
        return result;
    Eigen::AlignedBox2f box;
    for (size_t i = 0; i < from.size(); ++i) {
        box.extend(from[i]);
        box.extend(to[i]);
    }
    // Keep the grid small whatever the caller asks for.
    const Eigen::Vector2f size = box.sizes();
    cell = std::max({cell, size.x() / 1024.0f, size.y() / 1024.0f});
    const int nx = int(size.x() / cell) + 3;
    const auto key = [&](const Eigen::Vector2f &q) {
        const int ix = int((q.x() - box.min().x()) / cell) + 1;
        const int iy = int((q.y() - box.min().y()) / cell) + 1;
        return iy * nx + ix;
    };
    std::unordered_map<int, int> cells; // grid cell -> dense index
    std::vector<int> cellOfSegment(from.size());
    std::vector<int> cellKeys;
    const auto mark = [&](const Eigen::Vector2f &q) {
        const int k = key(q);
        const auto [it, inserted] = cells.emplace(k, int(cellKeys.size()));
        if (inserted)
            cellKeys.push_back(k);
        return it->second;
    };
    for (size_t i = 0; i < from.size(); ++i) {
        const Eigen::Vector2f seg = to[i] - from[i];
        const int steps = std::max(1, int(std::ceil(seg.norm() / (0.5f * cell))));
        for (int s = 0; s <= steps; ++s)
            mark(from[i] + seg * (float(s) / steps));
        cellOfSegment[i] = mark(0.5f * (from[i] + to[i]));
    }
    UnionFind uf(int(cellKeys.size()));
    for (size_t c = 0; c < cellKeys.size(); ++c) {
        const int k = cellKeys[c];
        for (int dy = -1; dy <= 1; ++dy) {
            for (int dx = -1; dx <= 1; ++dx) {
                const auto it = cells.find(k + dy * nx + dx);
                if (it != cells.end())
                    uf.unite(int(c), it->second);
            }
        }
    }
    std::unordered_map<int, int> clusterOfRoot;
    for (size_t i = 0; i < from.size(); ++i) {
        const int root = uf.find(cellOfSegment[i]);
        const auto [it, inserted] = clusterOfRoot.emplace(root, int(result.size()));
        if (inserted)
            result.emplace_back();
        Cluster &c = result[it->second];
        const float len = (to[i] - from[i]).norm();
        c.centroid += len * 0.5f * (from[i] + to[i]);
        c.length += len;
        c.box.extend(from[i]);
        c.box.extend(to[i]);
    }
    for (Cluster &c : result) {
        if (c.length > 0.0f)
            c.centroid /= c.length;
        else
            c.centroid = c.box.center();
    }
    std::sort(result.begin(), result.end(),
              [](const Cluster &a, const Cluster &b) { return a.length > b.length; });
    return result;
}

MeshSlicer::MeshSlicer(std::vector<Eigen::Vector3f> points,
                       std::vector<std::array<int, 3>> triangles)
    : m_points(std::move(points)), m_triangles(std::move(triangles))
{
    for (const Eigen::Vector3f &p : m_points)
        m_bounds.extend(p);
}

void MeshSlicer::transform(const Eigen::Matrix3f &linear, const Eigen::Vector3f &translation)
{
    m_bounds.setEmpty();
    for (Eigen::Vector3f &p : m_points) {
        p = linear * p + translation;
        m_bounds.extend(p);
    }
    // New axis i = s · old axis j + t: the buckets of axis j serve axis i unchanged (reversed
    // when s < 0), so a turn by quarter turns and a uniform scale cost no rebuild.
    std::array<AxisIndex, 3> remapped;
    for (int i = 0; i < 3; ++i) {
        int source = -1;
        for (int j = 0; j < 3; ++j) {
            if (linear(i, j) != 0.0f) {
                if (source >= 0) {
                    source = -2;
                    break;
                }
                source = j;
            }
        }
        if (source < 0 || !m_index[source].built)
            continue;
        const float scale = linear(i, source);
        AxisIndex index = m_index[source];
        const float end = index.lo + kBuckets * index.width;
        index.lo = scale > 0 ? scale * index.lo + translation[i] : scale * end + translation[i];
        index.width = std::abs(scale) * index.width;
        index.reversed = scale > 0 ? index.reversed : !index.reversed;
        remapped[i] = std::move(index);
    }
    m_index = std::move(remapped);
}

void MeshSlicer::buildIndex(int axis) const
{
    AxisIndex &index = m_index[axis];
    index.lo = m_bounds.min()[axis];
    const float extent = m_bounds.max()[axis] - index.lo;
    index.width = extent > 0.0f ? extent / kBuckets : 1.0f;
    const auto bucket = [&](float x) {
        return std::clamp(int((x - index.lo) / index.width), 0, kBuckets - 1);
    };
    std::vector<std::pair<int, int>> ranges(m_triangles.size());
    index.start.assign(kBuckets + 1, 0);
    for (size_t t = 0; t < m_triangles.size(); ++t) {
        const auto &tri = m_triangles[t];
        const float a = m_points[tri[0]][axis], b = m_points[tri[1]][axis],
                    c = m_points[tri[2]][axis];
        // Padded by a hair so a triangle ending exactly on a bucket boundary is in both buckets
        // (the boundaries move by rounding when transform() remaps the index).
        const float pad = 1e-4f * index.width;
        ranges[t] = {bucket(std::min({a, b, c}) - pad), bucket(std::max({a, b, c}) + pad)};
        for (int k = ranges[t].first; k <= ranges[t].second; ++k)
            ++index.start[k + 1];
    }
    for (int k = 0; k < kBuckets; ++k)
        index.start[k + 1] += index.start[k];
    index.triangles.resize(index.start[kBuckets]);
    std::vector<int> fill(index.start.begin(), index.start.end() - 1);
    for (size_t t = 0; t < m_triangles.size(); ++t) {
        for (int k = ranges[t].first; k <= ranges[t].second; ++k)
            index.triangles[fill[k]++] = int(t);
    }
    index.built = true;
}

MeshSection MeshSlicer::section(int axis, float value) const
{
    MeshSection s;
    s.axis = axis;
    s.value = value;
    if (m_triangles.empty() || value < m_bounds.min()[axis] || value > m_bounds.max()[axis])
        return s;
    if (!m_index[axis].built)
        buildIndex(axis);
    const AxisIndex &index = m_index[axis];
    int b = std::clamp(int((value - index.lo) / index.width), 0, kBuckets - 1);
    if (index.reversed)
        b = kBuckets - 1 - b;
    const int u = (axis + 1) % 3;
    const int v = (axis + 2) % 3;
    for (int k = index.start[b]; k < index.start[b + 1]; ++k) {
        const auto &tri = m_triangles[index.triangles[k]];
        float d[3];
        for (int i = 0; i < 3; ++i)
            d[i] = m_points[tri[i]][axis] - value;
        // A corner on the plane counts as above it, so every crossing triangle has two edges
        // with a sign change.
        const bool above[3] = {d[0] >= 0.0f, d[1] >= 0.0f, d[2] >= 0.0f};
        if (above[0] == above[1] && above[1] == above[2])
            continue;
        Eigen::Vector2f ends[2];
        int n = 0;
        for (int e = 0; e < 3; ++e) {
            int i = e, j = (e + 1) % 3;
            if (above[i] == above[j])
                continue;
            // Canonical order (lower vertex index first) so neighbours get identical points.
            if (tri[j] < tri[i])
                std::swap(i, j);
            const float t = d[i] / (d[i] - d[j]);
            const Eigen::Vector3f q = m_points[tri[i]] + t * (m_points[tri[j]] - m_points[tri[i]]);
            ends[n++] = Eigen::Vector2f(q[u], q[v]);
        }
        if (n != 2 || ends[0] == ends[1])
            continue;
        // Orient along axis × normal: anticlockwise loops around the solid in (u, v).
        const Eigen::Vector3f normal =
            (m_points[tri[1]] - m_points[tri[0]]).cross(m_points[tri[2]] - m_points[tri[0]]);
        Eigen::Vector3f axisVector = Eigen::Vector3f::Zero();
        axisVector[axis] = 1.0f;
        const Eigen::Vector3f t3 = axisVector.cross(normal);
        const Eigen::Vector2f t2(t3[u], t3[v]);
        if ((ends[1] - ends[0]).dot(t2) < 0.0f)
            std::swap(ends[0], ends[1]);
        s.from.push_back(ends[0]);
        s.to.push_back(ends[1]);
    }
    return s;
}

} // namespace marionette
