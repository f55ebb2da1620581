#pragma once

#include "documentcommand.h"

#include "model/animation.h"
#include "model/hanim/placeatorigin.h"
#include "model/meshgeometry.h"
#include "model/rig.h"
#include "model/skininfluences.h"

#include <vector>

namespace marionette {

struct HanimTemplate;

/// Replaces the rig with an H-Anim template's (HanimTemplate::toRig(), with fresh joint ids) and
/// records the template (DocumentContent::hanimTemplate). With `fitToMesh` and a mesh, the
/// template is fitted with the placement code instead; fitting works in the H-Anim frame, so the
/// mesh is placed there too (as PlaceAtOriginCommand does). Weights and animation keys refer to
/// the old joints and are cleared. Undo restores the old rig, weights, animation, geometry and
/// template information exactly. Refused when the template cannot be loaded or fitting fails.
class ApplyHanimTemplateCommand : public DocumentCommand
{
public:
    ApplyHanimTemplateCommand(Document *document, const HanimTemplate &hanimTemplate,
                              bool fitToMesh = true, const PlaceAtOriginOptions &options = {});
    /// Loads built-in template `templateId` ("loa1", "loa2", "loa3", "paper14") first.
    ApplyHanimTemplateCommand(Document *document, const QString &templateId, bool fitToMesh = true,
                              const PlaceAtOriginOptions &options = {});

    /// Notes of the fit (what was detected), empty without fitting.
    QStringList notes() const { return m_notes; }

    std::size_t memoryUsage() const override;

protected:
    void apply(DocumentEdit &edit) override;

private:
    void init(const HanimTemplate &hanimTemplate, bool fitToMesh,
              const PlaceAtOriginOptions &options);

    // What the document does not hold: the new state before redo, the old one after.
    Rig m_rig;
    bool m_clearsWeights = false;
    std::vector<SkinInfluences> m_weights;
    bool m_clearsKeys = false;
    Animation m_animation;
    bool m_placesMesh = false;
    MeshGeometry m_geometry;
    QString m_template;
    bool m_inHanimFrame = false;
    double m_unitsPerMetre = 1.0;
    QStringList m_notes;
};

} // namespace marionette
