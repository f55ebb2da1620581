#include "texturedquad.h"

#include "geometryentity.h"
#include "viewportmaterials.h"

#include <Qt3DRender/QMaterial>
#include <Qt3DRender/QParameter>
#include <Qt3DRender/QTexture>

#include <QFont>
#include <QFontMetrics>
#include <QPainter>
#include <QPainterPath>

namespace marionette {

ImageTextureData::ImageTextureData(Qt3DCore::QNode *parent) : QPaintedTextureImage(parent)
{
    setSize(QSize(1, 1));
}

void ImageTextureData::setImage(const QImage &image)
{
    m_image = image.isNull() ? QImage(1, 1, QImage::Format_ARGB32_Premultiplied) : image;
    if (image.isNull())
        m_image.fill(Qt::transparent);
    if (size() != m_image.size())
        setSize(m_image.size());
    update();
}

void ImageTextureData::paint(QPainter *painter)
{
    painter->setCompositionMode(QPainter::CompositionMode_Source);
    painter->drawImage(0, 0, m_image);
}

TexturedQuad::TexturedQuad(bool smooth, Qt3DCore::QNode *parent)
    : Qt3DCore::QEntity(parent),
      m_quad(new GeometryEntity(Qt3DRender::QGeometryRenderer::Triangles, this)),
      m_texture(new Qt3DRender::QTexture2D(this))
{
    m_data = new ImageTextureData(m_texture);
    m_texture->addTextureImage(m_data);
    m_texture->setFormat(Qt3DRender::QAbstractTexture::RGBA8_UNorm);
    if (smooth) {
        m_texture->setGenerateMipMaps(true);
        m_texture->setMinificationFilter(Qt3DRender::QAbstractTexture::LinearMipMapLinear);
        m_texture->setMagnificationFilter(Qt3DRender::QAbstractTexture::Linear);
    } else {
        m_texture->setMinificationFilter(Qt3DRender::QAbstractTexture::Nearest);
        m_texture->setMagnificationFilter(Qt3DRender::QAbstractTexture::Nearest);
    }
    m_texture->wrapMode()->setX(Qt3DRender::QTextureWrapMode::ClampToEdge);
    m_texture->wrapMode()->setY(Qt3DRender::QTextureWrapMode::ClampToEdge);
    auto *material = viewportmaterials::createTextured(m_texture, 1.0f, m_quad);
    m_opacity = viewportmaterials::parameter(material, "opacity");
    m_quad->addComponent(material);
}

void TexturedQuad::setImage(const QImage &image)
{
    m_data->setImage(image.convertToFormat(QImage::Format_ARGB32_Premultiplied));
}

void TexturedQuad::setCorners(const Eigen::Vector3d &origin, const Eigen::Vector3d &right,
                              const Eigen::Vector3d &down)
{
    GeometryData data;
    const Eigen::Vector3d corners[4] = {origin, origin + right, origin + right + down,
                                        origin + down};
    // The painted image's first row is texture row 0 (top-left at t = 0).
    const float uv[8] = {0, 0, 1, 0, 1, 1, 0, 1};
    for (int i = 0; i < 4; ++i) {
        data.addVertex(float(corners[i].x()), float(corners[i].y()), float(corners[i].z()),
                       0xffffffffu);
        data.texCoords.insert(data.texCoords.end(), {uv[2 * i], uv[2 * i + 1]});
    }
    data.indices = {0, 1, 2, 0, 2, 3};
    m_quad->setData(data);
}

void TexturedQuad::setOpacity(float opacity)
{
    m_opacity->setValue(opacity);
}

QImage labelImage(const QString &text, const QColor &color, int pointSize, bool pill)
{
    QFont font;
    font.setPointSize(pointSize);
    font.setWeight(QFont::DemiBold);
    const QFontMetrics metrics(font);
    const int padX = pill ? 8 : 2;
    const int padY = pill ? 3 : 1;
    const QSize size(metrics.horizontalAdvance(text) + 2 * padX + 2,
                     metrics.height() + 2 * padY + 2);
    QImage image(size, QImage::Format_ARGB32_Premultiplied);
    image.fill(Qt::transparent);
    QPainter painter(&image);
    painter.setRenderHint(QPainter::Antialiasing);
    painter.setRenderHint(QPainter::TextAntialiasing);
    painter.setFont(font);
    if (pill) {
        QPainterPath path;
        path.addRoundedRect(QRectF(0.5, 0.5, size.width() - 1.0, size.height() - 1.0),
                            size.height() / 2.0 - 1.0, size.height() / 2.0 - 1.0);
        painter.fillPath(path, QColor(16, 18, 22, 170));
    } else {
        painter.setPen(QColor(0, 0, 0, 190));
        painter.drawText(QPoint(padX + 1, padY + metrics.ascent() + 1), text);
    }
    painter.setPen(color);
    painter.drawText(QPoint(padX, padY + metrics.ascent()), text);
    return image;
}

} // namespace marionette
