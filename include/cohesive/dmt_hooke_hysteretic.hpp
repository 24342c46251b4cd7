// cohesive/dmt_hooke_hysteretic.hpp: the hysteretic Hookean-DMT normal law (SI 2, SI Eq. 2).
//
// Three lines in the (δ, N) plane, N > 0 repulsive (docs/conventions.md):
//   loading               N = k_n δ
//   unloading/reloading   N = k'_n (δ − δ_0),   k'_n > k_n
//   adhesive              N = k_n δ − N_c
// The elastic force is the unloading/reloading line clipped between the other two,
//   N_el = clamp(k'_n (δ − δ_0), k_n δ − N_c, k_n δ),
// and the history δ_0 moves only when a bound is active, so that the force stays continuous:
//   on the loading line   δ_0 = (1 − k_n/k'_n) δ            (δ is the new δ_max)
//   on the adhesive line  δ_0 = (1 − k_n/k'_n) δ + N_c/k'_n (δ is the new δ_min)
// which are SI 2's two δ_eq expressions (SI 2). Fresh contact: δ_0 = 0, on the loading
// line. At δ ≤ 0 the contact is lost: force 0, history erased. Viscous damping m_eff γ_n δ̇ on top.
//
// SI Eq. 2 as printed cannot be read literally: its middle case asks for
// −k_n δ > −k'_n (δ − δ_eq) > −k_n δ + N_c, which needs N_c < 0. The SI's own text (the path
// A…J, "unloading continues along CFG before reaching δ_min", its δ_eq and δ_min formulas)
// fixes the law as the clip above; this header implements that.
//
// Closed forms (derived in ../docs/models.md, checked in tests/):
//   unloading from δ_max meets the adhesive line at δ_min = δ_max − N_c/(k'_n − k_n) (SI 2);
//   reloading from δ_min meets the loading line at δ_min + N_c/(k'_n − k_n) (SI 2);
//   pull-off force after loading to δ_max: min((k'_n − k_n) δ_max, N_c) (SI 2, point C);
//   rest point on the adhesive line δ = N_c/k_n, separation work from it N_c²/(2 k_n);
//   Q = sqrt(k_n/m)/γ_n by analogy with the Hookean-JKR law (SI 7), m one particle's mass.
#pragma once

#include <cmath>
#include <limits>

#include "config.hpp"
#include "errors.hpp"
#include "material.hpp"
#include "math.hpp"
#include "normal_law.hpp"

