#pragma once

#include "model/jointid.h"
#include "model/modelling/meshedits.h"
#include "model/modelling/vertextransforms.h"
#include "model/weights/weightbrushsettings.h"

#include <Eigen/Core>
#include <QColor>
#include <QObject>
#include <QPolygonF>
#include <QSet>
#include <QString>

#include <optional>
#include <vector>

namespace marionette {

class Document;
class AbstractTool;
class PosedMesh;

/// How the viewport draws the mesh.
enum class ShadingMode { Solid, Wireframe, SolidWireframe, XRay, Textured };

/// The four views of the quad layout.
enum class ViewKind { Front, Side, Top, Perspective };

/// What the views colour the mesh with: nothing, the heat map of the current joint's weights
/// (blue 0 → red 1, unweighted vertices magenta), or how many joints influence each vertex.
enum class WeightDisplay { Off, ActiveJoint, InfluenceCount };

/// What clicks and boxes select: joints (the skeleton), mesh vertices or mesh faces.
enum class SelectionMode { Joints, Vertices, Faces };

/// A shape a tool draws over one view in its pixel coordinates (origin top-left): the rubber
/// band of a box or lasso selection, the weight brush's circle. Empty path: nothing.
struct ToolOverlay
{
    ViewKind view = ViewKind::Perspective;
    QPolygonF path;
    bool closed = true;
    QColor color = QColor(255, 255, 255);
};

/// How the Move, Rotate and Scale tools, the Transform panel and the Mesh menu transform the
/// selection: the pivot, grid snapping, and how far and which way Extrude goes.
struct TransformSettings
{
    /// Selection centre, origin, or the 3D cursor (TransformPivot::Point).
    TransformPivot pivot = TransformPivot::SelectionCentre;
    /// Grid snapping: the step in model units, 0 = off.
    double gridStep = 0.0;
    double extrudeDistance = 0.1;
    ExtrudeDirection extrudeDirection = ExtrudeDirection::FaceNormals;
    friend bool operator==(const TransformSettings &, const TransformSettings &) = default;
};

/// A part of the pose gizmo or of the limit gizmo that the cursor is over or that a tool drags:
/// `kind` says which gizmo part (see RotateGizmo::Part and LimitGizmo::Handle), `index` which one
/// of its kind (an axis, a rim handle). Invalid (joint invalid) when nothing.
struct GizmoPartRef
{
    JointId joint;
    int kind = -1;
    int index = -1;

    bool isValid() const { return joint.isValid() && kind >= 0; }
    friend bool operator==(const GizmoPartRef &, const GizmoPartRef &) = default;
};

/// Which joints get their limit gizmo drawn.
enum class LimitGizmoDisplay { Off, Selected, All };

/// Editor-wide state shared by the main window, the panels, the tools and the viewport: the
/// current document, the joint selection, hover, mirror mode, shading and the active tool.
/// Not part of the document (not saved, not undone).
class EditorState : public QObject
{
    Q_OBJECT

public:
    explicit EditorState(QObject *parent = nullptr);

    Document *document() const { return m_document; }
    void setDocument(Document *document);
    /// The document's mesh as drawn (skinned in the current pose): what tools pick and paint on.
    PosedMesh *posedMesh() const { return m_posedMesh; }

    const std::vector<JointId> &selectedJoints() const { return m_selection; }
    /// The joint the inspector shows: the last one selected, or invalid.
    JointId currentJoint() const { return m_selection.empty() ? JointId{} : m_selection.back(); }
    bool isSelected(JointId id) const;
    void setSelection(std::vector<JointId> joints);
    void selectJoint(JointId id, bool addToSelection = false);
    void clearSelection();

    JointId hoveredJoint() const { return m_hovered; }
    void setHoveredJoint(JointId id);

    /// Mirror mode: edits of an l_ joint are applied, mirrored across X, to its r_ partner.
    bool mirrorMode() const { return m_mirror; }
    void setMirrorMode(bool on);

    ShadingMode shadingMode() const { return m_shading; }
    void setShadingMode(ShadingMode mode);

    AbstractTool *activeTool() const { return m_tool; }
    void setActiveTool(AbstractTool *tool);

