#pragma once

#include "documentcommand.h"

#include "model/rig.h"

#include <Eigen/Core>

#include <memory>

namespace marionette {

/// Adds one joint. The name is made unique ("joint", "joint.1", ...); the new joint gets a fresh
/// JointId (jointId()), the same on every redo, so later commands can refer to it. Refused when
/// the parent does not exist, the position is not finite or the name cannot be stored.
class AddJointCommand : public DocumentCommand
{
public:
    /// A ball joint under `parent` (invalid: a new root) at `offset` from the parent's pivot, in
    /// the parent's rest frame. An empty `name` means "joint".
    AddJointCommand(Document *document, JointId parent, const Eigen::Vector3d &offset,
                    const QString &name = QString());
    /// `joint` with all its fields (parent, offset, type, limits, H-Anim name, ...); its id is
    /// replaced by a fresh one and its name made unique.
    AddJointCommand(Document *document, const RigJoint &joint);
    /// A ball joint under `parent` whose rest pivot lands on `worldPosition`.
    static std::unique_ptr<AddJointCommand> atWorldPosition(Document *document, JointId parent,
                                                            const Eigen::Vector3d &worldPosition,
                                                            const QString &name = QString());

    /// Id the new joint has once redone (invalid when refused).
    JointId jointId() const { return m_id; }

    std::size_t memoryUsage() const override;

protected:
    void apply(DocumentEdit &edit) override;

private:
    void init(RigJoint joint);

    Rig m_rig; // the rig the document does not hold: with the joint before redo
    JointId m_id;
};

} // namespace marionette
