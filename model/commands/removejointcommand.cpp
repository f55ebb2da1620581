#include "removejointcommand.h"

#include "model/animationedit.h"
#include "model/document.h"
#include "model/meshproperties.h"

#include <QCoreApplication>

#include <utility>

namespace marionette {

RemoveJointCommand::RemoveJointCommand(Document *document, JointId joint)
    : DocumentCommand(document)
{
    const Rig &rig = document->rig();
    const RigJoint *removed = rig.joint(joint);
    if (!removed) {
        refuse(QCoreApplication::translate("UndoCommands", "The joint to remove does not exist."));
        return;
    }
    setText(QCoreApplication::translate("UndoCommands", "Remove joint %1").arg(removed->name));
    const JointId parent = removed->parent;

    m_rigBefore = rig;
    m_rigAfter = rig;
    m_rigAfter.removeJoint(joint);

    // Source vertices only: Document::setWeights() copies them onto their duplicates.
    const std::span<const SkinInfluences> weights = meshprops::weights(document->mesh());
    const int sources = std::min<int>(meshprops::sourceVertexCount(document->mesh()),
                                      static_cast<int>(weights.size()));
    for (int v = 0; v < sources; ++v) {
        const SkinInfluences &w = weights[v];
        if (w.weightOf(joint) <= 0.0f)
            continue;
        std::vector<std::pair<JointId, float>> pairs;
        for (int k = 0; k < w.count(); ++k) {
            const JointId target = w.joints[k] == joint ? parent : w.joints[k];
            if (target.isValid())
                pairs.emplace_back(target, w.weights[k]);
        }
        m_vertices.push_back(v);
        m_weightsBefore.push_back(w);
        m_weightsAfter.push_back(SkinInfluences::fromPairs(pairs).quantisedToPercent());
    }

    // Its keys go; its children's keys are re-expressed in their new parent's frame so the
    // animation stays the same in world space.
    const Animation &animation = document->content().animation;
    const std::vector<JointId> children = rig.children(joint);
    const Animation reexpressed =
        reexpressedForHierarchy(animation, m_rigBefore, m_rigAfter, children);
    m_hadKeys = !(reexpressed == animation);
    if (m_hadKeys) {
        m_animationBefore = animation;
        m_animationAfter = reexpressed;
    }
}

void RemoveJointCommand::redo()
{
    if (isInert())
        return;
    Document *doc = document();
    // Weights first, so no view ever sees a weight on a joint the rig no longer has.
    if (!m_vertices.empty())
        doc->setWeights(m_vertices, m_weightsAfter);
    if (m_hadKeys)
        doc->setAnimation(m_animationAfter);
    doc->setRig(m_rigAfter);
}

void RemoveJointCommand::undo()
{
    if (isInert())
        return;
    Document *doc = document();
    // The joint comes back before anything refers to it again.
    doc->setRig(m_rigBefore);
    if (m_hadKeys)
        doc->setAnimation(m_animationBefore);
    if (!m_vertices.empty())
        doc->setWeights(m_vertices, m_weightsBefore);
}

} // namespace marionette
