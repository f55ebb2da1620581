#include "applyhanimtemplatecommand.h"

#include "placementgeometry.h"

#include "model/document.h"
#include "model/hanim/hanimtemplate.h"
#include "model/meshproperties.h"

#include <QCoreApplication>

#include <algorithm>

namespace marionette {

ApplyHanimTemplateCommand::ApplyHanimTemplateCommand(Document *document,
                                                     const HanimTemplate &hanimTemplate,
                                                     bool fitToMesh,
                                                     const PlaceAtOriginOptions &options)
    : DocumentCommand(document)
{
    init(hanimTemplate, fitToMesh, options);
}

ApplyHanimTemplateCommand::ApplyHanimTemplateCommand(Document *document, const QString &templateId,
                                                     bool fitToMesh,
                                                     const PlaceAtOriginOptions &options)
    : DocumentCommand(document)
{
    HanimTemplate hanimTemplate;
    QString error;
    if (!HanimTemplate::load(templateId, &hanimTemplate, &error)) {
        setText(QCoreApplication::translate("UndoCommands", "Apply H-Anim template %1")
                    .arg(templateId));
        refuse(error);
        return;
    }
    init(hanimTemplate, fitToMesh, options);
}

void ApplyHanimTemplateCommand::init(const HanimTemplate &hanimTemplate, bool fitToMesh,
                                     const PlaceAtOriginOptions &options)
{
    setText(QCoreApplication::translate("UndoCommands", "Apply H-Anim template %1")
                .arg(hanimTemplate.displayName.isEmpty() ? hanimTemplate.id
                                                         : hanimTemplate.displayName));
    if (hanimTemplate.joints.empty()) {
        refuse(QCoreApplication::translate("UndoCommands", "The H-Anim template has no joints."));
        return;
    }
    const DocumentContent &content = document()->content();
    m_rigBefore = content.rig;
    m_templateBefore = content.hanimTemplate;
    m_templateAfter = hanimTemplate.id;
    m_inHanimFrameBefore = m_inHanimFrameAfter = content.inHanimFrame;
    m_unitsPerMetreBefore = m_unitsPerMetreAfter = content.unitsPerMetre;

    Rig rig;
    if (fitToMesh && content.mesh.n_faces() > 0) {
        const PlaceAtOriginResult placement = placeAtOrigin(content.mesh, hanimTemplate, options);
        if (!placement.ok) {
            refuse(placement.error);
            return;
        }
        rig = placement.rig;
        m_notes = placement.notes;
        m_placesMesh = true;
        m_geometryBefore = MeshGeometry::capture(content.mesh);
        m_geometryAfter = transformedGeometry(m_geometryBefore, placement.transform);
        m_inHanimFrameAfter = true;
        if (options.scaleToMetres)
            m_unitsPerMetreAfter = 1.0;
    } else {
        rig = hanimTemplate.toRig();
    }
    m_rigAfter = withFreshIds(rig, content.rig);

    const std::span<const SkinInfluences> weights = meshprops::weights(content.mesh);
    m_clearsWeights = std::any_of(weights.begin(), weights.end(),
                                  [](const SkinInfluences &w) { return !w.isEmpty(); });
    if (m_clearsWeights)
        m_weightsBefore.assign(weights.begin(), weights.end());
    m_clearsKeys = !content.animation.keys.isEmpty();
    if (m_clearsKeys) {
        m_animationBefore = content.animation;
        m_animationAfter = content.animation;
        m_animationAfter.keys.clear();
    }
}

void ApplyHanimTemplateCommand::redo()
{
    if (isInert())
        return;
    Document *doc = document();
    // Drop what refers to the old joints before the joints go.
    if (m_clearsWeights)
        doc->setAllWeights(std::vector<SkinInfluences>(m_weightsBefore.size()));
    if (m_clearsKeys)
        doc->setAnimation(m_animationAfter);
    if (m_placesMesh)
        doc->setMeshGeometry(m_geometryAfter);
    doc->setRig(m_rigAfter);
    doc->setHanimInfo(m_templateAfter, m_inHanimFrameAfter, m_unitsPerMetreAfter);
}

void ApplyHanimTemplateCommand::undo()
{
    if (isInert())
        return;
    Document *doc = document();
    doc->setHanimInfo(m_templateBefore, m_inHanimFrameBefore, m_unitsPerMetreBefore);
    doc->setRig(m_rigBefore);
    if (m_placesMesh)
        doc->setMeshGeometry(m_geometryBefore);
    if (m_clearsKeys)
        doc->setAnimation(m_animationBefore);
    if (m_clearsWeights)
        doc->setAllWeights(m_weightsBefore);
}

} // namespace marionette
