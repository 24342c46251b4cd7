// cohesive/adhesion_parts.hpp: simple adhesion parts, to be added to a repulsive normal law with
// `with_adhesion` (adhesive.hpp). Each part is itself a normal law (docs/concepts.md) whose
// force never repels: N_adh ≤ 0 (positive is repulsive in this library).
//
// Constant pull with a linear tail (the reversible and irreversible adhesive interactions of
// MercuryDPM, which cite no paper for them):
// with f_0 the pull at contact and k_a the tail's stiffness, the range r = f_0/k_a and
//
//   N_adh(δ) = −f_0                    δ ≥ 0
//   N_adh(δ) = −k_a δ − f_0 = −k_a(δ + r)   −r < δ < 0       (continuous at δ = 0 and δ = −r)
//   N_adh(δ) = 0                       δ ≤ −r
//
//   reversible_adhesion     acts from δ > −r on approach as well (stateless); a pair meeting at
//                           speed v at δ = 0 has gained f_0²/(2k_a) on the tail beforehand.
//   irreversible_adhesion   the same tail, but only after the pair has touched (δ > 0): history
//                           `touched`, reset once the pair separates to δ ≤ −r.
//   Work to separate from δ until the part lets go: f_0 δ + f_0²/(2k_a) for δ ≥ 0,
//   ½ k_a (δ + r)² on the tail.
//
// Overlap-area cohesion (LIGGGHTS `cohesion sjkr` and `sjkr2`; the simplified JKR of
// Johnson, Kendall & Roberts, Proc. R. Soc. Lond. A 324 (1971) 301, where the adhesion is the
// cohesion energy density k_coh [energy/volume] times the contact area):
//
//   N_adh(δ) = −k_coh A(δ)   for δ > 0, 0 otherwise (no history)
//   lens    A = π a²,  a² = ((R_i + R_j)² − r²)(r² − (R_i − R_j)²)/(4r²),  r = R_i + R_j − δ
//           (the circle in which two spheres at distance r intersect; written with the four
//           factors (r − R_i − R_j)(r + R_i − R_j)(r − R_i + R_j)(r + R_i + R_j), the product is
//           −4r²a²: the area carries a minus sign in front of it). A ≈ 2πR*δ for small δ;
//           A = 0 beyond δ = 2 min(R_i, R_j), where the smaller sphere lies inside the larger.
//   linear  A = 2π(2R*)δ = 4πR*δ (sjkr2): TWICE the lens area at small overlap.
//   The lens needs both radii, not only R* = R_iR_j/(R_i + R_j): the params hold R_i and R_j.
//   k_coh is an energy per VOLUME (LIGGGHTS `cohesionEnergyDensity`), not the surface energy γ
//   [energy/area] of JKR theory: k_coh A is a force, no factor of 2 between surfaces enters.
//   This cohesion has no constant pull-off (it vanishes at δ = 0+): `adhesion()` is 0 and
//   `overlap_limit()` tells `with_adhesion` where to look for the pull-off of the sum.
//
// Kernels written once on a value type V (the scalar, or detail::lanes for the batch drivers):
// the same operations in the same order in both, so that lanes and scalar give the same bits.
//
// Out of domain: the kernels are total. NaN δ gives 0 (not engaged) and resets the history;
// δ = +inf gives −f_0 (constant pull) or 0 (lens) or −inf (linear). No part has damping.
#pragma once

#include <cmath>
#include <limits>

#include "config.hpp"
#include "errors.hpp"
#include "math.hpp"
#include "normal_law.hpp"

namespace cohesive {

namespace detail {

/// The shared algebra of the constant pull with a linear tail.
template <class Scalar>
struct pull_with_tail {
  Scalar pull;       // f_0
  Scalar stiffness;  // k_a
  Scalar range;      // r = f_0/k_a

