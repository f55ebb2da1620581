#include "trianglebvh.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace marionette {
namespace {

constexpr int kLeafSize = 4;
constexpr int kBins = 16;
constexpr int kMaxDepth = 64;

struct Box
{
    float lo[3] = {std::numeric_limits<float>::max(), std::numeric_limits<float>::max(),
                   std::numeric_limits<float>::max()};
    float hi[3] = {-std::numeric_limits<float>::max(), -std::numeric_limits<float>::max(),
                   -std::numeric_limits<float>::max()};

    void grow(const float *p)
    {
        for (int k = 0; k < 3; ++k) {
            lo[k] = std::min(lo[k], p[k]);
            hi[k] = std::max(hi[k], p[k]);
        }
    }
    void grow(const Box &b)
    {
        for (int k = 0; k < 3; ++k) {
            lo[k] = std::min(lo[k], b.lo[k]);
            hi[k] = std::max(hi[k], b.hi[k]);
        }
    }
    float area() const
    {
        const float dx = hi[0] - lo[0], dy = hi[1] - lo[1], dz = hi[2] - lo[2];
        return dx < 0 ? 0.0f : dx * dy + dy * dz + dz * dx;
    }
};

} // namespace

void TriangleBvh::clear()
{
    m_nodes.clear();
    m_triangles.clear();
    m_original.clear();
}

void TriangleBvh::build(std::span<const float> positions, std::span<const std::uint32_t> triangles)
{
    clear();
    const size_t vertexCount = positions.size() / 3;
    std::vector<Box> boxes;
    std::vector<std::array<float, 3>> centroids;
    std::vector<std::int32_t> items;
    const size_t triangleCount = triangles.size() / 3;
    boxes.reserve(triangleCount);
    centroids.reserve(triangleCount);
    items.reserve(triangleCount);
    for (size_t t = 0; t < triangleCount; ++t) {
        const std::uint32_t *c = &triangles[3 * t];
        if (c[0] >= vertexCount || c[1] >= vertexCount || c[2] >= vertexCount)
            continue;
        Box box;
        for (int k = 0; k < 3; ++k)
            box.grow(&positions[3 * static_cast<size_t>(c[k])]);
        items.push_back(static_cast<std::int32_t>(t));
        centroids.push_back({0.5f * (box.lo[0] + box.hi[0]), 0.5f * (box.lo[1] + box.hi[1]),
                             0.5f * (box.lo[2] + box.hi[2])});
        boxes.push_back(box);
    }
    if (items.empty())
        return;
    // `items` holds indices into boxes/centroids (same numbering as the triangles kept).
    std::vector<std::int32_t> order(items.size());
    for (size_t i = 0; i < order.size(); ++i)
        order[i] = static_cast<std::int32_t>(i);

    m_nodes.reserve(2 * items.size() / kLeafSize + 1);
    m_nodes.push_back({});
    struct Task
    {
        std::int32_t node, begin, end, depth;
    };
    std::vector<Task> stack{{0, 0, static_cast<std::int32_t>(order.size()), 0}};
    while (!stack.empty()) {
        const Task task = stack.back();
        stack.pop_back();
        Box bounds, centroidBounds;
        for (std::int32_t i = task.begin; i < task.end; ++i) {
            bounds.grow(boxes[order[i]]);
            centroidBounds.grow(centroids[order[i]].data());
        }
        Node &node = m_nodes[task.node];
        std::copy(bounds.lo, bounds.lo + 3, node.lo);
        std::copy(bounds.hi, bounds.hi + 3, node.hi);
        const std::int32_t count = task.end - task.begin;
        int axis = 0;
        for (int k = 1; k < 3; ++k) {
            if (centroidBounds.hi[k] - centroidBounds.lo[k] >
                centroidBounds.hi[axis] - centroidBounds.lo[axis])
                axis = k;
        }
        const float extent = centroidBounds.hi[axis] - centroidBounds.lo[axis];
        if (count <= kLeafSize || !(extent > 0.0f) || task.depth >= kMaxDepth - 2) {
            node.first = task.begin;
            node.count = count;
            continue;
        }
        // Binned SAH along the widest centroid axis.
        std::array<Box, kBins> binBox;
        std::array<int, kBins> binCount{};
        const float scale = kBins / extent;
        auto binOf = [&](std::int32_t item) {
            // Clamped as a float first: a NaN or huge value must not reach the int conversion.
            const float f = (centroids[item][axis] - centroidBounds.lo[axis]) * scale;
            return f >= 0.0f ? (f < float(kBins) ? static_cast<int>(f) : kBins - 1) : 0;
        };
        for (std::int32_t i = task.begin; i < task.end; ++i) {
            const int b = binOf(order[i]);
            ++binCount[b];
            binBox[b].grow(boxes[order[i]]);
        }
        std::array<float, kBins - 1> leftCost{};
        Box running;
        int runningCount = 0;
        for (int b = 0; b < kBins - 1; ++b) {
            running.grow(binBox[b]);
            runningCount += binCount[b];
            leftCost[b] = running.area() * runningCount;
        }
        running = Box();
        runningCount = 0;
        int bestSplit = -1;
        float bestCost = std::numeric_limits<float>::max();
        for (int b = kBins - 1; b > 0; --b) {
            running.grow(binBox[b]);
            runningCount += binCount[b];
            const float cost = leftCost[b - 1] + running.area() * runningCount;
            if (runningCount > 0 && runningCount < count && cost < bestCost) {
                bestCost = cost;
                bestSplit = b;
            }
        }
        std::int32_t middle;
        if (bestSplit > 0) {
            middle = static_cast<std::int32_t>(
                std::partition(order.begin() + task.begin, order.begin() + task.end,
                               [&](std::int32_t item) { return binOf(item) < bestSplit; }) -
                order.begin());
        } else {
            middle = task.begin + count / 2;
            std::nth_element(order.begin() + task.begin, order.begin() + middle,
                             order.begin() + task.end, [&](std::int32_t a, std::int32_t b) {
                                 return centroids[a][axis] < centroids[b][axis];
                             });
        }
        const auto left = static_cast<std::int32_t>(m_nodes.size());
        m_nodes[task.node].first = left;
        m_nodes[task.node].count = 0;
        m_nodes.push_back({});
        m_nodes.push_back({});
        stack.push_back({left + 1, middle, task.end, task.depth + 1});
        stack.push_back({left, task.begin, middle, task.depth + 1});
    }

    m_triangles.resize(3 * order.size());
    m_original.resize(order.size());
    for (size_t i = 0; i < order.size(); ++i) {
        const std::int32_t t = items[order[i]];
        m_original[i] = t;
        for (int k = 0; k < 3; ++k)
            m_triangles[3 * i + k] = triangles[3 * static_cast<size_t>(t) + k];
    }
}

