#pragma once
// Marks a hot loop's function to be compiled twice, for AVX2 and for the baseline, the CPU
// picking one at load time. AVX2 alone enables no FMA, so both clones compute the same values.

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && defined(__linux__)
#define LPS_VECTOR_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define LPS_VECTOR_CLONES
#endif
