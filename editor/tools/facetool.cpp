#include "facetool.h"

#include "selecttool.h"

#include "editor/application/editorstate.h"
#include "editor/application/modellingcontroller.h"
#include "editor/application/posedmesh.h"
#include "model/document.h"
#include "model/meshproperties.h"
#include "model/selection/documentselection.h"
#include "model/selection/selectionqueries.h"

#include <algorithm>
#include <array>

namespace marionette {

namespace {

constexpr double kVertexPickPx = 12.0;

} // namespace

FaceTool::FaceTool(EditorState *state, ModellingController *modelling, QObject *parent)
    : AbstractTool(state, parent), m_modelling(modelling)
{}

QString FaceTool::name() const
{
    return tr("Face");
}

QKeySequence FaceTool::shortcut() const
{
    return QKeySequence(Qt::Key_T);
}

QString FaceTool::statusText() const
{
    switch (m_picked.size()) {
    case 1:
        return tr("Face: click the second vertex (Esc starts over)");
    case 2:
        return tr("Face: click the third vertex (Esc starts over)");
    default:
        break;
    }
    return tr("Face: click three vertices to make a triangle facing the view");
}

void FaceTool::activate()
{
    m_picked.clear();
    state()->setStatusMessage(statusText());
}

void FaceTool::deactivate()
{
    m_picked.clear();
}

void FaceTool::mouseReleased(const ToolEvent &event)
{
    Document *document = state()->document();
    if (event.button != Qt::LeftButton || !document)
        return;
    const PosedMesh *mesh = state()->posedMesh();
    SelectionView view = SelectTool::selectionView(state(), event);
    // A vertex in no triangle yet (just made with the Vertex tool) faces every way.
    view.ignoreBackFaces = false;
    int v = vertexAtPixel(document->mesh(), mesh->positions(), mesh->triangles(), view,
                          {event.position.x(), event.position.y()}, kVertexPickPx);
    if (v < 0) {
        state()->setStatusMessage(tr("No vertex there: click closer to a vertex"));
        return;
    }
    const std::span<const int> source = meshprops::sourceVertex(document->mesh());
    if (v < int(source.size()) && source[v] >= 0)
        v = source[v];
    if (std::find(m_picked.begin(), m_picked.end(), v) != m_picked.end()) {
        state()->setStatusMessage(
            tr("That vertex is already a corner of this face: a face needs three distinct "
               "vertices"));
        return;
    }
    m_picked.push_back(v);
    if (m_picked.size() < 3) {
        state()->setSelectionMode(SelectionMode::Vertices);
        DocumentSelection::selectVertices(*document, m_picked, SelectionOp::Replace);
        state()->setStatusMessage(statusText());
        return;
    }
    const std::array<int, 3> corners{m_picked[0], m_picked[1], m_picked[2]};
    m_picked.clear();
    m_modelling->addTriangle(corners, event.rayDirection);
    state()->setStatusMessage(statusText());
}

bool FaceTool::keyPressed(const ToolEvent &event)
{
    if (event.key == Qt::Key_Escape && !m_picked.empty()) {
        m_picked.clear();
        state()->setStatusMessage(statusText());
        return true;
    }
    return false;
}

} // namespace marionette
