#pragma once

#include "quadframegraph.h"

#include "editor/application/editorstate.h"
#include "editor/tools/gizmoview.h"

#include <Qt3DCore/QEntity>

#include <array>

namespace Qt3DRender {
class QLayer;
}

namespace marionette {

class GeometryEntity;
struct GeometryData;

/// The posing gizmos as the views draw them, in the overlay pass (over the mesh, depth cleared):
/// the rotate gizmo of the current joint (RotateGizmo: X/Y/Z rings in red, green, blue, the
/// trackball ring in grey, the hovered or dragged ring in yellow, the back halves dimmed), the
/// limit gizmos (LimitGizmo: arcs, handles, needles, the swing cap; the pose's needle neutral
/// inside the limits, yellow at a limit, red beyond), the DH frames (axis triads joined by the
/// chain) and the reach envelope (a point cloud). Lines are ribbons of a fixed width in pixels,
/// so each view has its own geometry, rebuilt from EditorState and the document when either
/// changes or that view's camera moves.
class PoseGizmos : public Qt3DCore::QEntity
{
    Q_OBJECT

public:
    /// `viewLayers`: each view's own overlay layer; `sharedLayer`: the overlay layer every view
    /// draws (the point cloud).
    PoseGizmos(const std::array<Qt3DRender::QLayer *, kViewCount> &viewLayers,
               Qt3DRender::QLayer *sharedLayer, Qt3DCore::QNode *parent = nullptr);

    /// Rebuilds the gizmos of `view` as seen through `camera`.
    void update(const EditorState &state, ViewKind view, const GizmoView &camera);
    /// Rebuilds the reach envelope's point cloud or voxel hull.
    void updateReachCloud(const EditorState &state);
    /// True when something is drawn (the overlay pass may be skipped otherwise).
    bool hasContent() const;

private:
    std::array<GeometryEntity *, kViewCount> m_views{};
    std::array<bool, kViewCount> m_viewHasContent{};
    GeometryEntity *m_cloud;
    GeometryEntity *m_hull;
    bool m_cloudHasContent = false;
};

} // namespace marionette
