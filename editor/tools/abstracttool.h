#pragma once

#include "toolevent.h"

#include <QIcon>
#include <QKeySequence>
#include <QObject>
#include <QString>

namespace marionette {

class EditorState;

/// An interactive tool (Select, Move joint, Paint weights, Pose). The viewport forwards events;
/// a tool that drags previews the change through a DocumentPreview and ends it as one undo
/// command or a clean revert (Tiled's rule). Tools never touch Qt3D: what they draw over a view
/// (a rubber band, a brush circle) goes through EditorState::setToolOverlay().
class AbstractTool : public QObject
{
    Q_OBJECT

public:
    explicit AbstractTool(EditorState *state, QObject *parent = nullptr);

    virtual QString name() const = 0;
    virtual QIcon icon() const { return {}; }
    virtual QKeySequence shortcut() const;
    /// What the tool does, for the status bar.
    virtual QString statusText() const = 0;

    virtual void activate() {}
    virtual void deactivate() {}
    virtual void mousePressed(const ToolEvent &event) { Q_UNUSED(event); }
    virtual void mouseMoved(const ToolEvent &event) { Q_UNUSED(event); }
    virtual void mouseReleased(const ToolEvent &event) { Q_UNUSED(event); }
    /// Returns true when the tool used the key.
    virtual bool keyPressed(const ToolEvent &event)
    {
        Q_UNUSED(event);
        return false;
    }
    /// True when a left drag in the perspective view belongs to the tool (a box selection, a
    /// brush stroke) rather than orbiting the camera (Alt+left drag orbits then).
    virtual bool wantsPerspectiveDrag() const { return false; }
    /// True when a left press at `event` belongs to the tool whatever the view and modifiers
    /// (a gizmo ring or handle under the cursor, a joint to drag by IK with Alt) rather than to
    /// the view's navigation (orbiting, Alt+drag). Asked before each left press.
    virtual bool claimsPress(const ToolEvent &event) const
    {
        Q_UNUSED(event);
        return false;
    }

protected:
    EditorState *state() const { return m_state; }

private:
    EditorState *m_state;
};

} // namespace marionette
