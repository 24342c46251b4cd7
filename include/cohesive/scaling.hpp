// cohesive/scaling.hpp: the dimensionless numbers of cohesive flows (main text Eq. 2; SI 4,
// SI 6 Eq. 4).
//
//   dynamic effective adhesion   N_c^eff = N_c (N_c / (k_n d^c))^a Q^{−b}
//       Hookean-JKR   c = 1,   a = 1/2, b = 1/4   (main text Eq. 2; SI 4, Fig. S3)
//       Hertzian-DMT  c = 3/2, a = 1/3, b = 3/4   (SI 6, Eq. 4)
//   cohesion number              C = N_c / (P d²),   effective C^eff = N_c^eff / (P d²)
//   inertial number              I = γ̇ d / sqrt(P/ρ)
// d is the particle DIAMETER, Q the law's quality factor for two particles of mass m each
// (jkr_hooke/dmt_hertz::quality_factor). The exponent a follows from the sticking energy
// (docs/analysis.md, "Why a and not b"), b is a fit of the flow collapse: both are parameters, the paper's values the
// defaults. Undamped laws (Q = +∞) give N_c^eff = 0 for b > 0. The hysteretic law has no such
// scaling in the paper (SI 7: its dissipation depends on k'_n/k_n as well).
// Every function throws cohesive::invalid_parameter for a non-positive or non-finite diameter,
// mass, pressure or density, a negative shear rate or adhesion.
#pragma once

#include <cmath>

#include "dmt_hertz.hpp"
#include "errors.hpp"
#include "jkr_hooke.hpp"

namespace cohesive {

/// The paper's exponents for each law.
template <class Scalar = double>
struct adhesion_exponents {
  Scalar a;               ///< exponent of N_c/(k_n d^c)
  Scalar b;               ///< exponent of 1/Q
  Scalar length_power;    ///< c: 1 for k_n [force/length], 3/2 for k_n [force/length^{3/2}]

  static constexpr adhesion_exponents hookean_jkr() noexcept {
    return {Scalar(1) / Scalar(2), Scalar(1) / Scalar(4), Scalar(1)};
  }
  static constexpr adhesion_exponents hertzian_dmt() noexcept {
    return {Scalar(1) / Scalar(3), Scalar(3) / Scalar(4), Scalar(3) / Scalar(2)};
  }
};

/// N_c^eff = N_c (N_c/(k_n d^c))^a Q^{−b} from raw numbers (the form the exponent fit uses).
template <class Scalar>
Scalar effective_adhesion(Scalar adhesion, Scalar stiffness, Scalar quality_factor, Scalar diameter,
                          const adhesion_exponents<Scalar>& e) {
  detail::throw_if_invalid(detail::first_violation(
      {detail::require_nonnegative_finite("effective_adhesion", "adhesion", adhesion),
       detail::require_positive_finite("effective_adhesion", "stiffness", stiffness),
       detail::require_positive("effective_adhesion", "quality_factor", quality_factor),
       detail::require_positive_finite("effective_adhesion", "diameter", diameter),
       detail::require(std::isfinite(e.a), "effective_adhesion", "a", e.a, "must be finite"),
       detail::require(std::isfinite(e.b), "effective_adhesion", "b", e.b, "must be finite"),
       detail::require(std::isfinite(e.length_power), "effective_adhesion", "length_power",
                       e.length_power, "must be finite")}));
  using std::pow;
  return adhesion * pow(adhesion / (stiffness * pow(diameter, e.length_power)), e.a) *
         pow(quality_factor, -e.b);
}

/// The Hookean-JKR law's N_c^eff = N_c (N_c/(k_n d))^{1/2} Q^{−1/4} (main text Eq. 2).
template <class Scalar>
Scalar effective_adhesion(const jkr_hooke<Scalar>& law, Scalar diameter, Scalar particle_mass,
                          const adhesion_exponents<Scalar>& e = adhesion_exponents<Scalar>::hookean_jkr()) {
  detail::throw_if_invalid(
      detail::require_positive_finite("effective_adhesion", "particle_mass", particle_mass));
  return effective_adhesion(law.adhesion(), law.stiffness(), law.quality_factor(particle_mass),
                            diameter, e);
}

/// The Hertzian-DMT law's N_c^eff = N_c (N_c/(k_n d^{3/2}))^{1/3} Q^{−3/4} (SI Eq. 4).
template <class Scalar>
Scalar effective_adhesion(const dmt_hertz<Scalar>& law, Scalar diameter, Scalar particle_mass,
                          const adhesion_exponents<Scalar>& e = adhesion_exponents<Scalar>::hertzian_dmt()) {
  detail::throw_if_invalid(
      detail::require_positive_finite("effective_adhesion", "particle_mass", particle_mass));
  return effective_adhesion(law.adhesion(), law.stiffness(), law.quality_factor(particle_mass),
                            diameter, e);
}

/// C = N_c / (P d²) (main text); pass N_c^eff for C^eff.
template <class Scalar>
Scalar cohesion_number(Scalar adhesion, Scalar pressure, Scalar diameter) {
  detail::throw_if_invalid(detail::first_violation(
      {detail::require_nonnegative_finite("cohesion_number", "adhesion", adhesion),
       detail::require_positive_finite("cohesion_number", "pressure", pressure),
       detail::require_positive_finite("cohesion_number", "diameter", diameter)}));
  return adhesion / (pressure * diameter * diameter);
}

/// I = γ̇ d / sqrt(P/ρ) (GDR MiDi 2004; main text), ρ the grains' material density.
template <class Scalar>
Scalar inertial_number(Scalar shear_rate, Scalar diameter, Scalar pressure, Scalar density) {
  detail::throw_if_invalid(detail::first_violation(
      {detail::require_nonnegative_finite("inertial_number", "shear_rate", shear_rate),
       detail::require_positive_finite("inertial_number", "diameter", diameter),
       detail::require_positive_finite("inertial_number", "pressure", pressure),
       detail::require_positive_finite("inertial_number", "density", density)}));
  using std::sqrt;
  return shear_rate * diameter / sqrt(pressure / density);
}

}  // namespace cohesive
