#include "viewcamera.h"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace marionette {

namespace {

constexpr double kMaxPitch = 1.55; // just short of straight up/down, where lookAt degenerates
constexpr double kFrameMargin = 1.12;

} // namespace

ViewCamera::ViewCamera(ViewKind kind) : m_kind(kind) {}

Eigen::Vector3d ViewCamera::forward() const
{
    switch (m_kind) {
    case ViewKind::Front:
        return -Eigen::Vector3d::UnitZ(); // from the face side (+Z), +X on screen right
    case ViewKind::Side:
        return Eigen::Vector3d::UnitX(); // from the humanoid's right (−X): it faces screen right
    case ViewKind::Top:
        return -Eigen::Vector3d::UnitY();
    case ViewKind::Perspective:
        break;
    }
    const Eigen::Vector3d toEye(std::sin(m_yaw) * std::cos(m_pitch), std::sin(m_pitch),
                                std::cos(m_yaw) * std::cos(m_pitch));
    return -toEye;
}

Eigen::Vector3d ViewCamera::up() const
{
    switch (m_kind) {
    case ViewKind::Front:
    case ViewKind::Side:
        return Eigen::Vector3d::UnitY();
    case ViewKind::Top:
        return -Eigen::Vector3d::UnitZ(); // the face (+Z) towards the bottom of the screen
    case ViewKind::Perspective:
        break;
    }
    return right().cross(forward()).normalized();
}

Eigen::Vector3d ViewCamera::right() const
{
    if (m_kind == ViewKind::Perspective)
        return forward().cross(Eigen::Vector3d::UnitY()).normalized();
    return forward().cross(up()).normalized();
}

Eigen::Vector3d ViewCamera::eye() const
{
    // Orthographic cameras stand outside the scene so nothing is clipped by the near plane.
    const double back = isOrthographic() ? 4.0 * m_sceneRadius + m_halfHeight : m_distance;
    return m_target - back * forward();
}

Eigen::Matrix4d ViewCamera::viewMatrix() const
{
    const Eigen::Vector3d f = forward();
    const Eigen::Vector3d r = right();
    const Eigen::Vector3d u = r.cross(f);
    const Eigen::Vector3d e = eye();
    Eigen::Matrix4d view = Eigen::Matrix4d::Identity();
    view.block<1, 3>(0, 0) = r.transpose();
    view.block<1, 3>(1, 0) = u.transpose();
    view.block<1, 3>(2, 0) = -f.transpose();
    view(0, 3) = -r.dot(e);
    view(1, 3) = -u.dot(e);
    view(2, 3) = f.dot(e);
    return view;
}

Eigen::Matrix4d ViewCamera::projectionMatrix(double aspect) const
{
    aspect = std::max(aspect, 1e-6);
    Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
    if (isOrthographic()) {
        const double nearPlane = 0.01 * m_sceneRadius;
        const double farPlane = 2.0 * (4.0 * m_sceneRadius + m_halfHeight) + m_sceneRadius;
        const double h = m_halfHeight;
        const double w = h * aspect;
        p(0, 0) = 1.0 / w;
        p(1, 1) = 1.0 / h;
        p(2, 2) = -2.0 / (farPlane - nearPlane);
        p(2, 3) = -(farPlane + nearPlane) / (farPlane - nearPlane);
        p(3, 3) = 1.0;
        return p;
    }
    const double nearPlane = std::max(m_distance * 0.01, 1e-4);
    const double farPlane = m_distance + 20.0 * m_sceneRadius;
    const double f = 1.0 / std::tan(m_fovY / 2.0);
    p(0, 0) = f / aspect;
    p(1, 1) = f;
    p(2, 2) = (farPlane + nearPlane) / (nearPlane - farPlane);
    p(2, 3) = 2.0 * farPlane * nearPlane / (nearPlane - farPlane);
    p(3, 2) = -1.0;
    return p;
}

