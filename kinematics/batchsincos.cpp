#include "batchsincos.h"

#include "targetclones.h"

#include <cmath>
#include <cstdint>
#include <cstring>

// Why not std::sin/std::cos: glibc's scalar versions cost ~15-20 ns per call here, and FK needs
// three sin/cos pairs per ball joint; the 15 ns/joint budget leaves no room for that.
// Why not Eigen: Eigen 3.4's Array::sin()/cos() are vectorised for float only (packet_traits
// <double> has no HasSin/HasCos, see Eigen/src/Core/arch/SSE/PacketMath.h), so for double they
// fall back to the same scalar std::sin. glibc's libmvec needs -ffast-math, which we do not want
// in a library that promises double-precision FK.
// So: Cody-Waite reduction by π/2 in three parts plus fdlibm's minimax kernels on [-π/4, π/4],
// four lanes at a time with GCC vector extensions (the baseline clone uses SSE2 pairs).

// The 32-byte vector helpers here are internal and inlined; GCC's note that passing them by value
// changed ABI in GCC 4.6 does not concern them.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wpsabi"
#endif

namespace marionette {

namespace {

typedef double V4d __attribute__((vector_size(32)));
typedef std::int64_t V4l __attribute__((vector_size(32)));
typedef std::uint64_t V4u __attribute__((vector_size(32)));

// π/2 = kPio2a + kPio2b + kPio2c; the first two have 33 significant bits, so n·kPio2a and
// n·kPio2b are exact for |n| < 2^20 (|x| < 1.6e6, well above kBatchSinCosRange) even without FMA.
constexpr double kPio2a = 1.57079632673412561417e+00;
constexpr double kPio2b = 6.07710050630396597660e-11;
constexpr double kPio2c = 2.02226624879595063154e-21;
constexpr double kTwoOverPi = 6.36619772367581382433e-01;
// Adding 1.5·2^52 rounds to an integer and leaves it in the low mantissa bits.
constexpr double kRoundMagic = 6755399441055744.0;

// fdlibm __kernel_sin / __kernel_cos coefficients (|error| < 2^-58 on [-π/4, π/4]).
constexpr double kS1 = -1.66666666666666324348e-01;
constexpr double kS2 = 8.33333333332248946124e-03;
constexpr double kS3 = -1.98412698298579493134e-04;
constexpr double kS4 = 2.75573137070700676789e-06;
constexpr double kS5 = -2.50507602534068634195e-08;
constexpr double kS6 = 1.58969099521155010221e-10;
constexpr double kC1 = 4.16666666666666019037e-02;
constexpr double kC2 = -1.38888888888741095749e-03;
constexpr double kC3 = 2.48015872894767294178e-05;
constexpr double kC4 = -2.75573143513906633035e-07;
constexpr double kC5 = 2.08757232129817482790e-09;
constexpr double kC6 = -1.13596475577881948265e-11;

inline __attribute__((always_inline)) void sinCos4(V4d x, V4d &sOut, V4d &cOut)
{
    const V4d t = x * kTwoOverPi + kRoundMagic;
    const V4d n = t - kRoundMagic;
    V4u q;
    std::memcpy(&q, &t, sizeof q);

    const V4d r = ((x - n * kPio2a) - n * kPio2b) - n * kPio2c;
    const V4d z = r * r;

    const V4d ps = kS2 + z * (kS3 + z * (kS4 + z * (kS5 + z * kS6)));
    const V4d sinR = r + r * z * (kS1 + z * ps);

    const V4d pc = z * (kC1 + z * (kC2 + z * (kC3 + z * (kC4 + z * (kC5 + z * kC6)))));
    const V4d hz = 0.5 * z;
    const V4d w = 1.0 - hz;
    // fdlibm's split keeps the 1 - z/2 part exact (w) and adds its rounding error back.
    const V4d cosR = w + (((1.0 - w) - hz) + z * pc);

    // Quadrant q: sin x = (sin r, cos r, -sin r, -cos r)[q & 3], cos x = (cos r, -sin r, -cos r,
    // sin r)[q & 3].
    const V4l swap = (q & 1) != 0;
    const V4d sv = swap ? cosR : sinR;
    const V4d cv = swap ? sinR : cosR;
    const V4u signS = (q & 2) << 62;
    const V4u signC = ((q + 1) & 2) << 62;
    V4u sBits, cBits;
    std::memcpy(&sBits, &sv, sizeof sBits);
    std::memcpy(&cBits, &cv, sizeof cBits);
    sBits ^= signS;
    cBits ^= signC;
    std::memcpy(&sOut, &sBits, sizeof sOut);
    std::memcpy(&cOut, &cBits, sizeof cOut);
}

inline __attribute__((always_inline)) bool anyOutOfRange(V4d x)
{
    // !(|x| <= range) is also true for NaN.
    const V4d ax = x < 0.0 ? -x : x;
    const V4l bad = !(ax <= kBatchSinCosRange);
    return (bad[0] | bad[1] | bad[2] | bad[3]) != 0;
}

} // namespace

namespace detail {

MARIONETTE_TARGET_CLONES
void batchSinCosImpl(const double *x, double *s, double *c, std::size_t n)
{
    std::size_t i = 0;
    for (; i + 4 <= n; i += 4) {
        V4d v, sv, cv;
        std::memcpy(&v, x + i, sizeof v);
        sinCos4(v, sv, cv);
        std::memcpy(s + i, &sv, sizeof sv);
        std::memcpy(c + i, &cv, sizeof cv);
        if (anyOutOfRange(v)) [[unlikely]] {
            for (std::size_t k = i; k < i + 4; ++k) {
                s[k] = std::sin(x[k]);
                c[k] = std::cos(x[k]);
            }
        }
    }
    if (i < n) {
        // Tail: pad to one vector so the tail is computed the same way as the rest.
        V4d v = {0.0, 0.0, 0.0, 0.0}, sv, cv;
        std::memcpy(&v, x + i, (n - i) * sizeof(double));
        sinCos4(v, sv, cv);
        std::memcpy(s + i, &sv, (n - i) * sizeof(double));
        std::memcpy(c + i, &cv, (n - i) * sizeof(double));
        if (anyOutOfRange(v)) [[unlikely]] {
            for (std::size_t k = i; k < n; ++k) {
                s[k] = std::sin(x[k]);
                c[k] = std::cos(x[k]);
            }
        }
    }
}

} // namespace detail

void batchSinCos(const double *x, double *s, double *c, std::size_t n)
{
    detail::batchSinCosImpl(x, s, c, n);
}

} // namespace marionette