namespace cohesive {

/// Which of the three lines of SI 2 the elastic force lies on.
enum class hysteretic_branch { loading, unloading, adhesive };

/// The hysteretic law's per-contact state on a value type V (the scalar, or lanes in the batch
/// drivers): δ_0, the overlap where the present unloading/reloading line crosses zero force.
/// `{}` is a fresh contact (δ_0 = 0).
template <class V>
struct hysteretic_history {
  V unloading_offset = V(0);
};

/// The history where a lane mask holds, {} elsewhere (detail::reset_where_not).
template <class Mask, class V>
COHESIVE_HD COHESIVE_INLINE hysteretic_history<V> keep_history(const Mask& on,
                                                              const hysteretic_history<V>& h) noexcept {
  return {keep(on, h.unloading_offset)};
}

template <class Scalar = double>
class dmt_hooke_hysteretic
    : public detail::scalar_kernels<dmt_hooke_hysteretic<Scalar>, Scalar, hysteretic_history<Scalar>> {
 public:
  using scalar_type = Scalar;

  struct params {
    Scalar loading_stiffness;     ///< k_n [force/length], > 0
    Scalar unloading_stiffness;   ///< k'_n [force/length], > k_n
    Scalar adhesion;              ///< N_c [force], >= 0
    Scalar damping = Scalar(0);   ///< γ_n [1/time], >= 0
  };
  using params_type = params;

  /// Per-contact state, owned by the caller (hysteretic_history): δ_0. `{}` is a fresh contact.
  using history_type = hysteretic_history<Scalar>;
  template <class V>
  using history_of = hysteretic_history<V>;

  static parameter_check check(const params& p) noexcept {
    return detail::first_violation(
        {detail::require_positive_finite("dmt_hooke_hysteretic", "loading_stiffness",
                                         p.loading_stiffness),
         detail::require_positive_finite("dmt_hooke_hysteretic", "unloading_stiffness",
                                         p.unloading_stiffness),
         detail::require(p.unloading_stiffness > p.loading_stiffness, "dmt_hooke_hysteretic",
                         "unloading_stiffness", p.unloading_stiffness,
                         "must exceed loading_stiffness (k'_n > k_n, SI 2)"),
         detail::require_nonnegative_finite("dmt_hooke_hysteretic", "adhesion", p.adhesion),
         detail::require_nonnegative_finite("dmt_hooke_hysteretic", "damping", p.damping)});
  }

  explicit dmt_hooke_hysteretic(const params& p) : dmt_hooke_hysteretic(p, detail::unchecked_t{}) {
    detail::throw_if_invalid(check(p));
  }
  /// Without validation (pair_law.hpp: parameters derived from validated material constants).
  COHESIVE_HD dmt_hooke_hysteretic(const params& p, detail::unchecked_t) noexcept : p_(p) {
    stiffness_gap_ = p.unloading_stiffness - p.loading_stiffness;
    offset_slope_ = stiffness_gap_ / p.unloading_stiffness;     // 1 − k_n/k'_n, no cancellation
    offset_shift_ = p.adhesion / p.unloading_stiffness;         // N_c / k'_n
  }
  dmt_hooke_hysteretic(Scalar loading_stiffness, Scalar unloading_stiffness, Scalar adhesion,
                       Scalar damping = Scalar(0))
      : dmt_hooke_hysteretic(params{loading_stiffness, unloading_stiffness, adhesion, damping}) {}

  /// γ_n = sqrt(k_n/m)/Q; Q = +∞ gives γ_n = 0. Throws invalid_parameter naming `quality_factor`
  /// when the derived γ_n is beyond the range of Scalar.
  static dmt_hooke_hysteretic from_quality_factor(Scalar loading_stiffness,
                                                  Scalar unloading_stiffness, Scalar adhesion,
                                                  Scalar quality_factor, Scalar particle_mass) {
    detail::throw_if_invalid(detail::first_violation(
        {detail::require_positive_finite("dmt_hooke_hysteretic", "loading_stiffness",
                                         loading_stiffness),
         detail::require_positive("dmt_hooke_hysteretic", "quality_factor", quality_factor),
         detail::require_positive_finite("dmt_hooke_hysteretic", "particle_mass",
                                         particle_mass)}));
    using std::sqrt;
    const Scalar damping = std::isinf(quality_factor)
                               ? Scalar(0)
                               : sqrt(loading_stiffness / particle_mass) / quality_factor;
    detail::throw_if_invalid(detail::require_derived_finite(
        "dmt_hooke_hysteretic", "quality_factor", quality_factor, damping,
        "gives a damping rate sqrt(k_n/m)/Q beyond the range of the type"));
    return dmt_hooke_hysteretic(loading_stiffness, unloading_stiffness, adhesion, damping);
  }

  /// Material constants from which each pair's law follows with its effective radius R*
  /// (pair_law.hpp): the DMT pull-off force N_c = 4πγR* (γ per surface, material.hpp).
  struct material {
    Scalar loading_stiffness;       ///< k_n [force/length], > 0
    Scalar unloading_stiffness;     ///< k'_n [force/length], > k_n
    surface_energy<Scalar> energy;  ///< γ of one surface (or w = 2γ, as constructed)
    Scalar damping = Scalar(0);     ///< γ_n [1/time], >= 0
  };
  static parameter_check check_material(const material& m) noexcept {
    return check(params{m.loading_stiffness, m.unloading_stiffness, Scalar(0), m.damping});
  }
  /// The law of a pair of effective radius R* (> 0, finite: not checked here).
  COHESIVE_HD static dmt_hooke_hysteretic at_radius(const material& m,
                                                    Scalar effective_radius) noexcept {
    return dmt_hooke_hysteretic(params{m.loading_stiffness, m.unloading_stiffness,
                                       dmt_pull_off_force(effective_radius, m.energy), m.damping},
                                detail::unchecked_t{});
  }

  /// The same law for one R*, validated (the name every law of this library shares).
  static dmt_hooke_hysteretic from_material(const material& m, Scalar effective_radius) {
    return from_surface_energy(m.loading_stiffness, m.unloading_stiffness, effective_radius,
                               m.energy, m.damping);
  }
  /// The same, from the fields: N_c = 4πγR*.
  static dmt_hooke_hysteretic from_surface_energy(Scalar loading_stiffness,
                                                  Scalar unloading_stiffness,
                                                  Scalar effective_radius,
                                                  surface_energy<Scalar> energy,
                                                  Scalar damping = Scalar(0)) {
    detail::throw_if_invalid(detail::require_positive_finite(
        "dmt_hooke_hysteretic", "effective_radius", effective_radius));
    return dmt_hooke_hysteretic(
        at_radius(material{loading_stiffness, unloading_stiffness, energy, damping},
                  effective_radius)
            .parameters());
  }

  // Kernels written once, on a value type V: the scalar here, detail::lanes<Scalar> in the
  // batch drivers (detail/lanes.hpp). The scalar overloads are the contract's signatures.

  /// Normal force, updating the branch history; δ ≤ 0 (or NaN) returns 0 and resets `h`.
  template <class V>
  COHESIVE_HD COHESIVE_INLINE V force(const V& overlap, const V& overlap_rate,
                                      const V& effective_mass, hysteretic_history<V>& h) const noexcept {
    return force_parts(overlap, overlap_rate, effective_mass, h).total;
  }

  /// The same force split into elastic and viscous parts, updating `h` likewise.
  template <class V>
  COHESIVE_HD COHESIVE_INLINE normal_force_parts<V> force_parts(
      const V& overlap, const V& overlap_rate, const V& effective_mass,
      hysteretic_history<V>& h) const noexcept {
    return detail::in_contact(
        overlap, h, [&] { return update(overlap, h); },
        [&] { return damping_kernel(overlap_rate, effective_mass); });
  }

  // The contract's scalar signatures (detail::scalar_kernels).
  using scalar_base =
      detail::scalar_kernels<dmt_hooke_hysteretic<Scalar>, Scalar, hysteretic_history<Scalar>>;
  using scalar_base::force;
  using scalar_base::force_parts;

  /// Power dissipated by the hysteresis at (δ, δ̇) with the history before the update: moving
  /// up the loading line locks min(N_c, (k'_n − k_n) δ) δ̇ away for good (the work W to
  /// separate grows by it; docs/models.md); no other motion dissipates.
  COHESIVE_HD Scalar hysteresis_power(Scalar overlap, Scalar overlap_rate,
                                      const history_type& h) const noexcept {
    if (!(overlap > Scalar(0)) || !(overlap_rate > Scalar(0))) return Scalar(0);
    if (branch(overlap, h) != hysteretic_branch::loading) return Scalar(0);
    return detail::min(p_.adhesion, stiffness_gap_ * overlap) * overlap_rate;
  }

  /// N_el = clamp(k'_n (δ − δ_0), k_n δ − N_c, k_n δ), without touching the history (the
  /// kernel's value bit for bit: the same line choice).
  COHESIVE_HD Scalar elastic_force(Scalar overlap, const history_type& h = {}) const noexcept {
    history_type copy = h;
    return detail::when(Scalar(0) < overlap, [&] { return update(overlap, copy); });
  }

  /// The line the elastic force lies on at δ with history h (before any update).
  COHESIVE_HD hysteretic_branch branch(Scalar overlap, const history_type& h) const noexcept {
    const line_choice c = choose_line(p_.loading_stiffness * overlap,
                                      p_.unloading_stiffness * (overlap - h.unloading_offset));
    return c.loading    ? hysteretic_branch::loading
           : c.adhesive ? hysteretic_branch::adhesive
                        : hysteretic_branch::unloading;
  }

  // ---- parameters ----------------------------------------------------------------------

  const params& parameters() const noexcept { return p_; }
  COHESIVE_HD Scalar loading_stiffness() const noexcept { return p_.loading_stiffness; }
  /// k_n, the loading stiffness: the Hookean stiffness that cundall_strack::matching scales
  /// (k_t = 2/7 k_n; the small oscillations about rest have k'_n instead: linearised_frequency).
  COHESIVE_HD Scalar stiffness() const noexcept { return p_.loading_stiffness; }
  COHESIVE_HD Scalar unloading_stiffness() const noexcept { return p_.unloading_stiffness; }
  COHESIVE_HD Scalar adhesion() const noexcept { return p_.adhesion; }
  COHESIVE_HD Scalar damping() const noexcept { return p_.damping; }

  // ---- closed-form analysis ------------------------------------------------------------

  /// Velocity-Verlet steps per elastic half period t_el in `recommended_time_step`: the smallest
  /// N for which restitution and critical velocity are within 1 percent in the study of
  /// docs/collision.md (benchmarks/timestep_study.cpp; the force jumps at touch and separation
  /// make the integrator first order in dt).
  static constexpr int steps_per_half_period = 100;

  /// δ_min = δ_max − N_c/(k'_n − k_n): where unloading from δ_max reaches the adhesive line
  /// (SI 2; negative when the contact breaks first, δ_max < N_c/(k'_n − k_n)).
  Scalar minimum_overlap(Scalar max_overlap) const noexcept {
    return max_overlap - p_.adhesion / stiffness_gap_;
  }

  /// δ_max = δ_min + N_c/(k'_n − k_n): where reloading from δ_min reaches the loading line (SI 2).
  Scalar reloading_overlap(Scalar min_overlap) const noexcept {
    return min_overlap + p_.adhesion / stiffness_gap_;
  }

  /// Zero-force overlap of the adhesive line, N_c / k_n: the rest point reached after deep
  /// loading (δ_max >= N_c k'_n / (k_n (k'_n − k_n))). The law has no unique equilibrium; see
  /// `equilibrium_overlap(max_overlap)`.
  Scalar equilibrium_overlap() const noexcept { return p_.adhesion / p_.loading_stiffness; }

  /// Zero-force overlap reached by unloading from δ_max: min((1 − k_n/k'_n) δ_max, N_c/k_n).
  Scalar equilibrium_overlap(Scalar max_overlap) const noexcept {
    return detail::min(offset_slope_ * max_overlap, equilibrium_overlap());
  }

  /// The largest tensile force over all histories, as a positive number: N_c.
  Scalar pull_off_force() const noexcept { return p_.adhesion; }

  /// Largest tension when unloading from δ_max: min((k'_n − k_n) δ_max, N_c) (SI 2).
  Scalar pull_off_force(Scalar max_overlap) const noexcept {
    return detail::min(stiffness_gap_ * detail::max(max_overlap, Scalar(0)), p_.adhesion);
  }

  /// The overlap at which the tension is largest: 0 (the limit δ → 0+).
  Scalar pull_off_overlap() const noexcept { return Scalar(0); }

  /// Work needed to pull the pair quasi-statically from δ to 0 along the branches the history
  /// prescribes: −∫_0^δ N_el ds, down the present unloading line to the adhesive line (at s_a),
  /// then down the adhesive line. Negative when the elastic energy stored exceeds the adhesion.
  Scalar separation_work(Scalar overlap, const history_type& h = {}) const noexcept {
    if (!(overlap > Scalar(0))) return Scalar(0);
    history_type at = h;
    (void)force(overlap, Scalar(0), Scalar(0), at);  // δ_0 as the kernel would leave it here
    const Scalar k = p_.loading_stiffness, kp = p_.unloading_stiffness, d0 = at.unloading_offset;
    const Scalar sa = detail::clamp((kp * d0 - p_.adhesion) / stiffness_gap_, Scalar(0), overlap);
    const Scalar released = kp * (overlap - sa) * ((overlap + sa) / Scalar(2) - d0) +
                            sa * (k * sa / Scalar(2) - p_.adhesion);
    return -released;
  }

  /// Work to separate a pair resting at N_c/k_n on the adhesive line: N_c² / (2 k_n).
  Scalar well_depth() const noexcept {
    return p_.adhesion * p_.adhesion / (Scalar(2) * p_.loading_stiffness);
  }

  /// Small oscillations of a pair at rest: a damped pair comes to rest on an unloading/reloading
  /// line, where the law is linear with slope k'_n: ω = sqrt(k'_n/m_eff) = sqrt(2 k'_n / m).
  Scalar linearised_frequency(Scalar particle_mass) const noexcept {
    using std::sqrt;
    return sqrt(Scalar(2) * p_.unloading_stiffness / particle_mass);
  }

  /// Q = sqrt(k_n/m)/γ_n (SI 7's convention, by analogy with the Hookean-JKR law); +∞ undamped.
  Scalar quality_factor(Scalar particle_mass) const noexcept {
    if (!(p_.damping > Scalar(0))) return std::numeric_limits<Scalar>::infinity();
    using std::sqrt;
    return sqrt(p_.loading_stiffness / particle_mass) / p_.damping;
  }

  /// The inverse of `quality_factor`: γ_n = sqrt(k_n/m)/Q.
  Scalar damping_for_quality_factor(Scalar quality_factor, Scalar particle_mass) const noexcept {
    using std::sqrt;
    return sqrt(p_.loading_stiffness / particle_mass) / quality_factor;
  }

  /// Restitution for N_c → 0, where the law is the loading line alone (purely elastic) plus the
  /// dashpot: exp(−π/sqrt(8Q² − 1)); 0 when overdamped.
  Scalar restitution_without_adhesion(Scalar particle_mass) const noexcept {
    return detail::linear_restitution(p_.loading_stiffness, particle_mass / Scalar(2), p_.damping);
  }

  /// Contact duration for N_c → 0: π / sqrt(2 k_n/m − γ_n²/4); +∞ when overdamped.
  Scalar contact_time(Scalar particle_mass, Scalar /*impact_velocity*/ = Scalar(0)) const noexcept {
    return detail::linear_contact_time(p_.loading_stiffness, particle_mass / Scalar(2), p_.damping);
  }

  /// Largest overlap of an undamped collision at speed v: v sqrt(m_eff/k_n) (the loading line
  /// carries no adhesion).
  Scalar max_overlap(Scalar particle_mass, Scalar impact_velocity) const noexcept {
    using std::sqrt;
    return impact_velocity * sqrt(particle_mass / (Scalar(2) * p_.loading_stiffness));
  }

  /// Largest stiffness the law presents: k'_n.
  Scalar max_stiffness() const noexcept { return p_.unloading_stiffness; }

  /// Explicit time step: dt = min(t_el/N, 0.1/γ_n), t_el = π sqrt(m_eff/k'_n) (docs/models.md).
  Scalar recommended_time_step(Scalar particle_mass,
                               Scalar /*characteristic_velocity*/ = Scalar(0)) const noexcept {
    return detail::explicit_time_step(p_.unloading_stiffness, particle_mass / Scalar(2),
                                      p_.damping,
                                      steps_per_half_period);
  }

 private:
  // Elastic force on the clipped line, moving δ_0 only where a bound is active (SI 2's two δ_eq
  // expressions). The line is chosen by comparing forces, once, and the force, the history and
  // branch() all follow that choice:
  //   k'_n (δ − δ_0) ≥ k_n δ        → loading line,  δ_0 ← (1 − k_n/k'_n) δ
  //   k'_n (δ − δ_0) ≤ k_n δ − N_c  → adhesive line, δ_0 ← (1 − k_n/k'_n) δ + N_c/k'_n
  //   otherwise                      → unloading line, δ_0 unchanged
  // so N_el is clamp(k'_n (δ − δ_0), k_n δ − N_c, k_n δ) exactly, always inside the band, and
  // δ_0 never moves on the unloading line.
  //
  // Choosing on δ_0 instead, δ_0 ← clamp(δ_0, (1 − k_n/k'_n) δ, …), is the same in exact
  // arithmetic, but at a rounding tie it moves δ_0 on the unloading line or puts N_el an ulp
  // outside the band.
  //
  // The scalar code branches: a contact stays on one line for many steps, so the branches are
  // predicted. Lanes choose their lines independently, with selects. Both give the same force
  // and δ_0 (tests/unit/test_dmt_hooke_hysteretic.cpp). Requires δ > 0; a NaN δ_0 fails both
  // comparisons, stays NaN and gives a NaN force.
  struct line_choice {
    bool loading, adhesive;
  };
  COHESIVE_HD line_choice choose_line(Scalar loading, Scalar unloading) const noexcept {
    const bool on_loading = unloading >= loading;
    return {on_loading, !on_loading && unloading <= loading - p_.adhesion};
  }
  template <class V>
  COHESIVE_HD COHESIVE_INLINE V update(const V& overlap, hysteretic_history<V>& h) const noexcept {
    const V loading = V(p_.loading_stiffness) * overlap;  // k_n δ
    const V adhesive = loading - V(p_.adhesion);          // k_n δ − N_c
    const V unloading = V(p_.unloading_stiffness) * (overlap - h.unloading_offset);
    const auto on_line = [&] { return V(offset_slope_) * overlap; };  // δ_0 of the line through k_n δ
    if constexpr (detail::is_lanes<V>::value) {
      const V line = on_line();
      const auto on_loading = loading <= unloading;
      const auto on_adhesive = !on_loading && unloading <= adhesive;
      h.unloading_offset = select(on_loading, line,
                                  select(on_adhesive, line + V(offset_shift_), h.unloading_offset));
      return min(max(unloading, adhesive), loading);
    } else {
      if (unloading >= loading) {
        h.unloading_offset = on_line();
        return loading;
      }
      if (unloading <= adhesive) {
        h.unloading_offset = on_line() + offset_shift_;
        return adhesive;
      }
      return unloading;
    }
  }
  // The dashpot m_eff γ_n δ̇ (SI 2), as (m_eff γ_n) δ̇.
  template <class V>
  COHESIVE_HD COHESIVE_INLINE V damping_kernel(const V& overlap_rate,
                                               const V& effective_mass) const noexcept {
    return effective_mass * V(p_.damping) * overlap_rate;
  }

  params p_;
  Scalar stiffness_gap_;  // k'_n − k_n
  Scalar offset_slope_;   // 1 − k_n/k'_n
  Scalar offset_shift_;   // N_c / k'_n
};

}  // namespace cohesive
