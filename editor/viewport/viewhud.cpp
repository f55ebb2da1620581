#include "viewhud.h"

#include "geometryentity.h"
#include "gridentity.h"
#include "texturedquad.h"
#include "viewcamera.h"
#include "viewportmaterials.h"

#include <QColor>

#include <Qt3DRender/QMaterial>
#include <cmath>

namespace marionette {

namespace {

constexpr double kGizmoLength = 26.0;
constexpr double kGizmoMargin = 46.0;

void placeImage(TexturedQuad *quad, double x, double y)
{
    // HUD space: x right, y up, pixel (x, y) of the view at (x, −y).
    const QSize size = quad->imageSize();
    quad->setCorners({std::round(x), -std::round(y), 0.0}, {double(size.width()), 0, 0},
                     {0, -double(size.height()), 0});
}

} // namespace

ViewHud::ViewHud(const QString &title, Qt3DCore::QNode *parent)
    : Qt3DCore::QEntity(parent), m_title(new TexturedQuad(false, this)),
      m_axes(new GeometryEntity(Qt3DRender::QGeometryRenderer::Lines, this)),
      m_hover(new TexturedQuad(false, this)),
      m_toolPath(new GeometryEntity(Qt3DRender::QGeometryRenderer::Lines, this)),
      m_cursor(new GeometryEntity(Qt3DRender::QGeometryRenderer::Lines, this))
{
    m_cursor->addComponent(
        viewportmaterials::createFlat(viewportmaterials::FlatStyle::Overlay, Qt::white, m_cursor));
    m_cursor->setEnabled(false);
    m_toolPath->addComponent(viewportmaterials::createFlat(viewportmaterials::FlatStyle::Overlay,
                                                           Qt::white, m_toolPath));
    m_toolPath->setEnabled(false);
    m_axes->addComponent(
        viewportmaterials::createFlat(viewportmaterials::FlatStyle::Overlay, Qt::white, m_axes));
    const char *letters[3] = {"X", "Y", "Z"};
    for (int axis = 0; axis < 3; ++axis) {
        m_axisLetters[axis] = new TexturedQuad(false, this);
        m_axisLetters[axis]->setImage(
            labelImage(QString::fromLatin1(letters[axis]), axisColor(axis).lighter(125), 8, false));
    }
    setTitle(title);
    m_hover->setEnabled(false);
}

void ViewHud::setTitle(const QString &title)
{
    m_title->setImage(labelImage(title, QColor(226, 230, 236), 9));
    placeImage(m_title, 8, 8);
}

void ViewHud::update(const ViewCamera &camera, const QSize &viewSize)
{
    m_viewSize = viewSize;
    placeImage(m_title, 8, 8);
    // The gizmo: each model axis as the camera sees it, from a centre near the bottom-left.
    const double cx = kGizmoMargin;
    const double cy = viewSize.height() - kGizmoMargin;
    const Eigen::Vector3d right = camera.right();
    const Eigen::Vector3d up = camera.up();
    GeometryData data;
    for (int axis = 0; axis < 3; ++axis) {
        const Eigen::Vector3d e = Eigen::Vector3d::Unit(axis);
        const double sx = e.dot(right);
        const double sy = e.dot(up);
        const double ex = cx + kGizmoLength * sx;
        const double ey = cy - kGizmoLength * sy;
        const QColor c = axisColor(axis);
        const std::uint32_t color = packColor(float(c.redF()), float(c.greenF()), float(c.blueF()));
        const float a[3] = {float(cx), float(-cy), 0.0f};
        const float b[3] = {float(ex), float(-ey), 0.0f};
        data.addLine(a, b, color);
        // An axis pointing at the viewer (or away) has no length: its letter would sit on the
        // centre, so it is left out.
        const double length = std::hypot(sx, sy);
        TexturedQuad *letter = m_axisLetters[axis];
        letter->setEnabled(length > 0.2);
        const QSize s = letter->imageSize();
        const double lx = cx + (kGizmoLength + 9.0) * sx - s.width() / 2.0;
        const double ly = cy - (kGizmoLength + 9.0) * sy - s.height() / 2.0;
        placeImage(letter, lx, ly);
    }
    m_axes->setData(data);
}

void ViewHud::setToolPath(const QPolygonF &path, bool closed, const QColor &color)
{
    if (path.size() < 2) {
        m_toolPath->setEnabled(false);
        return;
    }
    GeometryData data;
    const std::uint32_t c =
        packColor(float(color.redF()), float(color.greenF()), float(color.blueF()));
    const qsizetype segments = closed ? path.size() : path.size() - 1;
    for (qsizetype i = 0; i < segments; ++i) {
        const QPointF &p = path[i];
        const QPointF &q = path[(i + 1) % path.size()];
        // HUD space: pixel (x, y) of the view at (x, −y); +0.5 lands on pixel centres.
        const float a[3] = {float(p.x() + 0.5), float(-p.y() - 0.5), 0.0f};
        const float b[3] = {float(q.x() + 0.5), float(-q.y() - 0.5), 0.0f};
        data.addLine(a, b, c);
    }
    m_toolPath->setData(data);
    m_toolPath->setEnabled(true);
}

void ViewHud::setCursorMark(const QPointF &pixel, bool visible)
{
    if (!visible) {
        m_cursor->setEnabled(false);
        return;
    }
    GeometryData data;
    const std::uint32_t red = packColor(0.95f, 0.25f, 0.2f);
    const std::uint32_t white = packColor(0.95f, 0.95f, 0.95f);
    const float x = float(std::round(pixel.x()) + 0.5), y = float(-std::round(pixel.y()) - 0.5);
    auto line = [&](float ax, float ay, float bx, float by, std::uint32_t c) {
        const float a[3] = {x + ax, y + ay, 0.0f};
        const float b[3] = {x + bx, y + by, 0.0f};
        data.addLine(a, b, c);
    };
    // MilkShape-like: a cross with a gap in the middle, inside a ring of alternating colours.
    line(-11, 0, -3, 0, white);
    line(3, 0, 11, 0, white);
    line(0, -11, 0, -3, white);
    line(0, 3, 0, 11, white);
    constexpr int kSegments = 16;
    for (int i = 0; i < kSegments; ++i) {
        const double a0 = 2.0 * M_PI * i / kSegments, a1 = 2.0 * M_PI * (i + 1) / kSegments;
        line(float(7 * std::cos(a0)), float(7 * std::sin(a0)), float(7 * std::cos(a1)),
             float(7 * std::sin(a1)), i % 2 ? white : red);
    }
    m_cursor->setData(data);
    m_cursor->setEnabled(true);
}

void ViewHud::setHoverLabel(const QString &text, const QPointF &pixel)
{
    if (text.isEmpty()) {
        m_hover->setEnabled(false);
        m_hoverText.clear();
        return;
    }
    if (text != m_hoverText) {
        m_hoverText = text;
        m_hover->setImage(labelImage(text, QColor(255, 236, 170), 9));
    }
    const QSize s = m_hover->imageSize();
    double x = pixel.x() + 12.0;
    double y = pixel.y() - s.height() - 6.0;
    if (m_viewSize.isValid()) {
        x = std::min(x, double(m_viewSize.width() - s.width() - 4));
        y = std::max(y, 4.0);
    }
    placeImage(m_hover, x, y);
    m_hover->setEnabled(true);
}

} // namespace marionette
