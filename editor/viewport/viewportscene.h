#pragma once

#include "quadframegraph.h"
#include "viewcamera.h"

#include "editor/application/editorstate.h"
#include "editor/tools/gizmoview.h"
#include "model/changeevent.h"
#include "model/modelling/texturecache.h"
#include "model/weights/weightheatmap.h"

#include <Eigen/Geometry>
#include <QImage>
#include <QObject>
#include <QPointer>
#include <QRect>

#include <array>
#include <functional>
#include <memory>
#include <optional>

class QTimer;
class QWidget;

namespace Qt3DCore {
class QEntity;
}

namespace marionette {

class Document;
class GeometryEntity;
class GridEntity;
class MeshEntity;
class PoseGizmos;
class ReferencePlanes;
class SelectionOverlay;
class SkeletonEntity;
class ViewHud;
class ViewportInput;
class ViewportWidget;
class ViewportWindow;

/// Everything behind ViewportWidget: the Qt3D window and its framegraph, the scene entities kept
/// in sync with the document and the editor state, the four view cameras and the layout.
/// Qt3D types stay in editor/viewport/.
class ViewportScene : public QObject
{
    Q_OBJECT

public:
    ViewportScene(EditorState *state, ViewportWidget *widget);
    ~ViewportScene() override;

    ViewportWindow *window() const { return m_window; }
    QWidget *container() const { return m_container; }
    EditorState *state() const { return m_state; }

    // Layout.
    void showQuad();
    void maximise(ViewKind view);
    bool isMaximised() const { return m_maximised.has_value(); }
    ViewKind maximisedView() const { return m_maximised.value_or(ViewKind::Perspective); }
    bool isVisible(ViewKind view) const;
    /// The view's rectangle in render-window pixels (empty when hidden).
    QRect viewRect(ViewKind view) const;
    /// The visible view containing `windowPos`, if any.
    std::optional<ViewKind> viewAt(const QPointF &windowPos) const;
    /// Recomputes the view rectangles from the window size.
    void relayout();

    // Cameras.
    const ViewCamera &camera(ViewKind view) const { return m_cameras[viewIndex(view)]; }
    ViewCamera &camera(ViewKind view) { return m_cameras[viewIndex(view)]; }
    /// Pushes a camera's state to Qt3D (and the grid and gizmo that follow it).
    void cameraChanged(ViewKind view);
    double aspect(ViewKind view) const;
    /// projection · view of a view's camera at its current size.
    Eigen::Matrix4d viewProjection(ViewKind view) const;
    /// A view's camera and size as the gizmos see it (what tools hit-test with).
    GizmoView gizmoView(ViewKind view) const;
    void frameBox(const Eigen::AlignedBox3d &box, std::optional<ViewKind> view);
    /// Model bounds: posed mesh and joints (a default humanoid-sized box when empty).
    Eigen::AlignedBox3d modelBounds() const;
    /// Bounds of the selected joints (empty box without a selection).
    Eigen::AlignedBox3d selectionBounds() const;

    /// Called on every camera move by the mouse: big meshes draw coarse until the camera has
    /// been still for a moment (then one full-quality frame).
    void noteNavigation();

    // Display options.
    void setGridVisible(bool visible);
    void setBonesVisible(bool visible);
    /// Skeleton drawn over the mesh in solid shading too (a rigger needs to see the joints).
    void setBonesInFront(bool inFront);
    void setMeshVisible(bool visible);
    bool isGridVisible() const { return m_gridVisible; }
    bool areBonesVisible() const { return m_bonesVisible; }
    bool isMeshVisible() const { return m_meshVisible; }
    /// Radius of the drawn joint spheres (model units).
    double jointRadius() const { return m_jointRadius; }
    /// Shows a joint's name next to it in `view` (an invalid id hides it).
    void setHoverLabel(ViewKind view, const QString &text, const QPointF &pixel);

    /// Re-reads the translated view titles.
    void retranslate();
    /// Renders frames until one equals the one before (every shader, texture and buffer in
    /// use has arrived) and returns it (RGB32), or a null image after `timeoutMs`.
    QImage capture(int timeoutMs);
    /// The next frame Qt3D draws, as it is (for timing); `action` runs once the capture is
    /// asked for, and only `region` is read back when it is given (ViewportWidget::
    /// captureNextFrame).
    QImage captureNext(int timeoutMs, const std::function<void()> &action = {},
                       const QRect &region = {});
    ViewportInput *input() const { return m_input.get(); }
    /// Parts the textured mode draws (0 outside it): for tests.
    int texturedPartCount() const;
    std::size_t oneSidedTriangleCount() const;
    void setOneSidedDrawing(bool allowed);

Q_SIGNALS:
    /// Textures that could not be found or decoded, each reported once (naming the file).
    void textureProblems(const QStringList &messages);

private:
    void setDocument(Document *document);
    void documentChanged(const ChangeEvent &event);
    void meshChanged(const ChangeEvent &event);
    void updateSelectionOverlay();
    /// Recolours the mesh for the weight display: everything, or just `vertices`.
    void updateWeightColors(std::span<const int> vertices = {}, bool all = true);
    void updateToolOverlay();
    void updateSkeleton();
    /// Rebuilds the posing gizmos of every view (or of `view` after its camera moved).
    void updateGizmos();
    void updateGizmos(ViewKind view);
    void updateModelSize();
    void updateShading();
    /// The textured mode's UVs, textures and per-group draws (only while it is on; marked
    /// stale otherwise and built when it is switched on).
    void updateSurface();
    void reportSolidFallback();
    void updateViewDecorations(ViewKind view);
    /// Puts the 3D cursor's mark where it shows in `view`.
    void updateCursorMark(ViewKind view);

    EditorState *m_state;
    QPointer<Document> m_document;
    ViewportWindow *m_window;
    QWidget *m_container;
    Qt3DCore::QEntity *m_root;
    std::unique_ptr<QuadFrameGraph> m_frameGraph;
    MeshEntity *m_mesh;
    SkeletonEntity *m_skeleton;
    ReferencePlanes *m_references;
    SelectionOverlay *m_selection;
    PoseGizmos *m_gizmos = nullptr;
    WeightHeatMap m_heatMap;
    JointId m_heatJoint;
    std::array<GridEntity *, kViewCount> m_grids{};
    std::array<GeometryEntity *, kViewCount> m_backgrounds{};
    std::array<ViewHud *, kViewCount> m_huds{};
    std::array<ViewCamera, kViewCount> m_cameras;
    std::array<QRect, kViewCount> m_rects;
    std::optional<ViewKind> m_maximised;
    std::unique_ptr<ViewportInput> m_input;
    QMetaObject::Connection m_documentConnection;
    QTimer *m_navigationTimer;

    TextureCache m_textures;
    bool m_surfaceStale = true;
    bool m_gridVisible = true;
    bool m_bonesVisible = true;
    bool m_bonesInFront = true;
    bool m_meshVisible = true;
    double m_jointRadius = 0.027;
    double m_gridUnit = 1.0;
};

} // namespace marionette
