// adapters/lammps/pair_kernels.hpp: the pair styles' batch kernels, compiled once per instruction
// set and chosen when the program starts (docs/lammps.md, "Speed").
//
// A pair style has `batch_kernel()` build the contact of each type pair once (`prepare`, from
// the pair_coeff parameters and the type pair's radii) and then hands it, every step, the
// contacts of that type pair (atom arrays, the pair list, the histories field by field: a
// `pair_batch`); the kernel runs the library's batch_evaluate_pairs (pairs.hpp) in the widest
// SIMD lanes the CPU has: pair_kernels_isa.cpp is compiled three times, for SSE2 (the x86-64
// baseline, what default flags give), AVX2 and AVX-512 (F + DQ), each with -ffp-contract=off so
// that no multiply-add is fused: the three give the same bits as the scalar kernels.
//
// Why the interface is plain data: every inline function and template a translation unit
// instantiates is merged by the linker with the same-named copies of the other units. A copy
// compiled for AVX-512 could then serve the SSE2 path on a CPU without AVX-512. Each ISA unit is
// therefore compiled with the namespaces `cohesive`, `cohesive_lammps` and `Eigen` renamed
// (-Dcohesive=cohesive_avx2, ...), so that none of its symbols is shared with another unit, and
// only this header's types and its one entry function cross between the units.
//
// COHESIVE_LAMMPS_ISA=sse2|avx2|avx512 in the environment caps the choice, and =none turns the
// batch kernels off (the scalar loop only), for comparisons.
#pragma once

#include <cstddef>

namespace cohesive_lammps_kernels {

/// The contact law of one type pair, as the pair style read it: built once (`prepare`, at
/// init_one), run every step.
struct law_spec {
  std::size_t law;             ///< the law's index in cohesive_lammps::all_laws
  const double* normal;        ///< its normalised pair_coeff parameters (Law::normalise)
  double tangential[3];        ///< k_t, γ_t, μ
  int limit;                   ///< cohesive::coulomb_limit, as an int
  double radius_i, radius_j;   ///< the radii of every contact's atoms i and j
  int per_radius;              ///< 1: each contact's law from its own R* (radii ignored)
};

/// One step of the contacts of one type pair, in a half list.
struct pair_batch {
  std::size_t count;           ///< contacts
  const int* first;            ///< atom i of each contact
  const int* second;           ///< atom j
  const double* position;      ///< LAMMPS's x[0] (3 per atom), v[0], omega[0], radius, mass
  const double* velocity;
  const double* angular_velocity;
  const double* radius;
  const double* mass;
  double* force;               ///< f[0] and torque[0], added to
  double* torque;
  double dt;
  double* history[8];          ///< the history's doubles, field k of contact p at history[k][p]
};

/// One ISA's kernel: `prepare` builds a type pair's contact (validated coefficients; nullptr
/// where the law has no lane path, its history does not fit batch_contact_history, or the
/// spec is not one it takes), `run` runs a step with it, `release` frees it.
struct kernel {
  void* (*prepare)(const law_spec&) noexcept;
  void (*run)(const void* prepared, const pair_batch&) noexcept;
  void (*release)(void* prepared) noexcept;
};

kernel kernel_sse2();
kernel kernel_avx2();
kernel kernel_avx512();

/// The widest kernel the CPU runs (capped by COHESIVE_LAMMPS_ISA; all nullptr for none), and
/// its name.
kernel batch_kernel(const char** isa_name = nullptr);

}  // namespace cohesive_lammps_kernels
