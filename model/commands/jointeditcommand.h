#pragma once

#include "documentcommand.h"

#include "model/changeevent.h"
#include "model/rigjoint.h"

#include <vector>

namespace marionette {

/// Shared machinery of the commands that change fields of existing joints without changing the
/// hierarchy (rename, move, rest rotation, limits, properties, pose): the before/after copies of
/// the joints concerned, matched by JointId. redo() and undo() call Document::setJoints().
/// Not a user action itself: the subclasses are.
class JointEditCommand : public DocumentCommand
{
public:
    void redo() override;
    void undo() override;

    /// Joints this command changes.
    std::vector<JointId> joints() const;
    /// The joints as redo() sets them.
    const std::vector<RigJoint> &after() const { return m_after; }
    /// The joints as undo() restores them.
    const std::vector<RigJoint> &before() const { return m_before; }

protected:
    JointEditCommand(Document *document, ChangeEvent::Parts parts);
    /// Records the edit (same joints in both, same order). Pairs that are equal are dropped;
    /// when none is left the command is a no-op. Parents must not change (see ReparentJoint).
    void setEdit(std::vector<RigJoint> before, std::vector<RigJoint> after);
    /// Folds `later` (which ran right after this one) into this command: this one's old values
    /// are kept, the later new ones win. Becomes obsolete when the sum changes nothing.
    void mergeEdit(const JointEditCommand &later);

private:
    ChangeEvent::Parts m_parts;
    std::vector<RigJoint> m_before;
    std::vector<RigJoint> m_after;
};

} // namespace marionette
