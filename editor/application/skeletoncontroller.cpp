#include "editor/application/skeletoncontroller.h"

#include "editor/application/editorstate.h"
#include "editor/application/userprompts.h"
#include "editor/files/referenceplacement.h"

#include "model/commands/addjointcommand.h"
#include "model/commands/applyhanimtemplatecommand.h"
#include "model/commands/compositecommand.h"
#include "model/commands/placeatorigincommand.h"
#include "model/commands/removejointcommand.h"
#include "model/document.h"
#include "model/hanim/hanimtemplate.h"

#include <QUndoCommand>
#include <QUndoStack>

namespace marionette {

SkeletonController::SkeletonController(EditorState *state, UserPrompts *prompts, QObject *parent)
    : QObject(parent), m_state(state), m_document(state->document()), m_prompts(prompts)
{}

void SkeletonController::refused(const QString &title, const QString &error)
{
    if (!error.isEmpty())
        m_prompts->message(UserPrompts::Severity::Warning, title, error);
}

bool SkeletonController::insertTemplate(const QString &id)
{
    HanimTemplate hanimTemplate;
    QString error;
    if (!HanimTemplate::load(id, &hanimTemplate, &error)) {
        refused(tr("Cannot Insert Template"), error);
        return false;
    }
    if (!m_document->rig().isEmpty()) {
        const int answer = m_prompts->ask(
            tr("Replace Skeleton"),
            tr("The project already has a skeleton of %n joints. Replace it with %1? The mesh "
               "loses its skin weights (Undo brings them back).",
               nullptr, m_document->rig().jointCount())
                .arg(hanimTemplate.displayName),
            {tr("Replace")});
        if (answer != 0)
            return false;
    }
    // With a mesh, the template is fitted to it (and the mesh put in the H-Anim frame) in the
    // same undo step, so the skeleton lands inside the body rather than beside it.
    auto command = std::make_unique<ApplyHanimTemplateCommand>(m_document, hanimTemplate);
    const QStringList notes = command->notes();
    m_state->clearSelection();
    if (!pushCommand(std::move(command), &error)) {
        refused(tr("Cannot Insert Template"), error);
        return false;
    }
    Q_EMIT statusMessage(
        notes.isEmpty() ? tr("Inserted %1").arg(hanimTemplate.displayName)
                        : tr("Inserted %1: %2")
                              .arg(hanimTemplate.displayName, notes.join(QStringLiteral("; "))));
    return true;
}

bool SkeletonController::placeAtOrigin()
{
    QString error;
    if (!pushCommand(PlaceAtOriginCommand::create(m_document), &error)) {
        refused(tr("Cannot Place at Origin"), error);
        return false;
    }
    Q_EMIT statusMessage(tr("Placed the model at the H-Anim origin"));
    return true;
}

bool SkeletonController::addChildJoint()
{
    const JointId parent = m_state->currentJoint();
    // A tenth of the model's height above the parent: visible, and easy to drag into place.
    const ModelBounds bounds = ModelBounds::of(*m_document);
    const double height = bounds.empty ? 0.0 : bounds.max.y() - bounds.min.y();
    const double step = height > 0.0 ? height / 10.0 : 0.1 * m_document->content().unitsPerMetre;
    auto command =
        std::make_unique<AddJointCommand>(m_document, parent, Eigen::Vector3d(0.0, step, 0.0));
    const JointId added = command->jointId();
    QString error;
    if (!pushCommand(std::move(command), &error)) {
        refused(tr("Cannot Add Joint"), error);
        return false;
    }
    m_state->selectJoint(added);
    return true;
}

bool SkeletonController::deleteSelectedJoints()
{
    const std::vector<JointId> joints = m_state->selectedJoints();
    if (joints.empty())
        return false;
    m_state->clearSelection();
    // One undo step, however many joints; each removal is built after the previous one ran.
    CommandBatch batch(m_document, tr("Delete %n joints", nullptr, int(joints.size())));
    QString error;
    for (JointId joint : joints) {
        QString one;
        if (!batch.add(std::make_unique<RemoveJointCommand>(m_document, joint), &one) &&
            error.isEmpty())
            error = one;
    }
    if (!batch.push()) {
        refused(tr("Cannot Delete Joint"), error);
        return false;
    }
    return true;
}

} // namespace marionette
