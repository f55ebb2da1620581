#include "selecttool.h"

#include "jointpicker.h"

#include "editor/application/editorstate.h"
#include "editor/application/posedmesh.h"
#include "model/document.h"
#include "model/selection/documentselection.h"
#include "model/selection/selectionqueries.h"

#include <cmath>

namespace marionette {

namespace {

/// A press that moves less than this before its release is a click, not a box.
constexpr double kClickSlopPx = 4.0;
/// How far from a vertex a click may land and still pick it.
constexpr double kVertexPickPx = 10.0;

SelectionOp opFor(Qt::KeyboardModifiers modifiers)
{
    if (modifiers.testFlag(Qt::ControlModifier))
        return modifiers.testFlag(Qt::ShiftModifier) ? SelectionOp::Remove : SelectionOp::Add;
    return SelectionOp::Replace;
}

} // namespace

SelectTool::SelectTool(EditorState *state, QObject *parent) : AbstractTool(state, parent) {}

QString SelectTool::name() const
{
    return tr("Select");
}

QKeySequence SelectTool::shortcut() const
{
    return QKeySequence(Qt::Key_Q);
}

QString SelectTool::statusText() const
{
    switch (state()->selectionMode()) {
    case SelectionMode::Vertices:
        return tr("Click or drag to select vertices; Ctrl adds, Ctrl+Shift removes");
    case SelectionMode::Faces:
        return tr("Click or drag to select faces; Ctrl adds, Ctrl+Shift removes");
    case SelectionMode::Joints:
        break;
    }
    return tr("Click a joint to select it; Ctrl+click adds or removes it; click empty space to "
              "clear the selection");
}

void SelectTool::activate()
{
    state()->setStatusMessage(statusText());
}

void SelectTool::deactivate()
{
    endBand();
}

bool SelectTool::selectsMesh() const
{
    return state()->selectionMode() != SelectionMode::Joints;
}

bool SelectTool::wantsPerspectiveDrag() const
{
    return selectsMesh();
}

void SelectTool::mousePressed(const ToolEvent &event)
{
    if (event.button != Qt::LeftButton)
        return;
    if (!selectsMesh()) {
        clickSelect(state(), event);
        return;
    }
    m_pressed = true;
    m_banding = false;
    m_press = event;
    m_path.clear();
}

void SelectTool::mouseMoved(const ToolEvent &event)
{
    if (!m_pressed)
        return;
    const QPointF d = event.position - m_press.position;
    if (!m_banding && std::hypot(d.x(), d.y()) < kClickSlopPx)
        return;
    m_banding = true;
    if (state()->lassoSelect()) {
        if (m_path.isEmpty())
            m_path << m_press.position;
        m_path << event.position;
    } else {
        m_path = QPolygonF(QRectF(m_press.position, event.position).normalized());
    }
    showBand();
}

void SelectTool::mouseReleased(const ToolEvent &event)
{
    if (!m_pressed || event.button != Qt::LeftButton)
        return;
    const bool banding = m_banding;
    const QPolygonF region = m_path;
    endBand();
    Document *document = state()->document();
    if (!document)
        return;
    if (!banding) {
        ToolEvent click = m_press;
        click.modifiers = event.modifiers;
        clickSelectMesh(state(), click);
        return;
    }
    if (region.size() < 3)
        return;
    const PosedMesh *mesh = state()->posedMesh();
    const SelectionView view = selectionView(state(), m_press);
    const SelectionOp op = opFor(event.modifiers);
    if (state()->selectionMode() == SelectionMode::Vertices) {
        DocumentSelection::selectVertices(
            *document,
            verticesInRegion(document->mesh(), mesh->positions(), mesh->triangles(), view, region),
            op);
    } else {
        DocumentSelection::selectFaces(
            *document, facesInRegion(mesh->positions(), mesh->triangles(), view, region), op);
    }
}

bool SelectTool::keyPressed(const ToolEvent &event)
{
    if (m_pressed && event.key == Qt::Key_Escape) {
        endBand();
        return true;
    }
    return false;
}

void SelectTool::showBand()
{
    ToolOverlay overlay;
    overlay.view = m_press.view;
    overlay.path = m_path;
    overlay.closed = true;
    overlay.color = opFor(m_press.modifiers) == SelectionOp::Remove ? QColor(255, 120, 100)
                                                                    : QColor(255, 200, 90);
    state()->setToolOverlay(overlay);
}

void SelectTool::endBand()
{
    m_pressed = false;
    m_banding = false;
    m_path.clear();
    state()->clearToolOverlay();
}

SelectionView SelectTool::selectionView(const EditorState *state, const ToolEvent &event)
{
    SelectionView view;
    view.viewProjection = event.viewProjection;
    view.size = {event.viewSize.width(), event.viewSize.height()};
    view.ignoreBackFaces = state->ignoreBackFaces();
    return view;
}

void SelectTool::clickSelectMesh(EditorState *state, const ToolEvent &event)
{
    Document *document = state->document();
    if (!document)
        return;
    const PosedMesh *mesh = state->posedMesh();
    const SelectionOp op = event.modifiers.testFlag(Qt::ControlModifier)
                               ? (event.modifiers.testFlag(Qt::ShiftModifier) ? SelectionOp::Remove
                                                                              : SelectionOp::Toggle)
                               : SelectionOp::Replace;
    std::vector<int> hit;
    if (state->selectionMode() == SelectionMode::Vertices) {
        const int v = vertexAtPixel(document->mesh(), mesh->positions(), mesh->triangles(),
                                    selectionView(state, event),
                                    {event.position.x(), event.position.y()}, kVertexPickPx);
        if (v >= 0)
            hit.push_back(v);
        if (hit.empty() && op != SelectionOp::Replace)
            return;
        DocumentSelection::selectVertices(*document, hit, op);
        return;
    }
    const TriangleHit face = mesh->raycast(Ray{event.rayOrigin, event.rayDirection});
    if (face.isValid())
        hit.push_back(face.triangle);
    if (hit.empty() && op != SelectionOp::Replace)
        return;
    DocumentSelection::selectFaces(*document, hit, op);
}

JointId SelectTool::clickSelect(EditorState *state, const ToolEvent &event)
{
    const Document *document = state->document();
    if (!document)
        return {};
    const JointId hit = pickJoint(document->rig(), event, jointDisplayRadius(document->content()));
    const bool toggle = event.modifiers.testFlag(Qt::ControlModifier);
    if (!hit.isValid()) {
        if (!toggle)
            state->clearSelection();
        return hit;
    }
    if (toggle && state->isSelected(hit)) {
        std::vector<JointId> selection = state->selectedJoints();
        std::erase(selection, hit);
        state->setSelection(std::move(selection));
    } else {
        state->selectJoint(hit, toggle);
    }
    return hit;
}

} // namespace marionette
