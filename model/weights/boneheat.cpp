// Bone heat (Baran & Popović, "Automatic rigging and animation of 3D characters", SIGGRAPH 2007,
// as Pinocchio and Blender implement it). The weight w_j of joint j over the surface solves
//
//     (−Δ + H) w_j = H p_j
//
// with Δ the cotangent Laplacian, H_ii = c / d_i² where d_i is the distance from vertex i to the
// nearest bone it sees (0 when it sees none: it then takes its neighbours' weights), and p_j(i) = 1
// when that bone is joint j's (shared among ties). Every w_j needs the same matrix, so it is
// factorised once and solved once per joint, the solves spread over threads. Σ_j w_j = 1 exactly
// (M·1 = H·1), and with non-negative edge weights M is an M-matrix, so weights stay in [0, 1].
//
// Δ_i f = (1 / 2A_i) Σ_j (cot α_ij + cot β_ij)(f_j − f_i), A_i = a third of the adjacent area.
// Multiplying row i by 2A_i makes the system symmetric (Blender solves the unsymmetric rows
// through the normal equations instead, which costs 3–4 times as much):
//
//     (L + D) w_j = D p_j,   L the cotangent stiffness matrix, D_ii = 2 A_i H_ii.
//
// Cotangents are clamped per edge to [1e-6, 1e4]: obtuse pairs (non-Delaunay edges) would make L
// indefinite and let weights leave [0, 1], and zero-area faces have infinite cotangents; the floor
// keeps every face's corners connected, so islands are exactly the triangles' connected pieces.

#include "autoweightsbones.h"
#include "autoweightsfield.h"
#include "autoweightsparallel.h"
#include "autoweightsrays.h"
#include "autoweightssurface.h"
#include "boneheatsolver.h"

#include <Eigen/Geometry>
#include <Eigen/SparseCore>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>

