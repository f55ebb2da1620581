#include "editor/application/posecontroller.h"

#include "editor/application/editorstate.h"
#include "editor/application/poseactions.h"
#include "editor/application/userprompts.h"
#include "editor/tools/ikdrag.h"

#include "kinematics/randompose.h"
#include "kinematics/rangeofmotion.h"
#include "kinematics/reachjob.h"
#include "kinematics/voxelhull.h"
#include "model/animationedit.h"
#include "model/commands/jointmirror.h"
#include "model/commands/setanimationcommand.h"
#include "model/commands/setposecommand.h"
#include "model/document.h"
#include "model/documentpreview.h"

#include <Eigen/Geometry>
#include <QAction>
#include <QTimer>

namespace marionette {

namespace {

/// The motions a range-of-motion sweep can play for a joint, with their menu names.
std::vector<std::pair<RomAxis, QString>> motionsOf(const RigJoint &joint)
{
    std::vector<std::pair<RomAxis, QString>> motions;
    const DofLimits &limits = joint.limits;
    if (joint.type == JointType::Hinge) {
        if (!limits.locked[0])
            motions.emplace_back(RomAxis::X, PoseController::tr("Angle"));
    } else if (joint.type == JointType::Ball && limits.mode == LimitMode::SwingTwist) {
        if (!limits.swingTwist.swingLocked) {
            motions.emplace_back(RomAxis::SwingU, PoseController::tr("Swing u"));
            motions.emplace_back(RomAxis::SwingV, PoseController::tr("Swing v"));
        }
        if (!limits.swingTwist.twistLocked)
            motions.emplace_back(RomAxis::Twist, PoseController::tr("Twist"));
    } else if (joint.type == JointType::Ball) {
        const RomAxis axes[3] = {RomAxis::X, RomAxis::Y, RomAxis::Z};
        const QString names[3] = {PoseController::tr("X"), PoseController::tr("Y"),
                                  PoseController::tr("Z")};
        for (int k = 0; k < 3; ++k) {
            // A locked axis or a [0, 0] range has no motion to show.
            if (!limits.locked[k] && limits.axis[k].max > limits.axis[k].min)
                motions.emplace_back(axes[k], names[k]);
        }
    }
    return motions;
}

} // namespace

PoseController::PoseController(EditorState *state, UserPrompts *prompts, QObject *parent)
    : QObject(parent), m_state(state), m_prompts(prompts), m_romTimer(new QTimer(this))
{
    m_romTimer->setInterval(40);
    connect(m_romTimer, &QTimer::timeout, this, &PoseController::romStep);
    connect(state, &EditorState::documentChanged, this, [this](Document *document) {
        stopRangeOfMotion();
        m_copied.clear();
        watch(document);
    });
    watch(state->document());
}

PoseController::~PoseController() = default;

void PoseController::watch(Document *document)
{
    if (m_watched)
        disconnect(m_watched, nullptr, this, nullptr);
    m_watched = document;
    if (!document)
        return;
    // Another file in the same document: the envelope drawn belonged to the old one (the copied
    // pose stays, to paste into another file of the same rig).
    connect(document, &Document::changed, this, [this](const ChangeEvent &event) {
        if (event.isEverything() && m_reachShown)
            showReachEnvelope(false);
    });
}

void PoseController::connectActions(PoseActions *a)
{
    connect(a->resetSelected, &QAction::triggered, this, &PoseController::resetSelected);
    connect(a->resetAll, &QAction::triggered, this, &PoseController::resetAll);
    connect(a->copyPose, &QAction::triggered, this, &PoseController::copyPose);
    connect(a->pastePose, &QAction::triggered, this, [this] { pastePose(false); });
    connect(a->pasteMirrored, &QAction::triggered, this, [this] { pastePose(true); });
    connect(a->respectLimits, &QAction::toggled, m_state, &EditorState::setRespectLimits);
    connect(a->pinFeet, &QAction::toggled, m_state, &EditorState::setPinFeet);
    connect(a->pinJoint, &QAction::toggled, this, [this](bool on) {
        if (m_state->currentJoint().isValid())
            m_state->setJointPinned(m_state->currentJoint(), on);
    });
    auto syncPin = [this, a] {
        const JointId current = m_state->currentJoint();
        a->pinJoint->setEnabled(current.isValid());
        a->pinJoint->setChecked(current.isValid() && m_state->isJointPinned(current));
        a->respectLimits->setChecked(m_state->respectLimits());
        a->pinFeet->setChecked(m_state->pinFeet());
    };
    connect(m_state, &EditorState::selectionChanged, this, syncPin);
    connect(m_state, &EditorState::poseOptionsChanged, this, syncPin);
    syncPin();
    connect(a->randomPose, &QAction::triggered, this, &PoseController::randomPose);
    connect(a->romPreview, &QAction::triggered, this, [this] { rangeOfMotion(false); });
    connect(a->romKeys, &QAction::triggered, this, [this] { rangeOfMotion(true); });
    connect(a->reachEnvelope, &QAction::toggled, this, [this, a](bool show) {
        if (!showReachEnvelope(show) && show) {
            const QSignalBlocker blocker(a->reachEnvelope);
            a->reachEnvelope->setChecked(false);
        }
    });
    connect(m_state, &EditorState::selectionChanged, this, [this, a] {
        if (a->reachEnvelope->isChecked())
            showReachEnvelope(true);
    });
    connect(a->reachHull, &QAction::toggled, this, &PoseController::setReachAsHull);
    connect(a->limitGizmo, &QAction::toggled, this, [this, a](bool on) {
        if (!on && a->limitGizmoAll->isChecked())
            return;
        m_state->setLimitGizmoDisplay(on ? LimitGizmoDisplay::Selected : LimitGizmoDisplay::Off);
    });
    connect(a->limitGizmoAll, &QAction::toggled, this, [this, a](bool on) {
        m_state->setLimitGizmoDisplay(on                           ? LimitGizmoDisplay::All
                                      : a->limitGizmo->isChecked() ? LimitGizmoDisplay::Selected
                                                                   : LimitGizmoDisplay::Off);
    });
}

void PoseController::setPoses(const std::vector<std::pair<JointId, Eigen::Vector3d>> &poses,
                              bool clampToLimits)
{
    Document *document = m_state->document();
    std::vector<JointPose> list;
    for (const auto &[joint, angles] : poses)
        list.push_back(JointPose{joint, angles});
    QString error;
    if (!pushCommand(std::make_unique<SetPoseCommand>(document, list, clampToLimits), &error) &&
        !error.isEmpty())
        Q_EMIT message(error);
}

void PoseController::resetSelected()
{
    if (m_state->selectedJoints().empty()) {
        Q_EMIT message(tr("Select the joints to reset first."));
        return;
    }
    std::vector<std::pair<JointId, Eigen::Vector3d>> poses;
    for (JointId joint : m_state->selectedJoints())
        poses.emplace_back(joint, Eigen::Vector3d::Zero());
    // The rest pose is zero whatever the limits say.
    setPoses(poses, false);
}

void PoseController::resetAll()
{
    std::vector<std::pair<JointId, Eigen::Vector3d>> poses;
    for (const RigJoint &joint : m_state->document()->rig().joints())
        poses.emplace_back(joint.id, Eigen::Vector3d::Zero());
    setPoses(poses, false);
}

void PoseController::copyPose()
{
    const Rig &rig = m_state->document()->rig();
    m_copied.clear();
    std::vector<JointId> joints = m_state->selectedJoints();
    if (joints.empty()) {
        for (const RigJoint &joint : rig.joints())
            joints.push_back(joint.id);
    }
    for (JointId id : joints) {
        if (const RigJoint *joint = rig.joint(id))
            m_copied.insert(joint->name, joint->pose);
    }
    Q_EMIT message(tr("Copied the pose of %n joints.", nullptr, int(m_copied.size())));
}

void PoseController::pastePose(bool mirrored)
{
    if (m_copied.isEmpty()) {
        Q_EMIT message(tr("Copy a pose first."));
        return;
    }
    const Rig &rig = m_state->document()->rig();
    std::vector<std::pair<JointId, Eigen::Vector3d>> poses;
    for (auto it = m_copied.begin(); it != m_copied.end(); ++it) {
        QString name = it.key();
        Eigen::Vector3d angles = it.value();
        if (mirrored) {
            const QString other = mirroredSideName(name);
            if (!other.isEmpty())
                name = other;
            angles = mirroredAnglesAcrossX(angles);
        }
        const JointId joint = rig.findByName(name);
        if (joint.isValid())
            poses.emplace_back(joint, angles);
    }
    if (poses.empty()) {
        Q_EMIT message(tr("None of the copied joints is in this skeleton."));
        return;
    }
    setPoses(poses, m_state->respectLimits());
}

void PoseController::randomPose()
{
    Document *document = m_state->document();
    const Rig &rig = document->rig();
    QString error;
    const std::optional<Skeleton> skeleton = rig.buildSkeleton(&error);
    if (!skeleton) {
        Q_EMIT message(error);
        return;
    }
    std::vector<int> joints;
    for (JointId id : m_state->selectedJoints())
        joints.push_back(rig.indexOf(id));
    if (joints.empty()) {
        for (int i = 0; i < rig.jointCount(); ++i)
            joints.push_back(i);
    }
    std::vector<Eigen::Vector3d> angles;
    for (const RigJoint &joint : rig.joints())
        angles.push_back(joint.pose);
    const std::uint64_t seed = m_seed++;
    RandomPose random(seed);
    random.generate(*skeleton, joints, angles);
    std::vector<std::pair<JointId, Eigen::Vector3d>> poses;
    for (int i : joints)
        poses.emplace_back(rig.joints()[i].id, angles[i]);
    setPoses(poses, false); // drawn within the limits already
    Q_EMIT message(tr("Random pose of %n joints (seed %1).", nullptr, int(joints.size()))
                       .arg(QString::number(seed)));
}

void PoseController::rangeOfMotion(bool writeKeys)
{
    const Rig &rig = m_state->document()->rig();
    const RigJoint *joint = rig.joint(m_state->currentJoint());
    if (!joint) {
        Q_EMIT message(tr("Select a joint first."));
        return;
    }
    const std::vector<std::pair<RomAxis, QString>> motions = motionsOf(*joint);
    if (motions.empty()) {
        Q_EMIT message(tr("%1 has no motion to sweep (fixed or locked).").arg(joint->name));
        return;
    }
    int choice = 0;
    if (motions.size() > 1) {
        QStringList names;
        for (const auto &m : motions)
            names << m.second;
        choice = m_prompts->ask(tr("Range of Motion"),
                                tr("Which motion of %1 should be swept from its minimum to its "
                                   "maximum and back?")
                                    .arg(joint->name),
                                names);
        if (choice < 0)
            return;
    }
    const int motion = int(motions[choice].first);
    if (writeKeys)
        keyRangeOfMotion(joint->id, motion);
    else
        previewRangeOfMotion(joint->id, motion);
}

bool PoseController::previewRangeOfMotion(JointId jointId, int motion, int steps)
{
    stopRangeOfMotion();
    Document *document = m_state->document();
    const RigJoint *joint = document->rig().joint(jointId);
    if (!joint)
        return false;
    std::vector<Eigen::Vector3d> poses;
    if (rangeOfMotionSweep(joint->limits, joint->type, RomAxis(motion), steps, joint->pose,
                           &poses) != RomIssue::None ||
        poses.empty()) {
        Q_EMIT message(tr("%1 has no such motion to sweep.").arg(joint->name));
        return false;
    }
    auto preview = std::make_unique<DocumentPreview>(document);
    if (!preview->isActive()) {
        Q_EMIT message(tr("Finish the current drag or playback first."));
        return false;
    }
    m_romPreview = std::move(preview);
    m_romPoses = std::move(poses);
    m_romJoint = jointId;
    m_romStep = 0;
    romStep();
    m_romTimer->start();
    Q_EMIT message(tr("Playing the range of motion of %1.").arg(joint->name));
    return true;
}

void PoseController::romStep()
{
    if (!m_romPreview || !m_romPreview->isActive() || m_romStep >= int(m_romPoses.size())) {
        stopRangeOfMotion();
        return;
    }
    const RigJoint *joint = m_romPreview->document()->rig().joint(m_romJoint);
    if (!joint) {
        stopRangeOfMotion();
        return;
    }
    RigJoint posed = *joint;
    posed.pose = m_romPoses[m_romStep++];
    m_romPreview->setJoints({&posed, 1}, ChangeEvent::Pose);
}

bool PoseController::isPlayingRangeOfMotion() const
{
    return m_romPreview && m_romPreview->isActive();
}

void PoseController::stopRangeOfMotion()
{
    m_romTimer->stop();
    m_romPreview.reset(); // the pose goes back
    m_romPoses.clear();
}

bool PoseController::keyRangeOfMotion(JointId jointId, int motion, int steps)
{
    Document *document = m_state->document();
    const RigJoint *joint = document->rig().joint(jointId);
    if (!joint)
        return false;
    std::vector<Eigen::Vector3d> poses;
    if (rangeOfMotionSweep(joint->limits, joint->type, RomAxis(motion), steps, joint->pose,
                           &poses) != RomIssue::None) {
        Q_EMIT message(tr("%1 has no such motion to sweep.").arg(joint->name));
        return false;
    }
    Animation animation = document->content().animation;
    const int start = nextFreeFrame(animation);
    for (size_t i = 0; i < poses.size(); ++i) {
        const KeyValue value{jointId, poses[i], std::nullopt};
        animation = withKeys(animation, {&value, 1}, start + int(i));
    }
    QString error;
    const bool ok =
        pushCommand(std::make_unique<SetAnimationCommand>(
                        document, animation, tr("Key range of motion of %1").arg(joint->name)),
                    &error);
    Q_EMIT message(ok ? tr("Keyed %n frames of %1 from frame %2.", nullptr, int(poses.size()))
                            .arg(joint->name, QString::number(start))
                      : error);
    return ok;
}

void PoseController::setReachAsHull(bool hull)
{
    if (m_reachHull == hull)
        return;
    m_reachHull = hull;
    if (m_reachShown)
        showReachEnvelope(true, int(m_state->reachCloud().size()));
}

bool PoseController::showReachEnvelope(bool show, int samples)
{
    m_reachShown = false;
    m_state->setReachHull({});
    if (!show) {
        m_state->setReachCloud({});
        return true;
    }
    const Rig &rig = m_state->document()->rig();
    const int effector = rig.indexOf(m_state->currentJoint());
    QString error;
    const std::optional<Skeleton> skeleton = rig.buildSkeleton(&error);
    if (effector < 0 || !skeleton) {
        m_state->setReachCloud({});
        Q_EMIT message(effector < 0 ? tr("Select the joint whose reach to show.") : error);
        return false;
    }
    IkDragOptions options;
    options.pinned = m_state->pinnedJoints();
    options.pinFeet = m_state->pinFeet();
    std::vector<int> pins;
    for (JointId pin : IkDrag::pinsFor(rig, m_state->currentJoint(), options))
        pins.push_back(rig.indexOf(pin));
    std::vector<Eigen::Vector3d> angles;
    for (const RigJoint &joint : rig.joints())
        angles.push_back(joint.pose);
    std::vector<Eigen::Matrix4d> world(rig.jointCount());
    std::vector<int> chain(rig.jointCount());
    std::vector<Eigen::Vector3d> points(samples);
    ReachJob job;
    job.skeleton = &*skeleton;
    job.endEffector = effector;
    job.chainLength = m_state->ikChainLength();
    job.pinned = pins;
    job.angles = angles;
    job.world = world;
    job.chain = chain;
    job.points = points;
    std::string problem;
    if (!job.validate(&problem) || !job.run()) {
        m_state->setReachCloud({});
        Q_EMIT message(tr("No reach envelope for %1: %2")
                           .arg(rig.joints()[effector].name, QString::fromStdString(problem)));
        return false;
    }
    std::vector<Eigen::Vector3f> cloud;
    cloud.reserve(points.size());
    for (const Eigen::Vector3d &p : points)
        cloud.push_back(p.cast<float>());
    m_state->setReachCloud(std::move(cloud));
    m_reachShown = true;
    if (m_reachHull) {
        Eigen::AlignedBox3d box;
        for (const Eigen::Vector3d &p : points)
            box.extend(p);
        const double voxel = std::max(box.sizes().maxCoeff() / 24.0, 1e-6);
        const VoxelHull hull = voxelHull(points, voxel);
        std::vector<Eigen::Vector3f> triangles;
        for (const std::array<Eigen::Vector3d, 4> &q : hull.surface()) {
            for (int corner : {0, 1, 2, 0, 2, 3})
                triangles.push_back(q[corner].cast<float>());
        }
        m_state->setReachHull(std::move(triangles));
        Q_EMIT message(
            tr("Reach of %1: voxel hull of %n random poses, %2 (cubic units).", nullptr, samples)
                .arg(rig.joints()[effector].name, QString::number(hull.volume(), 'g', 3)));
        return true;
    }
    Q_EMIT message(tr("Reach of %1: %n random poses within the limits.", nullptr, samples)
                       .arg(rig.joints()[effector].name));
    return true;
}

} // namespace marionette
