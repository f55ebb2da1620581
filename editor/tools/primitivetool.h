#pragma once

#include "abstracttool.h"

#include <Eigen/Core>

namespace marionette {

class ModellingController;

/// Drags a primitive out in the front, side or top view: the rectangle from the press to the
/// release (in the view's plane through the 3D cursor) is the primitive's extent on screen, its
/// depth the larger of the two; the kind and parameters are the Primitives dialog's last ones
/// (Mesh > Add Primitive). One undo step; Escape cancels the rectangle.
class PrimitiveTool : public AbstractTool
{
    Q_OBJECT

public:
    PrimitiveTool(EditorState *state, ModellingController *modelling, QObject *parent = nullptr);

    QString name() const override;
    QKeySequence shortcut() const override;
    QString statusText() const override;
    void activate() override;
    void deactivate() override;
    void mousePressed(const ToolEvent &event) override;
    void mouseMoved(const ToolEvent &event) override;
    void mouseReleased(const ToolEvent &event) override;
    bool keyPressed(const ToolEvent &event) override;

private:
    void endRectangle();

    ModellingController *m_modelling;
    bool m_pressed = false;
    ToolEvent m_press;
    Eigen::Vector3d m_start = Eigen::Vector3d::Zero();
};

} // namespace marionette
