#pragma once

#include "abstracttool.h"

namespace marionette {

/// Selects joints by clicking in any view: a click on a joint selects it alone, Ctrl+click adds
/// it to the selection or removes it, a click on empty space clears the selection.
class SelectTool : public AbstractTool
{
    Q_OBJECT

public:
    explicit SelectTool(EditorState *state, QObject *parent = nullptr);

    QString name() const override;
    QKeySequence shortcut() const override;
    QString statusText() const override;

    void activate() override;
    void mousePressed(const ToolEvent &event) override;

    /// The selection change a click makes: what SelectTool and MoveJointTool do on a press.
    /// Returns the joint under the cursor (invalid on empty space).
    static JointId clickSelect(EditorState *state, const ToolEvent &event);
};

} // namespace marionette
