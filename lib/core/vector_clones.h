// Loops compiled for AVX2 and for the x86-64 baseline (SSE2), the one to run chosen once when
// the library loads (GCC's function multiversioning, on x86-64 Linux; elsewhere one version).
// Only for loops whose results cannot depend on the choice: integer arithmetic, and floating
// point element by element, the same operations in the same order whatever the vector width.
// No fused multiply-add may be formed (it rounds once instead of twice): files that use this
// are compiled with -ffp-contract=off (lib/core and lib/model CMakeLists.txt), and AVX2 does
// not imply FMA.
#pragma once

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__)
#define PLB_VECTOR_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define PLB_VECTOR_CLONES
#endif
