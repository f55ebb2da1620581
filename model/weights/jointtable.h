#pragma once

#include "model/jointid.h"

#include <QSet>

#include <vector>

namespace marionette {

class Rig;

/// The facts about joints that the per-vertex weight rules look up in their inner loops, made
/// once from a rig: which joints exist, which are locked, and each joint's l_/r_ mirror partner
/// (mirrorPartner() in model/commands/jointmirror.h). Sorted arrays, so a lookup is a binary
/// search over the rig's few joints rather than a hash per vertex and slot.
class JointTable
{
public:
    JointTable() = default;
    explicit JointTable(const Rig &rig, const QSet<JointId> &locked = {});

    bool contains(JointId joint) const { return find(joint) >= 0; }
    bool isLocked(JointId joint) const;
    bool hasLocks() const { return m_anyLocked; }
    /// The l_/r_ partner of `joint`; invalid for a joint without one (a centre joint).
    JointId partner(JointId joint) const;
    /// The joint that plays `joint`'s part on the other side: its partner, or itself.
    JointId mirrored(JointId joint) const;

private:
    int find(JointId joint) const;

    struct Entry
    {
        JointId joint;
        JointId partner;
        bool locked = false;
    };
    std::vector<Entry> m_entries; // ascending by joint
    bool m_anyLocked = false;
};

} // namespace marionette
