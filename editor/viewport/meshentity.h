#pragma once

#include "closedsurfaces.h"

#include "viewportwidget.h"

#include "editor/application/editorstate.h"
#include "editor/application/posedmesh.h"

#include <Eigen/Geometry>
#include <QImage>
#include <Qt3DCore/QEntity>

#include <array>
#include <cstdint>
#include <initializer_list>
#include <span>
#include <vector>

namespace Qt3DCore {
class QAttribute;
class QBuffer;
class QGeometry;
} // namespace Qt3DCore
namespace Qt3DRender {
class QGeometryRenderer;
class QLayer;
class QMaterial;
} // namespace Qt3DRender

namespace marionette {

class TexturedSurface;
struct SurfacePart;

/// The document's skinned mesh: a triangle entity (solid or X-ray material) and a line entity
/// (wireframe) sharing one dynamic position buffer updated with QBuffer::setData on every pose
/// change, plus a per-vertex RGBA colour buffer (white; the weights display will fill it).
///
/// In the solid modes the closed parts of the mesh draw one-sided (ClosedSurfaces says which;
/// in the per-corner layout, see below):
/// one index buffer holds the two-sided triangles, then those drawn with back faces culled,
/// then those with front faces culled, and three entities draw its three ranges.
///
/// Layout: up to kSoupTriangleLimit triangles the buffers are an unindexed triangle soup so
/// MS3D's per-corner normals (hard edges) show exactly; above it (big imported scans) they are
/// indexed per vertex with vertex normals, to keep a 1M-triangle mesh near 30 MB instead of 90.
class MeshEntity : public Qt3DCore::QEntity
{
    Q_OBJECT

public:
    static constexpr std::size_t kSoupTriangleLimit = ViewportWidget::kTexturedTriangleLimit;

    MeshEntity(Qt3DRender::QLayer *solidLayer, Qt3DRender::QLayer *wireLayer,
               Qt3DCore::QNode *parent = nullptr);

    /// New topology (and positions): rebuilds every buffer.
    void setMesh(const MeshArrays &mesh);
    /// Same topology, new positions and normals (the real-time path).
    void updateGeometry(const MeshArrays &mesh);
    /// Per-vertex colours (RGBA8, see packColor), multiplied with the material colour; an empty
    /// span goes back to white.
    void setVertexColors(std::span<const std::uint32_t> colors);

    void setShading(ShadingMode mode);
    /// One flag per triangle (1: hidden, an MS3D hidden group): the surface leaves those out
    /// (the wireframe still shows them). Empty: all shown.
    void setHiddenFaces(std::vector<std::uint8_t> hidden);
    /// The textured mode's data (soup layout only; a bigger mesh draws solid): two floats per
    /// corner, the decoded textures, and one part per group.
    void setCornerUvs(std::span<const float> uvs);
    void setSurfaceTextures(const std::vector<QImage> &images);
    void setSurfaceParts(const std::vector<SurfacePart> &parts);
    /// True when the textured mode can draw this mesh (soup layout).
    bool canDrawTextured() const { return m_soup && m_triangleCount > 0; }
    int surfacePartCount() const;
    /// False while the textured mode's textures are still uploading.
    bool surfaceReady() const;
    /// While the camera moves, a big mesh (above kProxyTriangleLimit) is drawn from a coarse
    /// proxy over the same vertex buffers, and its wireframe is left out; the full mesh comes
    /// back when navigation ends.
    void setNavigating(bool navigating);
    static constexpr std::size_t kProxyTriangleLimit = 250000;
    /// Size of the proxy: llvmpipe draws ~60k triangles in a few ms, so even the quad layout
    /// (four views) stays interactive.
    static constexpr std::size_t kProxyTriangles = 60000;
    /// Triangles of the navigation proxy (0 when the mesh is small enough to need none).
    std::size_t proxyTriangleCount() const { return m_proxyTriangleCount; }
    void setMeshVisible(bool visible);
    bool isEmpty() const { return m_triangleCount == 0; }
    std::size_t triangleCount() const { return m_triangleCount; }
    bool usesTriangleSoup() const { return m_soup; }
    /// Triangles the solid modes draw with one side culled (closed parts): for tests.
    std::size_t oneSidedTriangleCount() const;
    /// Off: every triangle two-sided, as before closed parts were found (tests compare the two).
    void setOneSidedDrawing(bool allowed);
    /// Bounds of the current (posed) positions; empty box without a mesh.
    Eigen::AlignedBox3d bounds() const { return m_bounds; }

private:
    void uploadPositions(const MeshArrays &mesh);
    void uploadColors();
    void uploadTriangleIndices();
    void applyIndexRanges(bool split);
    /// Which of the three solid entities draw, and their index ranges (after new indices or a
    /// mode change).
    void applySolidRanges();
    void ensureWireframe();
    void applyVisibility();
    static void useMaterial(Qt3DCore::QEntity *entity, Qt3DRender::QMaterial *wanted,
                            std::initializer_list<Qt3DRender::QMaterial *> all);

