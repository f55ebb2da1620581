#include "meshentity.h"

#include "navigationproxy.h"
#include "texturedsurface.h"
#include "viewportmaterials.h"

#include <Qt3DCore/QAttribute>
#include <Qt3DCore/QBuffer>
#include <Qt3DCore/QGeometry>
#include <Qt3DRender/QGeometryRenderer>
#include <Qt3DRender/QLayer>
#include <Qt3DRender/QMaterial>
#include <Qt3DRender/QParameter>

#include <QColor>

#include <algorithm>
#include <cstring>

namespace marionette {

using Qt3DCore::QAttribute;
namespace vm = viewportmaterials;

namespace {

// A warm light grey, the "clay" of sculpting tools: reads as a shape under any light.
const QColor kClay(206, 201, 192);
const QColor kWireOnSolid(28, 30, 36, 110);
const QColor kWireFront(200, 214, 232, 230);
const QColor kWireHidden(150, 165, 190, 50);
constexpr float kXRayAlpha = 0.28f;

QAttribute *vertexAttribute(Qt3DCore::QGeometry *geometry, Qt3DCore::QBuffer *buffer,
                            const QString &name, QAttribute::VertexBaseType type, uint size)
{
    auto *a = new QAttribute(buffer, name, type, size, 0, 0, 0, geometry);
    geometry->addAttribute(a);
    return a;
}

QAttribute *indexAttribute(Qt3DCore::QGeometry *geometry, Qt3DCore::QBuffer *buffer)
{
    auto *a = new QAttribute(geometry);
    a->setAttributeType(QAttribute::IndexAttribute);
    a->setVertexBaseType(QAttribute::UnsignedInt);
    a->setBuffer(buffer);
    geometry->addAttribute(a);
    return a;
}

template <typename T> QByteArray bytesOf(const T *data, std::size_t count)
{
    return QByteArray(reinterpret_cast<const char *>(data), qsizetype(count * sizeof(T)));
}

} // namespace

MeshEntity::MeshEntity(Qt3DRender::QLayer *solidLayer, Qt3DRender::QLayer *wireLayer,
                       Qt3DCore::QNode *parent)
    : Qt3DCore::QEntity(parent), m_solid(new Qt3DCore::QEntity(this)),
      m_solidOutward(new Qt3DCore::QEntity(this)), m_solidInward(new Qt3DCore::QEntity(this)),
      m_proxy(new Qt3DCore::QEntity(this)), m_wire(new Qt3DCore::QEntity(this))
{
    m_solidRenderer = new Qt3DRender::QGeometryRenderer(m_solid);
    m_solidGeometry = new Qt3DCore::QGeometry(m_solidRenderer);
    m_positions = new Qt3DCore::QBuffer(m_solidGeometry);
    m_normals = new Qt3DCore::QBuffer(m_solidGeometry);
    m_colors = new Qt3DCore::QBuffer(m_solidGeometry);
    m_triangleIndices = new Qt3DCore::QBuffer(m_solidGeometry);
    m_solidVertexAttributes = {
        vertexAttribute(m_solidGeometry, m_positions, QAttribute::defaultPositionAttributeName(),
                        QAttribute::Float, 3),
        vertexAttribute(m_solidGeometry, m_normals, QAttribute::defaultNormalAttributeName(),
                        QAttribute::Float, 3),
        vertexAttribute(m_solidGeometry, m_colors, QAttribute::defaultColorAttributeName(),
                        QAttribute::UnsignedByte, 4)};
    m_triangleIndexAttribute = indexAttribute(m_solidGeometry, m_triangleIndices);
    m_solidRenderer->setGeometry(m_solidGeometry);
    m_solidRenderer->setPrimitiveType(Qt3DRender::QGeometryRenderer::Triangles);
    m_solidMaterial = vm::createLit(vm::LitStyle::Solid, kClay, 1.0f, m_solid);
    m_xrayMaterial = vm::createLit(vm::LitStyle::XRay, kClay, kXRayAlpha, m_solid);
    m_depthMaterial = vm::createLit(vm::LitStyle::DepthOnly, kClay, 1.0f, m_solid);
    m_solid->addComponent(m_solidRenderer);
    m_solid->addComponent(m_solidMaterial);
    m_solid->addComponent(solidLayer);
    // The closed parts: the same geometry and index buffer, their own ranges of it.
    m_outwardMaterial = vm::createLit(vm::LitStyle::SolidOutward, kClay, 1.0f, m_solidOutward);
    m_inwardMaterial = vm::createLit(vm::LitStyle::SolidInward, kClay, 1.0f, m_solidInward);
    m_outwardRenderer = new Qt3DRender::QGeometryRenderer(m_solidOutward);
    m_inwardRenderer = new Qt3DRender::QGeometryRenderer(m_solidInward);
    for (auto [entity, renderer, material] :
         {std::tuple{m_solidOutward, m_outwardRenderer, m_outwardMaterial},
          std::tuple{m_solidInward, m_inwardRenderer, m_inwardMaterial}}) {
        renderer->setGeometry(m_solidGeometry);
        renderer->setPrimitiveType(Qt3DRender::QGeometryRenderer::Triangles);
        entity->addComponent(renderer);
        entity->addComponent(material);
        entity->addComponent(solidLayer);
        entity->setEnabled(false);
    }
    m_surface = new TexturedSurface(m_positions, m_normals, m_colors, solidLayer, this);

    // The navigation proxy: same vertex buffers, its own (coarse) triangle list.
    m_proxyRenderer = new Qt3DRender::QGeometryRenderer(m_proxy);
    auto *proxyGeometry = new Qt3DCore::QGeometry(m_proxyRenderer);
    m_proxyIndices = new Qt3DCore::QBuffer(proxyGeometry);
    m_proxyVertexAttributes = {
        vertexAttribute(proxyGeometry, m_positions, QAttribute::defaultPositionAttributeName(),
                        QAttribute::Float, 3),
        vertexAttribute(proxyGeometry, m_normals, QAttribute::defaultNormalAttributeName(),
                        QAttribute::Float, 3),
        vertexAttribute(proxyGeometry, m_colors, QAttribute::defaultColorAttributeName(),
                        QAttribute::UnsignedByte, 4)};
    m_proxyIndexAttribute = indexAttribute(proxyGeometry, m_proxyIndices);
    m_proxyRenderer->setGeometry(proxyGeometry);
    m_proxyRenderer->setPrimitiveType(Qt3DRender::QGeometryRenderer::Triangles);
    m_proxy->addComponent(m_proxyRenderer);
    m_proxy->addComponent(m_solidMaterial);
    m_proxy->addComponent(solidLayer);

    m_wireRenderer = new Qt3DRender::QGeometryRenderer(m_wire);
    auto *wireGeometry = new Qt3DCore::QGeometry(m_wireRenderer);
    m_edgeIndices = new Qt3DCore::QBuffer(wireGeometry);
    m_wireVertexAttributes = {
        vertexAttribute(wireGeometry, m_positions, QAttribute::defaultPositionAttributeName(),
                        QAttribute::Float, 3),
        vertexAttribute(wireGeometry, m_colors, QAttribute::defaultColorAttributeName(),
                        QAttribute::UnsignedByte, 4)};
    m_edgeIndexAttribute = indexAttribute(wireGeometry, m_edgeIndices);
    m_wireRenderer->setGeometry(wireGeometry);
    m_wireRenderer->setPrimitiveType(Qt3DRender::QGeometryRenderer::Lines);
    m_wireMaterial = vm::createFlat(vm::FlatStyle::DepthTested, kWireOnSolid, m_wire);
    vm::parameter(m_wireMaterial, "useVertexColor")->setValue(0.0f);
    m_hiddenWireMaterial = vm::createHiddenLineWire(kWireFront, kWireHidden, m_wire);
    m_wire->addComponent(m_wireRenderer);
    m_wire->addComponent(wireLayer);

    applyVisibility();
}

void MeshEntity::setMesh(const MeshArrays &mesh)
{
    m_vertexCount = mesh.vertexPositions.size() / 3;
    m_triangleCount = mesh.triangles.size() / 3;
    m_triangles.assign(mesh.triangles.begin(), mesh.triangles.begin() + m_triangleCount * 3);
    // Indices out of range would read past the buffers: such a triangle is dropped to vertex 0.
    for (std::uint32_t &index : m_triangles) {
        if (index >= m_vertexCount)
            index = 0;
    }
    m_soup = m_triangleCount <= kSoupTriangleLimit;
    if (m_vertexColors.size() != m_vertexCount)
        m_vertexColors.clear();

    if (m_hiddenFaces.size() != m_triangleCount)
        m_hiddenFaces.clear();
    // Closed parts are looked for in the per-corner layout only: for a bigger mesh (a scan of
    // millions of triangles) the search took 0.7 s of its first frame and as much memory again
    // as its edges, so such a mesh draws two-sided, as it always did.
    if (m_soup)
        m_closed.analyse(std::span(mesh.vertexPositions.data(), m_vertexCount * 3), m_triangles);
    else
        m_closed.analyse({}, {});
    uploadTriangleIndices();
    const uint elements = uint(m_soup ? m_triangles.size() : m_vertexCount);
    for (QAttribute *a : m_solidVertexAttributes)
        a->setCount(elements);
    for (QAttribute *a : m_wireVertexAttributes)
        a->setCount(elements);

    m_proxyTriangleCount = 0;
    if (!m_soup && m_triangleCount > kProxyTriangleLimit) {
        const std::vector<std::uint32_t> proxy =
            clusteredTriangles(mesh.vertexPositions, m_triangles, kProxyTriangles);
        m_proxyTriangleCount = proxy.size() / 3;
        m_proxyIndices->setData(bytesOf(proxy.data(), proxy.size()));
        m_proxyIndexAttribute->setCount(uint(proxy.size()));
        m_proxyRenderer->setVertexCount(int(proxy.size()));
        for (QAttribute *a : m_proxyVertexAttributes)
            a->setCount(uint(m_vertexCount));
    } else {
        m_proxyIndices->setData({});
    }

    m_surface->setCornerCount(m_soup ? m_triangles.size() : 0);
    uploadPositions(mesh);
    uploadColors();
    m_wireDirty = true;
    applyVisibility();
}

void MeshEntity::uploadTriangleIndices()
{
    // The soup draws unindexed unless some faces are hidden (an MS3D hidden group) or some
    // parts draw one-sided; the indexed layout draws its vertex triangles, less the hidden
    // ones. Indexed, the triangles come in three ranges: two-sided, outward, inward.
    using Culling = ClosedSurfaces::Culling;
    const std::span<const Culling> culling = m_closed.culling();
    const bool oneSided =
        culling.size() == m_triangleCount &&
        std::any_of(culling.begin(), culling.end(), [](Culling c) { return c != Culling::None; });
    const bool hiding = !m_hiddenFaces.empty();
    m_indexed = !m_soup || hiding || oneSided;
    m_rangeCounts = {};
    if (!m_indexed) {
        m_rangeCounts[0] = m_triangles.size();
        m_triangleIndexAttribute->setCount(0);
        if (m_solidGeometry->attributes().contains(m_triangleIndexAttribute))
            m_solidGeometry->removeAttribute(m_triangleIndexAttribute);
        m_triangleIndices->setData({});
        applySolidRanges();
        return;
    }
    std::vector<std::uint32_t> indices;
    indices.reserve(m_triangles.size());
    for (Culling range : {Culling::None, Culling::Back, Culling::Front}) {
        const std::size_t before = indices.size();
        for (std::size_t t = 0; t < m_triangleCount; ++t) {
            if ((hiding && m_hiddenFaces[t]) || (oneSided ? culling[t] : Culling::None) != range)
                continue;
            if (m_soup)
                indices.insert(indices.end(), {std::uint32_t(3 * t), std::uint32_t(3 * t + 1),
                                               std::uint32_t(3 * t + 2)});
            else
                indices.insert(indices.end(), m_triangles.begin() + 3 * t,
                               m_triangles.begin() + 3 * t + 3);
        }
        m_rangeCounts[std::size_t(range)] = indices.size() - before;
    }
    m_triangleIndices->setData(bytesOf(indices.data(), indices.size()));
    m_triangleIndexAttribute->setCount(uint(indices.size()));
    if (!m_solidGeometry->attributes().contains(m_triangleIndexAttribute))
        m_solidGeometry->addAttribute(m_triangleIndexAttribute);
    applySolidRanges();
}

void MeshEntity::applyIndexRanges(bool split)
{
    // Split: each entity its own range; otherwise the first draws them all, two-sided.
    const std::size_t total = m_rangeCounts[0] + m_rangeCounts[1] + m_rangeCounts[2];
    m_solidRenderer->setIndexBufferByteOffset(0);
    m_solidRenderer->setVertexCount(int(split ? m_rangeCounts[0] : total));
    m_outwardRenderer->setIndexBufferByteOffset(int(m_rangeCounts[0] * sizeof(std::uint32_t)));
    m_outwardRenderer->setVertexCount(int(m_rangeCounts[1]));
    m_inwardRenderer->setIndexBufferByteOffset(
        int((m_rangeCounts[0] + m_rangeCounts[1]) * sizeof(std::uint32_t)));
    m_inwardRenderer->setVertexCount(int(m_rangeCounts[2]));
}

void MeshEntity::setOneSidedDrawing(bool allowed)
{
    m_oneSidedAllowed = allowed;
    applyVisibility();
}

std::size_t MeshEntity::oneSidedTriangleCount() const
{
    return (m_rangeCounts[1] + m_rangeCounts[2]) / 3;
}

void MeshEntity::setHiddenFaces(std::vector<std::uint8_t> hidden)
{
    const bool any = std::find(hidden.begin(), hidden.end(), 1) != hidden.end();
    if (!any || hidden.size() != m_triangleCount)
        hidden.clear();
    if (hidden == m_hiddenFaces)
        return;
    m_hiddenFaces = std::move(hidden);
    uploadTriangleIndices();
}

void MeshEntity::updateGeometry(const MeshArrays &mesh)
{
    if (mesh.vertexPositions.size() / 3 != m_vertexCount ||
        mesh.triangles.size() / 3 != m_triangleCount) {
        setMesh(mesh);
        return;
    }
    uploadPositions(mesh);
    // A mirror or a negative scale turns a closed part inside out: its culled side follows.
    if (m_closed.reorient(std::span(mesh.vertexPositions.data(), m_vertexCount * 3), m_triangles))
        uploadTriangleIndices();
}

void MeshEntity::uploadPositions(const MeshArrays &mesh)
{
    const float *p = mesh.vertexPositions.data();
    m_bounds.setEmpty();
    for (std::size_t v = 0; v < m_vertexCount; ++v)
        m_bounds.extend(Eigen::Vector3d(p[3 * v], p[3 * v + 1], p[3 * v + 2]));

    if (!m_soup) {
        m_positions->setData(bytesOf(p, m_vertexCount * 3));
        const bool haveNormals = mesh.vertexNormals.size() >= m_vertexCount * 3;
        m_normals->setData(haveNormals ? bytesOf(mesh.vertexNormals.data(), m_vertexCount * 3)
                                       : QByteArray(qsizetype(m_vertexCount * 12), 0));
        return;
    }
    // Triangle soup: gather each corner's vertex position; corner normals come per corner.
    const std::size_t corners = m_triangles.size();
    m_scratch.resize(corners * 3);
    for (std::size_t c = 0; c < corners; ++c)
        std::memcpy(&m_scratch[3 * c], p + 3 * std::size_t(m_triangles[c]), 3 * sizeof(float));
    m_positions->setData(bytesOf(m_scratch.data(), m_scratch.size()));
    if (mesh.cornerNormals.size() >= corners * 3) {
        m_normals->setData(bytesOf(mesh.cornerNormals.data(), corners * 3));
    } else {
        const float *n = mesh.vertexNormals.data();
        const bool haveNormals = mesh.vertexNormals.size() >= m_vertexCount * 3;
        for (std::size_t c = 0; c < corners; ++c) {
            if (haveNormals)
                std::memcpy(&m_scratch[3 * c], n + 3 * std::size_t(m_triangles[c]),
                            3 * sizeof(float));
            else
                std::fill_n(&m_scratch[3 * c], 3, 0.0f);
        }
        m_normals->setData(bytesOf(m_scratch.data(), m_scratch.size()));
    }
}

void MeshEntity::setVertexColors(std::span<const std::uint32_t> colors)
{
    if (colors.size() == m_vertexCount)
        m_vertexColors.assign(colors.begin(), colors.end());
    else
        m_vertexColors.clear();
    uploadColors();
}

void MeshEntity::uploadColors()
{
    const std::size_t elements = m_soup ? m_triangles.size() : m_vertexCount;
    if (m_vertexColors.empty()) {
        m_colors->setData(QByteArray(qsizetype(elements * 4), char(0xff)));
        return;
    }
    if (!m_soup) {
        m_colors->setData(bytesOf(m_vertexColors.data(), m_vertexColors.size()));
        return;
    }
    std::vector<std::uint32_t> corners(elements);
    for (std::size_t c = 0; c < elements; ++c)
        corners[c] = m_vertexColors[m_triangles[c]];
    m_colors->setData(bytesOf(corners.data(), corners.size()));
}

void MeshEntity::ensureWireframe()
{
    if (!m_wireDirty)
        return;
    m_wireDirty = false;
    // Unique undirected edges (a triangle's three, shared ones once), as vertex pairs.
    std::vector<std::uint64_t> edges;
    edges.reserve(m_triangles.size());
    for (std::size_t t = 0; t + 2 < m_triangles.size(); t += 3) {
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t a = m_triangles[t + k];
            const std::uint32_t b = m_triangles[t + (k + 1) % 3];
            edges.push_back((std::uint64_t(std::min(a, b)) << 32) | std::max(a, b));
        }
    }
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());

    // In the soup a vertex has one entry per corner: an edge joins any corner of each end.
    std::vector<std::uint32_t> corner;
    if (m_soup) {
        corner.assign(m_vertexCount, 0);
        for (std::size_t c = m_triangles.size(); c-- > 0;)
            corner[m_triangles[c]] = std::uint32_t(c);
    }
    std::vector<std::uint32_t> indices;
    indices.reserve(edges.size() * 2);
    for (std::uint64_t e : edges) {
        const auto a = std::uint32_t(e >> 32);
        const auto b = std::uint32_t(e & 0xffffffffu);
        indices.push_back(m_soup ? corner[a] : a);
        indices.push_back(m_soup ? corner[b] : b);
    }
    m_edgeIndices->setData(bytesOf(indices.data(), indices.size()));
    m_edgeIndexAttribute->setCount(uint(indices.size()));
    m_wireRenderer->setVertexCount(int(indices.size()));
}

