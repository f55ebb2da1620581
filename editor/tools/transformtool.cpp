#include "transformtool.h"

#include "editor/application/editorstate.h"
#include "editor/application/modellingcontroller.h"
#include "editor/viewport/viewcamera.h"
#include "model/commands/editmeshcommand.h"
#include "model/document.h"
#include "model/documentpreview.h"
#include "model/meshproperties.h"
#include "model/modelling/vertextransforms.h"

#include <Eigen/Geometry>

#include <QLocale>

#include <cmath>
#include <numbers>

namespace marionette {

namespace {

/// Below this many pixels from the pivot a rotate or scale drag has no direction yet.
constexpr double kMinPivotDistancePx = 3.0;

} // namespace

TransformTool::TransformTool(Mode mode, EditorState *state, ModellingController *modelling,
                             QObject *parent)
    : AbstractTool(state, parent), m_mode(mode), m_modelling(modelling)
{}

TransformTool::~TransformTool() = default;

QString TransformTool::name() const
{
    switch (m_mode) {
    case Mode::Move:
        return tr("Move");
    case Mode::Rotate:
        return tr("Rotate");
    case Mode::Scale:
        break;
    }
    return tr("Scale");
}

QKeySequence TransformTool::shortcut() const
{
    switch (m_mode) {
    case Mode::Move:
        return QKeySequence(Qt::Key_W);
    case Mode::Rotate:
        return QKeySequence(Qt::Key_E);
    case Mode::Scale:
        break;
    }
    return QKeySequence(Qt::Key_R);
}

QString TransformTool::statusText() const
{
    switch (m_mode) {
    case Mode::Move:
        return tr("Drag in any view to move the selected vertices or faces; Esc cancels");
    case Mode::Rotate:
        return tr("Drag around the pivot to rotate the selection about the view's axis; Esc "
                  "cancels");
    case Mode::Scale:
        break;
    }
    return tr("Drag away from the pivot to enlarge the selection, towards it to shrink it; Esc "
              "cancels");
}

void TransformTool::activate()
{
    state()->setStatusMessage(statusText());
}

void TransformTool::deactivate()
{
    endDrag();
}

bool TransformTool::isDragging() const
{
    return m_preview && m_preview->isActive();
}

void TransformTool::mousePressed(const ToolEvent &event)
{
    if (event.button != Qt::LeftButton || isDragging())
        return;
    Document *document = state()->document();
    if (!document)
        return;
    m_sources = m_modelling->selectedVertices();
    if (m_sources.empty()) {
        state()->setStatusMessage(
            tr("Nothing to transform: select vertices (Ctrl+2) or faces (Ctrl+3) first"));
        return;
    }
    auto preview = std::make_unique<DocumentPreview>(document);
    if (!preview->isActive())
        return;
    const Mesh &mesh = document->mesh();
    // The preview moves every mesh vertex standing for a selected one (its corner copies too).
    std::vector<char> selected(mesh.n_vertices(), 0);
    for (int v : m_sources)
        selected[v] = 1;
    const std::span<const int> source = meshprops::sourceVertex(mesh);
    m_moved.clear();
    for (int v = 0; v < int(mesh.n_vertices()); ++v) {
        const int s = v < int(source.size()) ? source[v] : v;
        if ((s >= 0 && s < int(selected.size()) && selected[s]) || selected[v])
            m_moved.push_back(v);
    }
    m_original.resize(m_moved.size());
    for (size_t i = 0; i < m_moved.size(); ++i)
        m_original[i] = mesh.point(OpenMesh::VertexHandle(m_moved[i]));
    m_scratch.resize(m_moved.size());
    m_pivot = transformPivot(document->content(), m_sources, state()->transformOptions());
    m_press = event;
    m_pressPoint = event.pointOnViewPlane(m_pivot);
    // The view's screen axes in model space, from the camera's unprojection.
    Eigen::Vector3d o, d, ox, dx, oy, dy;
    const double w = event.viewSize.width(), h = event.viewSize.height();
    pixelRay(event.viewProjection, w / 2, h / 2, w, h, &o, &d);
    pixelRay(event.viewProjection, w / 2 + 1, h / 2, w, h, &ox, &dx);
    pixelRay(event.viewProjection, w / 2, h / 2 - 1, w, h, &oy, &dy);
    const Eigen::Vector3d forward = event.rayDirection.normalized();
    m_right = (ox - o).normalized();
    m_up = (oy - o).normalized();
    if (!event.orthographic) {
        m_right = (m_right - m_right.dot(forward) * forward).normalized();
        m_up = forward.cross(m_right).normalized().eval();
        m_up = -m_up;
    }
    // Orthographic views snap on their two screen axes, the perspective view on all three.
    for (int k = 0; k < 3; ++k)
        m_snapAxes[k] =
            !event.orthographic || std::abs(m_right[k]) > 0.5 || std::abs(m_up[k]) > 0.5;
    m_preview = std::move(preview);
}

void TransformTool::transformFor(const ToolEvent &event, Eigen::Matrix3d *linear,
                                 Eigen::Vector3d *translation) const
{
    *linear = Eigen::Matrix3d::Identity();
    *translation = Eigen::Vector3d::Zero();
    if (m_mode == Mode::Move) {
        *translation = event.pointOnViewPlane(m_pivot) - m_pressPoint;
        return;
    }
    const QPointF centre = m_press.project(m_pivot);
    const QPointF a = m_press.position - centre;
    const QPointF b = event.position - centre;
    const double la = std::hypot(a.x(), a.y()), lb = std::hypot(b.x(), b.y());
    if (la < kMinPivotDistancePx || lb < kMinPivotDistancePx)
        return;
    if (m_mode == Mode::Rotate) {
        // Screen y grows downwards: angles measured with y up turn counter-clockwise as seen,
        // which is a right-handed turn about the axis pointing at the viewer.
        const double angle = std::atan2(-b.y(), b.x()) - std::atan2(-a.y(), a.x());
        const Eigen::Vector3d towardsViewer = -m_press.rayDirection.normalized();
        *linear = Eigen::AngleAxisd(angle, towardsViewer).toRotationMatrix();
        return;
    }
    const double s = lb / la;
    if (m_press.orthographic)
        *linear += (s - 1.0) * (m_right * m_right.transpose() + m_up * m_up.transpose());
    else
        *linear *= s;
}

void TransformTool::mouseMoved(const ToolEvent &event)
{
    if (!isDragging()) {
        if (m_preview)
            endDrag(); // the document cancelled the preview (undo, a new document)
        return;
    }
    Eigen::Matrix3d linear;
    Eigen::Vector3d translation;
    transformFor(event, &linear, &translation);
    const double step = state()->transformSettings().gridStep;
    const Eigen::Matrix3f l = linear.cast<float>();
    const Eigen::Vector3f c = m_pivot.cast<float>();
    const Eigen::Vector3f t = translation.cast<float>();
    for (size_t i = 0; i < m_moved.size(); ++i) {
        const OpenMesh::Vec3f &p0 = m_original[i];
        Eigen::Vector3f p = c + l * (Eigen::Vector3f(p0[0], p0[1], p0[2]) - c) + t;
        if (step > 0.0) {
            for (int k = 0; k < 3; ++k) {
                if (m_snapAxes[k])
                    p[k] = float(std::round(p[k] / step) * step);
            }
        }
        m_scratch[i] = OpenMesh::Vec3f(p.x(), p.y(), p.z());
    }
    m_preview->setPoints(m_moved, m_scratch);

    const QLocale locale;
    switch (m_mode) {
    case Mode::Move:
        state()->setStatusMessage(
            tr("Moving %n vertices by (%1, %2, %3)", nullptr, int(m_sources.size()))
                .arg(locale.toString(translation.x(), 'f', 3),
                     locale.toString(translation.y(), 'f', 3),
                     locale.toString(translation.z(), 'f', 3)));
        break;
    case Mode::Rotate:
        state()->setStatusMessage(
            tr("Rotating %n vertices by %1°", nullptr, int(m_sources.size()))
                .arg(locale.toString(Eigen::AngleAxisd(linear).angle() * 180.0 / std::numbers::pi,
                                     'f', 1)));
        break;
    case Mode::Scale:
        state()->setStatusMessage(tr("Scaling %n vertices by %1", nullptr, int(m_sources.size()))
                                      .arg(locale.toString((linear * m_right).norm(), 'f', 3)));
        break;
    }
}

void TransformTool::mouseReleased(const ToolEvent &event)
{
    if (!m_preview || event.button != Qt::LeftButton)
        return;
    if (!isDragging()) {
        endDrag();
        return;
    }
    Eigen::Matrix3d linear;
    Eigen::Vector3d translation;
    transformFor(event, &linear, &translation);
    TransformOptions options = state()->transformOptions();
    options.pivot = TransformPivot::Point;
    options.point = m_pivot;
    options.snapAxes = m_snapAxes;
    const int count = int(m_sources.size());
    QString text;
    switch (m_mode) {
    case Mode::Move:
        text = tr("Move %n vertices", nullptr, count);
        break;
    case Mode::Rotate:
        text = tr("Rotate %n vertices", nullptr, count);
        break;
    case Mode::Scale:
        text = tr("Scale %n vertices", nullptr, count);
        break;
    }
    Document *document = m_preview->document();
    const std::vector<int> sources = m_sources;
    QString error;
    // The factory runs once the preview is reverted: the edit is computed on the original mesh.
    const bool pushed = m_preview->commit(
        [&] {
            return std::make_unique<EditMeshCommand>(
                document, transformVertices(document->content(), sources, linear, translation,
                                            options, text));
        },
        &error);
    endDrag();
    if (!pushed && !error.isEmpty())
        Q_EMIT m_modelling->message(error);
}

bool TransformTool::keyPressed(const ToolEvent &event)
{
    if (isDragging() && event.key == Qt::Key_Escape) {
        endDrag();
        return true;
    }
    return false;
}

void TransformTool::endDrag()
{
    const bool had = m_preview != nullptr;
    m_preview.reset(); // reverts what is still previewed
    if (had)
        state()->setStatusMessage(statusText());
}

} // namespace marionette
