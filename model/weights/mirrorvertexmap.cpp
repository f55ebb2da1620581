#include "mirrorvertexmap.h"

#include "vertexneighbours.h"

#include "model/meshproperties.h"
#include "model/vertexkdtree.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>

namespace marionette {
namespace {

// Where non-finite positions go so that no query ever reaches them.
constexpr float kFarAway = 1e30f;

Eigen::Vector3d pointOf(std::span<const float> xyz, int v)
{
    return {xyz[3 * v], xyz[3 * v + 1], xyz[3 * v + 2]};
}

Eigen::Vector3d mirrored(const Eigen::Vector3d &p)
{
    return {-p.x(), p.y(), p.z()};
}

} // namespace

MirrorVertexMap MirrorVertexMap::build(const Mesh &mesh, const VertexNeighbours *neighbours,
                                       const MirrorVertexMapOptions &options)
{
    const int sources = std::min<int>(meshprops::sourceVertexCount(mesh), int(mesh.n_vertices()));
    std::vector<float> positions(3 * size_t(sources));
    for (int v = 0; v < sources; ++v) {
        const OpenMesh::Vec3f p = mesh.point(OpenMesh::VertexHandle(v));
        for (int k = 0; k < 3; ++k)
            positions[3 * size_t(v) + k] = p[k];
    }
    return build(positions, neighbours, options);
}

MirrorVertexMap MirrorVertexMap::build(std::span<const float> positions,
                                       const VertexNeighbours *neighbours,
                                       const MirrorVertexMapOptions &options)
{
    MirrorVertexMap map;
    const int n = int(positions.size() / 3);
    map.m_partner.assign(n, -1);
    map.m_negative.assign(n, false);
    if (n == 0)
        return map;
    if (neighbours && neighbours->vertexCount() != n)
        neighbours = nullptr; // built from another mesh: positions alone

    std::vector<float> xyz(positions.begin(), positions.begin() + 3 * size_t(n));
    std::vector<bool> finite(n, true);
    Eigen::AlignedBox3d box;
    for (int v = 0; v < n; ++v) {
        const Eigen::Vector3d p = pointOf(xyz, v);
        if (!p.allFinite()) {
            finite[v] = false;
            std::fill_n(&xyz[3 * size_t(v)], 3, kFarAway);
            continue;
        }
        box.extend(p);
    }
    double tolerance = options.tolerance;
    if (!(tolerance > 0.0) || !std::isfinite(tolerance))
        tolerance = box.isEmpty() ? 0.0 : 1e-4 * box.diagonal().norm();
    tolerance = std::max(tolerance, 1e-12);
    map.m_tolerance = tolerance;

    VertexKdTree tree;
    tree.build(xyz);

    // Pass 1: spatial candidates (every vertex within the tolerance of the mirror image).
    std::vector<int> candidateOffsets(n + 1, 0);
    std::vector<int> candidates;
    candidates.reserve(n);
    std::vector<std::pair<int, double>> found;
    for (int v = 0; v < n; ++v) {
        if (finite[v]) {
            tree.withinRadius(mirrored(pointOf(xyz, v)), tolerance, found);
            std::sort(found.begin(), found.end()); // by index: a deterministic order
            for (const auto &[u, distance] : found)
                candidates.push_back(u);
        }
        candidateOffsets[v + 1] = int(candidates.size());
    }
    auto candidatesOf = [&](int v) {
        return std::span<const int>(candidates.data() + candidateOffsets[v],
                                    candidates.data() + candidateOffsets[v + 1]);
    };
    std::vector<int> &partner = map.m_partner;
    for (int v = 0; v < n; ++v) {
        const auto c = candidatesOf(v);
        if (c.size() != 1)
            continue;
        const auto back = candidatesOf(c[0]);
        if (back.size() == 1 && back[0] == v)
            partner[v] = c[0];
    }

    // Pass 2: topology. A vertex proposes the unpaired vertex adjacent to the partners of most
    // of its paired neighbours; mutual proposals (or a vertex proposing itself: a centre vertex)
    // are accepted. Each round looks only at the frontier: unpaired vertices next to the ones
    // paired the round before (and the vertices they propose), so propagating through a large
    // asymmetric region costs its size, not its size times the mesh.
    if (neighbours && options.topologyFallback) {
        std::vector<int> proposal(n, -1), evaluatedIn(n, -1), queuedIn(n, -1);
        std::vector<std::pair<int, int>> scores; // (candidate, score)
        auto propose = [&](int v) {
            scores.clear();
            int pairedNeighbours = 0;
            for (const int nb : neighbours->neighbours(v)) {
                const int p = partner[nb];
                if (p < 0)
                    continue;
                ++pairedNeighbours;
                for (const int u : neighbours->neighbours(p)) {
                    if (partner[u] >= 0 || !finite[u])
                        continue;
                    auto it = std::find_if(scores.begin(), scores.end(),
                                           [u](const auto &s) { return s.first == u; });
                    if (it == scores.end())
                        scores.emplace_back(u, 1);
                    else
                        ++it->second;
                }
            }
            // When positions offer candidates, only those count.
            const auto spatial = candidatesOf(v);
            const Eigen::Vector3d image = mirrored(pointOf(xyz, v));
            int best = -1, bestScore = 0;
            double bestDistance = std::numeric_limits<double>::infinity();
            for (const auto &[u, score] : scores) {
                if (!spatial.empty() &&
                    std::find(spatial.begin(), spatial.end(), u) == spatial.end())
                    continue;
                const double distance = (pointOf(xyz, u) - image).norm();
                if (score > bestScore || (score == bestScore && distance < bestDistance) ||
                    (score == bestScore && distance == bestDistance && u < best)) {
                    best = u;
                    bestScore = score;
                    bestDistance = distance;
                }
            }
            // One shared neighbour is evidence enough only when it is all there is.
            const int needed = spatial.empty() ? std::min(2, pairedNeighbours) : 1;
            return bestScore >= needed ? best : -1;
        };
        std::vector<int> frontier, evaluated, paired;
        for (int v = 0; v < n; ++v) {
            if (partner[v] >= 0 || !finite[v])
                continue;
            for (const int u : neighbours->neighbours(v))
                if (partner[u] >= 0) {
                    frontier.push_back(v);
                    break;
                }
        }
        for (int round = 0; !frontier.empty(); ++round) {
            evaluated.clear();
            auto evaluate = [&](int v) {
                if (evaluatedIn[v] == round)
                    return;
                evaluatedIn[v] = round;
                proposal[v] = propose(v);
                evaluated.push_back(v);
            };
            for (const int v : frontier)
                evaluate(v);
            for (const int v : frontier)
                if (proposal[v] >= 0)
                    evaluate(proposal[v]); // so that both ends of a pair are asked together
            paired.clear();
            for (const int v : evaluated) {
                const int u = proposal[v];
                if (u < 0 || partner[v] >= 0 || partner[u] >= 0 || evaluatedIn[u] != round)
                    continue;
                if (u == v || proposal[u] == v) {
                    partner[v] = u;
                    partner[u] = v;
                    paired.push_back(v);
                    if (u != v)
                        paired.push_back(u);
                    ++map.m_topologyPairs;
                }
            }
            frontier.clear();
            for (const int v : paired)
                for (const int u : neighbours->neighbours(v))
                    if (partner[u] < 0 && finite[u] && queuedIn[u] != round) {
                        queuedIn[u] = round;
                        frontier.push_back(u);
                    }
        }
    }

    // Pass 3: coincident vertices nothing told apart, paired in index order.
    for (int v = 0; v < n; ++v) {
        if (partner[v] >= 0)
            continue;
        for (const int u : candidatesOf(v)) {
            if (partner[u] >= 0)
                continue;
            const auto back = candidatesOf(u);
            if (std::find(back.begin(), back.end(), v) == back.end())
                continue;
            partner[v] = u;
            partner[u] = v;
            ++map.m_topologyPairs;
            break;
        }
    }

    for (int v = 0; v < n; ++v) {
        const int u = partner[v];
        if (u < 0) {
            ++map.m_unpaired;
            continue;
        }
        if (u == v)
            continue;
        const float xv = xyz[3 * size_t(v)], xu = xyz[3 * size_t(u)];
        map.m_negative[v] = xv < xu || (xv == xu && v < u);
    }
    return map;
}

} // namespace marionette
