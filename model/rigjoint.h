#pragma once

#include "jointid.h"

#include "kinematics/doflimits.h"
#include "kinematics/jointtype.h"

#include <Eigen/Core>
#include <QString>

#include <array>
#include <cstdint>

namespace marionette {

/// One joint of the editable rig: identity, hierarchy, rest transform, joint type and DOF limits,
/// H-Anim naming and display/file metadata, and the current preview pose.
struct RigJoint
{
    JointId id;
    /// Parent joint; invalid for a root.
    JointId parent;
    /// The joint's own name (unique in the rig, at most 31 Latin-1 characters for MS3D).
    QString name;
    /// The H-Anim 2.0 joint name this joint plays (e.g. "l_knee"), empty if none.
    QString hanimName;
    QString comment;

    /// Pivot relative to the parent's origin, in the parent's frame (model units; metres in the
    /// H-Anim frame). Rest rotation in radians, X-Y-Z (R = Rz·Ry·Rx).
    Eigen::Vector3d offset = Eigen::Vector3d::Zero();
    Eigen::Vector3d restRotation = Eigen::Vector3d::Zero();

    JointType type = JointType::Ball;
    /// Hinge axis (unit, in the joint's rest frame).
    Eigen::Vector3d axis = Eigen::Vector3d::UnitX();
    DofLimits limits;

    /// Preview pose angles (radians) applied after the rest rotation: L = T·R(rest)·R(pose).
    Eigen::Vector3d pose = Eigen::Vector3d::Zero();

    /// The colour MS3D files get for joints that have none of their own.
    static constexpr std::array<float, 3> kDefaultColor{1.0f, 1.0f, 0.0f};
    /// Display colour (RGB 0..1, the MS3D joint-extra colour); hasColor false = the editor's
    /// theme colour (and kDefaultColor in files; a file colour equal to it reads as "none").
    std::array<float, 3> color = kDefaultColor;
    bool hasColor = false;
    /// MS3D editor flags (selected, dirty, ...), kept for a faithful round trip.
    std::uint8_t ms3dFlags = 0;
    /// Parent name exactly as a file gave it, when that is not the parent's own name: a name that
    /// matched no joint (the joint is then a root), or the spelling of one matched ignoring case.
    /// Written back while it still applies (the root's parent name still names no joint, the
    /// parent's name still equals it ignoring case), so such files survive a round trip.
    QString unresolvedParentName;

    bool operator==(const RigJoint &other) const;
};

/// Which ChangeEvent parts (as ChangeEvent::Part bits) differ between two states of a joint.
unsigned changedJointParts(const RigJoint &a, const RigJoint &b);

} // namespace marionette