void TriangleBvh::leafBounds(Node &node, std::span<const float> positions) const
{
    Box box;
    for (std::int32_t i = node.first; i < node.first + node.count; ++i) {
        for (int k = 0; k < 3; ++k)
            box.grow(&positions[3 * static_cast<size_t>(m_triangles[3 * i + k])]);
    }
    std::copy(box.lo, box.lo + 3, node.lo);
    std::copy(box.hi, box.hi + 3, node.hi);
}

void TriangleBvh::refit(std::span<const float> positions)
{
    // Children always come after their parent, so one backward pass sees children first.
    for (size_t i = m_nodes.size(); i-- > 0;) {
        Node &node = m_nodes[i];
        if (node.count > 0) {
            leafBounds(node, positions);
            continue;
        }
        const Node &a = m_nodes[node.first];
        const Node &b = m_nodes[node.first + 1];
        for (int k = 0; k < 3; ++k) {
            node.lo[k] = std::min(a.lo[k], b.lo[k]);
            node.hi[k] = std::max(a.hi[k], b.hi[k]);
        }
    }
}

TriangleHit TriangleBvh::raycast(const Ray &ray, std::span<const float> positions,
                                 double maxDistance) const
{
    TriangleHit best;
    if (m_nodes.empty())
        return best;
    // Slab test in double on float boxes. A zero direction component becomes a tiny one of the
    // same sign so that 0·∞ never appears; boxes are widened by a relative epsilon so float
    // rounding never rejects a box that holds the hit.
    double inv[3];
    for (int k = 0; k < 3; ++k) {
        const double d = ray.direction[k];
        inv[k] = 1.0 / (std::abs(d) > 1e-300 ? d : std::copysign(1e-300, d));
    }
    double bestT = maxDistance / ray.direction.norm();
    auto boxEntry = [&](const Node &node, double *entry) {
        double t0 = 0.0, t1 = bestT;
        for (int k = 0; k < 3; ++k) {
            const double pad =
                1e-6 * (std::abs(double(node.lo[k])) + std::abs(double(node.hi[k]))) + 1e-30;
            double a = (node.lo[k] - pad - ray.origin[k]) * inv[k];
            double b = (node.hi[k] + pad - ray.origin[k]) * inv[k];
            if (a > b)
                std::swap(a, b);
            t0 = std::max(t0, a);
            t1 = std::min(t1, b);
            if (t0 > t1)
                return false;
        }
        *entry = t0;
        return true;
    };
    auto vertex = [&](std::uint32_t i) {
        return Eigen::Vector3d(positions[3 * static_cast<size_t>(i)],
                               positions[3 * static_cast<size_t>(i) + 1],
                               positions[3 * static_cast<size_t>(i) + 2]);
    };

    std::int32_t stack[kMaxDepth + 2];
    int top = 0;
    double entry = 0.0;
    if (!boxEntry(m_nodes[0], &entry))
        return best;
    stack[top++] = 0;
    while (top > 0) {
        const Node &node = m_nodes[stack[--top]];
        if (node.count > 0) {
            for (std::int32_t i = node.first; i < node.first + node.count; ++i) {
                double u = 0, v = 0;
                const std::optional<double> t = intersectTriangle(
                    ray, vertex(m_triangles[3 * i]), vertex(m_triangles[3 * i + 1]),
                    vertex(m_triangles[3 * i + 2]), &u, &v);
                // Ties go to the lower triangle number, as in a linear scan.
                if (t && (*t < bestT || (*t == bestT && m_original[i] < best.triangle))) {
                    bestT = *t;
                    best.triangle = m_original[i];
                    best.u = u;
                    best.v = v;
                }
            }
            continue;
        }
        // Visit the nearer child first; skip children the ray enters beyond the best hit.
        double ta = 0, tb = 0;
        const bool hitA = boxEntry(m_nodes[node.first], &ta);
        const bool hitB = boxEntry(m_nodes[node.first + 1], &tb);
        if (hitA && hitB) {
            const bool aFirst = ta <= tb;
            stack[top++] = aFirst ? node.first + 1 : node.first;
            stack[top++] = aFirst ? node.first : node.first + 1;
        } else if (hitA) {
            stack[top++] = node.first;
        } else if (hitB) {
            stack[top++] = node.first + 1;
        }
    }
    if (best.isValid()) {
        best.point = ray.at(bestT);
        best.distance = bestT * ray.direction.norm();
    }
    return best;
}

} // namespace marionette
