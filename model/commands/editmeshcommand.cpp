#include "editmeshcommand.h"

#include "model/document.h"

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

void EditMeshCommand::applyGeometry(bool after)
{
    MeshGeometry geometry = MeshGeometry::capture(document()->mesh());
    m_geometry->applyTo(geometry, after);
    document()->setMeshGeometry(geometry);
}

void EditMeshCommand::redo()
{
    if (isInert())
        return;
    if (m_part)
        document()->swapMesh(m_part->mesh, m_part->groups, m_part->materials);
    else
        applyGeometry(true);
}

void EditMeshCommand::undo()
{
    if (isInert())
        return;
    if (m_part)
        document()->swapMesh(m_part->mesh, m_part->groups, m_part->materials);
    else
        applyGeometry(false);
}

} // namespace marionette
