// cohesive/jkr.hpp: the full JKR normal law (Johnson, Kendall & Roberts, Proc. R. Soc. Lond. A
// 324 (1971) 301), as LAMMPS's `pair_style granular ... jkr` normal model.
//
// With a the contact radius, γ the surface energy of ONE surface (w = 2γ the work of adhesion),
// E* the effective modulus and R* the effective radius:
//
//   N_el(a) = 4E*a³/(3R*) − 4 sqrt(πγE*a³)     (JKR Eq. 3 solved for P, with their K = 4E*/3
//                                                and their γ the work of adhesion w = 2γ here;
//                                                = 4E*a³/(3R*) − sqrt(8πwE*a³))
//   δ(a)    = a²/R* − 2 sqrt(πγa/E*)           (the JKR approach, = a²/R* − sqrt(2πwa/E*))
//   N       = N_el + η_n0 m_eff a δ̇           (LAMMPS `damping viscoelastic`)
//
// Reduced variables: F_c = 3πγR* (the fixed-load pull-off, where the root of JKR Eq. 3
// vanishes), a_c³ = 9πγR*²/(4E*) (the contact radius there), δ_c = a_c²/(3R*), y = sqrt(a/a_c):
//
//   δ/δ_c = 3y⁴ − 4y,   N_el/F_c = y⁶ − 2y³.
//
// Landmarks (checked in tests/unit/test_jkr.cpp): first touch δ = 0 at y³ = 4/3, N_el = −(8/9)F_c;
// equilibrium N_el = 0 at y³ = 2, δ = 4^{2/3} δ_c; force minimum −F_c at y = 1, δ = −δ_c;
// dδ/da = 0 (the end of the stable branch) at y³ = 1/3, δ = −3^{2/3} δ_c, N_el = −(5/9) F_c.
//
// History: the contact forms when δ > 0 and is held (while δ stays above the detachment
// overlap) on the stable branch; it breaks, and the history resets, below the detachment
// overlap: −δ_c (jkr_detachment::force_minimum, LAMMPS) or −3^{2/3} δ_c
// (jkr_detachment::displacement_limit, Thornton & Ning, Powder Technol. 99 (1998) 154). A
// contact never forms at δ ≤ 0.
//
// γ must be positive: with γ = 0 the reduced variables degenerate (δ_c = 0); use a Hertz law.
//
// Kernels written once on a value type V (the scalar, or detail::lanes for the batch drivers):
// the scalar code branches (δ/δ_c above 1000 or not; the contact held or not), lanes compute
// both sides and select; the cube root of Cardano's formula is std::cbrt lane by lane, so that
// lanes and scalar give the same bits.
//
// Out of domain: the kernels are total: NaN δ gives 0 and resets the history, δ = +inf gives
// N_el = +inf (and a NaN total where the dashpot, at an infinite radius, pulls); the dashpot is 0 where η_n0, η_n0 m_eff δ̇ or a is 0 (also by underflow), so finite
// inputs never give NaN. N_el = F_c y³(y³ − 2) is multiplied in the order that stays finite
// wherever the product is (tiny F_c with huge y, huge F_c at y³ = 2).
#pragma once

#include <cmath>
#include <limits>

#include "config.hpp"
#include "errors.hpp"
#include "material.hpp"
#include "math.hpp"
#include "normal_law.hpp"

namespace cohesive {

/// Where a formed JKR contact breaks.
enum class jkr_detachment {
  force_minimum,       ///< at δ = −δ_c, where the tension is largest (fixed load; LAMMPS)
  displacement_limit,  ///< at δ = −3^{2/3} δ_c, the end of the stable branch (fixed grips)
};

/// The per-contact state on a value type V: `formed` is 1 while the contact holds, 0 otherwise;
/// `{}` is a pair not in contact.
template <class V>
struct jkr_history {
  V formed = V(0);
};

/// The history where a lane mask holds, {} elsewhere (detail::reset_where_not).
template <class Mask, class V>
COHESIVE_HD COHESIVE_INLINE jkr_history<V> keep_history(const Mask& on,
                                                       const jkr_history<V>& h) noexcept {
  return {keep(on, h.formed)};
}

template <class Scalar = double>
class jkr : public detail::scalar_kernels<jkr<Scalar>, Scalar, jkr_history<Scalar>> {
 public:
  using scalar_type = Scalar;