  /// N_adh(δ), assuming the part acts (δ > −r); V the scalar or lanes.
  template <class V>
  COHESIVE_HD COHESIVE_INLINE V force(const V& overlap) const noexcept {
    return when(V(0) <= overlap, [&] { return V(-pull); }, -(V(stiffness) * (overlap + V(range))));
  }
  /// The work to pull the pair from δ to −r, assuming δ > −r.
  COHESIVE_HD Scalar work(Scalar overlap) const noexcept {
    const Scalar tail = pull * range / Scalar(2);  // f_0²/(2k_a) as f_0 r/2 (no overflow of f_0²)
    if (overlap >= Scalar(0)) return pull * overlap + tail;
    const Scalar x = overlap + range;
    return stiffness * x * x / Scalar(2);
  }

  static parameter_check check(const char* law, Scalar f0, Scalar ka) noexcept {
    return first_violation(
        {require_positive_finite(law, "adhesion", f0),
         require_positive_finite(law, "stiffness", ka),
         require(std::isfinite(f0 / ka) && f0 / ka > Scalar(0), law, "stiffness", ka,
                 "gives a range adhesion/stiffness beyond the range of the type")});
  }
};

/// The kernels of a stateless part with no damping, from its adhesive_force(δ) on a value type
/// (CRTP base): force_parts {N_adh, N_adh, 0} and force, on the scalar or lanes, and the
/// contract's scalar signatures (scalar_kernels).
template <class Part, class Scalar>
struct elastic_only_kernels : scalar_kernels<Part, Scalar, stateless_history> {
  using history_type = stateless_history;
  template <class V, std::enable_if_t<is_value_of<V, Scalar>, int> = 0>
  COHESIVE_HD COHESIVE_INLINE normal_force_parts<V> force_parts(const V& overlap, const V& /*rate*/,
                                                               const V& /*mass*/,
                                                               history_type&) const noexcept {
    const V el = self().adhesive_force(overlap);
    return {el, el, V(0)};
  }
  template <class V, std::enable_if_t<is_value_of<V, Scalar>, int> = 0>
  COHESIVE_HD COHESIVE_INLINE V force(const V& overlap, const V& /*rate*/, const V& /*mass*/,
                                      history_type&) const noexcept {
    return self().adhesive_force(overlap);
  }
  using scalar_base = scalar_kernels<Part, Scalar, stateless_history>;
  using scalar_base::force;
  using scalar_base::force_parts;

