#include "editmeshcommand.h"

#include "model/document.h"
#include "model/documentedit.h"
#include "model/meshmemory.h"

#include <QCoreApplication>

namespace marionette {

EditMeshCommand::EditMeshCommand(Document *document, MeshEditResult result)
    : DocumentCommand(document), m_part(std::move(result.part)),
      m_geometry(std::move(result.geometry)), m_vertices(std::move(result.vertices)),
      m_faces(std::move(result.faces))
{
    setText(result.text.isEmpty() ? QCoreApplication::translate("UndoCommands", "Edit mesh")
                                  : result.text);
    if (!result.ok()) {
        refuse(result.error);
        return;
    }
    if (m_geometry && m_geometry->isEmpty())
        m_geometry.reset();
    if (!m_part && !m_geometry) {
        markNoOp();
        return;
    }
    if (m_geometry && !m_geometry->fits(document->mesh())) {
        refuse(QCoreApplication::translate(
            "UndoCommands", "The edit was computed for another version of the mesh."));
        return;
    }
}

std::size_t EditMeshCommand::memoryUsage() const
{
    std::size_t bytes =
        DocumentCommand::memoryUsage() + (m_vertices.capacity() + m_faces.capacity()) * sizeof(int);
    if (m_part)
        bytes += meshMemoryUsage(m_part->mesh) + m_part->groups.size() * sizeof(MeshGroup) +
                 m_part->materials.size() * sizeof(Material);
    if (m_geometry)
        bytes += m_geometry->memoryUsage();
    return bytes;
}

void EditMeshCommand::apply(DocumentEdit &edit)
{
    if (m_part) {
        edit.swapMesh(m_part->mesh, m_part->groups, m_part->materials);
        return;
    }
    MeshGeometry geometry = MeshGeometry::capture(document()->mesh());
    m_patchApplied = !m_patchApplied;
    m_geometry->applyTo(geometry, m_patchApplied);
    edit.swapGeometry(geometry);
}

} // namespace marionette
