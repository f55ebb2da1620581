#include "vertextool.h"

#include "editor/application/editorstate.h"
#include "editor/application/modellingcontroller.h"
#include "model/document.h"

#include <cmath>

namespace marionette {

namespace {

constexpr double kClickSlopPx = 4.0;

} // namespace

VertexTool::VertexTool(EditorState *state, ModellingController *modelling, QObject *parent)
    : AbstractTool(state, parent), m_modelling(modelling)
{}

QString VertexTool::name() const
{
    return tr("Vertex");
}

QKeySequence VertexTool::shortcut() const
{
    return QKeySequence(Qt::Key_V);
}

QString VertexTool::statusText() const
{
    return tr("Click in a view to put a vertex there, at the depth of the 3D cursor");
}

void VertexTool::activate()
{
    state()->setStatusMessage(statusText());
}

void VertexTool::mousePressed(const ToolEvent &event)
{
    m_pressed = event.button == Qt::LeftButton;
    m_pressPosition = event.position;
}

void VertexTool::mouseReleased(const ToolEvent &event)
{
    if (!m_pressed || event.button != Qt::LeftButton)
        return;
    m_pressed = false;
    const QPointF d = event.position - m_pressPosition;
    if (std::hypot(d.x(), d.y()) > kClickSlopPx)
        return;
    if (m_modelling->addVertex(event.pointOnViewPlane(state()->cursor3d())))
        state()->setSelectionMode(SelectionMode::Vertices);
}

} // namespace marionette
