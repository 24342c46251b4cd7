// cohesive/mixing.hpp: the contact constants of a pair of UNLIKE particles i, j from the
// constants of each, in `namespace cohesive::mixing`.
//
// Exact combinations (contact mechanics):
//   E*  = [(1 − ν_i²)/E_i + (1 − ν_j²)/E_j]⁻¹           (Hertz; Johnson, Contact Mechanics 1985,
//                                                         ch. 4)
//   G*  = [(2 − ν_i)/G_i + (2 − ν_j)/G_j]⁻¹,  G = E/(2(1 + ν))
//                                                        (Mindlin, J. Appl. Mech. 16 (1949) 259;
//                                                         Di Renzo & Di Maio, Chem. Eng. Sci. 59
//                                                         (2004) 525; k_t = 8G*a)
//   R*  = R_i R_j/(R_i + R_j)                            (Johnson 1985, ch. 4)
//   m_eff = m_i m_j/(m_i + m_j)                          (two-body reduced mass)
//   w_ij = 2 sqrt(γ_i γ_j)                               (Dupré's work of adhesion with the
//                                                         Berthelot geometric mean: Girifalco &
//                                                         Good, J. Phys. Chem. 61 (1957) 904,
//                                                         interaction parameter Φ = 1)
// so a pair's `surface_energy` is γ_ij = sqrt(γ_i γ_j) per surface (w_ij = 2γ_ij), which is
// also what LAMMPS's `pair_style granular` stores for mixed types (its `mix_geom` of γ).
//
// Generic rules for a coefficient that has no exact combination (a damping, a friction
// coefficient, a stiffness given directly):
//   geometric_mean(a, b)  = sqrt(a b)        LAMMPS `pair_style granular` (mix_geom): damping,
//                                            Poisson ratio, γ, friction, tangential stiffness
//   harmonic_mean(a, b)   = 2ab/(a + b)      MercuryDPM (BaseSpecies::average): stiffness,
//                                            dissipation, friction of a mixed species
//   arithmetic_mean(a, b) = (a + b)/2        LAMMPS mix_mean
// The three agree for a = b and differ otherwise (geometric ≥ harmonic, ≤ arithmetic).
//
// Conventions and traps:
//   - Like particles: E* = E/(2(1 − ν²)), G* = G/(2(2 − ν)), R* = R/2, m_eff = m/2. A rigid
//     flat wall is the limit E_j, G_j, R_j, m_j → +∞: E* = E_i/(1 − ν_i²), R* = R_i, m_eff =
//     m_i (each helper accepts +inf for j or i). LAMMPS's wall coefficients
//     (mix_stiffnessE_wall, mix_stiffnessG_wall: E/(2(1 − ν²)), E/(4(2 − ν)(1 + ν))) are those
//     of a wall made of the particle's own material, i.e. `effective_modulus(E, ν, E, ν)`,
//     not those of a rigid wall: a factor 2 apart.
//   - γ is the energy of ONE surface (material.hpp). A pair of unlike surfaces is described by
//     its work of adhesion w_ij, or by γ_ij = w_ij/2; never pass w_ij where γ is asked.
//   - ν lies in (−1, 0.5]: ν = 0.5 (incompressible) is allowed here.
//   - Radii, not diameters; R* is half the harmonic mean of the radii.
//
// Host code, not kernels: the helpers validate their arguments and throw invalid_parameter
// naming the helper, the argument, the value and the rule.
#pragma once

#include <cmath>
#include <limits>

#include "errors.hpp"
#include "material.hpp"

