#include "referenceplanes.h"

#include "texturedquad.h"

#include <Qt3DRender/QLayer>

#include <algorithm>
#include <set>

namespace marionette {

ReferencePlanes::ReferencePlanes(const std::array<Qt3DRender::QLayer *, 3> &layers,
                                 Qt3DCore::QNode *parent)
    : Qt3DCore::QEntity(parent), m_layers(layers)
{}

void ReferencePlanes::sync(const std::vector<ReferenceImage> &images)
{
    std::set<std::uint32_t> alive;
    for (const ReferenceImage &image : images) {
        alive.insert(image.id);
        Plane &plane = m_planes[image.id];
        const bool created = !plane.quad;
        if (created) {
            // Built off-scene and parented when complete: Qt3D then creates the backend of the
            // whole subtree at once. A texture created inside the live scene was never bound
            // (it sampled whatever texture the previous draw left on its unit).
            plane.quad = new TexturedQuad(true);
            plane.bytes.clear();
        }
        if (plane.bytes != image.bytes || plane.image.isNull()) {
            plane.bytes = image.bytes;
            plane.image = image.decode();
            plane.quad->setImage(plane.image);
        }
        if (plane.view != image.view ||
            !plane.quad->components().contains(m_layers[static_cast<int>(image.view)])) {
            plane.quad->removeComponent(m_layers[static_cast<int>(plane.view)]);
            plane.view = image.view;
            plane.quad->addComponent(m_layers[static_cast<int>(image.view)]);
        }
        const double w = image.width;
        const double h = image.heightFor(plane.image);
        const double cx = image.centre.x();
        const double cy = image.centre.y();
        // Top-left corner and the image's right/down directions as each view shows them.
        switch (image.view) {
        case ReferenceView::Front: // screen right +X, up +Y
            plane.quad->setCorners({cx - w / 2, cy + h / 2, 0.0}, {w, 0, 0}, {0, -h, 0});
            break;
        case ReferenceView::Side: // centre is (z, y); screen right +Z, up +Y
            plane.quad->setCorners({0.0, cy + h / 2, cx - w / 2}, {0, 0, w}, {0, -h, 0});
            break;
        case ReferenceView::Top: // centre is (x, z); screen right +X, up −Z
            plane.quad->setCorners({cx - w / 2, 0.0, cy - h / 2}, {w, 0, 0}, {0, 0, h});
            break;
        }
        plane.quad->setOpacity(float(std::clamp(image.opacity, 0.0, 1.0)));
        plane.quad->setEnabled(image.visible && !plane.image.isNull());
        if (created)
            plane.quad->setParent(this);
    }
    for (auto it = m_planes.begin(); it != m_planes.end();) {
        if (alive.count(it->first)) {
            ++it;
            continue;
        }
        delete it->second.quad;
        it = m_planes.erase(it);
    }
}

} // namespace marionette
