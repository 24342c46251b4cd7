// cohesive/liquid_bridge.hpp: the capillary (and optional lubrication) force of a pendular
// liquid bridge, an adhesion part to add to a repulsive law with `with_adhesion` (adhesive.hpp).
//
// V the bridge volume, γ_l the liquid's surface tension, θ the contact angle (radians), R the
// radius of the capillary formulas, s = −δ the separation (gap) and F_0 = 2πRγ_l cos θ. The force
// is N_cap = −F(s) ≤ 0 (positive is repulsive in this library):
//
//   willett      F = F_0/(1 + 2.1 S⁺ + 10 S⁺²),  S⁺ = (s/2) sqrt(R/V)
//                                        (Willett et al., Langmuir 16 (2000) 9396, Eq. 12–13)
//   rabinovich   F = F_0/(1 + H/(2d_sp)) + 2πRγ_l sin α sin(θ + α),  H = s,
//                d_sp = (H/2)[−1 + sqrt(1 + 2V/(πRH²))],  α = sqrt(2 d_sp/R)
//                                        (Rabinovich et al., Langmuir 21 (2005) 10992, Eq. 19, 20, A3)
//                d_sp written as (V/(πR))/(H + sqrt(H² + 2V/(πR))): the same number without the
//                cancellation at large H, and sqrt(V/(2πR)) at H = 0, where the neck term
//                2πRγ_l sin α_0 sin(θ + α_0) stays: the published "F_0 at H = 0" drops it,
//                an O(α_0(α_0 + θ)) correction, α_0² = sqrt(2/π) sqrt(V/R³), that is not small
//                (5.7 % for V/R³ = 1e-3, θ = 0.2); keeping it makes F continuous at s = 0+.
//   rupture      s_c = (1 + θ/2) V^{1/3}   (Lian, Thornton & Adams, J. Colloid Interface Sci.
//                                          161 (1993) 138)
//   in contact   (δ > 0) F = F(0), constant: F_0 for willett, as MercuryDPM and Willett et al.
//
// Formation and rupture: the bridge forms when the grains touch (δ > 0) and holds until s ≥ s_c
// (history `formed`, reset at rupture); a pair approaching from afar feels nothing. At rupture
// the force drops from F(s_c) to 0 (a physical jump: the bridge snaps).
//
// R for two spheres: the capillary formulas are written for two equal spheres of radius R (or a
// sphere of radius R on a plane); for unequal spheres the Derjaguin approximation (Willett et al.
// 2000) replaces R by the harmonic mean 2R_iR_j/(R_i + R_j) = 2R*, NOT by R* = R_iR_j/(R_i + R_j):
// at contact F = 2π(2R*)γ_l cos θ = 4πR*γ_l cos θ, i.e. 2πRγ_l cos θ for equal spheres of radius R.
// `from_radii(R_i, R_j, ...)` sets R = 2R* and R* for the lubrication part; for a sphere of radius
// R_1 on a wall set radius = effective_radius = R_1. (Using R* in the capillary formula halves
// the force at contact.)
//
// Lubrication (optional, η > 0): the squeeze-film force of two spheres across a gap h,
//   N_visc = 6πηR*² δ̇ / max(s, h_min)
//   (Reynolds' squeeze film; Nase et al., Powder Technol. 116 (2001) 214; Shi & McCarthy, Powder
//   Technol. 184 (2008) 64, who write F = 6πηR* v/h with the DIMENSIONLESS gap h = s/R*)
// positive (repulsive) on approach, δ̇ > 0. h_min is a LENGTH here (the gap below which the
// film is cut off, roughness): the formula 6πηR*v/h is dimensionally a force only with h = s/R*.
// In contact (s ≤ 0) the gap is h_min. The viscous force acts only while the bridge exists.
//
// Validity: the bridge must be pendular, α_0 = (2V/(πR³))^{1/4} < π/2 at contact (V/R³ < 9.6;
// the fits themselves were built from far smaller bridges); the constructor rejects
// larger volumes, naming `volume`.
//
// Friction: `touching` is δ > 0: the bridge pulls across a gap without friction (contact.hpp).
//
// Kernels written once on a value type V (the scalar, or detail::lanes for the batch drivers);
// the sines of Rabinovich's neck term are std::sin lane by lane, so that lanes and scalar give
// the same bits.
//
// Out of domain: the kernels are total. NaN δ gives 0 and resets the history; δ = +inf gives
// −F(0); a NaN or infinite δ̇ with η > 0 gives a NaN or infinite viscous part, as any dashpot.
#pragma once

