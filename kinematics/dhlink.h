#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <optional>
#include <string_view>

namespace marionette {

/// Whether a DH link's joint value turns θ (revolute) or slides d (prismatic).
enum class DhJointType : std::uint8_t { Revolute, Prismatic };

/// "revolute" or "prismatic" (the names used in JSON).
std::string_view dhJointTypeName(DhJointType type);
/// Inverse of dhJointTypeName(); nullopt for an unknown name.
std::optional<DhJointType> dhJointTypeFromName(std::string_view name);

/// One row of a standard Denavit-Hartenberg table. Angles in radians, lengths in metres.
/// A = Rot_z(θ)·Trans_z(d)·Trans_x(a)·Rot_x(α); the joint value q adds to θ (revolute) or to d
/// (prismatic).
struct DhLink
{
    double theta = 0.0;
    double d = 0.0;
    double a = 0.0;
    double alpha = 0.0;
    DhJointType type = DhJointType::Revolute;

    /// A_i for joint value `q`: the seed paper's matrix with θ + q or d + q.
    Eigen::Matrix4d matrix(double q = 0.0) const;
    friend bool operator==(const DhLink &, const DhLink &) = default;
};

/// The seed paper's A_i, entry by entry:
/// [Cθ, -SθCα, SθSα, aCθ; Sθ, CθCα, -CθSα, aSθ; 0, Sα, Cα, d; 0, 0, 0, 1].
Eigen::Matrix4d dhMatrix(double theta, double d, double a, double alpha);

} // namespace marionette
