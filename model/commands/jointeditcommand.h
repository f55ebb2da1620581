#pragma once

#include "documentcommand.h"

#include "model/changeevent.h"
#include "model/rigjoint.h"

#include <vector>

namespace marionette {

/// Shared machinery of the commands that change fields of existing joints without changing the
/// hierarchy (rename, move, rest rotation, limits, properties, pose): the joints concerned,
/// matched by JointId, swapped with the document's on redo and undo alike. Not a user action
/// itself: the subclasses are.
class JointEditCommand : public DocumentCommand
{
public:
    /// Joints this command changes.
    std::vector<JointId> joints() const;
    /// The joints as the other side of the swap holds them: the new values before the command
    /// first ran (and after each undo), the old ones after each redo.
    const std::vector<RigJoint> &storedJoints() const { return m_stored; }
    std::size_t memoryUsage() const override;

protected:
    explicit JointEditCommand(Document *document);
    void apply(DocumentEdit &edit) override;
    /// Records the edit (same joints in both, same order) and which parts it changes. Pairs
    /// that are equal are dropped; when none is left the command is a no-op. Parents must not
    /// change (see ReparentJoint).
    void setEdit(const std::vector<RigJoint> &before, std::vector<RigJoint> after);
    /// Folds `later` (which ran right after this one) into this command: this one keeps the
    /// state before both, so one undo goes back before both. Becomes obsolete when the sum
    /// changes nothing.
    void mergeEdit(const JointEditCommand &later);

private:
    ChangeEvent::Parts m_parts;
    std::vector<RigJoint> m_stored;
};

} // namespace marionette