#include <cmath>
#include <limits>

#include "config.hpp"
#include "errors.hpp"
#include "math.hpp"
#include "normal_law.hpp"

namespace cohesive {

/// The capillary force law of a liquid bridge.
enum class capillary_model {
  willett,     ///< Willett et al., Langmuir 16 (2000) 9396, Eq. 12–13
  rabinovich,  ///< Rabinovich et al., Langmuir 21 (2005) 10992, Eq. 19, 20, A3
};

/// The bridge's state on a value type V: `formed` is 1 while the bridge exists; `{}` is a pair
/// with no bridge.
template <class V>
struct liquid_bridge_history {
  V formed = V(0);
};

/// The history where a lane mask holds, {} elsewhere (detail::reset_where_not).
template <class Mask, class V>
COHESIVE_HD COHESIVE_INLINE liquid_bridge_history<V> keep_history(
    const Mask& on, const liquid_bridge_history<V>& h) noexcept {
  return {keep(on, h.formed)};
}

template <class Scalar = double>
class liquid_bridge
    : public detail::scalar_kernels<liquid_bridge<Scalar>, Scalar, liquid_bridge_history<Scalar>> {
 public:
  using scalar_type = Scalar;

  struct params {
    Scalar volume;             ///< V [length³], > 0
    Scalar surface_tension;    ///< γ_l [force/length], > 0
    Scalar contact_angle;      ///< θ [rad], in [0, π/2]
    Scalar radius;             ///< R of the capillary formula [length], > 0: 2R* for two spheres
    capillary_model model = capillary_model::willett;
    Scalar viscosity = Scalar(0);         ///< η [pressure·time], >= 0; 0: no lubrication
    Scalar effective_radius = Scalar(0);  ///< R* [length] of the lubrication force; > 0 if η > 0
    Scalar minimum_gap = Scalar(0);       ///< h_min [length]; > 0 if η > 0
  };
  using params_type = params;

  /// `formed` is 1 while the bridge exists.
  using history_type = liquid_bridge_history<Scalar>;
  template <class V>
  using history_of = liquid_bridge_history<V>;

  static parameter_check check(const params& p) noexcept {
    const char* law = "liquid_bridge";
    const bool viscous = p.viscosity > Scalar(0);
    return detail::first_violation(
        {detail::require_positive_finite(law, "volume", p.volume),
         detail::require_positive_finite(law, "surface_tension", p.surface_tension),
         detail::require(p.contact_angle >= Scalar(0) &&
                             p.contact_angle <= detail::pi<Scalar>() / Scalar(2),
                         law, "contact_angle", p.contact_angle,
                         "must be in [0, pi/2] radians (a wetting liquid)"),
         detail::require_positive_finite(law, "radius", p.radius),
         detail::require(p.model == capillary_model::willett ||
                             p.model == capillary_model::rabinovich,
                         law, "model", static_cast<int>(p.model), "must be willett or rabinovich"),
         detail::require_nonnegative_finite(law, "viscosity", p.viscosity),
         detail::require(!viscous || (std::isfinite(p.effective_radius) &&
                                      p.effective_radius > Scalar(0)),
                         law, "effective_radius", p.effective_radius,
                         "must be positive and finite when viscosity > 0"),
         detail::require(!viscous || (std::isfinite(p.minimum_gap) && p.minimum_gap > Scalar(0)),
                         law, "minimum_gap", p.minimum_gap,
                         "must be positive and finite when viscosity > 0"),
         detail::require(std::isfinite(scales(p).force0) && std::isfinite(scales(p).rupture) &&
                             scales(p).rupture > Scalar(0),
                         law, "volume", p.volume,
                         "gives a force 2πRγ_l cos θ or rupture distance beyond the range of the "
                         "type"),
         detail::require(pendular(p), law, "volume", p.volume,
                         "must leave the bridge pendular: the half-filling angle at contact, "
                         "(2V/(πR³))^{1/4}, must be below π/2")});
  }

  explicit liquid_bridge(const params& p) : liquid_bridge(p, detail::unchecked_t{}) {
    detail::throw_if_invalid(check(p));
  }
  COHESIVE_HD liquid_bridge(const params& p, detail::unchecked_t) noexcept : p_(p) {
    const derived d = scales(p);
    f0_ = d.force0;
    rupture_ = d.rupture;
    willett_scale_ = d.willett_scale;
    rab_c2_ = d.rab_c2;
    viscous_ = p.viscosity > Scalar(0) ? Scalar(6) * detail::pi<Scalar>() * p.viscosity *
                                             p.effective_radius * p.effective_radius
                                       : Scalar(0);
    contact_force_ = capillary(Scalar(0));
  }

  /// Two spheres of radii R_i, R_j: R = 2R_iR_j/(R_i + R_j) (the harmonic mean, Derjaguin) in the
  /// capillary formula and R* = R_iR_j/(R_i + R_j) in the lubrication force. Validates.
  static liquid_bridge from_radii(Scalar radius_i, Scalar radius_j, Scalar volume,
                                  Scalar surface_tension, Scalar contact_angle,
                                  capillary_model model = capillary_model::willett,
                                  Scalar viscosity = Scalar(0), Scalar minimum_gap = Scalar(0)) {
    detail::throw_if_invalid(detail::first_violation(
        {detail::require_positive_finite("liquid_bridge", "radius_i", radius_i),
         detail::require_positive_finite("liquid_bridge", "radius_j", radius_j)}));
    const Scalar lo = detail::min(radius_i, radius_j), hi = detail::max(radius_i, radius_j);
    const Scalar r_star = lo * (hi / (lo + hi));
    return liquid_bridge(params{volume, surface_tension, contact_angle, Scalar(2) * r_star, model,
                                viscosity, r_star, minimum_gap});
  }

  // ---- kernels -------------------------------------------------------------------------

  /// Formed: s < s_c; not formed: δ > 0 (false for NaN; a mask for lanes).
  template <class V>
  COHESIVE_HD COHESIVE_INLINE auto engaged(const V& overlap,
                                           const liquid_bridge_history<V>& h) const noexcept {
    return detail::held_contact(h.formed, overlap, V(-rupture_));
  }
  COHESIVE_HD bool engaged(Scalar overlap, const history_type& h) const noexcept {
    return engaged<Scalar>(overlap, h);
  }
  /// The grains touch only for δ > 0.
  template <class V>
  COHESIVE_HD COHESIVE_INLINE auto touching(const V& overlap,
                                            const liquid_bridge_history<V>&) const noexcept {
    return V(0) < overlap;
  }
  COHESIVE_HD bool touching(Scalar overlap, const history_type& h = {}) const noexcept {
    return touching<Scalar>(overlap, h);
  }

  /// −F(s) + 6πηR*² δ̇/max(s, h_min) while the bridge exists (forming it at δ > 0), else 0 and
  /// the history reset.
  template <class V>
  COHESIVE_HD COHESIVE_INLINE normal_force_parts<V> force_parts(
      const V& overlap, const V& overlap_rate, const V& /*effective_mass*/,
      liquid_bridge_history<V>& h) const noexcept {
    using detail::max;
    const auto on = engaged(overlap, h);
    const normal_force_parts<V> n = detail::when(on, [&] {
      const V el = -force_at(overlap, on);
      // (no viscous part where η = 0 or δ̇ = 0: never 0·inf)
      const V damp = viscous_ > Scalar(0)
                         ? detail::when(!(overlap_rate == V(0)), [&] {
                             return V(viscous_) * overlap_rate / max(-overlap, V(p_.minimum_gap));
                           }, V(0))
                         : V(0);
      return normal_force_parts<V>{el + damp, el, damp};
    });
    h.formed = detail::when(on, [] { return V(1); }, V(0));
    return n;
  }
  template <class V>
  COHESIVE_HD COHESIVE_INLINE V force(const V& overlap, const V& overlap_rate,
                                      const V& effective_mass,
                                      liquid_bridge_history<V>& h) const noexcept {
    return force_parts(overlap, overlap_rate, effective_mass, h).total;
  }
  using scalar_base =
      detail::scalar_kernels<liquid_bridge<Scalar>, Scalar, liquid_bridge_history<Scalar>>;
  using scalar_base::force;
  using scalar_base::force_parts;
  /// −F(s) where the bridge acts with history h, else 0.
  COHESIVE_HD Scalar elastic_force(Scalar overlap, const history_type& h = {}) const noexcept {
    return engaged(overlap, h) ? -force_at(overlap) : Scalar(0);
  }

  /// F(s) ≥ 0, the capillary pull at separation s = −δ (F(0) in contact), by the chosen model;
  /// no rupture applied.
  COHESIVE_HD Scalar capillary_force(Scalar separation) const noexcept {
    return separation > Scalar(0) ? capillary(separation) : contact_force_;
  }

  // ---- parameters and analysis ---------------------------------------------------------

  const params& parameters() const noexcept { return p_; }
  /// F(0): the constant pull in contact, the adhesion of the Coulomb limits.
  COHESIVE_HD Scalar adhesion() const noexcept { return contact_force_; }
  /// The largest pull: F(0) (F decreases with s).
  Scalar pull_off_force() const noexcept { return contact_force_; }
  /// 2πRγ_l cos θ.
  Scalar reference_force() const noexcept { return f0_; }
  /// s_c = (1 + θ/2) V^{1/3}.
  COHESIVE_HD Scalar rupture_distance() const noexcept { return rupture_; }
  COHESIVE_HD Scalar interaction_range() const noexcept { return rupture_; }
  /// d_sp(H) of Rabinovich et al. (2005, Eq. 20), the immersion depth at gap H ≥ 0.
  Scalar immersion_depth(Scalar gap) const noexcept {
    using std::sqrt;
    const Scalar H = detail::max(gap, Scalar(0));
    return rab_c2_ / Scalar(2) / (H + sqrt(H * H + rab_c2_));
  }

  /// The work to pull the pair from δ to rupture: F(0) δ⁺ + ∫_{max(s,0)}^{s_c} F ds (willett in
  /// closed form, rabinovich by a 32-panel Gauss–Legendre quadrature); 0 where the bridge does
  /// not act with history h.
  Scalar separation_work(Scalar overlap, const history_type& h = {}) const noexcept {
    if (!engaged(overlap, h)) return Scalar(0);
    const Scalar s0 = detail::max(-overlap, Scalar(0));
    const Scalar in_contact = overlap > Scalar(0) ? contact_force_ * overlap : Scalar(0);
    return in_contact + gap_work(s0, rupture_);
  }

  /// ∫_{s1}^{s2} F ds for 0 ≤ s1 ≤ s2.
  Scalar gap_work(Scalar s1, Scalar s2) const noexcept {
    using std::atan;
    using std::sqrt;
    if (!(s2 > s1)) return Scalar(0);
    if (p_.model == capillary_model::willett) {
      // ∫ dx/(10x² + 2.1x + 1) = (2/√D) atan((20x + 2.1)/√D), D = 40 − 2.1² (> 0), x = κ s;
      // the difference of two atans as one atan (both arguments positive).
      const Scalar b = Scalar(21) / Scalar(10);
      const Scalar root = sqrt(Scalar(40) - b * b);
      const Scalar u1 = (Scalar(20) * willett_scale_ * s1 + b) / root;
      const Scalar u2 = (Scalar(20) * willett_scale_ * s2 + b) / root;
      const Scalar du = Scalar(20) * willett_scale_ * (s2 - s1) / root;
      return f0_ / willett_scale_ * (Scalar(2) / root) * atan(du / (Scalar(1) + u1 * u2));
    }
    // The integrand varies on the scale sqrt(2V/(πR)) near s = 0, far below s_c for small
    // bridges: panels graded quadratically, s = s1 + (s2 − s1) t², ds = 2(s2 − s1) t dt.
    constexpr int panels = 32;
    const Scalar x[5] = {Scalar(0), Scalar(-0.5384693101056831L), Scalar(0.5384693101056831L),
                         Scalar(-0.9061798459386640L), Scalar(0.9061798459386640L)};
    const Scalar w[5] = {Scalar(0.5688888888888889L), Scalar(0.4786286704993665L),
                         Scalar(0.4786286704993665L), Scalar(0.2369268850561891L),
                         Scalar(0.2369268850561891L)};
    const Scalar span = s2 - s1, width = Scalar(1) / Scalar(panels);
    Scalar sum = Scalar(0);
    for (int p = 0; p < panels; ++p) {
      const Scalar mid = (Scalar(p) + Scalar(0.5)) * width;
      for (int k = 0; k < 5; ++k) {
        const Scalar t = mid + x[k] * width / Scalar(2);
        sum += w[k] * (Scalar(2) * t) * capillary(s1 + span * (t * t));
      }
    }
    return sum * span * width / Scalar(2);
  }

 private:
  struct derived {
    Scalar force0, rupture, willett_scale, rab_c2;
  };
  COHESIVE_HD static derived scales(const params& p) noexcept {
    using std::cbrt;
    using std::cos;
    using std::sqrt;
    const Scalar pi = detail::pi<Scalar>();
    // sqrt(R/V)/2, as (1/2) sqrt(R) / sqrt(V): no overflow of R/V for tiny bridges.
    return {Scalar(2) * pi * p.radius * p.surface_tension * cos(p.contact_angle),
            (Scalar(1) + p.contact_angle / Scalar(2)) * cbrt(p.volume),
            sqrt(p.radius) / sqrt(p.volume) / Scalar(2),
            Scalar(2) * (p.volume / (pi * p.radius))};
  }

  /// The half-filling angle at contact α_0 = (2V/(πR³))^{1/4} (Rabinovich's α at H = 0) below
  /// π/2, with 2V/(πR) and sqrt(R/V) representable: a pendular bridge, the regime both fits are
  /// written for (and where the kernels stay finite).
  static bool pendular(const params& p) noexcept {
    const derived d = scales(p);
    const Scalar a4 = d.rab_c2 / p.radius / p.radius;  // α_0⁴
    const Scalar right = detail::pi<Scalar>() / Scalar(2);
    return std::isfinite(d.rab_c2) && d.rab_c2 > Scalar(0) && std::isfinite(d.willett_scale) &&
           d.willett_scale > Scalar(0) && a4 < right * right * right * right;
  }

  /// F(s) for s ≥ 0 by the chosen model; V the scalar or lanes.
  template <class V>
  COHESIVE_HD COHESIVE_INLINE V capillary(const V& s) const noexcept {
    using std::sin;
    using std::sqrt;
    if (p_.model == capillary_model::willett) {
      const V x = V(willett_scale_) * s;
      return V(f0_) / (V(1) + x * (V(Scalar(21) / Scalar(10)) + V(10) * x));
    }
    // H/(2 d_sp) = H (H + sqrt(H² + c2)) / c2, c2 = 2V/(πR); α = sqrt(2 d_sp/R).
    const V q = sqrt(s * s + V(rab_c2_));
    const V d = V(rab_c2_ / Scalar(2)) / (s + q);
    const V ratio = s * ((s + q) / V(rab_c2_));
    const V alpha = sqrt(V(2) * d / V(p_.radius));
    const V neck = V(Scalar(2) * detail::pi<Scalar>() * p_.radius * p_.surface_tension) *
                   sin(alpha) * sin(V(p_.contact_angle) + alpha);
    return V(f0_) / (V(1) + ratio) + neck;
  }
  /// F at overlap δ: F(−δ) across a gap, F(0) in contact. Lanes of the Rabinovich model compute
  /// F(s) only where some lane in `active` lies across a gap (its sines cost as much in lanes as
  /// in the scalar code; Willett's F(s) costs less than the branch); the other lanes' values are
  /// not used.
  template <class V, class Mask = bool>
  COHESIVE_HD COHESIVE_INLINE V force_at(const V& overlap, const Mask& active = true) const noexcept {
    const auto gap = overlap < V(0);
    if constexpr (detail::is_lanes<V>::value) {
      if (p_.model == capillary_model::rabinovich && !any(gap && active))
        return V(contact_force_);
    } else {
      (void)active;
    }
    return detail::when(gap, [&] { return capillary(-overlap); }, V(contact_force_));
  }

  params p_;
  Scalar f0_ = Scalar(0), rupture_ = Scalar(0), willett_scale_ = Scalar(0), rab_c2_ = Scalar(0);
  Scalar viscous_ = Scalar(0), contact_force_ = Scalar(0);
};

}  // namespace cohesive
