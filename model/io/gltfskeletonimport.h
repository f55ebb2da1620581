#pragma once

#include "gltfnodes.h"
#include "tinygltf.h"

#include "model/animation.h"
#include "model/rigjoint.h"

#include <QString>
#include <QStringList>

#include <vector>

namespace marionette {

/// The rig and keys a glTF's first skin and first animation give.
struct GltfSkeleton
{
    /// Parents first; JointId = position + 1.
    std::vector<RigJoint> joints;
    /// Per glTF node: the joint it is, invalid for other nodes.
    std::vector<JointId> jointOfNode;
    Animation animation;
};

/// Reads the skin used by the first skinned mesh of the scene (else the first skin): joints in
/// hierarchy order, parents = nearest joint ancestors, rest pose = the inverse bind matrices
/// (without scale: a document joint has none), names made unique, Marionette's node extras.
/// Then the first animation's rotation and translation channels of those joints, converted to
/// MS3D keys relative to the rest pose. No skin gives an empty skeleton.
bool importGltfSkeleton(const tinygltf::Model &model, const GltfNodeGraph &graph, GltfSkeleton *out,
                        QString *problem, QStringList *warnings);

} // namespace marionette
