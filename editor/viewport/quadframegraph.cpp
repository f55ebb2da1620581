#include "quadframegraph.h"

#include <Qt3DCore/QEntity>
#include <Qt3DRender/QCamera>
#include <Qt3DRender/QCameraSelector>
#include <Qt3DRender/QClearBuffers>
#include <Qt3DRender/QLayer>
#include <Qt3DRender/QLayerFilter>
#include <Qt3DRender/QNoDraw>
#include <Qt3DRender/QRenderCapture>
#include <Qt3DRender/QRenderSurfaceSelector>
#include <Qt3DRender/QSubtreeEnabler>
#include <Qt3DRender/QViewport>

namespace marionette {

using namespace Qt3DRender;

namespace {

QLayer *layer(Qt3DCore::QEntity *owner)
{
    auto *l = new QLayer(owner);
    l->setRecursive(true);
    return l;
}

QLayerFilter *filter(QFrameGraphNode *parent, QLayer *accepted)
{
    auto *f = new QLayerFilter(parent);
    f->addLayer(accepted);
    return f;
}

} // namespace

QuadFrameGraph::QuadFrameGraph(QObject *surface, Qt3DCore::QEntity *sceneRoot,
                               const QColor &borderColor)
{
    auto *selector = new QRenderSurfaceSelector;
    selector->setSurface(surface);
    m_root = selector;

    // The whole surface once: the colour between the views, and depth for all of them.
    auto *full = new QViewport(selector);
    full->setNormalizedRect(QRectF(0, 0, 1, 1));
    auto *clear = new QClearBuffers(full);
    clear->setBuffers(QClearBuffers::ColorDepthStencilBuffer);
    clear->setClearColor(borderColor);
    new QNoDraw(clear);

    m_layers.mesh = layer(sceneRoot);
    m_layers.wireframe = layer(sceneRoot);
    m_layers.skeleton = layer(sceneRoot);
    m_layers.overlay = layer(sceneRoot);

    for (int i = 0; i < kViewCount; ++i) {
        View &v = m_views[i];
        v.camera = new QCamera(sceneRoot);
        v.hudCamera = new QCamera(sceneRoot);
        v.background = layer(sceneRoot);
        v.reference = layer(sceneRoot);
        v.grid = layer(sceneRoot);
        v.hud = layer(sceneRoot);
        v.overlay = layer(sceneRoot);

        // A disabled QFrameGraphNode only skips itself; a QSubtreeEnabler hides the whole view.
        v.enabler = new QSubtreeEnabler(selector);
        v.viewport = new QViewport(v.enabler);
        // Behind everything: the background gradient, in clip space.
        auto *backgroundCamera = new QCameraSelector(v.viewport);
        backgroundCamera->setCamera(v.hudCamera);
        filter(backgroundCamera, v.background);

        auto *scene = new QCameraSelector(v.viewport);
        scene->setCamera(v.camera);
        filter(scene, v.reference);
        filter(scene, v.grid);
        filter(scene, m_layers.mesh);
        filter(scene, m_layers.wireframe);
        v.skeletonClear = new QClearBuffers(scene);
        v.skeletonClear->setBuffers(QClearBuffers::None);
        filter(v.skeletonClear, m_layers.skeleton);
        v.overlayEnabler = new QSubtreeEnabler(scene);
        v.overlayEnabler->setEnabled(false);
        auto *overlayClear = new QClearBuffers(v.overlayEnabler);
        overlayClear->setBuffers(QClearBuffers::DepthBuffer);
        // Any entity carrying the shared overlay layer or this view's own.
        filter(overlayClear, m_layers.overlay)->addLayer(v.overlay);

        auto *hud = new QCameraSelector(v.viewport);
        hud->setCamera(v.hudCamera);
        filter(hud, v.hud);
    }

    // Last: a leaf that only reads the finished frame back (the first leaf under a
    // QRenderCapture with a pending request takes it, so it must see everything drawn).
    auto *captureViewport = new QViewport(selector);
    captureViewport->setNormalizedRect(QRectF(0, 0, 1, 1));
    m_capture = new QRenderCapture(captureViewport);
    new QNoDraw(m_capture);
}

void QuadFrameGraph::setViewRect(ViewKind kind, const QRectF &normalised, bool visible)
{
    View &v = m_views[viewIndex(kind)];
    v.viewport->setNormalizedRect(normalised);
    v.enabler->setEnabled(visible);
}

void QuadFrameGraph::setSkeletonOnTop(bool onTop)
{
    for (View &v : m_views)
        v.skeletonClear->setBuffers(onTop ? QClearBuffers::DepthBuffer : QClearBuffers::None);
}

void QuadFrameGraph::setOverlayEnabled(bool enabled)
{
    for (View &v : m_views)
        v.overlayEnabler->setEnabled(enabled);
}

} // namespace marionette
