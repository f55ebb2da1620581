#pragma once

#include "model/mesh.h"
#include "model/skininfluences.h"

#include <QString>

#include <memory>
#include <span>
#include <vector>

namespace marionette {

class Document;
class SetWeightsCommand;

/// New weights for some source vertices: what a brush dab, a stroke or a weight tool returns and
/// what one SetWeightsCommand applies. `vertices[i]` gets `weights[i]`; vertices are source
/// vertices (meshprops::sourceVertex), each at most once.
struct WeightEdit
{
    std::vector<int> vertices;
    std::vector<SkinInfluences> weights;
    /// Vertices a tool was asked to change but could not while honouring the locks (or, for
    /// Mirror Weights, that have no mirror partner). Empty for brush dabs.
    std::vector<int> skipped;

    int size() const { return int(vertices.size()); }
    bool isEmpty() const { return vertices.empty(); }
    void clear()
    {
        vertices.clear();
        weights.clear();
        skipped.clear();
    }
    void add(int vertex, const SkinInfluences &influences)
    {
        vertices.push_back(vertex);
        weights.push_back(influences);
    }
};

/// One undo step that applies `edit` to `document` (nullptr when the edit is empty), with `text`
/// as its History entry when given (else SetWeightsCommand's "Set weights"). Push it with
/// pushCommand(); it is refused when a weight refers to a joint the rig does not have.
std::unique_ptr<SetWeightsCommand> makeSetWeightsCommand(Document *document, const WeightEdit &edit,
                                                         const QString &text = QString());

/// Every source vertex of `mesh` (0 .. sourceVertexCount - 1): the subset "everything" for the
/// weight tools.
std::vector<int> allSourceVertices(const Mesh &mesh);

/// The source vertices behind a selection of mesh vertices (duplicates made for complex edges
/// map to the vertex they copy), ascending, each once; out-of-range indices are dropped.
std::vector<int> sourceVerticesOf(const Mesh &mesh, std::span<const int> vertices);

} // namespace marionette
