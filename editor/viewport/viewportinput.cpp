#include "viewportinput.h"

#include "viewportscene.h"
#include "viewportwidget.h"

#include "editor/tools/abstracttool.h"
#include "editor/tools/jointpicker.h"
#include "editor/tools/selecttool.h"
#include "editor/tools/sketchdrag.h"
#include "model/document.h"

#include <QCoreApplication>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QWheelEvent>

#include <cmath>

namespace marionette {

namespace {

// A press that moves less than this before its release is a click, not a drag.
constexpr double kClickSlopPx = 4.0;

QString coordinate(double value)
{
    return QString::number(value, 'f', 3);
}

} // namespace

ViewportInput::ViewportInput(ViewportScene *scene, ViewportWidget *widget)
    : m_scene(scene), m_widget(widget),
      m_fallbackTool(std::make_unique<SelectTool>(scene->state())),
      m_sketchDrag(std::make_unique<SketchDrag>())
{}

ViewportInput::~ViewportInput() = default;

AbstractTool *ViewportInput::tool() const
{
    AbstractTool *active = m_scene->state()->activeTool();
    return active ? active : m_fallbackTool.get();
}

ToolEvent ViewportInput::toolEvent(ViewKind view, const QPointF &windowPos) const
{
    ToolEvent event;
    const QRect rect = m_scene->viewRect(view);
    event.view = view;
    event.position = windowPos - QPointF(rect.topLeft());
    event.viewSize = QSizeF(rect.size());
    event.viewProjection = m_scene->viewProjection(view);
    event.orthographic = m_scene->camera(view).isOrthographic();
    pixelRay(event.viewProjection, event.position.x(), event.position.y(), rect.width(),
             rect.height(), &event.rayOrigin, &event.rayDirection);
    return event;
}

ToolEvent ViewportInput::mouseToolEvent(ViewKind view, QMouseEvent *event) const
{
    ToolEvent e = toolEvent(view, event->position());
    e.button = event->button();
    e.buttons = event->buttons();
    e.modifiers = event->modifiers();
    return e;
}

void ViewportInput::mousePressed(QMouseEvent *event)
{
    m_scene->container()->setFocus(Qt::MouseFocusReason);
    if (m_gesture != Gesture::None)
        return; // a second button during a gesture is ignored until the first is released
    const std::optional<ViewKind> view = m_scene->viewAt(event->position());
    if (!view)
        return;
    const bool perspective = *view == ViewKind::Perspective;
    const Qt::KeyboardModifiers mods = event->modifiers();
    m_gestureView = *view;
    m_gestureButton = event->button();
    m_pressPos = m_lastPos = event->position();

    const Qt::KeyboardModifiers sketchKeys = Qt::AltModifier | Qt::ShiftModifier;
    if (event->button() == Qt::LeftButton && !perspective && (mods & sketchKeys) == sketchKeys &&
        beginSketchDrag(*view, event->position())) {
        m_gesture = Gesture::Sketch;
    } else if (event->button() == Qt::LeftButton &&
               tool()->claimsPress(mouseToolEvent(*view, event))) {
        m_gesture = Gesture::Tool;
        tool()->mousePressed(mouseToolEvent(*view, event));
    } else if (event->button() == Qt::MiddleButton || event->button() == Qt::RightButton) {
        m_gesture = Gesture::Pan;
    } else if (event->button() == Qt::LeftButton && mods.testFlag(Qt::AltModifier)) {
        m_gesture = perspective ? Gesture::Orbit : Gesture::Pan;
    } else if (event->button() == Qt::LeftButton && perspective &&
               mods.testFlag(Qt::ShiftModifier)) {
        m_gesture = Gesture::Pan;
    } else if (event->button() == Qt::LeftButton && perspective && tool()->wantsPerspectiveDrag()) {
        m_gesture = Gesture::Tool;
        tool()->mousePressed(mouseToolEvent(*view, event));
    } else if (event->button() == Qt::LeftButton && perspective) {
        // Orbit on drag, tool click otherwise: decided when the mouse moves or is released.
        m_gesture = Gesture::PendingClick;
        m_pendingPress = mouseToolEvent(*view, event);
    } else if (event->button() == Qt::LeftButton) {
        m_gesture = Gesture::Tool;
        tool()->mousePressed(mouseToolEvent(*view, event));
    }
    if (m_gesture == Gesture::Orbit || m_gesture == Gesture::Pan)
        clearHover();
    event->accept();
}

void ViewportInput::mouseMoved(QMouseEvent *event)
{
    // The release of a drag can be swallowed (a dialog popped up and took the mouse): a move
    // without the button means the user let go, so the drag ends there.
    if (m_gestureButton != Qt::NoButton && !(event->buttons() & m_gestureButton)) {
        endGesture(event->position());
        return;
    }
    const QPointF pos = event->position();
    const QPointF delta = pos - m_lastPos;
    m_lastPos = pos;
    m_cursorPos = pos;
    if (const std::optional<ViewKind> view = m_scene->viewAt(pos))
        m_cursorView = *view;

    switch (m_gesture) {
    case Gesture::PendingClick:
        if (std::hypot(pos.x() - m_pressPos.x(), pos.y() - m_pressPos.y()) < kClickSlopPx)
            return;
        m_gesture = Gesture::Orbit;
        clearHover();
        [[fallthrough]];
    case Gesture::Orbit:
        m_scene->noteNavigation();
        m_scene->camera(m_gestureView).orbit(delta.x(), delta.y());
        m_scene->cameraChanged(m_gestureView);
        return;
    case Gesture::Pan:
        m_scene->noteNavigation();
        m_scene->camera(m_gestureView)
            .pan(delta.x(), delta.y(), m_scene->viewRect(m_gestureView).height());
        m_scene->cameraChanged(m_gestureView);
        return;
    case Gesture::Tool:
        tool()->mouseMoved(mouseToolEvent(m_gestureView, event));
        updateHover(m_gestureView, pos);
        return;
    case Gesture::Sketch:
        m_sketchDrag->moveTo(planePoint(m_gestureView, pos));
        return;
    case Gesture::None:
        break;
    }
    if (m_scene->viewAt(pos)) {
        ToolEvent e = mouseToolEvent(m_cursorView, event);
        tool()->mouseMoved(e);
        updateHover(m_cursorView, pos);
    } else {
        clearHover();
    }
}

void ViewportInput::mouseReleased(QMouseEvent *event)
{
    if (event->button() != m_gestureButton)
        return;
    endGesture(event->position(), event->modifiers());
    event->accept();
}

void ViewportInput::endGesture(const QPointF &windowPos, Qt::KeyboardModifiers modifiers)
{
    const Gesture gesture = m_gesture;
    const Qt::MouseButton button = m_gestureButton;
    m_gesture = Gesture::None;
    m_gestureButton = Qt::NoButton;
    ToolEvent release = toolEvent(m_gestureView, windowPos);
    release.button = button;
    release.modifiers = modifiers;
    if (gesture == Gesture::PendingClick) {
        tool()->mousePressed(m_pendingPress);
        tool()->mouseReleased(release);
    } else if (gesture == Gesture::Tool) {
        tool()->mouseReleased(release);
    } else if (gesture == Gesture::Sketch) {
        m_sketchDrag->finish();
    } else if (gesture != Gesture::None) {
        m_scene->noteNavigation(); // the full-quality frame follows shortly
    }
    if (m_scene->viewAt(windowPos))
        updateHover(*m_scene->viewAt(windowPos), windowPos);
}

void ViewportInput::focusLost()
{
    // A dialog or another window took the keyboard and mouse in the middle of a drag: its
    // release will never come here. The drag ends where it was (what the user saw last).
    if (m_gesture == Gesture::Tool || m_gesture == Gesture::Sketch)
        endGesture(m_lastPos);
    else if (m_gesture != Gesture::None) {
        m_gesture = Gesture::None;
        m_gestureButton = Qt::NoButton;
    }
}

void ViewportInput::mouseDoubleClicked(QMouseEvent *event)
{
    // Qt sends press, release, double-click, release: treat the double-click as another press
    // so a quick second click selects like the first.
    mousePressed(event);
}

void ViewportInput::wheelTurned(QWheelEvent *event)
{
    const std::optional<ViewKind> view = m_scene->viewAt(event->position());
    if (!view)
        return;
    const double steps = event->angleDelta().y() / 120.0;
    if (steps == 0.0)
        return;
    const QRect rect = m_scene->viewRect(*view);
    const QPointF local = event->position() - QPointF(rect.topLeft());
    const Eigen::Vector2d ndc(2.0 * local.x() / std::max(rect.width(), 1) - 1.0,
                              1.0 - 2.0 * local.y() / std::max(rect.height(), 1));
    m_scene->noteNavigation();
    m_scene->camera(*view).zoom(std::pow(0.85, steps), ndc, m_scene->aspect(*view));
    m_scene->cameraChanged(*view);
    event->accept();
}

bool ViewportInput::keyPressed(QKeyEvent *event)
{
    if (m_gesture == Gesture::Sketch && event->key() == Qt::Key_Escape) {
        m_sketchDrag->cancel();
        m_gesture = Gesture::None;
        m_gestureButton = Qt::NoButton;
        return true;
    }
    ToolEvent e = m_cursorPos ? toolEvent(m_cursorView, *m_cursorPos) : toolEvent(m_cursorView, {});
    e.key = event->key();
    e.modifiers = event->modifiers();
    if (tool()->keyPressed(e))
        return true;
    const bool all = event->modifiers().testFlag(Qt::ShiftModifier);
    switch (event->key()) {
    case Qt::Key_Space:
        m_widget->toggleMaximised(m_cursorView);
        return true;
    case Qt::Key_A:
        if (all)
            m_widget->frameAll();
        else
            m_widget->frameView(m_cursorView, false);
        return true;
    case Qt::Key_F:
        if (all)
            m_widget->frameSelected();
        else
            m_widget->frameView(m_cursorView, true);
        return true;
    default:
        return false;
    }
}

void ViewportInput::keyReleased(QKeyEvent *event)
{
    Q_UNUSED(event);
}

void ViewportInput::left()
{
    if (m_gesture == Gesture::None) {
        clearHover();
        m_cursorPos.reset();
    }
}

void ViewportInput::resized()
{
    m_scene->relayout();
}

QPointF ViewportInput::planePoint(ViewKind view, const QPointF &windowPos) const
{
    // A sketch's centre is in the view plane's own coordinates: front (x, y), side (z, y),
    // top (x, z); an orthographic ray's origin gives them directly.
    const Eigen::Vector3d p = toolEvent(view, windowPos).rayOrigin;
    switch (view) {
    case ViewKind::Front:
        return {p.x(), p.y()};
    case ViewKind::Side:
        return {p.z(), p.y()};
    case ViewKind::Top:
    case ViewKind::Perspective:
        break;
    }
    return {p.x(), p.z()};
}

bool ViewportInput::beginSketchDrag(ViewKind view, const QPointF &windowPos)
{
    Document *document = m_scene->state()->document();
    if (!document)
        return false;
    const ReferenceView sketchView = view == ViewKind::Front  ? ReferenceView::Front
                                     : view == ViewKind::Side ? ReferenceView::Side
                                                              : ReferenceView::Top;
    const QPointF at = planePoint(view, windowPos);
    const std::vector<ReferenceImage> &images = document->referenceImages();
    // The last one is drawn on top, so it is the one the user sees under the cursor.
    for (auto it = images.rbegin(); it != images.rend(); ++it) {
        if (it->view != sketchView || !it->visible || it->locked)
            continue;
        const double w = it->width;
        const double h = it->heightFor(it->decode());
        if (std::abs(at.x() - it->centre.x()) <= w / 2 &&
            std::abs(at.y() - it->centre.y()) <= h / 2) {
            return m_sketchDrag->begin(document, *it, at);
        }
    }
    return false;
}

void ViewportInput::updateHover(ViewKind view, const QPointF &windowPos)
{
    EditorState *state = m_scene->state();
    const Document *document = state->document();
    if (!document)
        return;
    const ToolEvent e = toolEvent(view, windowPos);
    const Rig &rig = document->rig();
    const JointId joint = pickJoint(rig, e, m_scene->jointRadius());
    state->setHoveredJoint(joint);
    m_hoverJoint = joint;
    QString text;
    if (const RigJoint *j = rig.joint(joint)) {
        const Eigen::Vector3d p =
            rig.posedWorldMatrices()[rig.indexOf(joint)].topRightCorner<3, 1>();
        text = tr("%1 (%2, %3, %4)")
                   .arg(j->name, coordinate(p.x()), coordinate(p.y()), coordinate(p.z()));
        m_scene->setHoverLabel(view, j->name, e.project(p));
    } else {
        m_scene->setHoverLabel(view, QString(), {});
        // Empty space in an orthographic view: the cursor's coordinates in the view plane.
        const Eigen::Vector3d p = e.rayOrigin;
        switch (view) {
        case ViewKind::Front:
            text = tr("x %1, y %2").arg(coordinate(p.x()), coordinate(p.y()));
            break;
        case ViewKind::Side:
            text = tr("z %1, y %2").arg(coordinate(p.z()), coordinate(p.y()));
            break;
        case ViewKind::Top:
            text = tr("x %1, z %2").arg(coordinate(p.x()), coordinate(p.z()));
            break;
        case ViewKind::Perspective:
            break;
        }
    }
    if (text != m_hoverText) {
        m_hoverText = text;
        Q_EMIT m_widget->hoverTextChanged(text);
    }
}

void ViewportInput::clearHover()
{
    m_scene->state()->setHoveredJoint({});
    m_hoverJoint = {};
    m_scene->setHoverLabel(m_cursorView, QString(), {});
    if (!m_hoverText.isEmpty()) {
        m_hoverText.clear();
        Q_EMIT m_widget->hoverTextChanged(QString());
    }
}

void ViewportInput::cameraMoved(ViewKind view)
{
    if (m_gesture == Gesture::None && m_cursorPos && view == m_cursorView)
        updateHover(view, *m_cursorPos);
}

void ViewportInput::refreshHover()
{
    if (m_gesture != Gesture::Orbit && m_gesture != Gesture::Pan && m_cursorPos &&
        m_scene->viewAt(*m_cursorPos))
        updateHover(m_cursorView, *m_cursorPos);
}

} // namespace marionette
