#include "editor/application/mainactions.h"

#include "editor/application/poseactions.h"

#include "model/hanim/hanimtemplate.h"

#include <QAction>
#include <QActionGroup>
#include <QIcon>
#include <QMainWindow>
#include <QMenu>
#include <QMenuBar>
#include <QToolBar>
#include <QToolButton>

namespace marionette {

MainActions::MainActions(QMainWindow *window) : QObject(window), m_window(window)
{
    newDocument = make("actionNew", "document-new", QKeySequence::New);
    open = make("actionOpen", "document-open", QKeySequence::Open);
    save = make("actionSave", "document-save", QKeySequence::Save);
    saveAs = make("actionSaveAs", "document-save-as", QKeySequence(QStringLiteral("Ctrl+Shift+S")));
    importMesh = make("actionImportMesh", "import-mesh", QKeySequence(QStringLiteral("Ctrl+I")));
    importReference =
        make("actionImportReference", "import-image", QKeySequence(QStringLiteral("Ctrl+Shift+I")));
    exportMs3d =
        make("actionExportMs3d", "document-export", QKeySequence(QStringLiteral("Ctrl+E")));
    exportObj = make("actionExportObj", nullptr, {});
    exportPly = make("actionExportPly", nullptr, {});
    exportObjPosed = make("actionExportObjPosed", nullptr, {});
    exportPlyPosed = make("actionExportPlyPosed", nullptr, {});
    exportGlb = make("actionExportGlb", nullptr, {});
    exportGltf = make("actionExportGltf", nullptr, {});
    exportX3d = make("actionExportX3d", nullptr, {});
    exportBvh = make("actionExportBvh", nullptr, {});
    clearRecent = make("actionClearRecent", nullptr, {});
    quit = make("actionQuit", "application-exit", QKeySequence(QStringLiteral("Ctrl+Q")));
    quit->setMenuRole(QAction::QuitRole);

    undo = make("actionUndo", "edit-undo", QKeySequence::Undo);
    redo = make("actionRedo", "edit-redo", QKeySequence(QStringLiteral("Ctrl+Shift+Z")));
    redo->setShortcuts(
        {QKeySequence(QStringLiteral("Ctrl+Shift+Z")), QKeySequence(QStringLiteral("Ctrl+Y"))});
    deleteJoint = make("actionDeleteJoint", "edit-delete", QKeySequence(Qt::Key_Delete));
    renameJoint = make("actionRenameJoint", "edit-rename", QKeySequence(Qt::Key_F2));
    preferences = make("actionPreferences", "preferences", QKeySequence(QStringLiteral("Ctrl+,")));
    preferences->setMenuRole(QAction::PreferencesRole);

    viewFront = make("actionViewFront", "view-front", QKeySequence(Qt::Key_1));
    viewSide = make("actionViewSide", "view-side", QKeySequence(Qt::Key_2));
    viewTop = make("actionViewTop", "view-top", QKeySequence(Qt::Key_3));
    viewPerspective = make("actionViewPerspective", "view-perspective", QKeySequence(Qt::Key_4));
    viewQuad = make("actionViewQuad", "view-quad", QKeySequence(Qt::Key_5));
    viewGroup = new QActionGroup(this);
    for (QAction *a : {viewQuad, viewFront, viewSide, viewTop, viewPerspective}) {
        a->setCheckable(true);
        viewGroup->addAction(a);
    }
    viewQuad->setChecked(true);
    maximiseView = make("actionMaximiseView", "view-maximise", QKeySequence(Qt::Key_Space));
    frameAll = make("actionFrameAll", "zoom-fit-all", QKeySequence(Qt::Key_Home));
    // Plain A and F stay with the views: they frame the view under the cursor only.
    frameAll->setShortcuts({QKeySequence(Qt::Key_Home), QKeySequence(QStringLiteral("Shift+A"))});
    frameSelected =
        make("actionFrameSelected", "zoom-fit-selected", QKeySequence(QStringLiteral("Shift+F")));
    showGrid = make("actionShowGrid", "view-grid", QKeySequence(QStringLiteral("Shift+G")));
    showBones = make("actionShowBones", "view-bones", QKeySequence(QStringLiteral("Shift+B")));
    bonesInFront = make("actionBonesInFront", nullptr, QKeySequence(QStringLiteral("Shift+X")));
    for (QAction *a : {showGrid, showBones, bonesInFront}) {
        a->setCheckable(true);
        a->setChecked(true);
    }
    shadingSolid = make("actionShadingSolid", "shading-solid", QKeySequence(Qt::Key_6));
    shadingWireframe = make("actionShadingWireframe", "shading-wireframe", QKeySequence(Qt::Key_7));
    shadingSolidWireframe =
        make("actionShadingSolidWireframe", "shading-solid-wireframe", QKeySequence(Qt::Key_8));
    shadingXRay = make("actionShadingXRay", "shading-xray", QKeySequence(Qt::Key_9));
    shadingTextured = make("actionShadingTextured", "shading-textured", QKeySequence(Qt::Key_0));
    shadingGroup = new QActionGroup(this);
    for (QAction *a :
         {shadingSolid, shadingWireframe, shadingSolidWireframe, shadingXRay, shadingTextured}) {
        a->setCheckable(true);
        shadingGroup->addAction(a);
    }
    shadingSolid->setChecked(true);

    for (const QString &id : HanimTemplate::availableIds()) {
        QAction *a =
            make(qPrintable(QStringLiteral("actionInsertTemplate_") + id), "hanim-template", {});
        a->setData(id);
        insertTemplate << a;
    }
    placeAtOrigin = make("actionPlaceAtOrigin", "place-at-origin",
                         QKeySequence(QStringLiteral("Ctrl+Shift+O")));
    addChildJoint =
        make("actionAddChildJoint", "joint-add", QKeySequence(QStringLiteral("Ctrl+J")));
    mirrorMode = make("actionMirrorMode", "mirror-mode", QKeySequence(Qt::Key_M));
    mirrorMode->setCheckable(true);

    // Selection modes: Ctrl+1/2/3 (1..5 choose views, 6..9 shading).
    modeJoints = make("actionModeJoints", "select-joints", QKeySequence(QStringLiteral("Ctrl+1")));
    modeVertices =
        make("actionModeVertices", "select-vertices", QKeySequence(QStringLiteral("Ctrl+2")));
    modeFaces = make("actionModeFaces", "select-faces", QKeySequence(QStringLiteral("Ctrl+3")));
    modeGroup = new QActionGroup(this);
    for (QAction *a : {modeJoints, modeVertices, modeFaces}) {
        a->setCheckable(true);
        modeGroup->addAction(a);
    }
    modeJoints->setChecked(true);
    selectAll = make("actionSelectAll", nullptr, QKeySequence::SelectAll);
    selectNone = make("actionSelectNone", nullptr, QKeySequence(QStringLiteral("Ctrl+Shift+A")));
    // Ctrl+I imports a mesh: invert takes Ctrl+Alt+I.
    selectInvert = make("actionSelectInvert", nullptr, QKeySequence(QStringLiteral("Ctrl+Alt+I")));
    selectGrow = make("actionSelectGrow", nullptr, QKeySequence(QStringLiteral("Ctrl+=")));
    selectShrink = make("actionSelectShrink", nullptr, QKeySequence(QStringLiteral("Ctrl+-")));
    selectLinked = make("actionSelectLinked", nullptr, QKeySequence(QStringLiteral("Ctrl+L")));
    selectByJoint = make("actionSelectByJoint", nullptr, QKeySequence(QStringLiteral("Ctrl+G")));
    lassoSelect = make("actionLassoSelect", "select-lasso", QKeySequence(Qt::Key_L));
    lassoSelect->setCheckable(true);
    ignoreBackFaces = make("actionIgnoreBackFaces", nullptr, {});
    ignoreBackFaces->setCheckable(true);
    ignoreBackFaces->setChecked(true);

    toolSelect = make("actionToolSelect", "tool-select", QKeySequence(Qt::Key_Q));
    toolMove = make("actionToolMove", "tool-move", QKeySequence(Qt::Key_W));
    toolPaint = make("actionToolPaintWeights", "tool-paint-weights", QKeySequence(Qt::Key_B));
    toolRotate = make("actionToolRotate", "tool-rotate", QKeySequence(Qt::Key_E));
    toolScale = make("actionToolScale", "tool-scale", QKeySequence(Qt::Key_R));
    toolVertex = make("actionToolVertex", "select-vertices", QKeySequence(Qt::Key_V));
    toolFace = make("actionToolFace", "select-faces", QKeySequence(Qt::Key_T));
    toolPrimitive = make("actionToolPrimitive", nullptr, QKeySequence(Qt::Key_C));
    toolLimits = make("actionToolLimits", "tool-limits", QKeySequence(Qt::Key_D));
    toolGroup = new QActionGroup(this);
    for (QAction *a : {toolSelect, toolMove, toolPaint, toolRotate, toolScale, toolVertex, toolFace,
                       toolPrimitive, toolLimits}) {
        a->setCheckable(true);
        toolGroup->addAction(a);
    }
    toolSelect->setChecked(true);

    weightsOff = make("actionWeightsOff", nullptr, QKeySequence(QStringLiteral("Alt+0")));
    weightsActiveJoint =
        make("actionWeightsActiveJoint", nullptr, QKeySequence(QStringLiteral("Alt+1")));
    weightsInfluenceCount =
        make("actionWeightsInfluenceCount", nullptr, QKeySequence(QStringLiteral("Alt+2")));
    weightDisplayGroup = new QActionGroup(this);
    for (QAction *a : {weightsOff, weightsActiveJoint, weightsInfluenceCount}) {
        a->setCheckable(true);
        weightDisplayGroup->addAction(a);
    }
    weightsOff->setChecked(true);

    mirrorX = make("actionMirrorX", nullptr, {});
    mirrorY = make("actionMirrorY", nullptr, {});
    mirrorZ = make("actionMirrorZ", nullptr, {});
    flattenX = make("actionFlattenX", nullptr, {});
    flattenY = make("actionFlattenY", nullptr, {});
    flattenZ = make("actionFlattenZ", nullptr, {});
    alignToSketch = make("actionAlignToSketch", nullptr, {});
    addPrimitive =
        make("actionAddPrimitive", nullptr, QKeySequence(QStringLiteral("Ctrl+Shift+P")));
    cursorToSelection =
        make("actionCursorToSelection", nullptr, QKeySequence(QStringLiteral("Shift+C")));
    extrude = make("actionExtrude", nullptr, QKeySequence(QStringLiteral("Shift+E")));
    duplicate = make("actionDuplicate", nullptr, QKeySequence(QStringLiteral("Ctrl+D")));
    deleteMesh = make("actionDeleteMesh", "edit-delete", {});
    weld = make("actionWeld", nullptr, QKeySequence(QStringLiteral("Ctrl+W")));
    snapTogether =
        make("actionSnapTogether", nullptr, QKeySequence(QStringLiteral("Ctrl+Shift+W")));
    unweld = make("actionUnweld", nullptr, QKeySequence(QStringLiteral("Ctrl+U")));
    reverseWinding = make("actionReverseWinding", nullptr, QKeySequence(QStringLiteral("Ctrl+R")));
    turnEdge = make("actionTurnEdge", nullptr, QKeySequence(QStringLiteral("Ctrl+T")));
    subdivide4 = make("actionSubdivide4", nullptr, QKeySequence(QStringLiteral("Ctrl+Shift+D")));
    subdivide3 = make("actionSubdivide3", nullptr, {});
    smoothAll = make("actionSmoothAll", nullptr, {});
    for (int g = 0; g <= 8; ++g) {
        QAction *a = make(qPrintable(QStringLiteral("actionSmoothingGroup%1").arg(g)), nullptr, {});
        a->setData(g);
        smoothingGroups << a;
    }
    projectFront = make("actionProjectFront", nullptr, {});
    projectSide = make("actionProjectSide", nullptr, {});
    projectTop = make("actionProjectTop", nullptr, {});

    about = make("actionAbout", "help-about", {});
    about->setMenuRole(QAction::AboutRole);
    shortcuts = make("actionShortcuts", "help-shortcuts", QKeySequence(Qt::Key_F1));
    pose = new PoseActions(window);
}

QAction *MainActions::make(const char *objectName, const char *icon, const QKeySequence &shortcut)
{
    auto *action = new QAction(m_window);
    action->setObjectName(QLatin1String(objectName));
    if (icon)
        action->setIcon(QIcon(QStringLiteral(":/icons/%1.svg").arg(QLatin1String(icon))));
    if (!shortcut.isEmpty())
        action->setShortcut(shortcut);
    // Menus show the shortcut next to the text (Qt shows it unless told otherwise).
    action->setShortcutVisibleInContextMenu(true);
    m_window->addAction(action);
    m_actions << action;
    return action;
}

QList<QAction *> MainActions::allActions() const
{
    return m_actions + pose->allActions();
}

void MainActions::buildMenus()
{
    QMenuBar *bar = m_window->menuBar();
    fileMenu = bar->addMenu(QString());
    fileMenu->setObjectName(QStringLiteral("menuFile"));
    fileMenu->addActions({newDocument, open});
    recentMenu = fileMenu->addMenu(QIcon(QStringLiteral(":/icons/document-recent.svg")), QString());
    recentMenu->setObjectName(QStringLiteral("menuRecent"));
    fileMenu->addSeparator();
    fileMenu->addActions({save, saveAs});
    fileMenu->addSeparator();
    fileMenu->addActions({importMesh, importReference});
    exportMenu = fileMenu->addMenu(QIcon(QStringLiteral(":/icons/document-export.svg")), QString());
    exportMenu->setObjectName(QStringLiteral("menuExport"));
    exportMenu->addActions({exportMs3d, exportGlb, exportGltf, exportX3d, exportBvh});
    exportMenu->addSeparator();
    exportMenu->addActions({exportObj, exportPly, exportObjPosed, exportPlyPosed});
    fileMenu->addSeparator();
    fileMenu->addAction(quit);

    editMenu = bar->addMenu(QString());
    editMenu->setObjectName(QStringLiteral("menuEdit"));
    editMenu->addActions({undo, redo});
    editMenu->addSeparator();
    editMenu->addActions({renameJoint, deleteJoint});
    editMenu->addSeparator();
    editMenu->addAction(preferences);

    viewMenu = bar->addMenu(QString());
    viewMenu->setObjectName(QStringLiteral("menuView"));
    viewMenu->addActions({viewQuad, viewFront, viewSide, viewTop, viewPerspective});
    viewMenu->addSeparator();
    viewMenu->addActions({maximiseView, frameAll, frameSelected});
    viewMenu->addSeparator();
    shadingMenu = viewMenu->addMenu(QIcon(QStringLiteral(":/icons/shading-solid.svg")), QString());
    shadingMenu->setObjectName(QStringLiteral("menuShading"));
    shadingMenu->addActions(
        {shadingSolid, shadingWireframe, shadingSolidWireframe, shadingXRay, shadingTextured});
    viewMenu->addActions({showGrid, showBones, bonesInFront});
    pose->addViewActions(viewMenu);
    weightDisplayMenu = viewMenu->addMenu(QString());
    weightDisplayMenu->setObjectName(QStringLiteral("menuWeightDisplay"));
    weightDisplayMenu->addActions({weightsOff, weightsActiveJoint, weightsInfluenceCount});
    viewMenu->addSeparator();
    panelsMenu = viewMenu->addMenu(QString());
    panelsMenu->setObjectName(QStringLiteral("menuPanels"));

    skeletonMenu = bar->addMenu(QString());
    skeletonMenu->setObjectName(QStringLiteral("menuSkeleton"));
    templateMenu =
        skeletonMenu->addMenu(QIcon(QStringLiteral(":/icons/hanim-template.svg")), QString());
    templateMenu->setObjectName(QStringLiteral("menuInsertTemplate"));
    templateMenu->addActions(insertTemplate);
    skeletonMenu->addAction(placeAtOrigin);
    skeletonMenu->addSeparator();
    skeletonMenu->addActions({addChildJoint, renameJoint, deleteJoint});
    skeletonMenu->addSeparator();
    skeletonMenu->addAction(mirrorMode);

    selectMenu = bar->addMenu(QString());
    selectMenu->setObjectName(QStringLiteral("menuSelect"));
    selectMenu->addActions({modeJoints, modeVertices, modeFaces});
    selectMenu->addSeparator();
    selectMenu->addActions({selectAll, selectNone, selectInvert});
    selectMenu->addSeparator();
    selectMenu->addActions({selectGrow, selectShrink, selectLinked, selectByJoint});
    selectMenu->addSeparator();
    selectMenu->addActions({lassoSelect, ignoreBackFaces});

    toolsMenu = bar->addMenu(QString());
    toolsMenu->setObjectName(QStringLiteral("menuTools"));
    toolsMenu->addActions({toolSelect, toolMove, toolRotate, toolScale, toolPaint, toolLimits});
    toolsMenu->addSeparator();
    toolsMenu->addActions({toolVertex, toolFace, toolPrimitive});

    meshMenu = bar->addMenu(QString());
    meshMenu->setObjectName(QStringLiteral("menuMesh"));
    meshMenu->addActions({addPrimitive, cursorToSelection});
    meshMenu->addSeparator();
    mirrorMenu = meshMenu->addMenu(QString());
    mirrorMenu->setObjectName(QStringLiteral("menuMirror"));
    mirrorMenu->addActions({mirrorX, mirrorY, mirrorZ});
    flattenMenu = meshMenu->addMenu(QString());
    flattenMenu->setObjectName(QStringLiteral("menuFlatten"));
    flattenMenu->addActions({flattenX, flattenY, flattenZ});
    meshMenu->addAction(alignToSketch);
    meshMenu->addSeparator();
    meshMenu->addActions({extrude, duplicate, deleteMesh});
    meshMenu->addSeparator();
    meshMenu->addActions({weld, snapTogether, unweld});
    meshMenu->addSeparator();
    meshMenu->addActions({reverseWinding, turnEdge, subdivide4, subdivide3});
    meshMenu->addSeparator();
    smoothingMenu = meshMenu->addMenu(QString());
    smoothingMenu->setObjectName(QStringLiteral("menuSmoothingGroup"));
    smoothingMenu->addActions(smoothingGroups);
    meshMenu->addAction(smoothAll);
    meshMenu->addSeparator();
    projectMenu = meshMenu->addMenu(QString());
    projectMenu->setObjectName(QStringLiteral("menuProjectUvs"));
    projectMenu->addActions({projectFront, projectSide, projectTop});

    pose->buildMenu(bar, nullptr);
    helpMenu = bar->addMenu(QString());
    helpMenu->setObjectName(QStringLiteral("menuHelp"));
    helpMenu->addActions({shortcuts, about});

    mainToolBar = m_window->addToolBar(QString());
    mainToolBar->setObjectName(QStringLiteral("mainToolBar"));
    mainToolBar->setIconSize(QSize(24, 24));
    mainToolBar->addActions({newDocument, open, save});
    mainToolBar->addSeparator();
    mainToolBar->addActions({undo, redo});
    mainToolBar->addSeparator();
    mainToolBar->addActions({importMesh, importReference});
    mainToolBar->addSeparator();
    pose->addToolBarActions(mainToolBar);
    mainToolBar->addActions({toolSelect, toolMove, toolRotate, toolScale, toolLimits, toolPaint});
    mainToolBar->addSeparator();
    mainToolBar->addActions({modeJoints, modeVertices, modeFaces, lassoSelect});
    mainToolBar->addSeparator();
    m_templateButton = new QToolButton(mainToolBar);
    m_templateButton->setObjectName(QStringLiteral("templateButton"));
    m_templateButton->setMenu(templateMenu);
    m_templateButton->setPopupMode(QToolButton::InstantPopup);
    m_templateButton->setIcon(QIcon(QStringLiteral(":/icons/hanim-template.svg")));
    mainToolBar->addWidget(m_templateButton);
    mainToolBar->addActions({placeAtOrigin, addChildJoint, mirrorMode});
    mainToolBar->addSeparator();
    mainToolBar->addActions({viewQuad, frameAll});
    retranslate();
}

void MainActions::retranslate()
{
    newDocument->setText(tr("&New"));
    newDocument->setStatusTip(tr("Start an empty project"));
    open->setText(tr("&Open…"));
    open->setStatusTip(tr("Open a project or a mesh"));
    save->setText(tr("&Save"));
    save->setStatusTip(tr("Save the project as MilkShape 3D (.ms3d)"));
    saveAs->setText(tr("Save &As…"));
    importMesh->setText(tr("&Import Mesh…"));
    importMesh->setStatusTip(
        tr("Replace the mesh with one from an OBJ, OFF, PLY, STL or MS3D file"));
    importReference->setText(tr("Import &Reference Image…"));
    importReference->setStatusTip(
        tr("Put a sketch behind the model in the front, side or top view"));
    exportMs3d->setText(tr("&MilkShape 3D (compatible)…"));
    exportMs3d->setStatusTip(tr("Write an .ms3d file every MilkShape 3D reader accepts"));
    exportObj->setText(tr("Wavefront &OBJ…"));
    exportPly->setText(tr("Stanford &PLY…"));
    exportObjPosed->setText(tr("OBJ in the Current &Pose…"));
    exportPlyPosed->setText(tr("PLY in the Current P&ose…"));
    exportGlb->setText(tr("glTF &Binary (.glb)…"));
    exportGlb->setStatusTip(tr("The whole rig for game engines, three.js and Blender: mesh, "
                               "skeleton, weights, materials, keys"));
    exportGltf->setText(tr("glTF (.gltf + .&bin)…"));
    exportX3d->setText(tr("X3D H-Anim &Humanoid…"));
    exportX3d->setStatusTip(tr("An X3D 4.0 H-Anim humanoid with its joint limits and skin"));
    exportBvh->setText(tr("&BVH Motion…"));
    exportBvh->setStatusTip(tr("The skeleton and its keyframes as BVH motion"));
    clearRecent->setText(tr("&Clear List"));
    quit->setText(tr("&Quit"));

    undo->setText(tr("&Undo"));
    redo->setText(tr("&Redo"));
    deleteJoint->setText(tr("&Delete Joint"));
    deleteJoint->setStatusTip(tr("Remove the selected joints; their children move to the parent"));
    renameJoint->setText(tr("Re&name Joint"));
    preferences->setText(tr("&Preferences…"));

    viewQuad->setText(tr("&Quad View"));
    viewFront->setText(tr("&Front View"));
    viewSide->setText(tr("&Side View"));
    viewTop->setText(tr("&Top View"));
    viewPerspective->setText(tr("&Perspective View"));
    maximiseView->setText(tr("&Maximise View Under Cursor"));
    frameAll->setText(tr("Frame &All"));
    frameSelected->setText(tr("Frame Se&lected"));
    showGrid->setText(tr("Show &Grid"));
    showBones->setText(tr("Show &Bones"));
    bonesInFront->setText(tr("Bones in &Front"));
    bonesInFront->setStatusTip(tr("Draw the skeleton over the mesh in every shading mode"));
    shadingSolid->setText(tr("&Solid"));
    shadingWireframe->setText(tr("&Wireframe"));
    shadingSolidWireframe->setText(tr("Solid + W&ireframe"));
    shadingXRay->setText(tr("&X-Ray"));
    shadingTextured->setText(tr("&Textured"));
    shadingTextured->setStatusTip(tr("Draw the mesh with its materials' colours and textures"));

    for (QAction *a : insertTemplate) {
        const QString id = a->data().toString();
        if (id == QLatin1String("loa1"))
            a->setText(tr("LOA &1"));
        else if (id == QLatin1String("loa2"))
            a->setText(tr("LOA &2"));
        else if (id == QLatin1String("loa3"))
            a->setText(tr("LOA &3"));
        else if (id == QLatin1String("paper14"))
            a->setText(tr("&Paper (14 joints)"));
        else
            a->setText(id);
    }
    placeAtOrigin->setText(tr("&Place at Origin (H-Anim)"));
    placeAtOrigin->setStatusTip(
        tr("Scale and move the model and skeleton into the H-Anim frame, fitting the skeleton to "
           "the mesh"));
    addChildJoint->setText(tr("Add &Child Joint"));
    mirrorMode->setText(tr("&Mirror Mode"));
    mirrorMode->setStatusTip(
        tr("Edits of l_ joints also change their r_ partners, mirrored across X"));

    modeJoints->setText(tr("Select &Joints"));
    modeJoints->setStatusTip(tr("Clicks and boxes select joints"));
    modeVertices->setText(tr("Select &Vertices"));
    modeVertices->setStatusTip(tr("Clicks and boxes select mesh vertices"));
    modeFaces->setText(tr("Select &Faces"));
    modeFaces->setStatusTip(tr("Clicks and boxes select mesh faces"));
    selectAll->setText(tr("Select &All"));
    selectNone->setText(tr("Select &None"));
    selectInvert->setText(tr("&Invert Selection"));
    selectGrow->setText(tr("&Grow Selection"));
    selectShrink->setText(tr("&Shrink Selection"));
    selectLinked->setText(tr("Select &Linked"));
    selectLinked->setStatusTip(tr("Extend the selection to the whole connected parts"));
    selectByJoint->setText(tr("Select Vertices of &Active Joint"));
    selectByJoint->setStatusTip(
        tr("Select the vertices the active joint influences above the threshold of the "
           "Weights panel"));
    weightsOff->setText(tr("&No Weights"));
    weightsActiveJoint->setText(tr("Weights of the &Current Joint"));
    weightsActiveJoint->setStatusTip(
        tr("Colour the mesh by the current joint's weights: blue 0 %, red 100 %, magenta "
           "unweighted"));
    weightsInfluenceCount->setText(tr("&Influence Count"));
    weightsInfluenceCount->setStatusTip(
        tr("Colour each vertex by how many joints move it: blue 1, green 2, yellow 3, red 4, "
           "magenta none"));
    lassoSelect->setText(tr("&Lasso"));
    lassoSelect->setStatusTip(tr("Drag a free-hand outline instead of a box to select"));
    ignoreBackFaces->setText(tr("Ignore &Back Faces"));
    ignoreBackFaces->setStatusTip(
        tr("Boxes and clicks skip vertices and faces that face away from the camera"));

    mirrorX->setText(tr("Across &X"));
    mirrorY->setText(tr("Across &Y"));
    mirrorZ->setText(tr("Across &Z"));
    flattenX->setText(tr("Along &X"));
    flattenY->setText(tr("Along &Y"));
    flattenZ->setText(tr("Along &Z"));
    alignToSketch->setText(tr("&Align to Sketch Plane"));
    alignToSketch->setStatusTip(tr("Put the selection into the plane of the front, side or top "
                                   "view under the cursor, through the 3D cursor"));
    addPrimitive->setText(tr("Add &Primitive…"));
    addPrimitive->setStatusTip(tr("Add a sphere, geosphere, box, cylinder or plane"));
    cursorToSelection->setText(tr("&Cursor to Selection"));
    extrude->setText(tr("&Extrude"));
    extrude->setStatusTip(tr("Pull the selected faces out by the distance of the Transform "
                             "panel, with walls along their border"));
    duplicate->setText(tr("&Duplicate"));
    deleteMesh->setText(tr("De&lete Selection"));
    deleteMesh->setStatusTip(tr("Delete the selected vertices or faces"));
    weld->setText(tr("&Weld Together"));
    snapTogether->setText(tr("S&nap Together"));
    unweld->setText(tr("&Unweld"));
    reverseWinding->setText(tr("&Reverse Winding"));
    turnEdge->setText(tr("&Turn Edge"));
    turnEdge->setStatusTip(tr("Turn the edge shared by the two selected faces"));
    subdivide4->setText(tr("Subdivide in &4"));
    subdivide3->setText(tr("Subdivide in &3"));
    smoothAll->setText(tr("Smooth &All Normals"));
    for (QAction *a : std::as_const(smoothingGroups)) {
        const int g = a->data().toInt();
        a->setText(g == 0 ? tr("&Flat (0)") : tr("Group &%1").arg(g));
    }
    projectFront->setText(tr("From &Front"));
    projectSide->setText(tr("From &Side"));
    projectTop->setText(tr("From &Top"));

    about->setText(tr("&About Marionette"));
    shortcuts->setText(tr("&Keyboard Shortcuts"));
    pose->retranslate();

    // Tooltips repeat the text and show the shortcut (toolbar buttons have no other hint).
    for (QAction *a : allActions()) {
        QString text = a->text().remove(QLatin1Char('&')).remove(QStringLiteral("…"));
        if (!a->shortcut().isEmpty())
            text = tr("%1 (%2)").arg(text, a->shortcut().toString(QKeySequence::NativeText));
        a->setToolTip(text);
    }

    if (!fileMenu)
        return;
    fileMenu->setTitle(tr("&File"));
    recentMenu->setTitle(tr("Open &Recent"));
    exportMenu->setTitle(tr("&Export"));
    editMenu->setTitle(tr("&Edit"));
    viewMenu->setTitle(tr("&View"));
    shadingMenu->setTitle(tr("S&hading"));
    panelsMenu->setTitle(tr("&Panels"));
    skeletonMenu->setTitle(tr("&Skeleton"));
    templateMenu->setTitle(tr("&Insert H-Anim Template"));
    selectMenu->setTitle(tr("Se&lect"));
    weightDisplayMenu->setTitle(tr("&Weights"));
    toolsMenu->setTitle(tr("&Tools"));
    meshMenu->setTitle(tr("&Mesh"));
    mirrorMenu->setTitle(tr("&Mirror"));
    flattenMenu->setTitle(tr("&Flatten"));
    smoothingMenu->setTitle(tr("Smoothing &Group"));
    projectMenu->setTitle(tr("&Project UVs from View"));
    helpMenu->setTitle(tr("&Help"));
    mainToolBar->setWindowTitle(tr("Main Toolbar"));
    m_templateButton->setToolTip(tr("Insert H-Anim Template"));
}

} // namespace marionette
