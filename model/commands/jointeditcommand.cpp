#include "jointeditcommand.h"

#include "model/document.h"
#include "model/documentedit.h"

#include <algorithm>

namespace marionette {

JointEditCommand::JointEditCommand(Document *document) : DocumentCommand(document) {}

void JointEditCommand::setEdit(const std::vector<RigJoint> &before, std::vector<RigJoint> after)
{
    m_stored.clear();
    const size_t n = std::min(before.size(), after.size());
    for (size_t i = 0; i < n; ++i) {
        if (before[i] == after[i])
            continue;
        m_parts |= ChangeEvent::Parts::fromInt(changedJointParts(before[i], after[i]));
        m_stored.push_back(std::move(after[i]));
    }
    if (m_stored.empty())
        markNoOp();
}

void JointEditCommand::mergeEdit(const JointEditCommand &later)
{
    // Both have run: this one stores the values before it, `later` the values between the two.
    // Joints only `later` changed keep its stored (older) values.
    for (const RigJoint &joint : later.m_stored) {
        const bool mine = std::any_of(m_stored.begin(), m_stored.end(),
                                      [&](const RigJoint &j) { return j.id == joint.id; });
        if (!mine)
            m_stored.push_back(joint);
    }
    m_parts |= later.m_parts;
    // Dragging back to where it started leaves nothing to undo: QUndoStack then drops the step.
    const Rig &rig = document()->rig();
    const bool unchanged = std::all_of(m_stored.begin(), m_stored.end(), [&](const RigJoint &j) {
        const RigJoint *current = rig.joint(j.id);
        return current && *current == j;
    });
    if (unchanged)
        setObsolete(true);
}

std::vector<JointId> JointEditCommand::joints() const
{
    std::vector<JointId> ids;
    ids.reserve(m_stored.size());
    for (const RigJoint &j : m_stored)
        ids.push_back(j.id);
    return ids;
}

std::size_t JointEditCommand::memoryUsage() const
{
    return DocumentCommand::memoryUsage() + m_stored.size() * sizeof(RigJoint);
}

void JointEditCommand::apply(DocumentEdit &edit)
{
    edit.swapJoints(m_stored, m_parts);
}

} // namespace marionette
