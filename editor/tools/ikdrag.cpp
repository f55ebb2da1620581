#include "ikdrag.h"

#include "kinematics/kinematicchain.h"
#include "model/rig.h"

#include <QCoreApplication>

#include <string>

namespace marionette {

bool IkDrag::isFoot(const QString &hanimName, const QString &name)
{
    for (const QString &n : {hanimName, name}) {
        const QString lower = n.toLower();
        if (lower == QLatin1String("l_talocrural") || lower == QLatin1String("r_talocrural") ||
            lower == QLatin1String("l_ankle") || lower == QLatin1String("r_ankle"))
            return true;
    }
    return false;
}

std::vector<JointId> IkDrag::pinsFor(const Rig &rig, JointId effector, const IkDragOptions &options)
{
    std::vector<JointId> pins;
    for (const RigJoint &j : rig.joints()) {
        if (j.id == effector)
            continue;
        // A joint the user pinned above the dragged one ends the chain there (it may turn, its
        // pivot stays: the shoulder pinned, the torso keeps still). The feet pin only when they
        // are not what is dragged or above it (dragging a foot moves the leg).
        const bool above = rig.isAncestorOrSelf(j.id, effector);
        if (options.pinned.contains(j.id) ||
            (options.pinFeet && !above && isFoot(j.hanimName, j.name)))
            pins.push_back(j.id);
    }
    return pins;
}

bool IkDrag::begin(const Rig &rig, JointId effector, const IkDragOptions &options, QString *error)
{
    const int index = rig.indexOf(effector);
    const RigJoint *joint = rig.joint(effector);
    if (index < 0 || !joint) {
        *error = QCoreApplication::translate("IkDrag", "The joint to drag does not exist.");
        return false;
    }
    if (!joint->parent.isValid()) {
        *error =
            QCoreApplication::translate("IkDrag", "%1 is a root: nothing above it can move it.")
                .arg(joint->name);
        return false;
    }
    SkeletonDescription description = rig.skeletonDescription();
    if (!options.respectLimits) {
        for (JointDescription &j : description.joints)
            j.limits = DofLimits{};
    }
    std::string buildError;
    std::optional<Skeleton> skeleton = Skeleton::build(description, &buildError);
    if (!skeleton) {
        *error = QCoreApplication::translate("IkDrag", "The skeleton cannot be solved: %1")
                     .arg(QString::fromStdString(buildError));
        return false;
    }
    m_skeleton = std::make_unique<Skeleton>(std::move(*skeleton));
    m_data.resize(*m_skeleton);
    m_effector = index;
    m_ids.clear();
    m_angles.clear();
    for (const RigJoint &j : rig.joints()) {
        m_ids.push_back(j.id);
        m_angles.push_back(j.pose);
    }
    m_pins = pinsFor(rig, effector, options);
    m_pinIndices.clear();
    for (JointId pin : m_pins)
        m_pinIndices.push_back(rig.indexOf(pin));
    ChainSelection selection;
    selection.endEffector = index;
    selection.chainLength = options.chainLength;
    selection.pinned = m_pinIndices;
    m_chainIndices.assign(m_skeleton->jointCount(), -1);
    const int length = buildMovingChain(*m_skeleton, selection, m_chainIndices);
    m_chainIndices.resize(std::max(length, 0));
    m_chain.clear();
    for (int i : m_chainIndices) {
        if (i != index)
            m_chain.push_back(m_ids[i]);
    }
    if (m_chain.empty()) {
        *error = QCoreApplication::translate(
                     "IkDrag", "Nothing above %1 may move (a pinned joint or the chain length).")
                     .arg(joint->name);
        return false;
    }
    m_chainLength = options.chainLength;
    // 0.1 mm in metres, scaled with the model (a figure in centimetres has 100 units a metre).
    const Eigen::AlignedBox3d box = [&] {
        Eigen::AlignedBox3d b;
        for (const Eigen::Vector3d &p : rig.restWorldPositions())
            b.extend(p);
        return b;
    }();
    const double size = box.isEmpty() ? 1.8 : std::max(box.sizes().maxCoeff(), 1e-6);
    m_tolerance = 1e-4 * size / 1.8;
    m_start = rig.posedWorldMatrices()[index].topRightCorner<3, 1>();
    return true;
}

IkDrag::Result IkDrag::solveTo(const Eigen::Vector3d &target)
{
    Result result;
    if (!m_skeleton)
        return result;
    IkJob job;
    job.skeleton = m_skeleton.get();
    job.endEffector = m_effector;
    job.chainLength = m_chainLength;
    job.pinned = m_pinIndices;
    job.target = target;
    job.tolerance = m_tolerance;
    job.data = &m_data;
    job.angles = m_angles; // warm start: the previous step's solution
    if (!job.run())
        return result;
    result.distance = job.result.error;
    result.reached = job.result.converged;
    for (size_t c = 0; c < m_chainIndices.size(); ++c) {
        const int i = m_chainIndices[c];
        if (i != m_effector)
            result.poses.push_back(JointPose{m_ids[i], m_angles[i]});
    }
    return result;
}

} // namespace marionette
