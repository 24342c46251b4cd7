// cohesive/config.hpp: the one device macro and the version of the library.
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

#define COHESIVE_VERSION_MAJOR 0
#define COHESIVE_VERSION_MINOR 1
#define COHESIVE_VERSION_PATCH 0
#define COHESIVE_VERSION_STRING "0.1.0"
