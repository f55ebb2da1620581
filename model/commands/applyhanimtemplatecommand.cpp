#include "applyhanimtemplatecommand.h"

#include "placementgeometry.h"

#include "model/document.h"
#include "model/documentedit.h"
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
    m_template = hanimTemplate.id;
    m_inHanimFrame = content.inHanimFrame;
    m_unitsPerMetre = content.unitsPerMetre;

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
        m_geometry = transformedGeometry(MeshGeometry::capture(content.mesh), placement.transform);
        m_inHanimFrame = true;
        if (options.scaleToMetres)
            m_unitsPerMetre = 1.0;
    } else {
        rig = hanimTemplate.toRig();
    }
    m_rig = withFreshIds(rig, content.rig);

    const std::span<const SkinInfluences> weights = meshprops::weights(content.mesh);
    m_clearsWeights = std::any_of(weights.begin(), weights.end(),
                                  [](const SkinInfluences &w) { return !w.isEmpty(); });
    // The weights and keys refer to the old joints: the new state has none.
    if (m_clearsWeights)
        m_weights.assign(weights.size(), SkinInfluences{});
    m_clearsKeys = !content.animation.keys.isEmpty();
    if (m_clearsKeys) {
        m_animation = content.animation;
        m_animation.keys.clear();
    }
}

std::size_t ApplyHanimTemplateCommand::memoryUsage() const
{
    return DocumentCommand::memoryUsage() + m_rig.memoryUsage() +
           m_weights.size() * sizeof(SkinInfluences) + m_animation.memoryUsage() +
           (m_geometry.points.size() * 2 + m_geometry.faceNormals.size() +
            m_geometry.halfedgeNormals.size()) *
               sizeof(OpenMesh::Vec3f);
}

void ApplyHanimTemplateCommand::apply(DocumentEdit &edit)
{
    if (m_clearsWeights)
        edit.swapAllWeights(m_weights);
    if (m_clearsKeys)
        edit.swapAnimation(m_animation);
    if (m_placesMesh)
        edit.swapGeometry(m_geometry);
    edit.swapRig(m_rig);
    edit.swapHanimInfo(m_template, m_inHanimFrame, m_unitsPerMetre);
}

} // namespace marionette
