// cohesive/jkr_hooke.hpp: the Hookean-JKR normal law of Mandal, Nicolas & Pouliquen (main text).
//
//   N(δ, δ̇) = k_n δ − sqrt(4 N_c k_n δ) + m_eff γ_n δ̇     for δ > 0,   N = 0 for δ ≤ 0.
//
// Signs and units (docs/conventions.md): δ = R_i + R_j − |x_i − x_j| > 0 in contact; δ̇ = dδ/dt
// > 0 while approaching; N > 0 is repulsive, adhesion makes it negative. (SI Eq. 2 writes
// forces with the opposite sign.) Units are the caller's.
//
// Closed forms (derived in ../docs/models.md, checked numerically in tests/):
//   pull-off force   N_c (largest tension), at δ = N_c / k_n
//   equilibrium      δ_eq = 4 N_c / k_n                         (N_el(δ_eq) = 0)
//   potential        U(δ) = ½ k_n δ² − (2/3) sqrt(4 N_c k_n) δ^{3/2};  U(δ_eq) = −(2/3) N_c δ_eq
//   linearised       dN/dδ(δ_eq) = k_n / 2, ω² = (k_n/2)/m_eff = k_n/m
//   quality factor   Q = sqrt(k_n/m) / γ_n, m the mass of ONE of two identical particles
//                    (m_eff = m/2), as the paper and SI Eq. 6 write it
//   N_c → 0          linear spring–dashpot: ω_0² = k_n/m_eff = 2 k_n/m,
//                    e = exp(−π / sqrt(8 Q² − 1)), overdamped for Q ≤ 1/(2√2)
//
// Out of domain (docs/robustness.md): the kernels are total: δ ≤ 0 or NaN gives exactly 0,
// δ = +inf gives +inf, and a finite input never gives NaN where the true force is representable
// (beyond the range the force is ±inf; the dashpot m_eff γ_n δ̇ is a plain product). Parameters
// are validated at construction (errors.hpp). The analysis members do not validate: they assume
// a particle mass m > 0 and give NaN for m < 0 or NaN (Q, ω, dt, e, t_c, δ_max), +inf for Q and
// ω at m = 0, dt = 0, e = 1, t_c = 0; a negative impact speed counts as its magnitude.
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
class jkr_hooke : public detail::scalar_kernels<jkr_hooke<Scalar>, Scalar, stateless_history> {
 public:
  using scalar_type = Scalar;

  /// The law's parameters, in the contract order.
  struct params {
    Scalar stiffness;             ///< k_n [force/length], > 0
    Scalar adhesion;              ///< N_c [force], >= 0: the pull-off force
    Scalar damping = Scalar(0);   ///< γ_n [1/time], >= 0: viscous force m_eff γ_n δ̇
  };
  using params_type = params;

  /// Stateless: the empty history (kept so generic hosts can treat every law alike).
  using history_type = stateless_history;

  /// Validation without exceptions: empty when `p` is valid.
  static parameter_check check(const params& p) noexcept {
    return detail::first_violation(
        {detail::require_positive_finite("jkr_hooke", "stiffness", p.stiffness),
         detail::require_nonnegative_finite("jkr_hooke", "adhesion", p.adhesion),
         detail::require_nonnegative_finite("jkr_hooke", "damping", p.damping)});
  }

  explicit jkr_hooke(const params& p) : jkr_hooke(p, detail::unchecked_t{}) {
    detail::throw_if_invalid(check(p));
  }
  /// Without validation (pair_law.hpp: parameters derived from validated material constants).
  COHESIVE_HD jkr_hooke(const params& p, detail::unchecked_t) noexcept : p_(p) {
    using std::sqrt;
    // r = sqrt(N_c k_n) = ½ sqrt(4 N_c k_n): a product of two square roots, each ≤ sqrt(max), so
    // r never overflows (2 r, i.e. sqrt(4 N_c k_n) itself, would once N_c k_n > max²/4).
    half_root_ = sqrt(p.adhesion) * sqrt(p.stiffness);
  }
  jkr_hooke(Scalar stiffness, Scalar adhesion, Scalar damping = Scalar(0))
      : jkr_hooke(params{stiffness, adhesion, damping}) {}