namespace marionette {

namespace {

/// Pinocchio's and Blender's heat constant.
constexpr double kHeatC = 1.0;
/// Bones within this relative distance of the nearest visible one share its heat (Blender).
constexpr double kTie = 1e-4;
/// Bones tried, nearest first, before a vertex is declared to see none.
constexpr int kMaxVisibilityTests = 8;
constexpr double kMinCot = 1e-6;
constexpr double kMaxCot = 1e4;
/// Values below this are dropped from the field (far below the 2.5 % that survives).
constexpr float kKeep = 1e-4f;
constexpr int kChunk = 512;

/// Heat source of one vertex: the nearest bone(s) it sees.
struct Source
{
    std::array<int, 4> joints{-1, -1, -1, -1};
    int count = 0;
    double distance = 0.0;        ///< to the nearest visible bone
    int nearest = -1;             ///< nearest bone, seen or not
    double nearestDistance = 0.0; ///< its (unweighed) distance
};

Source findSource(const AutoWeightsContext &c, int v, std::vector<std::pair<double, int>> &order,
                  std::vector<Eigen::Vector3d> &closest)
{
    const AutoWeightsSurface &s = *c.surface;
    const AutoWeightsBones &bones = *c.bones;
    const int joints = bones.jointCount();
    Source source;
    order.clear();
    double nearest = std::numeric_limits<double>::infinity();
    for (int j = 0; j < joints; ++j) {
        order.emplace_back(bones.surfaceDistance(j, s.points[v], s.normals[v], &closest[j]), j);
        const double d = bones.distance(j, s.points[v]);
        if (d < nearest) {
            nearest = d;
            source.nearest = j;
        }
    }
    source.nearestDistance = nearest;
    const int tests = std::min<int>(kMaxVisibilityTests, joints);
    std::partial_sort(order.begin(), order.begin() + tests, order.end());
    for (int k = 0; k < tests; ++k) {
        const int j = order[k].second;
        if (source.count > 0 && order[k].first > source.distance * (1.0 + kTie))
            break;
        if (source.count < int(source.joints.size()) && c.rays->sees(v, closest[j])) {
            if (source.count == 0)
                source.distance = order[k].first;
            source.joints[source.count++] = j;
        }
    }
    return source;
}

} // namespace

AutoWeightsField computeBoneHeat(const AutoWeightsContext &c)
{
    AutoWeightsField field;
    const AutoWeightsSurface &s = *c.surface;
    const int n = s.vertexCount();
    const int joints = c.bones->jointCount();
    field.perJoint.resize(joints);
    const auto report = [&](double f) {
        if (c.progress)
            c.progress(f);
    };

    // 1. Heat sources, vertex by vertex (the rays are most of the work).
    std::vector<int> wanted;
    for (int v = 0; v < n; ++v) {
        if (c.islandWanted[s.island[v]])
            wanted.push_back(v);
    }
    std::vector<Source> sources(n);
    const int chunks = (int(wanted.size()) + kChunk - 1) / kChunk;
    autoWeightsParallelFor(
        chunks, c.threads,
        [&](int chunk) {
            std::vector<std::pair<double, int>> order;
            std::vector<Eigen::Vector3d> closest(joints);
            const int end = std::min<int>(int(wanted.size()), (chunk + 1) * kChunk);
            for (int i = chunk * kChunk; i < end; ++i)
                sources[wanted[i]] = findSource(c, wanted[i], order, closest);
        },
        [&](int done) { report(0.4 * done / std::max(1, chunks)); }, c.cancel);
    if (c.cancelled()) {
        field.cancelled = true;
        return field;
    }

    // 2. Islands that no heat reaches (no vertex with area sees a bone) cannot be solved: bind
    // each rigidly to the joint whose bone comes nearest to it.
    const double minDistance = 5e-5 * s.diagonal;
    std::vector<char> solvable(s.islandCount, 0);
    std::vector<double> diagonal(n, 0.0);
    for (int v : wanted) {
        const Source &src = sources[v];
        if (src.count == 0) {
            ++field.verticesSeeingNoBone;
            continue;
        }
        const double d = std::max(src.distance, minDistance);
        diagonal[v] = 2.0 * s.areas[v] * src.count * kHeatC / (d * d);
        if (diagonal[v] > 0.0)
            solvable[s.island[v]] = 1;
    }
    std::vector<AutoWeightsFallbackIsland> fallback(s.islandCount);
    std::vector<double> fallbackDistance(s.islandCount, std::numeric_limits<double>::infinity());
    for (int v : wanted) {
        const int island = s.island[v];
        if (solvable[island])
            continue;
        AutoWeightsFallbackIsland &f = fallback[island];
        f.island = island;
        ++f.vertexCount;
        if (sources[v].nearestDistance < fallbackDistance[island]) {
            fallbackDistance[island] = sources[v].nearestDistance;
            f.joint = sources[v].nearest;
        }
    }
    for (const AutoWeightsFallbackIsland &f : fallback) {
        if (f.island >= 0)
            field.fallbackIslands.push_back(f);
    }
    for (int v : wanted) {
        const int island = s.island[v];
        if (!solvable[island]) {
            field.perJoint[fallback[island].joint].emplace_back(v, 1.0f);
            if (sources[v].count == 0)
                --field.verticesSeeingNoBone; // reported with its island instead
        }
    }

    // 3. The system over the vertices of solvable islands.
    std::vector<int> index(n, -1);
    std::vector<int> solved;
    for (int v : wanted) {
        if (solvable[s.island[v]]) {
            index[v] = int(solved.size());
            solved.push_back(v);
        }
    }
    const int m = int(solved.size());
    field.solver = BoneHeatSolver::backendName();
    if (m == 0) {
        report(1.0);
        return field;
    }
    std::vector<Eigen::Triplet<double>> offDiagonal;
    offDiagonal.reserve(3 * s.triangles.size());
    for (const auto &t : s.triangles) {
        if (index[t[0]] < 0)
            continue; // a whole triangle is in one island: all three corners are solved or none
        for (int k = 0; k < 3; ++k) {
            const int i = t[k], a = t[(k + 1) % 3], b = t[(k + 2) % 3];
            const Eigen::Vector3d ea = s.points[a] - s.points[i];
            const Eigen::Vector3d eb = s.points[b] - s.points[i];
            const double cross = ea.cross(eb).norm();
            const double dot = ea.dot(eb);
            const double cot = cross > 1e-300 ? dot / cross : (dot > 0.0 ? kMaxCot : kMinCot);
            // The corner at i weighs the edge opposite it, (a, b); lower triangle only.
            const int ra = index[a], rb = index[b];
            offDiagonal.emplace_back(std::max(ra, rb), std::min(ra, rb), cot);
        }
    }
    Eigen::SparseMatrix<double> edges(m, m);
    edges.setFromTriplets(offDiagonal.begin(), offDiagonal.end());
    offDiagonal.clear();
    offDiagonal.shrink_to_fit();
    BoneHeatSolver::Entries lower;
    lower.rows.reserve(edges.nonZeros() + m);
    lower.columns.reserve(edges.nonZeros() + m);
    lower.values.reserve(edges.nonZeros() + m);
    std::vector<double> rowSum(m, 0.0);
    for (int col = 0; col < edges.outerSize(); ++col) {
        for (Eigen::SparseMatrix<double>::InnerIterator it(edges, col); it; ++it) {
            const double w = std::clamp(it.value(), kMinCot, kMaxCot);
            lower.rows.push_back(int(it.row()));
            lower.columns.push_back(col);
            lower.values.push_back(-w);
            rowSum[it.row()] += w;
            rowSum[col] += w;
        }
    }
    for (int r = 0; r < m; ++r) {
        lower.rows.push_back(r);
        lower.columns.push_back(r);
        lower.values.push_back(rowSum[r] + diagonal[solved[r]]);
    }
    edges = Eigen::SparseMatrix<double>();
    if (c.cancelled()) {
        field.cancelled = true;
        return field;
    }
    BoneHeatSolver solver;
    if (!solver.factorise(m, lower, &field.error))
        return field;
    lower = {};
    report(0.6);

    // 4. One solve per joint that is a heat source somewhere.
    std::vector<char> isSource(joints, 0);
    for (int v : solved) {
        for (int k = 0; k < sources[v].count; ++k)
            isSource[sources[v].joints[k]] = 1;
    }
    std::vector<int> sourceJoints;
    for (int j = 0; j < joints; ++j) {
        if (isSource[j])
            sourceJoints.push_back(j);
    }
    autoWeightsParallelFor(
        int(sourceJoints.size()), c.threads,
        [&](int task) {
            const int j = sourceJoints[task];
            std::vector<double> rhs(m, 0.0), x(m, 0.0);
            for (int r = 0; r < m; ++r) {
                const Source &src = sources[solved[r]];
                for (int k = 0; k < src.count; ++k) {
                    if (src.joints[k] == j)
                        rhs[r] = diagonal[solved[r]] / src.count;
                }
            }
            solver.solve(rhs, x);
            std::vector<std::pair<int, float>> &out = field.perJoint[j];
            for (int r = 0; r < m; ++r) {
                const float value = float(std::clamp(x[r], 0.0, 1.0));
                if (value >= kKeep)
                    out.emplace_back(solved[r], value);
            }
        },
        [&](int done) { report(0.6 + 0.4 * done / std::max<size_t>(1, sourceJoints.size())); },
        c.cancel);
    if (c.cancelled())
        field.cancelled = true;
    return field;
}

} // namespace marionette
