// adapters/lammps/pair_kernels.cpp: the choice of the batch kernel (pair_kernels.hpp).
#include "pair_kernels.hpp"

#include <cstdlib>
#include <cstring>

namespace cohesive_lammps_kernels {

namespace {
/// The ISAs, narrowest first: a name, whether this CPU runs it, its kernel.
struct isa {
  const char* name;
  bool supported;
  kernel (*make)();
};
}  // namespace

kernel batch_kernel(const char** isa_name) {
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
  __builtin_cpu_init();
  const isa table[] = {
      {"sse2", true, &kernel_sse2},
      {"avx2", __builtin_cpu_supports("avx2") != 0, &kernel_avx2},
      {"avx512", __builtin_cpu_supports("avx512f") != 0 && __builtin_cpu_supports("avx512dq") != 0 &&
                     __builtin_cpu_supports("fma") != 0,
       &kernel_avx512},
  };
#else
  const isa table[] = {{"generic", true, &kernel_sse2}};
#endif
  const char* cap = std::getenv("COHESIVE_LAMMPS_ISA");
  if (cap != nullptr && std::strcmp(cap, "none") == 0) {  // the scalar loop only
    if (isa_name != nullptr) *isa_name = "none";
    return {nullptr, nullptr, nullptr};
  }
  const isa* chosen = &table[0];
  for (const isa& candidate : table) {
    if (!candidate.supported) break;
    chosen = &candidate;
    if (cap != nullptr && std::strcmp(cap, candidate.name) == 0) break;
  }
  if (isa_name != nullptr) *isa_name = chosen->name;
  return chosen->make();
}

}  // namespace cohesive_lammps_kernels
