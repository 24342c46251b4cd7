// cohesive/adhesive.hpp: adhesion added to a repulsive law, as a composition of two normal laws.
//
//   with_adhesion<Repulsive, Adhesion>:   N = N_rep(δ, δ̇, h_rep) + N_adh(δ, δ̇, h_adh)
//
// Both parts are normal laws (docs/concepts.md); the forces add, part by part (elastic and
// damping), and positive is repulsive, so an adhesion part contributes N_adh ≤ 0. The parts of
// adhesion_parts.hpp and liquid_bridge.hpp are written for it; the repulsive law is any law,
// for instance the pure Hookean spring–dashpot `jkr_hooke` with N_c = 0 (k_n δ + m_eff γ_n δ̇)
// or the pure Hertzian `dmt_hertz` with N_c = 0 (k_n δ^{3/2} + m_eff γ_n sqrt(δ) δ̇): both
// are exact for N_c = 0, so no separate Hooke or Hertz law is needed.
//
// Where the sum acts: engaged = engaged(rep) or engaged(adh) (normal_law.hpp), each part judging
// on its own history; where it is not engaged both histories reset. Each part, called
// wherever the sum acts, returns 0 and resets its own history where it does not act itself (the
// repulsive law at δ ≤ 0 while a bridge still pulls). Friction acts where either part says the
// grains touch (`touching`, normal_law.hpp): a bridge or a tail holding the pair across a gap
// gives no friction (contact.hpp).
//
// History: the two histories side by side, each an empty base when stateless (no bytes), so the
// sum of two stateless laws has an empty history and costs nothing per contact.
//
// adhesion(): N_c for the Coulomb limits of contact.hpp and for the collision analysis: the sum
// of the parts' constant pulls (f_0, 2πRγ_l cos θ), or, for a part without one (the overlap-area
// cohesion, whose pull vanishes at δ = 0+), the largest tension of the summed elastic force of a
// fresh contact, found once at construction on (0, overlap_limit()] (a logarithmic scan of 12
// decades and a golden-section refinement).
//
// Analysis members forwarded where both parts have them: separation_work (the sum: each part's
// work to the point where it lets go) and natural_velocity(m) = sqrt(4 W(0+)/m), the velocity
// unit of critical_velocity's scan; interaction_range (the larger); stiffness() and damping()
// of the repulsive law (for cundall_strack::matching). collide and critical_velocity
// (collision.hpp) use their fallbacks for the rest; `particle_mass` there is ONE of two
// identical particles (m_eff = m/2), and the impact velocity is the relative speed AT TOUCH
// (δ = 0): for a part that pulls on approach (reversible_adhesion) the speed far apart is lower,
// v_∞² = v² − 2 W_tail/m_eff.
//
// Kernels written once on a value type V: on the scalar always, and on detail::lanes wherever
// both parts have lane kernels (every law and part of this library does), so that the batch
// drivers run the sum in lanes, bit for bit as the scalar code. noexcept, total: NaN δ gives 0
// and resets both histories.
#pragma once

#include <cmath>
#include <limits>
#include <type_traits>
#include <utility>

#include "adhesion_parts.hpp"
#include "config.hpp"
#include "errors.hpp"
#include "math.hpp"
#include "normal_law.hpp"

