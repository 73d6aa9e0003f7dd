// ICEDEM_HOT_LOOP marks the step's hottest functions (the bond and contact loops). GCC
// compiles each three times, for x86-64-v4 (AVX-512, 32 vector registers), x86-64-v3 (AVX2)
// and the x86-64 baseline, and the loader picks the best the CPU has (target_clones, a
// glibc ifunc). The engine is compiled with -ffp-contract=off, so no version fuses a
// multiply and an add, and none reassociates (no -ffast-math): each rounds every operation
// as the baseline does, and a run gives the same numbers on any x86-64 CPU (README, Speed).
#pragma once

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__gnu_linux__)
#define ICEDEM_HOT_LOOP \
  __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define ICEDEM_HOT_LOOP
#endif