void MeshEntity::setShading(ShadingMode mode)
{
    m_shading = mode;
    applyVisibility();
}

void MeshEntity::setCornerUvs(std::span<const float> uvs)
{
    if (m_soup)
        m_surface->setUvs(uvs);
}

void MeshEntity::setSurfaceTextures(const std::vector<QImage> &images)
{
    m_surface->setTextures(images);
}

void MeshEntity::setSurfaceParts(const std::vector<SurfacePart> &parts)
{
    m_surface->setParts(m_soup ? parts : std::vector<SurfacePart>{});
}

int MeshEntity::surfacePartCount() const
{
    return m_surface->partCount();
}

bool MeshEntity::surfaceReady() const
{
    return m_surface->texturesReady();
}

void MeshEntity::setNavigating(bool navigating)
{
    if (m_navigating == navigating)
        return;
    m_navigating = navigating;
    applyVisibility();
}

void MeshEntity::setMeshVisible(bool visible)
{
    m_visible = visible;
    applyVisibility();
}

void MeshEntity::applyVisibility()
{
    const bool any = m_visible && m_triangleCount > 0;
    const bool wire =
        any && (m_shading == ShadingMode::Wireframe || m_shading == ShadingMode::SolidWireframe);
    // Wireframe alone still draws the surface, into depth only, so the hidden lines can be
    // told apart from the visible ones.
    Qt3DRender::QMaterial *surface = m_shading == ShadingMode::XRay        ? m_xrayMaterial
                                     : m_shading == ShadingMode::Wireframe ? m_depthMaterial
                                                                           : m_solidMaterial;
    useMaterial(m_solid, surface, {m_solidMaterial, m_xrayMaterial, m_depthMaterial});
    useMaterial(m_proxy, surface, {m_solidMaterial, m_xrayMaterial, m_depthMaterial});
    useMaterial(m_wire, m_shading == ShadingMode::Wireframe ? m_hiddenWireMaterial : m_wireMaterial,
                {m_wireMaterial, m_hiddenWireMaterial});
    if (wire)
        ensureWireframe();
    const bool coarse = m_navigating && m_proxyTriangleCount > 0;
    const bool textured = any && m_shading == ShadingMode::Textured && m_soup;
    m_surface->setEnabled(textured);
    applySolidRanges();
    m_proxy->setEnabled(any && coarse);
    m_wire->setEnabled(wire && !coarse);
}

