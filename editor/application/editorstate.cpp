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
    Q_EMIT documentChanged(document);
    Q_EMIT selectionChanged();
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
