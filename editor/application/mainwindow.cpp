#include "editor/application/mainwindow.h"

#include "editor/application/editorstate.h"
#include "editor/application/languagemanager.h"
#include "editor/application/mainactions.h"
#include "editor/application/meshmenu.h"
#include "editor/application/modellingcontroller.h"
#include "editor/application/poseactions.h"
#include "editor/application/poseworkspace.h"
#include "editor/application/preferences.h"
#include "editor/application/preferencesdialog.h"
#include "editor/application/samplecontent.h"
#include "editor/application/shortcutsdialog.h"
#include "editor/application/skeletoncontroller.h"
#include "editor/application/userprompts.h"
#include "editor/files/autosave.h"
#include "editor/files/filecontroller.h"
#include "editor/files/recentfiles.h"
#include "editor/panels/groupspanel.h"
#include "editor/panels/jointinspector.h"
#include "editor/panels/materialspanel.h"
#include "editor/panels/outlinerpanel.h"
#include "editor/panels/primitivedialog.h"
#include "editor/panels/referenceimagespanel.h"
#include "editor/panels/transformpanel.h"
#include "editor/panels/uveditorpanel.h"
#include "editor/tools/facetool.h"
#include "editor/tools/movejointtool.h"
#include "editor/tools/primitivetool.h"
#include "editor/tools/selecttool.h"
#include "editor/tools/transformtool.h"
#include "editor/tools/vertextool.h"
#include "editor/tools/weightpainttool.h"
#include "editor/viewport/viewportwidget.h"

#include "editor/application/selectioncontroller.h"
#include "editor/application/weightscontroller.h"
#include "editor/panels/brushpanel.h"
#include "editor/panels/weightspanel.h"
#include "model/document.h"
#include "model/undohistory.h"

#include <QAction>
#include <QActionGroup>
#include <QCloseEvent>
#include <QDockWidget>
#include <QFileInfo>
#include <QLabel>
#include <QLocale>
#include <QMenu>
#include <QMimeData>
#include <QScrollArea>
#include <QScrollBar>
#include <QSettings>
#include <QStatusBar>
#include <QTimer>
#include <QToolBar>
#include <QUndoStack>
#include <QUndoView>
#include <QVBoxLayout>
#include <QWindow>

