#pragma once

#include "documentcommand.h"

#include "model/modelling/mesheditresult.h"

#include <memory>

namespace marionette {

/// One modelling operation (model/modelling/) as one undo step. A result carrying a whole mesh
/// part is swapped with the document's (Document::swapMesh, as ImportMeshCommand does: redo and
/// undo are the same exact swap); a GeometryPatch writes its after (redo) or before (undo) values
/// into the document's positions and normals (Document::setMeshGeometry), so a move costs what it
/// moves. The text is the result's. Refused with the result's reason when the operation refused,
/// or when a patch does not fit the document's mesh; a result that changes nothing is an inert
/// no-op. The result must have been computed on document->content() as it is now.
class EditMeshCommand : public DocumentCommand
{
public:
    EditMeshCommand(Document *document, MeshEditResult result);

    /// What the editor should select after redo (indices into the edited mesh).
    const std::vector<int> &selectedVertices() const { return m_vertices; }
    const std::vector<int> &selectedFaces() const { return m_faces; }

    std::size_t memoryUsage() const override;

protected:
    void apply(DocumentEdit &edit) override;

private:
    // The mesh part the document does not hold: the edit before redo, the old one after.
    std::unique_ptr<MeshPart> m_part;
    std::unique_ptr<GeometryPatch> m_geometry;
    std::vector<int> m_vertices;
    std::vector<int> m_faces;
    /// For a geometry patch: whether the document holds the edited positions (the patch keeps
    /// both sides, so the one apply path flips between them).
    bool m_patchApplied = false;
};

} // namespace marionette
