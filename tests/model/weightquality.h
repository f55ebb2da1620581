#pragma once

// Independent checks of skin weights on a rigged mesh, written from the definitions (not
// from model/weights): well-formed weights, the dominant joint of mid-limb vertices, mirror
// pairs. Header-only; for tests/model.

#include "model/hanim/hanimnames.h"
#include "model/meshproperties.h"
#include "model/rig.h"
#include "model/vertexkdtree.h"

#include <Eigen/Core>
#include <QString>
#include <QStringList>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace weightquality {

using namespace marionette;

inline Eigen::Vector3d point(const Mesh &m, int v)
{
    const auto p = m.point(OpenMesh::VertexHandle(v));
    return Eigen::Vector3d(p[0], p[1], p[2]);
}

/// Why `w` is not a weight set MS3D stores as is (1–4 influences, whole percents summing to
/// exactly 100), or an empty string.
inline QString problemWith(const SkinInfluences &w)
{
    if (w.count() == 0)
        return QStringLiteral("no influence");
    int percent = 0;
    for (int k = 0; k < w.count(); ++k) {
        const double p = 100.0 * w.weights[k];
        if (std::abs(p - std::round(p)) > 1e-3)
            return QStringLiteral("%1 is not a whole percent").arg(p);
        percent += int(std::lround(p));
    }
    if (percent != 100)
        return QStringLiteral("percents add up to %1").arg(percent);
    return {};
}

/// Distance from p to segment ab, and the position t (0..1) of the closest point along it.
inline double segmentDistance(const Eigen::Vector3d &p, const Eigen::Vector3d &a,
                              const Eigen::Vector3d &b, double *t = nullptr)
{
    const Eigen::Vector3d ab = b - a;
    const double s =
        ab.squaredNorm() > 0 ? std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
    if (t)
        *t = s;
    return (a + s * ab - p).norm();
}

/// Result of midLimbAgreement(): mid-limb vertices found and how many are dominated by the
/// limb's own joint.
struct Agreement
{
    int vertices = 0;
    int agreeing = 0;
    double fraction() const { return vertices > 0 ? double(agreeing) / vertices : 0.0; }
};

/// The test: the vertices 30–70 % along the bone from `joint` to `child`, within the
/// limb's radius and nearer that bone than any other bone of the rig (pivot to child pivot), and
/// how many have `joint` as their dominant joint. The limb's radius is 1.25 × the median
/// distance to the bone of the vertices that pass the other two conditions.
inline Agreement midLimbAgreement(const Mesh &mesh, const Rig &rig,
                                  const std::vector<SkinInfluences> &weights, const QString &joint,
                                  const QString &child)
{
    const std::vector<Eigen::Vector3d> pivots = rig.restWorldPositions();
    const int j = rig.indexOf(rig.findByName(joint));
    const int c = rig.indexOf(rig.findByName(child));
    Agreement result;
    if (j < 0 || c < 0)
        return result;
    struct Candidate
    {
        int vertex;
        double distance;
    };
    std::vector<Candidate> candidates;
    for (int v = 0; v < int(weights.size()); ++v) {
        const Eigen::Vector3d p = point(mesh, v);
        double t = 0.0;
        const double d = segmentDistance(p, pivots[j], pivots[c], &t);
        if (t < 0.3 || t > 0.7)
            continue;
        bool nearest = true;
        for (int k = 0; k < rig.jointCount() && nearest; ++k) {
            const int parent = rig.indexOf(rig.joints()[k].parent);
            if (parent < 0 || (parent == j && k == c))
                continue;
            if (segmentDistance(p, pivots[parent], pivots[k]) <= d)
                nearest = false;
        }
        if (nearest)
            candidates.push_back({v, d});
    }
    if (candidates.empty())
        return result;
    std::vector<double> distances;
    for (const Candidate &cd : candidates)
        distances.push_back(cd.distance);
    std::nth_element(distances.begin(), distances.begin() + distances.size() / 2, distances.end());
    const double radius = 1.25 * distances[distances.size() / 2];
    const JointId id = rig.joints()[j].id;
    for (const Candidate &cd : candidates) {
        if (cd.distance > radius)
            continue;
        ++result.vertices;
        if (weights[cd.vertex].joints[0] == id)
            ++result.agreeing;
    }
    return result;
}

/// Largest difference (in weight, 0..1) between a vertex's weights and its mirror image's over
/// the mirrored joints (l_ <-> r_), for every vertex whose mirror across x = 0 is a vertex within
/// `tolerance`; `*pairs` counts the pairs compared.
inline double mirrorDifference(const Mesh &mesh, const Rig &rig,
                               const std::vector<SkinInfluences> &weights, double tolerance,
                               int *pairs, int *worstVertex = nullptr)
{
    std::vector<float> positions;
    for (int v = 0; v < int(weights.size()); ++v) {
        const Eigen::Vector3d p = point(mesh, v);
        positions.insert(positions.end(), {float(p.x()), float(p.y()), float(p.z())});
    }
    VertexKdTree tree;
    tree.build(positions);
    std::vector<JointId> mirrored(rig.jointCount());
    for (int j = 0; j < rig.jointCount(); ++j)
        mirrored[j] = rig.findByName(hanim::mirrorName(rig.joints()[j].name));
    double worst = 0.0;
    *pairs = 0;
    for (int v = 0; v < int(weights.size()); ++v) {
        Eigen::Vector3d p = point(mesh, v);
        p.x() = -p.x();
        double distance = 0.0;
        const int m = tree.nearest(p, &distance);
        if (m < 0 || distance > tolerance)
            continue;
        ++*pairs;
        for (int k = 0; k < weights[v].count(); ++k) {
            const int j = rig.indexOf(weights[v].joints[k]);
            const double other = weights[m].weightOf(mirrored[j]);
            const double diff = std::abs(double(weights[v].weights[k]) - other);
            if (diff > worst && worstVertex)
                *worstVertex = v;
            worst = std::max(worst, diff);
        }
        for (int k = 0; k < weights[m].count(); ++k) {
            const int j = rig.indexOf(weights[m].joints[k]);
            const double other = weights[v].weightOf(mirrored[j]);
            worst = std::max(worst, std::abs(double(weights[m].weights[k]) - other));
        }
    }
    return worst;
}

} // namespace weightquality
