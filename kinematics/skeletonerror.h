#pragma once

#include <string>

namespace marionette {

/// What Skeleton::build() found wrong with a description.
enum class SkeletonIssue {
    None,
    EmptyName,     ///< a joint has no name
    DuplicateName, ///< two joints share `jointName`; `detail` is the index of the first one
    UnknownParent, ///< `detail` is the parent name that matches no joint
    Cycle,         ///< the parent chain loops; `detail` is the loop ("a -> b -> a")
    NotFinite,     ///< `detail` names the field: "offset", "rest rotation" or "axis"
    ZeroHingeAxis, ///< a hinge axis of (near) zero length
    InvalidLimits, ///< `detail` is DofLimits::validate()'s message
};

/// A structured build error, so a caller (CLI, model) can word it in its own, translated terms.
/// `joint` is the joint's index in the description (not the sorted skeleton).
struct SkeletonError
{
    SkeletonIssue issue = SkeletonIssue::None;
    int joint = -1;
    std::string jointName;
    std::string detail;

    /// English one-line message naming the joint, e.g. "joint 'l_knee': unknown parent 'l_hipp'".
    std::string message() const;
};

} // namespace marionette