    SelectionMode selectionMode() const { return m_selectionMode; }
    void setSelectionMode(SelectionMode mode);
    /// Dragging selects with a free-hand lasso instead of a box.
    bool lassoSelect() const { return m_lasso; }
    void setLassoSelect(bool on);
    /// Box, lasso and clicks skip vertices and faces that face away from the camera.
    bool ignoreBackFaces() const { return m_ignoreBackFaces; }
    void setIgnoreBackFaces(bool on);

    WeightDisplay weightDisplay() const { return m_weightDisplay; }
    void setWeightDisplay(WeightDisplay display);

    /// The weight brush: its settings (radius in model units is set per stroke) and its radius
    /// in screen pixels, what the user chooses.
    const WeightBrushSettings &brushSettings() const { return m_brush; }
    void setBrushSettings(const WeightBrushSettings &settings);
    double brushPixelRadius() const { return m_brushPixels; }
    void setBrushPixelRadius(double pixels);

    /// Joints whose weights the brush and the weight tools leave alone (not saved).
    const QSet<JointId> &lockedJoints() const { return m_locked; }
    bool isJointLocked(JointId joint) const { return m_locked.contains(joint); }
    void setJointLocked(JointId joint, bool locked);

    /// The weight from which a vertex counts as a joint's (Select Assigned, select by joint).
    double weightThreshold() const { return m_weightThreshold; }
    void setWeightThreshold(double threshold);

    /// The 3D cursor: where the Vertex tool puts vertices in depth, where primitives go, and a
    /// pivot. Starts at the origin; each new vertex moves it there (Mesh > Cursor to Selection
    /// and the Transform panel set it too). Drawn as a small cross in every view.
    Eigen::Vector3d cursor3d() const { return m_cursor; }
    void setCursor3d(const Eigen::Vector3d &position);

    const TransformSettings &transformSettings() const { return m_transform; }
    void setTransformSettings(const TransformSettings &settings);
    /// The model's transform options for the current settings (the cursor as the pivot point;
    /// `snapAxes` all three).
    TransformOptions transformOptions() const;
    /// Pose mode: the Rotate tool and IK pose joints; rest editing (the Move tool) waits. The
    /// pose stays when the mode is left (it is document data).
    bool poseMode() const { return m_poseMode; }
    void setPoseMode(bool on);
    /// Posing clamps angles to the joints' limits (DofLimits::project); on by default.
    bool respectLimits() const { return m_respectLimits; }
    void setRespectLimits(bool on);
    /// Limit gizmos in the views: none, the current joint's, or every joint's. Tools that edit
    /// limits show the current joint's whatever this says (limitGizmoJoints()).
    LimitGizmoDisplay limitGizmoDisplay() const { return m_limitDisplay; }
    void setLimitGizmoDisplay(LimitGizmoDisplay display);
    /// The joints whose limit gizmo is drawn now.
    std::vector<JointId> limitGizmoJoints() const;
    /// Set by a tool that needs the current joint's limit gizmo (the Limits tool).
    void setLimitGizmoForced(bool on);
    /// The rotate gizmo (axis rings and trackball) at the current joint (the Rotate tool).
    bool rotateGizmoVisible() const { return m_rotateGizmo; }
    void setRotateGizmoVisible(bool on);
    /// The gizmo part under the cursor and the one being dragged (highlighted).
    const GizmoPartRef &hoveredGizmoPart() const { return m_hoveredPart; }
    const GizmoPartRef &activeGizmoPart() const { return m_activePart; }
    void setHoveredGizmoPart(const GizmoPartRef &part);
    void setActiveGizmoPart(const GizmoPartRef &part);
    /// While a limit handle is dragged the gizmo keeps the frame it had at the press (the joint is
    /// posed at the bound meanwhile, which would turn the frame under the cursor): the pose
    /// angles the gizmo is drawn about, for `joint`. Empty: the joint's current pose.
    const std::optional<Eigen::Vector3d> &limitGizmoReference() const { return m_limitReference; }
    void setLimitGizmoReference(const std::optional<Eigen::Vector3d> &angles);

