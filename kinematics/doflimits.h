#pragma once

#include "axislimit.h"
#include "jointtype.h"
#include "swingtwistlimit.h"

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace marionette {

/// How a ball joint's limits are expressed (a hinge always uses one range, axis[0]).
enum class LimitMode : std::uint8_t {
    EulerBox,   ///< the paper's mode: a [min, max] range per Euler angle x, y, z
    SwingTwist, ///< Baerlocher & Boulic: a twist interval and a swing ellipse (swingTwist)
};

/// "euler_box" or "swing_twist": the names used in JSON and in the project file.
std::string_view limitModeName(LimitMode mode);
/// Inverse of limitModeName(); nullopt for an unknown name.
std::optional<LimitMode> limitModeFromName(std::string_view name);

/// The DOF limits of one joint, relative to its rest frame (they constrain R(pose) in
/// L = T(offset)·R(rest)·R(pose)). One model for every caller: posing, IK, random poses, the
/// CLI and the editor all go through project() and contains().
///  - Euler box (mode EulerBox, ball joints): axis[k] limits angle k of R = Rz·Ry·Rx; a locked
///    axis holds AxisLimit::lockValue() and keeps its range for when it is unlocked.
///  - Swing-twist (mode SwingTwist, ball joints): swingTwist limits the rotation R(pose).
///  - Hinge: axis[0] (and locked[0]) limit the angle about the hinge axis, whatever the mode.
///  - Fixed: no degree of freedom; everything is contained, nothing moves.
/// The box ranges and the swing-twist parameters are both kept whatever the mode, so switching
/// the mode back and forth loses nothing.
struct DofLimits
{
    LimitMode mode = LimitMode::EulerBox;
    std::array<AxisLimit, 3> axis;
    std::array<bool, 3> locked{};
    SwingTwistLimit swingTwist;

    /// True when the limits allow every pose (for the mode in use).
    bool isFree() const;

    /// True when the pose angles (radians, x/y/z as in Pose) are within the limits of a joint of
    /// `type`; swing-twist limits allow 1e-9 rad of rounding.
    bool contains(const Eigen::Vector3d &angles, JointType type = JointType::Ball) const;
    /// The legal angles nearest to `angles`: contained angles come back unchanged (so project()
    /// is idempotent and boundary points are fixed points). Box and hinge: per angle, wrapped
    /// near the range's middle and clamped. Swing-twist: twist clamped and swing moved to the
    /// nearest point of its quadrant's ellipse, then written as the Euler angles of that rotation
    /// nearest to `angles`. Axes a type does not use are returned as they are.
    Eigen::Vector3d project(const Eigen::Vector3d &angles, JointType type = JointType::Ball) const;
    /// Legal ball-joint angles for a pose rotation (rest frame). Box: of the two Euler solutions
    /// of `rotation` it keeps the one that violates the limits less (summed squared violation
    /// after wrapping), then projects it; `near`, when given, picks the whole-turn
    /// representative of each angle. Swing-twist: projects the rotation.
    Eigen::Vector3d projectRotation(const Eigen::Matrix3d &rotation,
                                    const Eigen::Vector3d *near = nullptr) const;
    /// Summed squared distance (radians²) of the angles from the box (after wrapping, locks
    /// count as ranges of one value): 0 inside. Box mode only; for comparing Euler solutions.
    double boxViolation(const Eigen::Vector3d &angles) const;

    /// Checks the invariant of every axis and of the swing-twist part (used when limits come
    /// from files); false + English message naming the field.
    bool validate(std::string *error) const;

    bool operator==(const DofLimits &other) const;
    bool operator!=(const DofLimits &other) const { return !(*this == other); }
};

/// `limits` mirrored across the plane x = 0 (for the l_ ↔ r_ partner, whose rest rotation is
/// mirrored as (x, −y, −z) and hinge axis as (x, −y, −z)). With M = diag(−1, 1, 1) a pose
/// rotation R becomes M·R·M; since R = Rz(z)·Ry(y)·Rx(x) and M·Rk(θ)·M = Rk(±θ) (+ for x,
/// − for y and z), the box keeps x and negates y and z ([min, max] → [−max, −min]); locks stay.
/// A hinge keeps its range (its axis is mirrored as an axial vector). Swing-twist: the bone axis
/// t and u mirror as vectors (M·t, M·u), so v = t × u becomes −M·v; the twist turns the other
/// way ([min, max] → [−max, −min]) and the swing half-angles along +u and −u swap.
DofLimits mirroredAcrossX(const DofLimits &limits);

/// Pose angles mirrored across x = 0 (x, −y, −z): the partner's pose for a mirrored rig.
inline Eigen::Vector3d mirroredAnglesAcrossX(const Eigen::Vector3d &angles)
{
    return {angles.x(), -angles.y(), -angles.z()};
}

} // namespace marionette
