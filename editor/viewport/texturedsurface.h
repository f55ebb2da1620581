#pragma once

#include <QColor>
#include <QImage>
#include <Qt3DCore/QEntity>

#include <cstdint>
#include <span>
#include <vector>

namespace Qt3DCore {
class QAttribute;
class QBuffer;
} // namespace Qt3DCore
namespace Qt3DRender {
class QLayer;
class QTexture2D;
} // namespace Qt3DRender

namespace marionette {

/// One draw of the textured mode: the corners (indices into the triangle soup) of the faces of
/// one MS3D group, in its material's diffuse colour and opacity, with its texture.
struct SurfacePart
{
    std::vector<std::uint32_t> corners;
    QColor color = QColor(204, 204, 204);
    float alpha = 1.0f;
    /// Index into the images given to setTextures(), -1 for none (colour only).
    int texture = -1;
};

/// The mesh in the textured shading mode: one draw per part (group) over the mesh's own
/// triangle-soup buffers (positions, normals, colours: shared, not copied) plus per-corner
/// texture coordinates. One draw per group was measured against a texture array: the real
/// characters have 1–12 groups and 1–4 textures of different sizes, which an array would pad to
/// the largest; a few draws cost nothing next to the vertex upload. Textures repeat (UVs
/// outside [0, 1] tile), are mipmapped, and keep their alpha (hair blends).
class TexturedSurface : public Qt3DCore::QEntity
{
    Q_OBJECT

public:
    TexturedSurface(Qt3DCore::QBuffer *positions, Qt3DCore::QBuffer *normals,
                    Qt3DCore::QBuffer *colors, Qt3DRender::QLayer *layer,
                    Qt3DCore::QNode *parent = nullptr);

    /// Number of corners in the shared buffers (3 per triangle).
    void setCornerCount(std::size_t corners);
    /// Two floats (u, t) per corner, t from the top of the image as MS3D stores it.
    void setUvs(std::span<const float> uvs);
    /// The decoded textures the parts refer to (replaces the old ones).
    void setTextures(const std::vector<QImage> &images);
    void setParts(const std::vector<SurfacePart> &parts);
    int partCount() const { return int(m_parts.size()); }
    /// False while a texture the parts use is still being uploaded (Qt3D leaves a draw whose
    /// texture is not ready out of the frame).
    bool texturesReady() const;

private:
    Qt3DCore::QBuffer *m_positions;
    Qt3DCore::QBuffer *m_normals;
    Qt3DCore::QBuffer *m_colors;
    Qt3DCore::QBuffer *m_uvs;
    Qt3DRender::QLayer *m_layer;
    Qt3DRender::QTexture2D *m_white;
    std::vector<Qt3DRender::QTexture2D *> m_textures;
    std::vector<Qt3DCore::QEntity *> m_parts;
    std::vector<Qt3DCore::QAttribute *> m_vertexAttributes;
    std::size_t m_corners = 0;
};

} // namespace marionette
