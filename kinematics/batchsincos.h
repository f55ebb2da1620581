#pragma once

#include <cstddef>
#include <span>

namespace marionette {

/// Largest |x| the vector path reduces itself; beyond it (and for NaN/Inf) std::sin/std::cos are
/// used for that block, so every input gets a correct answer.
inline constexpr double kBatchSinCosRange = 1e5;

/// s[i] = sin(x[i]), c[i] = cos(x[i]) for i < n, vectorised (AVX2/FMA clone where the CPU has it).
/// Maximum absolute error below 2e-15 (tested against std::sin/std::cos). The arrays may not
/// overlap. No allocation.
void batchSinCos(const double *x, double *s, double *c, std::size_t n);

/// Span form of batchSinCos(); s and c must be at least as long as x.
inline void batchSinCos(std::span<const double> x, std::span<double> s, std::span<double> c)
{
    batchSinCos(x.data(), s.data(), c.data(), x.size());
}

} // namespace marionette
