#pragma once

#include "abstracttool.h"

#include <QPolygonF>

namespace marionette {

struct SelectionView;

/// Selects what the selection mode says, in any view. Joints: a click on a joint selects it
/// alone, Ctrl+click adds or removes it, a click on empty space clears the selection. Vertices
/// and faces: a click picks the nearest vertex (the face under the cursor), a drag draws a box
/// (or a lasso when EditorState::lassoSelect() is on) and selects what lies inside; Ctrl adds,
/// Ctrl+Shift removes, and back faces are skipped unless EditorState::ignoreBackFaces() is off.
/// Escape abandons a box. Selecting is not an undo step.
class SelectTool : public AbstractTool
{
    Q_OBJECT

public:
    explicit SelectTool(EditorState *state, QObject *parent = nullptr);

    QString name() const override;
    QKeySequence shortcut() const override;
    QString statusText() const override;

    void activate() override;
    void deactivate() override;
    void mousePressed(const ToolEvent &event) override;
    void mouseMoved(const ToolEvent &event) override;
    void mouseReleased(const ToolEvent &event) override;
    bool keyPressed(const ToolEvent &event) override;
    bool wantsPerspectiveDrag() const override;

    /// The selection change a click on joints makes: what SelectTool and MoveJointTool do on a
    /// press. Returns the joint under the cursor (invalid on empty space).
    static JointId clickSelect(EditorState *state, const ToolEvent &event);
    /// The selection change a click on the mesh makes in vertex or face mode.
    static void clickSelectMesh(EditorState *state, const ToolEvent &event);
    /// How a view sees the mesh for selecting (its camera, size and the back-face option).
    static SelectionView selectionView(const EditorState *state, const ToolEvent &event);

private:
    bool selectsMesh() const;
    void showBand();
    void endBand();

    bool m_pressed = false;
    bool m_banding = false;
    ToolEvent m_press;
    QPolygonF m_path;
};

} // namespace marionette
