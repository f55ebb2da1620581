#include "navigationproxy.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <unordered_map>

namespace marionette {

namespace {

std::vector<std::uint32_t> cluster(std::span<const float> positions,
                                   std::span<const std::uint32_t> triangles, int resolution)
{
    const std::size_t vertices = positions.size() / 3;
    std::array<float, 3> lo{std::numeric_limits<float>::max(), std::numeric_limits<float>::max(),
                            std::numeric_limits<float>::max()};
    std::array<float, 3> hi{-lo[0], -lo[1], -lo[2]};
    for (std::size_t v = 0; v < vertices; ++v) {
        for (int k = 0; k < 3; ++k) {
            lo[k] = std::min(lo[k], positions[3 * v + k]);
            hi[k] = std::max(hi[k], positions[3 * v + k]);
        }
    }
    const float extent = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2], 1e-12f});
    const float cell = extent / float(resolution);
    // Each vertex's cell → the first vertex seen in that cell stands for all of them.
    std::unordered_map<std::uint64_t, std::uint32_t> representative;
    representative.reserve(vertices / 4);
    std::vector<std::uint32_t> rep(vertices);
    for (std::size_t v = 0; v < vertices; ++v) {
        std::uint64_t key = 0;
        for (int k = 0; k < 3; ++k) {
            const auto c = std::uint64_t(
                std::clamp(int((positions[3 * v + k] - lo[k]) / cell), 0, resolution));
            key = key * std::uint64_t(resolution + 1) + c;
        }
        rep[v] = representative.try_emplace(key, std::uint32_t(v)).first->second;
    }
    std::vector<std::array<std::uint32_t, 3>> kept;
    kept.reserve(triangles.size() / 12);
    for (std::size_t t = 0; t + 2 < triangles.size(); t += 3) {
        if (triangles[t] >= vertices || triangles[t + 1] >= vertices ||
            triangles[t + 2] >= vertices)
            continue;
        std::array<std::uint32_t, 3> tri{rep[triangles[t]], rep[triangles[t + 1]],
                                         rep[triangles[t + 2]]};
        if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2])
            continue;
        // Rotate the smallest index first (keeps the winding) so duplicates compare equal.
        std::rotate(tri.begin(), std::min_element(tri.begin(), tri.end()), tri.end());
        kept.push_back(tri);
    }
    std::sort(kept.begin(), kept.end());
    kept.erase(std::unique(kept.begin(), kept.end()), kept.end());
    std::vector<std::uint32_t> out;
    out.reserve(kept.size() * 3);
    for (const auto &tri : kept)
        out.insert(out.end(), tri.begin(), tri.end());
    return out;
}

} // namespace

std::vector<std::uint32_t> clusteredTriangles(std::span<const float> positions,
                                              std::span<const std::uint32_t> triangles,
                                              std::size_t targetTriangles)
{
    // A surface's cell count grows with the square of the resolution: start from a guess and
    // correct it (at most a few passes, each linear in the mesh).
    int resolution = 256;
    std::vector<std::uint32_t> result;
    for (int pass = 0; pass < 4; ++pass) {
        result = cluster(positions, triangles, resolution);
        const std::size_t count = result.size() / 3;
        if (count <= targetTriangles || resolution <= 8)
            break;
        const double scale = std::sqrt(double(targetTriangles) / double(count)) * 0.95;
        resolution = std::max(8, int(resolution * scale));
    }
    return result;
}

} // namespace marionette
