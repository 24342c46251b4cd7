// cohesive/contact.hpp: a whole contact, composed at compile time from its parts.
//
//   contact<Normal, Tangential = no_part, Rolling = no_part, Twisting = no_part>
//
// evaluates, for a contact_geometry (geometry.hpp) and a time step dt, in this fixed order:
//   1. the normal law: N = N_el + N_damp (positive repulsive), force N n on i;
//   2. the tangential part, with the Coulomb base F_n,crit(N_el, N_c) (coulomb.hpp): F_t on i,
//      torque −a_i n × F_t on i and −a_j n × F_t on j;
//   3. the rolling part: torque R_eff n × F_r on i and its opposite on j (no force);
//   4. the twisting part (3D): torque M n on i and −M n on j.
// The force on j is the opposite of the force on i.
//
// Where the normal law is not engaged (normal_law.hpp: δ ≤ 0 for the paper's laws), it returns
// zeros and resets every part's history. While it is engaged, the parts act, also beyond contact
// for a law that holds its contact in tension below δ = 0, unless the law says the grains do not
// touch (`touching`, normal_law.hpp: a liquid bridge across a gap): then the normal force acts
// alone and the frictional parts' histories are reset.
//
// Parts that are `no_part` cost no bytes in `history_type` (empty-base optimisation: each part's
// history is a distinct base, empty ones take no room) and no instructions.
// `evaluate(g, dt, h, power)` also fills the power dissipated by each mechanism this step; the
// overload without it computes none of that.
#pragma once

#include <type_traits>

#include "config.hpp"
#include "geometry.hpp"
#include "math.hpp"
#include "normal_law.hpp"

namespace cohesive {

/// The part a scene does not use.
struct no_part {
  struct history_type {};
};
/// The former name of no_part, kept for the 0.x releases.
using none = no_part;

/// Force on i and torques on i and j of one contact (the force on j is −force).
template <class Scalar, int Dim>
struct contact_result {
  vector_t<Scalar, Dim> force;
  angular_t<Scalar, Dim> torque_i;
  angular_t<Scalar, Dim> torque_j;
  Scalar normal_force;  ///< N, positive repulsive
};

/// Power dissipated in one contact during one step, by mechanism (>= 0 up to the time
/// discretisation).
template <class Scalar>
struct power_breakdown {
  Scalar normal_damping = Scalar(0);  ///< N_damp δ̇
  Scalar hysteresis = Scalar(0);      ///< the hysteretic law's loading past δ_max
  Scalar tangential = Scalar(0);      ///< sliding and tangential damping
  Scalar rolling = Scalar(0);
  Scalar twisting = Scalar(0);
  COHESIVE_HD Scalar total() const noexcept { return normal_damping + hysteresis + tangential + rolling + twisting; }
};

namespace detail {

template <class Part>
constexpr bool is_none = std::is_same<Part, no_part>::value;

/// One part's history inside the aggregate. A non-empty history is a member; an empty one is an
/// empty base distinct for each slot, so that it takes no bytes (C++17 has no
/// [[no_unique_address]]); `ref` then hands out the caller's scratch object instead.
template <int Slot, class History, bool Empty = std::is_empty<History>::value>
struct history_slot {
  History value{};
  COHESIVE_HD History& ref(History& /*scratch*/) noexcept { return value; }
  COHESIVE_HD const History& view() const noexcept { return value; }
};
template <int Slot, class History>
struct history_slot<Slot, History, true> {
  COHESIVE_HD History& ref(History& scratch) noexcept { return scratch; }
  COHESIVE_HD History view() const noexcept { return History{}; }
};

template <class Part>
struct part_dimension { static constexpr int value = Part::dimension; };
template <>
struct part_dimension<no_part> { static constexpr int value = 0; };

template <class Law, class = void>
struct has_hysteresis_power : std::false_type {};
template <class Law>
struct has_hysteresis_power<
    Law, std::void_t<decltype(std::declval<const Law&>().hysteresis_power(
             typename Law::scalar_type{}, typename Law::scalar_type{},
             std::declval<const typename Law::history_type&>()))>> : std::true_type {};

}  // namespace detail

template <class Normal, class Tangential = no_part, class Rolling = no_part,
          class Twisting = no_part>
class contact {
 public:
  using scalar_type = typename Normal::scalar_type;
  using normal_type = Normal;
  using tangential_type = Tangential;
  using rolling_type = Rolling;
  using twisting_type = Twisting;

