#include "setweightscommand.h"

#include "model/document.h"
#include "model/documentedit.h"
#include "model/meshproperties.h"

#include <QCoreApplication>

#include <cmath>
#include <map>

namespace marionette {

QString SetWeightsCommand::validateInfluences(const Rig &rig, const SkinInfluences &influences)
{
    float sum = 0.0f;
    const int used = influences.count();
    for (int k = 0; k < SkinInfluences::kMaxInfluences; ++k) {
        const JointId joint = influences.joints[k];
        const float weight = influences.weights[k];
        if (!std::isfinite(weight) || weight < 0.0f || weight > 1.0f)
            return QCoreApplication::translate("UndoCommands",
                                               "Weights must be numbers between 0 and 1.");
        if (k >= used) {
            // Slots fill from 0 and readers stop at the first empty one: anything after it
            // would be silently ignored by skinning but kept in files.
            if (joint.isValid() || weight != 0.0f)
                return QCoreApplication::translate(
                    "UndoCommands", "The weights of a vertex must fill their slots in order.");
            continue;
        }
        if (!rig.joint(joint))
            return QCoreApplication::translate("UndoCommands",
                                               "A weight refers to a joint that does not exist.");
        sum += weight;
    }
    // A vertex is either unskinned (no weight) or fully bound; float sums of four values are
    // within a few 1e-7 of 1, the tolerance leaves room for the brush's own rounding.
    if (sum != 0.0f && std::abs(sum - 1.0f) > 1e-3f)
        return QCoreApplication::translate("UndoCommands",
                                           "The weights of a vertex must add up to 1 (they add "
                                           "up to %1).")
            .arg(static_cast<double>(sum));
    return {};
}

QString SetWeightsCommand::validate(const Document &document, const std::vector<int> &vertices,
                                    const std::vector<SkinInfluences> &weights)
{
    if (vertices.size() != weights.size())
        return QCoreApplication::translate("UndoCommands",
                                           "Each vertex needs exactly one set of weights.");
    const int count = static_cast<int>(document.mesh().n_vertices());
    for (size_t i = 0; i < vertices.size(); ++i) {
        if (vertices[i] < 0 || vertices[i] >= count)
            return QCoreApplication::translate("UndoCommands", "Vertex %1 does not exist.")
                .arg(vertices[i]);
        const QString problem = validateInfluences(document.rig(), weights[i]);
        if (!problem.isEmpty())
            return problem;
    }
    return {};
}

SetWeightsCommand::SetWeightsCommand(Document *document, const std::vector<int> &vertices,
                                     const std::vector<SkinInfluences> &weights, int strokeId)
    : DocumentCommand(document), m_strokeId(strokeId)
{
    setText(strokeId != 0 ? QCoreApplication::translate("UndoCommands", "Paint weights")
                          : QCoreApplication::translate("UndoCommands", "Set weights"));
    const QString problem = validate(*document, vertices, weights);
    if (!problem.isEmpty()) {
        refuse(problem);
        return;
    }
    const Mesh &mesh = document->mesh();
    const int sources = meshprops::sourceVertexCount(mesh);
    const std::span<const int> sourceOf = meshprops::sourceVertex(mesh);
    const std::span<const SkinInfluences> current = meshprops::weights(mesh);
    std::map<int, SkinInfluences> wanted; // sorted, last value wins
    for (size_t i = 0; i < vertices.size(); ++i) {
        int v = vertices[i];
        if (v >= sources && static_cast<size_t>(v) < sourceOf.size())
            v = sourceOf[v];
        // Weights are kept as MS3D stores them (whole percents) so that a save and reload gives
        // back exactly what the user painted.
        wanted[v] = weights[i].quantisedToPercent();
    }
    for (const auto &[v, value] : wanted) {
        // A mesh without the weights property is all unskinned.
        const SkinInfluences old =
            static_cast<size_t>(v) < current.size() ? current[v] : SkinInfluences{};
        if (old == value)
            continue;
        m_vertices.push_back(v);
        m_weights.push_back(value);
    }
    if (m_vertices.empty())
        markNoOp();
}

void SetWeightsCommand::apply(DocumentEdit &edit)
{
    edit.swapWeights(m_vertices, m_weights);
}

std::size_t SetWeightsCommand::memoryUsage() const
{
    return DocumentCommand::memoryUsage() + m_vertices.capacity() * sizeof(int) +
           m_weights.capacity() * sizeof(SkinInfluences);
}

int SetWeightsCommand::id() const
{
    return m_strokeId != 0 ? static_cast<int>(CommandMergeId::SetWeights) : -1;
}

bool SetWeightsCommand::mergeWith(const QUndoCommand *other)
{
    const auto *later = dynamic_cast<const SetWeightsCommand *>(other);
    if (!later || m_strokeId == 0 || later->m_strokeId != m_strokeId ||
        later->document() != document() || later->isInert())
        return false;
    // Both have run, so both hold old values: this one the state before the stroke, `later`
    // the state between the two. Where both touched a vertex, this one's (older) value wins.
    // Both vertex lists are ascending: one merge pass.
    std::vector<int> vertices;
    std::vector<SkinInfluences> weights;
    const size_t total = m_vertices.size() + later->m_vertices.size();
    vertices.reserve(total);
    weights.reserve(total);
    size_t a = 0;
    size_t b = 0;
    while (a < m_vertices.size() || b < later->m_vertices.size()) {
        if (b == later->m_vertices.size() ||
            (a < m_vertices.size() && m_vertices[a] <= later->m_vertices[b])) {
            if (b < later->m_vertices.size() && m_vertices[a] == later->m_vertices[b])
                ++b;
            vertices.push_back(m_vertices[a]);
            weights.push_back(m_weights[a]);
            ++a;
        } else {
            vertices.push_back(later->m_vertices[b]);
            weights.push_back(later->m_weights[b]);
            ++b;
        }
    }
    m_vertices = std::move(vertices);
    m_weights = std::move(weights);
    const std::span<const SkinInfluences> current = meshprops::weights(document()->mesh());
    bool unchanged = true;
    for (size_t i = 0; i < m_vertices.size() && unchanged; ++i)
        unchanged = static_cast<size_t>(m_vertices[i]) < current.size() &&
                    current[m_vertices[i]] == m_weights[i];
    if (unchanged)
        setObsolete(true);
    return true;
}

} // namespace marionette
