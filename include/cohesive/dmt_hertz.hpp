// cohesive/dmt_hertz.hpp: the Hertzian-DMT normal law (SI 1, SI Eq. 1).
//
//   N(δ, δ̇) = k_n δ^{3/2} − N_c + m_eff γ_n sqrt(δ) δ̇     for δ > 0,   N = 0 for δ ≤ 0.
//
// The adhesion N_c switches on at first touch and off at separation. k_n has units
// force/length^{3/2}. Signs (docs/conventions.md): δ > 0 in contact, δ̇ > 0 approaching, N > 0
// repulsive; SI Eq. 1 is written for the same δ with the same sign of the elastic part.
//
// Closed forms (derived in ../docs/models.md, checked numerically in tests/):
//   equilibrium      δ_eq = (N_c / k_n)^{2/3}                    (SI 1)
//   pull-off force   N_c, approached as δ → 0+
//   potential        U(δ) = (2/5) k_n δ^{5/2} − N_c δ;  U(δ_eq) = −(3/5) N_c δ_eq
//   linearised       dN/dδ(δ_eq) = (3/2) k_n δ_eq^{1/2}, damping rate γ_n δ_eq^{1/2}
//   quality factor   Q = sqrt(3) k_n^{2/3} / (γ_n m^{1/2} N_c^{1/6})  (SI 1), m the mass of ONE
//                    of two identical particles (m_eff = m/2)
//   Hertz contact    undamped, N_c = 0: δ_max = (5 m_eff v² / (4 k_n))^{2/5},
//                    t_c = (4/5) B(2/5, 1/2) δ_max / v ≈ 2.9432 δ_max / v
//   Material form    k_n = (4/3) E_eff sqrt(R_eff), N_c = 4πγR_eff, γ_n = η_n0 sqrt(R_eff): LAMMPS
//                    `pair_style granular dmt ... damping viscoelastic` (γ per surface).
//
// Out of domain (docs/robustness.md): the kernels are total: δ ≤ 0 or NaN gives exactly 0,
// δ = +inf gives +inf, and a finite input never gives NaN where the true force is representable
// (beyond the range ±inf; the dashpot's partial products are plain products). Parameters are
// validated at construction (errors.hpp). The analysis members do not validate: they assume a
// particle mass m > 0 and give NaN for m < 0 or NaN, +inf for Q and ω at m = 0; a negative
// impact speed counts as its magnitude (contact_time: +inf for v ≤ 0); with N_c = 0 the
// linearisation has no frequency (Q = +inf) and recommended_time_step needs v > 0 (+inf at 0).
#pragma once

#include <cmath>
#include <limits>

#include "config.hpp"
#include "errors.hpp"
#include "material.hpp"
#include "math.hpp"
#include "normal_law.hpp"

namespace cohesive {

template <class Scalar = double>
class dmt_hertz : public detail::scalar_kernels<dmt_hertz<Scalar>, Scalar, stateless_history> {
 public:
  using scalar_type = Scalar;

  struct params {
    Scalar stiffness;             ///< k_n [force/length^{3/2}], > 0
    Scalar adhesion;              ///< N_c [force], >= 0
    Scalar damping = Scalar(0);   ///< γ_n [1/(time length^{1/2})], >= 0: m_eff γ_n sqrt(δ) δ̇
  };
  using params_type = params;

  /// Stateless: the empty history (kept so generic hosts can treat every law alike).
  using history_type = stateless_history;

  static parameter_check check(const params& p) noexcept {
    return detail::first_violation(
        {detail::require_positive_finite("dmt_hertz", "stiffness", p.stiffness),
         detail::require_nonnegative_finite("dmt_hertz", "adhesion", p.adhesion),
         detail::require_nonnegative_finite("dmt_hertz", "damping", p.damping)});
  }

  explicit dmt_hertz(const params& p) : p_(p) { detail::throw_if_invalid(check(p)); }
  /// Without validation (pair_law.hpp: parameters derived from validated material constants).
  COHESIVE_HD dmt_hertz(const params& p, detail::unchecked_t) noexcept : p_(p) {}
  dmt_hertz(Scalar stiffness, Scalar adhesion, Scalar damping = Scalar(0))
      : dmt_hertz(params{stiffness, adhesion, damping}) {}

