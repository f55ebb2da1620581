#pragma once

#include <Eigen/Core>
#include <QString>

#include <functional>
#include <span>
#include <vector>

namespace marionette {

class Rig;

/// The bones automatic weights bind vertices to, in the rest pose, one per rig joint (rig order):
/// a joint moves its H-Anim segment, so its bone is the set of segments from its pivot to each
/// child's pivot. A leaf joint (no child away from its pivot: a wrist, the skull base, a toe) gets
/// one segment from its pivot along its parent's bone direction, 90 % of the way to where that
/// ray leaves the mesh (so a hand's bone reaches into the palm and the head's into the head) but
/// no longer than the parent's bone; half the parent's bone when the ray does not leave the mesh
/// (an open mesh, a pivot outside it). A joint whose pivot coincides with all its ancestors' (a
/// lone root) is a point. Children at the joint's own pivot add no segment.
class AutoWeightsBones
{
public:
    struct Segment
    {
        Eigen::Vector3d from = Eigen::Vector3d::Zero();
        Eigen::Vector3d to = Eigen::Vector3d::Zero();
    };
    /// How far the ray from `origin` along unit `direction` runs inside the mesh before it leaves
    /// it; NaN when that is unknown (origin outside, the ray never leaves).
    using ExitDistance =
        std::function<double(const Eigen::Vector3d &origin, const Eigen::Vector3d &direction)>;

    /// Builds the bones of `rig`. False (and a translated message) when the rig has no joint, a
    /// pivot is not a finite number, or every joint of a rig with several sits at one point.
    bool build(const Rig &rig, const ExitDistance &exitDistance, QString *error);

    int jointCount() const { return static_cast<int>(m_first.size()) - 1; }
    std::span<const Segment> segments(int joint) const;
    /// True when `joint` got the leaf segment (or is a point).
    bool isLeaf(int joint) const { return m_leaf[joint]; }
    /// Distance from `p` to the bone of `joint`; the closest point of the bone in `*closest`.
    double distance(int joint, const Eigen::Vector3d &p, Eigen::Vector3d *closest = nullptr) const;
    /// Distance from a surface point `p` with unit normal `normal` to the bone of `joint`,
    /// lengthened when the normal does not point away from the bone (Blender's rule: a bone
    /// behind the surface is farther than it looks): d / (0.5 · (cos + 1.001)), the smallest
    /// over the bone's segments; that segment's closest point in `*closest`.
    double surfaceDistance(int joint, const Eigen::Vector3d &p, const Eigen::Vector3d &normal,
                           Eigen::Vector3d *closest = nullptr) const;

private:
    std::vector<Segment> m_segments;
    std::vector<int> m_first; ///< joint j's segments are m_first[j] .. m_first[j + 1] - 1
    std::vector<char> m_leaf;
};

} // namespace marionette
