#pragma once

#include "editor/application/editorstate.h"

#include <Eigen/Core>
#include <QImage>
#include <QPointF>
#include <QRect>
#include <QWidget>

#include <functional>
#include <memory>

class QWindow;

namespace marionette {

class ViewportScene;

/// The 3D views: a quad layout (front, side = right profile, top orthographic + perspective) drawn
/// by one Qt3D window with four viewports, any of which can be maximised. Shows the document's
/// skinned mesh, skeleton, reference sketches, grid and axes; forwards mouse and keys to the
/// active tool with a model-space ray; camera navigation per view. All Qt3D types stay behind
/// this class (editor/viewport/ only).
///
/// Mouse: wheel zooms (towards the cursor in the orthographic views); middle or right drag pans;
/// in the perspective view left drag orbits (a click still goes to the tool), Shift+left drag
/// pans, Alt+left drag orbits; in the orthographic views Alt+left drag pans and left goes to the
/// tool. Keys (when the views have focus): Space maximises the view under the cursor or restores
/// the quad, A frames the model and F the selection in the view under the cursor, Shift+A and
/// Shift+F in every view. The active tool sees keys first (Escape cancels a drag).
class ViewportWidget : public QWidget
{
    Q_OBJECT

public:
    explicit ViewportWidget(EditorState *state, QWidget *parent = nullptr);
    ~ViewportWidget() override;

    /// Shows all four views.
    void showQuad();
    /// Shows one view filling the widget.
    void maximiseView(ViewKind view);
    /// Maximises the view under the cursor / restores the quad (the Space-bar toggle).
    void toggleMaximised(ViewKind view);
    bool isMaximised() const;
    ViewKind maximisedView() const;
    /// The view the mouse is (or was last) over; Perspective before the mouse ever entered.
    ViewKind viewUnderCursor() const;

    /// Frames the whole model (all views, or just `view`).
    void frameAll();
    void frameSelected();
    /// Frames the model (or, with `selectedOnly`, the selected joints) in one view only.
    void frameView(ViewKind view, bool selectedOnly = false);
    void setGridVisible(bool visible);
    void setBonesVisible(bool visible);
    /// Draws the skeleton over the mesh in every shading mode (X-ray and wireframe always do).
    void setBonesInFront(bool inFront);
    /// Shows or hides the mesh (the skeleton, grid and sketches stay).
    void setMeshVisible(bool visible);
    bool isGridVisible() const;
    bool areBonesVisible() const;
    bool isMeshVisible() const;

    /// Renders a frame of the current state and returns it (the whole quad or the maximised
    /// view), waiting up to `timeoutMs` for Qt3D; a null image on timeout. Renders until two
    /// frames in a row agree, so what was just changed (a new shader, texture or mesh) is in it.
    QImage captureFrame(int timeoutMs = 10000);
    /// Just the next frame Qt3D draws, even if it still lacks something Qt3D is preparing: for
    /// timing frames (one frame per call). With `action` (a mouse move, say), the capture is
    /// asked for first and the action runs next, so the frame returned is the first one that
    /// shows what the action did, not one drawn after it. With a `region` (window pixels), only
    /// that part is read back: a benchmark's proof that the frame is drawn, without the cost of
    /// copying the whole window out of the renderer.
    QImage captureNextFrame(int timeoutMs = 10000, const std::function<void()> &action = {},
                            const QRect &region = {});

    /// The window Qt3D draws into (tests send mouse events to it) and a view's rectangle in it.
    QWindow *renderWindow() const;
    QRect viewRect(ViewKind view) const;
    /// projection · view of a view's camera (model space → clip space) at its current size.
    Eigen::Matrix4d viewProjection(ViewKind view) const;
    /// Draws of the textured shading mode (one per visible group; 0 in other modes).
    int texturedPartCount() const;
    /// Above this many triangles the textured mode draws solid (and says so through
    /// textureProblems): its per-corner buffers would take three times the memory.
    static constexpr std::size_t kTexturedTriangleLimit = 400000;
    /// Triangles the solid modes draw with one side culled (the mesh's closed parts): for tests.
    std::size_t oneSidedTriangleCount() const;
    /// Off: the mesh draws every triangle two-sided (tests compare the pictures).
    void setOneSidedDrawing(bool allowed);
    /// The unit direction a view's camera looks along (model space).
    Eigen::Vector3d viewDirection(ViewKind view) const;
    /// Where a model-space point appears in the render window (pixels, origin top-left).
    QPointF projectToWindow(ViewKind view, const Eigen::Vector3d &point) const;

Q_SIGNALS:
    /// The text to show about what is under the cursor (joint name, coordinates).
    void hoverTextChanged(const QString &text);
    /// Textures that could not be found or read (each reported once, naming the file).
    void textureProblems(const QStringList &messages);
    /// Local files were dropped on the 3D views.
    void filesDropped(const QStringList &paths);

protected:
    void changeEvent(QEvent *event) override;

private:
    std::unique_ptr<ViewportScene> m_scene;
};

} // namespace marionette