  /// γ_n = sqrt(3) k_n^{2/3} / (Q m^{1/2} N_c^{1/6}) (SI 1). A finite Q needs N_c > 0 (the
  /// linearisation about δ_eq = 0 has no frequency); Q = +∞ gives γ_n = 0. Throws
  /// invalid_parameter naming `quality_factor` when the derived γ_n is beyond the range.
  static dmt_hertz from_quality_factor(Scalar stiffness, Scalar adhesion, Scalar quality_factor,
                                       Scalar particle_mass) {
    detail::throw_if_invalid(detail::first_violation(
        {detail::require_positive_finite("dmt_hertz", "stiffness", stiffness),
         detail::require_positive("dmt_hertz", "quality_factor", quality_factor),
         detail::require_positive_finite("dmt_hertz", "particle_mass", particle_mass),
         detail::require(std::isinf(quality_factor) || adhesion > Scalar(0), "dmt_hertz",
                         "adhesion", adhesion, "must be positive for a finite quality_factor")}));
    if (std::isinf(quality_factor)) return dmt_hertz(stiffness, adhesion, Scalar(0));
    const Scalar damping = damping_rate(stiffness, adhesion, quality_factor, particle_mass);
    detail::throw_if_invalid(detail::require_derived_finite(
        "dmt_hertz", "quality_factor", quality_factor, damping,
        "gives a damping rate sqrt(3) k_n^{2/3}/(Q m^{1/2} N_c^{1/6}) beyond the range of the type"));
    return dmt_hertz(stiffness, adhesion, damping);
  }

  /// Material constants from which each pair's law follows with its effective radius R*
  /// (pair_law.hpp), as LAMMPS's `dmt` model with `damping viscoelastic`: k_n = (4/3) E* sqrt(R*),
  /// N_c = 4πγR* (γ per surface, material.hpp), γ_n = η_n0 sqrt(R*), where η_n0 is LAMMPS's
  /// damping coefficient (its force is η_n0 m_eff a δ̇ with contact radius a = sqrt(R* δ)).
  struct material {
    Scalar effective_modulus;                   ///< E* [pressure], > 0
    surface_energy<Scalar> energy;              ///< γ of one surface (or w = 2γ, as constructed)
    Scalar viscoelastic_coefficient = Scalar(0);  ///< η_n0 [1/(time length)], >= 0
  };
  static parameter_check check_material(const material& m) noexcept {
    return detail::first_violation(
        {detail::require_positive_finite("dmt_hertz", "effective_modulus", m.effective_modulus),
         detail::require_nonnegative_finite("dmt_hertz", "viscoelastic_coefficient",
                                            m.viscoelastic_coefficient)});
  }
  /// The law of a pair of effective radius R* (> 0, finite: not checked here).
  COHESIVE_HD static dmt_hertz at_radius(const material& m, Scalar effective_radius) noexcept {
    return law_at_radius(m, effective_radius);
  }
  /// The same on a value type V: for lanes of R*, a law whose parameters are lanes (the batch
  /// drivers' contacts of a size distribution, pairs.hpp), lane by lane at_radius's bits.
  template <class V, std::enable_if_t<detail::is_value_of<V, Scalar>, int> = 0>
  COHESIVE_HD static dmt_hertz<V> law_at_radius(const material& m,
                                                const V& effective_radius) noexcept {
    using std::sqrt;
    return dmt_hertz<V>(typename dmt_hertz<V>::params{
                            hertz_stiffness(m.effective_modulus, effective_radius),
                            dmt_pull_off_force(effective_radius, m.energy),
                            V(m.viscoelastic_coefficient) * sqrt(effective_radius)},
                        detail::unchecked_t{});
  }

  /// The same law for one R*, validated (the name every law of this library shares).
  static dmt_hertz from_material(const material& m, Scalar effective_radius) {
    return from_material(m.effective_modulus, effective_radius, m.energy,
                         m.viscoelastic_coefficient);
  }
  /// The same, from the fields.
  static dmt_hertz from_material(Scalar effective_modulus, Scalar effective_radius,
                                 surface_energy<Scalar> energy,
                                 Scalar viscoelastic_coefficient = Scalar(0)) {
    const material m{effective_modulus, energy, viscoelastic_coefficient};
    detail::throw_if_invalid(detail::first_violation(
        {detail::require_positive_finite("dmt_hertz", "effective_modulus", effective_modulus),
         detail::require_positive_finite("dmt_hertz", "effective_radius", effective_radius),
         check_material(m)}));
    return dmt_hertz(at_radius(m, effective_radius).parameters());
  }

  // ---- kernels -------------------------------------------------------------------------
  // Written once, on a value type V: the scalar here, detail::lanes<Scalar> in the batch
  // drivers (detail/lanes.hpp); history_of<V> and the contract's scalar signatures come from
  // detail::scalar_kernels.

  /// N = sqrt(δ) (k_n δ + m_eff γ_n δ̇) − N_c (SI Eq. 1, one square root); 0 for δ ≤ 0.
  template <class V>
  COHESIVE_HD COHESIVE_INLINE V force(const V& overlap, const V& overlap_rate,
                                      const V& effective_mass, history_type& /*h*/) const noexcept {
    return detail::when(V(0) < overlap, [&] {
      using std::sqrt;
      const V s = sqrt(overlap);
      return s * (V(p_.stiffness) * overlap + effective_mass * V(p_.damping) * overlap_rate) -
             V(p_.adhesion);
    });
  }

