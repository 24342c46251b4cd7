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
// The common path squares the lengths. Where a square under- or overflows (float lengths below
// 1.1e-19 or above 1.8e19, double below 1e-154 or above 1e154, see math.hpp's square_range) the
// scalar code takes the scaled forms of coulomb.hpp at that point; lanes report the lane as
// rare instead, and the batch driver recomputes that packet lane by lane through the scalar
// code. A spring or force that is exactly zero stays on the common path.
#pragma once

#include <Eigen/Core>
#include <cmath>

#include "../config.hpp"
#include "../coulomb.hpp"
#include "../math.hpp"
#include "../normal_law.hpp"

namespace cohesive {
namespace detail {

/// Σ a_k b_k in the order k = 0, 1, …
template <int Dim, class V>
COHESIVE_HD COHESIVE_INLINE V dot(const V (&a)[Dim], const V (&b)[Dim]) noexcept {
  V s = a[0] * b[0];
  for (int k = 1; k < Dim; ++k) s = s + a[k] * b[k];
  return s;
}

/// Whether every component is exactly zero.
template <int Dim, class V>
COHESIVE_HD COHESIVE_INLINE auto all_zero(const V (&a)[Dim]) noexcept {
  auto z = a[0] == V(0);
  for (int k = 1; k < Dim; ++k) z = z && a[k] == V(0);
  return z;
}

/// Steps 1–4 above: ξ and F in and out as component arrays, k the spring stiffness, c the
/// dashpot coefficient, F_max the slider's limit. Returns the lanes that left the common path
/// (never set for a scalar).
template <int Dim, class V>
COHESIVE_HD COHESIVE_INLINE mask_of<V> spring_slider_step(const V& k, const V& c,
                                                         const V (&n)[Dim], const V (&v)[Dim],
                                                         const V& dt, const V& f_max,
                                                         V (&xi)[Dim], V (&f)[Dim]) noexcept {
  using S = typename scalar_of<V>::type;
  using vector = Eigen::Matrix<S, Dim, 1>;
  using map = Eigen::Map<vector>;
  using std::sqrt;
  constexpr bool lanes = is_lanes<V>::value;
  const V tiny(square_range<S>::tiny()), huge(square_range<S>::huge());
  mask_of<V> rare = no_rare<V>();
  // 1. into the tangent plane, keeping |ξ|: ξ ← p sqrt(|ξ|²/|p|²), p = ξ − (ξ·n) n
  V old[Dim], p[Dim];
  const V along = dot<Dim>(xi, n);
  for (int q = 0; q < Dim; ++q) {
    old[q] = xi[q];
    p[q] = xi[q] - along * n[q];
  }
  const V old2 = dot<Dim>(old, old), new2 = dot<Dim>(p, p);
  const mask_of<V> rotated = old2 < huge && tiny < new2 && old2 / new2 < huge;
  const V rescale = when(rotated, [&] { return sqrt(old2 / new2); }, V(0));
  for (int q = 0; q < Dim; ++q) xi[q] = p[q] * rescale;
  if constexpr (lanes) {
    rare = rare || !(rotated || all_zero<Dim>(p));  // (p = 0 exactly: ξ = 0, as the scaled form)
  } else if (!rotated) {
    map into_plane(xi);
    into_plane = rotate_into_plane_scaled(vector(map(old)), vector(map(p)));
  }
  // 2–3. stretch, and the trial force of spring and dashpot
  const V minus_k = -k, minus_c = -c;
  for (int q = 0; q < Dim; ++q) {
    xi[q] = xi[q] + v[q] * dt;
    f[q] = minus_k * xi[q] + minus_c * v[q];
  }
  // 4. the slider: compare squares, and scale by F_max/|F| where it slips
  const V sum = dot<Dim>(f, f), f_max2 = f_max * f_max;
  const mask_of<V> common =
      tiny < sum && sum < huge && f_max2 < huge && (tiny < f_max2 || f_max == V(0));
  mask_of<V> slip = common && f_max2 < sum;
  if constexpr (lanes) {
    rare = rare || !(common || all_zero<Dim>(f));  // (F = 0 exactly: no slip)
  } else if (!common) {
    map force(f);
    slip = coulomb_cap_scaled(force, f_max);  // scales F itself where it slips
  }
  const mask_of<V> scaled_here = slip && common;
  const V f_scale = when(scaled_here, [&] { return f_max / sqrt(sum); }, V(1));
  for (int q = 0; q < Dim; ++q) f[q] = f[q] * f_scale;
  // The spring keeps at most what the slider transmits, and never more than its trial stretch
  // (so that it cannot store energy that no work put in).
  if (lanes || any(slip)) {
    const V xi2 = dot<Dim>(xi, xi);
    const mask_of<V> plain = tiny < xi2 && xi2 < huge;
    const V spring = k * sqrt(xi2);
    const mask_of<V> finite = spring - spring == V(0);
    if constexpr (lanes) {
      const V shrink = select(slip && plain && finite && f_max < spring, f_max / spring, V(1));
      for (int q = 0; q < Dim; ++q) xi[q] = xi[q] * shrink;
      rare = rare || (slip && !(plain && finite) && !all_zero<Dim>(xi));
    } else {
      map spring_vector(xi);
      const S spring_force = plain ? spring : k * stable_norm(vector(spring_vector));
      if (spring_force > f_max) {
        if (spring_force - spring_force == S(0)) spring_vector *= f_max / spring_force;
        else coulomb_cap(spring_vector, f_max / k);  // k|ξ| overflowed: |ξ| ← F_max/k
      }
    }
  }
  return rare;
}

}  // namespace detail
}  // namespace cohesive
