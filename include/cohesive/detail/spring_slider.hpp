// cohesive/detail/spring_slider.hpp: one step of a spring, a dashpot and a Coulomb slider in
// the tangent plane, written once on a value type V (the scalar, or detail::lanes) for the
// tangential and rolling parts (tangential.hpp, rolling.hpp) and the batch drivers.
//
// Each step (Cundall & Strack 1979; Luding 2008, Eq. 17 for the rotation):
//   1. ξ ← ξ − (ξ·n) n, rescaled to its old length (into the current tangent plane);
//   2. ξ ← ξ + v dt;
//   3. F = −k ξ − c v;
//   4. if |F| > F_max: F ← F_max F/|F| (the slider slips), and the spring is shortened, if it
//      must, to what the slider transmits: ξ ← ξ min(1, F_max/(k |ξ|)).
//
// The plain formulas square the lengths. Where a square under- or overflows (float lengths below
// 1.1e-19 or above 1.8e19, double below 1e-154 or above 1e154, see math.hpp's square_range) the
// scalar code takes the scaled forms of coulomb.hpp at that point. Lanes keep the plain
// formulas (the checks cost the lanes much of their speed): there the batch results agree
// with the scalar ones wherever those squares are representable, a documented limit of the
// batch drivers (docs/robustness.md).
#pragma once

#include <Eigen/Core>
#include <cmath>

#include "../config.hpp"
#include "../coulomb.hpp"
#include "../math.hpp"
#include "../normal_law.hpp"

namespace cohesive {
namespace detail {

/// Whether every component is exactly zero.
template <int Dim, class Vector>
COHESIVE_HD COHESIVE_INLINE auto all_zero(const Vector& a) noexcept {
  auto z = a[0] == decltype(a[0] + a[0])(0);
  for (int k = 1; k < Dim; ++k) z = z && a[k] == decltype(a[0] + a[0])(0);
  return z;
}

/// Steps 1–4 above: ξ (in and out; for a scalar also an Eigen::Map of the history) and F (out)
/// as vectors of V (vector_of), k the spring stiffness, c the dashpot coefficient, F_max the
/// slider's limit. Returns the lanes that left
/// the common path (never set for a scalar).
template <int Dim, class V, class Vector, class Spring>
COHESIVE_HD COHESIVE_INLINE mask_of<V> spring_slider_step(const V& k, const V& c, const Vector& n,
                                                         const Vector& v, const V& dt,
                                                         const V& f_max, Spring&& xi,
                                                         Vector& f) noexcept {
  using S = typename scalar_of<V>::type;
  using vector = Eigen::Matrix<S, Dim, 1>;
  using std::sqrt;
  constexpr bool lanes = is_lanes<V>::value;
  const S tiny = square_range<S>::tiny(), huge = square_range<S>::huge();
  // 1. into the tangent plane, keeping |ξ|: ξ ← p sqrt(|ξ|²/|p|²), p = ξ − (ξ·n) n; ξ = 0 where
  // p = 0. The scalar code takes the scaled form where a square leaves its range.
  Vector p = xi - xi.dot(n) * n;
  const V old2 = xi.squaredNorm(), new2 = p.squaredNorm();
  mask_of<V> rotated = V(0) < new2;
  if constexpr (!lanes) {
    rotated = old2 < huge && tiny < new2 && old2 / new2 < huge;
    if (!rotated) p = rotate_into_plane_scaled(vector(xi), vector(p));
  }
  xi = p * when(rotated, [&] { return sqrt(old2 / new2); }, V(lanes ? 0 : 1));
  // 2–3. stretch, and the trial force of spring and dashpot
  xi = xi + v * dt;
  f = -k * xi + (-c) * v;
  // 4. the slider: compare squares, and scale by F_max/|F| where it slips (the scalar code
  // takes the scaled form where a square leaves its range)
  const V sum = f.squaredNorm(), f_max2 = f_max * f_max;
  mask_of<V> slip = f_max2 < sum;
  bool capped = false;
  if constexpr (!lanes) {
    if (!(tiny < sum && sum < huge && f_max2 < huge && (tiny < f_max2 || f_max == S(0)))) {
      slip = coulomb_cap_scaled(f, f_max);  // scales F itself where it slips
      capped = true;
    }
  }
  if (!capped) scale_where(slip, [&] { return f_max / sqrt(sum); }, f);
  // The spring keeps at most what the slider transmits, and never more than its trial stretch
  // (so that it cannot store energy that no work put in).
  if (lanes || any(slip)) {
    const V xi2 = xi.squaredNorm();
    if constexpr (lanes) {
      const V spring = k * sqrt(xi2);
      scale_where(slip && f_max < spring, [&] { return f_max / spring; }, xi);
    } else {
      const S spring_force = tiny < xi2 && xi2 < huge ? k * sqrt(xi2) : k * stable_norm(xi);
      if (spring_force > f_max) {
        if (spring_force - spring_force == S(0)) xi *= f_max / spring_force;
        else coulomb_cap(xi, f_max / k);  // k|ξ| overflowed: |ξ| ← F_max/k
      }
    }
  }
  return no_rare<V>();
}

}  // namespace detail
}  // namespace cohesive
