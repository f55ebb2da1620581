#include "fittoms3dcommand.h"

#include "model/document.h"
#include "model/documentedit.h"

#include <QCoreApplication>

namespace marionette {

FitToMs3dCommand::FitToMs3dCommand(Document *document, const Ms3dFit &fit)
    : DocumentCommand(document)
{
    setText(QCoreApplication::translate("UndoCommands", "Make the project fit MS3D"));
    if (fit.isEmpty()) {
        markNoOp();
        return;
    }
    const DocumentContent &content = document->content();
    auto outOfRange = [](int index, size_t size) { return index < 0 || size_t(index) >= size; };
    bool stale = fit.weightVertices.size() != fit.weights.size();
    for (const auto &[g, name] : fit.groupNames)
        stale = stale || outOfRange(g, content.groups.size());
    for (const auto &list : {&fit.materialNames, &fit.texturePaths, &fit.alphaMapPaths}) {
        for (const auto &[m, value] : *list)
            stale = stale || outOfRange(m, content.materials.size());
    }
    for (const auto &[joint, name] : fit.jointNames)
        stale = stale || !content.rig.joint(joint);
    for (int v : fit.weightVertices)
        stale = stale || outOfRange(v, content.mesh.n_vertices());
    if (stale) {
        refuse(QCoreApplication::translate("UndoCommands",
                                           "The MS3D fix was planned for another version of the "
                                           "project."));
        return;
    }
    // The fitted state, built from the plan without copying the mesh.
    m_groups = content.groups;
    m_materials = content.materials;
    m_rig = content.rig;
    for (const auto &[g, name] : fit.groupNames)
        m_groups[size_t(g)].name = name;
    for (const auto &[m, name] : fit.materialNames)
        m_materials[size_t(m)].name = name;
    for (const auto &[m, path] : fit.texturePaths)
        m_materials[size_t(m)].texture = path;
    for (const auto &[m, path] : fit.alphaMapPaths)
        m_materials[size_t(m)].alphaMap = path;
    for (const auto &[id, name] : fit.jointNames) {
        RigJoint renamed = *m_rig.joint(id);
        renamed.name = name;
        m_rig.setJoint(renamed);
    }
    m_vertices = fit.weightVertices;
    m_weights = fit.weights;
}

std::size_t FitToMs3dCommand::memoryUsage() const
{
    return DocumentCommand::memoryUsage() + m_groups.size() * sizeof(MeshGroup) +
           m_materials.size() * sizeof(Material) + m_rig.memoryUsage() +
           m_vertices.size() * (sizeof(int) + sizeof(SkinInfluences));
}

void FitToMs3dCommand::apply(DocumentEdit &edit)
{
    edit.swapGroupsAndMaterials(m_groups, m_materials);
    edit.swapRig(m_rig);
    if (!m_vertices.empty())
        edit.swapWeights(m_vertices, m_weights);
}

} // namespace marionette
