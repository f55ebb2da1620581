#pragma once

#include "documentcommand.h"

#include "model/animation.h"
#include "model/rig.h"
#include "model/skininfluences.h"

#include <vector>

namespace marionette {

/// Removes one joint. Its children move to its parent keeping their rest world transform
/// (Rig::removeJoint); the weight it had on each vertex moves to its parent (so the mesh stays
/// bound), or, for a root, is dropped and the vertex's other weights renormalised (a vertex left
/// with nothing becomes unskinned). Its animation keys go too, and its children's keys are
/// re-expressed so their animated world transforms stay (reexpressedForHierarchy()). Undo brings
/// everything back.
/// Refused when the joint does not exist.
class RemoveJointCommand : public DocumentCommand
{
public:
    RemoveJointCommand(Document *document, JointId joint);

    std::size_t memoryUsage() const override;

protected:
    void apply(DocumentEdit &edit) override;

private:
    // What the document does not hold (the state after the removal, until redo swaps it in).
    Rig m_rig;
    std::vector<int> m_vertices;
    std::vector<SkinInfluences> m_weights;
    bool m_hadKeys = false;
    Animation m_animation;
};

} // namespace marionette
