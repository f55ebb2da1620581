#pragma once

#include "abstracttool.h"

#include "model/commands/movejointcommand.h"
#include "model/rig.h"

#include <Eigen/Core>

#include <memory>
#include <vector>

namespace marionette {

class Document;

/// Moves joint pivots by dragging in the orthographic views. A press on a joint selects it (or
/// keeps the selection it belongs to) and starts a drag of the selected joints in the view
/// plane; the drag previews through Document::setJoints, and the release puts the joints back and
/// pushes one MoveJointCommand (so undo and redo take the command path). Children follow by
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

    bool isDragging() const { return m_dragging; }

private:
    std::vector<JointMove> movesFor(const ToolEvent &event) const;
    static MoveJointCommand::Mode modeFor(const ToolEvent &event);
    void preview(const ToolEvent &event);
    /// Puts back every joint the preview changed.
    void restore();
    void endDrag();

    bool m_dragging = false;
    Document *m_document = nullptr;
    /// A document holding the rig as it was at the press: the preview asks MoveJointCommand what
    /// the move would do against it, so the preview and the pushed command agree exactly.
    std::unique_ptr<Document> m_scratch;
    Rig m_original;
    std::vector<JointId> m_moved;
    std::vector<Eigen::Vector3d> m_start;
    Eigen::Vector3d m_anchor = Eigen::Vector3d::Zero();
    Eigen::Vector3d m_pressPoint = Eigen::Vector3d::Zero();
    std::vector<JointId> m_touched;
};

} // namespace marionette
