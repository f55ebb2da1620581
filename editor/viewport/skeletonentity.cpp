#include "skeletonentity.h"

#include "geometryentity.h"
#include "viewportmaterials.h"

#include "model/rig.h"

#include <Qt3DRender/QLayer>
#include <Qt3DRender/QMaterial>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace marionette {

namespace {

std::uint32_t pack(const QColor &c)
{
    return packColor(float(c.redF()), float(c.greenF()), float(c.blueF()), 1.0f);
}

QColor lighten(const QColor &c)
{
    return QColor::fromRgbF(0.45f + 0.55f * c.redF(), 0.45f + 0.55f * c.greenF(),
                            0.45f + 0.55f * c.blueF());
}

void addVertex(GeometryData &out, const Eigen::Vector3d &p, const Eigen::Vector3d &n,
               std::uint32_t color)
{
    out.positions.insert(out.positions.end(), {float(p.x()), float(p.y()), float(p.z())});
    out.normals.insert(out.normals.end(), {float(n.x()), float(n.y()), float(n.z())});
    out.colors.push_back(color);
}

// A UV sphere of 16 segments × 10 rings: round at the sizes joints are drawn (a few to a few
// dozen pixels) and ~300 triangles, so 146 joints stay a small buffer.
void addSphere(GeometryData &out, const Eigen::Vector3d &centre, double radius, std::uint32_t color)
{
    constexpr int kSegments = 16;
    constexpr int kRings = 10;
    const auto first = std::uint32_t(out.vertexCount());
    for (int r = 0; r <= kRings; ++r) {
        const double phi = std::numbers::pi * r / kRings;
        for (int s = 0; s <= kSegments; ++s) {
            const double theta = 2.0 * std::numbers::pi * s / kSegments;
            const Eigen::Vector3d n(std::sin(phi) * std::cos(theta), std::cos(phi),
                                    std::sin(phi) * std::sin(theta));
            addVertex(out, centre + radius * n, n, color);
        }
    }
    for (int r = 0; r < kRings; ++r) {
        for (int s = 0; s < kSegments; ++s) {
            const std::uint32_t a = first + r * (kSegments + 1) + s;
            const std::uint32_t b = a + kSegments + 1;
            // Counter-clockwise seen from outside (back faces are culled).
            out.indices.insert(out.indices.end(), {a, a + 1, b, a + 1, b + 1, b});
        }
    }
}

// Blender-style octahedral bone: widest a fifth of the way from head to tail.
void addBone(GeometryData &out, const Eigen::Vector3d &head, const Eigen::Vector3d &tail,
             double jointRadius, std::uint32_t color)
{
    const Eigen::Vector3d axis = tail - head;
    const double length = axis.norm();
    if (length < 1e-9)
        return;
    const Eigen::Vector3d d = axis / length;
    const Eigen::Vector3d helper =
        std::abs(d.y()) < 0.9 ? Eigen::Vector3d::UnitY() : Eigen::Vector3d::UnitX();
    const Eigen::Vector3d u = d.cross(helper).normalized();
    const Eigen::Vector3d v = d.cross(u);
    const double width = std::clamp(0.09 * length, 0.45 * jointRadius, 0.9 * jointRadius);
    const Eigen::Vector3d waist = head + 0.2 * axis;
    const Eigen::Vector3d ring[4] = {waist + width * u, waist + width * v, waist - width * u,
                                     waist - width * v};
    for (int k = 0; k < 4; ++k) {
        const Eigen::Vector3d &a = ring[k];
        const Eigen::Vector3d &b = ring[(k + 1) % 4];
        for (const bool toTail : {false, true}) {
            // Outward winding: (a, b, tail) and (b, a, head).
            const Eigen::Vector3d &apex = toTail ? tail : head;
            const Eigen::Vector3d &p0 = toTail ? a : b;
            const Eigen::Vector3d &p1 = toTail ? b : a;
            Eigen::Vector3d n = (p1 - p0).cross(apex - p0).normalized();
            const auto base = std::uint32_t(out.vertexCount());
            addVertex(out, p0, n, color);
            addVertex(out, p1, n, color);
            addVertex(out, apex, n, color);
            out.indices.insert(out.indices.end(), {base, base + 1, base + 2});
        }
    }
}

} // namespace

SkeletonEntity::SkeletonEntity(Qt3DRender::QLayer *layer, Qt3DCore::QNode *parent)
    : Qt3DCore::QEntity(parent),
      m_geometry(new GeometryEntity(Qt3DRender::QGeometryRenderer::Triangles, this))
{
    m_geometry->addComponent(viewportmaterials::createLit(viewportmaterials::LitStyle::Opaque,
                                                          Qt::white, 1.0f, m_geometry));
    m_geometry->addComponent(layer);
}

void SkeletonEntity::update(const Rig &rig, const std::vector<JointId> &selection, JointId hovered,
                            double jointRadius)
{
    GeometryData data;
    const std::vector<RigJoint> &joints = rig.joints();
    const std::vector<Eigen::Matrix4d> world = rig.posedWorldMatrices();
    auto isSelected = [&](JointId id) {
        return std::find(selection.begin(), selection.end(), id) != selection.end();
    };
    auto position = [&](int index) -> Eigen::Vector3d {
        return world[index].topRightCorner<3, 1>();
    };
    for (int i = 0; i < int(joints.size()) && i < int(world.size()); ++i) {
        const RigJoint &joint = joints[i];
        QColor jointColor = joint.hasColor
                                ? QColor::fromRgbF(joint.color[0], joint.color[1], joint.color[2])
                                : defaultJointColor();
        if (isSelected(joint.id))
            jointColor = selectionColor();
        if (joint.id == hovered)
            jointColor = lighten(jointColor);
        addSphere(data, position(i), jointRadius, pack(jointColor));

        const int parent = rig.indexOf(joint.parent);
        if (parent >= 0) {
            QColor color = isSelected(joint.parent) ? selectionColor() : boneColor();
            if (joint.parent == hovered)
                color = lighten(color);
            addBone(data, position(parent), position(i), jointRadius, pack(color));
        }
    }
    m_geometry->setData(data);
    m_empty = data.positions.empty();
    m_geometry->setEnabled(m_visible && !m_empty);
}

void SkeletonEntity::setSkeletonVisible(bool visible)
{
    m_visible = visible;
    m_geometry->setEnabled(m_visible && !m_empty);
}

} // namespace marionette
