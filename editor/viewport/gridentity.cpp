#include "gridentity.h"

#include "viewcamera.h"
#include "viewportmaterials.h"

#include <Qt3DRender/QMaterial>
#include <Qt3DRender/QParameter>

#include <algorithm>
#include <cmath>

namespace marionette {

namespace {

constexpr double kMinLineSpacingPx = 9.0;

std::uint32_t pack(const QColor &c, float alpha)
{
    return packColor(float(c.redF()), float(c.greenF()), float(c.blueF()), alpha);
}

// The plane axes (model axis index) of each view: horizontal on screen, vertical on screen.
void planeAxes(ViewKind view, int *h, int *v)
{
    switch (view) {
    case ViewKind::Front:
        *h = 0;
        *v = 1;
        return;
    case ViewKind::Side:
        *h = 2;
        *v = 1;
        return;
    case ViewKind::Top:
    case ViewKind::Perspective:
        *h = 0;
        *v = 2;
        return;
    }
}

// Lines of constant coordinate `axis` = i·step for i in [first, last], spanning [lo, hi] along
// `along`; every tenth brighter, the one through 0 in the colour of the axis it runs along.
void addLines(GeometryData &out, int axis, int along, long first, long last, double step, double lo,
              double hi)
{
    const QColor minor(255, 255, 255);
    for (long i = first; i <= last; ++i) {
        float a[3] = {0, 0, 0};
        float b[3] = {0, 0, 0};
        a[axis] = b[axis] = float(i * step);
        a[along] = float(lo);
        b[along] = float(hi);
        std::uint32_t color;
        if (i == 0)
            color = pack(axisColor(along), 0.85f);
        else if (i % 10 == 0)
            color = pack(minor, 0.16f);
        else
            color = pack(minor, 0.06f);
        out.addLine(a, b, color);
    }
}

} // namespace

QColor axisColor(int axis)
{
    switch (axis) {
    case 0:
        return QColor(232, 72, 72);
    case 1:
        return QColor(110, 205, 70);
    default:
        return QColor(70, 130, 240);
    }
}

GeometryData backgroundQuad(const QColor &top, const QColor &bottom)
{
    GeometryData data;
    const std::uint32_t t = pack(top, 1.0f);
    const std::uint32_t b = pack(bottom, 1.0f);
    data.addVertex(-1, -1, 0, b);
    data.addVertex(1, -1, 0, b);
    data.addVertex(1, 1, 0, t);
    data.addVertex(-1, 1, 0, t);
    data.indices = {0, 1, 2, 0, 2, 3};
    return data;
}

GridEntity::GridEntity(ViewKind view, Qt3DCore::QNode *parent)
    : GeometryEntity(Qt3DRender::QGeometryRenderer::Lines, parent), m_view(view)
{
    auto *material =
        viewportmaterials::createFlat(viewportmaterials::FlatStyle::Overlay, Qt::white, this);
    addComponent(material);
    if (view == ViewKind::Perspective)
        m_fade = viewportmaterials::parameter(material, "fadeRadius");
}

void GridEntity::update(const ViewCamera &camera, double aspect, double viewHeightPx, double unit)
{
    unit = unit > 0.0 && std::isfinite(unit) ? unit : 1.0;
    int h = 0;
    int v = 1;
    planeAxes(m_view, &h, &v);
    GeometryData data;
    if (m_view == ViewKind::Perspective) {
        // A floor of 6 × 6 units around the origin in tenths, fading towards its edge.
        const double step = unit / 10.0;
        const long n = 30;
        addLines(data, h, v, -n, n, step, -n * step, n * step);
        addLines(data, v, h, -n, n, step, -n * step, n * step);
        if (m_fade)
            m_fade->setValue(float(n * step * 0.75));
        setData(data);
        return;
    }
    // Orthographic: cover the visible rectangle of the view plane, spacing by the zoom.
    const double unitsPerPixel = camera.unitsPerPixel(viewHeightPx);
    double step = unit / 10.0;
    while (step / unitsPerPixel < kMinLineSpacingPx)
        step *= 10.0;
    const Eigen::Vector3d target = camera.target();
    const double halfV = camera.orthoHalfHeight();
    const double halfH = halfV * aspect;
    const double hLo = target[h] - halfH * 1.05, hHi = target[h] + halfH * 1.05;
    // The top view shows −Z up, which only flips the range, not the set of lines.
    const double vLo = target[v] - halfV * 1.05, vHi = target[v] + halfV * 1.05;
    // Lines of constant h (vertical on screen), then of constant v (horizontal on screen).
    addLines(data, h, v, long(std::floor(hLo / step)), long(std::ceil(hHi / step)), step, vLo, vHi);
    addLines(data, v, h, long(std::floor(vLo / step)), long(std::ceil(vHi / step)), step, hLo, hHi);
    setData(data);
}

} // namespace marionette
