#pragma once

#include "abstracttool.h"

#include <vector>

namespace marionette {

class ModellingController;

/// MilkShape's Face tool: click three vertices, one after the other, to make a triangle on
/// them, wound so that it faces the view it was made in. The picked vertices show selected;
/// Escape starts over. A pick on a vertex already picked, or three vertices that make no
/// triangle, is refused with the reason in the status bar.
class FaceTool : public AbstractTool
{
    Q_OBJECT

public:
    FaceTool(EditorState *state, ModellingController *modelling, QObject *parent = nullptr);

    QString name() const override;
    QKeySequence shortcut() const override;
    QString statusText() const override;
    void activate() override;
    void deactivate() override;
    void mouseReleased(const ToolEvent &event) override;
    bool keyPressed(const ToolEvent &event) override;

    /// The vertices picked so far (0 to 2).
    const std::vector<int> &picked() const { return m_picked; }

private:
    ModellingController *m_modelling;
    std::vector<int> m_picked;
};

} // namespace marionette
