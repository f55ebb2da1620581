#include "abstracttool.h"

#include <QKeySequence>

namespace marionette {

AbstractTool::AbstractTool(EditorState *state, QObject *parent) : QObject(parent), m_state(state) {}

QKeySequence AbstractTool::shortcut() const
{
    return {};
}

} // namespace marionette
