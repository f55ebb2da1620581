#pragma once

#include "geometryentity.h"

#include "editor/application/editorstate.h"

#include <QColor>

namespace Qt3DRender {
class QParameter;
}

namespace marionette {

class ViewCamera;

/// The ground grid and the axes of one view, in model space: in the orthographic views it lies
/// in the view plane (front XY, side ZY, top XZ) and covers exactly the visible area, with a
/// spacing that adapts to the zoom (lines never closer than a few pixels, every tenth brighter);
/// in the perspective view it is the floor (y = 0) around the origin, fading out with distance.
/// Axes: X red, Y green, Z blue, through the origin.
class GridEntity : public GeometryEntity
{
    Q_OBJECT

public:
    GridEntity(ViewKind view, Qt3DCore::QNode *parent = nullptr);

    /// Rebuilds for the camera. `unit` is the model's "metre": the spacing of the brighter lines
    /// (1 m for a humanoid in metres, 100 for one in centimetres).
    void update(const ViewCamera &camera, double aspect, double viewHeightPx, double unit);

private:
    ViewKind m_view;
    Qt3DRender::QParameter *m_fade = nullptr;
};

/// The colour of an axis line (X red, Y green, Z blue), as drawn by the grid and the axis gizmo.
QColor axisColor(int axis);

/// A clip-space quad filling the viewport with a vertical gradient (top → bottom).
GeometryData backgroundQuad(const QColor &top, const QColor &bottom);

} // namespace marionette
