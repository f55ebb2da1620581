#include "closedsurfaces.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <numeric>

namespace marionette {

namespace {

/// One id per distinct position (bit-exact floats; -0 and +0 alike): seams welded.
std::vector<std::uint32_t> weldedIds(std::span<const float> positions)
{
    const std::size_t count = positions.size() / 3;
    auto key = [&](std::size_t v) {
        std::array<std::uint32_t, 3> bits{};
        for (int k = 0; k < 3; ++k) {
            const float value = positions[3 * v + k] == 0.0f ? 0.0f : positions[3 * v + k];
            std::memcpy(&bits[k], &value, sizeof(float));
        }
        return bits;
    };
    std::vector<std::uint32_t> order(count);
    std::iota(order.begin(), order.end(), 0u);
    std::sort(order.begin(), order.end(),
              [&](std::uint32_t a, std::uint32_t b) { return key(a) < key(b); });
    std::vector<std::uint32_t> ids(count);
    std::uint32_t next = 0;
    for (std::size_t i = 0; i < count; ++i) {
        if (i > 0 && key(order[i]) != key(order[i - 1]))
            ++next;
        ids[order[i]] = next;
    }
    return ids;
}

std::uint32_t findRoot(std::vector<std::uint32_t> &parent, std::uint32_t x)
{
    while (parent[x] != x) {
        parent[x] = parent[parent[x]];
        x = parent[x];
    }
    return x;
}

} // namespace

void ClosedSurfaces::analyse(std::span<const float> positions,
                             std::span<const std::uint32_t> triangles)
{
    const std::size_t triangleCount = triangles.size() / 3;
    const std::vector<std::uint32_t> weld = weldedIds(positions);

    // Every directed edge of a non-degenerate triangle: (low, high) welded ends, whether it
    // runs low → high, and its triangle.
    struct Edge
    {
        std::uint64_t key;
        std::uint32_t triangle;
        bool forward;
    };
    std::vector<Edge> edges;
    edges.reserve(triangles.size());
    std::vector<std::uint8_t> degenerate(triangleCount, 0);
    for (std::size_t t = 0; t < triangleCount; ++t) {
        const std::uint32_t a = weld[triangles[3 * t]];
        const std::uint32_t b = weld[triangles[3 * t + 1]];
        const std::uint32_t c = weld[triangles[3 * t + 2]];
        if (a == b || b == c || a == c) {
            degenerate[t] = 1;
            continue;
        }
        for (auto [from, to] : {std::pair{a, b}, std::pair{b, c}, std::pair{c, a}}) {
            const std::uint32_t low = std::min(from, to);
            const std::uint32_t high = std::max(from, to);
            edges.push_back({(std::uint64_t(low) << 32) | high, std::uint32_t(t), from == low});
        }
    }
    std::sort(edges.begin(), edges.end(),
              [](const Edge &x, const Edge &y) { return x.key < y.key; });

    // Triangles that share an edge are one part; a part with an edge not shared by exactly
    // two oppositely wound triangles is open (or non-manifold, or inconsistently wound).
    std::vector<std::uint32_t> parent(triangleCount);
    std::iota(parent.begin(), parent.end(), 0u);
    std::vector<std::uint8_t> open(triangleCount, 0);
    for (std::size_t i = 0; i < edges.size();) {
        std::size_t j = i + 1;
        while (j < edges.size() && edges[j].key == edges[i].key)
            ++j;
        const bool closedEdge = j - i == 2 && edges[i].forward != edges[i + 1].forward;
        for (std::size_t k = i; k < j; ++k) {
            if (!closedEdge)
                open[edges[k].triangle] = 1;
            const std::uint32_t ra = findRoot(parent, edges[i].triangle);
            const std::uint32_t rb = findRoot(parent, edges[k].triangle);
            if (ra != rb)
                parent[rb] = ra;
        }
        i = j;
    }
    std::vector<std::uint8_t> openRoot(triangleCount, 0);
    for (std::size_t t = 0; t < triangleCount; ++t) {
        if (open[t] || degenerate[t])
            openRoot[findRoot(parent, std::uint32_t(t))] = 1;
    }
    // Closed parts numbered densely.
    std::vector<std::uint32_t> number(triangleCount, kOpen);
    m_component.assign(triangleCount, kOpen);
    m_componentCount = 0;
    for (std::size_t t = 0; t < triangleCount; ++t) {
        const std::uint32_t root = findRoot(parent, std::uint32_t(t));
        if (openRoot[root])
            continue;
        if (number[root] == kOpen)
            number[root] = std::uint32_t(m_componentCount++);
        m_component[t] = number[root];
    }
    m_culling.assign(triangleCount, Culling::None);
    reorient(positions, triangles);
}

bool ClosedSurfaces::reorient(std::span<const float> positions,
                              std::span<const std::uint32_t> triangles)
{
    const std::size_t triangleCount = std::min(m_component.size(), triangles.size() / 3);
    if (m_componentCount == 0)
        return false;
    // Six times the enclosed volume, by the divergence theorem: positive when the winding is
    // counter-clockwise seen from outside. Against the sum of the terms' magnitudes, for "too
    // flat to tell" (a closed sheet folded onto itself stays two-sided).
    std::vector<double> volume(m_componentCount, 0.0);
    std::vector<double> magnitude(m_componentCount, 0.0);
    for (std::size_t t = 0; t < triangleCount; ++t) {
        const std::uint32_t part = m_component[t];
        if (part == kOpen)
            continue;
        const float *p0 = &positions[3 * std::size_t(triangles[3 * t])];
        const float *p1 = &positions[3 * std::size_t(triangles[3 * t + 1])];
        const float *p2 = &positions[3 * std::size_t(triangles[3 * t + 2])];
        const double cx = double(p1[1]) * p2[2] - double(p1[2]) * p2[1];
        const double cy = double(p1[2]) * p2[0] - double(p1[0]) * p2[2];
        const double cz = double(p1[0]) * p2[1] - double(p1[1]) * p2[0];
        const double term = p0[0] * cx + p0[1] * cy + p0[2] * cz;
        volume[part] += term;
        magnitude[part] += std::abs(term);
    }
    bool changed = false;
    for (std::size_t t = 0; t < triangleCount; ++t) {
        const std::uint32_t part = m_component[t];
        Culling side = Culling::None;
        if (part != kOpen && std::abs(volume[part]) > 1e-6 * magnitude[part])
            side = volume[part] > 0 ? Culling::Back : Culling::Front;
        if (m_culling[t] != side) {
            m_culling[t] = side;
            changed = true;
        }
    }
    return changed;
}

} // namespace marionette
