#include "vertexkdtree.h"

#include <nanoflann.hpp>

#include <cmath>

namespace marionette {
namespace {

// nanoflann's dataset adaptor over packed xyz floats.
struct PointCloud
{
    std::vector<float> xyz;

    size_t kdtree_get_point_count() const { return xyz.size() / 3; }
    float kdtree_get_pt(size_t i, size_t dim) const { return xyz[3 * i + dim]; }
    template <class Box> bool kdtree_get_bbox(Box &) const { return false; }
};

using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<float, PointCloud>,
                                                 PointCloud, 3, std::uint32_t>;

} // namespace

struct VertexKdTree::Index
{
    PointCloud cloud;
    std::unique_ptr<Tree> tree;
    mutable std::vector<std::pair<std::uint32_t, float>> matches;
};

VertexKdTree::VertexKdTree() = default;
VertexKdTree::~VertexKdTree() = default;
VertexKdTree::VertexKdTree(VertexKdTree &&) noexcept = default;
VertexKdTree &VertexKdTree::operator=(VertexKdTree &&) noexcept = default;

void VertexKdTree::build(std::span<const float> positions)
{
    m_index = std::make_unique<Index>();
    m_index->cloud.xyz.assign(positions.begin(), positions.begin() + positions.size() / 3 * 3);
    if (m_index->cloud.kdtree_get_point_count() == 0)
        return;
    m_index->tree =
        std::make_unique<Tree>(3, m_index->cloud, nanoflann::KDTreeSingleIndexAdaptorParams(16));
    m_index->tree->buildIndex();
}

bool VertexKdTree::isEmpty() const
{
    return !m_index || !m_index->tree;
}

int VertexKdTree::vertexCount() const
{
    return m_index ? static_cast<int>(m_index->cloud.kdtree_get_point_count()) : 0;
}

int VertexKdTree::nearest(const Eigen::Vector3d &point, double *distance) const
{
    if (isEmpty())
        return -1;
    const float query[3] = {static_cast<float>(point.x()), static_cast<float>(point.y()),
                            static_cast<float>(point.z())};
    std::uint32_t index = 0;
    float squared = 0;
    nanoflann::KNNResultSet<float, std::uint32_t> result(1);
    result.init(&index, &squared);
    m_index->tree->findNeighbors(result, query, nanoflann::SearchParams());
    if (distance)
        *distance = std::sqrt(static_cast<double>(squared));
    return static_cast<int>(index);
}

void VertexKdTree::withinRadius(const Eigen::Vector3d &centre, double radius,
                                std::vector<std::pair<int, double>> &out, bool sorted) const
{
    out.clear();
    if (isEmpty() || !(radius >= 0.0))
        return;
    const float query[3] = {static_cast<float>(centre.x()), static_cast<float>(centre.y()),
                            static_cast<float>(centre.z())};
    nanoflann::SearchParams params;
    params.sorted = sorted;
    // L2_Simple_Adaptor measures squared distances.
    m_index->tree->radiusSearch(query, static_cast<float>(radius * radius), m_index->matches,
                                params);
    out.reserve(m_index->matches.size());
    for (const auto &[index, squared] : m_index->matches)
        out.emplace_back(static_cast<int>(index), std::sqrt(static_cast<double>(squared)));
}

} // namespace marionette
