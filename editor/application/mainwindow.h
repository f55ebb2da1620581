#pragma once

#include "editor/application/editorstate.h"
#include "model/io/fileformat.h"
#include "model/referenceimage.h"

#include <QMainWindow>

class QDockWidget;
class QLabel;
class QUndoView;

namespace marionette {

class AbstractTool;
class Autosave;
class Document;
class EditorState;
class FileController;
class JointInspector;
class LanguageManager;
class GroupsPanel;
class MaterialsPanel;
class ModellingController;
class TransformPanel;
class UvEditorPanel;
class TransformTool;
class MainActions;
class OutlinerPanel;
class PoseWorkspace;
class RecentFiles;
class ReferenceImagesPanel;
class SelectionController;
class SkeletonController;
class UserPrompts;
class WeightPaintTool;
class WeightsController;
class WeightsPanel;
class BrushPanel;
class ViewportWidget;
struct Preferences;

/// The editor window: the 3D views in the middle, the skeleton outliner on the left, the joint
/// inspector on the right, undo history and reference images tabbed below it; menus, toolbar,
/// status bar; file handling, autosave and recovery, language switching. Layout and recent files
/// persist in QSettings. Tests drive it through its actions and the seams below (file
/// functions that take a path; prompts() to answer dialogs).
class MainWindow : public QMainWindow
{
    Q_OBJECT

public:
    /// Opens with the sample humanoid. `languages` may be null (no language switching).
    explicit MainWindow(LanguageManager *languages = nullptr, QWidget *parent = nullptr);
    ~MainWindow() override;

    Document *document() const { return m_document; }
    EditorState *editorState() const { return m_state; }
    ViewportWidget *viewport() const { return m_viewport; }
    MainActions *actions() const { return m_actions; }
    OutlinerPanel *outliner() const { return m_outliner; }
    JointInspector *inspector() const { return m_inspector; }
    ReferenceImagesPanel *referenceImagesPanel() const { return m_referencePanel; }
    QUndoView *undoView() const { return m_undoView; }
    FileController *files() const { return m_files; }
    SkeletonController *skeleton() const { return m_skeleton; }
    SelectionController *selection() const { return m_selection; }
    WeightsController *weights() const { return m_weights; }
    ModellingController *modelling() const { return m_modelling; }
    TransformPanel *transformPanel() const { return m_transformPanel; }
    GroupsPanel *groupsPanel() const { return m_groupsPanel; }
    MaterialsPanel *materialsPanel() const { return m_materialsPanel; }
    UvEditorPanel *uvEditor() const { return m_uvEditor; }
    /// Pose mode's controllers, tools and panels.
    PoseWorkspace *posing() const { return m_posing; }
    WeightsPanel *weightsPanel() const { return m_weightsPanel; }
    BrushPanel *brushPanel() const { return m_brushPanel; }
    Autosave *autosave() const { return m_autosave; }
    RecentFiles *recentFiles() const { return m_recent; }
    /// Dialogs go through this; tests install handlers to answer them.
    UserPrompts *prompts() const { return m_prompts; }

    // The file seams (the menu actions call these after their dialogs). All return success.
    bool openFile(const QString &path);
    bool importFile(const QString &path);
    bool importReferenceImage(const QString &path, ReferenceView view);
    bool saveAs(const QString &path);
    bool exportAs(const QString &path, const WriteOptions &options);

    /// Offers to recover what crashed sessions autosaved (called once the window is shown); true
    /// when one was recovered.
    bool offerRecovery();
    /// Starts autosaving with the interval from the preferences (once the window is shown).
    void startAutosave();

    /// Applies and stores new preferences (what the Preferences dialog does on OK): the language
    /// switches live, the autosave interval changes.
    void setPreferences(const Preferences &preferences);

    /// The text of the status bar's hover and tool fields (for tests).
    QString hoverText() const;
    QString toolText() const;
    /// The status bar's selection summary ("3 of 18 joints selected").
    QString selectionText() const;
    /// The status bar's autosave warning: empty while autosave works.
    QString autosaveWarning() const;

protected:
    void closeEvent(QCloseEvent *event) override;
    void changeEvent(QEvent *event) override;
    void dragEnterEvent(QDragEnterEvent *event) override;
    void dropEvent(QDropEvent *event) override;

private Q_SLOTS:
    /// Imports dropped files (meshes, projects, images) once the drop has returned.
    void importDroppedFiles(const QStringList &paths);

private:
    void createDocks();
    void connectActions();
    void connectState();
    void retranslateUi();
    void updateTitle();
    void updateRecentMenu();
    void updateActionStates();
    void updateUndoTexts();
    void updateToolText();
    /// Undo, redo, save, open and the rest wait while a tool drags (Document::isInteracting).
    void updateInteractionLock();
    void updateHistoryNote();
    void activateTool(AbstractTool *tool);
    /// The Move action's tool: joints in joint mode, the mesh selection otherwise.
    AbstractTool *moveToolForMode() const;
    /// The Rotate action's tool: joints in pose mode, the mesh selection otherwise.
    AbstractTool *rotateToolForMode() const;
    void updateRotateActionText();
    void showPrimitiveDialog();
    /// Pose mode on or off: the Rotate tool takes the Move tool's place, and back.
    void poseModeChanged(bool on);
    void connectPoseActions();
    void showPreferences();
    void showShortcuts();
    void showAbout();
    void readSettings();
    void writeSettings();
    void applyPreferences();

    Document *m_document;
    EditorState *m_state;
    UserPrompts *m_prompts;
    RecentFiles *m_recent;
    Autosave *m_autosave;
    FileController *m_files;
    SkeletonController *m_skeleton;
    SelectionController *m_selection;
    WeightsController *m_weights;
    WeightsPanel *m_weightsPanel;
    BrushPanel *m_brushPanel;
    QDockWidget *m_weightsDock;
    QDockWidget *m_brushDock;
    LanguageManager *m_languages;
    MainActions *m_actions;
    ViewportWidget *m_viewport;
    OutlinerPanel *m_outliner;
    JointInspector *m_inspector;
    ReferenceImagesPanel *m_referencePanel;
    QUndoView *m_undoView;
    QWidget *m_historyPanel;
    QDockWidget *m_outlinerDock;
    QDockWidget *m_inspectorDock;
    QDockWidget *m_historyDock;
    QDockWidget *m_referenceDock;
    QLabel *m_hoverLabel;
    QLabel *m_toolLabel;
    QLabel *m_selectionLabel;
    QLabel *m_autosaveLabel;
    QLabel *m_historyNote;
    AbstractTool *m_selectTool;
    AbstractTool *m_moveTool;
    WeightPaintTool *m_paintTool;
    ModellingController *m_modelling;
    TransformPanel *m_transformPanel;
    QDockWidget *m_transformDock;
    GroupsPanel *m_groupsPanel;
    MaterialsPanel *m_materialsPanel;
    QDockWidget *m_groupsDock;
    QDockWidget *m_materialsDock;
    UvEditorPanel *m_uvEditor;
    QDockWidget *m_uvDock;
    TransformTool *m_moveMeshTool;
    TransformTool *m_rotateTool;
    TransformTool *m_scaleTool;
    AbstractTool *m_vertexTool;
    AbstractTool *m_faceTool;
    AbstractTool *m_primitiveTool;
    /// The Delete action's joint-mode texts (it deletes the mesh selection in the other modes).
    QString m_deleteJointText, m_deleteJointTip;
    PoseWorkspace *m_posing;
    QLabel *m_modeLabel;
};

} // namespace marionette
