#pragma once

#include "model/jointid.h"

#include <Eigen/Core>
#include <QHash>
#include <QObject>
#include <QString>

#include <cstdint>
#include <memory>
#include <vector>

class QTimer;

namespace marionette {

class Document;
class DocumentPreview;
class EditorState;
class PoseActions;
class UserPrompts;

/// What the Pose menu does (except the keyframes, AnimationController, and the DH table, the DH
/// panel): reset, copy, paste and paste mirrored; the IK pins; random poses; range-of-motion
/// sweeps (a preview that plays min → max → min and puts the pose back, or keys); the reach
/// envelope. Every change is one undo command; a preview never writes to the undo history.
class PoseController : public QObject
{
    Q_OBJECT

public:
    PoseController(EditorState *state, UserPrompts *prompts, QObject *parent = nullptr);
    ~PoseController() override;

    /// Connects the Pose menu's actions (and keeps their checked/enabled states).
    void connectActions(PoseActions *actions);

    void resetSelected();
    void resetAll();
    /// Copies the selected joints' pose (every joint's when none is selected).
    void copyPose();
    /// Pastes onto the joints of the same names; mirrored: onto the l_/r_ partners (a centre
    /// joint onto itself), angles mirrored across X.
    void pastePose(bool mirrored);
    bool hasCopiedPose() const { return !m_copied.isEmpty(); }
    /// A random pose within the limits for the selected joints (all when none), seeded; the
    /// next call takes the next seed.
    void randomPose();
    std::uint64_t nextSeed() const { return m_seed; }
    void setNextSeed(std::uint64_t seed) { m_seed = seed; }
    /// Asks which motion of the current joint, then plays it (preview) or keys it.
    void rangeOfMotion(bool writeKeys);
    /// Plays `motion` (RomAxis) of `joint` with `steps` samples each way (min → max → min).
    bool previewRangeOfMotion(JointId joint, int motion, int steps = 12);
    /// Keys the same sweep from the first free frame (one undo step).
    bool keyRangeOfMotion(JointId joint, int motion, int steps = 12);
    bool isPlayingRangeOfMotion() const;
    void stopRangeOfMotion();
    /// Shows (or hides) the current joint's reach envelope: `samples` random poses of its IK
    /// chain within the limits.
    bool showReachEnvelope(bool show, int samples = 20000);
    /// Draw the envelope as its voxel hull (VoxelHull, voxels 1/24 of its extent) instead of
    /// the cloud.
    void setReachAsHull(bool hull);
    bool reachAsHull() const { return m_reachHull; }

Q_SIGNALS:
    /// A line for the status bar.
    void message(const QString &text);

private:
    void setPoses(const std::vector<std::pair<JointId, Eigen::Vector3d>> &poses,
                  bool clampToLimits);
    void romStep();
    /// Follows `document`'s changes (a new file clears the reach envelope).
    void watch(Document *document);

    EditorState *m_state;
    UserPrompts *m_prompts;
    /// The copied pose by joint name (so it pastes into another file of the same rig).
    QHash<QString, Eigen::Vector3d> m_copied;
    std::uint64_t m_seed = 1;
    bool m_reachHull = false;
    bool m_reachShown = false;
    Document *m_watched = nullptr;
    std::unique_ptr<DocumentPreview> m_romPreview;
    std::vector<Eigen::Vector3d> m_romPoses;
    JointId m_romJoint;
    int m_romStep = 0;
    QTimer *m_romTimer;
};

} // namespace marionette
