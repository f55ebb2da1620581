#include "viewportwindow.h"

#include <Qt3DCore/QAspectEngine>
#include <Qt3DCore/QCoreAspect>
#include <Qt3DCore/QCoreSettings>
#include <Qt3DCore/QEntity>
#include <Qt3DExtras/Qt3DWindow>
#include <Qt3DInput/QInputAspect>
#include <Qt3DInput/QInputSettings>
#include <Qt3DLogic/QLogicAspect>
#include <Qt3DRender/QRenderAspect>
#include <Qt3DRender/QRenderSettings>

#include <QDropEvent>
#include <QMimeData>
#include <QTimer>
#include <QUrl>

#include <QKeyEvent>
#include <QMouseEvent>
#include <QWheelEvent>

namespace marionette {

namespace {

/// Milliseconds from one frame to the next while nothing asks for one sooner: Qt3D finishes
/// uploads, shader builds and captures over a few frames, so the engine keeps ticking (as
/// Qt3DWindow's automatic mode does); with nothing changed a frame does no rendering.
constexpr int kTickMs = 16;

} // namespace

ViewportWindow::ViewportWindow(int samples)
    : m_engine(new Qt3DCore::QAspectEngine), m_root(new Qt3DCore::QEntity),
      m_renderSettings(new Qt3DRender::QRenderSettings(m_root)),
      m_inputSettings(new Qt3DInput::QInputSettings(m_root)),
      m_coreSettings(new Qt3DCore::QCoreSettings(m_root))
{
    // Qt3DExtras' surface setup (OpenGL 3.3+ core, depth and stencil), then our sample count:
    // the render aspect builds its context from the default format, so both are set.
    Qt3DExtras::setupWindowSurface(this, Qt3DRender::API::OpenGL);
    QSurfaceFormat surface = format();
    surface.setSamples(samples);
    setFormat(surface);
    QSurfaceFormat::setDefaultFormat(surface);

    m_engine->registerAspect(new Qt3DCore::QCoreAspect);
    m_engine->registerAspect(new Qt3DRender::QRenderAspect);
    m_engine->registerAspect(new Qt3DInput::QInputAspect);
    m_engine->registerAspect(new Qt3DLogic::QLogicAspect);
    m_engine->setRunMode(Qt3DCore::QAspectEngine::Manual);
    m_inputSettings->setEventSource(this);
    // No bounding volumes: the views hit-test with their own code (Qt3D's picking is
    // deprecated) and draw without frustum culling, so nothing reads them, and computing them
    // re-read every changed position buffer (a pass over all vertices per edit).
    m_coreSettings->setBoundingVolumesEnabled(false);

    m_heartbeat = new QTimer(this);
    m_heartbeat->setSingleShot(true);
    m_heartbeat->setInterval(kTickMs);
    connect(m_heartbeat, &QTimer::timeout, this, &ViewportWindow::processFrame);
    m_heartbeat->start();
}

ViewportWindow::~ViewportWindow()
{
    // The engine first: its renderer still holds this window's surface. Once shown, the engine
    // owns the root (a shared pointer) and deletes it.
    delete m_engine;
    if (!m_initialised)
        delete m_root;
}

void ViewportWindow::setRootEntity(Qt3DCore::QEntity *root)
{
    root->setParent(m_root);
}

void ViewportWindow::setActiveFrameGraph(Qt3DRender::QFrameGraphNode *frameGraph)
{
    m_renderSettings->setActiveFrameGraph(frameGraph);
}

void ViewportWindow::requestFrame()
{
    if (m_framePending)
        return;
    m_framePending = true;
    // Queued: the rest of the change (the other signals of one edit) lands in the same frame.
    QMetaObject::invokeMethod(this, &ViewportWindow::processFrame, Qt::QueuedConnection);
}

void ViewportWindow::holdFrames(bool hold)
{
    m_held = hold;
    if (!hold)
        requestFrame();
}

void ViewportWindow::processFrame()
{
    if (m_held) {
        m_framePending = false;
        return;
    }
    m_framePending = false;
    if (m_initialised)
        m_engine->processFrame();
    // The next heartbeat a whole interval after this frame: a frame that was asked for
    // does not pay for a tick right behind it.
    m_heartbeat->start();
}

void ViewportWindow::showEvent(QShowEvent *event)
{
    if (!m_initialised) {
        m_root->addComponent(m_renderSettings);
        m_root->addComponent(m_inputSettings);
        m_root->addComponent(m_coreSettings);
        m_engine->setRootEntity(Qt3DCore::QEntityPtr(m_root));
        m_initialised = true;
    }
    QWindow::showEvent(event);
}

void ViewportWindow::exposeEvent(QExposeEvent *event)
{
    QWindow::exposeEvent(event);
    requestFrame();
}

void ViewportWindow::mousePressEvent(QMouseEvent *event)
{
    if (m_handler)
        m_handler->mousePressed(event);
    requestFrame();
}

void ViewportWindow::mouseMoveEvent(QMouseEvent *event)
{
    if (m_handler)
        m_handler->mouseMoved(event);
    requestFrame();
}

void ViewportWindow::mouseReleaseEvent(QMouseEvent *event)
{
    if (m_handler)
        m_handler->mouseReleased(event);
    requestFrame();
}

void ViewportWindow::mouseDoubleClickEvent(QMouseEvent *event)
{
    if (m_handler)
        m_handler->mouseDoubleClicked(event);
    requestFrame();
}

void ViewportWindow::wheelEvent(QWheelEvent *event)
{
    if (m_handler)
        m_handler->wheelTurned(event);
    requestFrame();
}

void ViewportWindow::keyPressEvent(QKeyEvent *event)
{
    if (m_handler && m_handler->keyPressed(event)) {
        requestFrame();
        return;
    }
    QWindow::keyPressEvent(event);
}

void ViewportWindow::keyReleaseEvent(QKeyEvent *event)
{
    if (m_handler)
        m_handler->keyReleased(event);
    requestFrame();
    QWindow::keyReleaseEvent(event);
}

void ViewportWindow::resizeEvent(QResizeEvent *event)
{
    QWindow::resizeEvent(event);
    requestFrame();
    if (m_handler)
        m_handler->resized();
}

void ViewportWindow::focusOutEvent(QFocusEvent *event)
{
    QWindow::focusOutEvent(event);
    if (m_handler)
        m_handler->focusLost();
}

namespace {

QStringList localFiles(const QMimeData *mime)
{
    QStringList paths;
    if (mime && mime->hasUrls()) {
        for (const QUrl &url : mime->urls()) {
            if (url.isLocalFile())
                paths << url.toLocalFile();
        }
    }
    return paths;
}

} // namespace

bool ViewportWindow::event(QEvent *event)
{
    switch (event->type()) {
    case QEvent::DragEnter:
    case QEvent::DragMove: {
        auto *drag = static_cast<QDragMoveEvent *>(event);
        if (!localFiles(drag->mimeData()).isEmpty())
            drag->acceptProposedAction();
        return true;
    }
    case QEvent::Drop: {
        auto *drop = static_cast<QDropEvent *>(event);
        const QStringList paths = localFiles(drop->mimeData());
        if (!paths.isEmpty()) {
            drop->acceptProposedAction();
            Q_EMIT filesDropped(paths);
        }
        return true;
    }
    default:
        break;
    }
    if (event->type() == QEvent::Leave && m_handler)
        m_handler->left();
    return QWindow::event(event);
}

} // namespace marionette
