#include "jointmirror.h"

#include "model/rig.h"

namespace marionette {

QString mirroredSideName(const QString &name)
{
    if (name.size() > 2 && name.startsWith(QLatin1String("l_")))
        return QLatin1String("r_") + name.mid(2);
    if (name.size() > 2 && name.startsWith(QLatin1String("r_")))
        return QLatin1String("l_") + name.mid(2);
    return {};
}

JointId mirrorPartner(const Rig &rig, JointId joint)
{
    const RigJoint *j = rig.joint(joint);
    if (!j)
        return {};
    const QString hanimPartner = mirroredSideName(j->hanimName);
    if (!hanimPartner.isEmpty()) {
        const JointId partner = rig.findByHanimName(hanimPartner);
        if (partner.isValid() && partner != joint)
            return partner;
    }
    const QString namePartner = mirroredSideName(j->name);
    if (!namePartner.isEmpty()) {
        const JointId partner = rig.findByName(namePartner);
        if (partner.isValid() && partner != joint)
            return partner;
    }
    return {};
}

Eigen::Vector3d mirroredAcrossX(const Eigen::Vector3d &position)
{
    return {-position.x(), position.y(), position.z()};
}

std::vector<JointMove> mirroredJointMoves(const Rig &rig, JointId joint,
                                          const Eigen::Vector3d &worldPosition)
{
    std::vector<JointMove> moves{JointMove{joint, worldPosition}};
    const JointId partner = mirrorPartner(rig, joint);
    if (partner.isValid())
        moves.push_back(JointMove{partner, mirroredAcrossX(worldPosition)});
    return moves;
}

} // namespace marionette