  struct params {
    Scalar effective_modulus;     ///< E* [pressure], > 0
    Scalar effective_radius;      ///< R* [length], > 0
    Scalar surface_energy;        ///< γ of ONE surface [energy/area], > 0 (pull-off 3πγR*)
    Scalar damping = Scalar(0);   ///< η_n0 [1/(time length)], >= 0: force η_n0 m_eff a δ̇
    jkr_detachment detachment = jkr_detachment::force_minimum;
  };
  using params_type = params;

  /// `formed` is 1 while the contact holds, 0 otherwise; `{}` is a pair not in contact.
  using history_type = jkr_history<Scalar>;
  template <class V>
  using history_of = jkr_history<V>;

  static parameter_check check(const params& p) noexcept {
    return detail::first_violation(
        {detail::require_positive_finite("jkr", "effective_modulus", p.effective_modulus),
         detail::require_positive_finite("jkr", "effective_radius", p.effective_radius),
         detail::require_positive_finite("jkr", "surface_energy", p.surface_energy),
         detail::require_nonnegative_finite("jkr", "damping", p.damping),
         detail::require(p.detachment == jkr_detachment::force_minimum ||
                             p.detachment == jkr_detachment::displacement_limit,
                         "jkr", "detachment", static_cast<int>(p.detachment),
                         "must be force_minimum or displacement_limit"),
         detail::require(std::isfinite(scales(p).delta_c) && scales(p).delta_c > Scalar(0) &&
                             std::isfinite(scales(p).force_c) && scales(p).force_c > Scalar(0),
                         "jkr", "surface_energy", p.surface_energy,
                         "gives a pull-off force 3πγR* or length δ_c beyond the range of the type")});
  }

  explicit jkr(const params& p) : jkr(p, detail::unchecked_t{}) {
    detail::throw_if_invalid(check(p));
  }
  /// Without validation (parameters derived from validated material constants).
  COHESIVE_HD jkr(const params& p, detail::unchecked_t) noexcept : p_(p) {
    const reduced s = scales(p);
    a_c_ = s.a_c;
    delta_c_ = s.delta_c;
    f_c_ = s.force_c;
    det_ = p.detachment == jkr_detachment::displacement_limit ? -cbrt3_sq() : Scalar(-1);
  }

  /// Material constants from which each pair's law follows with its effective radius R*
  /// (pair_law.hpp), as LAMMPS's `jkr` model with `damping viscoelastic`: E*, the surface energy
  /// (γ of one surface, or w = 2γ as constructed: material.hpp), η_n0 and the detachment rule.
  struct material {
    Scalar effective_modulus;                   ///< E* [pressure], > 0
    surface_energy<Scalar> energy;              ///< γ of one surface, > 0 here
    Scalar viscoelastic_coefficient = Scalar(0);  ///< η_n0 [1/(time length)], >= 0
    jkr_detachment detachment = jkr_detachment::force_minimum;
  };
  static parameter_check check_material(const material& m) noexcept {
    return detail::first_violation(
        {detail::require_positive_finite("jkr", "effective_modulus", m.effective_modulus),
         detail::require_positive_finite("jkr", "surface_energy", m.energy.gamma()),
         detail::require_nonnegative_finite("jkr", "viscoelastic_coefficient",
                                            m.viscoelastic_coefficient),
         detail::require(m.detachment == jkr_detachment::force_minimum ||
                             m.detachment == jkr_detachment::displacement_limit,
                         "jkr", "detachment", static_cast<int>(m.detachment),
                         "must be force_minimum or displacement_limit")});
  }
  /// The law of a pair of effective radius R* (> 0, finite, with 3πγR* and δ_c representable:
  /// not checked here).
  COHESIVE_HD static jkr at_radius(const material& m, Scalar effective_radius) noexcept {
    return jkr(params{m.effective_modulus, effective_radius, m.energy.gamma(),
                      m.viscoelastic_coefficient, m.detachment},
               detail::unchecked_t{});
  }
  /// The same law for one R*, validated (the name every law of this library shares).
  static jkr from_material(const material& m, Scalar effective_radius) {
    detail::throw_if_invalid(check_material(m));
    return jkr(at_radius(m, effective_radius).parameters());
  }

