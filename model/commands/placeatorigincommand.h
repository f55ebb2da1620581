#pragma once

#include "documentcommand.h"

#include "model/hanim/placeatorigin.h"
#include "model/meshgeometry.h"
#include "model/rig.h"

#include <memory>

namespace marionette {

/// "Place at origin (H-Anim)": moves the mesh into the H-Anim frame with a placement's transform
/// (points p' = T·p, all normals turned, not scaled) and sets the rig the placement fitted, or,
/// when the placement carries no rig, moves the document's rig along with the mesh. Marks the
/// document as in the H-Anim frame (unitsPerMetre 1 when scaled to metres). New geometry and rig
/// are computed once here, old ones kept, so redo and undo are exact. Weights are kept (vertices
/// and joint ids do not change). Refused for a failed placement, a mesh the placement does not
/// fit, or a fitted rig that is not the document's.
class PlaceAtOriginCommand : public DocumentCommand
{
public:
    /// `placement` from computePlacement() (or placeAtOrigin() on this document's mesh and
    /// rig); `options` are those it was computed with.
    PlaceAtOriginCommand(Document *document, const PlaceAtOriginResult &placement,
                         const PlaceAtOriginOptions &options);
    /// Computes the placement and builds the command.
    static std::unique_ptr<PlaceAtOriginCommand> create(Document *document,
                                                        const PlaceAtOriginOptions &options = {});

    /// The placement for `document` (shown to the user before pushing): an H-Anim template rig
    /// that has never been placed (template known, not in the H-Anim frame) is fitted to the mesh;
    /// any other rig is left out (the command then moves it with the mesh).
    static PlaceAtOriginResult computePlacement(const Document &document,
                                                const PlaceAtOriginOptions &options = {});

    std::size_t memoryUsage() const override;

protected:
    void apply(DocumentEdit &edit) override;

private:
    // What the document does not hold: the placed state before redo, the old one after.
    MeshGeometry m_geometry;
    Rig m_rig;
    QString m_template;
    bool m_inHanimFrame = true;
    double m_unitsPerMetre = 1.0;
};

} // namespace marionette
