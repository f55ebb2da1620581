#pragma once

#include <Qt3DExtras/Qt3DWindow>

class QKeyEvent;
class QMouseEvent;
class QWheelEvent;

namespace marionette {

/// Receives the render window's input (the embedded QWindow gets the events, not its container
/// widget). ViewportInput implements it.
class ViewportInputHandler
{
public:
    virtual ~ViewportInputHandler() = default;
    virtual void mousePressed(QMouseEvent *event) = 0;
    virtual void mouseMoved(QMouseEvent *event) = 0;
    virtual void mouseReleased(QMouseEvent *event) = 0;
    virtual void mouseDoubleClicked(QMouseEvent *event) = 0;
    virtual void wheelTurned(QWheelEvent *event) = 0;
    /// True when the key was used.
    virtual bool keyPressed(QKeyEvent *event) = 0;
    virtual void keyReleased(QKeyEvent *event) = 0;
    virtual void left() = 0;
    virtual void resized() = 0;
    /// The window lost the keyboard focus (a dialog opened, another window was activated).
    virtual void focusLost() = 0;
};

/// The Qt3D window of the viewport (OpenGL 3.3+ core, on-demand rendering), forwarding input to
/// a ViewportInputHandler.
class ViewportWindow : public Qt3DExtras::Qt3DWindow
{
    Q_OBJECT

public:
    ViewportWindow();
    void setInputHandler(ViewportInputHandler *handler) { m_handler = handler; }

Q_SIGNALS:
    /// Local files dropped on the 3D views (drops land on this window, not on the widgets
    /// around it, so the window must take them).
    void filesDropped(const QStringList &paths);

protected:
    void mousePressEvent(QMouseEvent *event) override;
    void mouseMoveEvent(QMouseEvent *event) override;
    void mouseReleaseEvent(QMouseEvent *event) override;
    void mouseDoubleClickEvent(QMouseEvent *event) override;
    void wheelEvent(QWheelEvent *event) override;
    void keyPressEvent(QKeyEvent *event) override;
    void keyReleaseEvent(QKeyEvent *event) override;
    void resizeEvent(QResizeEvent *event) override;
    void focusOutEvent(QFocusEvent *event) override;
    bool event(QEvent *event) override;

private:
    ViewportInputHandler *m_handler = nullptr;
};

} // namespace marionette
