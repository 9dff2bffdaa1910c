// BUBBLEBED_CLONES: compile a hot loop twice, for x86-64-v3 (AVX2, FMA) and
// the baseline (SSE2), the one to use chosen at run time by the CPU, so
// that -march=native stays an opt-in. Elsewhere (another compiler or CPU
// family) the one baseline version.
#pragma once

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define BUBBLEBED_CLONES __attribute__((target_clones("arch=x86-64-v3", "default")))
#else
#define BUBBLEBED_CLONES
#endif