 private:
  COHESIVE_HD const Part& self() const noexcept { return static_cast<const Part&>(*this); }
};

}  // namespace detail

/// The reversible adhesion: −f_0 in contact, a linear tail −k_a(δ + f_0/k_a) on approach and on
/// separation, for −f_0/k_a < δ < 0; stateless.
template <class Scalar = double>
class reversible_adhesion
    : public detail::elastic_only_kernels<reversible_adhesion<Scalar>, Scalar> {
 public:
  using scalar_type = Scalar;
  struct params {
    Scalar adhesion;   ///< f_0 [force], > 0: the pull for δ ≥ 0
    Scalar stiffness;  ///< k_a [force/length], > 0: the tail's slope (range f_0/k_a)
  };
  using params_type = params;
  using history_type = stateless_history;

  static parameter_check check(const params& p) noexcept {
    return detail::pull_with_tail<Scalar>::check("reversible_adhesion", p.adhesion, p.stiffness);
  }
  explicit reversible_adhesion(const params& p) : reversible_adhesion(p, detail::unchecked_t{}) {
    detail::throw_if_invalid(check(p));
  }
  reversible_adhesion(Scalar adhesion, Scalar stiffness)
      : reversible_adhesion(params{adhesion, stiffness}) {}
  COHESIVE_HD reversible_adhesion(const params& p, detail::unchecked_t) noexcept
      : p_(p), tail_{p.adhesion, p.stiffness, p.adhesion / p.stiffness} {}

  /// Acts on approach: δ > −f_0/k_a (false for NaN; a mask for lanes).
  template <class V, std::enable_if_t<detail::is_value_of<V, Scalar>, int> = 0>
  COHESIVE_HD COHESIVE_INLINE auto engaged(const V& overlap,
                                           const history_type& = {}) const noexcept {
    return V(-tail_.range) < overlap;
  }
  COHESIVE_HD bool engaged(Scalar overlap, const history_type& h = {}) const noexcept {
    return engaged<Scalar>(overlap, h);
  }
  /// The grains touch only for δ > 0 (no friction on the tail).
  template <class V, std::enable_if_t<detail::is_value_of<V, Scalar>, int> = 0>
  COHESIVE_HD COHESIVE_INLINE auto touching(const V& overlap,
                                            const history_type& = {}) const noexcept {
    return V(0) < overlap;
  }
  COHESIVE_HD bool touching(Scalar overlap, const history_type& h = {}) const noexcept {
    return touching<Scalar>(overlap, h);
  }

  // Kernels: force and force_parts from adhesive_force (detail::elastic_only_kernels).

  /// N_adh(δ): −f_0, −k_a(δ + r) on the tail, 0 beyond; V the scalar or lanes.
  template <class V>
  COHESIVE_HD COHESIVE_INLINE V adhesive_force(const V& overlap) const noexcept {
    return detail::when(engaged(overlap), [&] { return tail_.force(overlap); }, V(0));
  }
  COHESIVE_HD Scalar elastic_force(Scalar overlap, const history_type& = {}) const noexcept {
    return adhesive_force<Scalar>(overlap);
  }

  const params& parameters() const noexcept { return p_; }
  /// f_0: the adhesion the Coulomb limits are built on, and the largest pull.
  COHESIVE_HD Scalar adhesion() const noexcept { return p_.adhesion; }
  Scalar pull_off_force() const noexcept { return p_.adhesion; }
  /// r = f_0/k_a.
  COHESIVE_HD Scalar interaction_range() const noexcept { return tail_.range; }
  /// f_0 δ + f_0²/(2k_a) for δ ≥ 0, ½k_a(δ + r)² on the tail, 0 beyond.
  Scalar separation_work(Scalar overlap, const history_type& = {}) const noexcept {
    return engaged(overlap) ? tail_.work(overlap) : Scalar(0);
  }
  /// The work the tail does between δ = −r and touch: f_0²/(2k_a).
  Scalar tail_work() const noexcept { return tail_.work(Scalar(0)); }

 private:
  params p_;
  detail::pull_with_tail<Scalar> tail_;
};

/// The irreversible adhesion's state on a value type V: `touched` is 1 once the pair has
/// touched, until it separates beyond the range; `{}` is a pair that has not touched.
template <class V>
struct irreversible_adhesion_history {
  V touched = V(0);
};

/// The history where a lane mask holds, {} elsewhere (detail::reset_where_not).
template <class Mask, class V>
COHESIVE_HD COHESIVE_INLINE irreversible_adhesion_history<V> keep_history(
    const Mask& on, const irreversible_adhesion_history<V>& h) noexcept {
  return {keep(on, h.touched)};
}

/// The irreversible adhesion: the same force once the pair has touched (δ > 0), held on the
/// tail until δ ≤ −f_0/k_a; nothing on approach.
template <class Scalar = double>
class irreversible_adhesion
    : public detail::scalar_kernels<irreversible_adhesion<Scalar>, Scalar,
                                    irreversible_adhesion_history<Scalar>> {
 public:
  using scalar_type = Scalar;
  struct params {
    Scalar adhesion;   ///< f_0 [force], > 0
    Scalar stiffness;  ///< k_a [force/length], > 0
  };
  using params_type = params;
  /// `touched` is 1 once the pair has touched, until it separates beyond the range.
  using history_type = irreversible_adhesion_history<Scalar>;
  template <class V>
  using history_of = irreversible_adhesion_history<V>;

  static parameter_check check(const params& p) noexcept {
    return detail::pull_with_tail<Scalar>::check("irreversible_adhesion", p.adhesion, p.stiffness);
  }
  explicit irreversible_adhesion(const params& p)
      : irreversible_adhesion(p, detail::unchecked_t{}) {
    detail::throw_if_invalid(check(p));
  }
  irreversible_adhesion(Scalar adhesion, Scalar stiffness)
      : irreversible_adhesion(params{adhesion, stiffness}) {}
  COHESIVE_HD irreversible_adhesion(const params& p, detail::unchecked_t) noexcept
      : p_(p), tail_{p.adhesion, p.stiffness, p.adhesion / p.stiffness} {}

  /// Touched before: δ > −r; else δ > 0 (a mask for lanes).
  template <class V>
  COHESIVE_HD COHESIVE_INLINE auto engaged(const V& overlap,
                                           const irreversible_adhesion_history<V>& h) const noexcept {
    return detail::held_contact(h.touched, overlap, V(-tail_.range));
  }
  COHESIVE_HD bool engaged(Scalar overlap, const history_type& h) const noexcept {
    return engaged<Scalar>(overlap, h);
  }
  template <class V>
  COHESIVE_HD COHESIVE_INLINE auto touching(const V& overlap,
                                            const irreversible_adhesion_history<V>&) const noexcept {
    return V(0) < overlap;
  }
  COHESIVE_HD bool touching(Scalar overlap, const history_type& h = {}) const noexcept {
    return touching<Scalar>(overlap, h);
  }

  /// N_adh(δ) where the part acts (touched set), else 0 (the history reset).
  template <class V>
  COHESIVE_HD COHESIVE_INLINE normal_force_parts<V> force_parts(
      const V& overlap, const V& /*rate*/, const V& /*mass*/,
      irreversible_adhesion_history<V>& h) const noexcept {
    const auto on = engaged(overlap, h);
    const V el = detail::when(on, [&] { return tail_.force(overlap); }, V(0));
    h.touched = detail::when(on, [] { return V(1); }, V(0));
    return {el, el, V(0)};
  }
  template <class V>
  COHESIVE_HD COHESIVE_INLINE V force(const V& overlap, const V& rate, const V& mass,
                                      irreversible_adhesion_history<V>& h) const noexcept {
    return force_parts(overlap, rate, mass, h).total;
  }
  using scalar_base = detail::scalar_kernels<irreversible_adhesion<Scalar>, Scalar,
                                             irreversible_adhesion_history<Scalar>>;
  using scalar_base::force;
  using scalar_base::force_parts;

  COHESIVE_HD Scalar elastic_force(Scalar overlap, const history_type& h = {}) const noexcept {
    return engaged(overlap, h) ? tail_.force(overlap) : Scalar(0);
  }

  const params& parameters() const noexcept { return p_; }
  COHESIVE_HD Scalar adhesion() const noexcept { return p_.adhesion; }
  Scalar pull_off_force() const noexcept { return p_.adhesion; }
  COHESIVE_HD Scalar interaction_range() const noexcept { return tail_.range; }
  /// As reversible_adhesion where the part acts with history h (a fresh pair at δ > 0 will be
  /// held down to −r), 0 elsewhere.
  Scalar separation_work(Scalar overlap, const history_type& h = {}) const noexcept {
    return engaged(overlap, h) ? tail_.work(overlap) : Scalar(0);
  }

 private:
  params p_;
  detail::pull_with_tail<Scalar> tail_;
};

/// The contact area of the overlap-area cohesion.
enum class sjkr_area {
  lens,    ///< π a², the circle of intersection of the two spheres (LIGGGHTS `sjkr`)
  linear,  ///< 2π(2R*)δ (LIGGGHTS `sjkr2`): twice the lens area at small overlap
};

/// The overlap-area cohesion −k_coh A(δ) for δ > 0 (stateless).
template <class Scalar = double>
class sjkr_cohesion : public detail::elastic_only_kernels<sjkr_cohesion<Scalar>, Scalar> {
 public:
  using scalar_type = Scalar;
  struct params {
    Scalar cohesion_energy_density;  ///< k_coh [energy/volume], > 0
    Scalar radius_i;                 ///< R_i [length], > 0
    Scalar radius_j;                 ///< R_j [length], > 0
    sjkr_area area = sjkr_area::lens;
  };
  using params_type = params;
  using history_type = stateless_history;

