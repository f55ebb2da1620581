#include "jointpicker.h"

#include "model/documentcontent.h"
#include "model/raycast.h"

#include <algorithm>

namespace marionette {

Eigen::AlignedBox3d restModelBounds(const DocumentContent &content)
{
    Eigen::AlignedBox3d box;
    for (const auto vh : content.mesh.vertices()) {
        const auto &p = content.mesh.point(vh);
        box.extend(Eigen::Vector3d(p[0], p[1], p[2]));
    }
    for (const Eigen::Vector3d &p : content.rig.restWorldPositions())
        box.extend(p);
    return box;
}

double jointDisplayRadius(const DocumentContent &content)
{
    const Eigen::AlignedBox3d box = restModelBounds(content);
    const double size = box.isEmpty() ? 1.8 : box.sizes().maxCoeff();
    return 0.015 * std::max(size, 1e-3);
}

JointId pickJoint(const Rig &rig, const ToolEvent &event, double jointRadius, double tolerancePx)
{
    const std::vector<Eigen::Matrix4d> world = rig.posedWorldMatrices();
    std::vector<Eigen::Vector3d> centres;
    centres.reserve(world.size());
    for (const Eigen::Matrix4d &w : world)
        centres.emplace_back(w.topRightCorner<3, 1>());
    // A drawn sphere under the cursor: the first one along the ray (nearest the camera).
    const Ray ray{event.rayOrigin, event.rayDirection.normalized()};
    const JointHit hit = pickJointSphere(ray, centres, jointRadius);
    if (hit.isValid() && hit.joint < rig.jointCount())
        return rig.joints()[hit.joint].id;
    // Otherwise a joint drawn small (zoomed out) still picks within a few pixels.
    const ScreenPick near = pickScreenPoint(
        event.viewProjection, Eigen::Vector2d(event.viewSize.width(), event.viewSize.height()),
        centres, Eigen::Vector2d(event.position.x(), event.position.y()), tolerancePx);
    if (near.isValid() && near.index < rig.jointCount())
        return rig.joints()[near.index].id;
    return {};
}

} // namespace marionette
