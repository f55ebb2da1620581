#include "editor/application/animationcontroller.h"

#include "editor/application/editorstate.h"
#include "editor/application/poseactions.h"

#include "model/animationedit.h"
#include "model/animationsampler.h"
#include "model/commands/setanimationcommand.h"
#include "model/commands/setposecommand.h"
#include "model/document.h"
#include "model/documentpreview.h"

#include <QAction>
#include <QTimer>

#include <algorithm>
#include <cmath>

namespace marionette {

AnimationController::AnimationController(EditorState *state, QObject *parent)
    : QObject(parent), m_state(state), m_timer(new QTimer(this))
{
    connect(m_timer, &QTimer::timeout, this, &AnimationController::playStep);
    connect(state, &EditorState::documentChanged, this, [this](Document *document) {
        setPlaying(false);
        m_frame =
            document ? std::max(1, int(std::lround(document->content().animation.currentTime))) : 1;
        Q_EMIT currentFrameChanged(m_frame);
    });
    if (Document *document = state->document())
        m_frame = std::max(1, int(std::lround(document->content().animation.currentTime)));
}

AnimationController::~AnimationController() = default;

void AnimationController::connectActions(PoseActions *a)
{
    connect(a->setKey, &QAction::triggered, this, &AnimationController::setKey);
    connect(a->deleteKey, &QAction::triggered, this, &AnimationController::deleteKey);
    connect(a->nextFrame, &QAction::triggered, this, [this] { setCurrentFrame(m_frame + 1); });
    connect(a->previousFrame, &QAction::triggered, this, [this] { setCurrentFrame(m_frame - 1); });
    connect(a->playStop, &QAction::toggled, this, &AnimationController::setPlaying);
    connect(this, &AnimationController::playingChanged, a->playStop, [a](bool playing) {
        const QSignalBlocker blocker(a->playStop);
        a->playStop->setChecked(playing);
    });
}

std::vector<JointId> AnimationController::keyedJoints() const
{
    std::vector<JointId> joints;
    const Document *document = m_state->document();
    for (const RigJoint &joint : document->rig().joints()) {
        const auto it = document->content().animation.keys.constFind(joint.id);
        if (it != document->content().animation.keys.constEnd() && !it->rotation.empty())
            joints.push_back(joint.id);
    }
    return joints;
}

std::vector<JointId> AnimationController::targetJoints() const
{
    std::vector<JointId> joints = m_state->selectedJoints();
    if (joints.empty()) {
        for (const RigJoint &joint : m_state->document()->rig().joints())
            joints.push_back(joint.id);
    }
    return joints;
}

void AnimationController::setCurrentFrame(int frame, int dragId)
{
    Document *document = m_state->document();
    if (!document || isPlaying())
        return;
    frame = std::clamp(frame, 1, std::max(1, document->content().animation.totalFrames));
    m_frame = frame;
    Q_EMIT currentFrameChanged(frame);
    const std::vector<JointId> keyed = keyedJoints();
    if (keyed.empty())
        return;
    const Rig &rig = document->rig();
    const std::vector<Eigen::Vector3d> angles =
        sampledPoseAngles(document->content().animation, rig, frame);
    std::vector<JointPose> poses;
    for (JointId id : keyed) {
        const int i = rig.indexOf(id);
        if ((angles[i] - rig.joints()[i].pose).norm() > 1e-12)
            poses.push_back(JointPose{id, angles[i]});
    }
    if (poses.empty())
        return;
    QString error;
    // The keys give the pose as it was keyed: not clamped again.
    if (!pushCommand(std::make_unique<SetPoseCommand>(document, poses, false, dragId), &error))
        Q_EMIT message(error);
}

bool AnimationController::setKey()
{
    Document *document = m_state->document();
    const std::vector<JointId> joints = targetJoints();
    const Animation animation =
        withPoseKeys(document->content().animation, document->rig(), joints, m_frame);
    QString error;
    const bool ok =
        pushCommand(std::make_unique<SetAnimationCommand>(
                        document, animation,
                        tr("Set %n keys at frame %1", nullptr, int(joints.size())).arg(m_frame)),
                    &error);
    if (!ok && !error.isEmpty())
        Q_EMIT message(error);
    return ok;
}

bool AnimationController::deleteKey()
{
    Document *document = m_state->document();
    if (keysAtCurrentFrame() == 0) {
        Q_EMIT message(tr("No keys at frame %1.").arg(m_frame));
        return false;
    }
    const Animation animation = withoutKeys(document->content().animation, targetJoints(), m_frame);
    QString error;
    const bool ok =
        pushCommand(std::make_unique<SetAnimationCommand>(
                        document, animation, tr("Delete keys at frame %1").arg(m_frame)),
                    &error);
    if (!ok && !error.isEmpty())
        Q_EMIT message(error);
    return ok;
}

void AnimationController::setFrameCount(int frames)
{
    Document *document = m_state->document();
    Animation animation = document->content().animation;
    frames = std::max(1, frames);
    if (animation.totalFrames == frames)
        return;
    animation.totalFrames = frames;
    QString error;
    if (!pushCommand(std::make_unique<SetAnimationCommand>(
                         document, animation, tr("Set the frame count to %1").arg(frames)),
                     &error))
        Q_EMIT message(error);
    if (m_frame > frames)
        setCurrentFrame(frames);
}

void AnimationController::setFramesPerSecond(double fps)
{
    Document *document = m_state->document();
    Animation animation = document->content().animation;
    if (std::abs(animation.fps - fps) < 1e-6)
        return;
    // Keys are stored in seconds: they keep their frames when the rate changes.
    const double scale = animation.fps / fps;
    for (JointKeys &keys : animation.keys) {
        for (AnimationKey &key : keys.rotation)
            key.time = float(key.time * scale);
        for (AnimationKey &key : keys.translation)
            key.time = float(key.time * scale);
    }
    animation.fps = float(fps);
    QString error;
    if (!pushCommand(
            std::make_unique<SetAnimationCommand>(
                document, animation, tr("Set the frame rate to %1 fps").arg(QString::number(fps))),
            &error))
        Q_EMIT message(error);
}

int AnimationController::keysAtCurrentFrame() const
{
    const Document *document = m_state->document();
    if (!document)
        return 0;
    const Animation &animation = document->content().animation;
    int count = 0;
    for (const JointKeys &keys : animation.keys) {
        for (const std::vector<AnimationKey> *channel : {&keys.rotation, &keys.translation}) {
            for (const AnimationKey &key : *channel)
                count += std::abs(keyFrame(key, animation.fps) - m_frame) < 1e-3;
        }
    }
    return count;
}

bool AnimationController::storeNamedPose(const QString &name)
{
    Document *document = m_state->document();
    const Animation &animation = document->content().animation;
    const NamedPose *existing = findNamedPose(animation, name.trimmed());
    const int frame = existing ? existing->frame : nextFreeFrame(animation);
    QString error;
    const std::optional<Animation> stored =
        withNamedPose(animation, document->rig(), name.trimmed(), frame, &error);
    if (!stored) {
        Q_EMIT message(error);
        return false;
    }
    const bool ok = pushCommand(std::make_unique<SetAnimationCommand>(
                                    document, *stored, tr("Store pose %1").arg(name.trimmed())),
                                &error);
    Q_EMIT message(ok ? tr("Stored pose %1 at frame %2.").arg(name.trimmed()).arg(frame) : error);
    if (ok) {
        m_frame = frame;
        Q_EMIT currentFrameChanged(frame);
    }
    return ok;
}

bool AnimationController::recallNamedPose(const QString &name)
{
    const NamedPose *pose = findNamedPose(m_state->document()->content().animation, name);
    if (!pose) {
        Q_EMIT message(tr("There is no pose called %1.").arg(name));
        return false;
    }
    setCurrentFrame(pose->frame);
    return true;
}

bool AnimationController::isPlaying() const
{
    return m_playback && m_playback->isActive();
}

void AnimationController::setPlaying(bool play)
{
    if (play == isPlaying()) {
        if (!play && m_playback) // the document cancelled it
            m_playback.reset();
        return;
    }
    Document *document = m_state->document();
    if (!play) {
        m_timer->stop();
        m_playback.reset(); // the pose goes back
        m_frame = m_frameBeforePlay;
        Q_EMIT currentFrameChanged(m_frame);
        Q_EMIT playingChanged(false);
        return;
    }
    if (!document || keyedJoints().empty()) {
        Q_EMIT message(tr("Set keys first: there is nothing to play."));
        Q_EMIT playingChanged(false);
        return;
    }
    auto preview = std::make_unique<DocumentPreview>(document);
    if (!preview->isActive()) {
        Q_EMIT message(tr("Finish the current drag first."));
        Q_EMIT playingChanged(false);
        return;
    }
    m_playback = std::move(preview);
    m_frameBeforePlay = m_frame;
    const double fps = std::max(1.0f, document->content().animation.fps);
    m_timer->start(int(std::lround(1000.0 / fps)));
    Q_EMIT playingChanged(true);
    playStep();
}

void AnimationController::playStep()
{
    if (!isPlaying()) {
        setPlaying(false);
        return;
    }
    const Document *document = m_playback->document();
    const Animation &animation = document->content().animation;
    const Rig &rig = document->rig();
    const std::vector<Eigen::Vector3d> angles = sampledPoseAngles(animation, rig, m_frame);
    std::vector<RigJoint> joints;
    for (JointId id : keyedJoints()) {
        RigJoint joint = *rig.joint(id);
        joint.pose = angles[rig.indexOf(id)];
        joints.push_back(joint);
    }
    m_playback->setJoints(joints, ChangeEvent::Pose);
    Q_EMIT currentFrameChanged(m_frame);
    m_frame = m_frame >= animation.totalFrames ? 1 : m_frame + 1;
}

} // namespace marionette
