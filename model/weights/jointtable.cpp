#include "jointtable.h"

#include "model/commands/jointmirror.h"
#include "model/rig.h"

#include <algorithm>

namespace marionette {

JointTable::JointTable(const Rig &rig, const QSet<JointId> &locked)
{
    m_entries.reserve(rig.joints().size());
    for (const RigJoint &joint : rig.joints()) {
        const bool isLocked = locked.contains(joint.id);
        m_entries.push_back(Entry{joint.id, mirrorPartner(rig, joint.id), isLocked});
        m_anyLocked = m_anyLocked || isLocked;
    }
    std::sort(m_entries.begin(), m_entries.end(),
              [](const Entry &a, const Entry &b) { return a.joint < b.joint; });
}

int JointTable::find(JointId joint) const
{
    const auto it = std::lower_bound(m_entries.begin(), m_entries.end(), joint,
                                     [](const Entry &e, JointId j) { return e.joint < j; });
    return it != m_entries.end() && it->joint == joint ? int(it - m_entries.begin()) : -1;
}

bool JointTable::isLocked(JointId joint) const
{
    if (!m_anyLocked)
        return false;
    const int i = find(joint);
    return i >= 0 && m_entries[i].locked;
}

JointId JointTable::partner(JointId joint) const
{
    const int i = find(joint);
    return i >= 0 ? m_entries[i].partner : JointId{};
}

JointId JointTable::mirrored(JointId joint) const
{
    const JointId p = partner(joint);
    return p.isValid() ? p : joint;
}

} // namespace marionette
