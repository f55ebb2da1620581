#pragma once

#include <QWindow>

class QKeyEvent;
class QTimer;
class QMouseEvent;
class QWheelEvent;

namespace Qt3DCore {
class QAspectEngine;
class QCoreSettings;
class QEntity;
} // namespace Qt3DCore

namespace Qt3DRender {
class QFrameGraphNode;
class QRenderSettings;
} // namespace Qt3DRender

namespace Qt3DInput {
class QInputSettings;
}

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
///
/// It owns its Qt3D aspect engine instead of deriving from Qt3DExtras::Qt3DWindow, for two
/// things Qt3DWindow does not let a caller choose:
/// - Multisampling. Qt3DWindow always asks for 4 samples; on a software renderer (llvmpipe, the
///   usual OpenGL of virtual machines and remote desktops) that makes every frame of a
///   65k-triangle rig about 2.5 times slower. See viewportantialiasing.h.
/// - When frames happen. In Qt3D's automatic mode a frame starts on the engine's own tick, so a
///   change waits for it and a frame capture arrives one frame later again. Here the engine runs
///   in manual mode: input (and requestFrame()) starts a frame as soon as the event loop is
///   free, and a heartbeat 16 ms after the last frame covers every other change and Qt3D's own
///   unfinished work (uploads, textures, captures). Idle, a frame draws nothing (on-demand
///   policy); the editor then uses under 1 % of a core.
class ViewportWindow : public QWindow
{
    Q_OBJECT

public:
    /// `samples`: multisamples per pixel of the window's surface (0 = none).
    explicit ViewportWindow(int samples);
    ~ViewportWindow() override;

    void setInputHandler(ViewportInputHandler *handler) { m_handler = handler; }

    /// The scene: parented to the window's own root, which carries the render and input
    /// settings. Set once, before the window is shown.
    void setRootEntity(Qt3DCore::QEntity *root);
    void setActiveFrameGraph(Qt3DRender::QFrameGraphNode *frameGraph);
    Qt3DRender::QRenderSettings *renderSettings() const { return m_renderSettings; }

    /// Asks for a frame soon (queued, so the rest of the current change lands in it). Input
    /// events ask for one themselves; other changes are drawn by the next heartbeat at the
    /// latest.
    void requestFrame();
    /// While held, no frame starts (requests wait for the release): a test or benchmark that
    /// runs an action and wants the first frame after all of it, not one in the middle.
    void holdFrames(bool hold);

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
    void showEvent(QShowEvent *event) override;
    void exposeEvent(QExposeEvent *event) override;

private:
    void processFrame();

    ViewportInputHandler *m_handler = nullptr;
    Qt3DCore::QAspectEngine *m_engine = nullptr;
    Qt3DCore::QEntity *m_root = nullptr;
    Qt3DRender::QRenderSettings *m_renderSettings = nullptr;
    Qt3DInput::QInputSettings *m_inputSettings = nullptr;
    Qt3DCore::QCoreSettings *m_coreSettings = nullptr;
    QTimer *m_heartbeat = nullptr;
    bool m_initialised = false;
    bool m_framePending = false;
    bool m_held = false;
};

} // namespace marionette
