#include "rotategizmo.h"

#include "kinematics/rotation.h"
#include "model/rig.h"

#include <Eigen/Geometry>

#include <cmath>
#include <numbers>

namespace marionette {

namespace {

/// Two unit vectors spanning the plane perpendicular to `axis`.
void planeBasis(const Eigen::Vector3d &axis, Eigen::Vector3d *e1, Eigen::Vector3d *e2)
{
    const Eigen::Vector3d helper =
        std::abs(axis.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
    *e1 = axis.cross(helper).normalized();
    *e2 = axis.cross(*e1);
}

std::vector<Eigen::Vector3d> circle(const Eigen::Vector3d &centre, const Eigen::Vector3d &axis,
                                    double radius, int segments)
{
    Eigen::Vector3d e1, e2;
    planeBasis(axis, &e1, &e2);
    std::vector<Eigen::Vector3d> points;
    points.reserve(segments + 1);
    for (int i = 0; i <= segments; ++i) {
        const double t = 2.0 * std::numbers::pi * i / segments;
        points.push_back(centre + radius * (std::cos(t) * e1 + std::sin(t) * e2));
    }
    return points;
}

Eigen::Vector2d xy(const Eigen::Vector3d &p)
{
    return p.head<2>();
}

} // namespace

std::optional<RotateGizmo> RotateGizmo::build(const Rig &rig,
                                              std::span<const Eigen::Matrix4d> posedWorld,
                                              JointId joint, const GizmoView &view)
{
    const RigJoint *j = rig.joint(joint);
    if (!j || j->type == JointType::Fixed)
        return std::nullopt;
    const std::optional<JointFrame> frame = JointFrame::of(rig, posedWorld, joint);
    if (!frame)
        return std::nullopt;
    RotateGizmo gizmo;
    gizmo.m_joint = joint;
    gizmo.m_type = j->type;
    gizmo.m_frame = *frame;
    gizmo.m_radius = kRadiusPx * view.unitsPerPixel(frame->pivot);
    if (j->type == JointType::Ball) {
        const Eigen::Matrix3d axes = frame->restFrame * ballAngleAxes(j->pose);
        for (int k = 0; k < 3; ++k)
            gizmo.m_axes[k] = axes.col(k).normalized();
    } else {
        gizmo.m_axes[0] = (frame->restFrame * j->axis).normalized();
        gizmo.m_axes[1] = gizmo.m_axes[2] = gizmo.m_axes[0];
    }
    return gizmo;
}

std::vector<Eigen::Vector3d> RotateGizmo::ringPoints(int k) const
{
    return circle(centre(), m_axes[k], m_radius, kSegments);
}

std::vector<Eigen::Vector3d> RotateGizmo::trackballPoints(const GizmoView &view) const
{
    return circle(centre(), view.directionAt(centre()), m_radius * kTrackballScale, kSegments);
}

bool RotateGizmo::onRingLine(const GizmoView &view, const Eigen::Vector2d &pixel,
                             double tolerancePx) const
{
    const GizmoPartRef part = hitTest(view, pixel, tolerancePx);
    if (!part.isValid())
        return false;
    if (part.kind == Axis)
        return true;
    const Eigen::Vector2d c = xy(view.project(centre()));
    const double r = kTrackballScale * m_radius / view.unitsPerPixel(centre());
    return std::abs((pixel - c).norm() - r) <= tolerancePx;
}

GizmoPartRef RotateGizmo::hitTest(const GizmoView &view, const Eigen::Vector2d &pixel,
                                  double tolerancePx) const
{
    const double centreDepth = view.project(centre()).z();
    GizmoPartRef best;
    double bestDistance = tolerancePx;
    for (int k = 0; k < axisCount(); ++k) {
        const std::vector<Eigen::Vector3d> ring = ringPoints(k);
        for (size_t i = 0; i + 1 < ring.size(); ++i) {
            const Eigen::Vector3d a = view.project(ring[i]);
            const Eigen::Vector3d b = view.project(ring[i + 1]);
            if (a.z() > 1.0 || b.z() > 1.0)
                continue;
            double d = pixelDistanceToSegment(pixel, xy(a), xy(b));
            // The half of a ring behind the joint loses against a front half under the cursor.
            if (0.5 * (a.z() + b.z()) > centreDepth)
                d += 0.5 * tolerancePx;
            if (d <= bestDistance) {
                bestDistance = d;
                best = {m_joint, Axis, k};
            }
        }
    }
    if (best.isValid())
        return best;
    if (m_type != JointType::Ball)
        return {};
    const Eigen::Vector2d c = xy(view.project(centre()));
    const double r = kTrackballScale * m_radius / view.unitsPerPixel(centre());
    if ((pixel - c).norm() <= r + tolerancePx)
        return {m_joint, Trackball, 0};
    return {};
}

void RingDrag::begin(const GizmoView &view, const Eigen::Vector3d &centre,
                     const Eigen::Vector3d &axis, double radius, const Eigen::Vector2d &pixel)
{
    const Eigen::Vector3d direction = view.directionAt(centre);
    const double facing = axis.dot(direction);
    m_centre = xy(view.project(centre));
    m_start = pixel;
    m_total = 0.0;
    // A right-handed turn about an axis pointing at the viewer is counter-clockwise on screen.
    m_sign = facing < 0.0 ? 1.0 : -1.0;
    m_around = std::abs(facing) > 0.3 && (pixel - m_centre).norm() > 4.0;
    m_lastPhi = std::atan2(-(pixel.y() - m_centre.y()), pixel.x() - m_centre.x());
    if (!m_around) {
        // Edge-on: the grabbed point of the ring (the one drawn nearest the cursor) and how its
        // screen position moves per radian.
        Eigen::Vector3d origin, ray;
        view.ray(pixel, &origin, &ray);
        // The ring point nearest the cursor ray, found on the ring's circle.
        Eigen::Vector3d e1, e2;
        planeBasis(axis, &e1, &e2);
        double bestDistance = -1.0;
        Eigen::Vector3d grabbed = centre + radius * e1;
        for (int i = 0; i < 360; ++i) {
            const double t = 2.0 * std::numbers::pi * i / 360.0;
            const Eigen::Vector3d p = centre + radius * (std::cos(t) * e1 + std::sin(t) * e2);
            const double d = (xy(view.project(p)) - pixel).norm();
            if (bestDistance < 0.0 || d < bestDistance) {
                bestDistance = d;
                grabbed = p;
            }
        }
        const Eigen::Vector3d tangent = axis.cross(grabbed - centre); // model units per radian
        const double h = 1e-3;
        m_tangent = (xy(view.project(grabbed + h * tangent)) - xy(view.project(grabbed))) / h;
        if (m_tangent.norm() < 1e-6)
            m_tangent = Eigen::Vector2d::UnitX() * radius / view.unitsPerPixel(centre);
    }
}

double RingDrag::angle(const Eigen::Vector2d &pixel)
{
    if (!m_around) {
        const Eigen::Vector2d delta = pixel - m_start;
        return delta.dot(m_tangent) / m_tangent.squaredNorm();
    }
    const double phi = std::atan2(-(pixel.y() - m_centre.y()), pixel.x() - m_centre.x());
    m_total += std::remainder(phi - m_lastPhi, 2.0 * std::numbers::pi);
    m_lastPhi = phi;
    return m_sign * m_total;
}

} // namespace marionette
