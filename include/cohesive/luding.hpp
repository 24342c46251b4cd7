// cohesive/luding.hpp: Luding's elasto-plastic adhesive normal law (S. Luding, "Cohesive,
// frictional powders: contact models for tension", Granular Matter 10 (2008) 235), as LIGGGHTS
// `model luding` / `hooke/hysteresis` and MercuryDPM's LinearPlasticViscoelastic species.
//
// Three lines in the (δ, N) plane, N > 0 repulsive (docs/conventions.md), with δ_max the
// largest overlap of the contact so far, capped at the plastic limit δ*:
//   loading (plastic)     N = k_1 δ                                  (Luding 2008, Eq. 2)
//   unloading/reloading   N = k_2 (δ − δ_0),  δ_0 = (1 − k_1/k_2) δ_max  (Eq. 2)
//   adhesive              N = −k_c δ   (a line through the origin)   (Eq. 2)
// The unloading stiffness grows with the plastic deformation up to k̂_2 at δ*:
//   k_2(δ_max) = k_1 + (k̂_2 − k_1) δ_max/δ*   for δ_max < δ*,  k̂_2 beyond  (Eq. 3)
//   δ*         = k̂_2/(k̂_2 − k_1) φ_f 2R*                                   (Eq. 3)
// so that the plastic overlap at the limit is δ_0(δ*) = φ_f 2R*. Beyond δ* the contact is
// elastic: loading and unloading follow the one line N = k̂_2 (δ − φ_f 2R*), which continues
// the loading line at δ* (k̂_2 (δ* − φ_f 2R*) = k_1 δ*).
//
// In one expression (the kernel's), with x = min(δ*, max(δ_max, δ)) the new δ_max and
// k_2(x) − k_1 = G x, G = (k̂_2 − k_1)/δ*:
//   N_el = max(k_1 δ − G x (x − δ), −k_c δ)
// (= k_1 δ on loading, x = δ; = k_2 (δ − δ_0) below δ_max; = k̂_2 (δ − φ_f 2R*) beyond δ*).
// On the adhesive line the history moves so that the unloading line passes through the
// present point, k_2(δ_max) δ − (k_2(δ_max) − k_1) δ_max = −k_c δ. Two ways (`luding_update`):
//   first_order  δ_max ← (k_2 + k_c)/(k_2 − k_1) δ with k_2 = k_2(δ_max before the step)
//                (LIGGGHTS `luding`, MercuryDPM);
//   exact        the root of G δ_max² − G δ δ_max − (k_1 + k_c) δ = 0, i.e.
//                δ_max = ½ [δ + sqrt(δ² + 4 (k_1 + k_c) δ δ*/(k̂_2 − k_1))]
//                (LIGGGHTS `hooke/hysteresis`; always below δ* on the adhesive line).
// The default is `exact`: the elastic force is then a function of (δ, δ_max) alone, whatever
// steps the host takes; `first_order` leaves δ_max too small by O(Δδ) per step on the adhesive
// line (k_2 is taken at the old, larger δ_max), so the state lands above the adhesive line and
// reloading starts on a softer line than the one through the present point. Both agree as the
// steps shrink (the error falls as 1/N over N steps), so a collision in continuous time is the
// same for both; collide commits the history after each accepted step, so with first_order its
// results depend on those steps (0.3034 against 0.2995 for a restitution, docs/models.md).
// For k̂_2 = 5 k_1, k_c = k_1/2, one step from the adhesive point of δ_max = δ*/2 down to half
// its overlap leaves δ_max 20.3% low (0.25 δ* against 0.3137 δ*), and the force evaluated
// again at the same overlap is +½ k_c δ (repulsive) instead of −k_c δ
// (tests/unit/test_luding.cpp).
//
// History: δ_max, reset at δ ≤ 0 (or NaN): a contact that ends always starts the next one on
// the loading line (some hosts clear it only at a neighbour-list rebuild, so that a new contact
// may start on the old unloading line, even in tension at touch: not here).
//
// Closed forms (checked in tests/unit/test_luding.cpp, derived in docs/models.md):
//   unloading from δ_max meets −k_c δ at δ_a = (k_2 − k_1) δ_max/(k_2 + k_c);
//   pull-off after loading to δ_max: k_c δ_a; the largest, at δ*: N_c = k_c k̂_2 φ_f 2R*/(k̂_2 + k_c);
//   loop energy of a cycle to δ_max and back to 0: ½ (k_1 + k_c)(k_2 − k_1) δ_max²/(k_2 + k_c)
//   (the triangle between the three lines);
//   undamped rebound energy ½ m_eff v² − that, δ_max = v sqrt(m_eff/k_1) (up to δ*): a pair
//   sticks where k_c (k_2 − k_1)² > k_1² (k_2 + k_c), a window of impact speeds (derived in
//   docs/models.md from the two closed forms above).
//
// Conventions and traps:
//   - R* = R_i R_j/(R_i + R_j) is the effective radius; Luding's a_12 = 2 a_1 a_2/(a_1 + a_2)
//     is 2R* (R for equal spheres): δ* = k̂_2/(k̂_2 − k_1) φ_f 2R*. Passing the harmonic mean
//     2R* as R* doubles δ* and every length of the law.
//   - k_c is a stiffness [force/length]; the law has no surface energy: its pull-off depends
//     on the history and is largest, N_c = adhesion(), after loading to δ*.
//   - `damping` is a rate: the viscous force is m_eff γ_n δ̇ (m_eff = m/2 for two equal
//     particles of mass m; collide and critical_velocity take m). The bounds k_1 δ and −k_c δ
//     apply to the elastic force; the dashpot comes on top.
//   - LIGGGHTS (porting a scene): its `UnloadingStiffness` is the ratio k̂_2/k_1, not a
//     stiffness; its damping coefficient from the restitution e uses k_1,
//     γ_n = 2 |ln e| sqrt(k_1/m_eff)/sqrt(π² + ln² e) here (damping_for_restitution); it adds a
//     constant `pullOffForce` f_0 to N (set k_c and f_0 apart: this law has no f_0).
//
// The paper's hysteretic Hookean-DMT law (dmt_hooke_hysteretic.hpp) is the member of the family
// with k_2 = k'_n constant (Luding's law for δ_max ≥ δ*, or k_2 fixed as MercuryDPM's
// "constant unloading stiffness" option): k_n ↔ k_1, k'_n ↔ k̂_2, δ_0 the same. It differs
// in the adhesive line: k_n δ − N_c (parallel to the loading line, a fixed pull-off N_c
// reached after loading to N_c/(k'_n − k_n)) against −k_c δ (through the origin: the tension
// vanishes at touch and the pull-off grows with δ_max, up to adhesion()).
//
// Kernels (noexcept, no allocation, COHESIVE_HD) are written once on a value type V (the
// scalar, or detail::lanes): scalar code branches on the adhesive line, lanes select; both give
// the same bits. Out of domain: δ NaN or ≤ 0 gives 0 and resets the history; δ = +inf gives
// +inf; a NaN history gives NaN; the dashpot is the plain product m_eff γ_n δ̇ (NaN from
// 0 × inf with an infinite rate or mass).
#pragma once

