#include "rotation.h"

#include <cmath>

namespace marionette {

Eigen::Matrix3d rotationX(double angle)
{
    const double c = std::cos(angle);
    const double s = std::sin(angle);
    Eigen::Matrix3d r;
    r << 1, 0, 0, //
        0, c, -s, //
        0, s, c;
    return r;
}

Eigen::Matrix3d rotationY(double angle)
{
    const double c = std::cos(angle);
    const double s = std::sin(angle);
    Eigen::Matrix3d r;
    r << c, 0, s, //
        0, 1, 0,  //
        -s, 0, c;
    return r;
}

Eigen::Matrix3d rotationZ(double angle)
{
    const double c = std::cos(angle);
    const double s = std::sin(angle);
    Eigen::Matrix3d r;
    r << c, -s, 0, //
        s, c, 0,   //
        0, 0, 1;
    return r;
}

Eigen::Matrix3d ballRotation(const Eigen::Vector3d &anglesRad)
{
    // Closed form of Rz·Ry·Rx (the FK kernel in localtoworldjob.cpp uses the same entries).
    const double sx = std::sin(anglesRad.x()), cx = std::cos(anglesRad.x());
    const double sy = std::sin(anglesRad.y()), cy = std::cos(anglesRad.y());
    const double sz = std::sin(anglesRad.z()), cz = std::cos(anglesRad.z());
    Eigen::Matrix3d r;
    r << cy * cz, sx * sy * cz - cx * sz, cx * sy * cz + sx * sz, //
        cy * sz, sx * sy * sz + cx * cz, cx * sy * sz - sx * cz,  //
        -sy, sx * cy, cx * cy;
    return r;
}

Eigen::Matrix3d axisAngleRotation(const Eigen::Vector3d &unitAxis, double angle)
{
    // Rodrigues: R = c·I + s·[a]x + (1 - c)·a·aᵀ.
    const double c = std::cos(angle);
    const double s = std::sin(angle);
    const double t = 1.0 - c;
    const double x = unitAxis.x(), y = unitAxis.y(), z = unitAxis.z();
    Eigen::Matrix3d r;
    r << t * x * x + c, t * x * y - s * z, t * x * z + s * y, //
        t * x * y + s * z, t * y * y + c, t * y * z - s * x,  //
        t * x * z - s * y, t * y * z + s * x, t * z * z + c;
    return r;
}

Eigen::Vector3d ballAnglesFromRotation(const Eigen::Matrix3d &r)
{
    // R = Rz·Ry·Rx has first column (cy·cz, cy·sz, -sy) and last row (-sy, sx·cy, cx·cy).
    const double cy = std::hypot(r(0, 0), r(1, 0));
    const double y = std::atan2(-r(2, 0), cy);
    if (cy < 1e-12) {
        // Gimbal lock: x and z rotate about the same axis; put everything on z (x = 0), whose
        // second column is then (-sz, cz, 0).
        return {0.0, y, std::atan2(-r(0, 1), r(1, 1))};
    }
    return {std::atan2(r(2, 1), r(2, 2)), y, std::atan2(r(1, 0), r(0, 0))};
}

std::array<Eigen::Vector3d, 2> ballAngleSolutions(const Eigen::Matrix3d &rotation)
{
    const Eigen::Vector3d a = ballAnglesFromRotation(rotation);
    // Rz(z + π)·Ry(π − y)·Rx(x + π) = Rz·Rz(π)·Ry(π)·Ry(−y)·Rx(π)·Rx(x), and
    // Rz(π)·Ry(π)·(…)·Rx(π) folds back to Rz·Ry(y)·Rx (Rz(π)·Ry(π) = Rx(π), which conjugates
    // Ry(−y) into Ry(y)).
    const Eigen::Vector3d b(std::remainder(a.x() + std::numbers::pi, 2.0 * std::numbers::pi),
                            std::remainder(std::numbers::pi - a.y(), 2.0 * std::numbers::pi),
                            std::remainder(a.z() + std::numbers::pi, 2.0 * std::numbers::pi));
    return {a, b};
}

double nearestTurn(double angle, double reference)
{
    return reference + std::remainder(angle - reference, 2.0 * std::numbers::pi);
}

Eigen::Matrix3d ballAngleAxes(const Eigen::Vector3d &anglesRad)
{
    const double sy = std::sin(anglesRad.y()), cy = std::cos(anglesRad.y());
    const double sz = std::sin(anglesRad.z()), cz = std::cos(anglesRad.z());
    Eigen::Matrix3d axes;
    // Rz·Ry·e_x = (cy·cz, cy·sz, −sy), Rz·e_y = (−sz, cz, 0), e_z.
    axes << cy * cz, -sz, 0.0, //
        cy * sz, cz, 0.0,      //
        -sy, 0.0, 1.0;
    return axes;
}

} // namespace marionette