namespace marionette {

MainWindow::MainWindow(LanguageManager *languages, QWidget *parent)
    : QMainWindow(parent), m_document(new Document(this)), m_state(new EditorState(this)),
      m_prompts(new UserPrompts(this, this)), m_recent(new RecentFiles(this)),
      m_autosave(new Autosave(m_document, this)), m_languages(languages)
{
    setObjectName(QStringLiteral("mainWindow"));
    m_state->setDocument(m_document);
    m_files = new FileController(m_document, m_state, m_prompts, m_recent, m_autosave, this);
    m_skeleton = new SkeletonController(m_state, m_prompts, this);
    m_selection = new SelectionController(m_state, this);
    m_weights = new WeightsController(m_state, this);
    m_modelling = new ModellingController(m_state, this);
    m_posing = new PoseWorkspace(m_state, m_prompts, this);
    // No file given: the editor opens on the built-in sample humanoid.
    m_document->resetContent(SampleContent::make());

    m_viewport = new ViewportWidget(m_state, this);
    m_viewport->setObjectName(QStringLiteral("viewport"));
    setCentralWidget(m_viewport);
    m_selectTool = new SelectTool(m_state, this);
    m_moveTool = new MoveJointTool(m_state, this);
    m_paintTool = new WeightPaintTool(m_state, this);
    m_moveMeshTool = new TransformTool(TransformTool::Mode::Move, m_state, m_modelling, this);
    m_rotateTool = new TransformTool(TransformTool::Mode::Rotate, m_state, m_modelling, this);
    m_scaleTool = new TransformTool(TransformTool::Mode::Scale, m_state, m_modelling, this);
    m_vertexTool = new VertexTool(m_state, m_modelling, this);
    m_faceTool = new FaceTool(m_state, m_modelling, this);
    m_primitiveTool = new PrimitiveTool(m_state, m_modelling, this);

    m_actions = new MainActions(this);
    m_actions->buildMenus();
    createDocks();

    m_hoverLabel = new QLabel(this);
    m_hoverLabel->setObjectName(QStringLiteral("hoverLabel"));
    m_toolLabel = new QLabel(this);
    m_toolLabel->setObjectName(QStringLiteral("toolLabel"));
    m_selectionLabel = new QLabel(this);
    m_selectionLabel->setObjectName(QStringLiteral("selectionLabel"));
    m_modeLabel = new QLabel(this);
    m_modeLabel->setObjectName(QStringLiteral("modeLabel"));
    m_modeLabel->setStyleSheet(QStringLiteral("QLabel { color: #fb8c00; font-weight: bold; }"));
    m_modeLabel->hide();
    statusBar()->addWidget(m_hoverLabel, 1);
    m_autosaveLabel = new QLabel(this);
    m_autosaveLabel->setObjectName(QStringLiteral("autosaveLabel"));
    m_autosaveLabel->setStyleSheet(QStringLiteral("color: #c62828; font-weight: bold;"));
    m_autosaveLabel->setVisible(false);
    statusBar()->addPermanentWidget(m_autosaveLabel);
    statusBar()->addPermanentWidget(m_modeLabel);
    statusBar()->addPermanentWidget(m_selectionLabel);
    statusBar()->addPermanentWidget(m_toolLabel);

    connectActions();
    connectState();
    setAcceptDrops(true);
    activateTool(m_selectTool);
    readSettings();
    retranslateUi();
    updateTitle();
    updateRecentMenu();
    updateActionStates();
}

MainWindow::~MainWindow()
{
    if (m_state->activeTool())
        m_state->activeTool()->deactivate();
    m_state->setActiveTool(nullptr);
}

void MainWindow::createDocks()
{
    m_outliner = new OutlinerPanel(m_state, this);
    m_outliner->setContextActions(
        {m_actions->addChildJoint, m_actions->renameJoint, m_actions->deleteJoint});
    m_inspector = new JointInspector(m_state, this);
    m_referencePanel = new ReferenceImagesPanel(m_document, this);
    m_weightsPanel = new WeightsPanel(m_state, m_weights, this);
    m_brushPanel = new BrushPanel(m_state, this);
    m_transformPanel = new TransformPanel(m_state, m_modelling, this);
    m_groupsPanel = new GroupsPanel(m_state, m_modelling, this);
    m_materialsPanel = new MaterialsPanel(m_state, m_modelling, m_prompts, this);
    m_uvEditor = new UvEditorPanel(m_state, m_modelling, this);
    m_undoView = new QUndoView(m_document->undoStack(), this);
    m_undoView->setObjectName(QStringLiteral("undoView"));
    m_undoView->setCleanIcon(QIcon(QStringLiteral(":/icons/document-save.svg")));
    // The history panel: the steps, and a note when the memory budget dropped the oldest.
    m_historyPanel = new QWidget(this);
    auto *historyLayout = new QVBoxLayout(m_historyPanel);
    historyLayout->setContentsMargins(0, 0, 0, 0);
    historyLayout->setSpacing(2);
    m_historyNote = new QLabel(m_historyPanel);
    m_historyNote->setObjectName(QStringLiteral("historyNote"));
    m_historyNote->setWordWrap(true);
    m_historyNote->setVisible(false);
    historyLayout->addWidget(m_historyNote);
    historyLayout->addWidget(m_undoView, 1);

    auto dock = [this](QWidget *widget, const char *name, bool scroll = false) {
        auto *d = new QDockWidget(this);
        d->setObjectName(QLatin1String(name));
        if (scroll) {
            // Long panels scroll instead of making the window taller than the screen.
            auto *area = new QScrollArea(d);
            area->setWidget(widget);
            area->setWidgetResizable(true);
            area->setFrameShape(QFrame::NoFrame);
            d->setWidget(area);
        } else {
            d->setWidget(widget);
        }
        d->setFeatures(QDockWidget::DockWidgetClosable | QDockWidget::DockWidgetMovable |
                       QDockWidget::DockWidgetFloatable);
        m_actions->panelsMenu->addAction(d->toggleViewAction());
        return d;
    };
    m_outlinerDock = dock(m_outliner, "outlinerDock");
    m_inspectorDock = dock(m_inspector, "inspectorDock", true);
    // The inspector scrolls vertically (the pose rows make it tall) but never sideways.
    if (auto *area = qobject_cast<QScrollArea *>(m_inspectorDock->widget())) {
        area->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
        area->setMinimumWidth(m_inspector->minimumSizeHint().width() +
                              area->verticalScrollBar()->sizeHint().width());
    }
    m_historyDock = dock(m_historyPanel, "historyDock");
    m_referenceDock = dock(m_referencePanel, "referenceDock");
    m_weightsDock = dock(m_weightsPanel, "weightsDock", true);
    m_brushDock = dock(m_brushPanel, "brushDock", true);
    m_transformDock = dock(m_transformPanel, "transformDock", true);
    m_groupsDock = dock(m_groupsPanel, "groupsDock");
    m_materialsDock = dock(m_materialsPanel, "materialsDock", true);
    m_uvDock = dock(m_uvEditor, "uvEditorDock");
    m_posing->createPanels(m_actions,
                           [&dock](QWidget *panel, const char *name) { return dock(panel, name); });
    addDockWidget(Qt::BottomDockWidgetArea, m_posing->timelineDock());
    addDockWidget(Qt::LeftDockWidgetArea, m_outlinerDock);
    addDockWidget(Qt::RightDockWidgetArea, m_inspectorDock);
    addDockWidget(Qt::RightDockWidgetArea, m_historyDock);
    splitDockWidget(m_inspectorDock, m_historyDock, Qt::Vertical);
    tabifyDockWidget(m_historyDock, m_referenceDock);
    tabifyDockWidget(m_referenceDock, m_posing->dhDock());
    // Rigging: the weights and the brush sit with the joint inspector.
    tabifyDockWidget(m_inspectorDock, m_weightsDock);
    tabifyDockWidget(m_weightsDock, m_brushDock);
    // Modelling: the transform fields sit there too.
    tabifyDockWidget(m_brushDock, m_transformDock);
    // The groups and materials sit with the skeleton outliner (parts of the model).
    addDockWidget(Qt::LeftDockWidgetArea, m_groupsDock);
    addDockWidget(Qt::LeftDockWidgetArea, m_materialsDock);
    tabifyDockWidget(m_outlinerDock, m_groupsDock);
    tabifyDockWidget(m_groupsDock, m_materialsDock);
    tabifyDockWidget(m_materialsDock, m_uvDock);
    m_outlinerDock->raise();
    m_inspectorDock->raise();
    m_historyDock->raise();
    resizeDocks({m_outlinerDock, m_inspectorDock}, {370, 330}, Qt::Horizontal);
    resizeDocks({m_inspectorDock, m_historyDock}, {520, 300}, Qt::Vertical);
}

void MainWindow::connectActions()
{
    MainActions *a = m_actions;
    connect(a->newDocument, &QAction::triggered, m_files, &FileController::newDocument);
    connect(a->open, &QAction::triggered, m_files, &FileController::openWithDialog);
    connect(a->save, &QAction::triggered, m_files, &FileController::save);
    connect(a->saveAs, &QAction::triggered, m_files, &FileController::saveAsWithDialog);
    connect(a->importMesh, &QAction::triggered, m_files, &FileController::importMeshWithDialog);
    connect(a->importReference, &QAction::triggered, m_files,
            &FileController::importReferenceWithDialog);
    auto exportAction = [this](QAction *action, const QString &format, WriteOptions options) {
        connect(action, &QAction::triggered, this,
                [this, format, options] { m_files->exportWithDialog(format, options); });
    };
    exportAction(a->exportMs3d, QStringLiteral("ms3d"), WriteOptions{true, false});
    exportAction(a->exportObj, QStringLiteral("obj"), WriteOptions{});
    exportAction(a->exportPly, QStringLiteral("ply"), WriteOptions{});
    exportAction(a->exportObjPosed, QStringLiteral("obj"), WriteOptions{false, true});
    exportAction(a->exportPlyPosed, QStringLiteral("ply"), WriteOptions{false, true});
    exportAction(a->exportGlb, QStringLiteral("glb"), WriteOptions{});
    exportAction(a->exportGltf, QStringLiteral("gltf"), WriteOptions{});
    exportAction(a->exportX3d, QStringLiteral("x3d"), WriteOptions{});
    exportAction(a->exportBvh, QStringLiteral("bvh"), WriteOptions{});
    connect(a->clearRecent, &QAction::triggered, m_recent, &RecentFiles::clear);
    connect(a->quit, &QAction::triggered, this, &QWidget::close);

    QUndoStack *stack = m_document->undoStack();
    connect(a->undo, &QAction::triggered, stack, &QUndoStack::undo);
    connect(a->redo, &QAction::triggered, stack, &QUndoStack::redo);
    connect(stack, &QUndoStack::canUndoChanged, a->undo, &QAction::setEnabled);
    connect(stack, &QUndoStack::canRedoChanged, a->redo, &QAction::setEnabled);
    connect(stack, &QUndoStack::undoTextChanged, this, &MainWindow::updateUndoTexts);
    connect(stack, &QUndoStack::redoTextChanged, this, &MainWindow::updateUndoTexts);
    // Delete removes what the selection mode selects.
    connect(a->deleteJoint, &QAction::triggered, this, [this] {
        if (m_state->selectionMode() == SelectionMode::Joints)
            m_skeleton->deleteSelectedJoints();
        else
            m_modelling->deleteSelection();
    });
    connect(a->renameJoint, &QAction::triggered, this, [this] {
        m_outlinerDock->show();
        m_outlinerDock->raise();
        m_outliner->editCurrentName();
    });
    connect(a->preferences, &QAction::triggered, this, &MainWindow::showPreferences);

    connect(a->viewQuad, &QAction::triggered, m_viewport, &ViewportWidget::showQuad);
    const std::pair<QAction *, ViewKind> views[] = {{a->viewFront, ViewKind::Front},
                                                    {a->viewSide, ViewKind::Side},
                                                    {a->viewTop, ViewKind::Top},
                                                    {a->viewPerspective, ViewKind::Perspective}};
    for (const auto &[action, kind] : views) {
        const ViewKind view = kind;
        connect(action, &QAction::triggered, this,
                [this, view] { m_viewport->maximiseView(view); });
    }
    connect(a->maximiseView, &QAction::triggered, this, [this] {
        m_viewport->toggleMaximised(m_viewport->viewUnderCursor());
        updateActionStates();
    });
    connect(a->frameAll, &QAction::triggered, m_viewport, &ViewportWidget::frameAll);
    connect(a->frameSelected, &QAction::triggered, m_viewport, &ViewportWidget::frameSelected);
    connect(a->showGrid, &QAction::toggled, m_viewport, &ViewportWidget::setGridVisible);
    connect(a->showBones, &QAction::toggled, m_viewport, &ViewportWidget::setBonesVisible);
    connect(a->bonesInFront, &QAction::toggled, m_viewport, &ViewportWidget::setBonesInFront);
    const std::pair<QAction *, ShadingMode> shadings[] = {
        {a->shadingSolid, ShadingMode::Solid},
        {a->shadingWireframe, ShadingMode::Wireframe},
        {a->shadingSolidWireframe, ShadingMode::SolidWireframe},
        {a->shadingXRay, ShadingMode::XRay},
        {a->shadingTextured, ShadingMode::Textured}};
    for (const auto &[action, kind] : shadings) {
        const ShadingMode mode = kind;
        connect(action, &QAction::triggered, this, [this, mode] { m_state->setShadingMode(mode); });
    }

    for (QAction *action : std::as_const(a->insertTemplate)) {
        connect(action, &QAction::triggered, this,
                [this, action] { m_skeleton->insertTemplate(action->data().toString()); });
    }
    connect(a->placeAtOrigin, &QAction::triggered, m_skeleton, &SkeletonController::placeAtOrigin);
    connect(a->addChildJoint, &QAction::triggered, m_skeleton, &SkeletonController::addChildJoint);
    connect(a->mirrorMode, &QAction::toggled, m_state, &EditorState::setMirrorMode);
    connect(a->modeJoints, &QAction::triggered, this,
            [this] { m_state->setSelectionMode(SelectionMode::Joints); });
    connect(a->modeVertices, &QAction::triggered, this,
            [this] { m_state->setSelectionMode(SelectionMode::Vertices); });
    connect(a->modeFaces, &QAction::triggered, this,
            [this] { m_state->setSelectionMode(SelectionMode::Faces); });
    connect(a->selectAll, &QAction::triggered, m_selection, &SelectionController::selectAll);
    connect(a->selectNone, &QAction::triggered, m_selection, &SelectionController::selectNone);
    connect(a->selectInvert, &QAction::triggered, m_selection, &SelectionController::invert);
    connect(a->selectGrow, &QAction::triggered, m_selection, &SelectionController::grow);
    connect(a->selectShrink, &QAction::triggered, m_selection, &SelectionController::shrink);
    connect(a->selectLinked, &QAction::triggered, m_selection, &SelectionController::selectLinked);
    connect(a->selectByJoint, &QAction::triggered, this,
            [this] { m_selection->selectByJoint(m_state->weightThreshold()); });
    connect(a->lassoSelect, &QAction::toggled, m_state, &EditorState::setLassoSelect);
    connect(a->ignoreBackFaces, &QAction::toggled, m_state, &EditorState::setIgnoreBackFaces);
    connect(a->toolSelect, &QAction::triggered, this, [this] { activateTool(m_selectTool); });
    connect(a->toolMove, &QAction::triggered, this, [this] { activateTool(moveToolForMode()); });
    // One Rotate action (E): joints in pose mode, the mesh selection otherwise.
    connect(a->toolRotate, &QAction::triggered, this,
            [this] { activateTool(rotateToolForMode()); });
    connect(a->toolScale, &QAction::triggered, this, [this] { activateTool(m_scaleTool); });
    connect(a->toolVertex, &QAction::triggered, this, [this] { activateTool(m_vertexTool); });
    connect(a->toolFace, &QAction::triggered, this, [this] { activateTool(m_faceTool); });
    connect(a->toolPrimitive, &QAction::triggered, this, [this] { activateTool(m_primitiveTool); });
    for (QAction *tool : {a->toolRotate, a->toolScale})
        connect(tool, &QAction::triggered, this, [this] {
            if (m_state->poseMode())
                return; // the joint inspector holds the pose's numbers
            m_transformDock->show();
            m_transformDock->raise();
        });

    // Mesh
    connectMeshMenu(a, m_modelling, m_viewport);
    connect(a->addPrimitive, &QAction::triggered, this, &MainWindow::showPrimitiveDialog);
    connect(m_modelling, &ModellingController::message, this,
            [this](const QString &message) { statusBar()->showMessage(message, 8000); });
    connect(a->toolPaint, &QAction::triggered, this, [this] { activateTool(m_paintTool); });
    connect(a->weightsOff, &QAction::triggered, this,
            [this] { m_state->setWeightDisplay(WeightDisplay::Off); });
    connect(a->weightsActiveJoint, &QAction::triggered, this,
            [this] { m_state->setWeightDisplay(WeightDisplay::ActiveJoint); });
    connect(a->weightsInfluenceCount, &QAction::triggered, this,
            [this] { m_state->setWeightDisplay(WeightDisplay::InfluenceCount); });
    connect(m_paintTool, &WeightPaintTool::refused, this,
            [this](const QString &message) { statusBar()->showMessage(message, 6000); });
    connect(m_weights, &WeightsController::message, this,
            [this](const QString &message) { statusBar()->showMessage(message, 6000); });
    connect(a->toolPaint, &QAction::triggered, this, [this] { m_brushDock->raise(); });
    connectPoseActions();
    connect(a->about, &QAction::triggered, this, &MainWindow::showAbout);
    connect(a->shortcuts, &QAction::triggered, this, &MainWindow::showShortcuts);
}

void MainWindow::connectState()
{
    connect(m_document, &Document::filePathChanged, this, &MainWindow::updateTitle);
    connect(m_document, &Document::modifiedChanged, this, &MainWindow::updateTitle);
    connect(m_document, &Document::changed, this, &MainWindow::updateActionStates);
    connect(m_state, &EditorState::selectionChanged, this, &MainWindow::updateActionStates);
    connect(m_state, &EditorState::mirrorModeChanged, m_actions->mirrorMode, &QAction::setChecked);
    connect(m_state, &EditorState::selectionModeChanged, this, [this](SelectionMode mode) {
        QAction *actions[] = {m_actions->modeJoints, m_actions->modeVertices, m_actions->modeFaces};
        actions[int(mode)]->setChecked(true);
        // The Move tool moves joints in joint mode and the mesh selection otherwise.
        if (m_actions->toolMove->isChecked())
            activateTool(moveToolForMode());
        if (AbstractTool *tool = m_state->activeTool())
            m_state->setStatusMessage(tool->statusText());
        updateActionStates();
    });
    connect(m_state, &EditorState::weightDisplayChanged, this, [this](WeightDisplay display) {
        QAction *actions[] = {m_actions->weightsOff, m_actions->weightsActiveJoint,
                              m_actions->weightsInfluenceCount};
        actions[int(display)]->setChecked(true);
    });
    connect(m_selection, &SelectionController::summaryChanged, m_selectionLabel, &QLabel::setText);
    m_selectionLabel->setText(m_selection->summary());
    connect(m_document, &Document::interactionChanged, this, &MainWindow::updateInteractionLock);
    connect(m_document->history(), &UndoHistory::stepsDropped, this,
            &MainWindow::updateHistoryNote);
    connect(m_state, &EditorState::shadingModeChanged, this, [this](ShadingMode mode) {
        QAction *actions[] = {m_actions->shadingSolid, m_actions->shadingWireframe,
                              m_actions->shadingSolidWireframe, m_actions->shadingXRay,
                              m_actions->shadingTextured};
        actions[int(mode)]->setChecked(true);
    });
    connect(m_state, &EditorState::activeToolChanged, this, [this](AbstractTool *tool) {
        m_actions->toolSelect->setChecked(tool == m_selectTool);
        m_actions->toolMove->setChecked(tool == m_moveTool || tool == m_moveMeshTool);
        m_actions->toolPaint->setChecked(tool == m_paintTool);
        m_actions->toolRotate->setChecked(tool == m_rotateTool || tool == m_posing->rotateTool());
        m_actions->toolScale->setChecked(tool == m_scaleTool);
        m_actions->toolVertex->setChecked(tool == m_vertexTool);
        m_actions->toolFace->setChecked(tool == m_faceTool);
        m_actions->toolPrimitive->setChecked(tool == m_primitiveTool);
        m_actions->toolLimits->setChecked(tool == m_posing->limitsTool());
        updateToolText();
    });
    // Tools put what they are doing (a drag in progress, ...) in the state's status message.
    connect(m_state, &EditorState::statusMessageChanged, this, &MainWindow::updateToolText);
    connect(m_viewport, &ViewportWidget::hoverTextChanged, m_hoverLabel, &QLabel::setText);
    // Each texture that cannot be found or read is reported once; its faces draw in colour.
    connect(m_viewport, &ViewportWidget::textureProblems, this,
            [this](const QStringList &problems) {
                statusBar()->showMessage(problems.join(QLatin1Char(' ')), 15000);
            });
    // Most drops land on the 3D views (their own native window), not on the main window.
    connect(m_viewport, &ViewportWidget::filesDropped, this, &MainWindow::importDroppedFiles);
    connect(m_files, &FileController::statusMessage, this,
            [this](const QString &message) { statusBar()->showMessage(message, 4000); });
    connect(m_skeleton, &SkeletonController::statusMessage, this,
            [this](const QString &message) { statusBar()->showMessage(message, 4000); });
    auto refused = [this](const QString &message) {
        m_prompts->message(UserPrompts::Severity::Warning, tr("Edit Refused"), message);
    };
    connect(m_outliner, &OutlinerPanel::editRefused, this, refused);
    connect(m_referencePanel, &ReferenceImagesPanel::editRefused, this, refused);
    connect(m_referencePanel, &ReferenceImagesPanel::importRequested, m_files,
            &FileController::importReferenceWithDialog);
    connect(m_recent, &RecentFiles::changed, this, &MainWindow::updateRecentMenu);
    // A failed autosave stays in sight until one succeeds: unsaved work is at risk meanwhile.
    connect(m_autosave, &Autosave::autosaved, this, [this](bool ok, const QString &error) {
        m_autosaveLabel->setVisible(!ok);
        m_autosaveLabel->setText(ok ? QString() : tr("Autosave failed"));
        m_autosaveLabel->setToolTip(ok ? QString() : tr("Autosave failed: %1").arg(error));
    });
}

void MainWindow::activateTool(AbstractTool *tool)
{
    if (m_state->activeTool() == tool)
        return;
    if (AbstractTool *old = m_state->activeTool())
        old->deactivate();
    m_state->setActiveTool(tool);
    if (tool)
        tool->activate();
}

AbstractTool *MainWindow::moveToolForMode() const
{
    return m_state->selectionMode() == SelectionMode::Joints ? m_moveTool : m_moveMeshTool;
}

AbstractTool *MainWindow::rotateToolForMode() const
{
    return m_state->poseMode() ? m_posing->rotateTool() : m_rotateTool;
}

void MainWindow::updateRotateActionText()
{
    const AbstractTool *rotate = rotateToolForMode();
    m_actions->toolRotate->setText(rotate->name());
    m_actions->toolRotate->setStatusTip(rotate->statusText());
}

void MainWindow::showPrimitiveDialog()
{
    PrimitiveRequest request = m_modelling->primitive();
    request.placement.centre = m_state->cursor3d();
    PrimitiveDialog dialog(request, this);
    if (dialog.exec() != QDialog::Accepted)
        return;
    m_modelling->setPrimitive(dialog.request());
    m_modelling->addPrimitive(dialog.request());
}

void MainWindow::connectPoseActions()
{
    m_posing->connectActions(m_actions, [this](AbstractTool *tool) { activateTool(tool); });
    connect(m_state, &EditorState::poseModeChanged, this, &MainWindow::poseModeChanged);
    connect(m_posing, &PoseWorkspace::message, this,
            [this](const QString &message) { statusBar()->showMessage(message, 6000); });
    poseModeChanged(m_state->poseMode());
}

void MainWindow::poseModeChanged(bool on)
{
    m_actions->pose->poseMode->setChecked(on);
    m_actions->toolMove->setEnabled(!on);
    updateRotateActionText();
    m_modeLabel->setVisible(on);
    m_modeLabel->setText(tr("Pose mode"));
    // Entering pose mode takes the Rotate tool (unless the limits are being edited); leaving it
    // gives the rest pose's Move tool its place back.
    AbstractTool *rotate = m_posing->rotateTool();
    if (on && m_state->activeTool() != m_posing->limitsTool())
        activateTool(rotate);
    else if (!on && m_state->activeTool() == rotate)
        activateTool(moveToolForMode());
}

bool MainWindow::openFile(const QString &path)
{
    return m_files->openFile(path);
}

bool MainWindow::importFile(const QString &path)
{
    return m_files->importMesh(path);
}

bool MainWindow::importReferenceImage(const QString &path, ReferenceView view)
{
    return m_files->importReferenceImage(path, view);
}

bool MainWindow::saveAs(const QString &path)
{
    return m_files->saveAs(path);
}

bool MainWindow::exportAs(const QString &path, const WriteOptions &options)
{
    return m_files->exportAs(path, options);
}

bool MainWindow::offerRecovery()
{
    return m_files->offerRecovery();
}

void MainWindow::startAutosave()
{
    m_autosave->setInterval(Preferences::load().autosaveIntervalMs());
    QString error;
    if (!m_autosave->start(&error))
        statusBar()->showMessage(tr("Autosave is off: %1").arg(error), 8000);
}

void MainWindow::setPreferences(const Preferences &preferences)
{
    const Preferences old = Preferences::load();
    preferences.save();
    if (m_languages && preferences.language != old.language)
        m_languages->setLanguage(preferences.language); // every widget gets LanguageChange
    m_autosave->setInterval(preferences.autosaveIntervalMs());
}

QString MainWindow::hoverText() const
{
    return m_hoverLabel->text();
}

QString MainWindow::toolText() const
{
    return m_toolLabel->text();
}

void MainWindow::updateToolText()
{
    QString text = m_state->statusMessage();
    if (text.isEmpty() && m_state->activeTool())
        text = m_state->activeTool()->statusText();
    m_toolLabel->setText(text);
}

void MainWindow::updateTitle()
{
    const QString path = m_document->filePath();
    setWindowFilePath(path.isEmpty() ? tr("Untitled") : path);
    setWindowModified(m_document->isModified());
}

void MainWindow::updateUndoTexts()
{
    QUndoStack *stack = m_document->undoStack();
    m_actions->undo->setText(stack->canUndo() ? tr("&Undo %1").arg(stack->undoText())
                                              : tr("&Undo"));
    m_actions->redo->setText(stack->canRedo() ? tr("&Redo %1").arg(stack->redoText())
                                              : tr("&Redo"));
    const bool idle = !m_document->isInteracting();
    m_actions->undo->setEnabled(idle && stack->canUndo());
    m_actions->redo->setEnabled(idle && stack->canRedo());
}

void MainWindow::updateInteractionLock()
{
    // A drag or brush stroke is an open preview on the document: nothing that replaces,
    // saves, undoes or asks may run until it ends (its release, or Escape).
    const bool idle = !m_document->isInteracting();
    const MainActions *a = m_actions;
    for (QAction *action :
         {a->newDocument, a->open, a->save, a->saveAs, a->importMesh, a->importReference,
          a->exportMs3d, a->exportObj, a->exportPly, a->exportObjPosed, a->exportPlyPosed,
          a->exportGlb, a->exportGltf, a->exportX3d, a->exportBvh, a->preferences, a->placeAtOrigin,
          a->addChildJoint, a->quit})
        action->setEnabled(idle);
    for (QAction *action : a->insertTemplate)
        action->setEnabled(idle);
    m_actions->recentMenu->setEnabled(idle && !m_recent->files().isEmpty());
    m_undoView->setEnabled(idle);
    updateUndoTexts();
    if (idle)
        updateActionStates();
    else {
        m_actions->deleteJoint->setEnabled(false);
        m_actions->renameJoint->setEnabled(false);
    }
}

void MainWindow::updateHistoryNote()
{
    const UndoHistory *history = m_document->history();
    const int dropped = history->droppedSteps();
    m_historyNote->setVisible(dropped > 0);
    if (dropped > 0)
        m_historyNote->setText(
            tr("The %n oldest steps were dropped to keep the history under %1 MB.", nullptr,
               dropped)
                .arg(QLocale().toString(double(history->budget()) / (1 << 20), 'f', 0)));
}

QString MainWindow::autosaveWarning() const
{
    return m_autosaveLabel->isVisible() ? m_autosaveLabel->toolTip() : QString();
}

QString MainWindow::selectionText() const
{
    return m_selectionLabel->text();
}

void MainWindow::updateRecentMenu()
{
    QMenu *menu = m_actions->recentMenu;
    menu->clear();
    const QStringList files = m_recent->files();
    for (int i = 0; i < files.size(); ++i) {
        const QString path = files.at(i);
        const QString name = QFileInfo(path).fileName();
        // The first nine get an accelerator digit; a stray "&" would eat the name's first letter.
        QAction *action =
            menu->addAction(i + 1 < 10 ? tr("&%1 %2").arg(QString::number(i + 1), name) : name);
        action->setToolTip(path);
        action->setStatusTip(path);
        action->setData(path);
        connect(action, &QAction::triggered, this, [this, path] { m_files->openRecent(path); });
    }
    menu->addSeparator();
    menu->addAction(m_actions->clearRecent);
    m_actions->clearRecent->setEnabled(!files.isEmpty());
    menu->setEnabled(!files.isEmpty());
}

void MainWindow::updateActionStates()
{
    const bool hasSelection = !m_state->selectedJoints().empty();
    // In vertex and face mode Delete deletes the mesh selection (it says so if there is none).
    m_actions->deleteJoint->setEnabled(hasSelection ||
                                       m_state->selectionMode() != SelectionMode::Joints);
    if (m_state->selectionMode() != SelectionMode::Joints) {
        m_actions->deleteJoint->setText(tr("&Delete Selected Vertices or Faces"));
        m_actions->deleteJoint->setStatusTip(tr("Delete the selected vertices or faces"));
    } else if (m_actions->deleteJoint->text() != m_deleteJointText) {
        m_actions->deleteJoint->setText(m_deleteJointText);
        m_actions->deleteJoint->setStatusTip(m_deleteJointTip);
    }
    m_actions->renameJoint->setEnabled(m_state->currentJoint().isValid());
    m_actions->frameSelected->setEnabled(hasSelection);
    m_actions->placeAtOrigin->setEnabled(!m_document->rig().isEmpty());
    QAction *viewAction = m_actions->viewQuad;
    if (m_viewport->isMaximised()) {
        switch (m_viewport->maximisedView()) {
        case ViewKind::Front:
            viewAction = m_actions->viewFront;
            break;
        case ViewKind::Side:
            viewAction = m_actions->viewSide;
            break;
        case ViewKind::Top:
            viewAction = m_actions->viewTop;
            break;
        case ViewKind::Perspective:
            viewAction = m_actions->viewPerspective;
            break;
        }
    }
    viewAction->setChecked(true);
}

void MainWindow::retranslateUi()
{
    m_actions->retranslate();
    m_deleteJointText = m_actions->deleteJoint->text();
    m_deleteJointTip = m_actions->deleteJoint->statusTip();
    m_actions->toolSelect->setText(m_selectTool->name());
    m_actions->toolMove->setText(m_moveTool->name());
    m_actions->toolScale->setText(m_scaleTool->name());
    m_actions->toolVertex->setText(m_vertexTool->name());
    m_actions->toolFace->setText(m_faceTool->name());
    m_actions->toolPrimitive->setText(m_primitiveTool->name());
    m_actions->toolScale->setStatusTip(m_scaleTool->statusText());
    m_actions->toolVertex->setStatusTip(m_vertexTool->statusText());
    m_actions->toolFace->setStatusTip(m_faceTool->statusText());
    m_actions->toolPrimitive->setStatusTip(m_primitiveTool->statusText());
    m_transformDock->setWindowTitle(tr("Transform"));
    m_groupsDock->setWindowTitle(tr("Groups"));
    m_materialsDock->setWindowTitle(tr("Materials"));
    m_uvDock->setWindowTitle(tr("Texture Coordinates"));
    m_actions->toolPaint->setText(m_paintTool->name());
    m_actions->toolPaint->setStatusTip(m_paintTool->statusText());
    m_actions->toolSelect->setStatusTip(m_selectTool->statusText());
    m_actions->toolMove->setStatusTip(m_moveTool->statusText());
    m_posing->retranslate(m_actions);
    updateRotateActionText();
    m_modeLabel->setText(tr("Pose mode"));
    m_outlinerDock->setWindowTitle(tr("Skeleton"));
    m_inspectorDock->setWindowTitle(tr("Joint"));
    m_historyDock->setWindowTitle(tr("History"));
    m_referenceDock->setWindowTitle(tr("Reference Images"));
    m_weightsDock->setWindowTitle(tr("Weights"));
    m_brushDock->setWindowTitle(tr("Brush"));
    m_undoView->setEmptyLabel(tr("<opened>"));
    // The tool's description was put in the status in the language of its activation.
    if (AbstractTool *tool = m_state->activeTool())
        m_state->setStatusMessage(tool->statusText());
    updateToolText();
    updateUndoTexts();
    updateRecentMenu();
    updateTitle();
    updateHistoryNote();
}

void MainWindow::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange) {
        retranslateUi();
        updateActionStates(); // the Delete action's text follows the selection mode
    }
    QMainWindow::changeEvent(event);
}