  static parameter_check check(const params& p) noexcept {
    return detail::first_violation(
        {detail::require_positive_finite("sjkr_cohesion", "cohesion_energy_density",
                                         p.cohesion_energy_density),
         detail::require_positive_finite("sjkr_cohesion", "radius_i", p.radius_i),
         detail::require_positive_finite("sjkr_cohesion", "radius_j", p.radius_j),
         detail::require(std::isfinite(p.radius_i + p.radius_j), "sjkr_cohesion", "radius_j",
                         p.radius_j, "gives R_i + R_j beyond the range of the type"),
         detail::require(p.area == sjkr_area::lens || p.area == sjkr_area::linear,
                         "sjkr_cohesion", "area", static_cast<int>(p.area),
                         "must be lens or linear")});
  }
  explicit sjkr_cohesion(const params& p) : sjkr_cohesion(p, detail::unchecked_t{}) {
    detail::throw_if_invalid(check(p));
  }
  COHESIVE_HD sjkr_cohesion(const params& p, detail::unchecked_t) noexcept : p_(p) {
    sum_ = p.radius_i + p.radius_j;
    small_ = detail::min(p.radius_i, p.radius_j);
    large_ = detail::max(p.radius_i, p.radius_j);
    // R* = R_iR_j/(R_i + R_j), as small (large/sum): no overflow of the product.
    effective_radius_ = small_ * (large_ / sum_);
  }

