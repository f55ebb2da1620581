#pragma once

// CPU picking: rays from a camera, ray–triangle and ray–sphere tests, screen-space point picks.
// Works on any float position buffer (the rest mesh or DeformedMesh's skinned one), needs no
// window, and answers at once (Qt3D's pickers answer frames later, are slow headless and are
// deprecated from Qt 6.8). Big meshes go through TriangleBvh (trianglebvh.h); vertex
// neighbourhoods through VertexKdTree (vertexkdtree.h).

#include <Eigen/Core>

#include <cstdint>
#include <optional>
#include <span>

namespace marionette {

/// Points origin + t·direction for t ≥ 0, in model space.
struct Ray
{
    Eigen::Vector3d origin = Eigen::Vector3d::Zero();
    Eigen::Vector3d direction = Eigen::Vector3d::UnitZ();

    Eigen::Vector3d at(double t) const { return origin + t * direction; }
};

/// The ray under a point in normalised device coordinates (x right, y up, both -1..1) of a
/// camera with column-vector view-projection matrix `viewProjection` (OpenGL clip space, depth
/// -1..1, as Qt3D and QMatrix4x4::perspective/ortho make it): it starts on the near plane and
/// its direction is unit length, towards the far plane. Orthographic and perspective alike.
/// nullopt when the matrix cannot be inverted.
std::optional<Ray> rayFromNdc(const Eigen::Matrix4d &viewProjection, const Eigen::Vector2d &ndc);

/// Normalised device coordinates of a pixel position (origin top-left, y down, as Qt mouse
/// events give it) in a viewport of `viewportSize` pixels; pixel centres are at +0.5.
Eigen::Vector2d ndcFromPixel(const Eigen::Vector2d &pixel, const Eigen::Vector2d &viewportSize);

/// Where a ray meets a mesh: triangle index (in the caller's triangle list), barycentric
/// coordinates (point = (1 - u - v)·a + u·b + v·c for corners a, b, c), the distance along the
/// ray from its origin (in model units) and the point.
struct TriangleHit
{
    int triangle = -1;
    double u = 0.0;
    double v = 0.0;
    double distance = 0.0;
    Eigen::Vector3d point = Eigen::Vector3d::Zero();

    bool isValid() const { return triangle >= 0; }
};

/// Möller–Trumbore ray–triangle test, both faces. Returns the ray parameter t ≥ 0 of the hit
/// (distance in units of |direction|) and the barycentrics, or nullopt.
std::optional<double> intersectTriangle(const Ray &ray, const Eigen::Vector3d &a,
                                        const Eigen::Vector3d &b, const Eigen::Vector3d &c,
                                        double *u = nullptr, double *v = nullptr);

/// Nearest hit of `ray` on the triangles (3 vertex indices each) over `positions` (3 floats per
/// vertex), testing every triangle: the reference, and fine below a few thousand triangles.
/// Triangles with indices out of range are skipped.
TriangleHit raycastTriangles(const Ray &ray, std::span<const float> positions,
                             std::span<const std::uint32_t> triangles);

/// The joint a ray picks: index into the caller's list and distance along the ray to where it
/// enters the joint's sphere (0 when the ray starts inside).
struct JointHit
{
    int joint = -1;
    double distance = 0.0;

    bool isValid() const { return joint >= 0; }
};

/// Nearest joint whose sphere of `radius` around its centre the ray passes through.
JointHit pickJointSphere(const Ray &ray, std::span<const Eigen::Vector3d> centres, double radius);

/// A point picked on screen: index, and its distance to the cursor in pixels.
struct ScreenPick
{
    int index = -1;
    double pixelDistance = 0.0;

    bool isValid() const { return index >= 0; }
};

/// Projects `points` with `viewProjection` into a viewport of `viewportSize` pixels and returns
/// the one closest to `cursorPixel` (pixels, origin top-left) within `radiusPixels`; among
/// points at the same screen distance (overlapping joints) the one nearest the camera wins.
/// Points behind the camera or outside the depth range are ignored.
ScreenPick pickScreenPoint(const Eigen::Matrix4d &viewProjection,
                           const Eigen::Vector2d &viewportSize,
                           std::span<const Eigen::Vector3d> points,
                           const Eigen::Vector2d &cursorPixel, double radiusPixels);

} // namespace marionette
