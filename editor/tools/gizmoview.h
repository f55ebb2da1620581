#pragma once

#include <Eigen/Core>

namespace marionette {

struct ToolEvent;

/// One view as the gizmos see it: its camera (projection · view) and its size in pixels. The
/// viewport builds the gizmos' geometry from it and the tools hit-test with the same one, so a
/// ring is grabbed exactly where it is drawn. Gizmos keep a constant size on screen: their model
/// size is pixels × unitsPerPixel() at the joint.
struct GizmoView
{
    Eigen::Matrix4d viewProjection = Eigen::Matrix4d::Identity();
    Eigen::Vector2d size{1.0, 1.0};

    /// The view of a tool event.
    static GizmoView fromEvent(const ToolEvent &event);

    /// Pixel position (origin top-left) of a model point; z is its depth in normalised device
    /// coordinates (-1 near, 1 far). Points behind a perspective camera get z > 1.
    Eigen::Vector3d project(const Eigen::Vector3d &point) const;
    /// The model point at pixel (x, y) and normalised depth z.
    Eigen::Vector3d unproject(const Eigen::Vector3d &pixel) const;
    /// Unit direction the camera looks along at `point` (from the eye towards it).
    Eigen::Vector3d directionAt(const Eigen::Vector3d &point) const;
    /// Model units per pixel at the depth of `point`.
    double unitsPerPixel(const Eigen::Vector3d &point) const;
    /// The ray under a pixel: origin on the near plane, unit direction.
    void ray(const Eigen::Vector2d &pixel, Eigen::Vector3d *origin,
             Eigen::Vector3d *direction) const;
};

/// Distance in pixels from `p` to the segment a–b (2D).
double pixelDistanceToSegment(const Eigen::Vector2d &p, const Eigen::Vector2d &a,
                              const Eigen::Vector2d &b);

} // namespace marionette
