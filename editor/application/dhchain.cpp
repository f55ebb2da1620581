#include "editor/application/dhchain.h"

#include "model/rig.h"

#include <QCoreApplication>

namespace marionette {

std::optional<DhChain> DhChain::build(const Rig &rig, JointId root, JointId end, QString *error)
{
    const std::optional<Skeleton> skeleton = rig.buildSkeleton(error);
    if (!skeleton)
        return std::nullopt;
    const int rootIndex = rig.indexOf(root);
    const int endIndex = rig.indexOf(end);
    const RigJoint *rootJoint = rig.joint(root);
    const RigJoint *endJoint = rig.joint(end);
    if (!rootJoint || !endJoint) {
        *error = QCoreApplication::translate("DhChain", "Select the chain's joints first.");
        return std::nullopt;
    }
    std::optional<DhTable> table = DhTable::fromSkeletonChain(*skeleton, endIndex, rootIndex);
    if (!table || !rig.isAncestorOrSelf(root, end)) {
        *error = QCoreApplication::translate("DhChain",
                                             "%1 is not below %2: there is no chain from %2 to %1")
                     .arg(endJoint->name, rootJoint->name);
        return std::nullopt;
    }
    DhChain chain;
    chain.root = root;
    chain.end = end;
    std::vector<Eigen::Vector3d> angles;
    for (const RigJoint &joint : rig.joints())
        angles.push_back(joint.pose);
    chain.q = table->jointValues(angles);
    const std::vector<Eigen::Matrix4d> world = rig.posedWorldMatrices();
    const int parent = rig.indexOf(rootJoint->parent);
    const Eigen::Matrix4d base = parent >= 0 ? world[parent] : Eigen::Matrix4d::Identity();
    chain.frames.push_back(base);
    for (std::size_t i = 0; i < table->links.size(); ++i) {
        chain.t = chain.t * table->links[i].matrix(chain.q[i]);
        chain.frames.push_back(base * chain.t);
        const DhLinkSource &source = table->sources[i];
        chain.jointNames.push_back(source.isFixed() ? QString() : rig.joints()[source.joint].name);
    }
    chain.fk = base.inverse() * world[endIndex];
    chain.table = std::move(*table);
    return chain;
}

} // namespace marionette
