#pragma once

#include "skeletondescription.h"
#include "skeletonerror.h"

#include <Eigen/Core>
#include <Eigen/StdVector>

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace marionette {

/// Runtime skeleton: flat arrays, parents before children (parent(i) < i, -1 for roots).
/// Immutable once built; jobs read it, never write it (the Pinocchio "model").
class Skeleton
{
public:
    Skeleton() = default;

    /// Validates `description` and sorts it parents-first (stable: siblings keep their order).
    /// Reports, naming the joint: empty names, duplicate names, unknown parents, cycles,
    /// non-finite offsets/rotations, a zero hinge axis, invalid limits. nullopt on error, with
    /// an English message in `error` and the same as a code in `details` (each when given).
    /// Hinge axes are normalised.
    static std::optional<Skeleton> build(const SkeletonDescription &description, std::string *error,
                                         SkeletonError *details = nullptr);

    int jointCount() const { return static_cast<int>(m_names.size()); }
    bool isEmpty() const { return m_names.empty(); }

    std::span<const std::string> names() const { return m_names; }
    std::span<const int> parents() const { return m_parents; }
    std::span<const Eigen::Vector3d> offsets() const { return m_offsets; }
    std::span<const Eigen::Vector3d> restRotations() const { return m_restRotations; }
    std::span<const JointType> types() const { return m_types; }
    std::span<const Eigen::Vector3d> axes() const { return m_axes; }
    std::span<const DofLimits> limits() const { return m_limits; }

    /// T(offset)·R(rest) of every joint, precomputed at build time (the constant part of L).
    std::span<const Eigen::Matrix4d> restLocalMatrices() const { return m_restLocal; }

    /// Parent index of `joint` (-1 for a root).
    int parent(int joint) const { return m_parents[joint]; }
    /// Index in the description given to build() of each joint (the sort permutation).
    std::span<const int> sourceIndices() const { return m_sourceIndices; }

    /// Index of the joint called `name`, or -1.
    int indexOf(std::string_view name) const;
    /// Joint indices from the root of `joint`'s tree down to `joint` (inclusive), or from
    /// `ancestor` (exclusive of its parent) when given; empty if `ancestor` is not an ancestor.
    std::vector<int> chainTo(int joint, int ancestor = -1) const;

    /// The description this skeleton was built from, in the skeleton's (sorted) order.
    SkeletonDescription description() const;

private:
    std::vector<std::string> m_names;
    std::vector<int> m_parents;
    std::vector<Eigen::Vector3d> m_offsets;
    std::vector<Eigen::Vector3d> m_restRotations;
    std::vector<JointType> m_types;
    std::vector<Eigen::Vector3d> m_axes;
    std::vector<DofLimits> m_limits;
    std::vector<int> m_sourceIndices;
    std::vector<Eigen::Matrix4d, Eigen::aligned_allocator<Eigen::Matrix4d>> m_restLocal;
};

} // namespace marionette