  // ---- kernels ---------------------------------------------------------------------------

  /// Held: δ above the detachment overlap; not formed: δ > 0 (a mask for lanes).
  template <class V>
  COHESIVE_HD COHESIVE_INLINE auto engaged(const V& overlap, const jkr_history<V>& h) const noexcept {
    return detail::held_contact(h.formed, overlap, V(detachment_overlap()));
  }

  /// N = N_el(a) + η_n0 m_eff a δ̇ while engaged (the history set), else 0 (the history reset).
  template <class V>
  COHESIVE_HD COHESIVE_INLINE normal_force_parts<V> force_parts(const V& overlap,
                                                               const V& overlap_rate,
                                                               const V& effective_mass,
                                                               jkr_history<V>& h) const noexcept {
    const auto on = engaged(overlap, h);
    const normal_force_parts<V> n = detail::when(on, [&] {
      const V y = reduced_root(overlap / V(delta_c_));
      const V el = elastic_of(y * y * y);
      // No dashpot where η_n0, η_n0 m_eff δ̇ (underflowing) or a (where a_c underflows) is 0:
      // never inf·0.
      const V a = V(a_c_) * (y * y);
      const V c = p_.damping == Scalar(0) ? V(0) : V(p_.damping) * (effective_mass * overlap_rate);
      const V damp = detail::when(!(c == V(0)) && !(a == V(0)), [&] { return c * a; }, V(0));
      return normal_force_parts<V>{el + damp, el, damp};
    });
    h.formed = detail::when(on, [] { return V(1); }, V(0));
    return n;
  }
  template <class V>
  COHESIVE_HD COHESIVE_INLINE V force(const V& overlap, const V& overlap_rate,
                                      const V& effective_mass, jkr_history<V>& h) const noexcept {
    return force_parts(overlap, overlap_rate, effective_mass, h).total;
  }
  using scalar_base = detail::scalar_kernels<jkr<Scalar>, Scalar, jkr_history<Scalar>>;
  using scalar_base::force;
  using scalar_base::force_parts;
  /// The scalar signature of engaged (the contract's).
  COHESIVE_HD bool engaged(Scalar overlap, const history_type& h) const noexcept {
    return engaged<Scalar>(overlap, h);
  }

  /// N_el(δ) on the stable branch where the law acts with history h, else 0.
  COHESIVE_HD Scalar elastic_force(Scalar overlap, const history_type& h = {}) const noexcept {
    if (!engaged(overlap, h)) return Scalar(0);
    const Scalar y = reduced_root(overlap / delta_c_);
    const Scalar y3 = y * y * y;
    return elastic_of(y3);
  }

  /// The contact radius a(δ) = a_c y² on the stable branch (δ ≥ −3^{2/3} δ_c; below it, and for
  /// NaN, the radius at the end of the branch, a_c 3^{−2/3}). V the scalar or lanes.
  template <class V, std::enable_if_t<detail::is_value_of<V, Scalar>, int> = 0>
  COHESIVE_HD COHESIVE_INLINE V contact_radius(const V& overlap) const noexcept {
    const V y = reduced_root(overlap / V(delta_c_));
    return V(a_c_) * (y * y);
  }
  COHESIVE_HD Scalar contact_radius(Scalar overlap) const noexcept {
    return contact_radius<Scalar>(overlap);
  }

