#pragma once

#include "documentcommand.h"

#include "model/io/ms3dfit.h"
#include "model/material.h"
#include "model/meshgroup.h"
#include "model/rig.h"

#include <vector>

namespace marionette {

/// Makes the project fit MS3D (what Save offers when a name or a weight cannot be stored): the
/// renames, shortened texture paths and rounded weights of an Ms3dFit (planMs3dFit()), as one
/// undo step. Refused when the plan is empty or was made for another document (its indices or
/// joints no longer exist).
class FitToMs3dCommand : public DocumentCommand
{
public:
    FitToMs3dCommand(Document *document, const Ms3dFit &fit);

    std::size_t memoryUsage() const override;

protected:
    void apply(DocumentEdit &edit) override;

private:
    // What the document does not hold (the fitted state before redo, the old one after).
    std::vector<MeshGroup> m_groups;
    std::vector<Material> m_materials;
    Rig m_rig;
    std::vector<int> m_vertices;
    std::vector<SkinInfluences> m_weights;
};

} // namespace marionette
