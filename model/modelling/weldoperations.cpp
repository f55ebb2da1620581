#include "weldoperations.h"

#include "meshsoup.h"
#include "modellingtr.h"

#include "model/documentcontent.h"

#include <QCoreApplication>

#include <utility>

namespace marionette {

MeshEditResult weldVertices(const DocumentContent &content, std::span<const int> vertices,
                            const WeldOptions &options)
{
    MeshSoup soup(content);
    const std::vector<int> selected = soup.vertexSelection(vertices);
    if (selected.size() < 2)
        return MeshEditResult::refused(
            Modelling::tr("Select at least two vertices to weld together."));
    const int target = selected.front();
    std::vector<std::uint8_t> welded(soup.vertices.size(), 0);
    OpenMesh::Vec3f mean(0, 0, 0);
    std::vector<std::pair<JointId, float>> pairs;
    const float share = 1.0f / float(selected.size());
    for (int v : selected) {
        welded[v] = 1;
        mean += soup.vertices[v].position;
        const SkinInfluences &w = soup.vertices[v].weights;
        for (int k = 0; k < w.count(); ++k)
            pairs.emplace_back(w.joints[k], w.weights[k] * share);
    }
    SoupVertex &kept = soup.vertices[target];
    kept.position = mean / float(selected.size());
    kept.weights = SkinInfluences::fromPairs(pairs).quantisedToPercent();
    for (int v : selected) {
        if (v != target)
            soup.vertices[v].removed = true;
    }
    int collapsed = 0;
    for (size_t t = 0; t < soup.triangles.size(); ++t) {
        SoupTriangle &tri = soup.triangles[t];
        if (tri.removed)
            continue;
        int onWeld = 0;
        for (SoupCorner &c : tri.corners) {
            if (welded[c.vertex]) {
                c.vertex = target;
                ++onWeld;
            }
        }
        if (onWeld == 0)
            continue;
        if (onWeld >= 2) {
            ++collapsed;
            tri.removed = true;
            continue;
        }
        soup.recomputeNormalsOf(static_cast<int>(t));
    }
    if (collapsed > 0 && !options.removeCollapsedTriangles)
        return MeshEditResult::refused(Modelling::tr(
            "Welding these vertices would collapse %n triangle(s) that use two of them. "
            "Delete those triangles first, or weld again removing them.",
            nullptr, collapsed));
    MeshEditResult result = soup.finish(
        Modelling::tr("Weld %n vertices together", nullptr, static_cast<int>(selected.size())),
        std::vector<int>{target});
    if (result.ok() && collapsed > 0)
        result.note = Modelling::tr("%n collapsed triangle(s) removed.", nullptr, collapsed);
    return result;
}

MeshEditResult unweldVertices(const DocumentContent &content, std::span<const int> vertices)
{
    MeshSoup soup(content);
    const std::vector<int> selected = soup.vertexSelection(vertices);
    if (selected.empty())
        return MeshEditResult::refused(Modelling::tr("Select the vertices to unweld first."));
    std::vector<std::uint8_t> isSelected(soup.vertices.size(), 0);
    for (int v : selected)
        isSelected[v] = 1;
    // The first triangle at a vertex keeps it; every later one gets a copy.
    std::vector<std::uint8_t> taken(soup.vertices.size(), 0);
    std::vector<int> select = selected;
    bool changed = false;
    const size_t triangleCount = soup.triangles.size();
    for (size_t t = 0; t < triangleCount; ++t) {
        SoupTriangle &tri = soup.triangles[t];
        if (tri.removed)
            continue;
        for (SoupCorner &c : tri.corners) {
            if (!isSelected[c.vertex])
                continue;
            if (!taken[c.vertex]) {
                taken[c.vertex] = 1;
                continue;
            }
            const int copy = soup.addVertex(soup.vertices[c.vertex]);
            c.vertex = copy;
            select.push_back(copy);
            changed = true;
        }
    }
    if (!changed) {
        MeshEditResult none;
        none.text = Modelling::tr("Unweld vertices");
        return none;
    }
    return soup.finish(
        Modelling::tr("Unweld %n vertex(es)", nullptr, static_cast<int>(selected.size())), select);
}

} // namespace marionette
