#include "editor/files/referenceplacement.h"

#include "model/document.h"

#include <QImage>

#include <algorithm>

namespace marionette {

ModelBounds ModelBounds::of(const Document &document)
{
    ModelBounds bounds;
    auto extend = [&bounds](const Eigen::Vector3d &p) {
        if (!p.allFinite())
            return;
        if (bounds.empty) {
            bounds.min = bounds.max = p;
            bounds.empty = false;
            return;
        }
        bounds.min = bounds.min.cwiseMin(p);
        bounds.max = bounds.max.cwiseMax(p);
    };
    const Mesh &mesh = document.mesh();
    for (const auto vh : mesh.vertices()) {
        const auto &p = mesh.point(vh);
        extend(Eigen::Vector3d(p[0], p[1], p[2]));
    }
    // The body is the mesh; only without one does the skeleton stand for it.
    if (bounds.empty) {
        for (const Eigen::Vector3d &p : document.rig().restWorldPositions())
            extend(p);
    }
    return bounds;
}

void placeReferenceImage(const Document &document, const QImage &image, ReferenceImage *target)
{
    const double aspect =
        image.isNull() || image.height() == 0 ? 1.0 : double(image.width()) / image.height();
    const ModelBounds bounds = ModelBounds::of(document);
    const Eigen::Vector3d size = bounds.max - bounds.min;
    const Eigen::Vector3d centre = (bounds.min + bounds.max) / 2.0;
    const double defaultHeight = 2.0 * document.content().unitsPerMetre;
    if (target->view == ReferenceView::Top) {
        double extent = std::max(size.x(), size.z());
        if (bounds.empty || extent <= 0.0)
            extent = defaultHeight;
        target->width = aspect >= 1.0 ? extent : extent * aspect;
        target->centre = bounds.empty ? QPointF(0, 0) : QPointF(centre.x(), centre.z());
        return;
    }
    double height = size.y();
    if (bounds.empty || height <= 0.0)
        height = defaultHeight;
    target->width = height * aspect;
    const double horizontal = target->view == ReferenceView::Front ? centre.x() : centre.z();
    // An empty scene: stand the sketch on the ground grid.
    target->centre = bounds.empty ? QPointF(0, height / 2.0) : QPointF(horizontal, centre.y());
}

} // namespace marionette
