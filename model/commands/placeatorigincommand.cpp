#include "placeatorigincommand.h"

#include "placementgeometry.h"

#include "model/document.h"
#include "model/documentedit.h"
#include "model/hanim/hanimtemplate.h"

#include <QCoreApplication>

#include <algorithm>

namespace marionette {

namespace {

/// Height of the figure the document's rig was made for: its template's, else H-Anim LOA 1's
/// (only used as the default height to scale to).
double templateHeight(const Document &document, bool *known)
{
    HanimTemplate hanimTemplate;
    *known = !document.content().hanimTemplate.isEmpty() &&
             HanimTemplate::load(document.content().hanimTemplate, &hanimTemplate, nullptr);
    if (*known)
        return hanimTemplate.height;
    if (HanimTemplate::load(QStringLiteral("loa1"), &hanimTemplate, nullptr))
        return hanimTemplate.height;
    return 1.75;
}

bool sameJointIds(const Rig &a, const Rig &b)
{
    if (a.jointCount() != b.jointCount())
        return false;
    return std::all_of(a.joints().begin(), a.joints().end(),
                       [&b](const RigJoint &j) { return b.joint(j.id) != nullptr; });
}

} // namespace

PlaceAtOriginResult PlaceAtOriginCommand::computePlacement(const Document &document,
                                                           const PlaceAtOriginOptions &options)
{
    bool fromTemplate = false;
    const double height = templateHeight(document, &fromTemplate);
    const Rig &rig = document.rig();
    // The fitter expects a rig in the template's H-Anim coordinates: true for a template rig
    // until it is first placed, not for a rig that came with the mesh or was already fitted.
    if (fromTemplate && !rig.isEmpty() && !document.content().inHanimFrame)
        return placeAtOrigin(document.mesh(), rig, height, options);
    PlaceAtOriginOptions placeOnly = options;
    placeOnly.fitJoints = false;
    PlaceAtOriginResult result = placeAtOrigin(document.mesh(), Rig{}, height, placeOnly);
    result.rig = Rig{};
    return result;
}

std::unique_ptr<PlaceAtOriginCommand>
PlaceAtOriginCommand::create(Document *document, const PlaceAtOriginOptions &options)
{
    return std::make_unique<PlaceAtOriginCommand>(document, computePlacement(*document, options),
                                                  options);
}

PlaceAtOriginCommand::PlaceAtOriginCommand(Document *document, const PlaceAtOriginResult &placement,
                                           const PlaceAtOriginOptions &options)
    : DocumentCommand(document)
{
    setText(QCoreApplication::translate("UndoCommands", "Place at origin (H-Anim)"));
    if (!placement.ok) {
        refuse(placement.error.isEmpty()
                   ? QCoreApplication::translate("UndoCommands", "The mesh could not be placed.")
                   : placement.error);
        return;
    }
    if (!placement.transform.allFinite()) {
        refuse(
            QCoreApplication::translate("UndoCommands", "The placement transform is not finite."));
        return;
    }
    const Rig &rig = document->rig();
    if (!placement.rig.isEmpty() && !sameJointIds(placement.rig, rig)) {
        refuse(QCoreApplication::translate("UndoCommands",
                                           "The fitted rig does not belong to this document."));
        return;
    }
    const DocumentContent &content = document->content();
    m_geometry = transformedGeometry(MeshGeometry::capture(document->mesh()), placement.transform);
    m_rig = placement.rig.isEmpty() ? transformedRig(rig, placement.transform) : placement.rig;
    m_template = content.hanimTemplate;
    m_inHanimFrame = true;
    // Scaled to a height in metres, the model's unit is now the metre.
    m_unitsPerMetre = options.scaleToMetres ? 1.0 : content.unitsPerMetre;
}

std::size_t PlaceAtOriginCommand::memoryUsage() const
{
    return DocumentCommand::memoryUsage() + m_rig.memoryUsage() +
           (m_geometry.points.size() * 2 + m_geometry.faceNormals.size() +
            m_geometry.halfedgeNormals.size()) *
               sizeof(OpenMesh::Vec3f);
}

void PlaceAtOriginCommand::apply(DocumentEdit &edit)
{
    edit.swapGeometry(m_geometry);
    edit.swapRig(m_rig);
    edit.swapHanimInfo(m_template, m_inHanimFrame, m_unitsPerMetre);
}

} // namespace marionette
