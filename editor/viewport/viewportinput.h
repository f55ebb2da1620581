#pragma once

#include "viewportwindow.h"

#include "editor/application/editorstate.h"
#include "editor/tools/toolevent.h"
#include "model/jointid.h"
#include "model/referenceimage.h"

#include <QCoreApplication>
#include <QPointF>
#include <QString>

#include <memory>
#include <optional>

namespace marionette {

class AbstractTool;
class SelectTool;
class SketchDrag;
class ViewportScene;
class ViewportWidget;

/// Mouse and keys of the render window. Camera navigation comes first and works the same in
/// every view: wheel zooms (orthographic views towards the cursor), middle or right drag pans,
/// Alt+left drag orbits the perspective view (pans an orthographic one), and in the perspective
/// view a left drag orbits and Shift+left drag pans (a left click there still selects).
/// Everything else becomes a ToolEvent (model-space ray from the view's camera) for the active
/// tool (a built-in Select tool when none is set). Moving the mouse hovers joints: EditorState's
/// hovered joint, its name next to it, and the hover text ("l_knee (x, y, z)" or the cursor's
/// coordinates in an orthographic view).
/// Alt+Shift+left drag in an orthographic view moves the top unlocked sketch under the cursor
/// (one SetReferenceImage command on release).
/// Keys: Space maximises the view under the cursor / restores the quad; A frames the model and
/// F the selection in the view under the cursor (Shift+A / Shift+F: in every view). The tool sees
/// keys first (Escape cancels a drag).
class ViewportInput : public ViewportInputHandler
{
    Q_DECLARE_TR_FUNCTIONS(ViewportInput)

public:
    ViewportInput(ViewportScene *scene, ViewportWidget *widget);
    ~ViewportInput() override;

    /// The view the mouse was last over (Perspective before any movement).
    ViewKind viewUnderCursor() const { return m_cursorView; }
    /// A ToolEvent for a point of the render window, in view `view`'s coordinates.
    ToolEvent toolEvent(ViewKind view, const QPointF &windowPos) const;
    /// True during an orbit or pan drag.
    bool isNavigating() const { return m_gesture == Gesture::Orbit || m_gesture == Gesture::Pan; }
    /// Re-places the hover label after a camera change.
    void cameraMoved(ViewKind view);
    /// Re-runs hover picking at the last cursor position (after the document changed).
    void refreshHover();

    void mousePressed(QMouseEvent *event) override;
    void mouseMoved(QMouseEvent *event) override;
    void mouseReleased(QMouseEvent *event) override;
    void mouseDoubleClicked(QMouseEvent *event) override;
    void wheelTurned(QWheelEvent *event) override;
    bool keyPressed(QKeyEvent *event) override;
    void keyReleased(QKeyEvent *event) override;
    void left() override;
    void resized() override;
    void focusLost() override;

private:
    enum class Gesture { None, Tool, Orbit, Pan, PendingClick, Sketch };

    AbstractTool *tool() const;
    ToolEvent mouseToolEvent(ViewKind view, QMouseEvent *event) const;
    /// Ends the current gesture as its button's release at `windowPos` would.
    void endGesture(const QPointF &windowPos, Qt::KeyboardModifiers modifiers = {});
    void updateHover(ViewKind view, const QPointF &windowPos);
    /// Starts dragging the top unlocked sketch under the cursor (false when there is none).
    bool beginSketchDrag(ViewKind view, const QPointF &windowPos);
    QPointF planePoint(ViewKind view, const QPointF &windowPos) const;
    void clearHover();

    ViewportScene *m_scene;
    ViewportWidget *m_widget;
    std::unique_ptr<SelectTool> m_fallbackTool;
    Gesture m_gesture = Gesture::None;
    ViewKind m_gestureView = ViewKind::Perspective;
    Qt::MouseButton m_gestureButton = Qt::NoButton;
    QPointF m_pressPos;
    QPointF m_lastPos;
    ToolEvent m_pendingPress;
    std::unique_ptr<SketchDrag> m_sketchDrag;
    ViewKind m_cursorView = ViewKind::Perspective;
    std::optional<QPointF> m_cursorPos;
    JointId m_hoverJoint;
    QString m_hoverText;
};

} // namespace marionette
