#pragma once

#include "model/referenceimage.h"

#include <QByteArray>
#include <Qt3DCore/QEntity>

#include <array>
#include <cstdint>
#include <map>
#include <vector>

namespace Qt3DRender {
class QLayer;
}

namespace marionette {

class TexturedQuad;

/// The document's reference sketches: one textured quad per image in the plane of its view,
/// carrying only that view's layer (so it shows in that view only), drawn before the grid and
/// the model (so it stands behind them) with the image's opacity. Re-decodes an image only when
/// its bytes change.
class ReferencePlanes : public Qt3DCore::QEntity
{
    Q_OBJECT

public:
    /// `layers`: the reference layer of the front, side and top views.
    ReferencePlanes(const std::array<Qt3DRender::QLayer *, 3> &layers,
                    Qt3DCore::QNode *parent = nullptr);

    void sync(const std::vector<ReferenceImage> &images);

private:
    struct Plane
    {
        TexturedQuad *quad = nullptr;
        QByteArray bytes;
        QImage image;
        ReferenceView view = ReferenceView::Front;
    };

    std::array<Qt3DRender::QLayer *, 3> m_layers;
    std::map<std::uint32_t, Plane> m_planes;
};

} // namespace marionette
