#pragma once

// Internal: which SkinningJob kernel runs. Tests and benchmarks force each one in turn so every
// path is checked on a machine that would otherwise only ever pick the fastest.

namespace marionette::detail {

enum class SkinningKernel { Auto, Scalar, Sse2, Avx2 };

/// True when `kernel` can run on this CPU/build (Auto and Scalar always can).
bool skinningKernelAvailable(SkinningKernel kernel);
/// Forces `kernel` for every later SkinningJob run (Auto = best available). Not thread-safe
/// with concurrent runs; meant for tests and benchmarks. False if it is not available.
bool setSkinningKernel(SkinningKernel kernel);

} // namespace marionette::detail
