#pragma once

#include <Eigen/Core>

#include <span>

namespace marionette {

/// Where a point set is its own mirror image across a plane x = c, if it is.
struct MirrorPlane
{
    /// True when the points are mirror-symmetric across x = `x` (within the tolerance asked).
    bool symmetric = false;
    double x = 0.0;
    /// Share of the sampled points whose mirror image has a point within the tolerance.
    double matched = 0.0;
};

/// Tests whether `points` are mirror-symmetric across a plane perpendicular to X, found from
/// their mean (on the mirror plane for a mirror-symmetric set) and refined to the median
/// midpoint between points and their mirror partners: symmetric
/// when at least 99 % of a regular sample of the points (up to 20,000) have a point within
/// `tolerance` of their mirror image (VertexKdTree queries). A modelled-then-mirrored character
/// (MakeHuman-style meshes, most game characters before they get accessories) passes; a figure
/// with a sword in one hand, or one foot forward, does not.
MirrorPlane findMirrorPlaneX(std::span<const Eigen::Vector3f> points, double tolerance);

} // namespace marionette
