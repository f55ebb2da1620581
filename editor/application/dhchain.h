#pragma once

#include "kinematics/dhtable.h"
#include "model/jointid.h"

#include <Eigen/Core>
#include <QString>

#include <optional>
#include <vector>

namespace marionette {

class Rig;

/// The Denavit-Hartenberg view of a skeleton chain as the editor shows it (issue 8 §7): the
/// table of `DhTable::fromSkeletonChain`, the joint values of the current pose, the link frames
/// in model space (the frame of the root's parent, then that times A_1, A_1·A_2, …) for the
/// viewport, T = A_1…A_n and the end joint's FK in the root's parent frame (T must equal it).
struct DhChain
{
    JointId root;
    JointId end;
    DhTable table;
    std::vector<double> q;
    /// Model-space frames, base first (links.size() + 1 matrices).
    std::vector<Eigen::Matrix4d> frames;
    Eigen::Matrix4d t = Eigen::Matrix4d::Identity();
    Eigen::Matrix4d fk = Eigen::Matrix4d::Identity();
    /// Joint names of the link sources ("" for a fixed link), per link.
    std::vector<QString> jointNames;

    /// The chain from `root` down to `end` in the rig's current pose; nullopt and a translated
    /// `error` when the rig does not build or `end` is not below `root`.
    static std::optional<DhChain> build(const Rig &rig, JointId root, JointId end, QString *error);
};

} // namespace marionette