  /// The dimension the parts fix (0: any, when every part other than the normal law is none).
  static constexpr int dimension = detail::part_dimension<Tangential>::value
                                       ? detail::part_dimension<Tangential>::value
                                   : detail::part_dimension<Rolling>::value
                                       ? detail::part_dimension<Rolling>::value
                                       : detail::part_dimension<Twisting>::value;

  /// All parts' histories; `{}` is a fresh contact. Trivially copyable; parts without state
  /// take no bytes (a normal-only contact of a stateless law is an empty struct).
  struct history_type : detail::history_slot<0, typename Normal::history_type>,
                        detail::history_slot<1, typename Tangential::history_type>,
                        detail::history_slot<2, typename Rolling::history_type>,
                        detail::history_slot<3, typename Twisting::history_type> {
    using normal_slot = detail::history_slot<0, typename Normal::history_type>;
    using tangential_slot = detail::history_slot<1, typename Tangential::history_type>;
    using rolling_slot = detail::history_slot<2, typename Rolling::history_type>;
    using twisting_slot = detail::history_slot<3, typename Twisting::history_type>;
    /// Read access to each part's history (a fresh value for the stateless parts).
    COHESIVE_HD decltype(auto) normal() const noexcept { return normal_slot::view(); }
    COHESIVE_HD decltype(auto) tangential() const noexcept { return tangential_slot::view(); }
    COHESIVE_HD decltype(auto) rolling() const noexcept { return rolling_slot::view(); }
    COHESIVE_HD decltype(auto) twisting() const noexcept { return twisting_slot::view(); }
  };

  explicit contact(const Normal& normal, const Tangential& tangential = Tangential{},
                   const Rolling& rolling = Rolling{}, const Twisting& twisting = Twisting{})
      : normal_(normal), tangential_(tangential), rolling_(rolling), twisting_(twisting) {}

  const Normal& normal() const noexcept { return normal_; }
  const Tangential& tangential() const noexcept { return tangential_; }
  const Rolling& rolling() const noexcept { return rolling_; }
  const Twisting& twisting() const noexcept { return twisting_; }

  /// Force and torques of the contact described by `g` over a step dt; updates `h`.
  template <int Dim>
  COHESIVE_HD COHESIVE_INLINE contact_result<scalar_type, Dim> evaluate(const contact_geometry<scalar_type, Dim>& g,
                                                        scalar_type dt, history_type& h) const noexcept {
    return evaluate_impl<Dim, false>(g, dt, h, nullptr);
  }

  /// The same, also filling the power dissipated by each mechanism this step.
  template <int Dim>
  COHESIVE_HD COHESIVE_INLINE contact_result<scalar_type, Dim> evaluate(const contact_geometry<scalar_type, Dim>& g,
                                                        scalar_type dt, history_type& h,
                                                        power_breakdown<scalar_type>& power) const noexcept {
    return evaluate_impl<Dim, true>(g, dt, h, &power);
  }