namespace cohesive {
namespace mixing {

namespace detail {

template <class Scalar>
parameter_check require_poisson(const char* fn, const char* field, Scalar nu) noexcept {
  return cohesive::detail::require(nu > Scalar(-1) && nu <= Scalar(0.5), fn, field, nu,
                                   "must lie in (-1, 0.5]");
}

/// A modulus, radius or mass: positive, +inf allowed (a rigid or immovable wall), NaN rejected.
template <class Scalar>
parameter_check require_property(const char* fn, const char* field, Scalar v) noexcept {
  return cohesive::detail::require_positive(fn, field, v);
}

/// a b / (a + b) = 1/(1/a + 1/b) for a, b in (0, +inf]: +inf in one argument gives the other.
template <class Scalar>
Scalar series(Scalar a, Scalar b) noexcept {
  if (std::isinf(b)) return a;
  if (std::isinf(a)) return b;
  // 1/(1/a + 1/b) over/underflows only where the result itself is beyond the range; a/(1 + a/b)
  // keeps more digits when a ≪ b. Order the arguments so that the result is symmetric.
  const Scalar lo = a < b ? a : b, hi = a < b ? b : a;
  return lo / (Scalar(1) + lo / hi);
}

}  // namespace detail

/// G = E/(2(1 + ν)), the shear modulus of an isotropic solid (E ≤ +inf, ν in (−1, 0.5]).
template <class Scalar>
Scalar shear_modulus(Scalar youngs, Scalar poisson) {
  cohesive::detail::throw_if_invalid(cohesive::detail::first_violation(
      {detail::require_property("shear_modulus", "youngs", youngs),
       detail::require_poisson("shear_modulus", "poisson", poisson)}));
  return youngs / (Scalar(2) * (Scalar(1) + poisson));
}

/// E* = [(1 − ν_i²)/E_i + (1 − ν_j²)/E_j]⁻¹ (Johnson 1985, ch. 4): the exact Hertz
/// combination, also LAMMPS's mix_stiffnessE. An infinite modulus is a rigid body.
template <class Scalar>
Scalar effective_modulus(Scalar youngs_i, Scalar poisson_i, Scalar youngs_j, Scalar poisson_j) {
  cohesive::detail::throw_if_invalid(cohesive::detail::first_violation(
      {detail::require_property("effective_modulus", "youngs_i", youngs_i),
       detail::require_poisson("effective_modulus", "poisson_i", poisson_i),
       detail::require_property("effective_modulus", "youngs_j", youngs_j),
       detail::require_poisson("effective_modulus", "poisson_j", poisson_j)}));
  // Each term E/(1 − ν²) is a plane-strain modulus; E* is their series combination.
  const Scalar a = youngs_i / ((Scalar(1) - poisson_i) * (Scalar(1) + poisson_i));
  const Scalar b = youngs_j / ((Scalar(1) - poisson_j) * (Scalar(1) + poisson_j));
  return detail::series(a, b);
}

/// G* = [(2 − ν_i)/G_i + (2 − ν_j)/G_j]⁻¹ (Mindlin 1949; Di Renzo & Di Maio 2004), from the
/// shear moduli: the tangential stiffness of a Hertz contact of radius a is k_t = 8G*a.
template <class Scalar>
Scalar effective_shear_modulus(Scalar shear_i, Scalar poisson_i, Scalar shear_j, Scalar poisson_j) {
  cohesive::detail::throw_if_invalid(cohesive::detail::first_violation(
      {detail::require_property("effective_shear_modulus", "shear_i", shear_i),
       detail::require_poisson("effective_shear_modulus", "poisson_i", poisson_i),
       detail::require_property("effective_shear_modulus", "shear_j", shear_j),
       detail::require_poisson("effective_shear_modulus", "poisson_j", poisson_j)}));
  return detail::series(shear_i / (Scalar(2) - poisson_i), shear_j / (Scalar(2) - poisson_j));
}

/// The same G* from Young's moduli, G = E/(2(1 + ν)): [2(2 − ν_i)(1 + ν_i)/E_i + (same j)]⁻¹,
/// LAMMPS's mix_stiffnessG.
template <class Scalar>
Scalar effective_shear_modulus_from_youngs(Scalar youngs_i, Scalar poisson_i, Scalar youngs_j,
                                           Scalar poisson_j) {
  cohesive::detail::throw_if_invalid(cohesive::detail::first_violation(
      {detail::require_property("effective_shear_modulus_from_youngs", "youngs_i", youngs_i),
       detail::require_poisson("effective_shear_modulus_from_youngs", "poisson_i", poisson_i),
       detail::require_property("effective_shear_modulus_from_youngs", "youngs_j", youngs_j),
       detail::require_poisson("effective_shear_modulus_from_youngs", "poisson_j", poisson_j)}));
  return detail::series(youngs_i / (Scalar(2) * (Scalar(2) - poisson_i) * (Scalar(1) + poisson_i)),
                        youngs_j / (Scalar(2) * (Scalar(2) - poisson_j) * (Scalar(1) + poisson_j)));
}

/// R* = R_i R_j/(R_i + R_j) (radii, not diameters); R_j = +inf (a flat wall) gives R_i.
template <class Scalar>
Scalar effective_radius(Scalar radius_i, Scalar radius_j) {
  cohesive::detail::throw_if_invalid(cohesive::detail::first_violation(
      {detail::require_property("effective_radius", "radius_i", radius_i),
       detail::require_property("effective_radius", "radius_j", radius_j)}));
  return detail::series(radius_i, radius_j);
}

/// m_eff = m_i m_j/(m_i + m_j); m_j = +inf (a wall) gives m_i. For two identical particles of
/// mass m, m_eff = m/2: `collide` and `critical_velocity` take m, not m_eff.
template <class Scalar>
Scalar effective_mass(Scalar mass_i, Scalar mass_j) {
  cohesive::detail::throw_if_invalid(cohesive::detail::first_violation(
      {detail::require_property("effective_mass", "mass_i", mass_i),
       detail::require_property("effective_mass", "mass_j", mass_j)}));
  return detail::series(mass_i, mass_j);
}

/// The geometric mean sqrt(a b) of two non-negative finite coefficients (LAMMPS mix_geom).
template <class Scalar>
Scalar geometric_mean(Scalar a, Scalar b) {
  cohesive::detail::throw_if_invalid(cohesive::detail::first_violation(
      {cohesive::detail::require_nonnegative_finite("geometric_mean", "a", a),
       cohesive::detail::require_nonnegative_finite("geometric_mean", "b", b)}));
  using std::sqrt;
  const Scalar product = a * b;
  // sqrt(a b) where the product is a normal number, sqrt(a) sqrt(b) where it would under- or
  // overflow (then the result is still representable).
  if (product >= std::numeric_limits<Scalar>::min() && product <= std::numeric_limits<Scalar>::max())
    return sqrt(product);
  return sqrt(a) * sqrt(b);
}

/// The harmonic mean 2ab/(a + b) of two non-negative finite coefficients, 0 when either is 0
/// (MercuryDPM BaseSpecies::average, its default for a mixed species).
template <class Scalar>
Scalar harmonic_mean(Scalar a, Scalar b) {
  cohesive::detail::throw_if_invalid(cohesive::detail::first_violation(
      {cohesive::detail::require_nonnegative_finite("harmonic_mean", "a", a),
       cohesive::detail::require_nonnegative_finite("harmonic_mean", "b", b)}));
  if (a == Scalar(0) || b == Scalar(0)) return Scalar(0);
  return Scalar(2) * detail::series(a, b);
}

/// The arithmetic mean (a + b)/2 (LAMMPS mix_mean), written a/2 + b/2 so as not to overflow.
template <class Scalar>
Scalar arithmetic_mean(Scalar a, Scalar b) {
  cohesive::detail::throw_if_invalid(cohesive::detail::first_violation(
      {cohesive::detail::require_nonnegative_finite("arithmetic_mean", "a", a),
       cohesive::detail::require_nonnegative_finite("arithmetic_mean", "b", b)}));
  return a / Scalar(2) + b / Scalar(2);
}

/// The surface energy of a pair of unlike surfaces: γ_ij = sqrt(γ_i γ_j) per surface, i.e. the
/// work of adhesion w_ij = 2 sqrt(γ_i γ_j) = sqrt(w_i w_j) (Dupré with the Berthelot geometric
/// rule; the same γ_ij as LAMMPS's mix_geom of γ). Pass the result to a law's material.
template <class Scalar>
surface_energy<Scalar> surface_energy_of_pair(surface_energy<Scalar> i, surface_energy<Scalar> j) {
  return surface_energy<Scalar>::per_surface(geometric_mean(i.gamma(), j.gamma()));
}

/// w_ij = 2 sqrt(γ_i γ_j), with γ_i, γ_j the energies of ONE surface of each material.
template <class Scalar>
Scalar work_of_adhesion(Scalar gamma_i, Scalar gamma_j) {
  cohesive::detail::throw_if_invalid(cohesive::detail::first_violation(
      {cohesive::detail::require_nonnegative_finite("work_of_adhesion", "gamma_i", gamma_i),
       cohesive::detail::require_nonnegative_finite("work_of_adhesion", "gamma_j", gamma_j)}));
  return Scalar(2) * geometric_mean(gamma_i, gamma_j);
}

}  // namespace mixing
}  // namespace cohesive
