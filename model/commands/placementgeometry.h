#pragma once

#include "model/meshgeometry.h"
#include "model/rig.h"

#include <Eigen/Core>

namespace marionette {

/// `geometry` moved by the similarity `transform` (rotation times a uniform scale, then a
/// translation): points p' = T·p; every normal (vertex, face, corner) turned by the rotation
/// alone, never scaled, so unit normals stay unit. Computed in double, stored as float.
MeshGeometry transformedGeometry(const MeshGeometry &geometry, const Eigen::Matrix4d &transform);

/// `rig` moved with its mesh by the similarity `transform`: each root's offset and rest rotation
/// take the whole transform, every other offset only its scale (it is expressed in its parent's
/// frame, which turns along). Hinge axes and limits, being in each joint's own frame, stay.
Rig transformedRig(const Rig &rig, const Eigen::Matrix4d &transform);

/// `rig` with every joint given a fresh JointId after those `current` has handed out (ids are
/// never reused in a document, so a selection or a stale reference cannot land on a stranger).
Rig withFreshIds(const Rig &rig, const Rig &current);

} // namespace marionette
