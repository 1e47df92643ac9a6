// GHTK_CPU_CLONES before a function: an AVX2 build of it beside the
// default one, chosen when the program loads (GCC's target_clones). The
// functions it marks do the same IEEE operations in both (no fused
// multiply-add), so the results are the same. Off under ThreadSanitizer,
// which instruments the clone resolver that runs before TSan is set up,
// and with clang (the fuzz build), which gives a clone of a member
// function defined out of line a name its callers do not link to.
#pragma once

#if defined(__SANITIZE_THREAD__) || defined(__clang__)
#define GHTK_CPU_CLONES
#else
#define GHTK_CPU_CLONES __attribute__((target_clones("avx2", "default")))
#endif