  /// The same force split into elastic and viscous parts (all zero for δ ≤ 0): total = elastic +
  /// damping exactly, and total = force() to rounding wherever both parts are representable.
  /// The partial products are force()'s, s (k_n δ) and s ((m_eff γ_n) δ̇), so that one that
  /// overflows here overflows there too.
  template <class V>
  COHESIVE_HD COHESIVE_INLINE normal_force_parts<V> force_parts(const V& overlap,
                                                                const V& overlap_rate,
                                                                const V& effective_mass,
                                                                history_type& /*h*/) const noexcept {
    return detail::when(V(0) < overlap, [&] {
      using std::sqrt;
      const V s = sqrt(overlap);
      const V el = s * (V(p_.stiffness) * overlap) - V(p_.adhesion);
      const V damp = s * (effective_mass * V(p_.damping) * overlap_rate);
      return normal_force_parts<V>{el + damp, el, damp};
    });
  }

  // The contract's scalar signatures (detail::scalar_kernels).
  using detail::scalar_kernels<dmt_hertz<Scalar>, Scalar, stateless_history>::force;
  using detail::scalar_kernels<dmt_hertz<Scalar>, Scalar, stateless_history>::force_parts;

  /// N_el = k_n δ^{3/2} − N_c (SI Eq. 1); 0 for δ ≤ 0.
  COHESIVE_HD Scalar elastic_force(Scalar overlap, const history_type& = {}) const noexcept {
    return detail::when(Scalar(0) < overlap, [&] {
      using std::sqrt;
      return p_.stiffness * overlap * sqrt(overlap) - p_.adhesion;
    });
  }

  // ---- parameters ----------------------------------------------------------------------

  const params& parameters() const noexcept { return p_; }
  COHESIVE_HD Scalar stiffness() const noexcept { return p_.stiffness; }
  COHESIVE_HD Scalar adhesion() const noexcept { return p_.adhesion; }
  COHESIVE_HD Scalar damping() const noexcept { return p_.damping; }

  // ---- closed-form analysis ------------------------------------------------------------

  /// Velocity-Verlet steps per elastic half period t_el in `recommended_time_step`: the smallest
  /// N for which restitution and critical velocity are within 1 percent in the study of
  /// docs/collision.md (benchmarks/timestep_study.cpp; the force jumps at touch and separation
  /// make the integrator first order in dt).
  static constexpr int steps_per_half_period = 500;

  /// δ_eq = (N_c / k_n)^{2/3} (SI 1).
  Scalar equilibrium_overlap() const noexcept {
    using std::cbrt;
    const Scalar r = cbrt(p_.adhesion / p_.stiffness);
    return r * r;
  }

  /// The largest tensile force, as a positive number: N_c (reached as δ → 0+).
  Scalar pull_off_force() const noexcept { return p_.adhesion; }

  /// The overlap at which the tension is largest: 0 (the limit δ → 0+).
  Scalar pull_off_overlap() const noexcept { return Scalar(0); }

  /// Work to pull the pair from δ to 0 quasi-statically: −U(δ) = N_c δ − (2/5) k_n δ^{5/2}.
  Scalar separation_work(Scalar overlap, const history_type& = {}) const noexcept {
    if (!(overlap > Scalar(0))) return Scalar(0);
    using std::sqrt;
    return overlap * (p_.adhesion - Scalar(2) / Scalar(5) * p_.stiffness * overlap * sqrt(overlap));
  }

  /// Depth of the energy well, (3/5) N_c δ_eq.
  Scalar well_depth() const noexcept {
    return Scalar(3) / Scalar(5) * p_.adhesion * equilibrium_overlap();
  }

  /// Small oscillations about δ_eq: ω² = (3/2) k_n δ_eq^{1/2} / m_eff = 3 k_n δ_eq^{1/2} / m.
  Scalar linearised_frequency(Scalar particle_mass) const noexcept {
    using std::sqrt;
    return sqrt(Scalar(3) * p_.stiffness * sqrt(equilibrium_overlap()) / particle_mass);
  }

  /// Q = sqrt(3) k_n^{2/3} / (γ_n m^{1/2} N_c^{1/6}) (SI 1) = ω / (γ_n δ_eq^{1/2}); +∞ without
  /// damping or without adhesion.
  Scalar quality_factor(Scalar particle_mass) const noexcept {
    if (!(p_.damping > Scalar(0)) || !(p_.adhesion > Scalar(0)))
      return std::numeric_limits<Scalar>::infinity();
    return damping_rate(p_.stiffness, p_.adhesion, Scalar(1), particle_mass) / p_.damping;
  }

