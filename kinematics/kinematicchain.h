#pragma once

#include <span>

namespace marionette {

class Skeleton;

/// Which joints may move an end effector (for IK and reach sampling).
struct ChainSelection
{
    int endEffector = -1;
    /// Highest joint that may move; -1 = no such bound.
    int chainRoot = -1;
    /// Most joints above the end effector that may move (its parent, grandparent, …);
    /// 0 = no such bound.
    int chainLength = 0;
    /// Joints that must stay where they are. A pinned joint may still turn (that does not move
    /// its pivot), but nothing above it may: the chain stops at the first pinned joint, and
    /// before any joint that has a pinned joint below it (turning such a joint would carry the
    /// pinned one along).
    std::span<const int> pinned;
};

/// Writes the chain for `selection` into `out`, top joint first and the end effector last, and
/// returns its length (the end effector included, so ≥ 1 for a valid effector). Walks up from
/// the effector's parent and stops at `chainRoot` (included), after `chainLength` joints, at a
/// pinned joint (included), before a joint above a pinned joint, or at the tree's root. With an
/// empty `out` it only counts. Indices must be valid (IkJob::validate() checks them).
int buildMovingChain(const Skeleton &skeleton, const ChainSelection &selection,
                     std::span<int> out = {});

/// True when `ancestor` is `joint` or above it.
bool isAncestorOrSelf(const Skeleton &skeleton, int ancestor, int joint);

} // namespace marionette
