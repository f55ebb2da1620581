#include "posegizmos.h"

#include "geometryentity.h"
#include "viewportmaterials.h"

#include "editor/tools/limitgizmo.h"
#include "editor/tools/rotategizmo.h"
#include "model/document.h"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <Qt3DRender/QLayer>
#include <Qt3DRender/QMaterial>

#include <cmath>
#include <numbers>

namespace marionette {

namespace {

std::uint32_t rgba(int r, int g, int b, int a = 255)
{
    return packColor(r / 255.0f, g / 255.0f, b / 255.0f, a / 255.0f);
}

const std::uint32_t kAxisColors[3] = {rgba(232, 72, 72), rgba(110, 205, 80), rgba(72, 132, 245)};
const std::uint32_t kTwistColor = rgba(196, 120, 236);
const std::uint32_t kHighlight = rgba(255, 222, 60);
const std::uint32_t kTrackball = rgba(205, 208, 215, 200);
const std::uint32_t kCap = rgba(90, 170, 255, 56);
const std::uint32_t kRim = rgba(125, 195, 255);
const std::uint32_t kHandle = rgba(245, 245, 245);
const std::uint32_t kHandleBorder = rgba(20, 22, 26);
const std::uint32_t kDhChain = rgba(230, 230, 230, 200);

std::uint32_t stateColor(LimitState state)
{
    switch (state) {
    case LimitState::Inside:
        return rgba(236, 236, 236);
    case LimitState::AtLimit:
        return rgba(255, 214, 0);
    case LimitState::Beyond:
        break;
    }
    return rgba(238, 40, 40);
}

std::uint32_t dimmed(std::uint32_t color)
{
    const std::uint32_t alpha = (color >> 24) & 0xffu;
    return (color & 0x00ffffffu) | ((alpha * 2 / 5) << 24);
}

/// Screen-space drawing into model-space triangles: ribbons of a width in pixels, discs and
/// squares that face the camera, all unprojected at the depth of the point they stand for.
class Painter
{
public:
    Painter(GeometryData &data, const GizmoView &view)
        : m_data(data), m_view(view), m_inverse(view.viewProjection.inverse())
    {}

    Eigen::Vector3d unproject(double x, double y, double z) const
    {
        const Eigen::Vector4d ndc(2.0 * x / m_view.size.x() - 1.0, 1.0 - 2.0 * y / m_view.size.y(),
                                  z, 1.0);
        const Eigen::Vector4d p = m_inverse * ndc;
        return p.head<3>() / p.w();
    }

    std::uint32_t vertex(const Eigen::Vector3d &p, std::uint32_t color)
    {
        return m_data.addVertex(float(p.x()), float(p.y()), float(p.z()), color);
    }

    void quad(const Eigen::Vector3d &a, const Eigen::Vector3d &b, const Eigen::Vector3d &c,
              const Eigen::Vector3d &d, std::uint32_t color)
    {
        const std::uint32_t i = vertex(a, color);
        vertex(b, color);
        vertex(c, color);
        vertex(d, color);
        m_data.indices.insert(m_data.indices.end(), {i, i + 1, i + 2, i, i + 2, i + 3});
    }

    /// A polyline `widthPx` wide; segments behind `backDepth` (NDC) in `backColor`.
    void ribbon(const std::vector<Eigen::Vector3d> &points, double widthPx, std::uint32_t color,
                double backDepth = 2.0, std::uint32_t backColor = 0)
    {
        const double h = 0.5 * widthPx;
        for (size_t i = 0; i + 1 < points.size(); ++i) {
            const Eigen::Vector3d a = m_view.project(points[i]);
            const Eigen::Vector3d b = m_view.project(points[i + 1]);
            if (std::abs(a.z()) > 1.0 || std::abs(b.z()) > 1.0)
                continue;
            Eigen::Vector2d d = (b - a).head<2>();
            if (d.norm() < 1e-9)
                continue;
            d.normalize();
            // Overlap the next segment by half a width so curves have no gaps.
            const Eigen::Vector2d n(-d.y() * h, d.x() * h);
            const Eigen::Vector2d e = d * h * 0.5;
            const std::uint32_t c = 0.5 * (a.z() + b.z()) > backDepth ? backColor : color;
            quad(unproject(a.x() + n.x() - e.x(), a.y() + n.y() - e.y(), a.z()),
                 unproject(a.x() - n.x() - e.x(), a.y() - n.y() - e.y(), a.z()),
                 unproject(b.x() - n.x() + e.x(), b.y() - n.y() + e.y(), b.z()),
                 unproject(b.x() + n.x() + e.x(), b.y() + n.y() + e.y(), b.z()), c);
        }
    }

