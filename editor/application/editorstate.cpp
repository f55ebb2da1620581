#include "editor/application/editorstate.h"

#include "editor/application/posedmesh.h"

#include "model/document.h"

#include <algorithm>

namespace marionette {

EditorState::EditorState(QObject *parent) : QObject(parent), m_posedMesh(new PosedMesh(this)) {}

void EditorState::setDocument(Document *document)
{
    if (m_document == document)
        return;
    m_document = document;
    m_posedMesh->setDocument(document);
    m_selection.clear();
    m_hovered = {};
    m_pinned.clear();
    m_reach.clear();
    m_reachHull.clear();
    m_dhFrames.clear();
    Q_EMIT documentChanged(document);
    Q_EMIT selectionChanged();
    // The reach envelope and the DH frames belonged to the old document.
    Q_EMIT reachCloudChanged();
    Q_EMIT dhFramesChanged();
}

bool EditorState::isSelected(JointId id) const
{
    return std::find(m_selection.begin(), m_selection.end(), id) != m_selection.end();
}

void EditorState::setSelection(std::vector<JointId> joints)
{
    std::erase_if(joints, [](JointId id) { return !id.isValid(); });
    if (joints == m_selection)
        return;
    m_selection = std::move(joints);
    Q_EMIT selectionChanged();
}

void EditorState::selectJoint(JointId id, bool addToSelection)
{
    std::vector<JointId> selection = addToSelection ? m_selection : std::vector<JointId>{};
    std::erase(selection, id);
    if (id.isValid())
        selection.push_back(id);
    setSelection(std::move(selection));
}

void EditorState::clearSelection()
{
    setSelection({});
}

void EditorState::setHoveredJoint(JointId id)
{
    if (m_hovered == id)
        return;
    m_hovered = id;
    Q_EMIT hoveredJointChanged(id);
}

void EditorState::setMirrorMode(bool on)
{
    if (m_mirror == on)
        return;
    m_mirror = on;
    Q_EMIT mirrorModeChanged(on);
}

void EditorState::setShadingMode(ShadingMode mode)
{
    if (m_shading == mode)
        return;
    m_shading = mode;
    Q_EMIT shadingModeChanged(mode);
}

void EditorState::setActiveTool(AbstractTool *tool)
{
    if (m_tool == tool)
        return;
    m_tool = tool;
    Q_EMIT activeToolChanged(tool);
}

void EditorState::setSelectionMode(SelectionMode mode)
{
    if (m_selectionMode == mode)
        return;
    m_selectionMode = mode;
    Q_EMIT selectionModeChanged(mode);
}

void EditorState::setLassoSelect(bool on)
{
    if (m_lasso == on)
        return;
    m_lasso = on;
    Q_EMIT selectionOptionsChanged();
}

void EditorState::setIgnoreBackFaces(bool on)
{
    if (m_ignoreBackFaces == on)
        return;
    m_ignoreBackFaces = on;
    Q_EMIT selectionOptionsChanged();
}

void EditorState::setWeightDisplay(WeightDisplay display)
{
    if (m_weightDisplay == display)
        return;
    m_weightDisplay = display;
    Q_EMIT weightDisplayChanged(display);
}

void EditorState::setBrushSettings(const WeightBrushSettings &settings)
{
    m_brush = settings;
    Q_EMIT brushSettingsChanged();
}

void EditorState::setBrushPixelRadius(double pixels)
{
    pixels = std::clamp(pixels, 2.0, 2000.0);
    if (m_brushPixels == pixels)
        return;
    m_brushPixels = pixels;
    Q_EMIT brushSettingsChanged();
}

void EditorState::setJointLocked(JointId joint, bool locked)
{
    if (m_locked.contains(joint) == locked)
        return;
    if (locked)
        m_locked.insert(joint);
    else
        m_locked.remove(joint);
    Q_EMIT lockedJointsChanged();
}

void EditorState::setWeightThreshold(double threshold)
{
    if (m_weightThreshold == threshold)
        return;
    m_weightThreshold = threshold;
    Q_EMIT selectionOptionsChanged();
}

void EditorState::setPoseMode(bool on)
{
    if (m_poseMode == on)
        return;
    m_poseMode = on;
    Q_EMIT poseModeChanged(on);
}

void EditorState::setRespectLimits(bool on)
{
    if (m_respectLimits == on)
        return;
    m_respectLimits = on;
    Q_EMIT poseOptionsChanged();
}

void EditorState::setLimitGizmoDisplay(LimitGizmoDisplay display)
{
    if (m_limitDisplay == display)
        return;
    m_limitDisplay = display;
    Q_EMIT gizmosChanged();
}

std::vector<JointId> EditorState::limitGizmoJoints() const
{
    if (!m_document)
        return {};
    if (m_limitDisplay == LimitGizmoDisplay::All) {
        std::vector<JointId> all;
        for (const RigJoint &joint : m_document->rig().joints())
            all.push_back(joint.id);
        return all;
    }
    if ((m_limitDisplay == LimitGizmoDisplay::Selected || m_limitForced) &&
        currentJoint().isValid())
        return {currentJoint()};
    return {};
}

void EditorState::setLimitGizmoForced(bool on)
{
    if (m_limitForced == on)
        return;
    m_limitForced = on;
    Q_EMIT gizmosChanged();
}

void EditorState::setRotateGizmoVisible(bool on)
{
    if (m_rotateGizmo == on)
        return;
    m_rotateGizmo = on;
    Q_EMIT gizmosChanged();
}

void EditorState::setHoveredGizmoPart(const GizmoPartRef &part)
{
    if (m_hoveredPart == part)
        return;
    m_hoveredPart = part;
    Q_EMIT gizmosChanged();
}

void EditorState::setActiveGizmoPart(const GizmoPartRef &part)
{
    if (m_activePart == part)
        return;
    m_activePart = part;
    Q_EMIT gizmosChanged();
}

void EditorState::setLimitGizmoReference(const std::optional<Eigen::Vector3d> &angles)
{
    m_limitReference = angles;
    Q_EMIT gizmosChanged();
}

void EditorState::setJointPinned(JointId joint, bool pinned)
{
    if (m_pinned.contains(joint) == pinned)
        return;
    if (pinned)
        m_pinned.insert(joint);
    else
        m_pinned.remove(joint);
    Q_EMIT poseOptionsChanged();
}

void EditorState::setPinFeet(bool on)
{
    if (m_pinFeet == on)
        return;
    m_pinFeet = on;
    Q_EMIT poseOptionsChanged();
}

void EditorState::setIkChainLength(int joints)
{
    joints = std::max(0, joints);
    if (m_ikChainLength == joints)
        return;
    m_ikChainLength = joints;
    Q_EMIT poseOptionsChanged();
}

void EditorState::setReachCloud(std::vector<Eigen::Vector3f> points)
{
    m_reach = std::move(points);
    Q_EMIT reachCloudChanged();
}

void EditorState::setReachHull(std::vector<Eigen::Vector3f> triangles)
{
    m_reachHull = std::move(triangles);
    Q_EMIT reachCloudChanged();
}

void EditorState::setDhFrames(std::vector<Eigen::Matrix4d> frames)
{
    m_dhFrames = std::move(frames);
    Q_EMIT dhFramesChanged();
}

void EditorState::setToolOverlay(const ToolOverlay &overlay)
{
    m_overlay = overlay;
    Q_EMIT toolOverlayChanged();
}

void EditorState::clearToolOverlay()
{
    if (m_overlay.path.isEmpty())
        return;
    m_overlay.path.clear();
    Q_EMIT toolOverlayChanged();
}

void EditorState::setCursor3d(const Eigen::Vector3d &position)
{
    if (!position.allFinite() || position == m_cursor)
        return;
    m_cursor = position;
    Q_EMIT cursor3dChanged();
}

void EditorState::setTransformSettings(const TransformSettings &settings)
{
    if (settings == m_transform)
        return;
    m_transform = settings;
    Q_EMIT transformSettingsChanged();
}

TransformOptions EditorState::transformOptions() const
{
    TransformOptions options;
    options.pivot = m_transform.pivot;
    options.point = m_cursor;
    options.gridStep = m_transform.gridStep;
    return options;
}

void EditorState::setStatusMessage(const QString &message)
{
    if (m_status == message)
        return;
    m_status = message;
    Q_EMIT statusMessageChanged(message);
}

} // namespace marionette
