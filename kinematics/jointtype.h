#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

namespace marionette {

/// How a joint may rotate relative to its parent.
/// Ball: three angles (x, y, z), R = Rz·Ry·Rx. Hinge: one angle about the joint's axis.
/// Fixed: no degree of freedom (pose angles are ignored).
enum class JointType : std::uint8_t { Ball, Hinge, Fixed };

/// "ball", "hinge" or "fixed": the names used in JSON and in the project file.
std::string_view jointTypeName(JointType type);
/// Inverse of jointTypeName(); nullopt for an unknown name.
std::optional<JointType> jointTypeFromName(std::string_view name);
/// Number of pose angles the type uses (3, 1 or 0).
int degreesOfFreedom(JointType type);

} // namespace marionette
