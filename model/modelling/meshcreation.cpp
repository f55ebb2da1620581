#include "meshcreation.h"

#include "meshsoup.h"
#include "modellingtr.h"
#include "smoothingnormals.h"

#include "model/documentcontent.h"

#include <QCoreApplication>

#include <algorithm>
#include <map>

namespace marionette {

MeshEditResult addVertex(const DocumentContent &content, const Eigen::Vector3d &position)
{
    if (!position.allFinite())
        return MeshEditResult::refused(
            Modelling::tr("The position of the vertex is not a finite number."));
    MeshSoup soup(content);
    SoupVertex vertex;
    vertex.position =
        OpenMesh::Vec3f(float(position.x()), float(position.y()), float(position.z()));
    const int v = soup.addVertex(vertex);
    return soup.finish(Modelling::tr("Add vertex"), std::vector<int>{v});
}

MeshEditResult addTriangle(const DocumentContent &content, const std::array<int, 3> &vertices,
                           const Eigen::Vector3d &viewDirection, int group)
{
    MeshSoup soup(content);
    std::array<int, 3> v;
    for (int k = 0; k < 3; ++k) {
        v[k] = soup.vertexOf(vertices[k]);
        if (v[k] < 0)
            return MeshEditResult::refused(
                Modelling::tr("A triangle needs three existing vertices."));
    }
    if (v[0] == v[1] || v[1] == v[2] || v[0] == v[2])
        return MeshEditResult::refused(
            Modelling::tr("A triangle needs three different vertices; pick three distinct ones."));
    if (!viewDirection.allFinite() || viewDirection.isZero(0.0))
        return MeshEditResult::refused(
            Modelling::tr("The view direction is not a valid direction."));
    if (group < -1 || group >= static_cast<int>(soup.groups.size()))
        return MeshEditResult::refused(Modelling::tr("The group for the triangle does not exist."));
    const OpenMesh::Vec3f &p0 = soup.vertices[v[0]].position;
    const OpenMesh::Vec3f &p1 = soup.vertices[v[1]].position;
    const OpenMesh::Vec3f &p2 = soup.vertices[v[2]].position;
    if (isDegenerateTriangle(p0, p1, p2))
        return MeshEditResult::refused(
            Modelling::tr("The three vertices lie on one line, so they make no "
                          "triangle; move one of them first."));
    const OpenMesh::Vec3f n = triangleNormal(p0, p1, p2);
    const Eigen::Vector3d d = viewDirection.normalized();
    const double facing = n[0] * d.x() + n[1] * d.y() + n[2] * d.z();
    if (std::abs(facing) < 1e-6)
        return MeshEditResult::refused(
            Modelling::tr("The triangle is seen edge-on in this view; pick its "
                          "vertices in a view that shows it."));
    if (facing > 0.0)
        std::swap(v[1], v[2]);

    // Neighbours: the triangles sharing a corner, and whether this triangle already exists.
    std::array<int, 3> sorted = v;
    std::sort(sorted.begin(), sorted.end());
    std::map<int, int> groupVotes;
    std::map<int, int> smoothingOfGroup;
    for (size_t t = 0; t < soup.triangles.size(); ++t) {
        const SoupTriangle &tri = soup.triangles[t];
        std::array<int, 3> corners = {tri.corners[0].vertex, tri.corners[1].vertex,
                                      tri.corners[2].vertex};
        std::array<int, 3> key = corners;
        std::sort(key.begin(), key.end());
        if (key == sorted)
            return MeshEditResult::refused(
                Modelling::tr("These three vertices already make a triangle."));
        const bool neighbour = std::any_of(corners.begin(), corners.end(), [&](int c) {
            return c == v[0] || c == v[1] || c == v[2];
        });
        if (neighbour) {
            ++groupVotes[tri.group];
            smoothingOfGroup.emplace(tri.group, tri.smoothing);
        }
    }
    SoupTriangle triangle;
    triangle.smoothing = 1;
    if (group < 0 && !groupVotes.empty()) {
        group = std::max_element(groupVotes.begin(), groupVotes.end(),
                                 [](const auto &a, const auto &b) { return a.second < b.second; })
                    ->first;
    }
    if (group < 0) {
        // No neighbour: the last group without triangles (one the user has just made, or the
        // placeholder a model without groups gets), else a new one.
        std::vector<int> used(soup.groups.size(), 0);
        for (const SoupTriangle &tri : soup.triangles) {
            if (!tri.removed && tri.group >= 0 && tri.group < static_cast<int>(used.size()))
                used[tri.group] = 1;
        }
        for (int g = static_cast<int>(used.size()) - 1; g >= 0 && group < 0; --g) {
            if (!used[g])
                group = g;
        }
        if (group < 0)
            group = soup.addGroup(Modelling::tr("Group"));
    }
    if (const auto it = smoothingOfGroup.find(group); it != smoothingOfGroup.end())
        triangle.smoothing = it->second;
    triangle.group = group;
    for (int k = 0; k < 3; ++k)
        triangle.corners[k].vertex = v[k];
    const int t = soup.addTriangle(triangle);
    soup.recomputeNormalsOf(t);
    return soup.finish(Modelling::tr("Add triangle"), std::vector<int>(v.begin(), v.end()),
                       std::vector<int>{t});
}

} // namespace marionette
