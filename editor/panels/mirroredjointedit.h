#pragma once

#include "model/jointid.h"

#include "kinematics/doflimits.h"

#include <Eigen/Core>
#include <QString>

#include <functional>
#include <memory>

namespace marionette {

class DocumentCommand;
class Document;
class EditorState;

/// Inspector edits under mirror mode: an edit of an l_/r_ joint is made, mirrored across the
/// X = 0 plane, to its partner too, both in one undo step. Reflecting a joint frame across X
/// keeps rotations about X and reverses those about Y and Z, so Euler angles (x, y, z) become
/// (x, −y, −z), an axis (ax, ay, az) becomes (ax, −ay, −az) and a limit [a, b] about Y or Z
/// becomes [−b, −a].
class MirroredJointEdit
{
public:
    /// Builds the command for `target`; `mirrored` is true for the partner.
    using CommandFactory =
        std::function<std::unique_ptr<DocumentCommand>(JointId target, bool mirrored)>;

    /// Pushes `make(joint, false)` and, when mirror mode is on and `joint` has a partner,
    /// `make(partner, true)` in one macro. False with the reason when the edit was refused
    /// (a refused partner edit is left out; the edit of `joint` still applies).
    static bool push(EditorState *state, JointId joint, const CommandFactory &make, QString *error);

    /// Renames `joint`; in mirror mode its partner gets the other side's name ("l_wrist" ->
    /// "r_wrist"). A name without a side prefix has no mirror image: only `joint` is renamed.
    static bool rename(EditorState *state, JointId joint, const QString &name, QString *error);
    /// Sets the H-Anim name the same way.
    static bool setHanimName(EditorState *state, JointId joint, const QString &hanimName,
                             QString *error);

    static Eigen::Vector3d mirroredRotation(const Eigen::Vector3d &euler);
    static Eigen::Vector3d mirroredAxis(const Eigen::Vector3d &axis);
    static DofLimits mirroredLimits(const DofLimits &limits);
};

} // namespace marionette
