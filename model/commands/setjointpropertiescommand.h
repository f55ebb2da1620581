#pragma once

#include "jointeditcommand.h"

namespace marionette {

class Rig;

/// The joint inspector's general edit: H-Anim name, joint type, hinge axis, colour (and
/// hasColor) and comment of one joint, taken from `newJoint`; its other fields (name, parent,
/// offset, rest rotation, limits, pose) have their own commands and are left as they are.
/// A changed hinge axis is normalised. Refused (validate()) for a missing joint, a zero or
/// non-finite axis, a colour outside 0..1, or an H-Anim name another joint already plays.
class SetJointPropertiesCommand : public JointEditCommand
{
public:
    /// Old values taken from the document.
    SetJointPropertiesCommand(Document *document, const RigJoint &newJoint);
    /// Why `newJoint`'s property fields cannot be applied to `rig` (translated), or empty.
    static QString validate(const Rig &rig, const RigJoint &newJoint);

private:
    void init(const RigJoint &oldJoint, const RigJoint &newJoint);
};

} // namespace marionette
