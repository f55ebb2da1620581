#pragma once

#include "abstracttool.h"

namespace marionette {

class ModellingController;

/// MilkShape's Vertex tool: a click in a view puts a new vertex under the cursor, in the view's
/// plane through the 3D cursor (so in the front view it lands at the cursor's depth z), and
/// moves the 3D cursor there, so the next vertices follow at the same depth. One undo step per
/// vertex; the new vertex is selected.
class VertexTool : public AbstractTool
{
    Q_OBJECT

public:
    VertexTool(EditorState *state, ModellingController *modelling, QObject *parent = nullptr);

    QString name() const override;
    QKeySequence shortcut() const override;
    QString statusText() const override;
    void activate() override;
    void mousePressed(const ToolEvent &event) override;
    void mouseReleased(const ToolEvent &event) override;
    bool wantsPerspectiveDrag() const override { return false; }

private:
    ModellingController *m_modelling;
    bool m_pressed = false;
    QPointF m_pressPosition;
};

} // namespace marionette