  /// The law whose quality factor is Q for two particles of mass m each: γ_n = sqrt(k_n/m)/Q.
  /// Q = +∞ gives γ_n = 0. Throws invalid_parameter naming `quality_factor` when the derived
  /// γ_n is beyond the range of Scalar (a tiny Q, or k_n/m overflowing).
  static jkr_hooke from_quality_factor(Scalar stiffness, Scalar adhesion, Scalar quality_factor,
                                       Scalar particle_mass) {
    detail::throw_if_invalid(detail::first_violation(
        {detail::require_positive_finite("jkr_hooke", "stiffness", stiffness),
         detail::require_nonnegative_finite("jkr_hooke", "adhesion", adhesion),
         detail::require_positive("jkr_hooke", "quality_factor", quality_factor),
         detail::require_positive_finite("jkr_hooke", "particle_mass", particle_mass)}));
    using std::sqrt;
    const Scalar damping =
        std::isinf(quality_factor) ? Scalar(0) : sqrt(stiffness / particle_mass) / quality_factor;
    detail::throw_if_invalid(detail::require_derived_finite(
        "jkr_hooke", "quality_factor", quality_factor, damping,
        "gives a damping rate sqrt(k_n/m)/Q beyond the range of the type"));
    return jkr_hooke(stiffness, adhesion, damping);
  }

  /// Material constants from which each pair's law follows with its effective radius R*
  /// (pair_law.hpp): the pull-off force of JKR theory, N_c = 3πγR* (γ per surface; see
  /// material.hpp), for a stiffness k_n chosen by the caller (the Hookean-JKR law has no
  /// material stiffness of its own).
  struct material {
    Scalar stiffness;               ///< k_n [force/length], > 0
    surface_energy<Scalar> energy;  ///< γ of one surface (or w = 2γ, as constructed)
    Scalar damping = Scalar(0);     ///< γ_n [1/time], >= 0
  };
  static parameter_check check_material(const material& m) noexcept {
    return check(params{m.stiffness, Scalar(0), m.damping});
  }
  /// The law of a pair of effective radius R* (> 0, finite: not checked here).
  COHESIVE_HD static jkr_hooke at_radius(const material& m, Scalar effective_radius) noexcept {
    return jkr_hooke(params{m.stiffness, jkr_pull_off_force(effective_radius, m.energy), m.damping},
                     detail::unchecked_t{});
  }

  /// The same law for one R*, validated (the name every law of this library shares).
  static jkr_hooke from_material(const material& m, Scalar effective_radius) {
    return from_surface_energy(m.stiffness, effective_radius, m.energy, m.damping);
  }
  /// The same, from the fields: N_c = 3πγR*.
  static jkr_hooke from_surface_energy(Scalar stiffness, Scalar effective_radius,
                                       surface_energy<Scalar> energy, Scalar damping = Scalar(0)) {
    detail::throw_if_invalid(
        detail::require_positive_finite("jkr_hooke", "effective_radius", effective_radius));
    return jkr_hooke(at_radius(material{stiffness, energy, damping}, effective_radius).parameters());
  }

  // ---- kernels -------------------------------------------------------------------------
  // Written once, on a value type V: the scalar here, detail::lanes<Scalar> in the batch
  // drivers (detail/lanes.hpp); history_of<V> and the contract's scalar signatures come from
  // detail::scalar_kernels.

  /// Normal force N(δ, δ̇) > 0 repulsive; 0 for δ ≤ 0 (or NaN δ). `h` is unused (stateless).
  template <class V>
  COHESIVE_HD COHESIVE_INLINE V force(const V& overlap, const V& overlap_rate,
                                      const V& effective_mass, history_type& /*h*/) const noexcept {
    return detail::when(V(0) < overlap, [&] {
      return elastic_kernel(overlap) + damping_kernel(overlap_rate, effective_mass);
    });
  }
  /// The same force split into elastic and viscous parts (all zero for δ ≤ 0).
  template <class V>
  COHESIVE_HD COHESIVE_INLINE normal_force_parts<V> force_parts(const V& overlap,
                                                                const V& overlap_rate,
                                                                const V& effective_mass,
                                                                history_type& /*h*/) const noexcept {
    return detail::when(V(0) < overlap, [&] {
      const V el = elastic_kernel(overlap);
      const V damp = damping_kernel(overlap_rate, effective_mass);
      return normal_force_parts<V>{el + damp, el, damp};
    });
  }

