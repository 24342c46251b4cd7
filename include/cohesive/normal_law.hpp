// cohesive/normal_law.hpp: what every host asks a normal law, with the defaults of a law that
// acts only while the grains overlap.
//
// A law says, through two optional members, where it acts (docs/concepts.md, "Interaction
// range"):
//
//   law.engaged(δ, h)        whether the law acts at overlap δ given the history h before this
//                            evaluation: a contact forms, persists or breaks. Default δ > 0.
//                            It may take the lane type of detail/lanes.hpp as well as the
//                            scalar, and then returns a mask.
//   law.interaction_range()  the largest separation s = −δ ≥ 0 at which the law can act, for
//                            neighbour cutoffs and skins. Default 0.
//
// A law that forms at touch and holds its contact beyond it (full JKR theory down to −δ_c, a
// liquid bridge down to its rupture distance) records the contact in its history, and
// `engaged` reads it there; a law that acts before contact (reversible adhesion) answers from δ
// alone. Whenever `engaged` is false the law's `force` returns 0 and resets its history, and a
// composed contact resets every part's history (contact.hpp).
//
// The three laws of Mandal, Nicolas & Pouliquen (PNAS 2020) keep the defaults: they act for
// δ > 0 only and their histories reset at δ ≤ 0.
#pragma once

#include <type_traits>
#include <utility>

#include "config.hpp"

