#pragma once

#include "toolevent.h"

#include "model/jointid.h"

#include <Eigen/Geometry>

namespace marionette {

struct DocumentContent;
class Rig;

/// Bounds of the model in its rest pose: mesh vertices and joint pivots (empty box if neither).
Eigen::AlignedBox3d restModelBounds(const DocumentContent &content);

/// Radius the viewport draws joint spheres with: 1.5% of the model's size (its largest extent),
/// so a humanoid in metres gets 2.7 cm spheres and one in centimetres 2.7 cm too. The viewport
/// and the tools both use it, so a click hits what is drawn.
double jointDisplayRadius(const DocumentContent &content);

/// The joint under the cursor of `event`, picked on the CPU (model/raycast.h) at the joints'
/// posed positions: among the joints whose drawn sphere the cursor's ray crosses the one nearest
/// the camera; otherwise the joint whose centre is nearest on screen within `tolerancePx`;
/// otherwise invalid.
JointId pickJoint(const Rig &rig, const ToolEvent &event, double jointRadius,
                  double tolerancePx = 8.0);

} // namespace marionette
