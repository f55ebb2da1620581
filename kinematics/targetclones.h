#pragma once

// Function multi-versioning for the hot loops (FK, batch sin/cos, DH chain).
//
// The binary must run on any x86-64, so the build uses no -march flag; but the machines we care
// about have AVX2 + FMA, which roughly halve the time of these loops (4-wide doubles, fused
// multiply-add). GCC's target_clones compiles the function twice (x86-64-v3 = AVX2/FMA/BMI2 and
// the baseline) and picks one at load time through an ifunc, with no cost per call. The code
// inside is written with GCC vector extensions so both clones vectorise the same source.
// Other compilers/platforms get the plain (baseline) function.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__)
#define MARIONETTE_TARGET_CLONES __attribute__((target_clones("arch=x86-64-v3", "default")))
#else
#define MARIONETTE_TARGET_CLONES
#endif
