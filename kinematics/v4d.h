#pragma once

// Internal to the FK and DH kernels (localtoworldjob.cpp, dhchainjob.cpp): one 4×4 matrix
// column as 4 doubles. Written with GCC vector extensions rather than Eigen so that the
// x86-64-v3 clones really get 4-wide AVX2 + FMA: Eigen picks its SIMD width from the global
// compiler flags (SSE2 here), not from a function's target attribute.

#include <cstring>

// The 32-byte vector helpers are internal and inlined; GCC's note that passing them by value
// changed ABI in GCC 4.6 does not concern them.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wpsabi"
#endif

namespace marionette::kernel {

typedef double V4d __attribute__((vector_size(32)));

inline V4d load(const double *p)
{
    V4d v;
    std::memcpy(&v, p, sizeof v);
    return v;
}

inline void store(double *p, V4d v)
{
    std::memcpy(p, &v, sizeof v);
}

} // namespace marionette::kernel