void MeshEntity::applySolidRanges()
{
    const bool any = m_visible && m_triangleCount > 0;
    const bool coarse = m_navigating && m_proxyTriangleCount > 0;
    const bool textured = any && m_shading == ShadingMode::Textured && m_soup;
    // One-sided closed parts in the opaque modes only: X-ray and the hidden-line wireframe show
    // what is behind the nearest surface, so every face stays two-sided there.
    const bool solidShown = any && !coarse && !textured;
    const bool split =
        solidShown && m_indexed && m_oneSidedAllowed &&
        (m_shading == ShadingMode::Solid || m_shading == ShadingMode::SolidWireframe);
    applyIndexRanges(split);
    m_solid->setEnabled(solidShown && (!split || m_rangeCounts[0] > 0));
    m_solidOutward->setEnabled(split && m_rangeCounts[1] > 0);
    m_solidInward->setEnabled(split && m_rangeCounts[2] > 0);
}

} // namespace marionette

namespace marionette {

void MeshEntity::useMaterial(Qt3DCore::QEntity *entity, Qt3DRender::QMaterial *wanted,
                             std::initializer_list<Qt3DRender::QMaterial *> all)
{
    for (Qt3DRender::QMaterial *material : all) {
        if (material != wanted && entity->components().contains(material))
            entity->removeComponent(material);
    }
    if (!entity->components().contains(wanted))
        entity->addComponent(wanted);
}

} // namespace marionette
