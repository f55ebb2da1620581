#include "editor/application/poseactions.h"

#include <QAction>
#include <QIcon>
#include <QKeySequence>
#include <QMainWindow>
#include <QMenu>
#include <QMenuBar>
#include <QToolBar>

namespace marionette {

PoseActions::PoseActions(QMainWindow *window) : QObject(window), m_window(window)
{
    poseMode = make("actionPoseMode", "pose-mode", QKeySequence(Qt::Key_P));
    poseMode->setCheckable(true);
    respectLimits = make("actionRespectLimits", nullptr, QKeySequence(QStringLiteral("Shift+R")));
    respectLimits->setCheckable(true);
    respectLimits->setChecked(true);
    resetSelected = make("actionResetPose", "pose-reset", QKeySequence(QStringLiteral("Alt+R")));
    resetAll = make("actionResetAllPoses", nullptr, QKeySequence(QStringLiteral("Alt+Shift+R")));
    copyPose = make("actionCopyPose", nullptr, QKeySequence::Copy);
    pastePose = make("actionPastePose", nullptr, QKeySequence::Paste);
    pasteMirrored =
        make("actionPastePoseMirrored", nullptr, QKeySequence(QStringLiteral("Ctrl+Shift+V")));
    pinJoint = make("actionPinJoint", nullptr, QKeySequence(QStringLiteral("Shift+P")));
    pinJoint->setCheckable(true);
    pinFeet = make("actionPinFeet", nullptr, {});
    pinFeet->setCheckable(true);
    pinFeet->setChecked(true);
    randomPose = make("actionRandomPose", nullptr, QKeySequence(QStringLiteral("Ctrl+Shift+R")));
    romPreview = make("actionRomPreview", nullptr, {});
    romKeys = make("actionRomKeys", nullptr, {});
    reachEnvelope = make("actionReachEnvelope", nullptr, {});
    reachEnvelope->setCheckable(true);
    reachHull = make("actionReachHull", nullptr, {});
    reachHull->setCheckable(true);
    dhChain = make("actionDhChain", nullptr, QKeySequence(QStringLiteral("Ctrl+Shift+H")));
    dhClear = make("actionDhClear", nullptr, {});
    setKey = make("actionSetKey", "key-set", QKeySequence(Qt::Key_K));
    deleteKey = make("actionDeleteKey", "key-delete", QKeySequence(QStringLiteral("Alt+K")));
    playStop = make("actionPlay", "media-play", QKeySequence(QStringLiteral("Shift+Space")));
    playStop->setCheckable(true);
    nextFrame = make("actionNextFrame", nullptr, QKeySequence(Qt::Key_Period));
    previousFrame = make("actionPreviousFrame", nullptr, QKeySequence(Qt::Key_Comma));
    limitGizmo = make("actionLimitGizmo", "tool-limits", QKeySequence(QStringLiteral("Shift+L")));
    limitGizmo->setCheckable(true);
    limitGizmoAll = make("actionLimitGizmoAll", nullptr, {});
    limitGizmoAll->setCheckable(true);
}

QAction *PoseActions::make(const char *objectName, const char *icon, const QKeySequence &shortcut)
{
    auto *action = new QAction(m_window);
    action->setObjectName(QLatin1String(objectName));
    if (icon)
        action->setIcon(QIcon(QStringLiteral(":/icons/%1.svg").arg(QLatin1String(icon))));
    if (!shortcut.isEmpty())
        action->setShortcut(shortcut);
    action->setShortcutVisibleInContextMenu(true);
    m_window->addAction(action);
    m_actions << action;
    return action;
}

void PoseActions::buildMenu(QMenuBar *bar, QAction *before)
{
    poseMenu = new QMenu(bar);
    poseMenu->setObjectName(QStringLiteral("menuPose"));
    bar->insertMenu(before, poseMenu);
    poseMenu->addAction(poseMode);
    poseMenu->addSeparator();
    poseMenu->addActions({resetSelected, resetAll});
    poseMenu->addSeparator();
    poseMenu->addActions({copyPose, pastePose, pasteMirrored});
    poseMenu->addSeparator();
    poseMenu->addActions({respectLimits, pinJoint, pinFeet});
    poseMenu->addSeparator();
    poseMenu->addActions({randomPose, romPreview, romKeys, reachEnvelope, reachHull});
    poseMenu->addSeparator();
    poseMenu->addActions({dhChain, dhClear});
    poseMenu->addSeparator();
    animationMenu = poseMenu->addMenu(QIcon(QStringLiteral(":/icons/key-set.svg")), QString());
    animationMenu->setObjectName(QStringLiteral("menuAnimation"));
    animationMenu->addActions({setKey, deleteKey, playStop, previousFrame, nextFrame});
}

void PoseActions::addViewActions(QMenu *viewMenu)
{
    viewMenu->addActions({limitGizmo, limitGizmoAll});
}

void PoseActions::addToolBarActions(QToolBar *toolBar)
{
    toolBar->addAction(poseMode);
}

void PoseActions::retranslate()
{
    poseMode->setText(tr("&Pose Mode"));
    poseMode->setStatusTip(
        tr("Pose the skeleton (Rotate tool, IK) instead of editing its rest pivots; the pose "
           "stays when you leave"));
    respectLimits->setText(tr("Respect &Limits"));
    respectLimits->setStatusTip(tr("Keep posed angles within each joint's DOF limits"));
    resetSelected->setText(tr("&Reset Selected Joints"));
    resetAll->setText(tr("Reset &All Joints"));
    copyPose->setText(tr("&Copy Pose"));
    copyPose->setStatusTip(tr("Copy the pose of the selected joints (all joints when none)"));
    pastePose->setText(tr("&Paste Pose"));
    pasteMirrored->setText(tr("Paste Pose &Mirrored"));
    pasteMirrored->setStatusTip(
        tr("Paste the copied pose onto the other side (l_ and r_ swapped, mirrored across X)"));
    pinJoint->setText(tr("Pi&n Joint (IK)"));
    pinJoint->setStatusTip(tr("IK keeps the current joint where it is"));
    pinFeet->setText(tr("Pin &Feet (IK)"));
    pinFeet->setStatusTip(tr("IK keeps the ankles in place unless you drag a foot"));
    randomPose->setText(tr("Ran&dom Pose"));
    randomPose->setStatusTip(
        tr("Pose the selected joints (all when none) at random within their limits; each use "
           "takes the next seed"));
    romPreview->setText(tr("Range of Motion &Preview…"));
    romPreview->setStatusTip(tr("Play one motion of the current joint from its minimum to its "
                                "maximum and back"));
    romKeys->setText(tr("Range of Motion to &Keys…"));
    romKeys->setStatusTip(tr("Write the sweep of one motion of the current joint as keyframes"));
    reachEnvelope->setText(tr("Show Reac&h Envelope"));
    reachEnvelope->setStatusTip(tr("Draw where the current joint can reach: random poses of its "
                                   "chain within the limits"));
    reachHull->setText(tr("Reach Envelope as Voxel &Hull"));
    reachHull->setStatusTip(tr("Draw the reach envelope as the voxel hull of its samples "
                               "instead of the point cloud"));
    dhChain->setText(tr("DH C&hain from Selection"));
    dhChain->setStatusTip(tr("Show the Denavit-Hartenberg table of the chain from the first "
                             "selected joint to the last"));
    dhClear->setText(tr("Hide DH &Frames"));
    setKey->setText(tr("&Set Key"));
    setKey->setStatusTip(tr("Key the selected joints' pose at the current frame"));
    deleteKey->setText(tr("&Delete Key"));
    deleteKey->setStatusTip(tr("Remove the selected joints' keys at the current frame"));
    playStop->setText(tr("&Play"));
    playStop->setStatusTip(tr("Play the animation (stopping puts the pose back)"));
    nextFrame->setText(tr("&Next Frame"));
    previousFrame->setText(tr("P&revious Frame"));
    limitGizmo->setText(tr("&Limit Gizmo"));
    limitGizmo->setStatusTip(tr("Draw the current joint's DOF limits in the views"));
    limitGizmoAll->setText(tr("Limit Gizmos of All &Joints"));
    if (poseMenu) {
        poseMenu->setTitle(tr("P&ose"));
        animationMenu->setTitle(tr("&Keyframes"));
    }
}

} // namespace marionette
