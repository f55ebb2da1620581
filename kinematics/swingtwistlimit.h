#pragma once

#include "axislimit.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <numbers>
#include <string>

namespace marionette {

/// Indices of the four swing half-angles of a SwingTwistLimit: the swing towards +u, +v, -u, -v.
enum SwingDirection : int { SwingPlusU = 0, SwingPlusV = 1, SwingMinusU = 2, SwingMinusV = 3 };

/// A rotation written as R = swing · twist: twist turns about the twist axis t by `twist`
/// radians (in [-π, π]); swing then turns about an axis perpendicular to t. `swing` is that
/// swing's rotation vector in the (u, v) plane (its exponential map coordinates): the swing turns
/// by |swing| (≤ π) about swing.x()·u + swing.y()·v.
struct SwingTwist
{
    Eigen::Vector2d swing = Eigen::Vector2d::Zero();
    double twist = 0.0;
};

/// Swing-twist limits of a ball joint after Baerlocher & Boulic ("Parametrization and range of
/// motion of the ball-and-socket joint", 2000): the twist about the bone axis t lies in an
/// interval, and the swing vector lies in a region bounded by four quarter ellipses, one per
/// quadrant of the (u, v) plane, with the half-angles `swing[SwingPlusU]` … along ±u and ±v.
/// The region is convex (the quarters meet with matching tangents on the axes), so every
/// rotation has one nearest legal swing. All directions are unit vectors in the joint's rest
/// frame (the frame R(pose) acts in); v = t × u.
struct SwingTwistLimit
{
    /// Twist axis t: the bone's direction in the rest frame.
    Eigen::Vector3d twistAxis = Eigen::Vector3d::UnitY();
    /// Swing reference axis u, perpendicular to t.
    Eigen::Vector3d swingAxis = Eigen::Vector3d::UnitZ();
    /// Twist interval (radians, within [-π, π] to mean anything; free by default).
    AxisLimit twist;
    /// Swing half-angles in [0, π] towards +u, +v, -u, -v (π everywhere = free).
    std::array<double, 4> swing{std::numbers::pi, std::numbers::pi, std::numbers::pi,
                                std::numbers::pi};
    /// A locked twist holds twist.lockValue(); a locked swing holds no swing at all.
    bool twistLocked = false;
    bool swingLocked = false;

    /// v = t × u, the second swing axis.
    Eigen::Vector3d swingAxisV() const { return twistAxis.cross(swingAxis); }
    /// True when every rotation is allowed.
    bool isFree() const;

    /// Splits a rotation (unit quaternion, pose rotation in the rest frame) into swing and twist.
    SwingTwist decompose(const Eigen::Quaterniond &rotation) const;
    /// Inverse of decompose().
    Eigen::Quaterniond compose(const SwingTwist &parts) const;

    /// True when the parts are within the limits, allowing `tolerance` radians of rounding.
    bool contains(const SwingTwist &parts, double tolerance = 1e-9) const;
    /// Twist clamped (wrapped near the interval's middle first), swing moved to the nearest
    /// point of the region (the nearest point of its quadrant's ellipse when outside).
    SwingTwist project(const SwingTwist &parts) const;
    bool contains(const Eigen::Quaterniond &rotation, double tolerance = 1e-9) const;
    Eigen::Quaterniond project(const Eigen::Quaterniond &rotation) const;

    /// Semi-axes (along u, along v) of the ellipse of the quadrant that `swing` lies in.
    Eigen::Vector2d quadrantSemiAxes(const Eigen::Vector2d &swing) const;

    /// Limits with twist axis `boneDirection` (normalised) and a swing axis u chosen
    /// perpendicular to it (the rest-frame axis least aligned with it, made orthogonal), free.
    static SwingTwistLimit aroundAxis(const Eigen::Vector3d &boneDirection);
    /// Checks the invariants (unit, perpendicular axes; half-angles in [0, π]; a valid twist
    /// interval within ±π); false and an English message naming the field.
    bool validate(std::string *error) const;

    bool operator==(const SwingTwistLimit &other) const;
};

/// The point of the region x²/a² + y²/b² ≤ 1 (a, b ≥ 0; a zero semi-axis makes it a segment)
/// nearest to `p` in the Euclidean metric: `p` itself when inside, otherwise the foot of the
/// normal from `p` to the ellipse, found by Newton's method on Eberly's monotone root function
/// (not by scaling `p` towards the centre, which is only nearest on a circle).
Eigen::Vector2d nearestPointInEllipse(const Eigen::Vector2d &p, double a, double b);

} // namespace marionette
