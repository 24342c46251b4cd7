// adapters/lammps/laws.hpp: the normal laws behind the cohesive/* pair styles, their pair_coeff
// parameters (in the order given) and their mixing (docs/lammps.md).
//
//   cohesive/jkr         kn Nc gamma_n          Hookean-JKR, jkr_hooke.hpp
//   cohesive/dmt         E eta_n0 nu gamma      Hertzian-DMT, dmt_hertz.hpp, in the parameters of
//                                               LAMMPS's `granular dmt ... damping viscoelastic`
//   cohesive/hysteretic  kn kn_unload Nc gamma_n  hysteretic Hookean-DMT, dmt_hooke_hysteretic.hpp
// Mixing (types I != J not given by pair_coeff): geometric means, as pair granular's mix_geom,
// except the DMT modulus, whose rule is exact: E_eff,IJ = 1/((1 − ν_I²)/E_I + (1 − ν_J²)/E_J)
// (Johnson Eq. 4.22) is the harmonic mean of the self pairs' E_eff = E/(2(1 − ν²)).
//
// Each law offers `material` (what a type pair's coefficients make, validated once by
// `make_material`) and `at_radius(material, R_eff)`, the normal law of one contact (noexcept,
// unchecked): for cohesive/dmt the law follows each pair's own R_eff (pair_law.hpp), so one
// atom type may hold a whole size distribution; the Hookean laws do not depend on R_eff.
#pragma once

#include <array>
#include <cmath>
#include <tuple>

#include "cohesive/dmt_hertz.hpp"
#include "cohesive/dmt_hooke_hysteretic.hpp"
#include "cohesive/jkr_hooke.hpp"
#include "cohesive/material.hpp"

namespace cohesive_lammps {

template <std::size_t N>
std::array<double, N> geometric_means(const std::array<double, N>& a, const std::array<double, N>& b) {
  std::array<double, N> c{};
  for (std::size_t k = 0; k < N; ++k) c[k] = std::sqrt(a[k] * b[k]);
  return c;
}

/// cohesive/jkr: N = k_n δ − sqrt(4 N_c k_n δ) + m_eff γ_n δ̇ (main text of Mandal et al. 2020).
struct jkr_law {
  using normal_type = cohesive::jkr_hooke<double>;
  static constexpr const char* name = "cohesive/jkr";
  static constexpr const char* usage = "kn Nc gamma_n";
  static constexpr int normal_count = 3;
  using material = normal_type;
  static std::array<double, 3> normalise(const std::array<double, 3>& c) { return c; }
  static std::array<double, 3> mix(const std::array<double, 3>& a, const std::array<double, 3>& b) {
    return geometric_means(a, b);
  }
  static material make_material(const std::array<double, 3>& c) {
    return normal_type(c[0], c[1], c[2]);
  }
  static normal_type at_radius(const material& m, double /*effective_radius*/) noexcept {
    return m;
  }
};

/// cohesive/dmt: N = k_n δ^{3/2} − N_c + m_eff γ_n sqrt(δ) δ̇ (SI Eq. 1) with LAMMPS dmt's
/// k_n = (4/3) E_eff sqrt(R_eff), N_c = 4πγR_eff (γ per surface), γ_n = η_n0 sqrt(R_eff)
/// (dmt_hertz::from_material). The stored coefficients are {E_eff of the self pair, η_n0, γ}.
struct dmt_law {
  using normal_type = cohesive::dmt_hertz<double>;
  static constexpr const char* name = "cohesive/dmt";
  static constexpr const char* usage = "E eta_n0 nu gamma";
  static constexpr int normal_count = 4;
  using material = normal_type::material;
  /// {E, η_n0, ν, γ} as given -> {E_eff = E/(2(1 − ν²)), η_n0, ν, γ}: the first entry is then
  /// the self pair's effective modulus (validated by effective_modulus).
  static std::array<double, 4> normalise(const std::array<double, 4>& c) {
    return {cohesive::effective_modulus(c[0], c[2], c[0], c[2]), c[1], c[2], c[3]};
  }
  static std::array<double, 4> mix(const std::array<double, 4>& a, const std::array<double, 4>& b) {
    std::array<double, 4> c = geometric_means(a, b);
    c[0] = 2.0 / (1.0 / a[0] + 1.0 / b[0]);
    c[2] = 0.5 * (a[2] + b[2]);  // informative only: the modulus already holds ν
    return c;
  }
  /// {E_eff, γ per surface, η_n0}, validated (the law at a unit radius is checked too).
  static material make_material(const std::array<double, 4>& c) {
    const material m{c[0], cohesive::surface_energy<double>::per_surface(c[3]), c[1]};
    (void)normal_type::from_material(m, 1.0);
    return m;
  }
  static normal_type at_radius(const material& m, double effective_radius) noexcept {
    return normal_type::at_radius(m, effective_radius);
  }
};

/// cohesive/hysteretic: N_el = clamp(k'_n (δ − δ_0), k_n δ − N_c, k_n δ) + m_eff γ_n δ̇ (SI 2).
struct hysteretic_law {
  using normal_type = cohesive::dmt_hooke_hysteretic<double>;
  static constexpr const char* name = "cohesive/hysteretic";
  static constexpr const char* usage = "kn kn_unload Nc gamma_n";
  static constexpr int normal_count = 4;
  using material = normal_type;
  static std::array<double, 4> normalise(const std::array<double, 4>& c) { return c; }
  static std::array<double, 4> mix(const std::array<double, 4>& a, const std::array<double, 4>& b) {
    return geometric_means(a, b);
  }
  static material make_material(const std::array<double, 4>& c) {
    return normal_type(c[0], c[1], c[2], c[3]);
  }
  static normal_type at_radius(const material& m, double /*effective_radius*/) noexcept {
    return m;
  }
};

/// Every law above, in the order the styles are registered (register_styles.cpp); the pair
/// styles and fix cohesive/wall are made for each.
using all_laws = std::tuple<jkr_law, dmt_law, hysteretic_law>;

}  // namespace cohesive_lammps
