#pragma once

#include <Eigen/Core>

#include <array>
#include <numbers>

namespace marionette {

/// Degrees to radians; exact at ±90°, ±180°, ±360° (divides first), monotonic, so |deg| <= 360
/// always gives |rad| <= 2π.
inline double degreesToRadians(double degrees)
{
    return degrees / 180.0 * std::numbers::pi;
}
/// Radians to degrees.
inline double radiansToDegrees(double radians)
{
    return radians / std::numbers::pi * 180.0;
}

/// Rotation about X by `angle` radians (column-vector convention: p' = R·p).
Eigen::Matrix3d rotationX(double angle);
Eigen::Matrix3d rotationY(double angle);
Eigen::Matrix3d rotationZ(double angle);

/// Ball-and-socket rotation R = Rz(z)·Ry(y)·Rx(x): rotate about X first, fixed axes. This is the
/// transpose of the seed paper's equation (2) (with its entry (2,1) typo fixed) and the MS3D
/// Euler convention.
Eigen::Matrix3d ballRotation(const Eigen::Vector3d &anglesRad);

/// Rotation about a unit axis by `angle` radians (Rodrigues).
Eigen::Matrix3d axisAngleRotation(const Eigen::Vector3d &unitAxis, double angle);

/// Inverse of ballRotation(): X-Y-Z angles (radians) of a rotation matrix; at gimbal lock (|y| =
/// 90°) x is set to 0 and the whole remaining rotation is put on z.
Eigen::Vector3d ballAnglesFromRotation(const Eigen::Matrix3d &rotation);

/// Both X-Y-Z angle triples of a rotation: ballAnglesFromRotation() and its twin
/// (x + π, π − y, z + π), each angle wrapped into [-π, π]. At gimbal lock they coincide.
std::array<Eigen::Vector3d, 2> ballAngleSolutions(const Eigen::Matrix3d &rotation);

/// `angle` plus the whole number of turns that brings it nearest to `reference`.
double nearestTurn(double angle, double reference);

/// The directions (in the frame R(pose) acts in) of the three axes the angles of
/// R = Rz(z)·Ry(y)·Rx(x) turn about: z about e_z, y about Rz·e_y, x about Rz·Ry·e_x. Column k
/// is the axis of angle k. Rotating angle k by δ turns everything below the joint by δ about it.
Eigen::Matrix3d ballAngleAxes(const Eigen::Vector3d &anglesRad);

} // namespace marionette
