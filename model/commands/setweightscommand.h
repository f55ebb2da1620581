#pragma once

#include "documentcommand.h"

#include "model/skininfluences.h"

#include <vector>

namespace marionette {

class Document;
class Rig;

/// Sets the skin weights of a batch of vertices (what the weight brush and the weights panel
/// push). Weights are stored quantised to whole percents (SkinInfluences::quantisedToPercent(),
/// what a save and reload gives). Duplicated corner vertices are mapped to their source vertex; a
/// vertex listed twice takes its last value; unchanged vertices are dropped. Commands with the same
/// non-zero `strokeId` merge into one undo step (one brush stroke) that keeps each vertex's first
/// old value. Refused (validate()) for a vertex that does not exist, a weight on a joint the rig
/// does not have, or influences that are not weights in 0..1 summing to 1.
class SetWeightsCommand : public DocumentCommand
{
public:
    SetWeightsCommand(Document *document, const std::vector<int> &vertices,
                      const std::vector<SkinInfluences> &weights, int strokeId = 0);

    /// Why the batch cannot be applied to `document` (translated), or an empty string.
    static QString validate(const Document &document, const std::vector<int> &vertices,
                            const std::vector<SkinInfluences> &weights);
    /// Why `influences` is not a valid weight set for `rig` (translated), or an empty string.
    static QString validateInfluences(const Rig &rig, const SkinInfluences &influences);

    int strokeId() const { return m_strokeId; }
    /// Source vertices this command changes, ascending.
    const std::vector<int> &vertices() const { return m_vertices; }

    int id() const override;
    bool mergeWith(const QUndoCommand *other) override;
    std::size_t memoryUsage() const override;

protected:
    void apply(DocumentEdit &edit) override;

private:
    int m_strokeId;
    std::vector<int> m_vertices;
    /// The weights the document does not hold: the new ones before redo, the old ones after.
    std::vector<SkinInfluences> m_weights;
};

} // namespace marionette
