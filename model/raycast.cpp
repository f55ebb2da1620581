#include "raycast.h"

#include <Eigen/Geometry>
#include <Eigen/LU>

#include <cmath>
#include <limits>

namespace marionette {

std::optional<Ray> rayFromNdc(const Eigen::Matrix4d &viewProjection, const Eigen::Vector2d &ndc)
{
    Eigen::Matrix4d inverse;
    bool invertible = false;
    double determinant = 0.0;
    viewProjection.computeInverseAndDetWithCheck(inverse, determinant, invertible, 0.0);
    if (!invertible || !std::isfinite(determinant))
        return std::nullopt;
    const Eigen::Vector4d nearClip = inverse * Eigen::Vector4d(ndc.x(), ndc.y(), -1.0, 1.0);
    const Eigen::Vector4d farClip = inverse * Eigen::Vector4d(ndc.x(), ndc.y(), 1.0, 1.0);
    if (nearClip.w() == 0.0 || farClip.w() == 0.0)
        return std::nullopt;
    const Eigen::Vector3d nearPoint = nearClip.head<3>() / nearClip.w();
    const Eigen::Vector3d farPoint = farClip.head<3>() / farClip.w();
    const Eigen::Vector3d direction = farPoint - nearPoint;
    const double length = direction.norm();
    if (!(length > 0.0) || !std::isfinite(length))
        return std::nullopt;
    return Ray{nearPoint, direction / length};
}

Eigen::Vector2d ndcFromPixel(const Eigen::Vector2d &pixel, const Eigen::Vector2d &viewportSize)
{
    return {2.0 * pixel.x() / viewportSize.x() - 1.0, 1.0 - 2.0 * pixel.y() / viewportSize.y()};
}

std::optional<double> intersectTriangle(const Ray &ray, const Eigen::Vector3d &a,
                                        const Eigen::Vector3d &b, const Eigen::Vector3d &c,
                                        double *u, double *v)
{
    const Eigen::Vector3d e1 = b - a;
    const Eigen::Vector3d e2 = c - a;
    const Eigen::Vector3d p = ray.direction.cross(e2);
    const double det = e1.dot(p);
    // Relative threshold: a ray in the triangle's plane (or a degenerate triangle) has none.
    const double scale = e1.norm() * e2.norm() * ray.direction.norm();
    if (!(std::abs(det) > 1e-14 * scale))
        return std::nullopt;
    const double inv = 1.0 / det;
    const Eigen::Vector3d s = ray.origin - a;
    const double bu = s.dot(p) * inv;
    if (bu < 0.0 || bu > 1.0)
        return std::nullopt;
    const Eigen::Vector3d q = s.cross(e1);
    const double bv = ray.direction.dot(q) * inv;
    if (bv < 0.0 || bu + bv > 1.0)
        return std::nullopt;
    const double t = e2.dot(q) * inv;
    if (t < 0.0)
        return std::nullopt;
    if (u)
        *u = bu;
    if (v)
        *v = bv;
    return t;
}

TriangleHit raycastTriangles(const Ray &ray, std::span<const float> positions,
                             std::span<const std::uint32_t> triangles)
{
    TriangleHit best;
    double bestT = std::numeric_limits<double>::infinity();
    const size_t vertexCount = positions.size() / 3;
    auto vertex = [&](std::uint32_t i) {
        return Eigen::Vector3d(positions[3 * i], positions[3 * i + 1], positions[3 * i + 2]);
    };
    for (size_t t = 0; t + 2 < triangles.size(); t += 3) {
        const std::uint32_t ia = triangles[t], ib = triangles[t + 1], ic = triangles[t + 2];
        if (ia >= vertexCount || ib >= vertexCount || ic >= vertexCount)
            continue;
        double u = 0, v = 0;
        const std::optional<double> hit =
            intersectTriangle(ray, vertex(ia), vertex(ib), vertex(ic), &u, &v);
        if (hit && *hit < bestT) {
            bestT = *hit;
            best.triangle = static_cast<int>(t / 3);
            best.u = u;
            best.v = v;
        }
    }
    if (best.isValid()) {
        best.point = ray.at(bestT);
        best.distance = bestT * ray.direction.norm();
    }
    return best;
}

JointHit pickJointSphere(const Ray &ray, std::span<const Eigen::Vector3d> centres, double radius)
{
    JointHit best;
    const double dd = ray.direction.squaredNorm();
    if (!(dd > 0.0) || !(radius > 0.0))
        return best;
    double bestT = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < centres.size(); ++i) {
        // |o + t·d - c|² = r²  →  dd·t² + 2·b·t + cc = 0 with b = d·(o - c).
        const Eigen::Vector3d oc = ray.origin - centres[i];
        const double b = ray.direction.dot(oc);
        const double cc = oc.squaredNorm() - radius * radius;
        const double discriminant = b * b - dd * cc;
        if (discriminant < 0.0)
            continue;
        const double root = std::sqrt(discriminant);
        const double tFar = (-b + root) / dd;
        if (tFar < 0.0)
            continue; // sphere behind the ray
        const double t = std::max(0.0, (-b - root) / dd);
        if (t < bestT) {
            bestT = t;
            best.joint = static_cast<int>(i);
        }
    }
    if (best.isValid())
        best.distance = bestT * std::sqrt(dd);
    return best;
}

ScreenPick pickScreenPoint(const Eigen::Matrix4d &viewProjection,
                           const Eigen::Vector2d &viewportSize,
                           std::span<const Eigen::Vector3d> points,
                           const Eigen::Vector2d &cursorPixel, double radiusPixels)
{
    ScreenPick best;
    double bestDepth = std::numeric_limits<double>::infinity();
    double bestDistance = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < points.size(); ++i) {
        const Eigen::Vector4d clip = viewProjection * points[i].homogeneous();
        if (!(clip.w() > 0.0))
            continue; // behind a perspective camera
        const Eigen::Vector3d ndc = clip.head<3>() / clip.w();
        if (ndc.z() < -1.0 || ndc.z() > 1.0)
            continue;
        const Eigen::Vector2d pixel((ndc.x() + 1.0) * 0.5 * viewportSize.x(),
                                    (1.0 - ndc.y()) * 0.5 * viewportSize.y());
        const double distance = (pixel - cursorPixel).norm();
        if (distance > radiusPixels)
            continue;
        // Within half a pixel two points look the same: prefer the one in front.
        const bool closer = distance < bestDistance - 0.5;
        const bool tie = std::abs(distance - bestDistance) <= 0.5 && ndc.z() < bestDepth;
        if (closer || tie) {
            best.index = static_cast<int>(i);
            bestDistance = distance;
            bestDepth = ndc.z();
        }
    }
    if (best.isValid())
        best.pixelDistance = bestDistance;
    return best;
}

} // namespace marionette
