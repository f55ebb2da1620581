#include "autoweightsrays.h"

#include "autoweightssurface.h"

#include <Eigen/Geometry>

#include <cmath>
#include <limits>

namespace marionette {

AutoWeightsRays::AutoWeightsRays(const AutoWeightsSurface &surface)
    : m_surface(surface), m_step(1e-7 * surface.diagonal)
{
    m_bvh.build(surface.packedPoints, surface.packedTriangles);
}

bool AutoWeightsRays::hasCorner(int triangle, int vertex) const
{
    const auto &t = m_surface.triangles[triangle];
    return t[0] == vertex || t[1] == vertex || t[2] == vertex;
}

int AutoWeightsRays::crossings(const Eigen::Vector3d &origin, const Eigen::Vector3d &direction,
                               double maxT, Crossing *out) const
{
    double t = 0.0;
    for (int i = 0; i < kMaxCrossings; ++i) {
        const TriangleHit hit =
            m_bvh.raycast(Ray{origin + t * direction, direction}, m_surface.packedPoints, maxT - t);
        if (!hit.isValid())
            return i;
        t += hit.distance;
        const auto &tri = m_surface.triangles[hit.triangle];
        const Eigen::Vector3d &a = m_surface.points[tri[0]];
        const Eigen::Vector3d normal =
            (m_surface.points[tri[1]] - a).cross(m_surface.points[tri[2]] - a);
        out[i] = {t, normal.dot(direction) > 0.0, hit.triangle};
        // Step past the face; a ray through an edge or a corner crosses the surface once, and
        // the faces sharing it are all within the step.
        t += m_step;
    }
    return -1;
}

bool AutoWeightsRays::sees(int vertex, const Eigen::Vector3d &target) const
{
    const Eigen::Vector3d &from = m_surface.points[vertex];
    const Eigen::Vector3d d = from - target;
    const double length = d.norm();
    if (!(length > m_step))
        return true;
    const Eigen::Vector3d direction = d / length; // from the bone out through the vertex
    // Most vertices see their bone straight away: one ray from the vertex finds nothing on the
    // way (past the vertex's own faces), and the depth count is not needed.
    const double end = length * (1.0 - 1e-5);
    {
        double t = m_step;
        bool blocked = false;
        for (int i = 0; i < kMaxCrossings; ++i) {
            const TriangleHit hit = m_bvh.raycast(Ray{from - t * direction, -direction},
                                                  m_surface.packedPoints, end - t);
            if (!hit.isValid())
                break;
            if (!hasCorner(hit.triangle, vertex)) {
                blocked = true;
                break;
            }
            t += hit.distance + m_step;
        }
        if (!blocked)
            return true;
    }
    // The depth of the target along a ray of its own: the ray through the vertex would pass
    // exactly through a mesh vertex, where a crossing is easily missed.
    int depth = this->depth(target);
    Crossing found[kMaxCrossings];
    const int count = crossings(target, direction, end, found);
    if (count < 0 || depth < -kMaxCrossings)
        return false;
    // Faces of the vertex itself are its own boundary.
    for (int i = 0; i < count; ++i) {
        if (hasCorner(found[i].triangle, vertex))
            continue;
        if (depth <= 0) {
            // Not inside by the count (an open mesh): Blender's rule, seen from the vertex.
            if (found[i].leaving)
                return false;
            continue;
        }
        depth += found[i].leaving ? -1 : 1;
        if (depth <= 0)
            return false;
    }
    return true;
}

int AutoWeightsRays::depth(const Eigen::Vector3d &p) const
{
    // A direction no authored mesh lines up with (not along an axis or a diagonal).
    static const Eigen::Vector3d probe = Eigen::Vector3d(0.2871, 0.8536, -0.4347).normalized();
    Crossing found[kMaxCrossings];
    const int count = crossings(p, probe, std::numeric_limits<double>::infinity(), found);
    if (count < 0)
        return std::numeric_limits<int>::min() / 2;
    int depth = 0;
    for (int i = 0; i < count; ++i)
        depth += found[i].leaving ? 1 : -1;
    return depth;
}

double AutoWeightsRays::exitDistance(const Eigen::Vector3d &origin,
                                     const Eigen::Vector3d &direction) const
{
    Crossing found[kMaxCrossings];
    const int count = crossings(origin, direction, std::numeric_limits<double>::infinity(), found);
    int depth = 0;
    for (int i = 0; i < count; ++i)
        depth += found[i].leaving ? 1 : -1;
    for (int i = 0; i < count && depth > 0; ++i) {
        depth += found[i].leaving ? -1 : 1;
        if (depth == 0)
            return found[i].t;
    }
    return std::numeric_limits<double>::quiet_NaN();
}

} // namespace marionette
