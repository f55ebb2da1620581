#include "jointeditcommand.h"

#include "model/document.h"

#include <algorithm>

namespace marionette {

JointEditCommand::JointEditCommand(Document *document, ChangeEvent::Parts parts)
    : DocumentCommand(document), m_parts(parts)
{}

void JointEditCommand::setEdit(std::vector<RigJoint> before, std::vector<RigJoint> after)
{
    m_before.clear();
    m_after.clear();
    const size_t n = std::min(before.size(), after.size());
    for (size_t i = 0; i < n; ++i) {
        if (before[i] == after[i])
            continue;
        m_before.push_back(std::move(before[i]));
        m_after.push_back(std::move(after[i]));
    }
    if (m_after.empty())
        markNoOp();
}

void JointEditCommand::mergeEdit(const JointEditCommand &later)
{
    for (size_t i = 0; i < later.m_after.size(); ++i) {
        const JointId id = later.m_after[i].id;
        auto it = std::find_if(m_after.begin(), m_after.end(),
                               [id](const RigJoint &j) { return j.id == id; });
        if (it != m_after.end()) {
            *it = later.m_after[i];
        } else {
            m_before.push_back(later.m_before[i]);
            m_after.push_back(later.m_after[i]);
        }
    }
    // Dragging back to where it started leaves nothing to undo: QUndoStack then drops the step.
    if (m_before == m_after)
        setObsolete(true);
}

std::vector<JointId> JointEditCommand::joints() const
{
    std::vector<JointId> ids;
    ids.reserve(m_after.size());
    for (const RigJoint &j : m_after)
        ids.push_back(j.id);
    return ids;
}

void JointEditCommand::redo()
{
    if (!isInert())
        document()->setJoints(m_after, m_parts);
}

void JointEditCommand::undo()
{
    if (!isInert())
        document()->setJoints(m_before, m_parts);
}

} // namespace marionette
