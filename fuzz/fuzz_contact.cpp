// fuzz/fuzz_contact.cpp: composed contacts, 2D and 3D, with tangential, rolling and twisting
// parts, over random geometry sequences that reuse one history.
//
// Input bytes → a normal law (float or double, any of the three), a composition
//   A: cundall_strack + rolling_sds (+ twisting_sds in 3D)
//   B: viscous_coulomb (+ twisting_marshall in 3D)
//   M: mindlin (Hertz–Mindlin, k_t = 8G*sqrt(R* δ), either unloading rule) + rolling_sds
// with valid part parameters, two spheres (radii, masses, a wall's infinite mass sometimes), and
// a sequence of steps: new overlaps (also ≤ 0: separation resets), small and large rotations of
// the normal (the spring is rotated into the new tangent plane), new velocities and spins,
// kinematic drift, coincident centres, time steps (also 0). Each step goes through
// robustness::check_contact_step (see robustness_contact.hpp for the invariants).
// In "planar" inputs a 2D contact and its 3D twin (the same motion with z = 0 and spins along z)
// run in lockstep and must agree exactly. In "wild" inputs parameters and inputs range over all of
// T (edges included) and finiteness is not demanded; every structural invariant still is.
#include <cohesive/contact.hpp>
#include <cohesive/dmt_hertz.hpp>
#include <cohesive/dmt_hooke_hysteretic.hpp>
#include <cohesive/geometry.hpp>
#include <cohesive/jkr_hooke.hpp>
#include <cohesive/mindlin.hpp>
#include <cohesive/rolling.hpp>
#include <cohesive/tangential.hpp>
#include <cohesive/twisting.hpp>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <optional>
#include <string>

#include "fuzz_laws.hpp"
#include "fuzz_support.hpp"
#include "robustness_checks.hpp"
#include "robustness_contact.hpp"

