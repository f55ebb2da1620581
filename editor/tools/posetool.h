#pragma once

#include "abstracttool.h"
#include "ikdrag.h"
#include "rotategizmo.h"

#include "model/commands/setposecommand.h"
#include "model/rig.h"

#include <Eigen/Core>

#include <memory>
#include <optional>
#include <vector>

namespace marionette {

class DocumentPreview;

/// Rotates joints in pose mode (the Rotate tool, E): drag an axis ring of the current joint's
/// rotate gizmo to turn that one angle (Ctrl snaps to 5°), the trackball ring or the disc inside
/// it to turn freely; drag an end effector (a joint without children, or any joint with Alt) to
/// pose its chain by inverse kinematics (IkDrag: pinned joints and, by default, the feet stay;
/// the chain length is EditorState::ikChainLength()). Angles are projected into the limits while
/// EditorState::respectLimits() is on. Each drag previews through a DocumentPreview (the
/// skinned mesh follows) and ends as one SetPoseCommand; Escape cancels. In mirror mode the
/// l_/r_ partner takes the mirrored angles. Clicks on other joints select them.
class PoseTool : public AbstractTool
{
    Q_OBJECT

public:
    explicit PoseTool(EditorState *state, QObject *parent = nullptr);
    ~PoseTool() override;

    QString name() const override;
    QKeySequence shortcut() const override;
    QString statusText() const override;

    void activate() override;
    void deactivate() override;
    void mousePressed(const ToolEvent &event) override;
    void mouseMoved(const ToolEvent &event) override;
    void mouseReleased(const ToolEvent &event) override;
    bool keyPressed(const ToolEvent &event) override;
    bool claimsPress(const ToolEvent &event) const override;

    bool isDragging() const;

private:
    enum class Drag { None, Ring, Trackball, Ik };
    enum class PressTarget { None, Ring, Trackball, IkJoint, OtherJoint };

    std::optional<RotateGizmo> gizmoFor(const ToolEvent &event) const;
    PressTarget targetAt(const ToolEvent &event, GizmoPartRef *part, JointId *joint) const;
    bool isIkEffector(JointId joint, Qt::KeyboardModifiers modifiers) const;
    bool beginRotation(const ToolEvent &event, const RotateGizmo &gizmo, const GizmoPartRef &part);
    bool beginIk(const ToolEvent &event, JointId joint);
    /// The angles of the dragged joint for the cursor at `event`.
    Eigen::Vector3d rotationAngles(const ToolEvent &event);
    /// `poses` plus the mirror partners' (mirror mode), each projected when limits are respected.
    std::vector<JointPose> finished(std::vector<JointPose> poses) const;
    void preview(const std::vector<JointPose> &poses);
    void endDrag();

    std::unique_ptr<DocumentPreview> m_preview;
    Drag m_drag = Drag::None;
    Rig m_original;
    JointId m_joint;
    Eigen::Vector3d m_startAngles = Eigen::Vector3d::Zero();
    int m_axis = 0;
    RingDrag m_ring;
    Eigen::Matrix3d m_restFrame = Eigen::Matrix3d::Identity();
    Eigen::Vector2d m_pressPixel = Eigen::Vector2d::Zero();
    Eigen::Vector3d m_screenRight = Eigen::Vector3d::UnitX();
    Eigen::Vector3d m_screenUp = Eigen::Vector3d::UnitY();
    double m_radiansPerPixel = 0.01;
    IkDrag m_ik;
    Eigen::Vector3d m_pressPlanePoint = Eigen::Vector3d::Zero();
    std::vector<JointPose> m_poses;
};

} // namespace marionette
