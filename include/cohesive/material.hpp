// cohesive/material.hpp: from material properties to contact parameters.
//
// Conventions (docs/conventions.md):
//   - E_eff = 1 / ((1 − ν_i²)/E_i + (1 − ν_j²)/E_j); identical spheres: E / (2 (1 − ν²)).
//   - R_eff = R_i R_j / (R_i + R_j); identical spheres: R / 2. Radii, not diameters.
//   - m_eff = m_i m_j / (m_i + m_j); identical particles: m / 2.
//   - Surface energy: `surface_energy` holds γ, the energy of ONE surface; the work of
//     adhesion (energy per unit area to separate two surfaces) is w = 2γ. LAMMPS and Yade take
//     γ (DMT pull-off 4πγR_eff); Kratos, LIGGGHTS and Lethe take w (pull-off 2πwR_eff). The
//     type makes the caller say which one was meant.
#pragma once

#include <cmath>

#include "config.hpp"
#include "errors.hpp"
#include "math.hpp"
#include "normal_law.hpp"

namespace cohesive {

/// Surface energy, stated unambiguously: build it from γ (one surface) or from w = 2γ.
template <class Scalar = double>
class surface_energy {
 public:
  static surface_energy per_surface(Scalar gamma) { return surface_energy(gamma); }
  /// w is checked as itself, so that a rejection names `work_of_adhesion` and the value given.
  static surface_energy from_work_of_adhesion(Scalar w) {
    detail::throw_if_invalid(
        detail::require_nonnegative_finite("surface_energy", "work_of_adhesion", w));
    return surface_energy(w / Scalar(2));
  }

  COHESIVE_HD Scalar gamma() const noexcept { return gamma_; }  ///< γ, one surface
  COHESIVE_HD Scalar work_of_adhesion() const noexcept { return Scalar(2) * gamma_; }  ///< w = 2γ

 private:
  explicit surface_energy(Scalar gamma) : gamma_(gamma) {
    detail::throw_if_invalid(detail::require_nonnegative_finite("surface_energy", "gamma", gamma));
  }
  Scalar gamma_;
};

/// E_eff = 1 / ((1 − ν_i²)/E_i + (1 − ν_j²)/E_j) (Johnson, Contact Mechanics, Eq. 4.22); an
/// infinite modulus is a rigid body (a wall).
template <class Scalar>
Scalar effective_modulus(Scalar youngs_i, Scalar poisson_i, Scalar youngs_j, Scalar poisson_j) {
  using detail::first_violation;
  detail::throw_if_invalid(first_violation(
      {detail::require_positive("effective_modulus", "youngs_i", youngs_i),
       detail::require_positive("effective_modulus", "youngs_j", youngs_j),
       detail::require(poisson_i > Scalar(-1) && poisson_i < Scalar(0.5), "effective_modulus",
                       "poisson_i", poisson_i, "must lie in (-1, 0.5)"),
       detail::require(poisson_j > Scalar(-1) && poisson_j < Scalar(0.5), "effective_modulus",
                       "poisson_j", poisson_j, "must lie in (-1, 0.5)")}));
  return Scalar(1) / ((Scalar(1) - poisson_i * poisson_i) / youngs_i +
                      (Scalar(1) - poisson_j * poisson_j) / youngs_j);
}

/// R_eff = R_i R_j / (R_i + R_j); an infinite radius (a flat wall) gives R_eff = R_i.
template <class Scalar>
Scalar effective_radius(Scalar radius_i, Scalar radius_j) noexcept {
  if (std::isinf(radius_j)) return radius_i;
  if (std::isinf(radius_i)) return radius_j;
  return radius_i * radius_j / (radius_i + radius_j);
}

/// m_eff = m_i m_j / (m_i + m_j); an infinite mass (a wall) gives m_eff = m_i.
template <class Scalar>
Scalar effective_mass(Scalar mass_i, Scalar mass_j) noexcept {
  if (std::isinf(mass_j)) return mass_i;
  if (std::isinf(mass_i)) return mass_j;
  return mass_i * mass_j / (mass_i + mass_j);
}

/// Hertz stiffness k_n = (4/3) E_eff sqrt(R_eff), so that N = k_n δ^{3/2} (Johnson Eq. 4.23;
/// LAMMPS `hertz/material` and `dmt`). V: Scalar, or lanes of R_eff (the same bits in each lane).
template <class Scalar, class V, std::enable_if_t<detail::is_value_of<V, Scalar>, int> = 0>
COHESIVE_HD V hertz_stiffness(Scalar effective_modulus, const V& effective_radius) noexcept {
  using std::sqrt;
  return V(Scalar(4) / Scalar(3) * effective_modulus) * sqrt(effective_radius);
}

/// DMT pull-off force 4πγR_eff = 2πwR_eff (Derjaguin, Muller & Toporov 1975; LAMMPS `dmt`).
/// V: Scalar, or lanes of R_eff.
template <class Scalar, class V, std::enable_if_t<detail::is_value_of<V, Scalar>, int> = 0>
COHESIVE_HD V dmt_pull_off_force(const V& effective_radius, surface_energy<Scalar> energy) noexcept {
  return V(Scalar(4) * detail::pi<Scalar>() * energy.gamma()) * effective_radius;
}

/// JKR pull-off force (fixed load) 3πγR_eff = (3/2)πwR_eff (Johnson, Kendall & Roberts 1971;
/// LAMMPS `jkr`).
template <class Scalar>
COHESIVE_HD Scalar jkr_pull_off_force(Scalar effective_radius, surface_energy<Scalar> energy) noexcept {
  return Scalar(3) * detail::pi<Scalar>() * energy.gamma() * effective_radius;
}

}  // namespace cohesive