  /// The larger root y ≥ 3^{−1/3} of 3y⁴ − 4y = Δ (Δ = δ/δ_c), the stable branch; 3^{−1/3} for
  /// Δ ≤ −3^{2/3} or NaN, +inf for Δ = +inf. Ferrari: the resolvent cubic m³ + (Δ/3) m − 2/9 = 0
  /// by Cardano, y = ½[sqrt(2m) + sqrt(−2m + (8/3)/sqrt(2m))], then Newton on 3y⁴ − 4y − Δ
  /// (convex for y > 0: a step from either side of the root lands above it, and the iterates
  /// then fall monotonically). V the scalar or lanes.
  template <class V>
  COHESIVE_HD static V reduced_root(const V& delta) noexcept {
    using detail::max;
    using std::cbrt;
    const V y_min = V(Scalar(1) / cbrt(Scalar(3)));
    V y;
    if constexpr (detail::is_lanes<V>::value) {
      y = select(V(1000) < delta, large_root(delta), cardano_root(delta));
    } else {
      if (!(delta > -cbrt3_sq())) return y_min;
      if (!(delta - delta == Scalar(0))) return delta;  // +inf (NaN returned above)
      y = delta > Scalar(1000) ? large_root(delta) : cardano_root(delta);
    }
    for (int it = 0; it < 2; ++it) {
      const V y3 = y * y * y;
      const V slope = V(12) * y3 - V(4);
      const V residual = V(3) * (y3 * y) - V(4) * y - delta;
      const V next = y - residual / slope;
      y = detail::when(V(0) < slope && y_min <= next, [&] { return next; }, y);
    }
    y = max(y, y_min);
    if constexpr (detail::is_lanes<V>::value) {
      y = select(delta - delta == V(0), y, delta);  // +inf stays +inf, NaN goes on to …
      y = select(V(-cbrt3_sq()) < delta, y, y_min);  // … the end of the branch, as below it
    }
    return y;
  }

  // ---- parameters ----------------------------------------------------------------------

  const params& parameters() const noexcept { return p_; }
  COHESIVE_HD Scalar damping() const noexcept { return p_.damping; }
  jkr_detachment detachment() const noexcept { return p_.detachment; }

  // ---- closed-form analysis ------------------------------------------------------------

  /// δ_c = a_c²/(3R*) = (3π²γ²R*/(16 E*²))^{1/3}, computed as R* (a_c/R*)²/3.
  Scalar critical_overlap() const noexcept { return delta_c_; }
  /// a_c = (9πγR*²/(4E*))^{1/3}, the contact radius at the force minimum.
  Scalar critical_contact_radius() const noexcept { return a_c_; }
  /// The length unit of collision_law.hpp: δ_c.
  Scalar natural_length() const noexcept { return delta_c_; }

  /// F_c = 3πγR* (the fixed-load pull-off of JKR Eq. 3), the largest tension.
  COHESIVE_HD Scalar pull_off_force() const noexcept { return f_c_; }
  /// The adhesion of the Coulomb limit |N_el + 2 N_c| (Thornton 1991, as LAMMPS): F_c.
  COHESIVE_HD Scalar adhesion() const noexcept { return f_c_; }

  /// Where a formed contact breaks: −δ_c (force_minimum) or −3^{2/3} δ_c (displacement_limit).
  COHESIVE_HD Scalar detachment_overlap() const noexcept { return det_ * delta_c_; }
  /// The largest separation at which the law acts, −detachment_overlap().
  COHESIVE_HD Scalar interaction_range() const noexcept { return -detachment_overlap(); }
  /// Zero elastic force: y³ = 2, δ = 4^{2/3} δ_c.
  Scalar equilibrium_overlap() const noexcept {
    using std::cbrt;
    const Scalar c = cbrt(Scalar(4));
    return c * c * delta_c_;
  }

  /// dN_el/dδ on the stable branch = (F_c/δ_c) 3y²(y³ − 1)/(2(3y³ − 1)) (+inf at the branch end).
  Scalar stiffness_at(Scalar overlap) const noexcept {
    const Scalar y = reduced_root(overlap / delta_c_);
    const Scalar y3 = y * y * y;
    return f_c_ / delta_c_ * (Scalar(3) * y * y * (y3 - Scalar(1))) /
           (Scalar(2) * (Scalar(3) * y3 - Scalar(1)));
  }

