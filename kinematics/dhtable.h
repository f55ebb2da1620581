#pragma once

#include "dhlink.h"

#include <Eigen/Core>

#include <optional>
#include <span>
#include <string>
#include <vector>

namespace marionette {

class Skeleton;

/// Where a DH link's joint value comes from: skeleton joint `joint`, pose angle `axis`
/// (0 = x, 1 = y, 2 = z; a hinge uses 0). joint == -1 marks a fixed link (q is always 0).
struct DhLinkSource
{
    int joint = -1;
    int axis = 0;

    bool isFixed() const { return joint < 0; }
    friend bool operator==(const DhLinkSource &, const DhLinkSource &) = default;
};

/// A DH table derived from a skeleton chain (what the editor's DH table panel shows).
/// T = A_1…A_n(q) equals the end joint's world matrix expressed in the frame of the chain root's
/// parent (the model frame when the chain starts at a skeleton root). Each ball joint becomes
/// revolute links for z, y and x (R = Rz·Ry·Rx), a hinge one link, and offsets, rest rotations
/// and axis changes become fixed links; rows are packed greedily, so most rows do several jobs.
struct DhTable
{
    std::vector<DhLink> links;
    /// One per link: the skeleton joint and axis that drive it, or fixed.
    std::vector<DhLinkSource> sources;
    /// Skeleton joints of the chain, root first, end effector last.
    std::vector<int> chain;

    /// Table for the chain from `chainRoot` (or the root of `endJoint`'s tree when -1) down to
    /// `endJoint`. nullopt and a message when a joint index is out of range or `chainRoot` is not
    /// an ancestor of `endJoint`.
    static std::optional<DhTable> fromSkeletonChain(const Skeleton &skeleton, int endJoint,
                                                    int chainRoot = -1,
                                                    std::string *error = nullptr);

    /// DH joint values from pose angles (radians, one Vector3d per skeleton joint): q[i] is
    /// angles[sources[i].joint][sources[i].axis], 0 for fixed links. q.size() == links.size().
    void jointValues(std::span<const Eigen::Vector3d> angles, std::span<double> q) const;
    /// Allocating convenience form of jointValues().
    std::vector<double> jointValues(std::span<const Eigen::Vector3d> angles) const;
};

} // namespace marionette
