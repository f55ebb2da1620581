#pragma once

#include "model/trianglebvh.h"

#include <Eigen/Core>

namespace marionette {

struct AutoWeightsSurface;

/// Ray tests of automatic weights on the surface, through the project's TriangleBvh: whether a
/// vertex sees a point of a bone, and how far a ray runs inside the mesh. Const and allocation-
/// free after construction, so worker threads share one.
class AutoWeightsRays
{
public:
    /// Builds the BVH over `surface` (which must outlive this object).
    explicit AutoWeightsRays(const AutoWeightsSurface &surface);

    /// True when the segment from vertex `vertex` to `target` (a point of a bone) runs inside the
    /// body all the way: the mesh is taken as the union of its closed, outward-wound shells, the
    /// depth of `target` (how many shells hold it) is counted along a ray from it to infinity,
    /// and the target is hidden when the depth drops to 0 on the way to the vertex,
    /// that is, when the segment leaves the body and comes back in (the other leg, a finger's
    /// neighbour). Overlapping shells (a mannequin's parts, an armour plate) therefore hide
    /// nothing. When the count says the target is not inside (an open mesh), Blender's rule is
    /// used: any face the segment enters, except the vertex's own, hides it.
    bool sees(int vertex, const Eigen::Vector3d &target) const;
    /// How far the ray from `origin` along unit `direction` runs before it leaves the body (the
    /// union of the shells, depth counted as in sees()); NaN when the origin is not inside.
    double exitDistance(const Eigen::Vector3d &origin, const Eigen::Vector3d &direction) const;

private:
    struct Crossing
    {
        double t;
        bool leaving; ///< along the face's normal (out of its shell)
        int triangle;
    };
    static constexpr int kMaxCrossings = 64;

    /// Every crossing of the ray with the mesh up to distance `maxT`, nearest first (at most
    /// kMaxCrossings); the number found, or -1 when there were more.
    int crossings(const Eigen::Vector3d &origin, const Eigen::Vector3d &direction, double maxT,
                  Crossing *out) const;
    /// How many shells hold `p` (crossings of a ray to infinity counted by orientation); 0 or
    /// less outside (or for an open mesh), a large negative number when the count failed.
    int depth(const Eigen::Vector3d &p) const;
    bool hasCorner(int triangle, int vertex) const;

    const AutoWeightsSurface &m_surface;
    TriangleBvh m_bvh;
    double m_step; ///< how far past a hit the next ray starts
};

} // namespace marionette
