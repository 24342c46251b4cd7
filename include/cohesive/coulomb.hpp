// cohesive/coulomb.hpp: the normal-force base of the Coulomb limits of an adhesive contact.
//
// A frictional part (tangential, rolling, twisting) slips when its force exceeds μ F_n,crit.
// For an adhesive contact the choice of F_n,crit is a convention; the peers differ
// (/docs/contact.md): LAMMPS uses Thornton's |N_el + 2 N_c| for its JKR and DMT models (Thornton
// 1991; Marshall 2009 Eq. 43), Lethe and Kratos leave the adhesion out, Yade uses the net force's
// magnitude (more friction in tension, which is unphysical and not offered). N_el is the elastic
// (rate-independent) normal force, positive repulsive, and N_c the law's adhesion.
//   thornton   |N_el + 2 N_c|     the default, as LAMMPS; friction survives at the pull-off point
//   repulsive  max(N_el + N_c, 0) the force measured from the pull-off tension (the DMT laws'
//                                 repulsive part exactly)
//   net        max(N_el, 0)       no friction while the contact is in tension
#pragma once

#include <cmath>
#include <type_traits>

#include "config.hpp"
#include "math.hpp"

namespace cohesive {

enum class coulomb_limit { thornton, repulsive, net };

namespace detail {

/// F_n,crit of the rule above; V is the scalar or a lane type (detail/lanes.hpp).
template <class V>
COHESIVE_HD COHESIVE_INLINE V critical_normal_force(coulomb_limit rule, const V& elastic,
                                                    const V& adhesion) noexcept {
  using std::fabs;
  switch (rule) {
    case coulomb_limit::repulsive: return max(elastic + adhesion, V(0));
    case coulomb_limit::net: return max(elastic, V(0));
    case coulomb_limit::thornton: break;
  }
  return fabs(elastic + V(2) * adhesion);
}

/// v with its component along the unit normal n removed, rescaled to keep |v| (LAMMPS
/// `rotate_rescale_vec`; Luding 2008 Eq. 17): brings a spring into the current tangent plane.
/// The lengths are stable_norm's (math.hpp): no overflow or underflow of |v|² or |p|² (float
/// beyond 1.8e19 or below 1.1e-19); bit for bit the plain formula p sqrt(|v|²/|p|²) otherwise.
/// Zero when v lies along n (or is zero).
/// rotate_into_plane's rare path (lengths beyond square_range, or a zero projection p), kept out
/// of line so that the common path inlines small.
template <class Vector>
COHESIVE_HD inline Vector rotate_into_plane_scaled(const Vector& v, const Vector& p) noexcept {
  using S = typename Vector::Scalar;
  const S new_len = stable_norm(p);
  if (!(new_len > S(0))) return Vector::Zero();
  return (p / new_len) * stable_norm(v);  // the unit direction times the old length
}

template <class Vector>
COHESIVE_HD COHESIVE_INLINE Vector rotate_into_plane(const Vector& v, const Vector& n) noexcept {
  using S = typename Vector::Scalar;
  const Vector p = v - v.dot(n) * n;
  const S old_len2 = v.squaredNorm();
  const S new_len2 = p.squaredNorm();
  using std::sqrt;
  if (old_len2 < square_range<S>::huge() && new_len2 > square_range<S>::tiny()) {
    const S ratio2 = old_len2 / new_len2;
    if (ratio2 < square_range<S>::huge()) return p * sqrt(ratio2);
  }
  return rotate_into_plane_scaled(v, p);
}

/// ½ k |v|², the energy of a spring of stiffness k stretched by v: bit for bit k |v|²/2 when |v|²
/// lies in square_range, else (k |v|) |v| / 2 with the stable |v|, finite wherever the energy is.
template <class Vector>
COHESIVE_HD COHESIVE_INLINE typename Vector::Scalar spring_energy(typename Vector::Scalar k,
                                                         const Vector& v) noexcept {
  using S = typename Vector::Scalar;
  const S sum = v.squaredNorm();
  if (sum > square_range<S>::tiny() && sum < square_range<S>::huge()) return k * sum / S(2);
  const S len = stable_norm(v);
  return k * len * len / S(2);
}

/// The rate of change of a spring's energy ½ k |x|² from x_b to x_a over a step dt (0 for
/// dt ≤ 0 or NaN): Σ_i k ((x_a,i − x_b,i)/dt)(x_a,i/2 + x_b,i/2), the difference of the two
/// squares factored and each term's three factors multiplied in the order that stays in range
/// (math.hpp's product3), so that it is finite wherever the rate is, also where |x|² or k |x|
/// overflows (and without the cancellation of two nearly equal energies). x a scalar or a
/// vector.
template <class Scalar, class X>
COHESIVE_HD COHESIVE_INLINE Scalar energy_rate(Scalar k, const X& before, const X& after,
                                               Scalar dt) noexcept {
  if (!(dt > Scalar(0))) return Scalar(0);
  const auto term = [&](Scalar b, Scalar a) {
    return product3(k, (a - b) / dt, a / Scalar(2) + b / Scalar(2));
  };
  if constexpr (std::is_arithmetic<X>::value) {
    return term(before, after);
  } else {
    Scalar sum = Scalar(0);
    for (int i = 0; i < static_cast<int>(X::RowsAtCompileTime); ++i) sum += term(before[i], after[i]);
    return sum;
  }
}

/// coulomb_cap's rare path (|f|² or f_max² beyond square_range), kept out of line.
template <class Vector>
COHESIVE_HD inline bool coulomb_cap_scaled(Vector& f, typename Vector::Scalar f_max) noexcept {
  using S = typename Vector::Scalar;
  const S len = stable_norm(f);
  if (!(len > f_max)) return false;
  const S ratio = f_max / len;
  if (len < square_range<S>::huge() && ratio > square_range<S>::tiny()) {
    f *= ratio;
    return true;
  }
  if (len + len == len) {  // an infinite component: the direction of the infinite part
    for (int k = 0; k < int(f.size()); ++k) {
      const bool infinite = f[k] != S(0) && f[k] + f[k] == f[k];
      f[k] = infinite ? (f[k] > S(0) ? S(1) : S(-1)) : S(0);
    }
    f *= f_max / stable_norm(f);
    return true;
  }
  f = (f / len) * f_max;  // unit vector first: neither product leaves the range needlessly
  return true;
}

/// The Coulomb slider: when |f| > f_max, f becomes f_max f/|f| (its direction kept; returns true,
/// "it slips"); otherwise f is left as it is (false). |f| is stable_norm's, so the cap holds for
/// forces whose squares under- or overflow (float |f| below 1.1e-19 or above 1.8e19); in the
/// common case the result is bit for bit f (f_max/|f|). An infinite component gives f_max along
/// the infinite components; a NaN component is left to propagate (no slip detected).
template <class Vector>
COHESIVE_HD COHESIVE_INLINE bool coulomb_cap(Vector& f, typename Vector::Scalar f_max) noexcept {
  using S = typename Vector::Scalar;
  using std::sqrt;
  // The common case: |f|² and f_max² representable; compare squares (no square root when the
  // slider sticks), scale by f_max/|f| when it slips.
  const S sum = f.squaredNorm(), f_max2 = f_max * f_max;
  if (sum > square_range<S>::tiny() && sum < square_range<S>::huge() &&
      f_max2 < square_range<S>::huge() && (f_max2 > square_range<S>::tiny() || f_max == S(0))) {
    if (!(sum > f_max2)) return false;
    f *= f_max / sqrt(sum);
    return true;
  }
  return coulomb_cap_scaled(f, f_max);
}

}  // namespace detail
}  // namespace cohesive