  // The contract's scalar signatures (detail::scalar_kernels).
  using detail::scalar_kernels<jkr_hooke<Scalar>, Scalar, stateless_history>::force;
  using detail::scalar_kernels<jkr_hooke<Scalar>, Scalar, stateless_history>::force_parts;

  /// N_el(δ) = sqrt(δ) (k_n sqrt(δ) − sqrt(4 N_c k_n)), the factored form of k_n δ − sqrt(4 N_c
  /// k_n δ) (one square root, no overflow of the product). 0 for δ ≤ 0 or NaN; +inf where k_n δ
  /// overflows (δ = +inf included).
  COHESIVE_HD Scalar elastic_force(Scalar overlap, const history_type& = {}) const noexcept {
    return detail::when(Scalar(0) < overlap, [&] { return elastic_kernel(overlap); });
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
  static constexpr int steps_per_half_period = 100;

  /// δ_eq = 4 N_c / k_n: the overlap where the elastic force vanishes (a pair at rest).
  Scalar equilibrium_overlap() const noexcept { return Scalar(4) * p_.adhesion / p_.stiffness; }

  /// The largest tensile force, as a positive number: N_c.
  Scalar pull_off_force() const noexcept { return p_.adhesion; }

  /// The overlap at which the tension is largest: N_c / k_n.
  Scalar pull_off_overlap() const noexcept { return p_.adhesion / p_.stiffness; }

  /// Work needed to pull the pair from overlap δ to δ = 0 quasi-statically: −∫_0^δ N_el = −U(δ).
  /// δ^{3/2} ((2/3) sqrt(4 N_c k_n) − ½ k_n sqrt δ), as 2 δ^{3/2} ((2/3) r − ¼ k_n sqrt δ).
  /// 0 for δ ≤ 0 or NaN.
  Scalar separation_work(Scalar overlap, const history_type& = {}) const noexcept {
    if (!(overlap > Scalar(0))) return Scalar(0);
    using std::sqrt;
    const Scalar s = sqrt(overlap);
    return Scalar(2) * (overlap * s *
                        (Scalar(2) / Scalar(3) * half_root_ - Scalar(1) / Scalar(4) * p_.stiffness * s));
  }

  /// Depth of the energy well, U(0) − U(δ_eq) = (2/3) N_c δ_eq = (8/3) N_c² / k_n.
  Scalar well_depth() const noexcept {
    return Scalar(2) / Scalar(3) * p_.adhesion * equilibrium_overlap();
  }

  /// Angular frequency of small oscillations about δ_eq for two particles of mass m each:
  /// ω = sqrt((k_n/2) / (m/2)) = sqrt(k_n / m).
  Scalar linearised_frequency(Scalar particle_mass) const noexcept {
    using std::sqrt;
    return sqrt(p_.stiffness / particle_mass);
  }

  /// Q = sqrt(k_n/m) / γ_n (main text); +∞ without damping.
  Scalar quality_factor(Scalar particle_mass) const noexcept {
    if (!(p_.damping > Scalar(0))) return std::numeric_limits<Scalar>::infinity();
    return linearised_frequency(particle_mass) / p_.damping;
  }

  /// The inverse of `quality_factor`: γ_n = sqrt(k_n/m) / Q for this stiffness.
  Scalar damping_for_quality_factor(Scalar quality_factor, Scalar particle_mass) const noexcept {
    return linearised_frequency(particle_mass) / quality_factor;
  }

  /// Restitution in the limit N_c → 0 (a linear spring–dashpot on m_eff = m/2), separation at
  /// δ = 0: exp(−π/sqrt(8Q² − 1)); 0 when overdamped (Q ≤ 1/(2√2)).
  Scalar restitution_without_adhesion(Scalar particle_mass) const noexcept {
    return detail::linear_restitution(p_.stiffness, particle_mass / Scalar(2), p_.damping);
  }

  /// Contact duration in the limit N_c → 0: π / sqrt(2 k_n/m − γ_n²/4); +∞ when overdamped.
  /// The impact velocity does not enter (linear law); it is accepted for a uniform interface.
  Scalar contact_time(Scalar particle_mass, Scalar /*impact_velocity*/ = Scalar(0)) const noexcept {
    return detail::linear_contact_time(p_.stiffness, particle_mass / Scalar(2), p_.damping);
  }

  /// Largest overlap of an undamped collision at impact speed v (exact for γ_n = 0, an upper
  /// bound otherwise): the root of ½ m_eff v² = U(δ) beyond the well, by Newton from above.
  Scalar max_overlap(Scalar particle_mass, Scalar impact_velocity) const noexcept {
    using std::sqrt;
    const Scalar kinetic = particle_mass * impact_velocity * impact_velocity / Scalar(4);
    const Scalar k = p_.stiffness;
    // g(s) = ½ k s⁴ − (4/3) r s³ − E, s = sqrt(δ), r = sqrt(N_c k_n); convex beyond its
    // minimum, start above. Newton on g/(4 k), with q = r/k = sqrt(N_c/k_n): no product of k_n
    // or r with a power of s that could overflow where δ_max itself is representable.
    const Scalar q = half_root_ / k;
    const Scalar e = kinetic / k;
    Scalar s = Scalar(8) / Scalar(3) * q + sqrt(sqrt(Scalar(2) * e));
    for (int it = 0; it < 100; ++it) {
      const Scalar g = s * s * s * (s / Scalar(8) - q / Scalar(3)) - e / Scalar(4);
      const Scalar dg = s * s * (s / Scalar(2) - q);
      if (!(dg > Scalar(0))) break;
      const Scalar step = g / dg;
      s -= step;
      if (!(std::fabs(step) > std::numeric_limits<Scalar>::epsilon() * s)) break;
    }
    return s * s;
  }

  /// Largest stiffness the law presents, dN_el/dδ ≤ k_n (reached as δ → ∞).
  Scalar max_stiffness() const noexcept { return p_.stiffness; }

  /// Explicit time step for velocity Verlet: dt = min(t_el/N, 0.1/γ_n), t_el = π sqrt(m_eff/k_n)
  /// (docs/models.md). The velocity does not enter (linear law).
  Scalar recommended_time_step(Scalar particle_mass,
                               Scalar /*characteristic_velocity*/ = Scalar(0)) const noexcept {
    return detail::explicit_time_step(p_.stiffness, particle_mass / Scalar(2), p_.damping,
                                      steps_per_half_period);
  }

 private:
  // N_el = 2 s (½ k_n s − r), s = sqrt(δ), r = sqrt(N_c k_n): the factors 2 and ½ are exact,
  // so this is bit for bit s (k_n s − 2 r) wherever 2 r is representable, and finite (≥ −N_c
  // to rounding) where it is not. Requires δ > 0 (or a lane masked by the caller).
  template <class V>
  COHESIVE_HD COHESIVE_INLINE V elastic_kernel(const V& overlap) const noexcept {
    using std::sqrt;
    const V s = sqrt(overlap);
    return V(2) * (s * ((V(p_.stiffness) * s) / V(2) - V(half_root_)));
  }
  // The dashpot m_eff γ_n δ̇ (main text), as (m_eff γ_n) δ̇.
  template <class V>
  COHESIVE_HD COHESIVE_INLINE V damping_kernel(const V& overlap_rate,
                                               const V& effective_mass) const noexcept {
    return effective_mass * V(p_.damping) * overlap_rate;
  }

  params p_;
  Scalar half_root_;  // r = sqrt(N_c) sqrt(k_n) = ½ sqrt(4 N_c k_n), always finite
};

}  // namespace cohesive
