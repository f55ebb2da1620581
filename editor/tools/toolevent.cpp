#include "toolevent.h"

#include <Eigen/Geometry>

namespace marionette {

QPointF ToolEvent::project(const Eigen::Vector3d &point) const
{
    const Eigen::Vector4d clip = viewProjection * point.homogeneous();
    if (std::abs(clip.w()) < 1e-12)
        return {};
    const Eigen::Vector3d ndc = clip.head<3>() / clip.w();
    return {(ndc.x() * 0.5 + 0.5) * viewSize.width(), (0.5 - ndc.y() * 0.5) * viewSize.height()};
}

Eigen::Vector3d ToolEvent::pointOnViewPlane(const Eigen::Vector3d &pointOnPlane) const
{
    // The plane faces the camera: its normal is the viewing direction.
    const Eigen::Vector3d normal = rayDirection.normalized();
    const double denom = normal.dot(rayDirection);
    if (std::abs(denom) < 1e-12)
        return pointOnPlane;
    const double t = normal.dot(pointOnPlane - rayOrigin) / denom;
    return rayOrigin + t * rayDirection;
}

} // namespace marionette