    void disc(const Eigen::Vector3d &point, double radiusPx, std::uint32_t color)
    {
        const Eigen::Vector3d p = m_view.project(point);
        if (std::abs(p.z()) > 1.0)
            return;
        constexpr int kSegments = 16;
        const std::uint32_t centre = vertex(unproject(p.x(), p.y(), p.z()), color);
        for (int i = 0; i <= kSegments; ++i) {
            const double t = 2.0 * std::numbers::pi * i / kSegments;
            vertex(unproject(p.x() + radiusPx * std::cos(t), p.y() + radiusPx * std::sin(t), p.z()),
                   color);
            if (i > 0)
                m_data.indices.insert(m_data.indices.end(), {centre, centre + std::uint32_t(i),
                                                             centre + std::uint32_t(i) + 1});
        }
    }

    void square(const Eigen::Vector3d &point, double halfPx, std::uint32_t color)
    {
        const Eigen::Vector3d p = m_view.project(point);
        if (std::abs(p.z()) > 1.0)
            return;
        quad(unproject(p.x() - halfPx, p.y() - halfPx, p.z()),
             unproject(p.x() + halfPx, p.y() - halfPx, p.z()),
             unproject(p.x() + halfPx, p.y() + halfPx, p.z()),
             unproject(p.x() - halfPx, p.y() + halfPx, p.z()), color);
    }

