#pragma once

#include "gizmoview.h"
#include "jointframe.h"

#include "editor/application/editorstate.h"
#include "kinematics/doflimits.h"

#include <Eigen/Core>

#include <optional>
#include <span>
#include <vector>

namespace marionette {

class Rig;

/// Where a pose stands against its limits: inside, on a bound (within kLimitTolerance), beyond.
enum class LimitState { Inside, AtLimit, Beyond };

/// How close (radians) a pose angle must be to a bound to count as "at the limit": 0.25°.
inline constexpr double kLimitTolerance = 0.25 * 3.14159265358979323846 / 180.0;

/// The state of `angles` for a joint of `type` with `limits` (DofLimits::contains() decides
/// beyond; a box or hinge angle within kLimitTolerance of a bound, a twist at its bound or a
/// swing on the rim is at the limit).
LimitState poseLimitState(const DofLimits &limits, JointType type, const Eigen::Vector3d &angles);

/// The limit gizmo of one joint in one view, drawn from sampleLimitBoundary() (so every drawn
/// point is a fixed point of DofLimits::project()):
///  - Euler box: one arc per limited axis (x red, y green, z blue) in the plane that angle turns
///    in (its axis from ballAngleAxes() of the pose), swept by the bone as the angle goes from min
///    to max with the others held; handles at both ends; a needle for the current angle.
///  - Hinge: the same with one arc about the hinge axis.
///  - Swing-twist: the cap the bone may point into (on a sphere, outlined by the rim), its four
///    rim handles, the bone's current direction, and a twist arc around the bone.
/// The frame is the joint's pose (or a fixed reference while a handle is dragged).
class LimitGizmo
{
public:
    /// GizmoPartRef::kind values (apart from RotateGizmo's); `index` is the axis (box, hinge),
    /// or the rim handle.
    enum Handle { BoxMin = 10, BoxMax = 11, SwingRim = 12, TwistMin = 13, TwistMax = 14 };
    static bool isLimitHandle(const GizmoPartRef &part)
    {
        return part.isValid() && part.kind >= BoxMin && part.kind <= TwistMax;
    }

    static constexpr double kRadiusPx = 60.0;
    /// Radius when every joint's gizmo is drawn.
    static constexpr double kSmallRadiusPx = 32.0;
    static constexpr int kSamples = 48;

    /// An arc of angles about an axis: point(θ) = centre + radius·Rot(axis, θ)·zero.
    struct Arc
    {
        int axis = 0; ///< 0..2 box or hinge axis, 3 the twist
        Eigen::Vector3d centre = Eigen::Vector3d::Zero();
        Eigen::Vector3d axisDirection = Eigen::Vector3d::UnitZ();
        Eigen::Vector3d zeroDirection = Eigen::Vector3d::UnitX();
        double radius = 0.1;
        std::vector<double> angles; ///< min → max, from the boundary samples
        double needle = 0.0;        ///< the current angle

        Eigen::Vector3d point(double angle) const;
        /// The angle of the direction from the centre to `p` (in the arc's plane), the whole
        /// turn nearest `near`.
        double angleOf(const Eigen::Vector3d &p, double near) const;
    };

    struct HandlePoint
    {
        GizmoPartRef part;
        Eigen::Vector3d position = Eigen::Vector3d::Zero();
    };

    /// The gizmo of `joint` (nullopt for a fixed joint, a joint not in `rig`, or free limits
    /// with nothing to draw). `reference`: the pose angles the frame is built for (the joint's
    /// own when null).
    static std::optional<LimitGizmo> build(const Rig &rig,
                                           std::span<const Eigen::Matrix4d> posedWorld,
                                           JointId joint, const GizmoView &view, double radiusPx,
                                           const Eigen::Vector3d *reference = nullptr);

    JointId joint() const { return m_joint; }
    JointType type() const { return m_type; }
    const DofLimits &limits() const { return m_limits; }
    const JointFrame &frame() const { return m_frame; }
    Eigen::Vector3d centre() const { return m_frame.pivot; }
    double radius() const { return m_radius; }
    LimitState state() const { return m_state; }

    const std::vector<Arc> &arcs() const { return m_arcs; }
    /// Swing-twist: the rim of the cap (closed) and points of the cap (a fan from capApex() to
    /// the rim, `rings` rings of rim.size() points each, on the sphere).
    const std::vector<Eigen::Vector3d> &rim() const { return m_rim; }
    std::vector<std::vector<Eigen::Vector3d>> capRings(int rings) const;
    Eigen::Vector3d capApex() const { return m_capApex; }
    /// Swing-twist: where the bone points now (on the sphere).
    std::optional<Eigen::Vector3d> bonePoint() const { return m_bonePoint; }
    const std::vector<HandlePoint> &handles() const { return m_handles; }

    /// The handle drawn within `tolerancePx` of `pixel` (the nearest), or invalid.
    GizmoPartRef hitTest(const GizmoView &view, const Eigen::Vector2d &pixel,
                         double tolerancePx = 8.0) const;

    /// Dragging `part` to the cursor at `pixel`: the new limits (the bound follows the cursor,
    /// snapped to 5° with `snap`, never past the other bound nor beyond ±360°) and the pose that
    /// sits on the dragged bound (the reference pose with that bound). False for a part this
    /// gizmo does not have.
    bool dragTo(const GizmoPartRef &part, const GizmoView &view, const Eigen::Vector2d &pixel,
                bool snap, DofLimits *limits, Eigen::Vector3d *pose) const;

private:
    void buildBox(const RigJoint &joint, const Eigen::Vector3d &current);
    void buildSwingTwist(const Eigen::Vector3d &current);
    const Arc *arcFor(int axis) const;

    JointId m_joint;
    JointType m_type = JointType::Ball;
    DofLimits m_limits;
    JointFrame m_frame;
    Eigen::Vector3d m_reference = Eigen::Vector3d::Zero(); ///< projected into the limits
    double m_radius = 0.1;
    LimitState m_state = LimitState::Inside;
    std::vector<Arc> m_arcs;
    std::vector<Eigen::Vector3d> m_rim;
    std::vector<Eigen::Vector3d> m_rimDirections; ///< rest frame
    Eigen::Vector3d m_capApex = Eigen::Vector3d::Zero();
    std::optional<Eigen::Vector3d> m_bonePoint;
    std::vector<HandlePoint> m_handles;
};

} // namespace marionette
