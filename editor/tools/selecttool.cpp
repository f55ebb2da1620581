#include "selecttool.h"

#include "jointpicker.h"

#include "editor/editorstate.h"
#include "model/document.h"

namespace marionette {

SelectTool::SelectTool(EditorState *state, QObject *parent) : AbstractTool(state, parent) {}

QString SelectTool::name() const
{
    return tr("Select");
}

QKeySequence SelectTool::shortcut() const
{
    return QKeySequence(Qt::Key_Q);
}

QString SelectTool::statusText() const
{
    return tr("Click a joint to select it; Ctrl+click adds or removes it; click empty space to "
              "clear the selection");
}

void SelectTool::activate()
{
    state()->setStatusMessage(statusText());
}

void SelectTool::mousePressed(const ToolEvent &event)
{
    if (event.button == Qt::LeftButton)
        clickSelect(state(), event);
}

JointId SelectTool::clickSelect(EditorState *state, const ToolEvent &event)
{
    const Document *document = state->document();
    if (!document)
        return {};
    const JointId hit = pickJoint(document->rig(), event, jointDisplayRadius(document->content()));
    const bool toggle = event.modifiers.testFlag(Qt::ControlModifier);
    if (!hit.isValid()) {
        if (!toggle)
            state->clearSelection();
        return hit;
    }
    if (toggle && state->isSelected(hit)) {
        std::vector<JointId> selection = state->selectedJoints();
        std::erase(selection, hit);
        state->setSelection(std::move(selection));
    } else {
        state->selectJoint(hit, toggle);
    }
    return hit;
}

} // namespace marionette
