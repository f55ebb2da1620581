#include "editor/tools/weightpainttool.h"

#include "editor/application/editorstate.h"
#include "editor/application/posedmesh.h"
#include "model/commands/setweightscommand.h"
#include "model/document.h"
#include "model/documentpreview.h"
#include "model/weights/brushmath.h"

#include <cmath>
#include <numbers>

namespace marionette {

namespace {

QPolygonF circle(const QPointF &centre, double radius)
{
    constexpr int kSegments = 48;
    QPolygonF path;
    for (int i = 0; i < kSegments; ++i) {
        const double a = 2.0 * std::numbers::pi * i / kSegments;
        path << centre + QPointF(radius * std::cos(a), radius * std::sin(a));
    }
    return path;
}

} // namespace

WeightPaintTool::WeightPaintTool(EditorState *state, QObject *parent) : AbstractTool(state, parent)
{
    // The neighbour rings and the mirror map cost a while on big meshes: kept between strokes
    // until the topology or the rest shape changes.
    connect(state->posedMesh(), &PosedMesh::changed, this, [this](const ChangeEvent &event) {
        if (event.isEverything() || event.touches(ChangeEvent::MeshTopology))
            resetCaches();
    });
}

WeightPaintTool::~WeightPaintTool() = default;

QString WeightPaintTool::name() const
{
    return tr("Paint weights");
}

QKeySequence WeightPaintTool::shortcut() const
{
    return QKeySequence(Qt::Key_B);
}

QString WeightPaintTool::statusText() const
{
    return tr("Drag over the mesh to paint the current joint's weights; Ctrl inverts, F "
              "resizes the brush, Escape cancels a stroke");
}

void WeightPaintTool::activate()
{
    m_displayBefore = state()->weightDisplay();
    if (m_displayBefore == WeightDisplay::Off)
        state()->setWeightDisplay(WeightDisplay::ActiveJoint);
    state()->setStatusMessage(statusText());
}

void WeightPaintTool::deactivate()
{
    cancelStroke();
    m_resizing = false;
    state()->clearToolOverlay();
    if (m_displayBefore == WeightDisplay::Off)
        state()->setWeightDisplay(WeightDisplay::Off);
}

bool WeightPaintTool::isPainting() const
{
    return m_preview && m_preview->isActive();
}

std::optional<Eigen::Vector3d> WeightPaintTool::hit(const ToolEvent &event) const
{
    const TriangleHit h = state()->posedMesh()->raycast(Ray{event.rayOrigin, event.rayDirection});
    if (!h.isValid())
        return std::nullopt;
    return h.point;
}

void WeightPaintTool::mousePressed(const ToolEvent &event)
{
    if (event.button != Qt::LeftButton)
        return;
    if (m_resizing) {
        // The click that ends a resize keeps the new radius.
        m_resizing = false;
        showCursor(event);
        return;
    }
    Document *document = state()->document();
    if (!document || isPainting())
        return;
    const JointId joint = state()->currentJoint();
    if (!document->rig().joint(joint)) {
        Q_EMIT refused(tr("Select the joint to paint first (in the Skeleton panel or a view)."));
        return;
    }
    const std::optional<Eigen::Vector3d> at = hit(event);
    if (!at)
        return; // a press beside the mesh paints nothing
    WeightBrushSettings settings = state()->brushSettings();
    settings.lockedJoints = state()->lockedJoints();
    settings.invert = event.modifiers.testFlag(Qt::ControlModifier);
    const std::optional<double> radius =
        brushWorldRadius(state()->brushPixelRadius(), event.viewProjection, event.viewSize.width(),
                         event.viewSize.height(), *at);
    if (!radius)
        return;
    settings.radius = *radius;

    const PosedMesh *mesh = state()->posedMesh();
    const MeshArrays arrays = mesh->arrays();
    WeightStrokeTarget target;
    target.mesh = &document->mesh();
    target.rig = &document->rig();
    target.positions = arrays.vertexPositions;
    target.normals = arrays.vertexNormals;
    target.neighbours = m_neighbours;
    target.mirror = m_mirror;
    QString error;
    if (!m_stroke.begin(target, joint, settings, &error)) {
        Q_EMIT refused(error);
        return;
    }
    m_neighbours = m_stroke.neighbours();
    m_mirror = m_stroke.mirror();
    m_preview = std::make_unique<DocumentPreview>(document);
    if (!m_preview->isActive()) {
        m_preview.reset();
        m_stroke.end();
        return;
    }
    paintAt(event);
}

void WeightPaintTool::paintAt(const ToolEvent &event)
{
    const std::optional<Eigen::Vector3d> at = hit(event);
    if (!at)
        return;
    const WeightEdit &edit = m_stroke.dabTo(*at, event.rayDirection);
    if (!edit.vertices.empty())
        m_preview->setWeights(edit.vertices, edit.weights);
}

void WeightPaintTool::mouseMoved(const ToolEvent &event)
{
    if (m_resizing) {
        const QPointF d = event.position - m_resizeCentre;
        state()->setBrushPixelRadius(std::hypot(d.x(), d.y()));
        ToolOverlay overlay;
        overlay.view = m_resizeView;
        overlay.path = circle(m_resizeCentre, state()->brushPixelRadius());
        overlay.color = QColor(255, 220, 120);
        state()->setToolOverlay(overlay);
        return;
    }
    if (m_preview && !m_preview->isActive()) {
        // The document cancelled the stroke (undo pressed, a new document).
        m_preview.reset();
        m_stroke.end();
    }
    if (isPainting())
        paintAt(event);
    showCursor(event);
}

void WeightPaintTool::mouseReleased(const ToolEvent &event)
{
    if (event.button != Qt::LeftButton || !m_preview)
        return;
    if (isPainting()) {
        Document *document = m_preview->document();
        // commit() takes the preview out first, so the command finds the stroke-start weights.
        QString error;
        m_preview->commit([&] { return m_stroke.makeCommand(document); }, &error);
        if (!error.isEmpty())
            Q_EMIT refused(error);
    }
    m_preview.reset();
    m_stroke.end();
    showCursor(event);
}

bool WeightPaintTool::keyPressed(const ToolEvent &event)
{
    if (event.key == Qt::Key_Escape) {
        if (m_resizing) {
            m_resizing = false;
            state()->setBrushPixelRadius(m_radiusBefore);
            state()->clearToolOverlay();
            return true;
        }
        if (isPainting()) {
            cancelStroke();
            return true;
        }
        return false;
    }
    if (event.key == Qt::Key_F && !event.modifiers && !isPainting()) {
        // Resize around the brush's current place: the cursor's distance is the new radius.
        m_resizing = true;
        m_radiusBefore = state()->brushPixelRadius();
        m_resizeView = event.view;
        m_resizeCentre = event.position - QPointF(m_radiusBefore, 0.0);
        ToolOverlay overlay;
        overlay.view = event.view;
        overlay.path = circle(m_resizeCentre, m_radiusBefore);
        overlay.color = QColor(255, 220, 120);
        state()->setToolOverlay(overlay);
        return true;
    }
    return false;
}

void WeightPaintTool::showCursor(const ToolEvent &event)
{
    ToolOverlay overlay;
    overlay.view = event.view;
    overlay.path = circle(event.position, state()->brushPixelRadius());
    overlay.color = event.modifiers.testFlag(Qt::ControlModifier) ? QColor(120, 170, 255)
                                                                  : QColor(255, 255, 255);
    state()->setToolOverlay(overlay);
}

void WeightPaintTool::cancelStroke()
{
    m_preview.reset(); // reverts the preview
    m_stroke.end();
}

void WeightPaintTool::resetCaches()
{
    m_neighbours.reset();
    m_mirror.reset();
}

} // namespace marionette
