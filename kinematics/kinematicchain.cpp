#include "kinematicchain.h"

#include "skeleton.h"

#include <algorithm>

namespace marionette {

namespace {

bool isPinned(const ChainSelection &s, int joint)
{
    return std::find(s.pinned.begin(), s.pinned.end(), joint) != s.pinned.end();
}

/// True when some pinned joint lies strictly below `joint`.
bool carriesPinned(const Skeleton &skeleton, const ChainSelection &s, int joint)
{
    for (int p : s.pinned) {
        if (p != joint && isAncestorOrSelf(skeleton, joint, p))
            return true;
    }
    return false;
}

} // namespace

bool isAncestorOrSelf(const Skeleton &skeleton, int ancestor, int joint)
{
    for (int k = joint; k >= 0; k = skeleton.parent(k)) {
        if (k == ancestor)
            return true;
    }
    return false;
}

int buildMovingChain(const Skeleton &skeleton, const ChainSelection &s, std::span<int> out)
{
    // Collected effector first, then reversed in place.
    int n = 0;
    auto add = [&](int joint) {
        if (!out.empty())
            out[n] = joint;
        ++n;
    };
    add(s.endEffector);
    int above = 0;
    for (int k = skeleton.parent(s.endEffector); k >= 0; k = skeleton.parent(k)) {
        if (s.chainLength > 0 && above == s.chainLength)
            break;
        if (carriesPinned(skeleton, s, k))
            break;
        add(k);
        ++above;
        if (k == s.chainRoot || isPinned(s, k))
            break;
    }
    if (!out.empty())
        std::reverse(out.begin(), out.begin() + n);
    return n;
}

} // namespace marionette
