#pragma once

#include <QList>
#include <QObject>

class QAction;
class QMainWindow;
class QMenu;
class QMenuBar;
class QToolBar;

namespace marionette {

/// The actions of posing (issue 8): pose mode, the Pose menu (pose tools, limits, IK pins, random
/// poses, range of motion, reach, DH chains, keyframes) and the limit gizmo toggles of the View
/// menu. Object names ("actionPoseMode", ...) let tests find them. MainActions owns it.
class PoseActions : public QObject
{
    Q_OBJECT

public:
    explicit PoseActions(QMainWindow *window);

    /// Adds the Pose menu to `bar` before `before` (a menu's action, or null for the end).
    void buildMenu(QMenuBar *bar, QAction *before);
    /// The View menu's limit gizmo toggles.
    void addViewActions(QMenu *viewMenu);
    /// The toolbar buttons (pose mode).
    void addToolBarActions(QToolBar *toolBar);
    void retranslate();
    QList<QAction *> allActions() const { return m_actions; }

    QAction *poseMode, *respectLimits;
    QAction *resetSelected, *resetAll, *copyPose, *pastePose, *pasteMirrored;
    QAction *pinJoint, *pinFeet;
    QAction *randomPose, *romPreview, *romKeys, *reachEnvelope, *reachHull;
    QAction *dhChain, *dhClear;
    QAction *setKey, *deleteKey, *playStop, *nextFrame, *previousFrame;
    QAction *limitGizmo, *limitGizmoAll;
    QMenu *poseMenu = nullptr;
    QMenu *animationMenu = nullptr;

private:
    QAction *make(const char *objectName, const char *icon, const QKeySequence &shortcut);

    QMainWindow *m_window;
    QList<QAction *> m_actions;
};

} // namespace marionette
