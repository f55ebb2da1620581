#pragma once

#include <Qt3DCore/QEntity>
#include <Qt3DRender/QGeometryRenderer>

#include <cstdint>
#include <vector>

namespace Qt3DCore {
class QAttribute;
class QBuffer;
class QGeometry;
class QTransform;
} // namespace Qt3DCore

namespace marionette {

/// CPU-side content of a small dynamic geometry (grid, skeleton, HUD, sketches): positions,
/// optional normals, RGBA8 colours (0xAABBGGRR, bytes R,G,B,A in memory), texture coordinates and
/// indices. Empty arrays are simply not used.
struct GeometryData
{
    std::vector<float> positions;       // 3 per vertex
    std::vector<float> normals;         // 3 per vertex, or empty
    std::vector<std::uint32_t> colors;  // 1 per vertex, or empty (white)
    std::vector<float> texCoords;       // 2 per vertex, or empty
    std::vector<std::uint32_t> indices; // or empty (non-indexed)

    int vertexCount() const { return static_cast<int>(positions.size() / 3); }
    void clear();
    /// Appends a vertex; returns its index.
    std::uint32_t addVertex(float x, float y, float z, std::uint32_t color);
    /// Appends a line between two new vertices of one colour.
    void addLine(const float *a, const float *b, std::uint32_t color);
};

/// Packs 0..1 floats into the RGBA8 layout of GeometryData::colors.
std::uint32_t packColor(float r, float g, float b, float a = 1.0f);

/// An entity with one QGeometryRenderer whose buffers are replaced wholesale by setData()
/// (QBuffer::setData: Qt3D uploads the new bytes on the next frame). Has a QTransform component.
class GeometryEntity : public Qt3DCore::QEntity
{
    Q_OBJECT

public:
    GeometryEntity(Qt3DRender::QGeometryRenderer::PrimitiveType primitive,
                   Qt3DCore::QNode *parent = nullptr);

    void setData(const GeometryData &data);
    Qt3DCore::QTransform *transform() const { return m_transform; }
    Qt3DRender::QGeometryRenderer *renderer() const { return m_renderer; }

private:
    Qt3DRender::QGeometryRenderer *m_renderer;
    Qt3DCore::QGeometry *m_geometry;
    Qt3DCore::QTransform *m_transform;
    Qt3DCore::QBuffer *m_vertexBuffer;
    Qt3DCore::QBuffer *m_indexBuffer;
    Qt3DCore::QAttribute *m_position;
    Qt3DCore::QAttribute *m_normal;
    Qt3DCore::QAttribute *m_color;
    Qt3DCore::QAttribute *m_texCoord;
    Qt3DCore::QAttribute *m_index;
};

} // namespace marionette