double ViewCamera::unitsPerPixel(double heightPx) const
{
    heightPx = std::max(heightPx, 1.0);
    if (isOrthographic())
        return 2.0 * m_halfHeight / heightPx;
    return 2.0 * m_distance * std::tan(m_fovY / 2.0) / heightPx;
}

void ViewCamera::orbit(double dxPixels, double dyPixels)
{
    if (isOrthographic())
        return;
    constexpr double kRadiansPerPixel = 0.008;
    m_yaw -= dxPixels * kRadiansPerPixel;
    m_pitch = std::clamp(m_pitch + dyPixels * kRadiansPerPixel, -kMaxPitch, kMaxPitch);
    m_yaw = std::remainder(m_yaw, 2.0 * std::numbers::pi);
}

void ViewCamera::setOrbit(double yaw, double pitch)
{
    m_yaw = yaw;
    m_pitch = std::clamp(pitch, -kMaxPitch, kMaxPitch);
}

void ViewCamera::pan(double dxPixels, double dyPixels, double heightPx)
{
    const double units = unitsPerPixel(heightPx);
    m_target += (-dxPixels * units) * right() + (dyPixels * units) * up();
}

void ViewCamera::zoom(double factor, const Eigen::Vector2d &cursorNdc, double aspect)
{
    factor = std::clamp(factor, 0.01, 100.0);
    if (isOrthographic()) {
        // Keep the point under the cursor where it is: it sits at target + ndc·half-extent.
        const double oldHalf = m_halfHeight;
        m_halfHeight = std::clamp(m_halfHeight * factor, 1e-4 * m_sceneRadius, 1e3 * m_sceneRadius);
        const double change = oldHalf - m_halfHeight;
        m_target += change * (cursorNdc.x() * aspect * right() + cursorNdc.y() * up());
        return;
    }
    m_distance = std::clamp(m_distance * factor, 1e-3 * m_sceneRadius, 1e3 * m_sceneRadius);
}

void ViewCamera::frame(const Eigen::AlignedBox3d &box, double aspect)
{
    if (box.isEmpty())
        return;
    aspect = std::max(aspect, 1e-6);
    m_target = box.center();
    const Eigen::Vector3d size = box.sizes();
    m_sceneRadius = std::max(0.5 * size.norm(), 1e-3);
    if (isOrthographic()) {
        const double width = std::abs(size.dot(right()));
        const double height = std::abs(size.dot(up()));
        m_halfHeight = kFrameMargin * std::max({0.5 * height, 0.5 * width / aspect, 1e-3});
        return;
    }
    // The bounding sphere fits the narrower of the two fields of view.
    const double halfFov = std::min(m_fovY / 2.0, std::atan(std::tan(m_fovY / 2.0) * aspect));
    m_distance = kFrameMargin * m_sceneRadius / std::sin(halfFov);
}

void ViewCamera::setOrthoHalfHeight(double halfHeight)
{
    m_halfHeight = std::max(halfHeight, 1e-6);
}

void ViewCamera::setSceneRadius(double radius)
{
    m_sceneRadius = std::max(radius, 1e-3);
}

void pixelRay(const Eigen::Matrix4d &viewProjection, double x, double y, double width,
              double height, Eigen::Vector3d *origin, Eigen::Vector3d *direction)
{
    const double ndcX = 2.0 * x / std::max(width, 1.0) - 1.0;
    const double ndcY = 1.0 - 2.0 * y / std::max(height, 1.0);
    const Eigen::Matrix4d inverse = viewProjection.inverse();
    const Eigen::Vector4d nearPoint = inverse * Eigen::Vector4d(ndcX, ndcY, -1.0, 1.0);
    const Eigen::Vector4d farPoint = inverse * Eigen::Vector4d(ndcX, ndcY, 1.0, 1.0);
    const Eigen::Vector3d a = nearPoint.head<3>() / nearPoint.w();
    const Eigen::Vector3d b = farPoint.head<3>() / farPoint.w();
    *origin = a;
    *direction = (b - a).normalized();
}

} // namespace marionette
