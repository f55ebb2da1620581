#include "selectionoverlay.h"

#include "geometryentity.h"
#include "viewportmaterials.h"

#include "editor/application/posedmesh.h"
#include "model/document.h"
#include "model/meshproperties.h"
#include "model/selection/documentselection.h"

#include <Qt3DRender/QLayer>
#include <Qt3DRender/QMaterial>

namespace marionette {

SelectionOverlay::SelectionOverlay(Qt3DRender::QLayer *layer, Qt3DCore::QNode *parent)
    : Qt3DCore::QEntity(parent),
      m_dots(new GeometryEntity(Qt3DRender::QGeometryRenderer::Points, this)),
      m_selectedDots(new GeometryEntity(Qt3DRender::QGeometryRenderer::Points, this)),
      m_faces(new GeometryEntity(Qt3DRender::QGeometryRenderer::Triangles, this))
{
    // Unselected vertices: small and faint, so a dense mesh stays readable.
    m_dots->addComponent(viewportmaterials::createMarker(QColor(25, 28, 34, 120), 2.0f, m_dots));
    m_selectedDots->addComponent(
        viewportmaterials::createMarker(QColor(255, 150, 40), 4.0f, m_selectedDots));
    m_faces->addComponent(
        viewportmaterials::createMarker(QColor(255, 140, 30, 110), 1.0f, m_faces));
    for (GeometryEntity *e : {m_dots, m_selectedDots, m_faces}) {
        e->addComponent(layer);
        e->setEnabled(false);
    }
}

void SelectionOverlay::update(const Document *document, const PosedMesh &mesh, SelectionMode mode)
{
    const std::span<const float> positions = mesh.positions();
    const std::span<const std::uint32_t> triangles = mesh.triangles();
    const bool vertices = mode == SelectionMode::Vertices && document && !positions.empty();
    const bool faces = mode == SelectionMode::Faces && document && !triangles.empty();
    m_dots->setEnabled(vertices);
    m_selectedDots->setEnabled(vertices);
    m_faces->setEnabled(faces);
    if (vertices) {
        const Mesh &m = document->mesh();
        const std::span<const std::uint8_t> flags = meshprops::vertexFlags(m);
        const size_t sources =
            std::min<size_t>(meshprops::sourceVertexCount(m), positions.size() / 3);
        GeometryData all;
        GeometryData selected;
        all.positions.reserve(3 * sources);
        for (size_t v = 0; v < sources; ++v) {
            const std::uint8_t f = v < flags.size() ? flags[v] : 0;
            if (f & DocumentSelection::kHiddenFlag)
                continue;
            GeometryData &target = (f & DocumentSelection::kSelectedFlag) ? selected : all;
            target.positions.insert(target.positions.end(),
                                    {positions[3 * v], positions[3 * v + 1], positions[3 * v + 2]});
        }
        m_dots->setData(all);
        m_selectedDots->setData(selected);
    }
    if (faces) {
        const std::vector<int> selectedFaces = DocumentSelection::selectedFaces(document->mesh());
        GeometryData data;
        data.positions.reserve(9 * selectedFaces.size());
        for (int f : selectedFaces) {
            if (static_cast<size_t>(3 * f + 2) >= triangles.size())
                continue;
            for (int k = 0; k < 3; ++k) {
                const size_t v = triangles[3 * f + k];
                data.positions.insert(data.positions.end(), {positions[3 * v], positions[3 * v + 1],
                                                             positions[3 * v + 2]});
            }
        }
        m_faces->setData(data);
    }
}

} // namespace marionette
