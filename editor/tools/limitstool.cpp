#include "limitstool.h"

#include "selecttool.h"

#include "editor/application/editorstate.h"
#include "kinematics/rotation.h"
#include "model/commands/jointmirror.h"
#include "model/commands/setdoflimitscommand.h"
#include "model/document.h"
#include "model/documentpreview.h"

namespace marionette {

namespace {

QString degrees(double radians)
{
    return QString::number(radiansToDegrees(radians), 'f', 1);
}

} // namespace

LimitsTool::LimitsTool(EditorState *state, QObject *parent) : AbstractTool(state, parent) {}

LimitsTool::~LimitsTool() = default;

QString LimitsTool::name() const
{
    return tr("Edit limits");
}

QKeySequence LimitsTool::shortcut() const
{
    return QKeySequence(Qt::Key_D);
}

QString LimitsTool::statusText() const
{
    return tr("Drag a handle of the limit gizmo to move that limit (Ctrl: 5° steps); the joint "
              "shows the pose at the limit while you drag; Esc cancels");
}

void LimitsTool::activate()
{
    state()->setLimitGizmoForced(true);
    state()->setStatusMessage(statusText());
}

void LimitsTool::deactivate()
{
    endDrag();
    state()->setLimitGizmoForced(false);
    state()->setHoveredGizmoPart({});
}

bool LimitsTool::isDragging() const
{
    return m_preview && m_preview->isActive();
}

GizmoPartRef LimitsTool::handleAt(const ToolEvent &event, std::optional<LimitGizmo> *gizmo) const
{
    const Document *document = state()->document();
    if (!document)
        return {};
    const Rig &rig = document->rig();
    const std::vector<Eigen::Matrix4d> world = rig.posedWorldMatrices();
    const GizmoView view = GizmoView::fromEvent(event);
    const Eigen::Vector2d pixel(event.position.x(), event.position.y());
    const bool small = state()->limitGizmoDisplay() == LimitGizmoDisplay::All;
    // The current joint's (drawn large) first, then the others.
    std::vector<JointId> joints = state()->limitGizmoJoints();
    std::stable_partition(joints.begin(), joints.end(),
                          [&](JointId id) { return id == state()->currentJoint(); });
    for (JointId joint : joints) {
        const double radius = small && joint != state()->currentJoint() ? LimitGizmo::kSmallRadiusPx
                                                                        : LimitGizmo::kRadiusPx;
        std::optional<LimitGizmo> g = LimitGizmo::build(rig, world, joint, view, radius);
        if (!g)
            continue;
        const GizmoPartRef part = g->hitTest(view, pixel);
        if (part.isValid()) {
            if (gizmo)
                *gizmo = std::move(g);
            return part;
        }
    }
    return {};
}

bool LimitsTool::claimsPress(const ToolEvent &event) const
{
    return handleAt(event, nullptr).isValid();
}

void LimitsTool::mousePressed(const ToolEvent &event)
{
    if (event.button != Qt::LeftButton || isDragging())
        return;
    Document *document = state()->document();
    if (!document)
        return;
    std::optional<LimitGizmo> gizmo;
    const GizmoPartRef part = handleAt(event, &gizmo);
    if (!part.isValid()) {
        SelectTool::clickSelect(state(), event);
        return;
    }
    auto preview = std::make_unique<DocumentPreview>(document);
    if (!preview->isActive())
        return;
    m_original = document->rig();
    m_gizmo = std::move(gizmo);
    m_part = part;
    m_limits = m_gizmo->limits();
    m_moved = false;
    m_preview = std::move(preview);
    if (!state()->isSelected(part.joint))
        state()->selectJoint(part.joint);
    // The gizmo keeps the frame of the press while the joint is posed at the bound.
    state()->setActiveGizmoPart(part);
    state()->setLimitGizmoReference(m_gizmo->frame().angles);
}

void LimitsTool::mouseMoved(const ToolEvent &event)
{
    if (!isDragging()) {
        if (m_preview)
            endDrag();
        state()->setHoveredGizmoPart(handleAt(event, nullptr));
        return;
    }
    dragTo(event);
}

void LimitsTool::dragTo(const ToolEvent &event)
{
    DofLimits limits;
    Eigen::Vector3d pose;
    const Eigen::Vector2d pixel(event.position.x(), event.position.y());
    if (!m_gizmo->dragTo(m_part, GizmoView::fromEvent(event), pixel,
                         event.modifiers.testFlag(Qt::ControlModifier), &limits, &pose))
        return;
    const RigJoint *original = m_original.joint(m_part.joint);
    if (!original)
        return;
    const QString problem = SetDofLimitsCommand::validate(limits);
    if (!problem.isEmpty()) {
        state()->setStatusMessage(problem);
        return;
    }
    m_limits = limits;
    m_moved = true;
    // Limits and the pose at the bound in one step: the mesh shows what the limit means.
    RigJoint joint = *original;
    joint.limits = limits;
    joint.pose = pose;
    m_preview->setJoints({&joint, 1}, ChangeEvent::Limits | ChangeEvent::Pose);
    state()->setStatusMessage(describe(m_part, limits, *original));
}

QString LimitsTool::describe(const GizmoPartRef &part, const DofLimits &limits,
                             const RigJoint &joint) const
{
    const int k = std::clamp(part.index, 0, 2);
    const QString axis = QStringLiteral("XYZ").mid(k, 1);
    const bool hinge = joint.type == JointType::Hinge;
    switch (part.kind) {
    case LimitGizmo::BoxMin:
        return hinge ? tr("%1: minimum %2°").arg(joint.name, degrees(limits.axis[0].min))
                     : tr("%1: %2 minimum %3°").arg(joint.name, axis, degrees(limits.axis[k].min));
    case LimitGizmo::BoxMax:
        return hinge ? tr("%1: maximum %2°").arg(joint.name, degrees(limits.axis[0].max))
                     : tr("%1: %2 maximum %3°").arg(joint.name, axis, degrees(limits.axis[k].max));
    case LimitGizmo::TwistMin:
        return tr("%1: twist minimum %2°").arg(joint.name, degrees(limits.swingTwist.twist.min));
    case LimitGizmo::TwistMax:
        return tr("%1: twist maximum %2°").arg(joint.name, degrees(limits.swingTwist.twist.max));
    case LimitGizmo::SwingRim: {
        static const char *const directions[] = {"+u", "+v", "-u", "-v"};
        const int d = std::clamp(part.index, 0, 3);
        return tr("%1: swing towards %2 %3°")
            .arg(joint.name, QLatin1String(directions[d]), degrees(limits.swingTwist.swing[d]));
    }
    default:
        break;
    }
    return joint.name;
}

void LimitsTool::mouseReleased(const ToolEvent &event)
{
    if (!m_preview || event.button != Qt::LeftButton)
        return;
    if (!isDragging() || !m_moved) {
        endDrag();
        return;
    }
    // The release decides: Ctrl pressed (or let go) just before it snaps (or not).
    dragTo(event);
    Document *document = m_preview->document();
    std::vector<std::pair<JointId, DofLimits>> edits{{m_part.joint, m_limits}};
    if (state()->mirrorMode()) {
        const JointId partner = mirrorPartner(m_original, m_part.joint);
        const RigJoint *own = m_original.joint(m_part.joint);
        const RigJoint *other = m_original.joint(partner);
        if (own && other && own->type == other->type)
            edits.emplace_back(partner, mirroredAcrossX(m_limits));
    }
    QString error;
    // The command changes the limits only: the pose the preview showed goes back.
    const bool ok = m_preview->commit(
        [&] { return std::make_unique<SetDofLimitsCommand>(document, edits); }, &error);
    endDrag();
    if (!ok && !error.isEmpty())
        state()->setStatusMessage(error);
}

bool LimitsTool::keyPressed(const ToolEvent &event)
{
    if (isDragging() && event.key == Qt::Key_Escape) {
        endDrag();
        return true;
    }
    return false;
}

void LimitsTool::endDrag()
{
    const bool had = m_preview != nullptr;
    m_preview.reset();
    m_gizmo.reset();
    m_part = {};
    state()->setActiveGizmoPart({});
    state()->setLimitGizmoReference(std::nullopt);
    if (had)
        state()->setStatusMessage(statusText());
}

} // namespace marionette
