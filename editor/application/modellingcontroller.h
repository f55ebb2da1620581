#pragma once

#include "model/modelling/mesheditresult.h"
#include "model/modelling/primitives.h"
#include "model/modelling/topologyedits.h"
#include "model/modelling/vertextransforms.h"
#include "model/referenceimage.h"

#include <Eigen/Core>
#include <QObject>
#include <QString>

#include <vector>

namespace marionette {

class EditorState;

/// Which primitive the Primitives dialog and tool make, with every kind's parameters (the
/// dialog keeps them between uses).
struct PrimitiveRequest
{
    enum class Kind { Sphere, GeoSphere, Box, Cylinder, Plane };
    Kind kind = Kind::Sphere;
    SphereParameters sphere;
    GeoSphereParameters geoSphere;
    CylinderParameters cylinder;
    PlaneParameters plane;
    PrimitivePlacement placement;
};

/// Why the request cannot be built (translated), empty when it can: the parameters of its kind
/// (primitiveProblem) and the placement (placementProblem).
QString primitiveRequestProblem(const PrimitiveRequest &request);

/// The Mesh menu and the Transform panel: turns modelling operations (model/modelling/) on the
/// current vertex or face selection into one EditMeshCommand each, selects what the operation
/// says afterwards, and reports a refusal with the operation's own message (message()), never
/// applying it.
class ModellingController : public QObject
{
    Q_OBJECT

public:
    explicit ModellingController(EditorState *state, QObject *parent = nullptr);

    /// Pushes `result` as one undo step and selects its vertices and faces. A refusal (or a
    /// command refused by the document) is reported through message() and changes nothing;
    /// false then, and for an edit that changes nothing.
    bool apply(MeshEditResult result);

    /// What the transforms work on: the selected vertices (vertex mode, or any mode with a
    /// vertex selection) or the corners of the selected faces (face mode), source vertices.
    std::vector<int> selectedVertices() const;
    /// The selected faces (face mode) or the faces a vertex selection covers.
    std::vector<int> selectedFaces() const;

    // Transforms by numbers (the Transform panel), about the pivot of the transform settings.
    bool moveBy(const Eigen::Vector3d &delta);
    bool rotateBy(const Eigen::Vector3d &degrees);
    bool scaleBy(const Eigen::Vector3d &factors);
    bool mirror(Axis axis);
    bool flatten(Axis axis);
    /// Puts the selection into the plane of `view` through the 3D cursor.
    bool alignToSketchPlane(ReferenceView view);
    /// Moves the 3D cursor to the centre of the selection (false without one).
    bool cursorToSelection();

    // Edits.
    /// Along the face normals, or along `viewDirection` (the camera's forward vector, so the
    /// faces come towards the viewer) when the settings say View direction.
    bool extrude(const Eigen::Vector3d &viewDirection);
    bool duplicate();
    bool deleteSelection();
    bool weld();
    bool snapTogether();
    bool unweld();
    bool reverseWinding();
    bool turnEdge();
    bool subdivide(SubdivideMode mode);
    bool setSmoothingGroup(int group);
    bool smoothAll();
    bool projectUvs(ReferenceView view);

    // Creation.
    bool addPrimitive(const PrimitiveRequest &request);
    /// The primitive the Primitive tool drags out: the dialog's last values.
    const PrimitiveRequest &primitive() const { return m_primitive; }
    void setPrimitive(const PrimitiveRequest &request) { m_primitive = request; }
    bool addVertex(const Eigen::Vector3d &position);
    bool addTriangle(const std::array<int, 3> &vertices, const Eigen::Vector3d &viewDirection);

Q_SIGNALS:
    /// A refusal or a note, for the status bar.
    void message(const QString &text);

private:
    /// Reports "select something first" for an empty selection; true when there is one.
    bool needVertices(const std::vector<int> &vertices, int minimum = 1);
    bool needFaces(const std::vector<int> &faces, int minimum = 1);

    EditorState *m_state;
    PrimitiveRequest m_primitive;
};

} // namespace marionette