  // Kernels: force and force_parts from adhesive_force (detail::elastic_only_kernels).

  /// −k_coh A(δ) for δ > 0, else 0; V the scalar or lanes.
  template <class V>
  COHESIVE_HD COHESIVE_INLINE V adhesive_force(const V& overlap) const noexcept {
    return detail::when(V(0) < overlap,
                        [&] { return -(V(p_.cohesion_energy_density) * area(overlap)); }, V(0));
  }
  COHESIVE_HD Scalar elastic_force(Scalar overlap, const history_type& = {}) const noexcept {
    return adhesive_force<Scalar>(overlap);
  }

  /// A(δ) (0 for δ ≤ 0 or NaN). The lens as
  /// (π/4) δ(2(R_i + R_j) − δ)(2 min R − δ)(2 max R − δ)/(R_i + R_j − δ)²: the same product with
  /// each difference of squares factored, so that nothing cancels at small δ, and multiplied in
  /// an order that cannot overflow where the area is finite. V the scalar or lanes.
  template <class V, std::enable_if_t<detail::is_value_of<V, Scalar>, int> = 0>
  COHESIVE_HD COHESIVE_INLINE V area(const V& overlap) const noexcept {
    const Scalar pi = detail::pi<Scalar>();
    if (p_.area == sjkr_area::linear)
      return detail::when(
          V(0) < overlap, [&] { return V(Scalar(4) * pi * effective_radius_) * overlap; }, V(0));
    return detail::when(V(0) < overlap && overlap < V(Scalar(2) * small_), [&] {
      const V r = V(sum_) - overlap;
      // a² = δ (S − δ/2)/r · 2(m − δ/2)(M − δ/2)/r: ratios near 1 first, and halves rather
      // than doubles, so that nothing overflows where a² is finite (a wall, M near the maximum).
      const V h = overlap / V(2);
      const V a2 =
          (overlap * ((V(sum_) - h) / r)) * (V(2) * (V(small_) - h) * ((V(large_) - h) / r));
      return V(pi) * a2;
    }, V(0));
  }
  COHESIVE_HD Scalar area(Scalar overlap) const noexcept { return area<Scalar>(overlap); }

  const params& parameters() const noexcept { return p_; }
  /// No constant pull (0); with_adhesion finds the pull-off of the sum instead.
  COHESIVE_HD Scalar adhesion() const noexcept { return Scalar(0); }
  /// R* = R_iR_j/(R_i + R_j).
  Scalar effective_radius() const noexcept { return effective_radius_; }
  /// The largest overlap with a meaning: 2 min(R_i, R_j) (the lens closes there).
  Scalar overlap_limit() const noexcept { return Scalar(2) * small_; }
  /// dA/dδ at δ = 0+: 2πR* (lens) or 4πR* (linear).
  Scalar area_slope() const noexcept {
    const Scalar pi = detail::pi<Scalar>();
    return (p_.area == sjkr_area::linear ? Scalar(4) : Scalar(2)) * pi * effective_radius_;
  }

 private:
  params p_;
  Scalar sum_ = Scalar(0), small_ = Scalar(0), large_ = Scalar(0), effective_radius_ = Scalar(0);
};

}  // namespace cohesive
