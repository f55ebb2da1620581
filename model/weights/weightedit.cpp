#include "weightedit.h"

#include "model/commands/setweightscommand.h"
#include "model/meshproperties.h"

#include <algorithm>

namespace marionette {

std::unique_ptr<SetWeightsCommand> makeSetWeightsCommand(Document *document, const WeightEdit &edit,
                                                         const QString &text)
{
    if (!document || edit.isEmpty())
        return nullptr;
    auto command = std::make_unique<SetWeightsCommand>(document, edit.vertices, edit.weights);
    if (!text.isEmpty())
        command->setText(text);
    return command;
}

std::vector<int> allSourceVertices(const Mesh &mesh)
{
    const int sources = std::min<int>(meshprops::sourceVertexCount(mesh), int(mesh.n_vertices()));
    std::vector<int> vertices(std::max(sources, 0));
    for (int v = 0; v < sources; ++v)
        vertices[v] = v;
    return vertices;
}

std::vector<int> sourceVerticesOf(const Mesh &mesh, std::span<const int> vertices)
{
    const int all = int(mesh.n_vertices());
    const int sources = std::min(meshprops::sourceVertexCount(mesh), all);
    const std::span<const int> sourceOf = meshprops::sourceVertex(mesh);
    std::vector<int> result;
    result.reserve(vertices.size());
    for (int v : vertices) {
        if (v < 0 || v >= all)
            continue;
        if (v >= sources)
            v = size_t(v) < sourceOf.size() ? sourceOf[v] : -1;
        if (v >= 0 && v < sources)
            result.push_back(v);
    }
    std::sort(result.begin(), result.end());
    result.erase(std::unique(result.begin(), result.end()), result.end());
    return result;
}

} // namespace marionette