namespace cohesive {

/// A normal force split into its parts (all positive = repulsive): total = elastic + damping.
/// V is the scalar type, or a lane type in the batch drivers.
template <class V>
struct normal_force_parts {
  V total;    ///< N, what `force` returns
  V elastic;  ///< N_el, the rate-independent part (what Coulomb limits are built on)
  V damping;  ///< the viscous part; damping · δ̇ is the power it dissipates
};

namespace detail {

/// Selects a law's constructor that skips validation: for the per-pair laws of pair_law.hpp,
/// built in the inner loop from material constants validated once.
struct unchecked_t {};

/// The SIMD value type of detail/lanes.hpp (declared here so that the scalar laws can tell it
/// apart without including Eigen).
template <class Scalar>
struct lanes;

template <class V>
struct is_lanes : std::false_type {};
template <class Scalar>
struct is_lanes<lanes<Scalar>> : std::true_type {};

/// Whether V is Scalar or lanes<Scalar>: the value types that a law on Scalar takes in its
/// kernels written once (so that a double argument to a float law converts to float instead of
/// instantiating a kernel on double).
template <class V, class Scalar>
constexpr bool is_value_of =
    std::is_same<V, Scalar>::value || std::is_same<V, lanes<Scalar>>::value;

/// The scalar a value type is made of.
template <class V>
struct scalar_of {
  using type = V;
};
template <class Scalar>
struct scalar_of<lanes<Scalar>> {
  using type = Scalar;
};

/// The vector type of the kernels on V: for a scalar, Eigen's fixed-size vector (whose
/// operations compile to packets of two where they can); for lanes, lane_vector (lanes.hpp).
/// Declared here, defined where Eigen is included.
template <class V, int Dim, bool Lanes = is_lanes<V>::value>
struct vector_of;

/// The mask type of V: bool for a scalar.
template <class V>
using mask_of = decltype(std::declval<const V&>() < std::declval<const V&>());

/// A scalar's mask is a bool: any and all are the bool itself (lanes.hpp has the lane forms).
COHESIVE_HD constexpr bool any(bool m) noexcept { return m; }
COHESIVE_HD constexpr bool all(bool m) noexcept { return m; }

/// A mask that records the lanes that left a kernel's common path (a bool for a scalar, which
/// never sets it: the scalar code takes the scaled forms in place).
template <class V>
COHESIVE_HD COHESIVE_INLINE mask_of<V> no_rare() noexcept {
  return V(1) < V(0);
}

/// Zero of a kernel's result type: a value, or force parts.
template <class T>
struct zero_of {
  COHESIVE_HD static constexpr T value() noexcept { return T(0); }
};
template <class V>
struct zero_of<normal_force_parts<V>> {
  COHESIVE_HD static constexpr normal_force_parts<V> value() noexcept { return {V(0), V(0), V(0)}; }
};

/// A lane mask applied to a result: lanes where `on` is clear become 0 (`keep`, lanes.hpp).
template <class Mask, class V>
COHESIVE_HD COHESIVE_INLINE V keep_where(const Mask& on, const V& x) noexcept {
  return keep(on, x);
}
template <class Mask, class V>
COHESIVE_HD COHESIVE_INLINE normal_force_parts<V> keep_where(const Mask& on,
                                                            const normal_force_parts<V>& x) noexcept {
  return {keep(on, x.total), keep(on, x.elastic), keep(on, x.damping)};
}

/// f() where `on` holds, else zero. For a scalar a branch: a host's contacts rarely change
/// state from one step to the next, and nothing is computed for the pairs out of reach. For
/// lanes, every lane computes f() and the mask zeroes those out of reach.
template <class Mask, class F>
COHESIVE_HD COHESIVE_INLINE auto when(const Mask& on, F&& f) noexcept {
  using R = decltype(f());
  if constexpr (std::is_same<Mask, bool>::value) {
    if (!on) return zero_of<R>::value();
    return f();
  } else {
    return keep_where(on, f());
  }
}

template <class Law, class = void>
struct has_interaction_range : std::false_type {};
template <class Law>
struct has_interaction_range<Law,
                             std::void_t<decltype(std::declval<const Law&>().interaction_range())>>
    : std::true_type {};

template <class Law, class V, class H, class = void>
struct has_engaged : std::false_type {};
template <class Law, class V, class H>
struct has_engaged<Law, V, H,
                   std::void_t<decltype(std::declval<const Law&>().engaged(
                       std::declval<const V&>(), std::declval<const H&>()))>> : std::true_type {};

/// f() where `on` holds, else `otherwise`: a branch for a scalar, a select for lanes.
template <class Mask, class F, class R>
COHESIVE_HD COHESIVE_INLINE R when(const Mask& on, F&& f, const R& otherwise) noexcept {
  if constexpr (std::is_same<Mask, bool>::value) {
    if (!on) return otherwise;
    return f();
  } else {
    return select(on, R(f()), otherwise);
  }
}

/// x *= factor() where `on` holds (x a vector, or anything with * by a value): for a scalar a
/// branch (the factor is not even computed where `on` fails), for lanes a select of the factor
/// and 1.
template <class Mask, class Factor, class Vector>
COHESIVE_HD COHESIVE_INLINE void scale_where(const Mask& on, Factor&& factor, Vector& x) noexcept {
  if constexpr (std::is_same<Mask, bool>::value) {
    if (on) x = x * factor();
  } else {
    using V = decltype(factor());
    x = x * select(on, factor(), V(1));
  }
}

/// h = {} where `on` does not hold (a law's history where the law lets go): for a scalar a
/// branch, which stores nothing where the law acts; for lanes every field masked.
template <class Mask, class History>
COHESIVE_HD COHESIVE_INLINE void reset_where_not(const Mask& on, History& h) noexcept {
  if constexpr (std::is_same<Mask, bool>::value) {
    if (!on) h = History{};
  } else {
    h = keep_history(on, h);
  }
}

/// Where a contact that forms at touch and holds beyond it acts: formed (`formed` > 0), down to
/// δ > release (< 0); not formed, δ > 0 (false for NaN; a mask for lanes). The rule of full
/// JKR (release −δ_c or −3^{2/3}δ_c), the irreversible adhesion (−f_0/k_a) and the liquid
/// bridge (the rupture distance).
template <class V>
COHESIVE_HD COHESIVE_INLINE auto held_contact(const V& formed, const V& overlap,
                                              const V& release) noexcept {
  const auto held = V(0) < formed;
  return (held && release < overlap) || (!held && V(0) < overlap);
}

/// The kernel of a law that acts while δ > 0 and keeps a history: N_el = elastic() (which may
/// move h), the viscous part damping(); zeros and h reset to {} where δ ≤ 0 or NaN.
template <class V, class History, class Elastic, class Damping>
COHESIVE_HD COHESIVE_INLINE normal_force_parts<V> in_contact(const V& overlap, History& h,
                                                             Elastic&& elastic,
                                                             Damping&& damping) noexcept {
  const auto contact = V(0) < overlap;
  const normal_force_parts<V> n = when(contact, [&] {
    const V el = elastic();
    const V damp = damping();
    return normal_force_parts<V>{el + damp, el, damp};
  });
  reset_where_not(contact, h);
  return n;
}

}  // namespace detail

/// The history of a stateless law: empty, `{}` for every contact.
struct stateless_history {};

namespace detail {

/// The contract's scalar signatures of a law whose kernels are templates on a value type V
/// (CRTP base; the law says `using scalar_kernels<...>::force` and `::force_parts`): `force`
/// and `force_parts` taking Scalar (so that arguments of other arithmetic types convert), and,
/// for a stateless law, `force` without a history.
template <class Law, class Scalar, class History>
struct scalar_kernels {
  /// The history on a value type V (the scalar, or lanes): for a stateless law the empty
  /// history for every V (a law with a history declares its own).
  template <class V>
  using history_of = History;

