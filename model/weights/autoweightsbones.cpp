#include "autoweightsbones.h"

#include "model/rig.h"

#include <Eigen/Geometry>
#include <QCoreApplication>

#include <algorithm>
#include <cmath>
#include <limits>

namespace marionette {

namespace {

Eigen::Vector3d closestOnSegment(const Eigen::Vector3d &a, const Eigen::Vector3d &b,
                                 const Eigen::Vector3d &p)
{
    const Eigen::Vector3d d = b - a;
    const double length2 = d.squaredNorm();
    if (!(length2 > 0.0))
        return a;
    const double t = std::clamp((p - a).dot(d) / length2, 0.0, 1.0);
    return a + t * d;
}

} // namespace

bool AutoWeightsBones::build(const Rig &rig, const ExitDistance &exitDistance, QString *error)
{
    m_segments.clear();
    m_first.assign(1, 0);
    m_leaf.clear();
    const auto fail = [&](const QString &message) {
        if (error)
            *error = message;
        m_first.assign(1, 0);
        m_segments.clear();
        m_leaf.clear();
        return false;
    };
    if (rig.isEmpty())
        return fail(QCoreApplication::translate("AutoWeights",
                                                "There is no skeleton to weigh the mesh to."));
    const std::vector<Eigen::Vector3d> pivots = rig.restWorldPositions();
    Eigen::AlignedBox3d box;
    for (const Eigen::Vector3d &p : pivots) {
        if (!p.allFinite())
            return fail(QCoreApplication::translate("AutoWeights",
                                                    "A joint's position is not a finite number."));
        box.extend(p);
    }
    const double extent = box.diagonal().norm();
    if (rig.jointCount() > 1 && !(extent > 0.0))
        return fail(QCoreApplication::translate(
            "AutoWeights", "The skeleton has no length: all its joints are at one point."));
    // Pivots closer than this are one point (float files often repeat a pivot for a helper).
    const double tiny = 1e-6 * extent;

    const int n = rig.jointCount();
    std::vector<int> parent(n);
    for (int j = 0; j < n; ++j)
        parent[j] = rig.indexOf(rig.joints()[j].parent);
    std::vector<std::vector<int>> children(n);
    for (int j = 0; j < n; ++j) {
        if (parent[j] >= 0)
            children[parent[j]].push_back(j);
    }
    m_leaf.assign(n, 0);
    for (int j = 0; j < n; ++j) {
        const Eigen::Vector3d &from = pivots[j];
        const size_t before = m_segments.size();
        for (int c : children[j]) {
            if ((pivots[c] - from).norm() > tiny)
                m_segments.push_back({from, pivots[c]});
        }
        if (m_segments.size() == before) {
            m_leaf[j] = 1;
            // Along the bone that leads here: from the nearest ancestor somewhere else.
            int a = parent[j];
            while (a >= 0 && (pivots[a] - from).norm() <= tiny)
                a = parent[a];
            Segment leaf{from, from};
            if (a >= 0) {
                const Eigen::Vector3d d = from - pivots[a];
                const double parentLength = d.norm();
                const Eigen::Vector3d direction = d / parentLength;
                double length = 0.5 * parentLength;
                const double exit = exitDistance ? exitDistance(from, direction)
                                                 : std::numeric_limits<double>::quiet_NaN();
                if (std::isfinite(exit) && exit > 0.0)
                    length = std::min(0.9 * exit, parentLength);
                leaf.to = from + length * direction;
            }
            m_segments.push_back(leaf);
        }
        m_first.push_back(static_cast<int>(m_segments.size()));
    }
    return true;
}

std::span<const AutoWeightsBones::Segment> AutoWeightsBones::segments(int joint) const
{
    return std::span<const Segment>(m_segments)
        .subspan(m_first[joint], m_first[joint + 1] - m_first[joint]);
}

double AutoWeightsBones::distance(int joint, const Eigen::Vector3d &p,
                                  Eigen::Vector3d *closest) const
{
    double best = std::numeric_limits<double>::infinity();
    for (const Segment &s : segments(joint)) {
        const Eigen::Vector3d q = closestOnSegment(s.from, s.to, p);
        const double d = (q - p).norm();
        if (d < best) {
            best = d;
            if (closest)
                *closest = q;
        }
    }
    return best;
}

double AutoWeightsBones::surfaceDistance(int joint, const Eigen::Vector3d &p,
                                         const Eigen::Vector3d &normal,
                                         Eigen::Vector3d *closest) const
{
    double best = std::numeric_limits<double>::infinity();
    for (const Segment &s : segments(joint)) {
        const Eigen::Vector3d q = closestOnSegment(s.from, s.to, p);
        const Eigen::Vector3d away = p - q;
        const double d = away.norm();
        const double cosine = d > 0.0 ? away.dot(normal) / d : 0.0;
        const double weighed = d / (0.5 * (cosine + 1.001));
        if (weighed < best) {
            best = weighed;
            if (closest)
                *closest = q;
        }
    }
    return best;
}

} // namespace marionette