#include <cmath>
#include <limits>

#include "config.hpp"
#include "errors.hpp"
#include "math.hpp"
#include "normal_law.hpp"

namespace cohesive {

/// How Luding's law moves δ_max on the adhesive line (luding.hpp).
enum class luding_update {
  exact,        ///< the root that accounts for k_2(δ_max): a state function (the default)
  first_order,  ///< δ_max ← (k_2 + k_c)/(k_2 − k_1) δ with the previous k_2 (LIGGGHTS `luding`)
};

/// Luding's per-contact state on a value type V: δ_max, the largest overlap so far (capped at
/// δ*; lowered on the adhesive line). `{}` is a fresh contact.
template <class V>
struct luding_history {
  V max_overlap = V(0);
};

/// The history where a lane mask holds, {} elsewhere (detail::reset_where_not).
template <class Mask, class V>
COHESIVE_HD COHESIVE_INLINE luding_history<V> keep_history(const Mask& on,
                                                          const luding_history<V>& h) noexcept {
  return {keep(on, h.max_overlap)};
}

template <class Scalar = double>
class luding : public detail::scalar_kernels<luding<Scalar>, Scalar, luding_history<Scalar>> {
 public:
  using scalar_type = Scalar;

  struct params {
    Scalar loading_stiffness;    ///< k_1 [force/length], > 0
    Scalar unloading_stiffness;  ///< k̂_2 [force/length], > k_1: the unloading stiffness at δ*
    Scalar adhesive_stiffness;   ///< k_c [force/length], >= 0
    Scalar plastic_depth;        ///< φ_f [-], > 0: plastic overlap at the limit over 2R*
    Scalar effective_radius;     ///< R* [length], > 0 (R/2 for two spheres of radius R)
    Scalar damping = Scalar(0);  ///< γ_n [1/time], >= 0: viscous force m_eff γ_n δ̇
    luding_update update = luding_update::exact;
  };
  using params_type = params;

