#pragma once

#include <Eigen/Core>
#include <QImage>
#include <Qt3DCore/QEntity>
#include <Qt3DRender/QPaintedTextureImage>

namespace Qt3DRender {
class QMaterial;
class QParameter;
class QTexture2D;
} // namespace Qt3DRender

namespace marionette {

class GeometryEntity;

/// A texture image whose content is a QImage (decoded sketch, text drawn on the CPU).
class ImageTextureData : public Qt3DRender::QPaintedTextureImage
{
    Q_OBJECT

public:
    explicit ImageTextureData(Qt3DCore::QNode *parent = nullptr);
    void setImage(const QImage &image);
    const QImage &image() const { return m_image; }

protected:
    void paint(QPainter *painter) override;

private:
    QImage m_image;
};

/// An unlit textured quad with an opacity, drawn without depth over what its layer's pass has
/// drawn before (reference sketches in model space, HUD text in pixel space).
class TexturedQuad : public Qt3DCore::QEntity
{
    Q_OBJECT

public:
    /// `smooth`: linear filtering with mipmaps (sketches); otherwise nearest (1:1 HUD text).
    explicit TexturedQuad(bool smooth, Qt3DCore::QNode *parent = nullptr);

    void setImage(const QImage &image);
    QSize imageSize() const { return m_data->image().size(); }
    /// Corners in the entity's space: `origin` is where the image's top-left goes, `right` and
    /// `down` span its width and height.
    void setCorners(const Eigen::Vector3d &origin, const Eigen::Vector3d &right,
                    const Eigen::Vector3d &down);
    void setOpacity(float opacity);

private:
    GeometryEntity *m_quad;
    ImageTextureData *m_data;
    Qt3DRender::QTexture2D *m_texture;
    Qt3DRender::QParameter *m_opacity;
};

/// Draws `text` as a label image: light text on a translucent dark rounded pill (HUD labels),
/// or with `pill` false just the text with a soft shadow.
QImage labelImage(const QString &text, const QColor &color, int pointSize, bool pill = true);

} // namespace marionette
