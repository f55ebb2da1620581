#pragma once

#include <QKeySequence>
#include <QList>
#include <QObject>

class QAction;
class QActionGroup;
class QMainWindow;
class QMenu;
class QToolBar;
class QToolButton;

namespace marionette {

class PoseActions;

/// Every action of the main window with its icon, shortcut and object name ("actionSave", ...,
/// so tests find them with findChild), the menus and the main toolbar. retranslate() sets all
/// texts again after a language switch. The window connects the actions to what they do.
class MainActions : public QObject
{
    Q_OBJECT

public:
    explicit MainActions(QMainWindow *window);

    /// Builds the menu bar and the main toolbar (once).
    void buildMenus();
    /// Sets every text, tooltip and menu title in the current language.
    void retranslate();

    // File
    QAction *newDocument, *open, *save, *saveAs, *importMesh, *importReference;
    QAction *exportMs3d, *exportObj, *exportPly, *exportObjPosed, *exportPlyPosed, *quit;
    QAction *exportGlb, *exportGltf, *exportX3d, *exportBvh;
    QAction *clearRecent;
    // Edit
    QAction *undo, *redo, *deleteJoint, *renameJoint, *preferences;
    // View
    QAction *viewQuad, *viewFront, *viewSide, *viewTop, *viewPerspective, *maximiseView;
    QAction *frameAll, *frameSelected, *showGrid, *showBones, *bonesInFront;
    QAction *shadingSolid, *shadingWireframe, *shadingSolidWireframe, *shadingXRay;
    QAction *shadingTextured;
    QActionGroup *viewGroup, *shadingGroup;
    // Skeleton: one insert action per template (data() = template id).
    QList<QAction *> insertTemplate;
    QAction *placeAtOrigin, *addChildJoint, *mirrorMode;
    // Select
    QAction *modeJoints, *modeVertices, *modeFaces;
    QActionGroup *modeGroup;
    QAction *selectAll, *selectNone, *selectInvert, *selectGrow, *selectShrink, *selectLinked;
    QAction *selectByJoint, *lassoSelect, *ignoreBackFaces;
    // Tools (texts come from the tools; the window sets them).
    QAction *toolSelect, *toolMove, *toolPaint, *toolLimits;
    QAction *toolRotate, *toolScale, *toolVertex, *toolFace, *toolPrimitive;
    // Mesh (modelling on the vertex or face selection).
    QAction *mirrorX, *mirrorY, *mirrorZ, *flattenX, *flattenY, *flattenZ, *alignToSketch;
    QAction *addPrimitive, *cursorToSelection;
    QAction *extrude, *duplicate, *deleteMesh, *weld, *snapTogether, *unweld;
    QAction *reverseWinding, *turnEdge, *subdivide4, *subdivide3, *smoothAll;
    /// Smoothing groups 0 (flat) to 8 (data() = the group).
    QList<QAction *> smoothingGroups;
    QAction *projectFront, *projectSide, *projectTop;
    // View ▸ Weights
    QAction *weightsOff, *weightsActiveJoint, *weightsInfluenceCount;
    QActionGroup *weightDisplayGroup;
    QActionGroup *toolGroup;
    // Pose menu, pose mode, limit gizmo toggles.
    PoseActions *pose;
    // Help
    QAction *about, *shortcuts;

    QMenu *fileMenu = nullptr, *recentMenu = nullptr, *exportMenu = nullptr, *editMenu = nullptr;
    QMenu *viewMenu = nullptr, *shadingMenu = nullptr, *panelsMenu = nullptr;
    QMenu *skeletonMenu = nullptr, *templateMenu = nullptr, *toolsMenu = nullptr;
    QMenu *selectMenu = nullptr, *weightDisplayMenu = nullptr;
    QMenu *meshMenu = nullptr, *mirrorMenu = nullptr, *flattenMenu = nullptr;
    QMenu *smoothingMenu = nullptr, *projectMenu = nullptr;
    QMenu *helpMenu = nullptr;
    QToolBar *mainToolBar = nullptr;

    /// Every action that has a shortcut, in menu order (for the keyboard shortcuts dialog).
    QList<QAction *> allActions() const;

private:
    QAction *make(const char *objectName, const char *icon, const QKeySequence &shortcut);

    QMainWindow *m_window;
    QList<QAction *> m_actions;
    QToolButton *m_templateButton = nullptr;
};

} // namespace marionette