  /// Per-contact state, owned by the caller: δ_max. `{}` is a fresh contact.
  using history_type = luding_history<Scalar>;
  template <class V>
  using history_of = luding_history<V>;

  static parameter_check check(const params& p) noexcept {
    const derived d = derive(p);
    return detail::first_violation(
        {detail::require_positive_finite("luding", "loading_stiffness", p.loading_stiffness),
         detail::require_positive_finite("luding", "unloading_stiffness", p.unloading_stiffness),
         detail::require(p.unloading_stiffness > p.loading_stiffness, "luding",
                         "unloading_stiffness", p.unloading_stiffness,
                         "must exceed loading_stiffness (k̂_2 > k_1, Luding 2008 Eq. 3)"),
         detail::require_nonnegative_finite("luding", "adhesive_stiffness", p.adhesive_stiffness),
         detail::require_positive_finite("luding", "plastic_depth", p.plastic_depth),
         detail::require_positive_finite("luding", "effective_radius", p.effective_radius),
         detail::require_nonnegative_finite("luding", "damping", p.damping),
         detail::require(p.update == luding_update::exact || p.update == luding_update::first_order,
                         "luding", "update", static_cast<int>(p.update),
                         "must be exact or first_order"),
         detail::require(std::isfinite(d.plastic) && d.plastic > Scalar(0), "luding",
                         "plastic_depth", p.plastic_depth,
                         "gives a plastic overlap φ_f 2R* beyond the range of the type"),
         detail::require(std::isfinite(d.limit) && d.limit > Scalar(0) &&
                             std::isfinite(d.growth) &&
                             d.growth >= std::numeric_limits<Scalar>::min() &&
                             std::isfinite(d.root_shift),
                         "luding", "plastic_depth", p.plastic_depth,
                         "gives a plastic limit δ* = k̂_2/(k̂_2 − k_1) φ_f 2R*, or the slope "
                         "(k̂_2 − k_1)/δ* of k_2, beyond the (normal) range of the type"),
         detail::require(std::isfinite(d.growth * d.limit), "luding", "unloading_stiffness",
                         p.unloading_stiffness,
                         "gives k̂_2 − k_1, formed as ((k̂_2 − k_1)/δ*) δ*, beyond the range "
                         "of the type")});
  }

  explicit luding(const params& p) : luding(p, detail::unchecked_t{}) {
    detail::throw_if_invalid(check(p));
  }
  /// Without validation (parameters derived from validated material constants).
  COHESIVE_HD luding(const params& p, detail::unchecked_t) noexcept : p_(p), d_(derive(p)) {}
  luding(Scalar loading_stiffness, Scalar unloading_stiffness, Scalar adhesive_stiffness,
         Scalar plastic_depth, Scalar effective_radius, Scalar damping = Scalar(0),
         luding_update update = luding_update::exact)
      : luding(params{loading_stiffness, unloading_stiffness, adhesive_stiffness, plastic_depth,
                      effective_radius, damping, update}) {}

