#include "skinningjob.h"

#include "skinningkernel.h"

#include <algorithm>
#include <atomic>
#include <cstring>
#include <thread>
#include <vector>

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#define MARIONETTE_SKINNING_X86 1
#endif

namespace marionette {

namespace {

// Raw view of the job for the kernels: byte pointers and strides, matrices as 16 floats.
struct SkinArrays
{
    const float *matrices;
    unsigned maxIndex; // indices above it are clamped (never read out of bounds)
    const std::byte *indices;
    std::size_t indexStride;
    const std::byte *weights;
    std::size_t weightStride;
    const std::byte *inPos;
    std::size_t inPosStride;
    const std::byte *inNrm;
    std::size_t inNrmStride;
    std::byte *outPos;
    std::size_t outPosStride;
    std::byte *outNrm;
    std::size_t outNrmStride;
};

// The kernels copy everything they read from SkinArrays into locals first and walk the streams
// with pointer increments: stores through the output floats may alias the struct as far as the
// compiler knows, so reading it inside the loop would reload every field each vertex.
struct Cursor
{
    const float *matrices;
    unsigned maxIndex;
    const std::byte *idx, *w, *pos, *nrm;
    std::byte *outPos, *outNrm;
    std::size_t idxStride, wStride, posStride, nrmStride, outPosStride, outNrmStride;

    Cursor(const SkinArrays &a, std::size_t begin)
        : matrices(a.matrices), maxIndex(a.maxIndex), idx(a.indices + begin * a.indexStride),
          w(a.weights + begin * a.weightStride), pos(a.inPos + begin * a.inPosStride),
          nrm(a.inNrm ? a.inNrm + begin * a.inNrmStride : nullptr),
          outPos(a.outPos + begin * a.outPosStride),
          outNrm(a.outNrm ? a.outNrm + begin * a.outNrmStride : nullptr), idxStride(a.indexStride),
          wStride(a.weightStride), posStride(a.inPosStride), nrmStride(a.inNrmStride),
          outPosStride(a.outPosStride), outNrmStride(a.outNrmStride)
    {}

    const std::uint16_t *indices() const { return reinterpret_cast<const std::uint16_t *>(idx); }
    const float *weights() const { return reinterpret_cast<const float *>(w); }
    const float *position() const { return reinterpret_cast<const float *>(pos); }
    const float *normal() const { return reinterpret_cast<const float *>(nrm); }
    float *outPosition() const { return reinterpret_cast<float *>(outPos); }
    float *outNormal() const { return reinterpret_cast<float *>(outNrm); }
    // An index past the last matrix reads the last one: never out of bounds.
    const float *matrix(int k) const
    {
        return matrices + 16 * std::min<unsigned>(indices()[k], maxIndex);
    }

