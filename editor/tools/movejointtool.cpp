#include "movejointtool.h"

#include "jointpicker.h"
#include "selecttool.h"

#include "editor/application/editorstate.h"
#include "model/commands/jointmirror.h"
#include "model/document.h"
#include "model/documentpreview.h"

#include <algorithm>

namespace marionette {

MoveJointTool::MoveJointTool(EditorState *state, QObject *parent) : AbstractTool(state, parent) {}

MoveJointTool::~MoveJointTool() = default;

QString MoveJointTool::name() const
{
    return tr("Move joint");
}

QKeySequence MoveJointTool::shortcut() const
{
    return QKeySequence(Qt::Key_W);
}

QString MoveJointTool::statusText() const
{
    return tr("Drag a joint in the front, side or top view to move its pivot; Shift keeps the "
              "children in place");
}

void MoveJointTool::activate()
{
    state()->setStatusMessage(statusText());
}

bool MoveJointTool::isDragging() const
{
    return m_preview && m_preview->isActive();
}

void MoveJointTool::deactivate()
{
    endDrag();
}

void MoveJointTool::mousePressed(const ToolEvent &event)
{
    if (event.button != Qt::LeftButton || isDragging())
        return;
    Document *document = state()->document();
    if (!document)
        return;
    const bool toggle = event.modifiers.testFlag(Qt::ControlModifier);
    const JointId hit = pickJoint(document->rig(), event, jointDisplayRadius(document->content()));
    // Only the orthographic views fix a drag plane; elsewhere (and for Ctrl) a press selects.
    if (!hit.isValid() || toggle || !event.orthographic) {
        SelectTool::clickSelect(state(), event);
        return;
    }
    if (!state()->isSelected(hit))
        state()->selectJoint(hit);

    auto preview = std::make_unique<DocumentPreview>(document);
    if (!preview->isActive())
        return;
    const Rig &rig = document->rig();
    const std::vector<Eigen::Vector3d> rest = rig.restWorldPositions();
    const std::vector<Eigen::Matrix4d> restWorld = rig.restWorldMatrices();
    const std::vector<Eigen::Matrix4d> posedWorld = rig.posedWorldMatrices();
    m_original = rig;
    m_moved.clear();
    m_start.clear();
    m_toRest.clear();
    for (JointId id : state()->selectedJoints()) {
        const int index = rig.indexOf(id);
        if (index < 0)
            continue;
        m_moved.push_back(id);
        m_start.push_back(rest[index]);
        const int parent = rig.indexOf(rig.joints()[index].parent);
        m_toRest.push_back(
            parent < 0 ? Eigen::Matrix3d::Identity()
                       : Eigen::Matrix3d(restWorld[parent].topLeftCorner<3, 3>() *
                                         posedWorld[parent].topLeftCorner<3, 3>().transpose()));
    }
    // The drag plane goes through the joint where it is drawn.
    m_anchor = posedWorld[rig.indexOf(hit)].topRightCorner<3, 1>();
    m_pressPoint = event.pointOnViewPlane(m_anchor);
    m_touched.clear();
    m_preview = std::move(preview);
}

MoveJointCommand::Mode MoveJointTool::modeFor(const ToolEvent &event)
{
    return event.modifiers.testFlag(Qt::ShiftModifier) ? MoveJointCommand::Mode::ChildrenStay
                                                       : MoveJointCommand::Mode::ChildrenFollow;
}

std::vector<JointMove> MoveJointTool::movesFor(const ToolEvent &event) const
{
    const Eigen::Vector3d delta = event.pointOnViewPlane(m_anchor) - m_pressPoint;
    std::vector<JointMove> moves;
    for (size_t i = 0; i < m_moved.size(); ++i)
        moves.push_back(JointMove{m_moved[i], m_start[i] + m_toRest[i] * delta});
    if (state()->mirrorMode()) {
        const size_t own = moves.size();
        for (size_t i = 0; i < own; ++i) {
            const JointId partner = mirrorPartner(m_original, moves[i].joint);
            const bool listed = std::any_of(moves.begin(), moves.end(),
                                            [&](const JointMove &m) { return m.joint == partner; });
            if (partner.isValid() && !listed)
                moves.push_back(JointMove{partner, mirroredAcrossX(moves[i].worldPosition)});
        }
    }
    return moves;
}

void MoveJointTool::preview(const ToolEvent &event)
{
    std::vector<RigJoint> joints =
        MoveJointCommand::movedJoints(m_original, movesFor(event), modeFor(event));
    const size_t changed = joints.size();
    // Joints an earlier step changed that this one leaves alone (Shift released) go back.
    for (JointId id : m_touched) {
        const bool listed = std::any_of(joints.begin(), joints.begin() + changed,
                                        [&](const RigJoint &j) { return j.id == id; });
        if (!listed)
            joints.push_back(*m_original.joint(id));
    }
    m_touched.clear();
    for (size_t i = 0; i < changed; ++i)
        m_touched.push_back(joints[i].id);
    if (!joints.empty())
        m_preview->setJoints(joints, ChangeEvent::RestTransforms);

    const Eigen::Vector3d delta = event.pointOnViewPlane(m_anchor) - m_pressPoint;
    const RigJoint *first = m_original.joint(m_moved.front());
    state()->setStatusMessage(tr("Moving %1 by (%2, %3, %4)")
                                  .arg(first ? first->name : QString())
                                  .arg(delta.x(), 0, 'f', 3)
                                  .arg(delta.y(), 0, 'f', 3)
                                  .arg(delta.z(), 0, 'f', 3));
}

void MoveJointTool::mouseMoved(const ToolEvent &event)
{
    if (!isDragging()) {
        if (m_preview)
            endDrag(); // the document cancelled the preview (undo, a new document)
        return;
    }
    preview(event);
}

void MoveJointTool::mouseReleased(const ToolEvent &event)
{
    if (!m_preview || event.button != Qt::LeftButton)
        return;
    if (!isDragging()) {
        endDrag();
        return;
    }
    const std::vector<JointMove> moves = movesFor(event);
    const MoveJointCommand::Mode mode = modeFor(event);
    Document *document = m_preview->document();
    // A click without movement makes an inert command, which commit() does not push.
    m_preview->commit([&] { return std::make_unique<MoveJointCommand>(document, moves, mode); });
    endDrag();
}

bool MoveJointTool::keyPressed(const ToolEvent &event)
{
    if (isDragging() && event.key == Qt::Key_Escape) {
        endDrag();
        return true;
    }
    return false;
}

void MoveJointTool::endDrag()
{
    const bool had = m_preview != nullptr;
    m_preview.reset(); // reverts what is still previewed
    m_touched.clear();
    if (had)
        state()->setStatusMessage(statusText());
}

} // namespace marionette
