// cohesive/config.hpp: the device and inlining macros, and the version of the library.
//
// COHESIVE_HD marks every kernel as callable from host and device code. Under nvcc (or hipcc)
// it is `__host__ __device__`; elsewhere it is empty. A host framework can substitute its own
// annotation (for instance KOKKOS_INLINE_FUNCTION) by defining COHESIVE_HD before the first
// cohesive header is included.
#pragma once

#ifndef COHESIVE_HD
#  if defined(__CUDACC__) || defined(__HIPCC__)
#    define COHESIVE_HD __host__ __device__
#  else
#    define COHESIVE_HD
#  endif
#endif

// COHESIVE_INLINE asks the compiler to inline a kernel into the caller's contact loop (the
// geometry, the composed contact and its parts: GCC's heuristics otherwise keep them as calls,
// docs/performance.md). A host may define it, e.g. as plain `inline`, before the first include.
#ifndef COHESIVE_INLINE
#  if defined(__CUDACC__) || defined(__HIPCC__)
#    define COHESIVE_INLINE __forceinline__
#  elif defined(__GNUC__) || defined(__clang__)
#    define COHESIVE_INLINE inline __attribute__((always_inline))
#  elif defined(_MSC_VER)
#    define COHESIVE_INLINE __forceinline
#  else
#    define COHESIVE_INLINE inline
#  endif
#endif

#define COHESIVE_VERSION_MAJOR 0
#define COHESIVE_VERSION_MINOR 1
#define COHESIVE_VERSION_PATCH 0
#define COHESIVE_VERSION_STRING "0.1.0"
