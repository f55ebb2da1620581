#pragma once

#include "documentcommand.h"

#include "model/documentcontent.h"

#include <vector>

namespace marionette {

/// Replaces the document's mesh, groups and materials with imported ones. The old mesh leaves
/// with its weights (undo brings both back); the imported mesh arrives unskinned (weights it
/// carried refer to another file's joints and are dropped). Rig, animation and reference images
/// are untouched. Refused for a mesh without triangles.
class ImportMeshCommand : public DocumentCommand
{
public:
    /// Takes the mesh part (mesh, groups, materials) of `imported`; `name` is the file name shown
    /// in the undo text.
    ImportMeshCommand(Document *document, DocumentContent imported, const QString &name);
    ImportMeshCommand(Document *document, Mesh mesh, std::vector<MeshGroup> groups,
                      std::vector<Material> materials, const QString &name);

    std::size_t memoryUsage() const override;

protected:
    void apply(DocumentEdit &edit) override;

private:
    void init(const QString &name);

    // Whatever the document does not hold: the imported mesh before redo, the old one after.
    Mesh m_mesh;
    std::vector<MeshGroup> m_groups;
    std::vector<Material> m_materials;
};

} // namespace marionette
