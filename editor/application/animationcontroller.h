#pragma once

#include "model/jointid.h"

#include <QObject>
#include <QString>

#include <memory>

class QTimer;

namespace marionette {

class DocumentPreview;
class EditorState;
class PoseActions;

/// MilkShape's animation mode over the document's keys (model/animationedit.h): the current
/// frame (editor state, starting at the file's current time), set and delete keys of the
/// selected joints (every joint when none) at it, the frame count and rate, scrubbing, and
/// playback. Going to a frame poses the keyed joints as the keys give them there
/// (sampledPoseAngles), one SetPoseCommand per scrub (a slider drag merges into one undo step);
/// joints without keys keep their pose. Playing previews the frames through a DocumentPreview at
/// the animation's rate, looping; stopping puts the pose and the frame back. Key edits are one
/// SetAnimationCommand each.
class AnimationController : public QObject
{
    Q_OBJECT

public:
    explicit AnimationController(EditorState *state, QObject *parent = nullptr);
    ~AnimationController() override;

    /// Connects the Keyframes menu's actions.
    void connectActions(PoseActions *actions);

    int currentFrame() const { return m_frame; }
    /// Goes to `frame` (clamped to 1…frame count); `dragId` non-zero merges the poses of one
    /// slider drag into one undo step.
    void setCurrentFrame(int frame, int dragId = 0);
    /// Keys the selected joints' pose (every joint's when none) at the current frame.
    bool setKey();
    /// Removes the selected joints' keys (every joint's when none) at the current frame.
    bool deleteKey();
    void setFrameCount(int frames);
    void setFramesPerSecond(double fps);
    /// Keys (rotation or translation) at the current frame, over every joint.
    int keysAtCurrentFrame() const;

    /// The pose library: stores every joint's pose as the named pose `name` (at its frame when
    /// the name exists, else at the first free frame), one undo step.
    bool storeNamedPose(const QString &name);
    /// Goes to the frame of the named pose `name` (posing the rig as it was stored).
    bool recallNamedPose(const QString &name);

    bool isPlaying() const;
    void setPlaying(bool play);

Q_SIGNALS:
    void currentFrameChanged(int frame);
    void playingChanged(bool playing);
    /// A line for the status bar.
    void message(const QString &text);

private:
    std::vector<JointId> keyedJoints() const;
    std::vector<JointId> targetJoints() const;
    void playStep();

    EditorState *m_state;
    int m_frame = 1;
    std::unique_ptr<DocumentPreview> m_playback;
    int m_frameBeforePlay = 1;
    QTimer *m_timer;
};

} // namespace marionette
