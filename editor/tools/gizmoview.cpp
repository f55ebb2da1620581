#include "gizmoview.h"

#include "toolevent.h"

#include <Eigen/Geometry>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>

namespace marionette {

GizmoView GizmoView::fromEvent(const ToolEvent &event)
{
    GizmoView view;
    view.viewProjection = event.viewProjection;
    view.size = Eigen::Vector2d(std::max(1.0, event.viewSize.width()),
                                std::max(1.0, event.viewSize.height()));
    return view;
}

Eigen::Vector3d GizmoView::project(const Eigen::Vector3d &point) const
{
    const Eigen::Vector4d clip = viewProjection * point.homogeneous();
    if (clip.w() <= 1e-12)
        return {0.0, 0.0, 2.0}; // behind the eye
    const Eigen::Vector3d ndc = clip.head<3>() / clip.w();
    return {(ndc.x() * 0.5 + 0.5) * size.x(), (0.5 - ndc.y() * 0.5) * size.y(), ndc.z()};
}

Eigen::Vector3d GizmoView::unproject(const Eigen::Vector3d &pixel) const
{
    const Eigen::Vector4d ndc(2.0 * pixel.x() / size.x() - 1.0, 1.0 - 2.0 * pixel.y() / size.y(),
                              pixel.z(), 1.0);
    const Eigen::Vector4d p = viewProjection.inverse() * ndc;
    return std::abs(p.w()) > 1e-300 ? Eigen::Vector3d(p.head<3>() / p.w()) : p.head<3>().eval();
}

Eigen::Vector3d GizmoView::directionAt(const Eigen::Vector3d &point) const
{
    const Eigen::Vector3d pixel = project(point);
    const Eigen::Vector3d nearPoint = unproject({pixel.x(), pixel.y(), -1.0});
    const Eigen::Vector3d farPoint = unproject({pixel.x(), pixel.y(), 1.0});
    const Eigen::Vector3d d = farPoint - nearPoint;
    return d.norm() > 0.0 ? Eigen::Vector3d(d.normalized()) : Eigen::Vector3d(0, 0, -1);
}

double GizmoView::unitsPerPixel(const Eigen::Vector3d &point) const
{
    Eigen::Vector3d pixel = project(point);
    pixel.z() = std::clamp(pixel.z(), -1.0, 1.0);
    const Eigen::Vector3d a = unproject(pixel);
    const Eigen::Vector3d b = unproject(pixel + Eigen::Vector3d(1.0, 0.0, 0.0));
    return std::max((b - a).norm(), 1e-12);
}

void GizmoView::ray(const Eigen::Vector2d &pixel, Eigen::Vector3d *origin,
                    Eigen::Vector3d *direction) const
{
    const Eigen::Vector3d nearPoint = unproject({pixel.x(), pixel.y(), -1.0});
    const Eigen::Vector3d farPoint = unproject({pixel.x(), pixel.y(), 1.0});
    *origin = nearPoint;
    const Eigen::Vector3d d = farPoint - nearPoint;
    *direction = d.norm() > 0.0 ? Eigen::Vector3d(d.normalized()) : Eigen::Vector3d(0, 0, -1);
}

double pixelDistanceToSegment(const Eigen::Vector2d &p, const Eigen::Vector2d &a,
                              const Eigen::Vector2d &b)
{
    const Eigen::Vector2d ab = b - a;
    const double length2 = ab.squaredNorm();
    const double t = length2 > 0.0 ? std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
    return (a + t * ab - p).norm();
}

} // namespace marionette