  /// The inverse of `quality_factor` for this k_n and N_c (N_c > 0 assumed).
  Scalar damping_for_quality_factor(Scalar quality_factor, Scalar particle_mass) const noexcept {
    return damping_rate(p_.stiffness, p_.adhesion, quality_factor, particle_mass);
  }

  /// Largest overlap of an undamped collision at relative speed v: the root of
  /// (2/5) k_n δ^{5/2} − N_c δ = ½ m_eff v² (exact for γ_n = 0, an upper bound otherwise).
  Scalar max_overlap(Scalar particle_mass, Scalar impact_velocity) const noexcept {
    using std::sqrt;
    const Scalar kinetic = particle_mass * impact_velocity * impact_velocity / Scalar(4);
    const Scalar k = p_.stiffness, nc = p_.adhesion;
    // f convex on δ > 0 with f(0) <= 0: Newton from a point where f >= 0 decreases monotonically.
    Scalar d = hertz_max_overlap(kinetic) + cbrt_sq(Scalar(5) / Scalar(2) * nc / k);
    for (int it = 0; it < 200; ++it) {
      const Scalar s = sqrt(d);
      const Scalar f = d * (Scalar(2) / Scalar(5) * k * d * s - nc) - kinetic;
      const Scalar df = k * d * s - nc;
      if (!(df > Scalar(0))) break;
      const Scalar step = f / df;
      d -= step;
      if (!(std::fabs(step) > std::numeric_limits<Scalar>::epsilon() * d)) break;
    }
    return d;
  }

  /// Duration of an undamped, non-adhesive Hertz contact at impact speed v:
  /// t_c = (4/5) B(2/5, 1/2) δ_max / v with δ_max = (5 m_eff v²/(4 k_n))^{2/5}; +∞ for v <= 0.
  Scalar contact_time(Scalar particle_mass, Scalar impact_velocity) const noexcept {
    if (!(impact_velocity > Scalar(0))) return std::numeric_limits<Scalar>::infinity();
    const Scalar kinetic = particle_mass * impact_velocity * impact_velocity / Scalar(4);
    using std::tgamma;
    const Scalar beta = tgamma(Scalar(2) / Scalar(5)) * tgamma(Scalar(1) / Scalar(2)) /
                        tgamma(Scalar(9) / Scalar(10));
    return Scalar(4) / Scalar(5) * beta * hertz_max_overlap(kinetic) / impact_velocity;
  }

  /// Stiffness dN_el/dδ = (3/2) k_n sqrt(δ) at overlap δ.
  Scalar stiffness_at(Scalar overlap) const noexcept {
    using std::sqrt;
    return Scalar(3) / Scalar(2) * p_.stiffness * detail::sqrt_nonneg(overlap);
  }

  /// Explicit time step: the rule of docs/models.md applied at δ* = max_overlap(m, v), the
  /// deepest overlap of a collision at the characteristic speed v (with v = 0, the overshoot of a
  /// pair falling into the well from rest, (5/2)^{2/3} δ_eq): dt = min(t_el/N, 0.1/γ_rate),
  /// t_el = π sqrt(m_eff / ((3/2) k_n sqrt(δ*))), γ_rate = γ_n sqrt(δ*). Needs v > 0 when N_c = 0.
  Scalar recommended_time_step(Scalar particle_mass,
                               Scalar characteristic_velocity = Scalar(0)) const noexcept {
    using std::sqrt;
    const Scalar d = max_overlap(particle_mass, characteristic_velocity);
    return detail::explicit_time_step(stiffness_at(d), particle_mass / Scalar(2),
                                      p_.damping * sqrt(d),
                                      steps_per_half_period);
  }

 private:
  static Scalar damping_rate(Scalar k, Scalar nc, Scalar q, Scalar m) noexcept {
    using std::pow;
    using std::sqrt;
    return sqrt(Scalar(3)) * pow(k, Scalar(2) / Scalar(3)) /
           (q * sqrt(m) * pow(nc, Scalar(1) / Scalar(6)));
  }
  static Scalar cbrt_sq(Scalar x) noexcept {
    using std::cbrt;
    const Scalar r = cbrt(x);
    return r * r;
  }
  // (5 E / (2 k_n))^{2/5}, E = ½ m_eff v² the kinetic energy of the relative motion.
  Scalar hertz_max_overlap(Scalar kinetic) const noexcept {
    using std::pow;
    return pow(Scalar(5) / Scalar(2) * kinetic / p_.stiffness, Scalar(2) / Scalar(5));
  }

  params p_;
};

}  // namespace cohesive
