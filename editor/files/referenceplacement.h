#pragma once

#include "model/referenceimage.h"

#include <Eigen/Core>

class QImage;

namespace marionette {

class Document;

/// Axis-aligned box around the mesh, or around the skeleton's rest pivots when there is no
/// mesh (empty when there is neither).
struct ModelBounds
{
    Eigen::Vector3d min = Eigen::Vector3d::Zero();
    Eigen::Vector3d max = Eigen::Vector3d::Zero();
    bool empty = true;

    static ModelBounds of(const Document &document);
};

/// Where a newly imported sketch goes in `view`: centred on the model (on the grid when the
/// document is empty), as tall as the model (2 units when empty), width from the image's aspect.
/// For the top view the size follows the model's larger horizontal extent.
void placeReferenceImage(const Document &document, const QImage &image, ReferenceImage *target);

} // namespace marionette