    template <bool Normals> void advance()
    {
        idx += idxStride;
        w += wStride;
        pos += posStride;
        outPos += outPosStride;
        if constexpr (Normals) {
            nrm += nrmStride;
            outNrm += outNrmStride;
        }
    }
};

// Portable reference path (also used on non-x86 builds).
template <int N, bool Normals>
void skinScalar(const SkinArrays &a, std::size_t begin, std::size_t end)
{
    Cursor c(a, begin);
    for (std::size_t v = begin; v < end; ++v, c.advance<Normals>()) {
        const float *w = c.weights();
        float b[12] = {};
        for (int k = 0; k < N; ++k) {
            const float *m = c.matrix(k);
            for (int col = 0; col < 4; ++col)
                for (int r = 0; r < 3; ++r)
                    b[3 * col + r] += w[k] * m[4 * col + r];
        }
        const float *p = c.position();
        float *o = c.outPosition();
        const float px = p[0], py = p[1], pz = p[2];
        for (int r = 0; r < 3; ++r)
            o[r] = b[r] * px + b[3 + r] * py + b[6 + r] * pz + b[9 + r];
        if constexpr (Normals) {
            const float *n = c.normal();
            float *on = c.outNormal();
            const float nx = n[0], ny = n[1], nz = n[2];
            for (int r = 0; r < 3; ++r)
                on[r] = b[r] * nx + b[3 + r] * ny + b[6 + r] * nz;
        }
    }
}

#ifdef MARIONETTE_SKINNING_X86

// x and y of a float triple in the low half of a register (8 bytes read; memcpy because the
// address is only float-aligned).
__attribute__((target("avx2,fma"))) inline __m128 loadXy(const float *p)
{
    double xy;
    std::memcpy(&xy, p, sizeof xy);
    return _mm_castpd_ps(_mm_set_sd(xy));
}

inline void store3(float *out, __m128 v)
{
    // Exactly three floats: interleaved buffers may keep other data right after a position.
    _mm_storel_pi(reinterpret_cast<__m64 *>(out), v);
    _mm_store_ss(out + 2, _mm_movehl_ps(v, v));
}

// Baseline x86-64 (SSE2): blend the four matrix columns, then transform.
template <int N, bool Normals>
void skinSse2(const SkinArrays &a, std::size_t begin, std::size_t end)
{
    Cursor c(a, begin);
    for (std::size_t v = begin; v < end; ++v, c.advance<Normals>()) {
        const float *w = c.weights();
        const float *m = c.matrix(0);
        __m128 wk = _mm_set1_ps(w[0]);
        __m128 c0 = _mm_mul_ps(wk, _mm_loadu_ps(m));
        __m128 c1 = _mm_mul_ps(wk, _mm_loadu_ps(m + 4));
        __m128 c2 = _mm_mul_ps(wk, _mm_loadu_ps(m + 8));
        __m128 c3 = _mm_mul_ps(wk, _mm_loadu_ps(m + 12));
        for (int k = 1; k < N; ++k) {
            m = c.matrix(k);
            wk = _mm_set1_ps(w[k]);
            c0 = _mm_add_ps(c0, _mm_mul_ps(wk, _mm_loadu_ps(m)));
            c1 = _mm_add_ps(c1, _mm_mul_ps(wk, _mm_loadu_ps(m + 4)));
            c2 = _mm_add_ps(c2, _mm_mul_ps(wk, _mm_loadu_ps(m + 8)));
            c3 = _mm_add_ps(c3, _mm_mul_ps(wk, _mm_loadu_ps(m + 12)));
        }
        const float *p = c.position();
        __m128 r = _mm_add_ps(
            _mm_add_ps(_mm_mul_ps(c0, _mm_set1_ps(p[0])), _mm_mul_ps(c1, _mm_set1_ps(p[1]))),
            _mm_add_ps(_mm_mul_ps(c2, _mm_set1_ps(p[2])), c3));
        store3(c.outPosition(), r);
        if constexpr (Normals) {
            const float *n = c.normal();
            __m128 rn = _mm_add_ps(
                _mm_add_ps(_mm_mul_ps(c0, _mm_set1_ps(n[0])), _mm_mul_ps(c1, _mm_set1_ps(n[1]))),
                _mm_mul_ps(c2, _mm_set1_ps(n[2])));
            store3(c.outNormal(), rn);
        }
    }
}

// AVX2 + FMA: columns (0,1) and (2,3) of a matrix fill one 8-float register each, so blending
// four influences takes 8 FMAs instead of 16 SSE multiply-adds; the transform is two FMAs and
// one add of the register halves. Selected at run time (see skinRange()); compiled with a target
// attribute rather than global -mavx2 so the library still runs on plain x86-64.
template <int N, bool Normals>
__attribute__((target("avx2,fma"))) void skinAvx2(const SkinArrays &a, std::size_t begin,
                                                  std::size_t end)
{
    const __m256 ones = _mm256_set1_ps(1.0f);
    const __m256i spreadXy = _mm256_setr_epi32(0, 0, 0, 0, 1, 1, 1, 1);
    const __m128i maxIndex16 = _mm_set1_epi16(static_cast<short>(a.maxIndex));
    Cursor c(a, begin);
    for (std::size_t v = begin; v < end; ++v, c.advance<Normals>()) {
        const float *w = c.weights();
        __m256 lo, hi;
        if constexpr (N == 4) {
            // Loads are the bottleneck here (two per influence for the matrix already), so the
            // four indices come in one 8-byte load and the four weights in one 16-byte load,
            // spread to lanes in registers.
            // The indices are clamped all at once (vpminuw) and turned into byte offsets of
            // 64-byte matrices: fewer instructions per vertex, which is what limits this loop.
            __m128i indices = _mm_loadl_epi64(reinterpret_cast<const __m128i *>(c.indices()));
            indices = _mm_min_epu16(indices, maxIndex16);
            const std::uint64_t packed = std::uint64_t(_mm_cvtsi128_si64(indices));
            const auto *base = reinterpret_cast<const char *>(c.matrices);
            auto matrix = [base, packed](int k) {
                return reinterpret_cast<const float *>(
                    base + (std::size_t((packed >> (16 * k)) & 0xFFFFu) << 6));
            };
            const float *m0 = matrix(0), *m1 = matrix(1), *m2 = matrix(2), *m3 = matrix(3);
            // Both 128-bit halves hold the four weights (vbroadcastf128 has no alignment
            // requirement); in-lane shuffles spread weight k.
            const __m256 w4 = _mm256_broadcast_ps(reinterpret_cast<const __m128 *>(w));
            __m256 wk = _mm256_permute_ps(w4, 0x00);
            lo = _mm256_mul_ps(wk, _mm256_loadu_ps(m0));
            hi = _mm256_mul_ps(wk, _mm256_loadu_ps(m0 + 8));
            wk = _mm256_permute_ps(w4, 0x55);
            lo = _mm256_fmadd_ps(wk, _mm256_loadu_ps(m1), lo);
            hi = _mm256_fmadd_ps(wk, _mm256_loadu_ps(m1 + 8), hi);
            wk = _mm256_permute_ps(w4, 0xAA);
            lo = _mm256_fmadd_ps(wk, _mm256_loadu_ps(m2), lo);
            hi = _mm256_fmadd_ps(wk, _mm256_loadu_ps(m2 + 8), hi);
            wk = _mm256_permute_ps(w4, 0xFF);
            lo = _mm256_fmadd_ps(wk, _mm256_loadu_ps(m3), lo);
            hi = _mm256_fmadd_ps(wk, _mm256_loadu_ps(m3 + 8), hi);
        } else {
            const float *m = c.matrix(0);
            __m256 wk = _mm256_broadcast_ss(w);
            lo = _mm256_mul_ps(wk, _mm256_loadu_ps(m));
            hi = _mm256_mul_ps(wk, _mm256_loadu_ps(m + 8));
            for (int k = 1; k < N; ++k) {
                m = c.matrix(k);
                wk = _mm256_broadcast_ss(w + k);
                lo = _mm256_fmadd_ps(wk, _mm256_loadu_ps(m), lo);
                hi = _mm256_fmadd_ps(wk, _mm256_loadu_ps(m + 8), hi);
            }
        }
        const float *p = c.position();
        // (px px px px py py py py) and (pz pz pz pz 1 1 1 1).
        const __m256 pxy = _mm256_permutevar8x32_ps(_mm256_castps128_ps256(loadXy(p)), spreadXy);
        const __m256 pz1 = _mm256_blend_ps(_mm256_broadcast_ss(p + 2), ones, 0xF0);
        const __m256 t = _mm256_fmadd_ps(lo, pxy, _mm256_mul_ps(hi, pz1));
        const __m128 r = _mm_add_ps(_mm256_castps256_ps128(t), _mm256_extractf128_ps(t, 1));
        store3(c.outPosition(), r);
        if constexpr (Normals) {
            const float *n = c.normal();
            const __m256 nxy =
                _mm256_permutevar8x32_ps(_mm256_castps128_ps256(loadXy(n)), spreadXy);
            const __m256 nz0 =
                _mm256_blend_ps(_mm256_broadcast_ss(n + 2), _mm256_setzero_ps(), 0xF0);
            const __m256 tn = _mm256_fmadd_ps(lo, nxy, _mm256_mul_ps(hi, nz0));
            const __m128 rn = _mm_add_ps(_mm256_castps256_ps128(tn), _mm256_extractf128_ps(tn, 1));
            store3(c.outNormal(), rn);
        }
    }
}

#endif

using KernelFn = void (*)(const SkinArrays &, std::size_t, std::size_t);

template <template <int, bool> class Select> KernelFn pick(int influences, bool normals)
{
    switch (influences) {
    case 1:
        return normals ? Select<1, true>::fn : Select<1, false>::fn;
    case 2:
        return normals ? Select<2, true>::fn : Select<2, false>::fn;
    case 3:
        return normals ? Select<3, true>::fn : Select<3, false>::fn;
    default:
        return normals ? Select<4, true>::fn : Select<4, false>::fn;
    }
}

template <int N, bool Normals> struct ScalarKernel
{
    static constexpr KernelFn fn = &skinScalar<N, Normals>;
};

#ifdef MARIONETTE_SKINNING_X86
template <int N, bool Normals> struct Sse2Kernel
{
    static constexpr KernelFn fn = &skinSse2<N, Normals>;
};
template <int N, bool Normals> struct Avx2Kernel
{
    static constexpr KernelFn fn = &skinAvx2<N, Normals>;
};

bool cpuHasAvx2Fma()
{
    static const bool has = [] {
        __builtin_cpu_init();
        return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
    }();
    return has;
}
#endif

std::atomic<detail::SkinningKernel> g_forcedKernel{detail::SkinningKernel::Auto};

KernelFn kernelFor(int influences, bool normals)
{
    const detail::SkinningKernel forced = g_forcedKernel.load(std::memory_order_relaxed);
    if (forced == detail::SkinningKernel::Scalar)
        return pick<ScalarKernel>(influences, normals);
#ifdef MARIONETTE_SKINNING_X86
    if (forced == detail::SkinningKernel::Sse2)
        return pick<Sse2Kernel>(influences, normals);
    if (cpuHasAvx2Fma())
        return pick<Avx2Kernel>(influences, normals);
    return pick<Sse2Kernel>(influences, normals);
#else
    return pick<ScalarKernel>(influences, normals);
#endif
}

template <typename T>
bool checkSpan(const StridedSpan<T> &s, std::size_t count, std::size_t recordBytes)
{
    if (s.count != count)
        return false;
    if (count == 0)
        return true;
    return s.data && s.stride() >= recordBytes && s.stride() % alignof(T) == 0 &&
           reinterpret_cast<std::uintptr_t>(s.data) % alignof(T) == 0;
}

template <typename T> const std::byte *bytes(const StridedSpan<T> &s)
{
    return reinterpret_cast<const std::byte *>(s.data);
}

} // namespace

bool detail::skinningKernelAvailable(SkinningKernel kernel)
{
    switch (kernel) {
    case SkinningKernel::Auto:
    case SkinningKernel::Scalar:
        return true;
#ifdef MARIONETTE_SKINNING_X86
    case SkinningKernel::Sse2:
        return true;
    case SkinningKernel::Avx2:
        return cpuHasAvx2Fma();
#else
    default:
        return false;
#endif
    }
    return false;
}

bool detail::setSkinningKernel(SkinningKernel kernel)
{
    if (!skinningKernelAvailable(kernel))
        return false;
    g_forcedKernel.store(kernel, std::memory_order_relaxed);
    return true;
}

bool SkinningJob::validate(std::string *error) const
{
    auto fail = [error](const char *message) {
        if (error)
            *error = message;
        return false;
    };
    if (influences < 1 || influences > 4)
        return fail("SkinningJob: influences must be 1 to 4");
    const std::size_t n = inPositions.count;
    if (n > 0 && skinningMatrices.empty())
        return fail("SkinningJob: no skinning matrices");
    if (skinningMatrices.size() > 65536)
        return fail("SkinningJob: more skinning matrices than 16-bit joint indices can address");
    if (!checkSpan(inPositions, n, 3 * sizeof(float)))
        return fail("SkinningJob: inPositions needs 3 floats per vertex, float-aligned");
    if (!checkSpan(outPositions, n, 3 * sizeof(float)))
        return fail("SkinningJob: outPositions must match inPositions (3 floats per vertex)");
    if (!checkSpan(jointIndices, n, influences * sizeof(std::uint16_t)))
        return fail("SkinningJob: jointIndices needs `influences` uint16 per vertex");
    if (!checkSpan(weights, n, influences * sizeof(float)))
        return fail("SkinningJob: weights needs `influences` floats per vertex");
    const bool wantNormals = inNormals.count > 0 || outNormals.count > 0;
    if (wantNormals) {
        if (!checkSpan(inNormals, n, 3 * sizeof(float)))
            return fail("SkinningJob: inNormals must be empty or match inPositions");
        if (!checkSpan(outNormals, n, 3 * sizeof(float)))
            return fail("SkinningJob: outNormals must be empty or match inPositions");
    }
    return true;
}

bool SkinningJob::run() const
{
    if (!validate())
        return false;
    runRange(0, inPositions.count);
    return true;
}

void SkinningJob::runRange(std::size_t begin, std::size_t end) const
{
    end = std::min(end, inPositions.count);
    if (begin >= end || skinningMatrices.empty())
        return;
    const bool normals = inNormals.count > 0 && outNormals.count > 0;
    const SkinArrays a{skinningMatrices.front().data(),
                       static_cast<unsigned>(skinningMatrices.size() - 1),
                       bytes(jointIndices),
                       jointIndices.stride(),
                       bytes(weights),
                       weights.stride(),
                       bytes(inPositions),
                       inPositions.stride(),
                       normals ? bytes(inNormals) : nullptr,
                       inNormals.stride(),
                       reinterpret_cast<std::byte *>(outPositions.data),
                       outPositions.stride(),
                       normals ? reinterpret_cast<std::byte *>(outNormals.data) : nullptr,
                       outNormals.stride()};
    kernelFor(influences, normals)(a, begin, end);
}

bool runSkinningThreaded(const SkinningJob &job, int threads)
{
    if (!job.validate())
        return false;
    const std::size_t n = job.inPositions.count;
    if (threads <= 0)
        threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    // Work is handed out in chunks from a shared counter, so a thread that starts late (a busy
    // core) takes fewer chunks instead of making everyone wait for its fixed share. Below
    // kMinVerticesPerThread a thread start costs more than the work it takes over.
    constexpr std::size_t kChunk = 8192;
    constexpr std::size_t kMinVerticesPerThread = 16384;
    threads = static_cast<int>(std::min<std::size_t>(threads, n / kMinVerticesPerThread + 1));
    if (threads <= 1) {
        job.runRange(0, n);
        return true;
    }
    std::atomic<std::size_t> next{0};
    auto work = [&job, &next, n] {
        for (;;) {
            const std::size_t begin = next.fetch_add(kChunk, std::memory_order_relaxed);
            if (begin >= n)
                return;
            job.runRange(begin, std::min(n, begin + kChunk));
        }
    };
    std::vector<std::thread> workers;
    workers.reserve(threads - 1);
    for (int t = 1; t < threads; ++t)
        workers.emplace_back(work);
    work();
    for (std::thread &w : workers)
        w.join();
    return true;
}

} // namespace marionette