  /// Material constants from which each pair's law follows with its effective radius R*
  /// (pair_law.hpp): only δ* depends on R*.
  struct material {
    Scalar loading_stiffness;    ///< k_1
    Scalar unloading_stiffness;  ///< k̂_2
    Scalar adhesive_stiffness;   ///< k_c
    Scalar plastic_depth;        ///< φ_f
    Scalar damping = Scalar(0);  ///< γ_n
    luding_update update = luding_update::exact;
  };
  static parameter_check check_material(const material& m) noexcept {
    return check(params{m.loading_stiffness, m.unloading_stiffness, m.adhesive_stiffness,
                        m.plastic_depth, Scalar(1), m.damping, m.update});
  }
  /// The law of a pair of effective radius R* (> 0, finite: not checked here).
  COHESIVE_HD static luding at_radius(const material& m, Scalar effective_radius) noexcept {
    return luding(params{m.loading_stiffness, m.unloading_stiffness, m.adhesive_stiffness,
                         m.plastic_depth, effective_radius, m.damping, m.update},
                  detail::unchecked_t{});
  }
  /// The same law for one R*, validated.
  static luding from_material(const material& m, Scalar effective_radius) {
    return luding(params{m.loading_stiffness, m.unloading_stiffness, m.adhesive_stiffness,
                         m.plastic_depth, effective_radius, m.damping, m.update});
  }

  // ---- kernels, written once on a value type V -------------------------------------------

  /// Normal force N_el + m_eff γ_n δ̇, updating δ_max; δ ≤ 0 (or NaN) returns 0 and resets h.
  template <class V>
  COHESIVE_HD COHESIVE_INLINE V force(const V& overlap, const V& overlap_rate,
                                      const V& effective_mass, luding_history<V>& h) const noexcept {
    return force_parts(overlap, overlap_rate, effective_mass, h).total;
  }

  /// The same force split into elastic and viscous parts, updating h likewise.
  template <class V>
  COHESIVE_HD COHESIVE_INLINE normal_force_parts<V> force_parts(
      const V& overlap, const V& overlap_rate, const V& effective_mass,
      luding_history<V>& h) const noexcept {
    return detail::in_contact(
        overlap, h, [&] { return update(overlap, h); },
        [&] { return damping_kernel(overlap_rate, effective_mass); });
  }

  using scalar_base = detail::scalar_kernels<luding<Scalar>, Scalar, luding_history<Scalar>>;
  using scalar_base::force;
  using scalar_base::force_parts;

  /// N_el(δ, h) without touching h (the kernel's value bit for bit); 0 at δ ≤ 0.
  COHESIVE_HD Scalar elastic_force(Scalar overlap, const history_type& h = {}) const noexcept {
    history_type copy = h;
    return detail::when(Scalar(0) < overlap, [&] { return update(overlap, copy); });
  }

  /// δ_max as the kernel leaves it after an evaluation at δ with history h (0 at δ ≤ 0).
  COHESIVE_HD Scalar max_overlap_after(Scalar overlap, const history_type& h) const noexcept {
    history_type copy = h;
    (void)force(overlap, Scalar(0), Scalar(0), copy);
    return copy.max_overlap;
  }

  /// Power the plastic hysteresis dissipates at (δ, δ̇), history before the update: on the
  /// loading line below δ* it is dL/dδ_max · δ̇ with L(δ_max) the loop energy (loop_energy);
  /// the unloading, reloading and adhesive lines (exact update) and the elastic line beyond δ*
  /// conserve E = ½ m_eff δ̇² − W (docs/models.md).
  Scalar hysteresis_power(Scalar overlap, Scalar overlap_rate,
                          const history_type& h) const noexcept {
    if (!(overlap > Scalar(0)) || !(overlap_rate > Scalar(0))) return Scalar(0);
    if (!(overlap >= h.max_overlap) || !(overlap < d_.limit)) return Scalar(0);
    // L = ½ a G x³/(a + G x), a = k_1 + k_c: dL/dx = ½ a G x² (3a + 2 G x)/(a + G x)².
    const Scalar a = d_.k1_plus_kc, gx = d_.growth * overlap;
    const Scalar s = a + gx;
    return a * gx * overlap * (Scalar(3) * a + Scalar(2) * gx) / (Scalar(2) * s * s) * overlap_rate;
  }

  // ---- parameters ------------------------------------------------------------------------

