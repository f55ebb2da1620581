#include "viewportwindow.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QWheelEvent>

namespace marionette {

ViewportWindow::ViewportWindow() : Qt3DExtras::Qt3DWindow(nullptr, Qt3DRender::API::OpenGL)
{
}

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

bool ViewportWindow::event(QEvent *event)
{
    if (event->type() == QEvent::Leave && m_handler)
        m_handler->left();
    return Qt3DExtras::Qt3DWindow::event(event);
}

} // namespace marionette