 private:
  template <int Dim, bool Power>
  COHESIVE_HD COHESIVE_INLINE contact_result<scalar_type, Dim> evaluate_impl(
      const contact_geometry<scalar_type, Dim>& g, scalar_type dt, history_type& h,
      power_breakdown<scalar_type>* power) const noexcept {
    using S = scalar_type;
    static_assert(dimension == 0 || dimension == Dim, "the parts were built for another dimension");
    static_assert(Dim == 3 || detail::is_none<Twisting>, "twisting resistance exists only in 3D");
    contact_result<S, Dim> r{vector_t<S, Dim>::Zero(), detail::zero_angular<S, Dim>(),
                             detail::zero_angular<S, Dim>(), S(0)};
    if constexpr (Power) *power = power_breakdown<S>{};
    typename Normal::history_type normal_scratch{};
    typename Normal::history_type& hn = h.history_type::normal_slot::ref(normal_scratch);
    if (!engaged(normal_, g.overlap, hn)) {
      // The contact breaks (or never formed): the springs' energy goes with the history,
      // counted as dissipated in this step so that Σ power dt balances the energy lost over a
      // collision.
      if constexpr (Power) {
        if (dt > S(0)) release_springs(h, S(1) / dt, *power);
      }
      h = history_type{};
      return r;
    }
    // Friction needs touching grains (normal_law.hpp; engaged unless the law says otherwise),
    // judged, like engaged, on the history before this evaluation.
    const bool touch = touching(normal_, g.overlap, hn);
    // 1. normal
    if constexpr (Power && detail::has_hysteresis_power<Normal>::value)
      power->hysteresis = normal_.hysteresis_power(g.overlap, g.overlap_rate, hn);
    const normal_force_parts<S> n =
        normal_.force_parts(g.overlap, g.overlap_rate, g.effective_mass, hn);
    if constexpr (Power) power->normal_damping = n.damping * g.overlap_rate;
    r.normal_force = n.total;
    r.force = n.total * g.normal;
    const S adhesion = normal_.adhesion();
    if (!touch) {
      // Held across a gap (a liquid bridge, an adhesion acting on approach): the normal force
      // acts, the frictional parts do not, and their springs are released as at a break.
      if constexpr (Power) {
        if (dt > S(0)) release_springs(h, S(1) / dt, *power);
      }
      static_cast<typename history_type::tangential_slot&>(h) = {};
      static_cast<typename history_type::rolling_slot&>(h) = {};
      static_cast<typename history_type::twisting_slot&>(h) = {};
      return r;
    }
    // 2. tangential
    if constexpr (!detail::is_none<Tangential>) {
      S* p = Power ? &power->tangential : nullptr;
      typename Tangential::history_type scratch{};
      const vector_t<S, Dim> ft = tangential_.template force<Power>(
          g, dt, n.elastic, adhesion, h.history_type::tangential_slot::ref(scratch), p);
      r.force += ft;
      detail::add_lever_torques(g.normal, ft, g.arm_i, g.arm_j, r.torque_i, r.torque_j);
    }
    // 3. rolling
    if constexpr (!detail::is_none<Rolling>) {
      S* p = Power ? &power->rolling : nullptr;
      typename Rolling::history_type scratch{};
      const vector_t<S, Dim> fr = rolling_.template force<Power>(
          g, dt, n.elastic, adhesion, h.history_type::rolling_slot::ref(scratch), p);
      const angular_t<S, Dim> tr = Rolling::torque(g, fr);
      r.torque_i += tr;
      r.torque_j -= tr;
    }
    // 4. twisting
    if constexpr (!detail::is_none<Twisting>) {
      S* p = Power ? &power->twisting : nullptr;
      typename Twisting::history_type scratch{};
      const S m = twisting_.template torque<Power>(
          g, dt, n.elastic, adhesion, h.history_type::twisting_slot::ref(scratch), p);
      r.torque_i += m * g.normal;
      r.torque_j -= m * g.normal;
    }
    return r;
  }

  COHESIVE_HD void release_springs(history_type& h, scalar_type per_time,
                                   power_breakdown<scalar_type>& power) const noexcept {
    if constexpr (!detail::is_none<Tangential> &&
                  !std::is_empty<typename Tangential::history_type>::value)
      power.tangential = tangential_.stored_energy(h.history_type::tangential_slot::view()) * per_time;
    if constexpr (!detail::is_none<Rolling>)
      power.rolling = rolling_.stored_energy(h.history_type::rolling_slot::view()) * per_time;
    if constexpr (!detail::is_none<Twisting>)
      power.twisting = twisting_.stored_energy(h.history_type::twisting_slot::view()) * per_time;
  }

  Normal normal_;
  Tangential tangential_;
  Rolling rolling_;
  Twisting twisting_;
};

}  // namespace cohesive
