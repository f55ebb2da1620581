#include "importmeshcommand.h"

#include "model/document.h"
#include "model/documentedit.h"
#include "model/meshmemory.h"
#include "model/meshproperties.h"

#include <QCoreApplication>

namespace marionette {

ImportMeshCommand::ImportMeshCommand(Document *document, DocumentContent imported,
                                     const QString &name)
    : DocumentCommand(document), m_mesh(std::move(imported.mesh)),
      m_groups(std::move(imported.groups)), m_materials(std::move(imported.materials))
{
    init(name);
}

ImportMeshCommand::ImportMeshCommand(Document *document, Mesh mesh, std::vector<MeshGroup> groups,
                                     std::vector<Material> materials, const QString &name)
    : DocumentCommand(document), m_mesh(std::move(mesh)), m_groups(std::move(groups)),
      m_materials(std::move(materials))
{
    init(name);
}

void ImportMeshCommand::init(const QString &name)
{
    setText(QCoreApplication::translate("UndoCommands", "Import mesh %1").arg(name));
    if (m_mesh.n_faces() == 0) {
        refuse(QCoreApplication::translate("UndoCommands", "%1 contains no triangles.").arg(name));
        return;
    }
    OpenMesh::VPropHandleT<SkinInfluences> weights;
    if (m_mesh.get_property_handle(weights, meshprops::kWeights))
        m_mesh.remove_property(weights);
}

std::size_t ImportMeshCommand::memoryUsage() const
{
    return DocumentCommand::memoryUsage() + meshMemoryUsage(m_mesh) +
           m_groups.size() * sizeof(MeshGroup) + m_materials.size() * sizeof(Material);
}

void ImportMeshCommand::apply(DocumentEdit &edit)
{
    // Swapping (not copying) makes redo and undo the same exact operation.
    edit.swapMesh(m_mesh, m_groups, m_materials);
}

} // namespace marionette