  const params& parameters() const noexcept { return p_; }
  COHESIVE_HD Scalar loading_stiffness() const noexcept { return p_.loading_stiffness; }
  /// k_1, the stiffness that cundall_strack::matching scales (k_t = 2/7 k_1).
  COHESIVE_HD Scalar stiffness() const noexcept { return p_.loading_stiffness; }
  COHESIVE_HD Scalar adhesive_stiffness() const noexcept { return p_.adhesive_stiffness; }
  COHESIVE_HD Scalar damping() const noexcept { return p_.damping; }
  COHESIVE_HD luding_update update_rule() const noexcept { return p_.update; }

  // ---- closed-form analysis --------------------------------------------------------------

  /// Velocity-Verlet steps per elastic half period in `recommended_time_step`, as for the other
  /// piecewise-linear laws (the kinks at touch, δ_max and δ_a make the integrator first order).
  static constexpr int steps_per_half_period = 100;

  /// δ* = k̂_2/(k̂_2 − k_1) φ_f 2R*: the plastic limit, where k_2 reaches k̂_2 (Eq. 3).
  COHESIVE_HD Scalar plastic_limit() const noexcept { return d_.limit; }

  /// k_2(δ_max) = k_1 + (k̂_2 − k_1) min(δ_max, δ*)/δ* (Eq. 3); k_1 for δ_max ≤ 0.
  COHESIVE_HD Scalar unloading_stiffness(Scalar max_overlap) const noexcept {
    return p_.loading_stiffness + d_.growth * clamp_max(max_overlap);
  }
  /// k̂_2, the largest unloading stiffness.
  COHESIVE_HD Scalar unloading_stiffness() const noexcept { return p_.unloading_stiffness; }

  /// δ_0 = (1 − k_1/k_2) δ_max, where the unloading line from δ_max crosses zero force; φ_f 2R*
  /// for δ_max ≥ δ*.
  COHESIVE_HD Scalar plastic_overlap(Scalar max_overlap) const noexcept {
    const Scalar x = clamp_max(max_overlap);
    const Scalar g = d_.growth * x;
    return g * x / (p_.loading_stiffness + g);
  }

  /// The zero-force overlap after unloading from δ_max: δ_0(δ_max).
  Scalar equilibrium_overlap(Scalar max_overlap) const noexcept {
    return plastic_overlap(max_overlap);
  }
  /// The rest point after deep loading (δ_max ≥ δ*): φ_f 2R*.
  Scalar equilibrium_overlap() const noexcept { return d_.plastic; }

  /// δ_a = (k_2 − k_1) δ_max/(k_2 + k_c): where unloading from δ_max meets −k_c δ (δ_0 when
  /// k_c = 0).
  Scalar adhesive_overlap(Scalar max_overlap) const noexcept {
    const Scalar x = clamp_max(max_overlap);
    const Scalar g = d_.growth * x;
    return g * x / (d_.k1_plus_kc + g);
  }

  /// Largest tension after loading to δ_max, as a positive number: k_c δ_a(δ_max).
  Scalar pull_off_force(Scalar max_overlap) const noexcept {
    return p_.adhesive_stiffness * adhesive_overlap(max_overlap);
  }
  /// The largest tension over all histories: k_c k̂_2 φ_f 2R*/(k̂_2 + k_c), after loading to δ*.
  Scalar pull_off_force() const noexcept { return adhesion(); }
  /// Where that tension is reached: δ_a(δ*) = k̂_2 φ_f 2R*/(k̂_2 + k_c).
  Scalar pull_off_overlap() const noexcept { return adhesive_overlap(d_.limit); }

  /// N_c, the largest pull-off of the law (pull_off_force at δ*): what collide,
  /// critical_velocity and the Coulomb limits (coulomb.hpp) take as the adhesion; 0 for k_c = 0.
  COHESIVE_HD Scalar adhesion() const noexcept { return d_.adhesion; }

  /// The length unit of the collision analysis: δ*, the overlap where the law turns from
  /// plastic to elastic; every landmark (δ_0, δ_a, the sticking window) scales with it.
  Scalar natural_length() const noexcept { return d_.limit; }

