#pragma once

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <type_traits>

namespace marionette {

/// A view of `count` records placed every `strideBytes` bytes (interleaved vertex buffers);
/// record i starts with element operator[](i), its other components follow contiguously
/// (a position is 3 consecutive floats). A stride of 0 means tightly packed (sizeof(T)).
template <typename T> struct StridedSpan
{
    T *data = nullptr;
    std::size_t count = 0;
    std::size_t strideBytes = 0;

    std::size_t stride() const { return strideBytes ? strideBytes : sizeof(T); }
    T &operator[](std::size_t i) const
    {
        using Byte = std::conditional_t<std::is_const_v<T>, const std::byte, std::byte>;
        return *reinterpret_cast<T *>(reinterpret_cast<Byte *>(data) + i * stride());
    }
};

/// Linear blend skinning of positions (and optionally normals) with up to 4 influences per
/// vertex: p' = Σ w_k · S(j_k) · p, S = W · inverseBind. Single precision (the real-time path).
/// Weights are used as given (callers normalise). Normals get the blended 3×3 part and are not
/// renormalised (shaders normalise). A joint index past the last matrix reads the last matrix, so
/// bad indices never read out of bounds; validate() does not scan them (that would cost a pass
/// over the mesh). Exactly 3 floats are written per output record, so interleaved buffers keep
/// their other fields. Uses AVX2/FMA when the CPU has it (chosen at run time), SSE2 otherwise.
/// No allocation in run().
struct SkinningJob
{
    /// Skinning matrices S = W · inverseBind, one per joint (only the top 3 rows are read).
    std::span<const Eigen::Matrix4f> skinningMatrices;
    /// Influences per vertex (1..4): `jointIndices` and `weights` hold this many per vertex.
    int influences = 4;
    /// Per-vertex joint indices, `influences` consecutive uint16 per vertex, vertex stride below.
    StridedSpan<const std::uint16_t> jointIndices;
    /// Per-vertex weights, `influences` consecutive floats per vertex.
    StridedSpan<const float> weights;
    /// Bind-pose positions (3 floats each) and, optionally, normals.
    StridedSpan<const float> inPositions;
    StridedSpan<const float> inNormals;
    /// Outputs (same count as the inputs). Normals are skipped when inNormals/outNormals are empty.
    StridedSpan<float> outPositions;
    StridedSpan<float> outNormals;

    bool validate(std::string *error = nullptr) const;
    /// Skins vertices [0, count). False (and does nothing) when validate() fails.
    bool run() const;
    /// Skins vertices [begin, end) only (for threaded callers); no validation.
    void runRange(std::size_t begin, std::size_t end) const;
};

/// Runs `job` on `threads` threads (0 = hardware concurrency) including the caller, which take
/// chunks of vertices from a shared counter until none are left (a thread on a busy core simply
/// takes fewer). Small meshes run on the caller alone. Thread creation is the only allocation;
/// the skinning itself allocates nothing. False (nothing written) when validate() fails.
bool runSkinningThreaded(const SkinningJob &job, int threads = 0);

} // namespace marionette
