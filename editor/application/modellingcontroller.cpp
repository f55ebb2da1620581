#include "editor/application/modellingcontroller.h"

#include "editor/application/editorstate.h"
#include "model/commands/editmeshcommand.h"
#include "model/document.h"
#include "model/modelling/meshcreation.h"
#include "model/modelling/meshedits.h"
#include "model/modelling/uvoperations.h"
#include "model/modelling/weldoperations.h"
#include "model/selection/documentselection.h"
#include "model/selection/selectionqueries.h"

#include <Eigen/Geometry>

#include <cmath>
#include <numbers>

namespace marionette {

QString primitiveRequestProblem(const PrimitiveRequest &request)
{
    QString problem;
    switch (request.kind) {
    case PrimitiveRequest::Kind::Sphere:
        problem = primitiveProblem(request.sphere);
        break;
    case PrimitiveRequest::Kind::GeoSphere:
        problem = primitiveProblem(request.geoSphere);
        break;
    case PrimitiveRequest::Kind::Box:
        break;
    case PrimitiveRequest::Kind::Cylinder:
        problem = primitiveProblem(request.cylinder);
        break;
    case PrimitiveRequest::Kind::Plane:
        problem = primitiveProblem(request.plane);
        break;
    }
    if (!problem.isEmpty())
        return problem;
    const bool plane = request.kind == PrimitiveRequest::Kind::Plane;
    return placementProblem(request.placement, plane, request.plane.facing);
}

ModellingController::ModellingController(EditorState *state, QObject *parent)
    : QObject(parent), m_state(state)
{}

bool ModellingController::apply(MeshEditResult result)
{
    Document *document = m_state->document();
    if (!document)
        return false;
    if (!result.ok()) {
        Q_EMIT message(result.error);
        return false;
    }
    const std::vector<int> vertices = result.vertices;
    const std::vector<int> faces = result.faces;
    const QString note = result.note;
    QString error;
    if (!pushCommand(std::make_unique<EditMeshCommand>(document, std::move(result)), &error)) {
        if (!error.isEmpty())
            Q_EMIT message(error);
        return false;
    }
    if (!vertices.empty())
        DocumentSelection::selectVertices(*document, vertices, SelectionOp::Replace);
    if (!faces.empty())
        DocumentSelection::selectFaces(*document, faces, SelectionOp::Replace);
    if (!note.isEmpty())
        Q_EMIT message(note);
    return true;
}

std::vector<int> ModellingController::selectedVertices() const
{
    const Document *document = m_state->document();
    if (!document)
        return {};
    const Mesh &mesh = document->mesh();
    if (m_state->selectionMode() == SelectionMode::Faces)
        return verticesOfFaces(mesh, DocumentSelection::selectedFaces(mesh));
    std::vector<int> vertices = DocumentSelection::selectedVertices(mesh);
    if (vertices.empty())
        vertices = verticesOfFaces(mesh, DocumentSelection::selectedFaces(mesh));
    return vertices;
}

std::vector<int> ModellingController::selectedFaces() const
{
    const Document *document = m_state->document();
    if (!document)
        return {};
    const Mesh &mesh = document->mesh();
    if (m_state->selectionMode() == SelectionMode::Vertices)
        return facesOfVertices(mesh, DocumentSelection::selectedVertices(mesh));
    std::vector<int> faces = DocumentSelection::selectedFaces(mesh);
    if (faces.empty() && m_state->selectionMode() == SelectionMode::Joints)
        faces = facesOfVertices(mesh, DocumentSelection::selectedVertices(mesh));
    return faces;
}

bool ModellingController::needVertices(const std::vector<int> &vertices, int minimum)
{
    if (int(vertices.size()) >= minimum && m_state->document())
        return true;
    Q_EMIT message(minimum <= 1
                       ? tr("Select vertices or faces first (Select menu, Ctrl+2 or Ctrl+3).")
                       : tr("Select at least %1 vertices first.").arg(minimum));
    return false;
}

bool ModellingController::needFaces(const std::vector<int> &faces, int minimum)
{
    if (int(faces.size()) >= minimum && m_state->document())
        return true;
    Q_EMIT message(minimum <= 1 ? tr("Select faces first (Ctrl+3, then click or drag).")
                                : tr("Select %1 faces first.").arg(minimum));
    return false;
}

bool ModellingController::moveBy(const Eigen::Vector3d &delta)
{
    const std::vector<int> vertices = selectedVertices();
    if (!needVertices(vertices))
        return false;
    return apply(
        moveVertices(m_state->document()->content(), vertices, delta, m_state->transformOptions()));
}

bool ModellingController::rotateBy(const Eigen::Vector3d &degrees)
{
    const std::vector<int> vertices = selectedVertices();
    if (!needVertices(vertices))
        return false;
    return apply(rotateVertices(m_state->document()->content(), vertices,
                                degrees * (std::numbers::pi / 180.0), m_state->transformOptions()));
}

bool ModellingController::scaleBy(const Eigen::Vector3d &factors)
{
    const std::vector<int> vertices = selectedVertices();
    if (!needVertices(vertices))
        return false;
    return apply(scaleVertices(m_state->document()->content(), vertices, factors,
                               m_state->transformOptions()));
}

bool ModellingController::mirror(Axis axis)
{
    const std::vector<int> vertices = selectedVertices();
    if (!needVertices(vertices))
        return false;
    return apply(mirrorVertices(m_state->document()->content(), vertices, axis,
                                m_state->transformOptions()));
}

bool ModellingController::flatten(Axis axis)
{
    const std::vector<int> vertices = selectedVertices();
    if (!needVertices(vertices))
        return false;
    return apply(flattenVertices(m_state->document()->content(), vertices, axis,
                                 m_state->transformOptions()));
}

bool ModellingController::alignToSketchPlane(ReferenceView view)
{
    const std::vector<int> vertices = selectedVertices();
    if (!needVertices(vertices))
        return false;
    const double depth = m_state->cursor3d()[int(depthAxis(view))];
    return apply(
        marionette::alignToSketchPlane(m_state->document()->content(), vertices, view, depth));
}

bool ModellingController::cursorToSelection()
{
    const std::vector<int> vertices = selectedVertices();
    if (!needVertices(vertices))
        return false;
    TransformOptions options;
    options.pivot = TransformPivot::SelectionCentre;
    m_state->setCursor3d(transformPivot(m_state->document()->content(), vertices, options));
    return true;
}

bool ModellingController::extrude(const Eigen::Vector3d &viewDirection)
{
    const std::vector<int> faces = selectedFaces();
    if (!needFaces(faces))
        return false;
    const TransformSettings &settings = m_state->transformSettings();
    ExtrudeOptions options;
    options.mode = settings.extrudeDirection;
    // Towards the viewer: against the camera's forward vector.
    options.direction = -viewDirection;
    options.distance = settings.extrudeDistance;
    return apply(extrudeFaces(m_state->document()->content(), faces, options));
}

bool ModellingController::duplicate()
{
    const std::vector<int> faces = selectedFaces();
    if (!needFaces(faces))
        return false;
    return apply(duplicateFaces(m_state->document()->content(), faces));
}

bool ModellingController::deleteSelection()
{
    const Document *document = m_state->document();
    if (!document)
        return false;
    if (m_state->selectionMode() == SelectionMode::Faces) {
        const std::vector<int> faces = selectedFaces();
        if (!needFaces(faces))
            return false;
        return apply(deleteFaces(document->content(), faces));
    }
    const std::vector<int> vertices = DocumentSelection::selectedVertices(document->mesh());
    if (!needVertices(vertices))
        return false;
    return apply(deleteVertices(document->content(), vertices));
}

bool ModellingController::weld()
{
    const std::vector<int> vertices = selectedVertices();
    if (!needVertices(vertices, 2))
        return false;
    return apply(weldVertices(m_state->document()->content(), vertices));
}

bool ModellingController::snapTogether()
{
    const std::vector<int> vertices = selectedVertices();
    if (!needVertices(vertices, 2))
        return false;
    return apply(marionette::snapTogether(m_state->document()->content(), vertices));
}

bool ModellingController::unweld()
{
    const std::vector<int> vertices = selectedVertices();
    if (!needVertices(vertices))
        return false;
    return apply(unweldVertices(m_state->document()->content(), vertices));
}

bool ModellingController::reverseWinding()
{
    const std::vector<int> faces = selectedFaces();
    if (!needFaces(faces))
        return false;
    return apply(marionette::reverseWinding(m_state->document()->content(), faces));
}

bool ModellingController::turnEdge()
{
    const std::vector<int> faces = selectedFaces();
    if (faces.size() != 2) {
        Q_EMIT message(tr("Select the two faces that share the edge to turn."));
        return false;
    }
    return apply(marionette::turnEdge(m_state->document()->content(), faces[0], faces[1]));
}

bool ModellingController::subdivide(SubdivideMode mode)
{
    const std::vector<int> faces = selectedFaces();
    if (!needFaces(faces))
        return false;
    return apply(subdivideFaces(m_state->document()->content(), faces, mode));
}

bool ModellingController::setSmoothingGroup(int group)
{
    const std::vector<int> faces = selectedFaces();
    if (!needFaces(faces))
        return false;
    return apply(marionette::setSmoothingGroup(m_state->document()->content(), faces, group));
}

bool ModellingController::smoothAll()
{
    if (!m_state->document())
        return false;
    return apply(marionette::smoothAll(m_state->document()->content()));
}

bool ModellingController::projectUvs(ReferenceView view)
{
    const std::vector<int> faces = selectedFaces();
    if (!needFaces(faces))
        return false;
    return apply(projectUvsFromView(m_state->document()->content(), faces, view));
}

bool ModellingController::addPrimitive(const PrimitiveRequest &request)
{
    const Document *document = m_state->document();
    if (!document)
        return false;
    const QString problem = primitiveRequestProblem(request);
    if (!problem.isEmpty()) {
        Q_EMIT message(problem);
        return false;
    }
    const DocumentContent &content = document->content();
    switch (request.kind) {
    case PrimitiveRequest::Kind::Sphere:
        return apply(addSphere(content, request.sphere, request.placement));
    case PrimitiveRequest::Kind::GeoSphere:
        return apply(addGeoSphere(content, request.geoSphere, request.placement));
    case PrimitiveRequest::Kind::Box:
        return apply(addBox(content, BoxParameters{}, request.placement));
    case PrimitiveRequest::Kind::Cylinder:
        return apply(addCylinder(content, request.cylinder, request.placement));
    case PrimitiveRequest::Kind::Plane:
        return apply(addPlane(content, request.plane, request.placement));
    }
    return false;
}

bool ModellingController::addVertex(const Eigen::Vector3d &position)
{
    if (!m_state->document())
        return false;
    if (!apply(marionette::addVertex(m_state->document()->content(), position)))
        return false;
    m_state->setCursor3d(position);
    return true;
}

bool ModellingController::addTriangle(const std::array<int, 3> &vertices,
                                      const Eigen::Vector3d &viewDirection)
{
    if (!m_state->document())
        return false;
    return apply(marionette::addTriangle(m_state->document()->content(), vertices, viewDirection));
}

} // namespace marionette