  /// The quasi-static work to pull the pair apart from δ until the contact breaks at the
  /// detachment overlap, −∫_{δ_det}^{δ} N_el = F_c δ_c [G(y_det) − G(y)] with
  /// G(y) = (6/5)y¹⁰ − 4y⁷ + 2y⁴ (the antiderivative of (y⁶ − 2y³)(12y³ − 4)); 0 where the law
  /// does not act.
  Scalar separation_work(Scalar overlap, const history_type& h = {}) const noexcept {
    if (!engaged(overlap, h)) return Scalar(0);
    const Scalar y = reduced_root(overlap / delta_c_);
    const Scalar y_det = reduced_root(det_);
    return f_c_ * delta_c_ * (antiderivative(y_det) - antiderivative(y));
  }

 private:
  struct reduced {
    Scalar a_c, delta_c, force_c;
  };
  // a_c/R* = ((9π/4) (γ/E*)/R*)^{1/3}: a dimensionless ratio, so that nothing like γ R*² / E*
  // under- or overflows in float for µm powders in SI units.
  COHESIVE_HD static reduced scales(const params& p) noexcept {
    using std::cbrt;
    const Scalar pi = detail::pi<Scalar>();
    const Scalar ratio = cbrt(Scalar(9) / Scalar(4) * pi * (p.surface_energy / p.effective_modulus) /
                              p.effective_radius);
    return {p.effective_radius * ratio, p.effective_radius * (ratio * ratio) / Scalar(3),
            Scalar(3) * pi * p.surface_energy * p.effective_radius};
  }
  COHESIVE_HD static Scalar cbrt3_sq() noexcept {
    using std::cbrt;
    const Scalar c = cbrt(Scalar(3));
    return c * c;
  }
  /// N_el = F_c y³ (y³ − 2), multiplied in the order that cannot overflow where the product
  /// is finite: F_c (y³ (y³ − 2)) for F_c > 1, (F_c y³)(y³ − 2) otherwise.
  template <class V>
  COHESIVE_HD V elastic_of(const V& y3) const noexcept {
    const V t = y3 - V(2);
    return f_c_ > Scalar(1) ? V(f_c_) * (y3 * t) : (V(f_c_) * y3) * t;
  }
  /// Δ > 1000: 3y⁴ = Δ + 4y, two fixed-point steps from (Δ/3)^{1/4} (contraction 1/(3y³) < 5e-3).
  template <class V>
  COHESIVE_HD static V large_root(const V& delta) noexcept {
    using std::sqrt;
    const V third = delta / V(3);
    V y = sqrt(sqrt(third));
    y = sqrt(sqrt(third + V(Scalar(4) / Scalar(3)) * y));
    return sqrt(sqrt(third + V(Scalar(4) / Scalar(3)) * y));
  }
  /// Cardano with P = Δ/9: u³ = 1/9 + sqrt(1/81 + P³), m = u − P/u. For P ≥ 0 the difference is
  /// rewritten without cancellation, m = (2/9) u² / (u⁴ + u² P + P²) (from u⁶ − P³ = (2/9) u³).
  template <class V>
  COHESIVE_HD static V cardano_root(const V& delta) noexcept {
    using detail::max;
    using std::cbrt;
    using std::sqrt;
    const V P = delta / V(9);
    const V disc = V(Scalar(1) / Scalar(81)) + P * P * P;
    const V S = sqrt(max(disc, V(0)));
    const V u = cbrt(V(Scalar(1) / Scalar(9)) + S);
    const V u2 = u * u;
    const V m = detail::when(V(0) <= P, [&] {
      return V(Scalar(2) / Scalar(9)) * u2 / (u2 * u2 + u2 * P + P * P);
    }, u - P / u);
    const V r = sqrt(V(2) * m);
    const V q = V(Scalar(8) / Scalar(3)) / r - r * r;
    return V(Scalar(0.5)) * (r + sqrt(max(q, V(0))));
  }
  static Scalar antiderivative(Scalar y) noexcept {
    const Scalar y3 = y * y * y;
    return y3 * y * (Scalar(6) / Scalar(5) * y3 * y3 - Scalar(4) * y3 + Scalar(2));
  }

  params p_;
  Scalar a_c_ = Scalar(0);
  Scalar delta_c_ = Scalar(0);
  Scalar f_c_ = Scalar(0);
  Scalar det_ = Scalar(-1);
};

}  // namespace cohesive
