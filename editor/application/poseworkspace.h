#pragma once

#include <QObject>

#include <functional>

class QDockWidget;
class QMainWindow;
class QWidget;

namespace marionette {

class AbstractTool;
class AnimationController;
class DhPanel;
class EditorState;
class LimitsTool;
class MainActions;
class PoseController;
class PoseTool;
class TimelinePanel;
class UserPrompts;

/// Posing in the main window (issue 8), kept together: the pose and keyframe controllers, the
/// Rotate and Limits tools, the timeline and DH chain panels, and what connects the Pose menu
/// and the tool actions to them. MainWindow owns one and keeps only pose mode's effect on its
/// own widgets (the mode label, the Move tool).
class PoseWorkspace : public QObject
{
    Q_OBJECT

public:
    PoseWorkspace(EditorState *state, UserPrompts *prompts, QMainWindow *window);

    PoseController *controller() const { return m_pose; }
    AnimationController *animation() const { return m_animation; }
    AbstractTool *rotateTool() const;
    AbstractTool *limitsTool() const;
    TimelinePanel *timeline() const { return m_timeline; }
    DhPanel *dhPanel() const { return m_dhPanel; }
    QDockWidget *timelineDock() const { return m_timelineDock; }
    QDockWidget *dhDock() const { return m_dhDock; }

    /// Creates the panels in docks made by `makeDock` (the window's dock style); the window
    /// places the docks.
    void createPanels(MainActions *actions,
                      const std::function<QDockWidget *(QWidget *, const char *)> &makeDock);
    /// Connects the Pose menu and the Rotate and Limits tool actions; `activate` switches tools.
    void connectActions(MainActions *actions, const std::function<void(AbstractTool *)> &activate);
    /// Texts that come from the tools, and the docks' titles.
    void retranslate(MainActions *actions);

Q_SIGNALS:
    /// A line for the status bar.
    void message(const QString &text);

private:
    EditorState *m_state;
    QMainWindow *m_window;
    PoseController *m_pose;
    AnimationController *m_animation;
    PoseTool *m_rotateTool;
    LimitsTool *m_limitsTool;
    TimelinePanel *m_timeline = nullptr;
    DhPanel *m_dhPanel = nullptr;
    QDockWidget *m_timelineDock = nullptr;
    QDockWidget *m_dhDock = nullptr;
};

} // namespace marionette
