#include "dhlink.h"

#include <cmath>

namespace marionette {

std::string_view dhJointTypeName(DhJointType type)
{
    return type == DhJointType::Prismatic ? "prismatic" : "revolute";
}

std::optional<DhJointType> dhJointTypeFromName(std::string_view name)
{
    if (name == "revolute")
        return DhJointType::Revolute;
    if (name == "prismatic")
        return DhJointType::Prismatic;
    return std::nullopt;
}

Eigen::Matrix4d dhMatrix(double theta, double d, double a, double alpha)
{
    const double ct = std::cos(theta), st = std::sin(theta);
    const double ca = std::cos(alpha), sa = std::sin(alpha);
    Eigen::Matrix4d m;
    m << ct, -st * ca, st * sa, a * ct, //
        st, ct * ca, -ct * sa, a * st,  //
        0.0, sa, ca, d,                 //
        0.0, 0.0, 0.0, 1.0;
    return m;
}

Eigen::Matrix4d DhLink::matrix(double q) const
{
    return type == DhJointType::Revolute ? dhMatrix(theta + q, d, a, alpha)
                                         : dhMatrix(theta, d + q, a, alpha);
}

} // namespace marionette
