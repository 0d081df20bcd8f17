#pragma once
// Whether this processor runs AVX2, for code that picks its vector path at
// run time (the lanes' table lookups and cmis inversion, the sampler's
// scrambles). It may run in a static initialiser, so it initialises GCC's
// processor model first (GCC's manual, __builtin_cpu_init).

namespace phosphor {

inline bool cpuHasAvx2() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx2");
#else
  return false;
#endif
}

}  // namespace phosphor
