#pragma once

#include "editor/application/editorstate.h"

#include <QColor>
#include <QRectF>

#include <array>

class QObject;

namespace Qt3DCore {
class QEntity;
}
namespace Qt3DRender {
class QCamera;
class QClearBuffers;
class QFrameGraphNode;
class QLayer;
class QRenderCapture;
class QSubtreeEnabler;
class QViewport;
} // namespace Qt3DRender

namespace marionette {

/// Index of a view in per-view arrays (Front, Side, Top, Perspective).
inline constexpr int viewIndex(ViewKind view)
{
    return static_cast<int>(view);
}
inline constexpr int kViewCount = 4;

/// The viewport's Qt3D framegraph: one surface, four QViewports (one per view, normalised
/// rectangles), each drawing its layers in a fixed order with its own camera:
///   background (HUD camera) → reference sketches → grid → mesh → wireframe → skeleton
///   (depth cleared first in X-ray) → overlay/gizmos (depth cleared) → HUD (labels, axes).
/// Entities choose where they appear by the layers they carry: a sketch carries its view's
/// reference layer only, so it shows in that view only. A final branch takes render captures.
class QuadFrameGraph
{
public:
    /// Layers shared by all views.
    struct SharedLayers
    {
        Qt3DRender::QLayer *mesh = nullptr;
        Qt3DRender::QLayer *wireframe = nullptr;
        Qt3DRender::QLayer *skeleton = nullptr;
        Qt3DRender::QLayer *overlay = nullptr;
    };
    /// Nodes of one view.
    struct View
    {
        Qt3DRender::QViewport *viewport = nullptr;
        Qt3DRender::QCamera *camera = nullptr;    // the 3D camera (matrices set by ViewCamera)
        Qt3DRender::QCamera *hudCamera = nullptr; // pixel coordinates, origin top-left, y down
        Qt3DRender::QLayer *background = nullptr;
        Qt3DRender::QLayer *reference = nullptr;
        Qt3DRender::QLayer *grid = nullptr;
        Qt3DRender::QLayer *hud = nullptr;
        /// Drawn in the overlay pass of this view only (gizmos sized in this view's pixels).
        Qt3DRender::QLayer *overlay = nullptr;
        Qt3DRender::QClearBuffers *skeletonClear = nullptr;
        Qt3DRender::QSubtreeEnabler *enabler = nullptr;
        Qt3DRender::QSubtreeEnabler *overlayEnabler = nullptr;
    };

    /// Builds the graph for `surface`; cameras and layers are parented to `sceneRoot`.
    QuadFrameGraph(QObject *surface, Qt3DCore::QEntity *sceneRoot, const QColor &borderColor);

    Qt3DRender::QFrameGraphNode *root() const { return m_root; }
    Qt3DRender::QRenderCapture *capture() const { return m_capture; }
    const SharedLayers &layers() const { return m_layers; }
    const View &view(ViewKind kind) const { return m_views[viewIndex(kind)]; }

    /// Places a view (normalised rectangle, origin top-left) or hides it.
    void setViewRect(ViewKind kind, const QRectF &normalised, bool visible);
    /// X-ray: the skeleton is drawn after clearing depth, so it shows through the mesh.
    void setSkeletonOnTop(bool onTop);
    /// Enables the overlay/gizmo pass (depth cleared, drawn over the model) in every view.
    void setOverlayEnabled(bool enabled);

private:
    Qt3DRender::QFrameGraphNode *m_root = nullptr;
    Qt3DRender::QRenderCapture *m_capture = nullptr;
    SharedLayers m_layers;
    std::array<View, kViewCount> m_views;
};

} // namespace marionette
