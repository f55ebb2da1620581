#include "editor/application/selectioncontroller.h"

#include "editor/application/editorstate.h"
#include "model/document.h"
#include "model/meshproperties.h"
#include "model/selection/documentselection.h"
#include "model/selection/selectionqueries.h"

#include <QLocale>

namespace marionette {

SelectionController::SelectionController(EditorState *state, QObject *parent)
    : QObject(parent), m_state(state)
{
    connect(state, &EditorState::selectionChanged, this, &SelectionController::emitSummary);
    connect(state, &EditorState::selectionModeChanged, this, &SelectionController::emitSummary);
    // The editor keeps one Document for its lifetime (new and open replace its content).
    if (Document *document = state->document()) {
        connect(document, &Document::changed, this, [this](const ChangeEvent &event) {
            if (event.touchesAny(ChangeEvent::Selection | ChangeEvent::MeshTopology |
                                 ChangeEvent::Hierarchy))
                emitSummary();
        });
    }
}

void SelectionController::selectAll()
{
    Document *document = m_state->document();
    if (!document)
        return;
    switch (m_state->selectionMode()) {
    case SelectionMode::Joints: {
        std::vector<JointId> all;
        for (const RigJoint &joint : document->rig().joints())
            all.push_back(joint.id);
        m_state->setSelection(std::move(all));
        return;
    }
    case SelectionMode::Vertices:
        DocumentSelection::selectAllVertices(*document);
        return;
    case SelectionMode::Faces:
        DocumentSelection::selectAllFaces(*document);
        return;
    }
}

void SelectionController::selectNone()
{
    Document *document = m_state->document();
    switch (m_state->selectionMode()) {
    case SelectionMode::Joints:
        m_state->clearSelection();
        return;
    case SelectionMode::Vertices:
        if (document)
            DocumentSelection::clearVertices(*document);
        return;
    case SelectionMode::Faces:
        if (document)
            DocumentSelection::clearFaces(*document);
        return;
    }
}

void SelectionController::invert()
{
    Document *document = m_state->document();
    if (!document)
        return;
    switch (m_state->selectionMode()) {
    case SelectionMode::Joints: {
        std::vector<JointId> inverted;
        for (const RigJoint &joint : document->rig().joints()) {
            if (!m_state->isSelected(joint.id))
                inverted.push_back(joint.id);
        }
        m_state->setSelection(std::move(inverted));
        return;
    }
    case SelectionMode::Vertices:
        DocumentSelection::invertVertices(*document);
        return;
    case SelectionMode::Faces:
        DocumentSelection::invertFaces(*document);
        return;
    }
}

namespace {

using SelectionQuery = std::vector<int> (*)(const Mesh &, std::span<const int>);

/// Replaces the vertex or face selection (whichever mode is on) by what `onVertices` or
/// `onFaces` makes of it; joint mode has nothing to change.
void replaceSelectionBy(EditorState *state, SelectionQuery onVertices, SelectionQuery onFaces)
{
    Document *document = state->document();
    if (!document)
        return;
    const Mesh &mesh = document->mesh();
    if (state->selectionMode() == SelectionMode::Vertices)
        DocumentSelection::selectVertices(
            *document, onVertices(mesh, DocumentSelection::selectedVertices(mesh)),
            SelectionOp::Replace);
    else if (state->selectionMode() == SelectionMode::Faces)
        DocumentSelection::selectFaces(
            *document, onFaces(mesh, DocumentSelection::selectedFaces(mesh)), SelectionOp::Replace);
}

} // namespace

void SelectionController::grow()
{
    replaceSelectionBy(m_state, grownVertices, grownFaces);
}

void SelectionController::shrink()
{
    replaceSelectionBy(m_state, shrunkVertices, shrunkFaces);
}

void SelectionController::selectLinked()
{
    replaceSelectionBy(m_state, linkedVertices, linkedFaces);
}

bool SelectionController::selectByJoint(double threshold)
{
    Document *document = m_state->document();
    const JointId joint = m_state->currentJoint();
    if (!document || !joint.isValid())
        return false;
    m_state->setSelectionMode(SelectionMode::Vertices);
    DocumentSelection::selectVertices(
        *document, verticesInfluencedBy(document->mesh(), joint, static_cast<float>(threshold)),
        SelectionOp::Replace);
    return true;
}

QString SelectionController::summary() const
{
    const Document *document = m_state->document();
    if (!document)
        return {};
    const QLocale locale;
    switch (m_state->selectionMode()) {
    case SelectionMode::Joints: {
        const int n = static_cast<int>(m_state->selectedJoints().size());
        return tr("%1 of %2 joints selected")
            .arg(locale.toString(n), locale.toString(document->rig().jointCount()));
    }
    case SelectionMode::Vertices: {
        const Mesh &mesh = document->mesh();
        return tr("%1 of %2 vertices selected")
            .arg(locale.toString(DocumentSelection::selectedVertexCount(mesh)),
                 locale.toString(meshprops::sourceVertexCount(mesh)));
    }
    case SelectionMode::Faces: {
        const Mesh &mesh = document->mesh();
        return tr("%1 of %2 faces selected")
            .arg(locale.toString(DocumentSelection::selectedFaceCount(mesh)),
                 locale.toString(static_cast<int>(mesh.n_faces())));
    }
    }
    return {};
}

void SelectionController::emitSummary()
{
    Q_EMIT summaryChanged(summary());
}

} // namespace marionette