namespace {

using fuzz::byte_source;
using fuzz::ld;
using fuzz::L;
using fuzz::to;

/// A moderate positive value 10^[lo, hi] × scale, or (wild) anything positive.
template <class T>
T pick(byte_source& in, bool wild, ld scale, ld lo, ld hi) {
  if (wild && in.below(4) == 0) return fuzz::positive<T>(in, lo, hi);
  const T x = to<T>(scale * in.log_uniform(lo, hi));
  return x > T(0) ? x : std::numeric_limits<T>::min();
}

// ---- laws in moderate ranges ----------------------------------------------------------------------
template <class T>
std::optional<cohesive::jkr_hooke<T>> moderate_law(byte_source& in, fuzz::tag<cohesive::jkr_hooke<T>>) {
  const T k = to<T>(in.log_uniform(-3, 6));
  const T nc = in.below(6) == 0 ? T(0) : to<T>(in.log_uniform(-3, 3));
  return cohesive::jkr_hooke<T>::from_quality_factor(k, nc, to<T>(in.log_uniform(-1.3L, 4)), T(1));
}
template <class T>
std::optional<cohesive::dmt_hertz<T>> moderate_law(byte_source& in, fuzz::tag<cohesive::dmt_hertz<T>>) {
  const T k = to<T>(in.log_uniform(-3, 6));
  const T nc = in.below(6) == 0 ? T(0) : to<T>(in.log_uniform(-3, 3));
  if (nc == T(0)) return cohesive::dmt_hertz<T>(k, nc, to<T>(in.log_uniform(-3, 3)));
  return cohesive::dmt_hertz<T>::from_quality_factor(k, nc, to<T>(in.log_uniform(-1.3L, 4)), T(1));
}
template <class T>
std::optional<cohesive::dmt_hooke_hysteretic<T>> moderate_law(
    byte_source& in, fuzz::tag<cohesive::dmt_hooke_hysteretic<T>>) {
  const T k = to<T>(in.log_uniform(-3, 6));
  const T kp = to<T>(L(k) * (1 + in.log_uniform(-5, 3)));
  const T nc = in.below(6) == 0 ? T(0) : to<T>(in.log_uniform(-3, 3));
  if (!(kp > k)) return std::nullopt;
  return cohesive::dmt_hooke_hysteretic<T>::from_quality_factor(k, kp, nc,
                                                                to<T>(in.log_uniform(-1.3L, 4)), T(1));
}

template <class T>
cohesive::coulomb_limit pick_limit(byte_source& in) {
  switch (in.below(3)) {
    case 0: return cohesive::coulomb_limit::repulsive;
    case 1: return cohesive::coulomb_limit::net;
    default: return cohesive::coulomb_limit::thornton;
  }
}

/// The scales of a scene: overlap δ0, force F0, stiffness F0/δ0, time sqrt(m/(F0/δ0)).
struct scales {
  ld overlap, force, stiffness, time, radius, mass;
};

template <class T>
T friction(byte_source& in, bool wild, ld hi) {
  if (in.below(8) == 0) return T(0);
  if (wild && in.below(8) == 0) return fuzz::positive<T>(in, -3, 3);
  return to<T>(hi * in.unit());
}

template <class T, int Dim>
cohesive::cundall_strack<T, Dim> make_cundall(byte_source& in, bool wild, const scales& s) {
  const T k = pick<T>(in, wild, s.stiffness, -2, 2);
  const T g = in.below(4) == 0 ? T(0) : pick<T>(in, wild, 1 / s.time, -3, 1);
  return cohesive::cundall_strack<T, Dim>(k, g, friction<T>(in, wild, 1.5L), pick_limit<T>(in));
}
template <class T, int Dim>
cohesive::viscous_coulomb<T, Dim> make_viscous(byte_source& in, bool wild, const scales& s) {
  const T g = pick<T>(in, wild, 1 / s.time, -3, 1);
  return cohesive::viscous_coulomb<T, Dim>(g, friction<T>(in, wild, 1.5L), pick_limit<T>(in));
}
template <class T, int Dim>
cohesive::rolling_sds<T, Dim> make_rolling(byte_source& in, bool wild, const scales& s) {
  const T k = pick<T>(in, wild, s.stiffness, -2, 1);
  const T g = in.below(4) == 0 ? T(0) : pick<T>(in, wild, s.mass / s.time, -3, 1);
  return cohesive::rolling_sds<T, Dim>(k, g, friction<T>(in, wild, 0.5L), pick_limit<T>(in));
}
template <class T>
cohesive::twisting_sds<T> make_twisting(byte_source& in, bool wild, const scales& s) {
  const T k = pick<T>(in, wild, s.stiffness * s.radius * s.radius, -3, 1);
  const T g = in.below(4) == 0 ? T(0) : pick<T>(in, wild, s.mass * s.radius * s.radius / s.time, -3, 1);
  return cohesive::twisting_sds<T>(k, g, friction<T>(in, wild, 0.5L) * to<T>(s.radius),
                                   pick_limit<T>(in));
}

// ---- motion -----------------------------------------------------------------------------------------

template <class T>
struct motion {
  // 3D state (the 2D twin reads x, y and the z spin).
  ld x_i[3], x_j[3], v_i[3], v_j[3], w_i[3], w_j[3];
  ld n[3];  // current unit normal (from j to i)
  T radius_i, radius_j, mass_i, mass_j;
};

void normalise(ld* n, bool planar) {
  if (planar) n[2] = 0;
  ld s = 0;
  for (int i = 0; i < 3; ++i) s += n[i] * n[i];
  s = std::sqrt(s);
  if (!(s > 1e-30L)) {
    n[0] = 1;
    n[1] = n[2] = 0;
    return;
  }
  for (int i = 0; i < 3; ++i) n[i] /= s;
}

template <class T>
void place(motion<T>& m, ld overlap) {
  const ld dist = L(m.radius_i) + L(m.radius_j) - overlap;
  for (int i = 0; i < 3; ++i) m.x_i[i] = m.x_j[i] + dist * m.n[i];
}

template <class T>
void step_motion(byte_source& in, motion<T>& m, const scales& s, bool planar, bool wild, ld dt) {
  const ld vel = s.overlap / s.time;
  switch (in.below(8)) {
    case 0: {  // a new overlap, positive, zero or negative
      const unsigned c = in.below(6);
      const ld d = c == 0 ? 0 : c == 1 ? -s.overlap * in.log_uniform(-4, 1) : s.overlap * in.log_uniform(-4, 1.5L);
      place(m, d);
      break;
    }
    case 1: {  // a small rotation of the normal, overlap kept
      const ld dist = std::sqrt((m.x_i[0] - m.x_j[0]) * (m.x_i[0] - m.x_j[0]) +
                                (m.x_i[1] - m.x_j[1]) * (m.x_i[1] - m.x_j[1]) +
                                (m.x_i[2] - m.x_j[2]) * (m.x_i[2] - m.x_j[2]));
      const ld a = in.log_uniform(-7, -1);
      for (int i = 0; i < 3; ++i) m.n[i] += a * (in.unit() - 0.5L);
      normalise(m.n, planar);
      for (int i = 0; i < 3; ++i) m.x_i[i] = m.x_j[i] + dist * m.n[i];
      break;
    }
    case 2: {  // a large rotation
      for (int i = 0; i < 3; ++i) m.n[i] = in.unit() - 0.5L;
      normalise(m.n, planar);
      place(m, s.overlap * in.log_uniform(-3, 1));
      break;
    }
    case 3: {  // new velocities and spins
      for (int i = 0; i < 3; ++i) {
        m.v_i[i] = vel * (in.unit() - 0.5L) * in.log_uniform(-3, 1);
        m.v_j[i] = vel * (in.unit() - 0.5L) * in.log_uniform(-3, 1);
        m.w_i[i] = vel / s.radius * (in.unit() - 0.5L) * in.log_uniform(-3, 1);
        m.w_j[i] = vel / s.radius * (in.unit() - 0.5L) * in.log_uniform(-3, 1);
      }
      break;
    }
    case 4: {  // coincident centres
      for (int i = 0; i < 3; ++i) m.x_i[i] = m.x_j[i];
      break;
    }
    case 5: {  // wild: one coordinate anything at all
      if (!wild) break;
      const T a = fuzz::anything<T>(in, s.radius);
      switch (in.below(4)) {
        case 0: m.x_i[in.below(3)] = L(a); break;
        case 1: m.v_i[in.below(3)] = L(a); break;
        case 2: m.w_i[in.below(3)] = L(a); break;
        default: m.v_j[in.below(3)] = L(a); break;
      }
      break;
    }
    default: {  // drift
      for (int i = 0; i < 3; ++i) {
        m.x_i[i] += m.v_i[i] * dt;
        m.x_j[i] += m.v_j[i] * dt;
      }
      break;
    }
  }
  if (planar) {
    m.x_i[2] = m.x_j[2] = m.v_i[2] = m.v_j[2] = 0;
    m.w_i[0] = m.w_i[1] = m.w_j[0] = m.w_j[1] = 0;
  }
}

template <class T, int Dim>
cohesive::vector_t<T, Dim> vec(const ld* a) {
  cohesive::vector_t<T, Dim> v;
  for (int i = 0; i < Dim; ++i) v[i] = to<T>(a[i]);
  return v;
}

template <class T, int Dim>
cohesive::angular_t<T, Dim> ang(const ld* w) {
  if constexpr (Dim == 3) return vec<T, 3>(w);
  else return to<T>(w[2]);
}

template <class T, int Dim>
cohesive::contact_geometry<T, Dim> geometry(robustness::verdict& v, const motion<T>& m,
                                            robustness::pair_state<T, Dim>& pair) {
  pair.x_i = vec<T, Dim>(m.x_i);
  pair.x_j = vec<T, Dim>(m.x_j);
  pair.radius_i = m.radius_i;
  pair.radius_j = m.radius_j;
  const cohesive::vector_t<T, Dim> v_i = vec<T, Dim>(m.v_i), v_j = vec<T, Dim>(m.v_j);
  const cohesive::angular_t<T, Dim> w_i = ang<T, Dim>(m.w_i), w_j = ang<T, Dim>(m.w_j);
  const auto g = cohesive::make_geometry<T, Dim>(pair.x_i, pair.x_j, v_i, v_j, w_i, w_j,
                                                 m.radius_i, m.radius_j, m.mass_i, m.mass_j);
  // The plain-array overload computes the same geometry.
  T wi[3], wj[3];
  if constexpr (Dim == 3) {
    for (int i = 0; i < 3; ++i) {
      wi[i] = w_i[i];
      wj[i] = w_j[i];
    }
  } else {
    wi[0] = w_i;
    wj[0] = w_j;
  }
  const auto g2 = cohesive::make_geometry<Dim>(pair.x_i.data(), pair.x_j.data(), v_i.data(),
                                               v_j.data(), wi, wj, m.radius_i, m.radius_j,
                                               m.mass_i, m.mass_j);
  v.require(robustness::same(g.overlap, g2.overlap) && robustness::same(g.overlap_rate, g2.overlap_rate),
            "make_geometry from arrays differs from make_geometry from vectors");
  return g;
}

template <class T>
struct type_tag {
  using type = T;
};

template <class Normal, int A>
void run_contact(byte_source& in, bool wild);

/// Parts built from extreme ("wild") parameters may be invalid (a product of two valid values
/// overflowing, for instance) and are then rejected with invalid_parameter, which is fine; in
/// moderate inputs nothing may throw.
template <class Normal, int A>
void run(byte_source& in) {
  const bool wild = in.below(8) == 0;
  try {
    run_contact<Normal, A>(in, wild);
  } catch (const cohesive::invalid_parameter& e) {
    if (!wild) {
      std::fprintf(stderr, "\n*** moderate parameters rejected: %s\n", e.what());
      __builtin_trap();
    }
  }
}

/// Steps one pair with the 3D contact c3 and, for a planar motion, its 2D twin c2, checking each
/// step and that the two agree. `twist_in_plane`: c3 has a twisting part whose torque lies along
/// the (in-plane) normal, so only the out-of-plane torque is compared.
template <class T, class C3, class C2>
void run_steps(byte_source& in, robustness::verdict& v, motion<T>& m, const scales& s, bool planar,
               bool wild, ld dt_scale, unsigned steps, const C3& c3, const C2& c2,
               bool twist_in_plane) {
  typename C3::history_type h3{};
  typename C2::history_type h2{};
  // The twins are compared while their histories can be equal: after a step whose output was not
  // finite in either (a wild input beyond T's range), they may hold different non-finite
  // springs, and no claim is made for the rest of the run.
  bool twins = true;
  for (unsigned i = 0; i < steps && !in.empty(); ++i) {
    const ld dt_l = in.below(16) == 0 ? 0 : dt_scale * in.log_uniform(-1, 0);
    const T dt = to<T>(dt_l);
    step_motion(in, m, s, planar, wild, dt_l);
    robustness::pair_state<T, 3> p3;
    const auto g3 = geometry<T, 3>(v, m, p3);
    const auto res3 = robustness::check_contact_step(v, c3, g3, dt, h3, p3, !wild);
    if (planar) {
      robustness::pair_state<T, 2> p2;
      const auto g2 = geometry<T, 2>(v, m, p2);
      const auto res2 = robustness::check_contact_step(v, c2, g2, dt, h2, p2, !wild);
      // (Both finite: a non-finite 3D-only part, twisting_marshall's a² = R_eff δ overflowing
      // in a wild input, is the part checks' business.)
      const bool finite2 = robustness::finite_vector(res2.force) && std::isfinite(res2.torque_i) &&
                           std::isfinite(res2.torque_j) && robustness::finite_vector(res3.force) &&
                           robustness::finite_vector(res3.torque_i) &&
                           robustness::finite_vector(res3.torque_j);
      if (!finite2) twins = false;
      v.require(!finite2 || !twins || (robustness::same(res2.force[0], res3.force[0]) &&
                    robustness::same(res2.force[1], res3.force[1]) && res3.force[2] == T(0) &&
                    robustness::same(res2.torque_i, res3.torque_i[2]) &&
                    robustness::same(res2.torque_j, res3.torque_j[2]) &&
                    (twist_in_plane || (res3.torque_i[0] == T(0) && res3.torque_i[1] == T(0)))),
                "2D contact differs from its planar 3D twin", L(res2.force[0]),
                L(res3.force[0]));
      if (!v.ok()) {
        char text[400];
        std::snprintf(text, sizeof text,
                      " [2D F = (%.9g, %.9g), τ = (%.9g, %.9g); 3D F = (%.9g, %.9g, %.9g), τ_i = "
                      "(%.9g, %.9g, %.9g), τ_j z = %.9g]",
                      double(res2.force[0]), double(res2.force[1]), double(res2.torque_i),
                      double(res2.torque_j), double(res3.force[0]), double(res3.force[1]),
                      double(res3.force[2]), double(res3.torque_i[0]), double(res3.torque_i[1]),
                      double(res3.torque_i[2]), double(res3.torque_j[2]));
        v.annotate(text);
      }
    }
    fuzz::require(v);
  }
}

template <class Normal, int A>
void run_contact(byte_source& in, bool wild) {
  using T = typename Normal::scalar_type;
  const bool planar = in.below(3) == 0;
  std::optional<Normal> made =
      wild ? fuzz::make_law(in, fuzz::tag<Normal>{}) : moderate_law(in, fuzz::tag<Normal>{});
  if (!made) return;
  const Normal& law = *made;
  scales s{};
  s.overlap = robustness::overlap_scale(law);
  if (!(s.overlap > 0) || !std::isfinite(s.overlap)) return;
  s.mass = in.log_uniform(-3, 3);
  s.radius = s.overlap * in.log_uniform(1, 6);
  s.force = std::fmax(L(law.adhesion()), 1e-30L);
  if (law.adhesion() == T(0)) s.force = L(law.elastic_force(to<T>(s.overlap)));
  if (!(s.force > 0) || !std::isfinite(s.force)) s.force = 1;
  s.stiffness = s.force / s.overlap;
  s.time = std::sqrt(s.mass / s.stiffness);
  if (!std::isfinite(s.time) || !(s.time > 0)) return;

  motion<T> m{};
  m.radius_i = to<T>(s.radius * in.log_uniform(-0.5L, 0.5L));
  m.radius_j = to<T>(s.radius * in.log_uniform(-0.5L, 0.5L));
  m.mass_i = to<T>(s.mass * in.log_uniform(-1, 1));
  m.mass_j = in.below(8) == 0 ? std::numeric_limits<T>::infinity() : to<T>(s.mass * in.log_uniform(-1, 1));
  for (int i = 0; i < 3; ++i) m.x_j[i] = s.radius * 10 * (in.unit() - 0.5L);
  m.n[0] = 1;
  for (int i = 0; i < 3; ++i) m.n[i] = in.unit() - 0.5L;
  normalise(m.n, planar);
  place(m, s.overlap * in.log_uniform(-2, 1));

  robustness::verdict v;
  v.set_context(robustness::describe(law) + (planar ? "planar " : "") + (wild ? "wild " : "") +
                (A == 0 ? "A: " : A == 1 ? "B: " : "M: "));
  const ld dt_scale = s.time * in.log_uniform(-4, 0);
  const unsigned steps = 1 + in.below(64);

  if constexpr (A == 2) {
    // Hertz–Mindlin with G* such that k_t at the overlap scale is near the A composition's k_t.
    const auto tc = make_cundall<T, 3>(in, wild, s);
    const ld a_scale = std::sqrt(L(s.radius) * s.overlap);
    typename cohesive::mindlin<T, 3>::params mp{};
    mp.shear_modulus = to<T>(std::fmax(L(tc.parameters().stiffness), 1e-30L) / (8 * a_scale));
    mp.damping = tc.parameters().damping;
    mp.friction = tc.parameters().friction;
    mp.damping_per_radius = in.below(4) == 0 ? to<T>(L(mp.damping) / a_scale) : T(0);
    mp.unloading = in.flag() ? cohesive::mindlin_unloading::rescale : cohesive::mindlin_unloading::keep;
    mp.limit = tc.parameters().limit;
    const cohesive::mindlin<T, 3> t3(mp);
    const cohesive::mindlin<T, 2> t2(typename cohesive::mindlin<T, 2>::params{
        mp.shear_modulus, mp.damping, mp.friction, mp.damping_per_radius, mp.unloading, mp.limit});
    const auto r3 = make_rolling<T, 3>(in, wild, s);
    const auto& rp = r3.parameters();
    const cohesive::rolling_sds<T, 2> r2(rp.stiffness, rp.damping, rp.friction, rp.limit);
    using C3 = cohesive::contact<Normal, cohesive::mindlin<T, 3>, cohesive::rolling_sds<T, 3>>;
    using C2 = cohesive::contact<Normal, cohesive::mindlin<T, 2>, cohesive::rolling_sds<T, 2>>;
    const C3 c3(law, t3, r3);
    const C2 c2(law, t2, r2);
    run_steps(in, v, m, s, planar, wild, dt_scale, steps, c3, c2, /*twist_in_plane=*/false);
  } else if constexpr (A == 0) {
    const auto t3 = make_cundall<T, 3>(in, wild, s);
    const auto r3 = make_rolling<T, 3>(in, wild, s);
    const auto w3 = make_twisting<T>(in, wild, s);
    const auto& tp = t3.parameters();
    const auto& rp = r3.parameters();
    const cohesive::cundall_strack<T, 2> t2(tp.stiffness, tp.damping, tp.friction, tp.limit);
    const cohesive::rolling_sds<T, 2> r2(rp.stiffness, rp.damping, rp.friction, rp.limit);
    using C3 = cohesive::contact<Normal, cohesive::cundall_strack<T, 3>, cohesive::rolling_sds<T, 3>,
                                 cohesive::twisting_sds<T>>;
    using C2 = cohesive::contact<Normal, cohesive::cundall_strack<T, 2>, cohesive::rolling_sds<T, 2>>;
    const C3 c3(law, t3, r3, w3);
    const C2 c2(law, t2, r2);
    run_steps(in, v, m, s, planar, wild, dt_scale, steps, c3, c2, /*twist_in_plane=*/false);
  } else {
    const auto t3 = make_viscous<T, 3>(in, wild, s);
    const cohesive::viscous_coulomb<T, 2> t2(t3.parameters().damping, t3.parameters().friction,
                                             t3.parameters().limit);
    const auto tw = make_cundall<T, 3>(in, wild, s);
    const cohesive::twisting_marshall<T> w3(tw);
    using C3 = cohesive::contact<Normal, cohesive::viscous_coulomb<T, 3>, cohesive::none,
                                 cohesive::twisting_marshall<T>>;
    using C2 = cohesive::contact<Normal, cohesive::viscous_coulomb<T, 2>>;
    const C3 c3(law, t3, cohesive::none{}, w3);
    const C2 c2(law, t2);
    run_steps(in, v, m, s, planar, wild, dt_scale, steps, c3, c2, /*twist_in_plane=*/true);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  byte_source in(data, size);
  const unsigned a = in.below(3);  // A, B or M
  const auto go = [&](auto normal_tag) {
    using Normal = typename decltype(normal_tag)::type;
    switch (a) {
      case 0: run<Normal, 0>(in); break;
      case 1: run<Normal, 1>(in); break;
      default: run<Normal, 2>(in); break;
    }
  };
  switch (in.below(6)) {
    case 0: go(type_tag<cohesive::jkr_hooke<float>>{}); break;
    case 1: go(type_tag<cohesive::jkr_hooke<double>>{}); break;
    case 2: go(type_tag<cohesive::dmt_hertz<float>>{}); break;
    case 3: go(type_tag<cohesive::dmt_hertz<double>>{}); break;
    case 4: go(type_tag<cohesive::dmt_hooke_hysteretic<float>>{}); break;
    default: go(type_tag<cohesive::dmt_hooke_hysteretic<double>>{}); break;
  }
  return 0;
}