  COHESIVE_HD Scalar force(Scalar overlap, Scalar overlap_rate, Scalar effective_mass,
                           History& h) const noexcept {
    return self().template force<Scalar>(overlap, overlap_rate, effective_mass, h);
  }
  template <class H = History, std::enable_if_t<std::is_empty<H>::value, int> = 0>
  COHESIVE_HD Scalar force(Scalar overlap, Scalar overlap_rate,
                           Scalar effective_mass) const noexcept {
    H h{};
    return self().template force<Scalar>(overlap, overlap_rate, effective_mass, h);
  }
  COHESIVE_HD normal_force_parts<Scalar> force_parts(Scalar overlap, Scalar overlap_rate,
                                                     Scalar effective_mass,
                                                     History& h) const noexcept {
    return self().template force_parts<Scalar>(overlap, overlap_rate, effective_mass, h);
  }

 private:
  COHESIVE_HD const Law& self() const noexcept { return static_cast<const Law&>(*this); }
};

}  // namespace detail

/// The largest separation −δ ≥ 0 at which `law` can act (0: only while the grains overlap). A
/// host adds it to the sum of the radii for its neighbour cutoff.
template <class Law>
COHESIVE_HD constexpr typename Law::scalar_type interaction_range(const Law& law) noexcept {
  if constexpr (detail::has_interaction_range<Law>::value) {
    return law.interaction_range();
  } else {
    (void)law;
    return typename Law::scalar_type(0);
  }
}

/// Whether `law` acts at overlap δ with history `h` (as it was before this evaluation): δ > 0
/// unless the law says otherwise. `V` is the scalar type or a lane type (then a mask).
template <class Law, class V, class H>
COHESIVE_HD COHESIVE_INLINE auto engaged(const Law& law, const V& overlap, const H& h) noexcept {
  if constexpr (detail::has_engaged<Law, V, H>::value) {
    return law.engaged(overlap, h);
  } else {
    (void)law;
    (void)h;
    return V(0) < overlap;
  }
}

namespace detail {

template <class Law, class V, class H, class = void>
struct has_touching : std::false_type {};
template <class Law, class V, class H>
struct has_touching<Law, V, H,
                    std::void_t<decltype(std::declval<const Law&>().touching(
                        std::declval<const V&>(), std::declval<const H&>()))>> : std::true_type {};

}  // namespace detail

/// Whether the grains touch at overlap δ with history `h` (before this evaluation), so that the
/// frictional parts of a contact (tangential, rolling, twisting) act: `law.touching(δ, h)` when
/// the law says, else `engaged(law, δ, h)`. A law that pulls across a gap (a liquid bridge, an
/// adhesion acting on approach) answers δ > 0: the normal force acts, friction does not.
template <class Law, class V, class H>
COHESIVE_HD COHESIVE_INLINE auto touching(const Law& law, const V& overlap, const H& h) noexcept {
  if constexpr (detail::has_touching<Law, V, H>::value) {
    return law.touching(overlap, h);
  } else {
    return engaged(law, overlap, h);
  }
}

/// Whether the law acts beyond contact at all (a range, or a history-held contact).
template <class Law>
constexpr bool acts_beyond_contact =
    detail::has_interaction_range<Law>::value ||
    detail::has_engaged<Law, typename Law::scalar_type, typename Law::history_type>::value;

}  // namespace cohesive
