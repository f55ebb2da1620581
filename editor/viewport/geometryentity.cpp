#include "geometryentity.h"

#include <Qt3DCore/QAttribute>
#include <Qt3DCore/QBuffer>
#include <Qt3DCore/QGeometry>
#include <Qt3DCore/QTransform>

#include <algorithm>
#include <cstring>

namespace marionette {

using Qt3DCore::QAttribute;

void GeometryData::clear()
{
    positions.clear();
    normals.clear();
    colors.clear();
    texCoords.clear();
    indices.clear();
}

std::uint32_t GeometryData::addVertex(float x, float y, float z, std::uint32_t color)
{
    const auto index = static_cast<std::uint32_t>(vertexCount());
    positions.insert(positions.end(), {x, y, z});
    colors.push_back(color);
    return index;
}

void GeometryData::addLine(const float *a, const float *b, std::uint32_t color)
{
    addVertex(a[0], a[1], a[2], color);
    addVertex(b[0], b[1], b[2], color);
}

std::uint32_t packColor(float r, float g, float b, float a)
{
    auto byte = [](float v) {
        return static_cast<std::uint32_t>(std::clamp(v, 0.0f, 1.0f) * 255.0f + 0.5f);
    };
    return byte(r) | (byte(g) << 8) | (byte(b) << 16) | (byte(a) << 24);
}

namespace {

QAttribute *attribute(Qt3DCore::QGeometry *geometry, Qt3DCore::QBuffer *buffer, const QString &name,
                      QAttribute::VertexBaseType type, uint size)
{
    auto *a = new QAttribute(geometry);
    a->setName(name);
    a->setBuffer(buffer);
    a->setAttributeType(QAttribute::VertexAttribute);
    a->setVertexBaseType(type);
    a->setVertexSize(size);
    a->setCount(0);
    geometry->addAttribute(a);
    return a;
}

} // namespace

GeometryEntity::GeometryEntity(Qt3DRender::QGeometryRenderer::PrimitiveType primitive,
                               Qt3DCore::QNode *parent)
    : Qt3DCore::QEntity(parent), m_renderer(new Qt3DRender::QGeometryRenderer(this)),
      m_geometry(new Qt3DCore::QGeometry(m_renderer)), m_transform(new Qt3DCore::QTransform(this)),
      m_vertexBuffer(new Qt3DCore::QBuffer(m_geometry)),
      m_indexBuffer(new Qt3DCore::QBuffer(m_geometry))
{
    // One interleaved-by-block buffer: [positions | normals | colours | texcoords].
    m_position = attribute(m_geometry, m_vertexBuffer, QAttribute::defaultPositionAttributeName(),
                           QAttribute::Float, 3);
    m_normal = attribute(m_geometry, m_vertexBuffer, QAttribute::defaultNormalAttributeName(),
                         QAttribute::Float, 3);
    m_color = attribute(m_geometry, m_vertexBuffer, QAttribute::defaultColorAttributeName(),
                        QAttribute::UnsignedByte, 4);
    m_texCoord =
        attribute(m_geometry, m_vertexBuffer, QAttribute::defaultTextureCoordinateAttributeName(),
                  QAttribute::Float, 2);
    m_index = new QAttribute(m_geometry);
    m_index->setAttributeType(QAttribute::IndexAttribute);
    m_index->setVertexBaseType(QAttribute::UnsignedInt);
    m_index->setBuffer(m_indexBuffer);
    m_index->setCount(0);
    m_geometry->addAttribute(m_index);

    m_renderer->setGeometry(m_geometry);
    m_renderer->setPrimitiveType(primitive);
    addComponent(m_renderer);
    addComponent(m_transform);
}

void GeometryEntity::setData(const GeometryData &data)
{
    const int n = data.vertexCount();
    // Missing per-vertex arrays are filled with neutral values so every attribute the shaders
    // read is valid.
    const size_t positionBytes = size_t(n) * 3 * sizeof(float);
    const size_t normalBytes = positionBytes;
    const size_t colorBytes = size_t(n) * sizeof(std::uint32_t);
    const size_t texBytes = size_t(n) * 2 * sizeof(float);
    QByteArray bytes(qsizetype(positionBytes + normalBytes + colorBytes + texBytes),
                     Qt::Uninitialized);
    char *out = bytes.data();
    std::memcpy(out, data.positions.data(), positionBytes);
    out += positionBytes;
    if (data.normals.size() == size_t(n) * 3) {
        std::memcpy(out, data.normals.data(), normalBytes);
    } else {
        auto *normals = reinterpret_cast<float *>(out);
        for (int i = 0; i < n; ++i) {
            normals[3 * i] = 0.0f;
            normals[3 * i + 1] = 0.0f;
            normals[3 * i + 2] = 1.0f;
        }
    }
    out += normalBytes;
    if (data.colors.size() == size_t(n))
        std::memcpy(out, data.colors.data(), colorBytes);
    else
        std::memset(out, 0xff, colorBytes);
    out += colorBytes;
    if (data.texCoords.size() == size_t(n) * 2)
        std::memcpy(out, data.texCoords.data(), texBytes);
    else
        std::memset(out, 0, texBytes);
    m_vertexBuffer->setData(bytes);

    m_position->setByteOffset(0);
    m_normal->setByteOffset(uint(positionBytes));
    m_color->setByteOffset(uint(positionBytes + normalBytes));
    m_texCoord->setByteOffset(uint(positionBytes + normalBytes + colorBytes));
    for (QAttribute *a : {m_position, m_normal, m_color, m_texCoord})
        a->setCount(uint(n));

    if (!data.indices.empty()) {
        m_indexBuffer->setData(QByteArray(reinterpret_cast<const char *>(data.indices.data()),
                                          qsizetype(data.indices.size() * sizeof(std::uint32_t))));
        m_index->setCount(uint(data.indices.size()));
        if (!m_geometry->attributes().contains(m_index))
            m_geometry->addAttribute(m_index);
        m_renderer->setVertexCount(int(data.indices.size()));
    } else {
        if (m_geometry->attributes().contains(m_index))
            m_geometry->removeAttribute(m_index);
        m_renderer->setVertexCount(n);
    }
    m_renderer->setEnabled(n > 0);
}

} // namespace marionette