void MainWindow::showPreferences()
{
    PreferencesDialog dialog(Preferences::load(), this);
    if (dialog.exec() == QDialog::Accepted)
        setPreferences(dialog.preferences());
}

void MainWindow::showShortcuts()
{
    // What the 3D views do with the mouse and keys of their own (see ViewportWidget).
    const QList<QPair<QString, QString>> viewInput = {
        {tr("Frame the model in the view under the cursor"), tr("A")},
        {tr("Frame the selection in the view under the cursor"), tr("F")},
        {tr("Zoom"), tr("Mouse wheel")},
        {tr("Pan"), tr("Middle or right drag; Alt+left drag in front, side and top")},
        {tr("Orbit (perspective view)"), tr("Left drag or Alt+left drag")},
        {tr("Add to or remove from the selection"), tr("Ctrl+click")},
        {tr("Move a joint without its children (Move tool)"), tr("Shift+drag")},
        {tr("Cancel a drag"), tr("Esc")}};
    ShortcutsDialog dialog(m_actions->allActions(), viewInput, this);
    dialog.exec();
}

void MainWindow::showAbout()
{
    m_prompts->message(
        UserPrompts::Severity::Information, tr("About Marionette"),
        tr("Marionette %1\n\nModelling and rigging editor for H-Anim humanoid virtual agents: "
           "reference sketches, meshes, H-Anim skeletons, joint limits, MilkShape 3D projects.")
            .arg(QCoreApplication::applicationVersion()));
}