    /// Joints IK keeps in place (the Pin toggle; not saved).
    const QSet<JointId> &pinnedJoints() const { return m_pinned; }
    bool isJointPinned(JointId joint) const { return m_pinned.contains(joint); }
    void setJointPinned(JointId joint, bool pinned);
    /// IK pins the feet (the ankles not above the dragged joint) as well as the pinned joints.
    bool pinFeet() const { return m_pinFeet; }
    void setPinFeet(bool on);
    /// Most joints IK moves above the dragged one; 0: up to the first pinned joint.
    int ikChainLength() const { return m_ikChainLength; }
    void setIkChainLength(int joints);

    /// The reach envelope drawn as a point cloud (model space); empty: none.
    const std::vector<Eigen::Vector3f> &reachCloud() const { return m_reach; }
    void setReachCloud(std::vector<Eigen::Vector3f> points);
    /// The reach envelope's voxel hull as triangles (3 corners each, model space, counter-clockwise
    /// from outside); empty: none. Drawn instead of the cloud when set.
    const std::vector<Eigen::Vector3f> &reachHull() const { return m_reachHull; }
    void setReachHull(std::vector<Eigen::Vector3f> triangles);
    /// DH frames drawn as axis triads (world matrices, base first); empty: none.
    const std::vector<Eigen::Matrix4d> &dhFrames() const { return m_dhFrames; }
    void setDhFrames(std::vector<Eigen::Matrix4d> frames);

    const ToolOverlay &toolOverlay() const { return m_overlay; }
    /// What the active tool draws over a view (an empty path clears it).
    void setToolOverlay(const ToolOverlay &overlay);
    void clearToolOverlay();

    /// One line for the status bar: what is under the cursor / what the tool does.
    QString statusMessage() const { return m_status; }
    void setStatusMessage(const QString &message);

Q_SIGNALS:
    void documentChanged(marionette::Document *document);
    void selectionChanged();
    void hoveredJointChanged(marionette::JointId id);
    void mirrorModeChanged(bool on);
    void shadingModeChanged(marionette::ShadingMode mode);
    void activeToolChanged(marionette::AbstractTool *tool);
    void selectionModeChanged(marionette::SelectionMode mode);
    void selectionOptionsChanged();
    void toolOverlayChanged();
    void lockedJointsChanged();
    void weightDisplayChanged(marionette::WeightDisplay display);
    void brushSettingsChanged();
    void statusMessageChanged(const QString &message);
    void cursor3dChanged();
    void transformSettingsChanged();
    void poseModeChanged(bool on);
    /// Respect limits, pins, pin feet, chain length.
    void poseOptionsChanged();
    /// Anything the pose and limit gizmos draw from the state (visibility, hover, drag).
    void gizmosChanged();
    void reachCloudChanged();
    void dhFramesChanged();

private:
    Document *m_document = nullptr;
    PosedMesh *m_posedMesh;
    std::vector<JointId> m_selection;
    JointId m_hovered;
    bool m_mirror = false;
    ShadingMode m_shading = ShadingMode::Solid;
    AbstractTool *m_tool = nullptr;
    QString m_status;
    SelectionMode m_selectionMode = SelectionMode::Joints;
    bool m_lasso = false;
    bool m_ignoreBackFaces = true;
    double m_weightThreshold = 0.0;
    QSet<JointId> m_locked;
    WeightDisplay m_weightDisplay = WeightDisplay::Off;
    WeightBrushSettings m_brush;
    double m_brushPixels = 40.0;
    ToolOverlay m_overlay;
    Eigen::Vector3d m_cursor = Eigen::Vector3d::Zero();
    TransformSettings m_transform;
    bool m_poseMode = false;
    bool m_respectLimits = true;
    LimitGizmoDisplay m_limitDisplay = LimitGizmoDisplay::Off;
    bool m_limitForced = false;
    bool m_rotateGizmo = false;
    GizmoPartRef m_hoveredPart;
    GizmoPartRef m_activePart;
    std::optional<Eigen::Vector3d> m_limitReference;
    QSet<JointId> m_pinned;
    bool m_pinFeet = true;
    int m_ikChainLength = 0;
    std::vector<Eigen::Vector3f> m_reach;
    std::vector<Eigen::Vector3f> m_reachHull;
    std::vector<Eigen::Matrix4d> m_dhFrames;
};

} // namespace marionette
