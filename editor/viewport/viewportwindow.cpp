#include "viewportwindow.h"

#include <QDropEvent>
#include <QMimeData>
#include <QUrl>

#include <QKeyEvent>
#include <QMouseEvent>
#include <QWheelEvent>

namespace marionette {

ViewportWindow::ViewportWindow() : Qt3DExtras::Qt3DWindow(nullptr, Qt3DRender::API::OpenGL) {}

void ViewportWindow::mousePressEvent(QMouseEvent *event)
{
    if (m_handler)
        m_handler->mousePressed(event);
}

void ViewportWindow::mouseMoveEvent(QMouseEvent *event)
{
    if (m_handler)
        m_handler->mouseMoved(event);
}

void ViewportWindow::mouseReleaseEvent(QMouseEvent *event)
{
    if (m_handler)
        m_handler->mouseReleased(event);
}

void ViewportWindow::mouseDoubleClickEvent(QMouseEvent *event)
{
    if (m_handler)
        m_handler->mouseDoubleClicked(event);
}

void ViewportWindow::wheelEvent(QWheelEvent *event)
{
    if (m_handler)
        m_handler->wheelTurned(event);
}

void ViewportWindow::keyPressEvent(QKeyEvent *event)
{
    if (m_handler && m_handler->keyPressed(event))
        return;
    Qt3DExtras::Qt3DWindow::keyPressEvent(event);
}

void ViewportWindow::keyReleaseEvent(QKeyEvent *event)
{
    if (m_handler)
        m_handler->keyReleased(event);
    Qt3DExtras::Qt3DWindow::keyReleaseEvent(event);
}

void ViewportWindow::resizeEvent(QResizeEvent *event)
{
    Qt3DExtras::Qt3DWindow::resizeEvent(event);
    if (m_handler)
        m_handler->resized();
}

void ViewportWindow::focusOutEvent(QFocusEvent *event)
{
    Qt3DExtras::Qt3DWindow::focusOutEvent(event);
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
    return Qt3DExtras::Qt3DWindow::event(event);
}

} // namespace marionette
