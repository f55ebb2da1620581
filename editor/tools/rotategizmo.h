#pragma once

#include "gizmoview.h"
#include "jointframe.h"

#include "editor/application/editorstate.h"
#include "kinematics/jointtype.h"

#include <Eigen/Core>

#include <optional>
#include <span>
#include <vector>

namespace marionette {

class Rig;

/// The rotate gizmo of the current joint in one view: an axis ring per pose angle (ring k turns
/// angle k only: the axes are ballAngleAxes() of the pose in the joint's rest frame, so ring X is
/// the posed joint's own X axis and ring Z its rest frame's Z, Blender's "gimbal" rings; a hinge
/// has one ring about its axis) and a trackball ring facing the camera (free rotation). A
/// constant size on screen. Built the same way for drawing (the viewport) and for hit-testing
/// (the Rotate tool), so a ring is grabbed where it is drawn.
class RotateGizmo
{
public:
    /// GizmoPartRef::kind values; `index` is the axis for Axis.
    enum Part { Axis = 0, Trackball = 1 };

    static constexpr double kRadiusPx = 80.0;
    static constexpr double kTrackballScale = 1.15;
    static constexpr int kSegments = 72;

    /// The gizmo of `joint` (nullopt for a fixed joint or one not in `rig`). `posedWorld` are
    /// the rig's posed world matrices.
    static std::optional<RotateGizmo> build(const Rig &rig,
                                            std::span<const Eigen::Matrix4d> posedWorld,
                                            JointId joint, const GizmoView &view);

    JointId joint() const { return m_joint; }
    JointType type() const { return m_type; }
    const JointFrame &frame() const { return m_frame; }
    Eigen::Vector3d centre() const { return m_frame.pivot; }
    /// Radius of the axis rings in model units.
    double radius() const { return m_radius; }
    /// Number of axis rings (3 for a ball joint, 1 for a hinge).
    int axisCount() const { return m_type == JointType::Ball ? 3 : 1; }
    /// Model-space direction that angle `k` turns about (right-handed).
    Eigen::Vector3d axis(int k) const { return m_axes[k]; }

    /// Closed polyline of ring `k` (kSegments + 1 points, the last repeats the first).
    std::vector<Eigen::Vector3d> ringPoints(int k) const;
    /// Closed polyline of the trackball ring in this view.
    std::vector<Eigen::Vector3d> trackballPoints(const GizmoView &view) const;

    /// The part under `pixel`: an axis ring within `tolerancePx` of its drawn line (front
    /// halves win over back halves), else the trackball ring or the disc inside it; invalid
    /// when the cursor is outside the gizmo.
    GizmoPartRef hitTest(const GizmoView &view, const Eigen::Vector2d &pixel,
                         double tolerancePx = 7.0) const;
    /// True when `pixel` lies on a ring line (not merely inside the trackball disc).
    bool onRingLine(const GizmoView &view, const Eigen::Vector2d &pixel,
                    double tolerancePx = 7.0) const;

private:
    JointId m_joint;
    JointType m_type = JointType::Ball;
    JointFrame m_frame;
    double m_radius = 0.1;
    Eigen::Vector3d m_axes[3];
};

/// Turns the cursor's movement into an angle about one axis ring: around the ring's projected
/// centre when the ring faces the camera (full turns follow the cursor), along the ring's
/// tangent at the grabbed point when it is seen edge-on.
class RingDrag
{
public:
    /// Starts at `pixel` on the ring of model-space `axis` around `centre` (radius in model units).
    void begin(const GizmoView &view, const Eigen::Vector3d &centre, const Eigen::Vector3d &axis,
               double radius, const Eigen::Vector2d &pixel);
    /// Radians turned about the axis since begin() (right-handed).
    double angle(const Eigen::Vector2d &pixel);

private:
    bool m_around = true;
    Eigen::Vector2d m_centre = Eigen::Vector2d::Zero();
    Eigen::Vector2d m_start = Eigen::Vector2d::Zero();
    Eigen::Vector2d m_tangent = Eigen::Vector2d::UnitX(); // pixels per radian
    double m_sign = 1.0;
    double m_lastPhi = 0.0;
    double m_total = 0.0;
};

} // namespace marionette
