#include "editor/application/weightscontroller.h"

#include "editor/application/editorstate.h"
#include "editor/application/progressrunner.h"
#include "model/commands/setweightscommand.h"
#include "model/document.h"
#include "model/selection/documentselection.h"
#include "model/weights/mirrorvertexmap.h"
#include "model/weights/vertexgroups.h"
#include "model/weights/weightedit.h"

#include <QLocale>

namespace marionette {

WeightsController::WeightsController(EditorState *state, QObject *parent)
    : QObject(parent), m_state(state)
{
    // The mirror map depends on the rest shape only: kept until the mesh changes.
    if (Document *document = state->document()) {
        connect(document, &Document::changed, this, [this](const ChangeEvent &event) {
            if (event.touchesAny(ChangeEvent::MeshTopology | ChangeEvent::MeshGeometry))
                m_mirror.reset();
        });
    }
}

WeightsController::~WeightsController() = default;

std::vector<int> WeightsController::targetVertices() const
{
    const Document *document = m_state->document();
    if (!document)
        return {};
    return m_selectedOnly ? DocumentSelection::selectedVertices(document->mesh())
                          : allSourceVertices(document->mesh());
}

bool WeightsController::push(const WeightEdit &edit, const QString &text, const QString &error)
{
    Document *document = m_state->document();
    if (!document)
        return false;
    if (!error.isEmpty()) {
        Q_EMIT message(error);
        return false;
    }
    if (edit.isEmpty()) {
        Q_EMIT message(edit.skipped.empty()
                           ? tr("%1: nothing to change.").arg(text)
                           : tr("%1: the locked joints leave nothing to change.").arg(text));
        return false;
    }
    QString refusal;
    if (!pushCommand(makeSetWeightsCommand(document, edit, text), &refusal)) {
        if (!refusal.isEmpty())
            Q_EMIT message(refusal);
        return false;
    }
    Q_EMIT message(tr("%1: %n vertices changed.", nullptr, edit.size()).arg(text));
    return true;
}

bool WeightsController::assignSelected(double weight, JointId joint)
{
    const Document *document = m_state->document();
    if (!joint.isValid())
        joint = m_state->currentJoint();
    if (!document || !document->rig().joint(joint)) {
        Q_EMIT message(tr("Select the joint to assign the vertices to first."));
        return false;
    }
    const std::vector<int> vertices = DocumentSelection::selectedVertices(document->mesh());
    if (vertices.empty()) {
        Q_EMIT message(tr("Select the vertices to assign first (Select ▸ Select Vertices)."));
        return false;
    }
    QString error;
    const WeightEdit edit = assignToJoint(document->mesh(), document->rig(), vertices, joint,
                                          static_cast<float>(weight), &error);
    return push(edit, tr("Assign to %1").arg(document->rig().joint(joint)->name), error);
}

bool WeightsController::removeSelected(JointId joint)
{
    const Document *document = m_state->document();
    if (!joint.isValid())
        joint = m_state->currentJoint();
    if (!document || !document->rig().joint(joint)) {
        Q_EMIT message(tr("Select the joint to remove the vertices from first."));
        return false;
    }
    QString error;
    const WeightEdit edit =
        removeFromJoint(document->mesh(), document->rig(),
                        DocumentSelection::selectedVertices(document->mesh()), joint, &error);
    return push(edit, tr("Remove from %1").arg(document->rig().joint(joint)->name), error);
}

bool WeightsController::selectAssigned()
{
    Document *document = m_state->document();
    const JointId joint = m_state->currentJoint();
    if (!document || !document->rig().joint(joint))
        return false;
    m_state->setSelectionMode(SelectionMode::Vertices);
    DocumentSelection::selectVertices(
        *document,
        verticesOfJoint(document->mesh(), joint, static_cast<float>(m_state->weightThreshold())),
        SelectionOp::Replace);
    return true;
}

bool WeightsController::normalizeAll()
{
    const Document *document = m_state->document();
    if (!document)
        return false;
    return push(normalizeAllWeights(document->mesh(), document->rig(), targetVertices(),
                                    m_state->lockedJoints()),
                tr("Normalize weights"), {});
}

bool WeightsController::limitTotal(int influences)
{
    const Document *document = m_state->document();
    if (!document)
        return false;
    QString error;
    const WeightEdit edit = limitTotalWeights(document->mesh(), document->rig(), targetVertices(),
                                              influences, m_state->lockedJoints(), &error);
    return push(edit, tr("Limit to %n influences", nullptr, influences), error);
}

bool WeightsController::clean(double threshold)
{
    const Document *document = m_state->document();
    if (!document)
        return false;
    QString error;
    const WeightEdit edit =
        cleanWeights(document->mesh(), document->rig(), targetVertices(),
                     static_cast<float>(threshold), m_state->lockedJoints(), &error);
    return push(edit,
                tr("Clean weights below %1 %").arg(QLocale().toString(threshold * 100, 'g', 3)),
                error);
}

bool WeightsController::quantize()
{
    const Document *document = m_state->document();
    if (!document)
        return false;
    return push(quantizeWeights(document->mesh(), document->rig(), targetVertices(),
                                m_state->lockedJoints()),
                tr("Quantize weights"), {});
}

bool WeightsController::mirror(MirrorDirection direction)
{
    const Document *document = m_state->document();
    if (!document)
        return false;
    if (!m_mirror)
        m_mirror =
            std::make_shared<const MirrorVertexMap>(MirrorVertexMap::build(document->mesh()));
    QString error;
    const WeightEdit edit = mirrorWeights(document->mesh(), document->rig(), *m_mirror,
                                          targetVertices(), direction, &error);
    return push(edit,
                direction == MirrorDirection::LeftToRight ? tr("Mirror weights left to right")
                                                          : tr("Mirror weights right to left"),
                error);
}

bool WeightsController::autoWeights(AutoWeightsMethod method, bool selectedJoints,
                                    QWidget *progressParent)
{
    Document *document = m_state->document();
    if (!document)
        return false;
    if (document->rig().isEmpty()) {
        Q_EMIT message(tr("Automatic weights need a skeleton: insert an H-Anim template first."));
        return false;
    }
    AutoWeightsOptions options;
    options.method = method;
    if (m_selectedOnly) {
        options.vertices = DocumentSelection::selectedVertices(document->mesh());
        if (options.vertices.empty()) {
            Q_EMIT message(tr("No vertices are selected (turn off \"Only the selected "
                              "vertices\" to weight all of them)."));
            return false;
        }
    }
    if (selectedJoints) {
        options.joints = m_state->selectedJoints();
        if (options.joints.empty()) {
            Q_EMIT message(tr("No joints are selected."));
            return false;
        }
    }
    // The worker reads copies: the document stays the GUI thread's.
    const Mesh mesh = document->mesh();
    const Rig rig = document->rig();
    AutoWeightsResult result;
    const bool finished = ProgressRunner::run(
        [&](ProgressRunner::Progress &progress) {
            options.cancel = &progress.cancel;
            options.progress = [&progress](double done) {
                progress.percent.store(int(done * 100.0));
            };
            result = computeAutoWeights(mesh, rig, options);
        },
        progressParent,
        method == AutoWeightsMethod::Heat ? tr("Computing bone-heat weights…")
                                          : tr("Computing envelope weights…"));
    if (!finished || result.cancelled) {
        Q_EMIT message(tr("Automatic weights cancelled; nothing changed."));
        return false;
    }
    QString error;
    if (!applyAutoWeights(document, result, &error)) {
        Q_EMIT message(error.isEmpty() ? tr("Automatic weights: nothing to change.") : error);
        return false;
    }
    const AutoWeightsReport &report = result.report;
    QString text =
        tr("Automatic weights: %n vertices in %1 s.", nullptr, int(result.vertices.size()))
            .arg(QLocale().toString(report.seconds, 'f', 2));
    if (!report.fallbackIslands.empty())
        text += QLatin1Char(' ') +
                tr("%n loose parts no bone reaches went whole to their nearest joint.", nullptr,
                   int(report.fallbackIslands.size()));
    Q_EMIT message(text);
    return true;
}

bool WeightsController::smooth(int passes)
{
    const Document *document = m_state->document();
    if (!document)
        return false;
    QString error;
    const WeightEdit edit = smoothWeights(document->mesh(), document->rig(), targetVertices(),
                                          passes, 0.5f, m_state->lockedJoints(), nullptr, &error);
    return push(edit, tr("Smooth weights (%n passes)", nullptr, passes), error);
}

} // namespace marionette
