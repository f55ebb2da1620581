#include "editor/application/poseworkspace.h"

#include "editor/application/animationcontroller.h"
#include "editor/application/editorstate.h"
#include "editor/application/mainactions.h"
#include "editor/application/poseactions.h"
#include "editor/application/posecontroller.h"
#include "editor/panels/dhpanel.h"
#include "editor/panels/timelinepanel.h"
#include "editor/tools/limitstool.h"
#include "editor/tools/posetool.h"

#include <QAction>
#include <QDockWidget>
#include <QMainWindow>

namespace marionette {

PoseWorkspace::PoseWorkspace(EditorState *state, UserPrompts *prompts, QMainWindow *window)
    : QObject(window), m_state(state), m_window(window),
      m_pose(new PoseController(state, prompts, this)),
      m_animation(new AnimationController(state, this)), m_rotateTool(new PoseTool(state, this)),
      m_limitsTool(new LimitsTool(state, this))
{
    connect(m_pose, &PoseController::message, this, &PoseWorkspace::message);
    connect(m_animation, &AnimationController::message, this, &PoseWorkspace::message);
}

AbstractTool *PoseWorkspace::rotateTool() const
{
    return m_rotateTool;
}

AbstractTool *PoseWorkspace::limitsTool() const
{
    return m_limitsTool;
}

void PoseWorkspace::createPanels(
    MainActions *actions, const std::function<QDockWidget *(QWidget *, const char *)> &makeDock)
{
    m_timeline = new TimelinePanel(m_state, m_animation, actions->pose, m_window);
    m_timelineDock = makeDock(m_timeline, "timelineDock");
    m_dhPanel = new DhPanel(m_state, m_window);
    m_dhDock = makeDock(m_dhPanel, "dhDock");
}

void PoseWorkspace::connectActions(MainActions *a,
                                   const std::function<void(AbstractTool *)> &activate)
{
    // The Rotate action (E) is shared with modelling: MainWindow picks the pose Rotate tool in
    // pose mode and the mesh one otherwise.
    connect(a->toolLimits, &QAction::triggered, this, [this, activate] { activate(m_limitsTool); });
    connect(a->pose->poseMode, &QAction::toggled, m_state, &EditorState::setPoseMode);
    m_pose->connectActions(a->pose);
    m_animation->connectActions(a->pose);
    connect(a->pose->dhChain, &QAction::triggered, this, [this] {
        QString error;
        if (m_dhPanel->showSelectedChain(&error)) {
            m_dhDock->show();
            m_dhDock->raise();
        } else {
            Q_EMIT message(error);
        }
    });
    connect(a->pose->dhClear, &QAction::triggered, m_dhPanel, &DhPanel::clear);
}

void PoseWorkspace::retranslate(MainActions *a)
{
    a->toolLimits->setText(m_limitsTool->name());
    a->toolLimits->setStatusTip(m_limitsTool->statusText());
    m_timelineDock->setWindowTitle(tr("Timeline"));
    m_dhDock->setWindowTitle(tr("DH Chain"));
}

} // namespace marionette