  /// Energy dissipated by a quasi-static cycle from a fresh contact to δ_max and back to 0 (the
  /// triangle between the loading, unloading and adhesive lines):
  /// ½ (k_1 + k_c)(k_2 − k_1) δ_max²/(k_2 + k_c), δ_max capped at δ*.
  Scalar loop_energy(Scalar max_overlap) const noexcept {
    const Scalar x = clamp_max(max_overlap);
    const Scalar g = d_.growth * x;
    return d_.k1_plus_kc * g * x * x / (Scalar(2) * (d_.k1_plus_kc + g));
  }

  /// Work needed to pull the pair quasi-statically from δ to 0 along the branches h
  /// prescribes (−∫_0^δ N_el ds): down the present unloading line to its adhesive point s_a,
  /// then down −k_c s (δ_max then follows, the force does not change). Negative when the
  /// stored elastic energy exceeds the adhesion.
  Scalar separation_work(Scalar overlap, const history_type& h = {}) const noexcept {
    if (!(overlap > Scalar(0))) return Scalar(0);
    const Scalar x = max_overlap_after(overlap, h);
    const Scalar g = d_.growth * x, k2 = p_.loading_stiffness + g;
    const Scalar sa = detail::clamp(g * x / (d_.k1_plus_kc + g), Scalar(0), overlap);
    const Scalar released = (overlap - sa) * (k2 * (overlap + sa) / Scalar(2) - g * x) -
                            p_.adhesive_stiffness * sa * sa / Scalar(2);
    return -released;
  }

  /// Work to separate a pair resting at φ_f 2R* after deep loading: ½ k_c δ_a(δ*) φ_f 2R*.
  Scalar well_depth() const noexcept {
    return p_.adhesive_stiffness * pull_off_overlap() * d_.plastic / Scalar(2);
  }

  /// Largest overlap of an undamped collision at relative speed v (m one particle's mass):
  /// v sqrt(m_eff/k_1) up to δ*, beyond it on the elastic line k̂_2.
  Scalar max_overlap(Scalar particle_mass, Scalar impact_velocity) const noexcept {
    using std::sqrt;
    const Scalar me = particle_mass / Scalar(2), k1 = p_.loading_stiffness;
    const Scalar plastic = impact_velocity * sqrt(me / k1);
    if (!(plastic > d_.limit)) return plastic;
    // ½ k_1 δ*² + k_1 δ* u + ½ k̂_2 u² = ½ m_eff v², u = δ_max − δ*.
    const Scalar f = k1 * d_.limit;
    const Scalar excess = me * impact_velocity * impact_velocity - f * d_.limit;  // 2 × energy
    const Scalar u = excess / (f + sqrt(f * f + p_.unloading_stiffness * excess));
    return d_.limit + u;
  }

  /// Small oscillations about a rest point after deep loading, on the elastic line k̂_2:
  /// ω = sqrt(k̂_2/m_eff) = sqrt(2 k̂_2/m).
  Scalar linearised_frequency(Scalar particle_mass) const noexcept {
    using std::sqrt;
    return sqrt(Scalar(2) * p_.unloading_stiffness / particle_mass);
  }

  /// The damping rate of a linear k_1 spring-dashpot with restitution e (LIGGGHTS's rule):
  /// γ_n = 2 |ln e| sqrt(k_1/m_eff)/sqrt(π² + ln² e), m_eff = m/2; 0 for e = 1. The plastic
  /// loop adds its own loss: the law's restitution is below e.
  Scalar damping_for_restitution(Scalar restitution, Scalar particle_mass) const noexcept {
    using std::log;
    using std::sqrt;
    const Scalar l = log(restitution);
    const Scalar rate = sqrt(Scalar(2) * p_.loading_stiffness / particle_mass);
    return Scalar(2) * (-l) * rate / sqrt(detail::pi<Scalar>() * detail::pi<Scalar>() + l * l);
  }

  /// Largest stiffness the law presents: k̂_2.
  Scalar max_stiffness() const noexcept { return p_.unloading_stiffness; }

  /// Explicit time step: dt = min(t_el/N, 0.1/γ_n), t_el = π sqrt(m_eff/k̂_2).
  Scalar recommended_time_step(Scalar particle_mass,
                               Scalar /*characteristic_velocity*/ = Scalar(0)) const noexcept {
    return detail::explicit_time_step(p_.unloading_stiffness, particle_mass / Scalar(2),
                                      p_.damping, steps_per_half_period);
  }