namespace cohesive {

namespace detail {

/// One part's history inside the sum: a member when it holds state, else an empty base that
/// hands out a scratch object (as contact.hpp's slots).
template <int Slot, class History, bool Empty = std::is_empty<History>::value>
struct law_slot {
  History value{};
  COHESIVE_HD History& ref(History& /*scratch*/) noexcept { return value; }
  COHESIVE_HD const History& view() const noexcept { return value; }
};
template <int Slot, class History>
struct law_slot<Slot, History, true> {
  COHESIVE_HD History& ref(History& scratch) noexcept { return scratch; }
  COHESIVE_HD History view() const noexcept { return History{}; }
};

template <class Law, class = void>
struct has_overlap_limit : std::false_type {};
template <class Law>
struct has_overlap_limit<Law, std::void_t<decltype(std::declval<const Law&>().overlap_limit())>>
    : std::true_type {};

template <class Law, class = void>
struct has_separation_work_member : std::false_type {};
template <class Law>
struct has_separation_work_member<
    Law, std::void_t<decltype(std::declval<const Law&>().separation_work(
             typename Law::scalar_type{}, std::declval<const typename Law::history_type&>()))>>
    : std::true_type {};

template <class Law, class = void>
struct has_stiffness_member : std::false_type {};
template <class Law>
struct has_stiffness_member<Law, std::void_t<decltype(std::declval<const Law&>().stiffness())>>
    : std::true_type {};

template <class Law, class = void>
struct has_damping_member : std::false_type {};
template <class Law>
struct has_damping_member<Law, std::void_t<decltype(std::declval<const Law&>().damping())>>
    : std::true_type {};

/// A part's history on the value type V: its history_type on the scalar, its history_of<V>
/// on lanes where it has lane kernels (no `type` otherwise).
template <class Law, class V, bool = std::is_same<V, typename Law::scalar_type>::value,
          class = void>
struct part_history {};
template <class Law, class V, class X>
struct part_history<Law, V, true, X> {
  using type = typename Law::history_type;
};
template <class Law, class V>
struct part_history<Law, V, false, std::void_t<typename Law::template history_of<V>>> {
  using type = typename Law::template history_of<V>;
};
template <class Law, class V>
using part_history_t = typename part_history<Law, V>::type;

}  // namespace detail

/// The history of a sum: the two parts' histories side by side (on the scalar, or lanes), each
/// an empty base when stateless. `{}` is a pair not in contact.
template <class RepulsiveHistory, class AdhesionHistory>
struct adhesive_history : detail::law_slot<0, RepulsiveHistory>,
                          detail::law_slot<1, AdhesionHistory> {
  using repulsive_slot = detail::law_slot<0, RepulsiveHistory>;
  using adhesion_slot = detail::law_slot<1, AdhesionHistory>;
  COHESIVE_HD decltype(auto) repulsive() const noexcept { return repulsive_slot::view(); }
  COHESIVE_HD decltype(auto) adhesion() const noexcept { return adhesion_slot::view(); }
  /// Each part's history to update (a scratch object for a stateless part).
  COHESIVE_HD RepulsiveHistory& repulsive_ref(RepulsiveHistory& scratch) noexcept {
    return repulsive_slot::ref(scratch);
  }
  COHESIVE_HD AdhesionHistory& adhesion_ref(AdhesionHistory& scratch) noexcept {
    return adhesion_slot::ref(scratch);
  }

  /// The history where a lane mask holds, {} elsewhere (detail::reset_where_not), part by part.
  template <class Mask>
  friend COHESIVE_HD COHESIVE_INLINE adhesive_history keep_history(
      const Mask& on, const adhesive_history& h) noexcept {
    adhesive_history r{};
    if constexpr (!std::is_empty<RepulsiveHistory>::value)
      r.repulsive_slot::value = keep_history(on, h.repulsive_slot::value);
    if constexpr (!std::is_empty<AdhesionHistory>::value)
      r.adhesion_slot::value = keep_history(on, h.adhesion_slot::value);
    return r;
  }
};

namespace detail {
/// The sum's history on V, where both parts have one on V (no `type` otherwise).
template <class Repulsive, class Adhesion, class V, class = void>
struct adhesive_history_of {};
template <class Repulsive, class Adhesion, class V>
struct adhesive_history_of<Repulsive, Adhesion, V,
                           std::void_t<part_history_t<Repulsive, V>, part_history_t<Adhesion, V>>> {
  using type = adhesive_history<part_history_t<Repulsive, V>, part_history_t<Adhesion, V>>;
};
}  // namespace detail

template <class Repulsive, class Adhesion>
class with_adhesion
    : public detail::scalar_kernels<
          with_adhesion<Repulsive, Adhesion>, typename Repulsive::scalar_type,
          adhesive_history<typename Repulsive::history_type, typename Adhesion::history_type>> {
 public:
  using scalar_type = typename Repulsive::scalar_type;
  using repulsive_type = Repulsive;
  using adhesion_type = Adhesion;
  static_assert(std::is_same<scalar_type, typename Adhesion::scalar_type>::value,
                "the two parts must share one scalar type");

  /// The parameters of both parts.
  struct params {
    typename Repulsive::params repulsive;
    typename Adhesion::params adhesion;
  };
  using params_type = params;

  using repulsive_history = typename Repulsive::history_type;
  using adhesion_history = typename Adhesion::history_type;

  /// Both histories; `{}` is a pair not in contact. Trivially copyable when both are; a
  /// stateless part takes no bytes.
  using history_type = adhesive_history<repulsive_history, adhesion_history>;
  /// Both histories on V (lanes where both parts have lane kernels).
  template <class V>
  using history_of = typename detail::adhesive_history_of<Repulsive, Adhesion, V>::type;

  static parameter_check check(const params& p) noexcept {
    return detail::first_violation({Repulsive::check(p.repulsive), Adhesion::check(p.adhesion)});
  }
  /// Both parts built from their parameters (each validating, throwing invalid_parameter).
  explicit with_adhesion(const params& p)
      : with_adhesion(Repulsive(p.repulsive), Adhesion(p.adhesion)) {}
  /// From two laws already built (and so validated).
  with_adhesion(const Repulsive& repulsive, const Adhesion& adhesion) noexcept
      : rep_(repulsive), adh_(adhesion) {
    adhesion_ = constant_pull();
    if constexpr (detail::has_overlap_limit<Adhesion>::value)
      adhesion_ = detail::max(adhesion_, largest_tension(adh_.overlap_limit()));
  }

  // ---- kernels ---------------------------------------------------------------------------

  /// Either part acts (each on its own history; a mask for lanes).
  template <class V>
  COHESIVE_HD COHESIVE_INLINE auto engaged(const V& overlap,
                                           const history_of<V>& h) const noexcept {
    return cohesive::engaged(rep_, overlap, h.repulsive()) ||
           cohesive::engaged(adh_, overlap, h.adhesion());
  }
  COHESIVE_HD bool engaged(scalar_type overlap, const history_type& h) const noexcept {
    return engaged<scalar_type>(overlap, h);
  }
  /// Either part says the grains touch.
  template <class V>
  COHESIVE_HD COHESIVE_INLINE auto touching(const V& overlap,
                                            const history_of<V>& h) const noexcept {
    return cohesive::touching(rep_, overlap, h.repulsive()) ||
           cohesive::touching(adh_, overlap, h.adhesion());
  }
  COHESIVE_HD bool touching(scalar_type overlap, const history_type& h) const noexcept {
    return touching<scalar_type>(overlap, h);
  }

  /// N = N_rep + N_adh, part by part; 0 and both histories reset where neither part acts.
  template <class V>
  COHESIVE_HD COHESIVE_INLINE normal_force_parts<V> force_parts(const V& overlap,
                                                               const V& overlap_rate,
                                                               const V& effective_mass,
                                                               history_of<V>& h) const noexcept {
    const auto on = engaged(overlap, h);
    const normal_force_parts<V> n = detail::when(on, [&] {
      detail::part_history_t<Repulsive, V> rs{};
      detail::part_history_t<Adhesion, V> as{};
      const normal_force_parts<V> r =
          rep_.force_parts(overlap, overlap_rate, effective_mass, h.repulsive_ref(rs));
      const normal_force_parts<V> a =
          adh_.force_parts(overlap, overlap_rate, effective_mass, h.adhesion_ref(as));
      const V el = r.elastic + a.elastic;
      const V damp = r.damping + a.damping;
      return normal_force_parts<V>{el + damp, el, damp};
    });
    detail::reset_where_not(on, h);
    return n;
  }
  template <class V>
  COHESIVE_HD COHESIVE_INLINE V force(const V& overlap, const V& overlap_rate,
                                      const V& effective_mass, history_of<V>& h) const noexcept {
    return force_parts(overlap, overlap_rate, effective_mass, h).total;
  }
  using scalar_base = detail::scalar_kernels<with_adhesion<Repulsive, Adhesion>, scalar_type,
                                             history_type>;
  using scalar_base::force;
  using scalar_base::force_parts;

  /// N_el,rep + N_el,adh with history h, without updating it; 0 where the sum does not act.
  COHESIVE_HD scalar_type elastic_force(scalar_type overlap,
                                        const history_type& h = {}) const noexcept {
    if (!engaged(overlap, h)) return scalar_type(0);
    return rep_.elastic_force(overlap, h.repulsive()) + adh_.elastic_force(overlap, h.adhesion());
  }

  // ---- parts and parameters ------------------------------------------------------------

  const Repulsive& repulsive() const noexcept { return rep_; }
  const Adhesion& adhesion_part() const noexcept { return adh_; }
  params parameters() const noexcept { return params{rep_.parameters(), adh_.parameters()}; }

  /// N_c (see the top of this file).
  COHESIVE_HD scalar_type adhesion() const noexcept { return adhesion_; }
  /// The largest tension over fresh contacts: adhesion().
  scalar_type pull_off_force() const noexcept { return adhesion_; }
  /// The larger of the parts' ranges.
  COHESIVE_HD scalar_type interaction_range() const noexcept {
    return detail::max(cohesive::interaction_range(rep_), cohesive::interaction_range(adh_));
  }

  template <class R = Repulsive, std::enable_if_t<detail::has_stiffness_member<R>::value, int> = 0>
  COHESIVE_HD scalar_type stiffness() const noexcept {
    return rep_.stiffness();
  }
  template <class R = Repulsive, std::enable_if_t<detail::has_damping_member<R>::value, int> = 0>
  COHESIVE_HD scalar_type damping() const noexcept {
    return rep_.damping();
  }

  /// The work to separate the pair quasi-statically from δ until the sum no longer acts: the
  /// repulsive law's (to where it lets go, negative for stored elastic energy) plus the
  /// adhesion part's (to its range). Only where both parts have the member.
  template <class R = Repulsive, class A = Adhesion,
            std::enable_if_t<detail::has_separation_work_member<R>::value &&
                                 detail::has_separation_work_member<A>::value,
                             int> = 0>
  scalar_type separation_work(scalar_type overlap, const history_type& h = {}) const noexcept {
    if (!engaged(overlap, h)) return scalar_type(0);
    return rep_.separation_work(overlap, h.repulsive()) +
           adh_.separation_work(overlap, h.adhesion());
  }

  /// The velocity unit of critical_velocity's scan for two particles of mass m each: the speed
  /// at touch whose kinetic energy ½ m_eff v² pays the work to separate from touch,
  /// v = sqrt(4 W(0+)/m) (m_eff = m/2), the undamped sticking threshold of a conservative sum
  /// and a lower bound of the damped one. (The fallback, the rest overlap's length times
  /// sqrt(k/m), ignores a tail reaching far beyond the rest overlap: for a stiff spring it lies
  /// orders of magnitude below the threshold.) Only where separation_work exists.
  template <class R = Repulsive, class A = Adhesion,
            std::enable_if_t<detail::has_separation_work_member<R>::value &&
                                 detail::has_separation_work_member<A>::value,
                             int> = 0>
  scalar_type natural_velocity(scalar_type particle_mass) const noexcept {
    using std::sqrt;
    const scalar_type touch = std::numeric_limits<scalar_type>::min();  // δ = 0+, a fresh pair
    const scalar_type w = separation_work(touch);
    return sqrt(scalar_type(4) * detail::max(w, scalar_type(0)) / particle_mass);
  }

 private:

  scalar_type constant_pull() const noexcept { return rep_.adhesion() + adh_.adhesion(); }

  /// −min of the fresh elastic force on (0, limit] (0 when it never pulls): 12 decades of
  /// 40 points each, then golden section on the bracket of the smallest sample.
  scalar_type largest_tension(scalar_type limit) const noexcept {
    using S = scalar_type;
    const history_type fresh{};
    const auto f = [&](S d) { return elastic_force(d, fresh); };
    if (!(limit > S(0)) || !std::isfinite(limit)) return S(0);
    constexpr int n = 481;
    const S ratio = std::pow(S(10), S(-12) / S(n - 1));
    S best = limit, best_f = f(limit), prev = limit;
    S lo = limit, hi = limit;
    S d = limit;
    for (int i = 1; i < n; ++i) {
      prev = d;
      d = d * ratio;
      const S v = f(d);
      if (v < best_f) {
        best_f = v;
        best = d;
        hi = prev;
        lo = d * ratio;
      }
    }
    if (best == limit) lo = limit * ratio;
    // golden section on [lo, hi] around `best`
    const S g = (std::sqrt(S(5)) - S(1)) / S(2);
    S a = lo, b = hi;
    S c = b - g * (b - a), e = a + g * (b - a);
    S fc = f(c), fe = f(e);
    for (int it = 0; it < 80 && (b - a) > S(4) * std::numeric_limits<S>::epsilon() * b; ++it) {
      if (fc < fe) {
        b = e;
        e = c;
        fe = fc;
        c = b - g * (b - a);
        fc = f(c);
      } else {
        a = c;
        c = e;
        fc = fe;
        e = a + g * (b - a);
        fe = f(e);
      }
    }
    const S m = detail::min(best_f, detail::min(fc, fe));
    return m < S(0) ? -m : S(0);
  }

  Repulsive rep_;
  Adhesion adh_;
  scalar_type adhesion_ = scalar_type(0);
};

/// with_adhesion<R, A>(repulsive, adhesion) without spelling the types.
template <class Repulsive, class Adhesion>
with_adhesion<Repulsive, Adhesion> add_adhesion(const Repulsive& repulsive,
                                                const Adhesion& adhesion) noexcept {
  return with_adhesion<Repulsive, Adhesion>(repulsive, adhesion);
}

}  // namespace cohesive
