#include "texturedsurface.h"

#include "texturedquad.h"
#include "viewportmaterials.h"

#include <Qt3DCore/QAttribute>
#include <Qt3DCore/QBuffer>
#include <Qt3DCore/QGeometry>
#include <Qt3DRender/QGeometryRenderer>
#include <Qt3DRender/QLayer>
#include <Qt3DRender/QMaterial>
#include <Qt3DRender/QTexture>

#include <algorithm>

namespace marionette {

using Qt3DCore::QAttribute;

namespace {

Qt3DRender::QTexture2D *makeTexture(const QImage &image, Qt3DCore::QNode *parent)
{
    auto *texture = new Qt3DRender::QTexture2D(parent);
    auto *data = new ImageTextureData(texture);
    data->setImage(image.convertToFormat(QImage::Format_ARGB32_Premultiplied));
    texture->addTextureImage(data);
    texture->setFormat(Qt3DRender::QAbstractTexture::RGBA8_UNorm);
    texture->setGenerateMipMaps(true);
    texture->setMinificationFilter(Qt3DRender::QAbstractTexture::LinearMipMapLinear);
    texture->setMagnificationFilter(Qt3DRender::QAbstractTexture::Linear);
    // MS3D UVs outside [0, 1] tile the image, as MilkShape draws them.
    texture->wrapMode()->setX(Qt3DRender::QTextureWrapMode::Repeat);
    texture->wrapMode()->setY(Qt3DRender::QTextureWrapMode::Repeat);
    return texture;
}

} // namespace

TexturedSurface::TexturedSurface(Qt3DCore::QBuffer *positions, Qt3DCore::QBuffer *normals,
                                 Qt3DCore::QBuffer *colors, Qt3DRender::QLayer *layer,
                                 Qt3DCore::QNode *parent)
    : Qt3DCore::QEntity(parent), m_positions(positions), m_normals(normals), m_colors(colors),
      m_uvs(new Qt3DCore::QBuffer(this)), m_layer(layer)
{
    QImage white(1, 1, QImage::Format_ARGB32_Premultiplied);
    white.fill(Qt::white);
    m_white = makeTexture(white, this);
}

void TexturedSurface::setCornerCount(std::size_t corners)
{
    m_corners = corners;
    for (QAttribute *a : m_vertexAttributes)
        a->setCount(uint(corners));
    if (m_uvs->data().size() != qsizetype(corners * 2 * sizeof(float)))
        m_uvs->setData(QByteArray(qsizetype(corners * 2 * sizeof(float)), 0));
}

void TexturedSurface::setUvs(std::span<const float> uvs)
{
    if (uvs.size() != m_corners * 2)
        return;
    m_uvs->setData(QByteArray(reinterpret_cast<const char *>(uvs.data()),
                              qsizetype(uvs.size() * sizeof(float))));
}

void TexturedSurface::setTextures(const std::vector<QImage> &images)
{
    for (Qt3DRender::QTexture2D *texture : m_textures)
        delete texture;
    m_textures.clear();
    for (const QImage &image : images)
        m_textures.push_back(image.isNull() ? nullptr : makeTexture(image, this));
}

bool TexturedSurface::texturesReady() const
{
    if (!isEnabled() || m_parts.empty())
        return true;
    auto ready = [](const Qt3DRender::QTexture2D *texture) {
        const auto status = texture->status();
        return status == Qt3DRender::QAbstractTexture::Ready ||
               status == Qt3DRender::QAbstractTexture::Error;
    };
    if (!ready(m_white))
        return false;
    return std::all_of(m_textures.begin(), m_textures.end(),
                       [&](const Qt3DRender::QTexture2D *t) { return !t || ready(t); });
}

void TexturedSurface::setParts(const std::vector<SurfacePart> &parts)
{
    for (Qt3DCore::QEntity *part : m_parts)
        delete part;
    m_parts.clear();
    m_vertexAttributes.clear();
    for (const SurfacePart &part : parts) {
        if (part.corners.empty())
            continue;
        auto *entity = new Qt3DCore::QEntity(this);
        auto *renderer = new Qt3DRender::QGeometryRenderer(entity);
        auto *geometry = new Qt3DCore::QGeometry(renderer);
        auto attribute = [&](Qt3DCore::QBuffer *buffer, const QString &name,
                             QAttribute::VertexBaseType type, uint size) {
            auto *a = new QAttribute(buffer, name, type, size, uint(m_corners), 0, 0, geometry);
            geometry->addAttribute(a);
            m_vertexAttributes.push_back(a);
        };
        attribute(m_positions, QAttribute::defaultPositionAttributeName(), QAttribute::Float, 3);
        attribute(m_normals, QAttribute::defaultNormalAttributeName(), QAttribute::Float, 3);
        attribute(m_colors, QAttribute::defaultColorAttributeName(), QAttribute::UnsignedByte, 4);
        attribute(m_uvs, QAttribute::defaultTextureCoordinateAttributeName(), QAttribute::Float, 2);
        auto *indices = new Qt3DCore::QBuffer(geometry);
        indices->setData(QByteArray(reinterpret_cast<const char *>(part.corners.data()),
                                    qsizetype(part.corners.size() * sizeof(std::uint32_t))));
        auto *index = new QAttribute(geometry);
        index->setAttributeType(QAttribute::IndexAttribute);
        index->setVertexBaseType(QAttribute::UnsignedInt);
        index->setBuffer(indices);
        index->setCount(uint(part.corners.size()));
        geometry->addAttribute(index);
        renderer->setGeometry(geometry);
        renderer->setPrimitiveType(Qt3DRender::QGeometryRenderer::Triangles);
        renderer->setVertexCount(int(part.corners.size()));
        Qt3DRender::QTexture2D *texture = part.texture >= 0 && part.texture < int(m_textures.size())
                                              ? m_textures[part.texture]
                                              : nullptr;
        entity->addComponent(renderer);
        entity->addComponent(viewportmaterials::createTexturedLit(
            texture ? texture : m_white, texture != nullptr, part.color, part.alpha, entity));
        entity->addComponent(m_layer);
        m_parts.push_back(entity);
    }
}

} // namespace marionette
