#pragma once

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace marionette {

/// A voxel hull of a point cloud (the reach envelope's volume): the voxels that hold a point,
/// plus every voxel they enclose (cavities not connected to the outside are filled), on a grid of
/// cubes of `voxelSize` whose corner is `origin`. `solid` is indexed x + dims.x·(y + dims.y·z).
struct VoxelHull
{
    Eigen::Vector3d origin = Eigen::Vector3d::Zero();
    double voxelSize = 0.0;
    Eigen::Vector3i dims = Eigen::Vector3i::Zero();
    std::vector<std::uint8_t> solid;
    int solidCount = 0;

    /// Volume of the solid voxels.
    double volume() const { return solidCount * voxelSize * voxelSize * voxelSize; }
    bool isSolid(int x, int y, int z) const;
    /// The hull's surface: one square per face between a solid voxel and a non-solid one (or the
    /// grid's border), corners counter-clockwise seen from outside.
    std::vector<std::array<Eigen::Vector3d, 4>> surface() const;
};

/// Builds the hull of `points` (finite ones; others are skipped). The grid gets one empty voxel
/// of margin all round. When the extent would need more than `maxVoxels` voxels, the voxel size
/// grows until it fits (check VoxelHull::voxelSize).
VoxelHull voxelHull(std::span<const Eigen::Vector3d> points, double voxelSize,
                    long long maxVoxels = 1LL << 24);

} // namespace marionette
