#pragma once

#include "jointeditcommand.h"

#include <QString>

namespace marionette {

class Rig;

/// Renames one joint. Refused (see validateName()) for an empty name, one MS3D cannot store
/// (more than 31 characters, or characters outside printable Latin-1) or one another joint has.
/// Renaming to the current name is a no-op.
class RenameJointCommand : public JointEditCommand
{
public:
    /// Longest joint name an MS3D file stores (char[32] with its terminating NUL).
    static constexpr int kMaxNameLength = 31;

    RenameJointCommand(Document *document, JointId joint, const QString &newName);

    /// Why `name` cannot name joint `self` in `rig` (translated), or an empty string when it can.
    /// `self` is excluded from the "already used" check (invalid for a joint not yet added).
    static QString validateName(const Rig &rig, const QString &name, JointId self = {});
};

} // namespace marionette
