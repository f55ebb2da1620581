#pragma once

#include "documentcommand.h"

#include "model/animation.h"
#include "model/rig.h"

namespace marionette {

/// Moves a joint (with its subtree) under another parent, or makes it a root (invalid parent),
/// keeping the rest world transform of the joint and so of its whole subtree: its offset and
/// rest rotation are re-expressed in the new parent's frame, and so are its animation keys
/// (reexpressedForHierarchy()), so the animation stays the same in world space. Refused (see
/// validate()) when the joint or the new parent does not exist or the new parent is inside the
/// joint's subtree.
class ReparentJointCommand : public DocumentCommand
{
public:
    ReparentJointCommand(Document *document, JointId joint, JointId newParent);

    /// Why `joint` cannot move under `newParent` (translated), or an empty string when it can.
    static QString validate(const Rig &rig, JointId joint, JointId newParent);

    std::size_t memoryUsage() const override;

protected:
    void apply(DocumentEdit &edit) override;

private:
    Rig m_rig; // the rig the document does not hold
    bool m_changesKeys = false;
    Animation m_animation; // the keys the document does not hold (when they change)
};

} // namespace marionette