    Qt3DCore::QEntity *m_solid;        // two-sided triangles (all of them outside Solid modes)
    Qt3DCore::QEntity *m_solidOutward; // closed parts, back faces culled
    Qt3DCore::QEntity *m_solidInward;  // closed parts wound inside out, front faces culled
    Qt3DCore::QEntity *m_proxy;
    Qt3DCore::QEntity *m_wire;
    TexturedSurface *m_surface;
    Qt3DRender::QGeometryRenderer *m_solidRenderer;
    Qt3DRender::QGeometryRenderer *m_outwardRenderer;
    Qt3DRender::QGeometryRenderer *m_inwardRenderer;
    Qt3DRender::QGeometryRenderer *m_wireRenderer;
    Qt3DRender::QGeometryRenderer *m_proxyRenderer;
    Qt3DCore::QBuffer *m_proxyIndices;
    Qt3DCore::QAttribute *m_proxyIndexAttribute;
    std::vector<Qt3DCore::QAttribute *> m_proxyVertexAttributes;
    Qt3DCore::QBuffer *m_positions;
    Qt3DCore::QBuffer *m_normals;
    Qt3DCore::QBuffer *m_colors;
    Qt3DCore::QBuffer *m_triangleIndices;
    Qt3DCore::QBuffer *m_edgeIndices;
    std::vector<Qt3DCore::QAttribute *> m_solidVertexAttributes; // position, normal, colour
    std::vector<Qt3DCore::QAttribute *> m_wireVertexAttributes;  // position, colour
    Qt3DCore::QAttribute *m_triangleIndexAttribute;
    Qt3DCore::QAttribute *m_edgeIndexAttribute;
    Qt3DCore::QGeometry *m_solidGeometry;
    Qt3DRender::QMaterial *m_solidMaterial;
    Qt3DRender::QMaterial *m_outwardMaterial;
    Qt3DRender::QMaterial *m_inwardMaterial;
    Qt3DRender::QMaterial *m_xrayMaterial;
    Qt3DRender::QMaterial *m_depthMaterial;
    Qt3DRender::QMaterial *m_wireMaterial;       // on the solid surface
    Qt3DRender::QMaterial *m_hiddenWireMaterial; // alone: hidden lines dimmed

    ShadingMode m_shading = ShadingMode::Solid;
    bool m_visible = true;
    bool m_soup = true;
    bool m_wireDirty = true;
    bool m_navigating = false;
    std::size_t m_proxyTriangleCount = 0;
    std::size_t m_vertexCount = 0;
    std::size_t m_triangleCount = 0;
    std::vector<std::uint32_t> m_triangles;    // copy of the topology (soup gathers, edges)
    std::vector<std::uint32_t> m_vertexColors; // per mesh vertex, empty = white
    std::vector<std::uint8_t> m_hiddenFaces;   // per triangle, empty = none hidden
    std::vector<float> m_scratch;              // soup gather buffer, reused
    Eigen::AlignedBox3d m_bounds;
    ClosedSurfaces m_closed;
    bool m_indexed = false;
    bool m_oneSidedAllowed = true;
    // Index counts of the three ranges: two-sided, outward (cull back), inward (cull front).
    std::array<std::size_t, 3> m_rangeCounts{};
};

} // namespace marionette