 private:
  struct derived {
    Scalar plastic;     // φ_f 2R*
    Scalar limit;       // δ*
    Scalar growth;      // G = (k̂_2 − k_1)/δ*
    Scalar k1_plus_kc;  // k_1 + k_c
    Scalar root_shift;  // 4 (k_1 + k_c) δ*/(k̂_2 − k_1)
    Scalar adhesion;    // k_c (k̂_2 − k_1) δ*/(k̂_2 + k_c)
  };
  COHESIVE_HD static derived derive(const params& p) noexcept {
    derived d{};
    const Scalar gap = p.unloading_stiffness - p.loading_stiffness;
    d.plastic = p.plastic_depth * (Scalar(2) * p.effective_radius);
    d.limit = p.unloading_stiffness / gap * d.plastic;
    d.growth = gap / d.limit;
    d.k1_plus_kc = p.loading_stiffness + p.adhesive_stiffness;
    d.root_shift = Scalar(4) * (d.k1_plus_kc / gap) * d.limit;
    const Scalar g = d.growth * d.limit;  // k̂_2 − k_1, as the kernel forms k_2(δ*) − k_1
    d.adhesion = p.adhesive_stiffness * (g * d.limit / (d.k1_plus_kc + g));  // k_c δ_a(δ*)
    return d;
  }

  COHESIVE_HD Scalar clamp_max(Scalar max_overlap) const noexcept {
    return detail::min(detail::max(max_overlap, Scalar(0)), d_.limit);
  }

  // The elastic force and the new δ_max (δ > 0). x = min(δ*, max(δ_max, δ)); the line
  // k_1 δ − G x (x − δ) is k_1 δ exactly on loading (x = δ); below −k_c δ the adhesive line
  // holds and δ_max moves down (never up) to the update's value. Scalar code branches (a contact
  // stays on a line for many steps); lanes select, computing the adhesive δ_max only when some
  // lane needs it. The same operations in the same order: the same bits.
  template <class V>
  COHESIVE_HD COHESIVE_INLINE V update(const V& overlap, luding_history<V>& h) const noexcept {
    using detail::max;
    using detail::min;
    const V x = min(max(h.max_overlap, overlap), V(d_.limit));
    const V g = V(d_.growth) * x;  // k_2(x) − k_1
    const V line = V(p_.loading_stiffness) * overlap - g * (x - overlap);
    const V adhesive = -(V(p_.adhesive_stiffness) * overlap);
    const auto pulled = line < adhesive;
    if constexpr (detail::is_lanes<V>::value) {
      V moved = x;
      if (any(pulled)) moved = min(adhesive_max_overlap(overlap, g), x);
      h.max_overlap = select(pulled, moved, x);
      return select(pulled, adhesive, line);
    } else {
      if (pulled) {
        h.max_overlap = min(adhesive_max_overlap(overlap, g), x);
        return adhesive;
      }
      h.max_overlap = x;
      return line;
    }
  }

  // δ_max on the adhesive line at δ, g = k_2 − k_1 at the δ_max before the step:
  //   exact        ½ [δ + sqrt(δ) sqrt(δ + 4 (k_1 + k_c) δ*/(k̂_2 − k_1))]   (two roots: no
  //                under- or overflow of δ δ*)
  //   first_order  (k_1 + k_c + g)/g δ = (k_2 + k_c)/(k_2 − k_1) δ
  template <class V>
  COHESIVE_HD COHESIVE_INLINE V adhesive_max_overlap(const V& overlap, const V& g) const noexcept {
    using std::sqrt;
    if (p_.update == luding_update::first_order) return (V(d_.k1_plus_kc) + g) / g * overlap;
    return (overlap + sqrt(overlap) * sqrt(overlap + V(d_.root_shift))) * V(Scalar(1) / Scalar(2));
  }

  // The dashpot m_eff γ_n δ̇, as (m_eff γ_n) δ̇.
  template <class V>
  COHESIVE_HD COHESIVE_INLINE V damping_kernel(const V& overlap_rate,
                                               const V& effective_mass) const noexcept {
    return effective_mass * V(p_.damping) * overlap_rate;
  }

  params p_;
  derived d_;
};

}  // namespace cohesive