    void triangle(const Eigen::Vector3d &a, const Eigen::Vector3d &b, const Eigen::Vector3d &c,
                  std::uint32_t color)
    {
        const std::uint32_t i = vertex(a, color);
        vertex(b, color);
        vertex(c, color);
        m_data.indices.insert(m_data.indices.end(), {i, i + 1, i + 2});
    }

private:
    GeometryData &m_data;
    const GizmoView &m_view;
    Eigen::Matrix4d m_inverse;
};

std::vector<Eigen::Vector3d> arcPoints(const LimitGizmo::Arc &arc)
{
    std::vector<Eigen::Vector3d> points;
    points.reserve(arc.angles.size());
    for (double a : arc.angles)
        points.push_back(arc.point(a));
    return points;
}

void drawLimitGizmo(Painter &painter, const LimitGizmo &gizmo, const EditorState &state, bool small)
{
    const double width = small ? 2.0 : 3.0;
    auto handleColor = [&](const GizmoPartRef &part) {
        return part == state.activeGizmoPart() || part == state.hoveredGizmoPart() ? kHighlight
                                                                                   : kHandle;
    };
    const std::uint32_t needle = stateColor(gizmo.state());
    if (!gizmo.rim().empty()) {
        // The cap: a fan of rings from the rest bone direction to the rim, on the sphere.
        const std::vector<std::vector<Eigen::Vector3d>> rings = gizmo.capRings(4);
        const std::vector<Eigen::Vector3d> &rim = gizmo.rim();
        for (size_t i = 0; i + 1 < rim.size(); ++i) {
            painter.triangle(gizmo.capApex(), rings[0][i], rings[0][i + 1], kCap);
            for (size_t r = 0; r + 1 < rings.size(); ++r) {
                painter.triangle(rings[r][i], rings[r + 1][i], rings[r + 1][i + 1], kCap);
                painter.triangle(rings[r][i], rings[r + 1][i + 1], rings[r][i + 1], kCap);
            }
        }
        painter.ribbon(rim, width, kRim);
        if (const std::optional<Eigen::Vector3d> bone = gizmo.bonePoint()) {
            painter.ribbon({gizmo.centre(), *bone}, 2.0, needle);
            painter.disc(*bone, small ? 3.5 : 5.0, needle);
        }
    }
    for (const LimitGizmo::Arc &arc : gizmo.arcs()) {
        const std::uint32_t color = arc.axis < 3 ? kAxisColors[arc.axis] : kTwistColor;
        painter.ribbon(arcPoints(arc), width, color);
        // The needle: from the arc's centre through the current angle, a little past the arc.
        const Eigen::Vector3d tip = arc.centre + 1.12 * (arc.point(arc.needle) - arc.centre);
        painter.ribbon({arc.centre + 0.25 * (arc.point(arc.needle) - arc.centre), tip}, 2.0,
                       needle);
    }
    for (const LimitGizmo::HandlePoint &handle : gizmo.handles()) {
        const double half = small ? 3.0 : 4.5;
        painter.square(handle.position, half + 1.5, kHandleBorder);
        painter.square(handle.position, half, handleColor(handle.part));
    }
}

void drawRotateGizmo(Painter &painter, const RotateGizmo &gizmo, const GizmoView &view,
                     const EditorState &state)
{
    const GizmoPartRef active = state.activeGizmoPart();
    const GizmoPartRef hovered = state.hoveredGizmoPart();
    auto lit = [&](int kind, int index) {
        const GizmoPartRef part{gizmo.joint(), kind, index};
        return active.isValid() ? active == part : hovered == part;
    };
    if (gizmo.type() == JointType::Ball)
        painter.ribbon(gizmo.trackballPoints(view), 2.0,
                       lit(RotateGizmo::Trackball, 0) ? kHighlight : kTrackball);
    const double centreDepth = view.project(gizmo.centre()).z();
    for (int k = 0; k < gizmo.axisCount(); ++k) {
        const int colorIndex = gizmo.type() == JointType::Ball ? k : 0;
        const std::uint32_t color =
            lit(RotateGizmo::Axis, k) ? kHighlight : kAxisColors[colorIndex];
        painter.ribbon(gizmo.ringPoints(k), lit(RotateGizmo::Axis, k) ? 4.0 : 3.0, color,
                       centreDepth, dimmed(color));
    }
}

void drawDhFrames(Painter &painter, const std::vector<Eigen::Matrix4d> &frames,
                  const GizmoView &view)
{
    for (size_t i = 0; i + 1 < frames.size(); ++i)
        painter.ribbon({frames[i].topRightCorner<3, 1>(), frames[i + 1].topRightCorner<3, 1>()},
                       1.5, kDhChain);
    for (const Eigen::Matrix4d &frame : frames) {
        const Eigen::Vector3d origin = frame.topRightCorner<3, 1>();
        const double length = 26.0 * view.unitsPerPixel(origin);
        for (int k = 0; k < 3; ++k)
            painter.ribbon({origin, origin + length * frame.block<3, 1>(0, k).normalized()}, 2.5,
                           kAxisColors[k]);
        painter.disc(origin, 2.5, kDhChain);
    }
}

} // namespace

PoseGizmos::PoseGizmos(const std::array<Qt3DRender::QLayer *, kViewCount> &viewLayers,
                       Qt3DRender::QLayer *sharedLayer, Qt3DCore::QNode *parent)
    : Qt3DCore::QEntity(parent),
      m_cloud(new GeometryEntity(Qt3DRender::QGeometryRenderer::Points, this)),
      m_hull(new GeometryEntity(Qt3DRender::QGeometryRenderer::Triangles, this))
{
    for (int i = 0; i < kViewCount; ++i) {
        m_views[i] = new GeometryEntity(Qt3DRender::QGeometryRenderer::Triangles, this);
        // Drawn in order over the mesh (the overlay pass cleared depth): the painter's order is
        // the drawing order.
        m_views[i]->addComponent(viewportmaterials::createFlat(
            viewportmaterials::FlatStyle::Overlay, Qt::white, m_views[i]));
        m_views[i]->addComponent(viewLayers[i]);
        m_views[i]->setEnabled(false);
    }
    m_cloud->addComponent(
        viewportmaterials::createMarker(QColor(120, 230, 255, 150), 2.5f, m_cloud));
    m_cloud->addComponent(sharedLayer);
    m_cloud->setEnabled(false);
    // Translucent faces, lit from a fixed direction so the voxel steps show.
    m_hull->addComponent(
        viewportmaterials::createFlat(viewportmaterials::FlatStyle::Overlay, Qt::white, m_hull));
    m_hull->addComponent(sharedLayer);
    m_hull->setEnabled(false);
}

void PoseGizmos::update(const EditorState &state, ViewKind view, const GizmoView &camera)
{
    GeometryData data;
    const Document *document = state.document();
    if (document && !document->rig().isEmpty()) {
        const Rig &rig = document->rig();
        const std::vector<Eigen::Matrix4d> world = rig.posedWorldMatrices();
        Painter painter(data, camera);
        const std::vector<JointId> limitJoints = state.limitGizmoJoints();
        const bool small = state.limitGizmoDisplay() == LimitGizmoDisplay::All;
        for (JointId joint : limitJoints) {
            const bool dragged =
                state.activeGizmoPart().joint == joint && state.limitGizmoReference().has_value();
            const Eigen::Vector3d *reference = dragged ? &*state.limitGizmoReference() : nullptr;
            const bool current = joint == state.currentJoint();
            if (const std::optional<LimitGizmo> gizmo = LimitGizmo::build(
                    rig, world, joint, camera,
                    small && !current ? LimitGizmo::kSmallRadiusPx : LimitGizmo::kRadiusPx,
                    reference))
                drawLimitGizmo(painter, *gizmo, state, small && !current);
        }
        if (state.rotateGizmoVisible()) {
            if (const std::optional<RotateGizmo> gizmo =
                    RotateGizmo::build(rig, world, state.currentJoint(), camera))
                drawRotateGizmo(painter, *gizmo, camera, state);
        }
        drawDhFrames(painter, state.dhFrames(), camera);
    }
    GeometryEntity *entity = m_views[viewIndex(view)];
    const bool any = !data.indices.empty();
    m_viewHasContent[viewIndex(view)] = any;
    if (any || entity->isEnabled())
        entity->setData(data);
    entity->setEnabled(any);
}

void PoseGizmos::updateReachCloud(const EditorState &state)
{
    GeometryData data;
    const std::vector<Eigen::Vector3f> &points = state.reachCloud();
    data.positions.reserve(3 * points.size());
    for (const Eigen::Vector3f &p : points)
        data.positions.insert(data.positions.end(), {p.x(), p.y(), p.z()});
    const std::vector<Eigen::Vector3f> &hull = state.reachHull();
    const bool drawHull = !hull.empty();
    m_cloudHasContent = !points.empty() || drawHull;
    m_cloud->setData(drawHull ? GeometryData{} : data);
    m_cloud->setEnabled(!points.empty() && !drawHull);
    GeometryData faces;
    const Eigen::Vector3f light = Eigen::Vector3f(0.4f, 0.8f, 0.45f).normalized();
    for (size_t i = 0; i + 2 < hull.size(); i += 3) {
        const Eigen::Vector3f n = (hull[i + 1] - hull[i]).cross(hull[i + 2] - hull[i]).normalized();
        const float shade = 0.55f + 0.45f * std::abs(n.dot(light));
        const std::uint32_t color = packColor(0.47f * shade, 0.9f * shade, 1.0f * shade, 0.12f);
        for (size_t k = 0; k < 3; ++k)
            faces.addVertex(hull[i + k].x(), hull[i + k].y(), hull[i + k].z(), color);
    }
    m_hull->setData(faces);
    m_hull->setEnabled(drawHull);
}

bool PoseGizmos::hasContent() const
{
    if (m_cloudHasContent)
        return true;
    for (bool any : m_viewHasContent) {
        if (any)
            return true;
    }
    return false;
}

} // namespace marionette
