#pragma once

#include "abstracttool.h"

#include "model/commands/movejointcommand.h"
#include "model/rig.h"

#include <Eigen/Core>

#include <memory>
#include <vector>

namespace marionette {

class Document;
class DocumentPreview;

/// Moves joint pivots by dragging in the orthographic views. A press on a joint selects it (or
/// keeps the selection it belongs to) and starts a drag of the selected joints in the view
/// plane; the drag previews through a DocumentPreview, and the release ends it as one
/// MoveJointCommand (so undo and redo take the command path). Children follow by
/// default; with Shift held they stay where they are. In mirror mode the l_/r_ partner of each
/// moved joint moves to the mirrored position. Escape cancels the drag. Clicks elsewhere select
/// like the Select tool.
class MoveJointTool : public AbstractTool
{
    Q_OBJECT

public:
    explicit MoveJointTool(EditorState *state, QObject *parent = nullptr);
    ~MoveJointTool() override;

    QString name() const override;
    QKeySequence shortcut() const override;
    QString statusText() const override;

    void activate() override;
    void deactivate() override;
    void mousePressed(const ToolEvent &event) override;
    void mouseMoved(const ToolEvent &event) override;
    void mouseReleased(const ToolEvent &event) override;
    bool keyPressed(const ToolEvent &event) override;

    bool isDragging() const;

private:
    std::vector<JointMove> movesFor(const ToolEvent &event) const;
    static MoveJointCommand::Mode modeFor(const ToolEvent &event);
    void preview(const ToolEvent &event);
    void endDrag();

    std::unique_ptr<DocumentPreview> m_preview;
    /// The rig as it was at the press: the preview asks MoveJointCommand::movedJoints() what the
    /// move does against it, the same computation the pushed command makes.
    Rig m_original;
    std::vector<JointId> m_moved;
    std::vector<Eigen::Vector3d> m_start;
    /// Per moved joint: turns a move of its drawn (posed) pivot into the move of its rest pivot
    /// (the parent's rest rotation times the inverse of its posed one), so a posed joint follows
    /// the cursor where it is drawn.
    std::vector<Eigen::Matrix3d> m_toRest;
    Eigen::Vector3d m_anchor = Eigen::Vector3d::Zero();
    Eigen::Vector3d m_pressPoint = Eigen::Vector3d::Zero();
    /// Joints the last preview step changed (a joint it no longer changes goes back).
    std::vector<JointId> m_touched;
};

} // namespace marionette