void MainWindow::readSettings()
{
    QSettings settings;
    if (!restoreGeometry(settings.value(QStringLiteral("mainWindow/geometry")).toByteArray()))
        resize(1400, 880);
    restoreState(settings.value(QStringLiteral("mainWindow/state")).toByteArray());
    m_actions->showGrid->setChecked(settings.value(QStringLiteral("view/grid"), true).toBool());
    m_actions->showBones->setChecked(settings.value(QStringLiteral("view/bones"), true).toBool());
    m_actions->bonesInFront->setChecked(
        settings.value(QStringLiteral("view/bonesInFront"), true).toBool());
}

void MainWindow::writeSettings()
{
    QSettings settings;
    settings.setValue(QStringLiteral("mainWindow/geometry"), saveGeometry());
    settings.setValue(QStringLiteral("mainWindow/state"), saveState());
    settings.setValue(QStringLiteral("view/grid"), m_actions->showGrid->isChecked());
    settings.setValue(QStringLiteral("view/bones"), m_actions->showBones->isChecked());
    settings.setValue(QStringLiteral("view/bonesInFront"), m_actions->bonesInFront->isChecked());
}

void MainWindow::closeEvent(QCloseEvent *event)
{
    if (!m_files->maybeSave()) {
        event->ignore();
        return;
    }
    writeSettings();
    // A clean exit: no recovery offer next time.
    m_autosave->stop();
    event->accept();
}

void MainWindow::dragEnterEvent(QDragEnterEvent *event)
{
    if (!event->mimeData()->hasUrls())
        return;
    for (const QUrl &url : event->mimeData()->urls()) {
        if (url.isLocalFile()) {
            event->acceptProposedAction();
            return;
        }
    }
}

void MainWindow::dropEvent(QDropEvent *event)
{
    QStringList paths;
    for (const QUrl &url : event->mimeData()->urls()) {
        if (url.isLocalFile())
            paths << url.toLocalFile();
    }
    if (paths.isEmpty())
        return;
    event->acceptProposedAction();
    importDroppedFiles(paths);
}

void MainWindow::importDroppedFiles(const QStringList &paths)
{
    // Import after the drop returns: questions and progress dialogs must not run inside the
    // platform's drag-and-drop handling.
    QTimer::singleShot(0, this, [this, paths] {
        for (const QString &path : paths)
            m_files->importDroppedFile(path);
    });
}

} // namespace marionette
