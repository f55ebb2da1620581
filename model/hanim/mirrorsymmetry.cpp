#include "mirrorsymmetry.h"

#include "model/vertexkdtree.h"

#include <algorithm>
#include <vector>

namespace marionette {

namespace {

constexpr size_t kMaxSamples = 20000;
constexpr double kRequiredShare = 0.99;

} // namespace

MirrorPlane findMirrorPlaneX(std::span<const Eigen::Vector3f> points, double tolerance)
{
    MirrorPlane plane;
    if (points.empty() || !(tolerance > 0.0))
        return plane;
    double sum = 0.0;
    std::vector<float> packed;
    packed.reserve(3 * points.size());
    for (const Eigen::Vector3f &p : points) {
        sum += p.x();
        packed.insert(packed.end(), {p.x(), p.y(), p.z()});
    }
    plane.x = sum / double(points.size());
    VertexKdTree tree;
    tree.build(packed);
    const size_t stride = std::max<size_t>(1, points.size() / kMaxSamples);
    // The mean is off the mirror plane when a small part is not mirrored (a buckle, a strand of
    // hair): move the plane to the median midpoint of the points and their mirror partners.
    std::vector<double> midpoints;
    for (size_t i = 0; i < points.size(); i += stride) {
        const Eigen::Vector3f &p = points[i];
        double distance = 0.0;
        const int m = tree.nearest(Eigen::Vector3d(2.0 * plane.x - p.x(), p.y(), p.z()), &distance);
        if (m >= 0 && distance <= 10.0 * tolerance)
            midpoints.push_back(0.5 * (double(p.x()) + double(points[m].x())));
    }
    if (!midpoints.empty()) {
        std::nth_element(midpoints.begin(), midpoints.begin() + midpoints.size() / 2,
                         midpoints.end());
        plane.x = midpoints[midpoints.size() / 2];
    }
    size_t sampled = 0, matched = 0;
    for (size_t i = 0; i < points.size(); i += stride) {
        const Eigen::Vector3f &p = points[i];
        const Eigen::Vector3d mirrored(2.0 * plane.x - p.x(), p.y(), p.z());
        double distance = 0.0;
        ++sampled;
        if (tree.nearest(mirrored, &distance) >= 0 && distance <= tolerance)
            ++matched;
    }
    plane.matched = double(matched) / double(sampled);
    plane.symmetric = plane.matched >= kRequiredShare;
    return plane;
}

} // namespace marionette
