#include "posetool.h"

#include "jointpicker.h"
#include "selecttool.h"

#include "editor/application/editorstate.h"
#include "kinematics/rotation.h"
#include "model/commands/jointmirror.h"
#include "model/document.h"
#include "model/documentpreview.h"

#include <Eigen/Geometry>

#include <cmath>
#include <numbers>

namespace marionette {

namespace {

constexpr double kSnap = 5.0 * std::numbers::pi / 180.0;

QString degrees(double radians)
{
    return QString::number(radiansToDegrees(radians), 'f', 1);
}

Eigen::Vector2d pixelOf(const ToolEvent &event)
{
    return {event.position.x(), event.position.y()};
}

} // namespace

PoseTool::PoseTool(EditorState *state, QObject *parent) : AbstractTool(state, parent) {}

PoseTool::~PoseTool() = default;

QString PoseTool::name() const
{
    return tr("Rotate joint");
}

QKeySequence PoseTool::shortcut() const
{
    return QKeySequence(Qt::Key_E);
}

QString PoseTool::statusText() const
{
    return tr("Drag a ring to turn the joint about that axis (Ctrl: 5° steps), the outer ring "
              "to turn it freely; drag a hand or foot (Alt: any joint) to pose its chain by IK; "
              "Esc cancels");
}

void PoseTool::activate()
{
    state()->setRotateGizmoVisible(true);
    state()->setStatusMessage(statusText());
}

void PoseTool::deactivate()
{
    endDrag();
    state()->setRotateGizmoVisible(false);
    state()->setHoveredGizmoPart({});
}

bool PoseTool::isDragging() const
{
    return m_preview && m_preview->isActive();
}

std::optional<RotateGizmo> PoseTool::gizmoFor(const ToolEvent &event) const
{
    const Document *document = state()->document();
    if (!document)
        return std::nullopt;
    const std::vector<Eigen::Matrix4d> world = document->rig().posedWorldMatrices();
    return RotateGizmo::build(document->rig(), world, state()->currentJoint(),
                              GizmoView::fromEvent(event));
}

bool PoseTool::isIkEffector(JointId joint, Qt::KeyboardModifiers modifiers) const
{
    const Rig &rig = state()->document()->rig();
    const RigJoint *j = rig.joint(joint);
    if (!j || !j->parent.isValid())
        return false;
    return modifiers.testFlag(Qt::AltModifier) || rig.children(joint).empty();
}

PoseTool::PressTarget PoseTool::targetAt(const ToolEvent &event, GizmoPartRef *part,
                                         JointId *joint) const
{
    const Document *document = state()->document();
    if (!document)
        return PressTarget::None;
    const std::optional<RotateGizmo> gizmo = gizmoFor(event);
    const GizmoView view = GizmoView::fromEvent(event);
    const Eigen::Vector2d pixel = pixelOf(event);
    // A ring line first, then a joint, then the inside of the trackball.
    if (gizmo && gizmo->onRingLine(view, pixel)) {
        *part = gizmo->hitTest(view, pixel);
        return part->kind == RotateGizmo::Axis ? PressTarget::Ring : PressTarget::Trackball;
    }
    *joint = pickJoint(document->rig(), event, jointDisplayRadius(document->content()));
    if (joint->isValid())
        return isIkEffector(*joint, event.modifiers) ? PressTarget::IkJoint
                                                     : PressTarget::OtherJoint;
    if (gizmo) {
        *part = gizmo->hitTest(view, pixel);
        if (part->isValid() && part->kind == RotateGizmo::Trackball)
            return PressTarget::Trackball;
    }
    return PressTarget::None;
}

bool PoseTool::claimsPress(const ToolEvent &event) const
{
    GizmoPartRef part;
    JointId joint;
    const PressTarget target = targetAt(event, &part, &joint);
    return target == PressTarget::Ring || target == PressTarget::Trackball ||
           target == PressTarget::IkJoint;
}

void PoseTool::mousePressed(const ToolEvent &event)
{
    if (event.button != Qt::LeftButton || isDragging() || !state()->document())
        return;
    GizmoPartRef part;
    JointId joint;
    const PressTarget target = targetAt(event, &part, &joint);
    bool started = false;
    switch (target) {
    case PressTarget::Ring:
    case PressTarget::Trackball:
        if (const std::optional<RotateGizmo> gizmo = gizmoFor(event))
            started = beginRotation(event, *gizmo, part);
        break;
    case PressTarget::IkJoint:
        if (!state()->isSelected(joint))
            state()->selectJoint(joint);
        started = beginIk(event, joint);
        break;
    case PressTarget::OtherJoint:
    case PressTarget::None:
        SelectTool::clickSelect(state(), event);
        break;
    }
    if (!started)
        m_preview.reset();
}

bool PoseTool::beginRotation(const ToolEvent &event, const RotateGizmo &gizmo,
                             const GizmoPartRef &part)
{
    Document *document = state()->document();
    auto preview = std::make_unique<DocumentPreview>(document);
    if (!preview->isActive())
        return false;
    m_original = document->rig();
    const RigJoint *joint = m_original.joint(gizmo.joint());
    if (!joint)
        return false;
    m_joint = joint->id;
    m_startAngles = joint->pose;
    m_restFrame = gizmo.frame().restFrame;
    m_pressPixel = pixelOf(event);
    const GizmoView view = GizmoView::fromEvent(event);
    if (part.kind == RotateGizmo::Axis) {
        m_drag = Drag::Ring;
        m_axis = part.index;
        m_ring.begin(view, gizmo.centre(), gizmo.axis(m_axis), gizmo.radius(), m_pressPixel);
    } else {
        m_drag = Drag::Trackball;
        const Eigen::Vector3d c = gizmo.centre();
        const Eigen::Vector3d pc = view.project(c);
        m_screenRight = (view.unproject(pc + Eigen::Vector3d(1, 0, 0)) - c).normalized();
        m_screenUp = (view.unproject(pc - Eigen::Vector3d(0, 1, 0)) - c).normalized();
        // Dragging across the gizmo's radius turns it by about a radian.
        m_radiansPerPixel = 1.0 / RotateGizmo::kRadiusPx;
    }
    m_poses.clear();
    m_preview = std::move(preview);
    state()->setActiveGizmoPart(part);
    return true;
}

bool PoseTool::beginIk(const ToolEvent &event, JointId joint)
{
    Document *document = state()->document();
    IkDragOptions options;
    options.pinned = state()->pinnedJoints();
    options.pinFeet = state()->pinFeet();
    options.chainLength = state()->ikChainLength();
    options.respectLimits = state()->respectLimits();
    QString error;
    if (!m_ik.begin(document->rig(), joint, options, &error)) {
        state()->setStatusMessage(error);
        return false;
    }
    auto preview = std::make_unique<DocumentPreview>(document);
    if (!preview->isActive())
        return false;
    m_original = document->rig();
    m_joint = joint;
    m_drag = Drag::Ik;
    m_pressPlanePoint = event.pointOnViewPlane(m_ik.start());
    m_poses.clear();
    m_preview = std::move(preview);
    return true;
}

Eigen::Vector3d PoseTool::rotationAngles(const ToolEvent &event)
{
    const RigJoint &joint = *m_original.joint(m_joint);
    Eigen::Vector3d angles = m_startAngles;
    const bool snap = event.modifiers.testFlag(Qt::ControlModifier);
    if (m_drag == Drag::Ring) {
        double angle = m_startAngles[m_axis] + m_ring.angle(pixelOf(event));
        if (snap)
            angle = std::round(angle / kSnap) * kSnap;
        angles[m_axis] = angle;
        return angles;
    }
    // Trackball: turn about the screen's up and right axes through the pivot, in model space,
    // then express the joint's new R(pose) in its rest frame.
    const Eigen::Vector2d delta = pixelOf(event) - m_pressPixel;
    const Eigen::Matrix3d turn = (Eigen::AngleAxisd(delta.x() * m_radiansPerPixel, m_screenUp) *
                                  Eigen::AngleAxisd(delta.y() * m_radiansPerPixel, m_screenRight))
                                     .toRotationMatrix();
    const Eigen::Matrix3d pose =
        m_restFrame.transpose() * turn * m_restFrame * jointPoseRotation(joint, m_startAngles);
    angles = ballAnglesNear(pose, m_startAngles);
    if (state()->respectLimits() && joint.limits.mode == LimitMode::EulerBox)
        angles = joint.limits.projectRotation(pose, &m_startAngles);
    if (snap) {
        for (int k = 0; k < 3; ++k)
            angles[k] = std::round(angles[k] / kSnap) * kSnap;
    }
    return angles;
}

std::vector<JointPose> PoseTool::finished(std::vector<JointPose> poses) const
{
    const bool clamp = state()->respectLimits();
    const size_t own = poses.size();
    if (state()->mirrorMode()) {
        for (size_t i = 0; i < own; ++i) {
            const JointId partner = mirrorPartner(m_original, poses[i].joint);
            const bool listed = std::any_of(poses.begin(), poses.end(),
                                            [&](const JointPose &p) { return p.joint == partner; });
            if (partner.isValid() && !listed)
                poses.push_back(JointPose{partner, mirroredAnglesAcrossX(poses[i].angles)});
        }
    }
    for (JointPose &pose : poses) {
        const RigJoint *joint = m_original.joint(pose.joint);
        if (clamp && joint)
            pose.angles = joint->limits.project(pose.angles, joint->type);
    }
    return poses;
}

void PoseTool::preview(const std::vector<JointPose> &poses)
{
    std::vector<RigJoint> joints;
    for (const JointPose &pose : poses) {
        if (const RigJoint *joint = m_original.joint(pose.joint)) {
            joints.push_back(*joint);
            joints.back().pose = pose.angles;
        }
    }
    if (!joints.empty())
        m_preview->setJoints(joints, ChangeEvent::Pose);
}

void PoseTool::mouseMoved(const ToolEvent &event)
{
    if (!isDragging()) {
        if (m_preview)
            endDrag(); // the document cancelled the preview (undo, a new document)
        // Hover: light up the ring under the cursor.
        GizmoPartRef part;
        if (const std::optional<RotateGizmo> gizmo = gizmoFor(event)) {
            const GizmoView view = GizmoView::fromEvent(event);
            if (gizmo->onRingLine(view, pixelOf(event)))
                part = gizmo->hitTest(view, pixelOf(event));
        }
        state()->setHoveredGizmoPart(part);
        return;
    }
    const RigJoint *joint = m_original.joint(m_joint);
    if (!joint)
        return;
    if (m_drag == Drag::Ik) {
        const Eigen::Vector3d target =
            m_ik.start() + (event.pointOnViewPlane(m_ik.start()) - m_pressPlanePoint);
        const IkDrag::Result result = m_ik.solveTo(target);
        m_poses = finished(result.poses);
        preview(m_poses);
        const int moving = int(m_ik.chain().size());
        if (result.reached)
            state()->setStatusMessage(
                tr("IK %1: %n joints follow, target reached", nullptr, moving).arg(joint->name));
        else
            state()->setStatusMessage(
                tr("IK %1: %n joints, %2 from the target (out of reach: best effort)", nullptr,
                   moving)
                    .arg(joint->name, QString::number(result.distance, 'f', 3)));
        return;
    }
    const Eigen::Vector3d angles = rotationAngles(event);
    m_poses = finished({JointPose{m_joint, angles}});
    preview(m_poses);
    const Eigen::Vector3d shown = m_poses.front().angles;
    if (joint->type == JointType::Hinge)
        state()->setStatusMessage(tr("Rotating %1: %2°").arg(joint->name, degrees(shown.x())));
    else
        state()->setStatusMessage(
            tr("Rotating %1: x %2°, y %3°, z %4°")
                .arg(joint->name, degrees(shown.x()), degrees(shown.y()), degrees(shown.z())));
}

void PoseTool::mouseReleased(const ToolEvent &event)
{
    if (!m_preview || event.button != Qt::LeftButton)
        return;
    if (!isDragging()) {
        endDrag();
        return;
    }
    // The release decides a ring's snap: Ctrl pressed (or let go) just before it counts.
    if ((m_drag == Drag::Ring || m_drag == Drag::Trackball) && !m_poses.empty())
        m_poses = finished({JointPose{m_joint, rotationAngles(event)}});
    const std::vector<JointPose> poses = m_poses;
    const bool clamp = state()->respectLimits();
    Document *document = m_preview->document();
    const QString status = m_drag == Drag::Ik ? state()->statusMessage() : QString();
    // A click without movement has no poses: nothing is pushed.
    if (!poses.empty())
        m_preview->commit([&] { return std::make_unique<SetPoseCommand>(document, poses, clamp); });
    endDrag();
    // What IK achieved stays in the status bar after the release.
    if (!status.isEmpty())
        state()->setStatusMessage(status);
}

bool PoseTool::keyPressed(const ToolEvent &event)
{
    if (isDragging() && event.key == Qt::Key_Escape) {
        endDrag();
        return true;
    }
    return false;
}

void PoseTool::endDrag()
{
    const bool had = m_preview != nullptr;
    m_preview.reset(); // reverts what is still previewed
    m_drag = Drag::None;
    m_poses.clear();
    state()->setActiveGizmoPart({});
    if (had)
        state()->setStatusMessage(statusText());
}

} // namespace marionette
