#pragma once

#include "editor/application/editorstate.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace marionette {

/// Camera of one view, as plain math (no Qt3D): where it looks from, its zoom, its matrices.
/// Orthographic views (front, side, top) look along a fixed axis of the H-Anim frame and only pan
/// and zoom; the perspective view orbits around its target. GL conventions (clip z in −1..1).
class ViewCamera
{
public:
    explicit ViewCamera(ViewKind kind = ViewKind::Perspective);

    ViewKind kind() const { return m_kind; }
    bool isOrthographic() const { return m_kind != ViewKind::Perspective; }

    /// Unit viewing direction (from the eye towards the target).
    Eigen::Vector3d forward() const;
    /// Unit screen-up direction in model space.
    Eigen::Vector3d up() const;
    /// Unit screen-right direction in model space.
    Eigen::Vector3d right() const;
    Eigen::Vector3d eye() const;
    Eigen::Vector3d target() const { return m_target; }

    Eigen::Matrix4d viewMatrix() const;
    Eigen::Matrix4d projectionMatrix(double aspect) const;
    Eigen::Matrix4d viewProjection(double aspect) const
    {
        return projectionMatrix(aspect) * viewMatrix();
    }

    /// Model-space units per screen pixel at the target's depth for a view `heightPx` tall.
    double unitsPerPixel(double heightPx) const;

    /// Perspective only: turns around the target by a mouse delta in pixels.
    void orbit(double dxPixels, double dyPixels);
    /// Moves the target so the scene follows the mouse by a delta in pixels.
    void pan(double dxPixels, double dyPixels, double heightPx);
    /// Zooms by `factor` (< 1 closer). Orthographic views keep the model point under
    /// `cursorNdc` (normalised −1..1, y up) in place.
    void zoom(double factor, const Eigen::Vector2d &cursorNdc = Eigen::Vector2d::Zero(),
              double aspect = 1.0);
    /// Fits `box` (model space) into a view of the given aspect, with a margin.
    void frame(const Eigen::AlignedBox3d &box, double aspect);

    /// Size of the scene the camera must cover in depth (sets near/far planes).
    void setSceneRadius(double radius);
    double orthoHalfHeight() const { return m_halfHeight; }
    /// Orthographic zoom: half the visible height in model units.
    void setOrthoHalfHeight(double halfHeight);
    double distance() const { return m_distance; }
    double yaw() const { return m_yaw; }
    double pitch() const { return m_pitch; }
    void setOrbit(double yaw, double pitch);

private:
    ViewKind m_kind;
    Eigen::Vector3d m_target = Eigen::Vector3d(0.0, 0.9, 0.0);
    double m_halfHeight = 1.1; // orthographic zoom: half the visible height
    double m_distance = 5.0;   // perspective: eye to target
    double m_yaw = 0.55;       // perspective: around +Y, 0 = looking at the face (from +Z)
    double m_pitch = 0.22;     // perspective: above the horizon
    double m_fovY = 0.61;      // 35 degrees
    double m_sceneRadius = 2.0;
};

/// Unprojects pixel (x, y) of a view `width` × `height` pixels (origin top-left) through
/// `viewProjection` into a model-space ray (origin on the near plane, unit direction).
void pixelRay(const Eigen::Matrix4d &viewProjection, double x, double y, double width,
              double height, Eigen::Vector3d *origin, Eigen::Vector3d *direction);

} // namespace marionette
