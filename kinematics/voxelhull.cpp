#include "voxelhull.h"

#include <algorithm>
#include <cmath>

namespace marionette {

bool VoxelHull::isSolid(int x, int y, int z) const
{
    if (x < 0 || y < 0 || z < 0 || x >= dims.x() || y >= dims.y() || z >= dims.z())
        return false;
    return solid[x + dims.x() * (y + dims.y() * std::size_t(z))] != 0;
}

std::vector<std::array<Eigen::Vector3d, 4>> VoxelHull::surface() const
{
    std::vector<std::array<Eigen::Vector3d, 4>> faces;
    auto corner = [&](int x, int y, int z) {
        return Eigen::Vector3d(origin + voxelSize * Eigen::Vector3d(x, y, z));
    };
    for (int z = 0; z < dims.z(); ++z) {
        for (int y = 0; y < dims.y(); ++y) {
            for (int x = 0; x < dims.x(); ++x) {
                if (!isSolid(x, y, z))
                    continue;
                // Per face direction: the neighbour to test and the square's corners (CCW seen
                // from the outside, i.e. from along +normal).
                if (!isSolid(x + 1, y, z))
                    faces.push_back({corner(x + 1, y, z), corner(x + 1, y + 1, z),
                                     corner(x + 1, y + 1, z + 1), corner(x + 1, y, z + 1)});
                if (!isSolid(x - 1, y, z))
                    faces.push_back({corner(x, y, z), corner(x, y, z + 1), corner(x, y + 1, z + 1),
                                     corner(x, y + 1, z)});
                if (!isSolid(x, y + 1, z))
                    faces.push_back({corner(x, y + 1, z), corner(x, y + 1, z + 1),
                                     corner(x + 1, y + 1, z + 1), corner(x + 1, y + 1, z)});
                if (!isSolid(x, y - 1, z))
                    faces.push_back({corner(x, y, z), corner(x + 1, y, z), corner(x + 1, y, z + 1),
                                     corner(x, y, z + 1)});
                if (!isSolid(x, y, z + 1))
                    faces.push_back({corner(x, y, z + 1), corner(x + 1, y, z + 1),
                                     corner(x + 1, y + 1, z + 1), corner(x, y + 1, z + 1)});
                if (!isSolid(x, y, z - 1))
                    faces.push_back({corner(x, y, z), corner(x, y + 1, z), corner(x + 1, y + 1, z),
                                     corner(x + 1, y, z)});
            }
        }
    }
    return faces;
}

VoxelHull voxelHull(std::span<const Eigen::Vector3d> points, double voxelSize, long long maxVoxels)
{
    VoxelHull hull;
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = -lo;
    for (const Eigen::Vector3d &p : points) {
        if (!p.allFinite())
            continue;
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
    }
    if (!(voxelSize > 0.0) || !std::isfinite(voxelSize) || !lo.allFinite())
        return hull;
    auto cells = [&](double size) {
        return Eigen::Vector3i(int(std::floor((hi.x() - lo.x()) / size)) + 3,
                               int(std::floor((hi.y() - lo.y()) / size)) + 3,
                               int(std::floor((hi.z() - lo.z()) / size)) + 3);
    };
    // Grow the voxel until the grid fits (the extent over the size is at most the grid's side).
    while ((hi - lo).maxCoeff() / voxelSize > 1e6 ||
           (long long)cells(voxelSize).x() * cells(voxelSize).y() * cells(voxelSize).z() >
               maxVoxels)
        voxelSize *= 1.25;
    hull.voxelSize = voxelSize;
    hull.dims = cells(voxelSize);
    hull.origin = lo - Eigen::Vector3d::Constant(voxelSize); // one voxel of margin
    const std::size_t total = std::size_t(hull.dims.x()) * hull.dims.y() * hull.dims.z();
    // 0 unknown, 1 holds a point, 2 outside (reached from the border).
    std::vector<std::uint8_t> state(total, 0);
    auto index = [&](int x, int y, int z) {
        return x + hull.dims.x() * (y + hull.dims.y() * std::size_t(z));
    };
    for (const Eigen::Vector3d &p : points) {
        if (!p.allFinite())
            continue;
        const Eigen::Vector3d c = (p - hull.origin) / voxelSize;
        const int x = std::clamp(int(c.x()), 0, hull.dims.x() - 1);
        const int y = std::clamp(int(c.y()), 0, hull.dims.y() - 1);
        const int z = std::clamp(int(c.z()), 0, hull.dims.z() - 1);
        state[index(x, y, z)] = 1;
    }
    // Flood the outside from the corner voxel (the margin makes the border one connected
    // region), six-connected; what it does not reach is enclosed and belongs to the hull.
    std::vector<std::size_t> queue{index(0, 0, 0)};
    state[queue[0]] = 2;
    while (!queue.empty()) {
        const std::size_t i = queue.back();
        queue.pop_back();
        const int x = int(i % hull.dims.x());
        const int y = int((i / hull.dims.x()) % hull.dims.y());
        const int z = int(i / (std::size_t(hull.dims.x()) * hull.dims.y()));
        const int n[6][3] = {{x + 1, y, z}, {x - 1, y, z}, {x, y + 1, z},
                             {x, y - 1, z}, {x, y, z + 1}, {x, y, z - 1}};
        for (const auto &c : n) {
            if (c[0] < 0 || c[1] < 0 || c[2] < 0 || c[0] >= hull.dims.x() ||
                c[1] >= hull.dims.y() || c[2] >= hull.dims.z())
                continue;
            const std::size_t k = index(c[0], c[1], c[2]);
            if (state[k] == 0) {
                state[k] = 2;
                queue.push_back(k);
            }
        }
    }
    hull.solid.resize(total);
    for (std::size_t i = 0; i < total; ++i) {
        hull.solid[i] = state[i] != 2;
        hull.solidCount += hull.solid[i];
    }
    return hull;
}

} // namespace marionette
