#include "viewportwidget.h"

#include "viewportinput.h"
#include "viewportscene.h"
#include "viewportwindow.h"

#include <QEvent>
#include <QVBoxLayout>

namespace marionette {

ViewportWidget::ViewportWidget(EditorState *state, QWidget *parent) : QWidget(parent)
{
    // The OpenGL renderer: the RHI one returns QRenderCapture images upside down, and the
    // viewport's shaders are OpenGL 3.3 core. Must be chosen before the first Qt3D window.
    if (qEnvironmentVariableIsEmpty("QT3D_RENDERER"))
        qputenv("QT3D_RENDERER", "opengl");
    m_scene = std::make_unique<ViewportScene>(state, this);
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(0);
    layout->addWidget(m_scene->container());
    connect(m_scene->window(), &ViewportWindow::filesDropped, this, &ViewportWidget::filesDropped);
    connect(m_scene.get(), &ViewportScene::textureProblems, this, &ViewportWidget::textureProblems);
    setMinimumSize(160, 120);
}

ViewportWidget::~ViewportWidget() = default;

void ViewportWidget::showQuad()
{
    m_scene->showQuad();
}

void ViewportWidget::maximiseView(ViewKind view)
{
    m_scene->maximise(view);
}

void ViewportWidget::toggleMaximised(ViewKind view)
{
    if (m_scene->isMaximised())
        m_scene->showQuad();
    else
        m_scene->maximise(view);
}

bool ViewportWidget::isMaximised() const
{
    return m_scene->isMaximised();
}

ViewKind ViewportWidget::maximisedView() const
{
    return m_scene->maximisedView();
}

ViewKind ViewportWidget::viewUnderCursor() const
{
    return m_scene->input()->viewUnderCursor();
}

void ViewportWidget::frameAll()
{
    m_scene->frameBox(m_scene->modelBounds(), std::nullopt);
}

void ViewportWidget::frameSelected()
{
    const Eigen::AlignedBox3d box = m_scene->selectionBounds();
    m_scene->frameBox(box.isEmpty() ? m_scene->modelBounds() : box, std::nullopt);
}

void ViewportWidget::frameView(ViewKind view, bool selectedOnly)
{
    Eigen::AlignedBox3d box = selectedOnly ? m_scene->selectionBounds() : Eigen::AlignedBox3d();
    if (box.isEmpty())
        box = m_scene->modelBounds();
    m_scene->frameBox(box, view);
}

void ViewportWidget::setGridVisible(bool visible)
{
    m_scene->setGridVisible(visible);
}

void ViewportWidget::setBonesVisible(bool visible)
{
    m_scene->setBonesVisible(visible);
}

void ViewportWidget::setBonesInFront(bool inFront)
{
    m_scene->setBonesInFront(inFront);
}

void ViewportWidget::setMeshVisible(bool visible)
{
    m_scene->setMeshVisible(visible);
}

bool ViewportWidget::isGridVisible() const
{
    return m_scene->isGridVisible();
}

bool ViewportWidget::areBonesVisible() const
{
    return m_scene->areBonesVisible();
}

bool ViewportWidget::isMeshVisible() const
{
    return m_scene->isMeshVisible();
}

QImage ViewportWidget::captureFrame(int timeoutMs)
{
    return m_scene->capture(timeoutMs);
}

QImage ViewportWidget::captureNextFrame(int timeoutMs, const std::function<void()> &action,
                                        const QRect &region)
{
    return m_scene->captureNext(timeoutMs, action, region);
}

QWindow *ViewportWidget::renderWindow() const
{
    return m_scene->window();
}

QRect ViewportWidget::viewRect(ViewKind view) const
{
    return m_scene->viewRect(view);
}

std::size_t ViewportWidget::oneSidedTriangleCount() const
{
    return m_scene->oneSidedTriangleCount();
}

void ViewportWidget::setOneSidedDrawing(bool allowed)
{
    m_scene->setOneSidedDrawing(allowed);
}

int ViewportWidget::texturedPartCount() const
{
    return m_scene->texturedPartCount();
}

Eigen::Vector3d ViewportWidget::viewDirection(ViewKind view) const
{
    return m_scene->camera(view).forward();
}

Eigen::Matrix4d ViewportWidget::viewProjection(ViewKind view) const
{
    return m_scene->viewProjection(view);
}

QPointF ViewportWidget::projectToWindow(ViewKind view, const Eigen::Vector3d &point) const
{
    const ToolEvent event = m_scene->input()->toolEvent(view, QPointF());
    return event.project(point) + QPointF(m_scene->viewRect(view).topLeft());
}

void ViewportWidget::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        m_scene->retranslate();
    QWidget::changeEvent(event);
}

} // namespace marionette
