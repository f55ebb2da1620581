#pragma once

#include "jointeditcommand.h"

#include <Eigen/Core>

#include <vector>

namespace marionette {

class Rig;

/// One joint pivot and the rest world position it should move to.
struct JointMove
{
    JointId joint;
    Eigen::Vector3d worldPosition = Eigen::Vector3d::Zero();
};

/// Moves the rest pivots of one or more joints to new world positions (the mirror mode moves an
/// l_/r_ pair together, see mirroredJointMoves()). Only offsets change; rotations stay. In
/// ChildrenFollow mode the children keep their offsets (the subtree moves along); in ChildrenStay
/// mode the children's offsets are compensated so they keep their world positions. A joint in
/// the list that is below another one gets its own requested position in both modes.
/// Refused when a joint does not exist or a position is not finite.
class MoveJointCommand : public JointEditCommand
{
public:
    enum class Mode { ChildrenFollow, ChildrenStay };

    /// `mergeKey` != 0 lets consecutive moves with the same key, mode and joints merge into one
    /// undo step (keyboard nudges); a drag previews and pushes one command, so it passes 0.
    MoveJointCommand(Document *document, JointId joint, const Eigen::Vector3d &worldPosition,
                     Mode mode = Mode::ChildrenFollow, int mergeKey = 0);
    MoveJointCommand(Document *document, const std::vector<JointMove> &moves,
                     Mode mode = Mode::ChildrenFollow, int mergeKey = 0);

    /// Why `moves` cannot be applied to `rig` (translated), or an empty string when they can.
    static QString validate(const Rig &rig, const std::vector<JointMove> &moves);

    /// The joints `moves` change, as they are after the move (what the command applies; what a
    /// drag previews). Empty when the moves are invalid for `rig` or change nothing.
    static std::vector<RigJoint> movedJoints(const Rig &rig, const std::vector<JointMove> &moves,
                                             Mode mode);

    Mode mode() const { return m_mode; }

    int id() const override;
    bool mergeWith(const QUndoCommand *other) override;

private:
    void init(const std::vector<JointMove> &moves);

    Mode m_mode;
    int m_mergeKey;
    std::vector<JointId> m_moved;
};

} // namespace marionette
