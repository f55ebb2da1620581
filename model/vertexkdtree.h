#pragma once

#include <Eigen/Core>

#include <memory>
#include <span>
#include <utility>
#include <vector>

namespace marionette {

/// k-d tree over vertex positions (nanoflann) for nearest-vertex and "vertices within a radius
/// of a point" queries (picking a vertex, the weight brush). Holds its own copy of the positions.
class VertexKdTree
{
public:
    VertexKdTree();
    ~VertexKdTree();
    VertexKdTree(VertexKdTree &&) noexcept;
    VertexKdTree &operator=(VertexKdTree &&) noexcept;

    /// Indexes `positions` (3 floats per vertex).
    void build(std::span<const float> positions);
    bool isEmpty() const;
    int vertexCount() const;

    /// Vertex nearest to `point` (-1 when empty); its distance in `*distance`.
    int nearest(const Eigen::Vector3d &point, double *distance = nullptr) const;
    /// Every vertex within `radius` of `centre` as (vertex, distance), nearest first (in no
    /// particular order when `sorted` is false: the weight brush, for which the sort was most of
    /// a dab). Replaces the content of `out` (reuse it across calls to avoid allocating).
    void withinRadius(const Eigen::Vector3d &centre, double radius,
                      std::vector<std::pair<int, double>> &out, bool sorted = true) const;

private:
    struct Index;
    std::unique_ptr<Index> m_index;
};

} // namespace marionette
