#include "primitivetool.h"

#include "editor/application/editorstate.h"
#include "editor/application/modellingcontroller.h"

#include <cmath>

namespace marionette {

namespace {

constexpr double kMinDragPx = 4.0;

} // namespace

PrimitiveTool::PrimitiveTool(EditorState *state, ModellingController *modelling, QObject *parent)
    : AbstractTool(state, parent), m_modelling(modelling)
{}

QString PrimitiveTool::name() const
{
    return tr("Primitive");
}

QKeySequence PrimitiveTool::shortcut() const
{
    return QKeySequence(Qt::Key_P);
}

QString PrimitiveTool::statusText() const
{
    return tr("Drag a rectangle in the front, side or top view to make the primitive of Mesh > "
              "Add Primitive there");
}

void PrimitiveTool::activate()
{
    state()->setStatusMessage(statusText());
}

void PrimitiveTool::deactivate()
{
    endRectangle();
}

void PrimitiveTool::mousePressed(const ToolEvent &event)
{
    if (event.button != Qt::LeftButton)
        return;
    if (!event.orthographic) {
        state()->setStatusMessage(tr("Drag primitives out in the front, side or top view"));
        return;
    }
    m_pressed = true;
    m_press = event;
    m_start = event.pointOnViewPlane(state()->cursor3d());
}

void PrimitiveTool::mouseMoved(const ToolEvent &event)
{
    if (!m_pressed)
        return;
    ToolOverlay overlay;
    overlay.view = m_press.view;
    overlay.path = QPolygonF(QRectF(m_press.position, event.position).normalized());
    overlay.color = QColor(120, 200, 255);
    state()->setToolOverlay(overlay);
}

void PrimitiveTool::mouseReleased(const ToolEvent &event)
{
    if (!m_pressed || event.button != Qt::LeftButton)
        return;
    endRectangle();
    const QPointF d = event.position - m_press.position;
    if (std::abs(d.x()) < kMinDragPx || std::abs(d.y()) < kMinDragPx) {
        state()->setStatusMessage(tr("Drag a larger rectangle to make a primitive"));
        return;
    }
    const Eigen::Vector3d end = event.pointOnViewPlane(state()->cursor3d());
    const Eigen::Vector3d extent = (end - m_start).cwiseAbs();
    // The view's depth axis is the one the rectangle has no extent along.
    int depth = 0;
    extent.minCoeff(&depth);
    PrimitiveRequest request = m_modelling->primitive();
    request.placement.centre = 0.5 * (m_start + end);
    request.placement.size = extent;
    request.placement.size[depth] = extent.maxCoeff();
    request.placement.group = -1;
    const ReferenceView views[] = {ReferenceView::Side, ReferenceView::Top, ReferenceView::Front};
    request.plane.facing = views[depth];
    m_modelling->addPrimitive(request);
}

bool PrimitiveTool::keyPressed(const ToolEvent &event)
{
    if (m_pressed && event.key == Qt::Key_Escape) {
        endRectangle();
        return true;
    }
    return false;
}

void PrimitiveTool::endRectangle()
{
    m_pressed = false;
    state()->clearToolOverlay();
}

} // namespace marionette
