#pragma once

#include "abstracttool.h"
#include "limitgizmo.h"

#include "model/rig.h"

#include <memory>
#include <optional>

namespace marionette {

class DocumentPreview;

/// Edits DOF limits on the limit gizmo (the Limits tool, D): the current joint's gizmo is shown
/// while the tool is active; dragging a handle (an arc's end, a rim handle of the swing cap, a
/// twist end) moves that bound, Ctrl snaps to 5°. While dragging, the joint is posed at the bound
/// (limits and pose previewed together through one DocumentPreview::setJoints), so the mesh
/// shows what the limit means; the release ends as one SetDofLimitsCommand and the pose goes
/// back. In mirror mode the partner gets the mirrored limits in the same step. Escape cancels.
/// Clicks elsewhere select joints.
class LimitsTool : public AbstractTool
{
    Q_OBJECT

public:
    explicit LimitsTool(EditorState *state, QObject *parent = nullptr);
    ~LimitsTool() override;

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
    /// The handle under the cursor, with the gizmo it belongs to.
    GizmoPartRef handleAt(const ToolEvent &event, std::optional<LimitGizmo> *gizmo) const;
    /// Moves the dragged bound to the cursor of `event` (previewed).
    void dragTo(const ToolEvent &event);
    QString describe(const GizmoPartRef &part, const DofLimits &limits,
                     const RigJoint &joint) const;
    void endDrag();

    std::unique_ptr<DocumentPreview> m_preview;
    std::optional<LimitGizmo> m_gizmo;
    GizmoPartRef m_part;
    Rig m_original;
    DofLimits m_limits;
    bool m_moved = false;
};

} // namespace marionette
