#pragma once

#include <QHashFunctions>
#include <QMetaType>

#include <compare>
#include <cstdint>
#include <functional>

namespace marionette {

/// Stable identity of a rig joint. Survives renames, reparenting and reordering of the joint
/// array, so commands and weights refer to joints by JointId, never by index.
/// 0 is "no joint" (a root's parent, an empty weight slot).
struct JointId
{
    std::uint32_t value = 0;

    constexpr bool isValid() const { return value != 0; }
    friend constexpr auto operator<=>(JointId, JointId) = default;
};

inline size_t qHash(JointId id, size_t seed = 0) noexcept
{
    return ::qHash(id.value, seed);
}

} // namespace marionette

template <> struct std::hash<marionette::JointId>
{
    size_t operator()(marionette::JointId id) const noexcept { return id.value; }
};

Q_DECLARE_METATYPE(marionette::JointId)
