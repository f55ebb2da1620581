#include "removejointcommand.h"

#include "model/animationedit.h"
#include "model/document.h"
#include "model/documentedit.h"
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

    m_rig = rig;
    m_rig.removeJoint(joint);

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
        m_weights.push_back(SkinInfluences::fromPairs(pairs).quantisedToPercent());
    }

    // Its keys go; its children's keys are re-expressed in their new parent's frame so the
    // animation stays the same in world space.
    const Animation &animation = document->content().animation;
    const std::vector<JointId> children = rig.children(joint);
    const Animation reexpressed = reexpressedForHierarchy(animation, rig, m_rig, children);
    m_hadKeys = !(reexpressed == animation);
    if (m_hadKeys) {
        m_animation = reexpressed;
    }
}

std::size_t RemoveJointCommand::memoryUsage() const
{
    return DocumentCommand::memoryUsage() + m_rig.memoryUsage() +
           m_vertices.size() * (sizeof(int) + sizeof(SkinInfluences)) +
           (m_hadKeys ? m_animation.memoryUsage() : 0);
}

void RemoveJointCommand::apply(DocumentEdit &edit)
{
    // One transaction: listeners only look once the weights, keys and rig all agree.
    if (!m_vertices.empty())
        edit.swapWeights(m_vertices, m_weights);
    if (m_hadKeys)
        edit.swapAnimation(m_animation);
    edit.swapRig(m_rig);
}

} // namespace marionette
