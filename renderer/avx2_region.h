#pragma once
// A stretch of code compiled for AVX2 inside a baseline x86-64 build, called only where the
// CPU has it (docs/renderer.md, "Ray packets"): TCVOL_AVX2_BEGIN ... TCVOL_AVX2_END. GCC takes
// its target pragma; clang ignores that one, so it gets its attribute region, which reaches
// the lambdas inside too.
#if defined(__clang__)
#define TCVOL_AVX2_BEGIN _Pragma("clang attribute push(__attribute__((target(\"avx2\"))), apply_to = function)")
#define TCVOL_AVX2_END _Pragma("clang attribute pop")
#else
#define TCVOL_AVX2_BEGIN _Pragma("GCC push_options") _Pragma("GCC target(\"avx2\")")
#define TCVOL_AVX2_END _Pragma("GCC pop_options")
#endif
