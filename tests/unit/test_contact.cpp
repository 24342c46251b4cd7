// Unit tests of whole contacts (contact.hpp, geometry.hpp; docs/contact.md), part 1: the
// history layout (sizeof of every composition, pinned at compile time), the geometry (hand computations, an
// independent formula, walls, coincident centres, the plain-array entry point), action and
// reaction with angular-momentum balance, a 3D contact confined to a plane against the 2D
// contact, and the power overload against the plain one.
//
// The other parts: test_contact_objectivity.cpp (rotating and translating the configuration),
// test_contact_coulomb.cpp (the Coulomb bounds, history invariants, power terms, float versus
// double over random step sequences), test_contact_collision.cpp (oblique collisions: energy,
// the power integral) and test_contact_embedding.cpp (the host loop of docs/contact.md).
//
// Tolerances are written c·ε·scale with ε the machine epsilon of the type under test, the scale
// the sum of the magnitudes of the terms that are rounded (stated next to each check) and c a
// count of roundings, generous by a factor of a few.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <type_traits>

#include "contact_helpers.hpp"

namespace cz = cohesive;
using namespace contact_test;

namespace {

// ============================================================================================
// sizeof(history_type) of every composition: stateless parts add no bytes
// ============================================================================================

template <class C>
constexpr std::size_t history_bytes = sizeof(typename C::history_type);
template <class C>
constexpr bool history_empty = std::is_empty<typename C::history_type>::value;
template <class C>
constexpr bool history_trivial = std::is_trivially_copyable<typename C::history_type>::value;

/// Pins, for scalar S and dimension D, the size of every composition's history in bytes. With
/// s = sizeof(S): the Hookean-JKR and Hertzian-DMT laws store nothing, the hysteretic law one
/// scalar (δ_0); Cundall–Strack D scalars (ξ), viscous-Coulomb nothing, rolling_sds D scalars
/// (ψ), twisting_sds and twisting_marshall one scalar (φ). An empty history is an empty struct
/// (sizeof 1, std::is_empty).
template <class S, int D>
struct history_layout {
  using jkr = cz::jkr_hooke<S>;
  using dmt = cz::dmt_hertz<S>;
  using hys = cz::dmt_hooke_hysteretic<S>;
  using cs = cz::cundall_strack<S, D>;
  using vc = cz::viscous_coulomb<S, D>;
  using rs = cz::rolling_sds<S, D>;
  static constexpr std::size_t s = sizeof(S);
  static constexpr std::size_t d = static_cast<std::size_t>(D);

  // normal only
  static_assert(history_empty<contact<jkr>> && history_bytes<contact<jkr>> == 1, "jkr");
  static_assert(history_empty<contact<dmt>> && history_bytes<contact<dmt>> == 1, "dmt");
  static_assert(history_bytes<contact<hys>> == s, "hysteretic: δ_0");
  // + cundall_strack: D scalars
  static_assert(history_bytes<contact<jkr, cs>> == d * s, "jkr + cs");
  static_assert(history_bytes<contact<dmt, cs>> == d * s, "dmt + cs");
  static_assert(history_bytes<contact<hys, cs>> == (d + 1) * s, "hys + cs");
  // + viscous_coulomb: nothing
  static_assert(history_empty<contact<jkr, vc>> && history_bytes<contact<jkr, vc>> == 1, "jkr + vc");
  static_assert(history_empty<contact<dmt, vc>> && history_bytes<contact<dmt, vc>> == 1, "dmt + vc");
  static_assert(history_bytes<contact<hys, vc>> == s, "hys + vc");
  // + rolling
  static_assert(history_bytes<contact<jkr, cs, rs>> == 2 * d * s, "jkr + cs + rs");
  static_assert(history_bytes<contact<dmt, cs, rs>> == 2 * d * s, "dmt + cs + rs");
  static_assert(history_bytes<contact<hys, cs, rs>> == (2 * d + 1) * s, "hys + cs + rs");
  static_assert(history_bytes<contact<jkr, none, rs>> == d * s, "jkr + rs");
  static_assert(history_bytes<contact<jkr, vc, rs>> == d * s, "jkr + vc + rs");
  static_assert(history_bytes<contact<hys, vc, rs>> == (d + 1) * s, "hys + vc + rs");

  static_assert(history_trivial<contact<jkr>> && history_trivial<contact<hys>> &&
                    history_trivial<contact<hys, cs, rs>> && history_trivial<contact<dmt, vc>> &&
                    history_trivial<contact<jkr, none, rs>>,
                "histories are trivially copyable");
};

/// The 3D-only compositions (twisting).
template <class S>
struct history_layout_3d {
  using jkr = cz::jkr_hooke<S>;
  using dmt = cz::dmt_hertz<S>;
  using hys = cz::dmt_hooke_hysteretic<S>;
  using cs = cz::cundall_strack<S, 3>;
  using vc = cz::viscous_coulomb<S, 3>;
  using rs = cz::rolling_sds<S, 3>;
  using ts = cz::twisting_sds<S>;
  using tm = cz::twisting_marshall<S>;
  static constexpr std::size_t s = sizeof(S);

  static_assert(history_bytes<contact<jkr, cs, rs, ts>> == 7 * s, "jkr + cs + rs + ts");
  static_assert(history_bytes<contact<dmt, cs, rs, ts>> == 7 * s, "dmt + cs + rs + ts");
  static_assert(history_bytes<contact<hys, cs, rs, ts>> == 8 * s, "hys + cs + rs + ts");
  static_assert(history_bytes<contact<jkr, cs, rs, tm>> == 7 * s, "jkr + cs + rs + tm");
  static_assert(history_bytes<contact<hys, cs, rs, tm>> == 8 * s, "hys + cs + rs + tm");
  static_assert(history_bytes<contact<jkr, cs, none, ts>> == 4 * s, "jkr + cs + ts");
  static_assert(history_bytes<contact<jkr, cs, none, tm>> == 4 * s, "jkr + cs + tm");
  static_assert(history_bytes<contact<dmt, cs, none, tm>> == 4 * s, "dmt + cs + tm");
  static_assert(history_bytes<contact<hys, cs, none, tm>> == 5 * s, "hys + cs + tm");
  static_assert(history_bytes<contact<jkr, none, none, ts>> == s, "jkr + ts");
  static_assert(history_bytes<contact<dmt, none, none, tm>> == s, "dmt + tm");
  static_assert(history_bytes<contact<hys, none, none, ts>> == 2 * s, "hys + ts");
  static_assert(history_bytes<contact<jkr, vc, none, ts>> == s, "jkr + vc + ts");
  static_assert(history_bytes<contact<jkr, vc, rs, ts>> == 4 * s, "jkr + vc + rs + ts");
  static_assert(history_bytes<contact<jkr, none, rs, ts>> == 4 * s, "jkr + rs + ts");

  static_assert(history_trivial<contact<hys, cs, rs, ts>> && history_trivial<contact<jkr, cs, none, tm>>,
                "histories are trivially copyable");
};

template struct history_layout<float, 2>;
template struct history_layout<float, 3>;
template struct history_layout<double, 2>;
template struct history_layout<double, 3>;
template struct history_layout_3d<float>;
template struct history_layout_3d<double>;

// The contact object itself holds parameters only and is copied to a device as bytes.
static_assert(std::is_trivially_copyable<
                  contact<cz::jkr_hooke<float>, cz::cundall_strack<float, 3>, cz::rolling_sds<float, 3>,
                          cz::twisting_marshall<float>>>::value &&
                  std::is_trivially_copyable<contact<cz::dmt_hooke_hysteretic<>, cz::viscous_coulomb<>,
                                                     none, cz::twisting_sds<>>>::value &&
                  std::is_trivially_copyable<contact<cz::dmt_hertz<double>, cz::cundall_strack<double, 2>,
                                                     cz::rolling_sds<double, 2>>>::value,
              "contacts are trivially copyable");

// Spot values of the table in docs/contact.md (double, 3D), written out.
static_assert(history_bytes<contact<cz::jkr_hooke<>, cz::cundall_strack<>>> == 24, "");
static_assert(history_bytes<contact<cz::jkr_hooke<>, cz::cundall_strack<>, cz::rolling_sds<>,
                                    cz::twisting_sds<>>> == 56, "");
static_assert(history_bytes<contact<cz::dmt_hooke_hysteretic<>, cz::cundall_strack<>,
                                    cz::rolling_sds<>, cz::twisting_sds<>>> == 64, "");
static_assert(history_bytes<contact<cz::jkr_hooke<float>, cz::cundall_strack<float, 2>>> == 8, "");

// --------------------------------------------------------------------------------------------

template <class S>
constexpr double eps = static_cast<double>(std::numeric_limits<S>::epsilon());

template <class S>
bool same_bits(S a, S b) { return std::memcmp(&a, &b, sizeof a) == 0; }
template <class S, int N>
bool same_bits(const vector_t<S, N>& a, const vector_t<S, N>& b) {
  return std::memcmp(a.data(), b.data(), sizeof(S) * N) == 0;
}

template <class S, int Dim>
bool all_finite(const contact_result<S, Dim>& r) {
  return r.force.allFinite() && std::isfinite(angular_norm(r.torque_i)) &&
         std::isfinite(angular_norm(r.torque_j)) && std::isfinite(r.normal_force);
}

template <class S, int Dim>
bool geometry_same_bits(const contact_geometry<S, Dim>& a, const contact_geometry<S, Dim>& b) {
  bool same = same_bits(a.normal, b.normal) && same_bits(a.overlap, b.overlap) &&
              same_bits(a.overlap_rate, b.overlap_rate) &&
              same_bits(a.tangential_velocity, b.tangential_velocity) &&
              same_bits(a.arm_i, b.arm_i) && same_bits(a.arm_j, b.arm_j) &&
              same_bits(a.effective_radius, b.effective_radius) &&
              same_bits(a.effective_mass, b.effective_mass);
  if constexpr (Dim == 3) same = same && same_bits(a.relative_rotation, b.relative_rotation);
  else same = same && same_bits(a.relative_rotation, b.relative_rotation);
  return same;
}

}  // namespace

// ============================================================================================
// fresh histories
// ============================================================================================

TEMPLATE_TEST_CASE("contact history: {} is fresh, a lost contact resets it, default-init equals {}",
                   "[contact][history]", float, double) {
  using S = TestType;
  random_source rng(101);
  auto check = [&](const std::string& name, const auto& c, auto dim) {
    constexpr int Dim = decltype(dim)::value;
    using C = std::decay_t<decltype(c)>;
    INFO(name << " " << Dim << "D");
    using H = history_of<C>;
    if constexpr (!std::is_empty<H>::value) {
      const H fresh{};
      unsigned char zeros[sizeof(H)] = {};
      CHECK(std::memcmp(&fresh, zeros, sizeof(H)) == 0);  // {} = all parts at rest
      H defaulted;                                       // default-initialised: also fresh
      CHECK(std::memcmp(&defaulted, zeros, sizeof(H)) == 0);
    }
    sequence<Dim> seq(rng);
    H h{};
    bool loaded = false;
    for (int k = 0; k < 60; ++k) {
      const auto p = seq.next().template cast<S>();
      const auto g = geometry_of(p);
      const auto r = c.evaluate(g, S(time_step), h);
      if (g.overlap > S(0)) {
        loaded = loaded || !is_fresh<C>(h);
      } else {
        // contact lost: all zeros returned, history back to {}
        CHECK(is_fresh<C>(h));
        CHECK(r.force.isZero(0));
        CHECK(angular_norm(r.torque_i) == S(0));
        CHECK(angular_norm(r.torque_j) == S(0));
        CHECK(r.normal_force == S(0));
      }
    }
    if constexpr (!std::is_empty<H>::value) CHECK(loaded);  // the sequence did load a history
  };
  for_each_composition_all_laws<3, S>(
      [&](const std::string& n, const auto& c) { check(n, c, std::integral_constant<int, 3>{}); });
  for_each_composition_all_laws<2, S>(
      [&](const std::string& n, const auto& c) { check(n, c, std::integral_constant<int, 2>{}); });
}

// ============================================================================================
// geometry
// ============================================================================================

TEMPLATE_TEST_CASE("geometry, 3D: a hand computation", "[contact][geometry]", float, double) {
  using S = TestType;
  using V = vector_t<S, 3>;
  // j at the origin, radius 1/2; i at (5/4, 0, 0), radius 1: r = 5/4, δ = 1/4, n = e_x,
  // a_i = 1 − 1/8 = 7/8, a_j = 1/2 − 1/8 = 3/8. Every number below is exact in binary.
  const V xi(S(1.25), S(0), S(0)), xj(S(0), S(0), S(0));
  const V vi(S(-1), S(0.5), S(0.25)), vj(S(0.5), S(0), S(-0.5));
  const V wi(S(0.25), S(0.5), S(1)), wj(S(-2), S(1), S(2));
  const auto g = cz::make_geometry<S, 3>(xi, xj, vi, vj, wi, wj, S(1), S(0.5), S(2), S(3));
  // i's material point at the contact, x_i − a_i n: v_i + ω_i × (−7/8, 0, 0)
  //   ω_i × (−7/8, 0, 0) = (0·0 − 1·0, 1·(−7/8) − 0.25·0, 0.25·0 − 0.5·(−7/8)) = (0, −7/8, 7/16)
  //   → (−1, −3/8, 11/16)
  // j's material point, x_j + a_j n: v_j + ω_j × (3/8, 0, 0)
  //   ω_j × (3/8, 0, 0) = (0, 2·3/8, −1·3/8) = (0, 3/4, −3/8) → (1/2, 3/4, −7/8)
  // v_c = (−3/2, −9/8, 25/16); δ̇ = −v_c·n = 3/2 (approaching); v_t = (0, −9/8, 25/16)
  CHECK(g.normal == V(S(1), S(0), S(0)));
  CHECK(g.overlap == S(0.25));
  CHECK(g.arm_i == S(0.875));
  CHECK(g.arm_j == S(0.375));
  CHECK(g.overlap_rate == S(1.5));
  CHECK(g.tangential_velocity == V(S(0), S(-1.125), S(1.5625)));
  CHECK(g.relative_rotation == V(S(2.25), S(-0.5), S(-1)));
  // R_eff = 1·(1/2)/(3/2) = 1/3, m_eff = 2·3/5 = 6/5 (rounded once or twice)
  CHECK(std::fabs(to_double(g.effective_radius) - 1.0 / 3) <= 4 * eps<S> / 3);
  CHECK(std::fabs(to_double(g.effective_mass) - 1.2) <= 4 * eps<S> * 1.2);
  CHECK(g.in_contact());
}

TEMPLATE_TEST_CASE("geometry, 2D: a hand computation", "[contact][geometry]", float, double) {
  using S = TestType;
  using V = vector_t<S, 2>;
  // j at the origin, radius 1/2; i at (0, 5/4), radius 1: n = e_y, δ = 1/4, a_i = 7/8, a_j = 3/8.
  // ω × r = ω (−r_y, r_x).
  //   i's point: v_i + 2 × (0, −7/8) = (1, −1/2) + 2·(7/8, 0) = (11/4, −1/2)
  //   j's point: v_j + (−1) × (0, 3/8) = (1/4, 1/2) + (−1)·(−3/8, 0) = (5/8, 1/2)
  //   v_c = (17/8, −1); δ̇ = −v_c·n = 1; v_t = (17/8, 0)
  const auto g = cz::make_geometry<S, 2>(V(S(0), S(1.25)), V(S(0), S(0)), V(S(1), S(-0.5)),
                                         V(S(0.25), S(0.5)), S(2), S(-1), S(1), S(0.5), S(1), S(1));
  CHECK(g.normal == V(S(0), S(1)));
  CHECK(g.overlap == S(0.25));
  CHECK(g.overlap_rate == S(1));
  CHECK(g.tangential_velocity == V(S(2.125), S(0)));
  CHECK(g.relative_rotation == S(3));
  CHECK(g.effective_mass == S(0.5));
}

TEST_CASE("geometry: overlap rate is dδ/dt, positive while approaching", "[contact][geometry]") {
  // Straight-line motion (spin does not move the centres): δ(t) = R_i + R_j − |x_i − x_j + t u|,
  // so dδ/dt at t = 0 is −(x_i − x_j)·u/|x_i − x_j| = δ̇ exactly; the centred difference with step
  // τ has error τ² |δ'''|/6 ≲ τ² |u|³/r² (r ≥ 0.6 here) and rounding ~ ε (R_i + R_j + |x|)/τ.
  random_source rng(7);
  worst_case w;
  for (int k = 0; k < 500; ++k) {
    sequence<3> seq(rng);
    const auto p = seq.next();
    const auto g = geometry_of(p);
    const double tau = 1e-5;
    auto overlap_at = [&](double t) {
      auto q = p;
      q.i.x += t * p.i.v;
      q.j.x += t * p.j.v;
      return geometry_of(q).overlap;
    };
    const double fd = (overlap_at(tau) - overlap_at(-tau)) / (2 * tau);
    const double scale = (p.i.v - p.j.v).norm();
    const double lengths = p.i.radius + p.j.radius + p.i.x.norm() + p.j.x.norm();
    w.update(std::fabs(fd - g.overlap_rate),
             1e-9 * (1 + scale) * (1 + scale) * (1 + scale) + 64 * eps<double> * lengths / tau,
             [&] { return "sample " + std::to_string(k); });
    // sign: moving i towards j along n makes δ̇ positive
    auto q = p;
    q.i.v = -0.3 * g.normal;
    q.j.v = 0.2 * g.normal;
    CHECK(geometry_of(q).overlap_rate > 0);
    // exactly 1/2 in exact arithmetic (the spin moves the contact points across n only);
    // rounding of (a ω) × n, dotted with n: ε (|a_i ω_i| + |a_j ω_j|) a few times
    const double spin = p.i.radius * p.i.w.norm() + p.j.radius * p.j.w.norm();
    CHECK(std::fabs(geometry_of(q).overlap_rate - 0.5) <= 8 * eps<double> * (1 + spin));
  }
  INFO(w.where);
  CHECK(w.ok());
}

TEST_CASE("geometry: the contact-point velocity against an independent formula", "[contact][geometry]") {
  // v_c = (v_i + ω_i × (x_c − x_i)) − (v_j + ω_j × (x_c − x_j)), with the contact point x_c at
  // distance R_i − δ/2 from x_i along −n, computed here in long double from the raw inputs.
  random_source rng(8);
  worst_case w;
  using L = Eigen::Matrix<long double, 3, 1>;
  auto cross = [](const L& a, const L& b) {
    return L(a.y() * b.z() - a.z() * b.y(), a.z() * b.x() - a.x() * b.z(),
             a.x() * b.y() - a.y() * b.x());
  };
  for (int k = 0; k < 1000; ++k) {
    sequence<3> seq(rng);
    const auto p = seq.next();
    const auto g = geometry_of(p);
    const L xi = p.i.x.cast<long double>(), xj = p.j.x.cast<long double>();
    const L d = xi - xj;
    const long double r = d.norm();
    const L n = d / r;
    using ld = long double;
    const long double delta = static_cast<ld>(p.i.radius) + static_cast<ld>(p.j.radius) - r;
    const L xc = xi - (static_cast<ld>(p.i.radius) - delta / 2) * n;
    const L ui = p.i.v.cast<long double>() + cross(p.i.w.cast<long double>(), L(xc - xi));
    const L uj = p.j.v.cast<long double>() + cross(p.j.w.cast<long double>(), L(xc - xj));
    const L vc = ui - uj;
    const long double rate = -vc.dot(n);
    const L vt = vc - vc.dot(n) * n;
    // scale: |v| + |ω| R, rounded through ~10 operations, plus ε r |ω| from the arms and ε |v_c|
    // from n; arms up to 100 (a big sphere j): the rounding of x_c − x_j is ε·100·|ω_j|.
    const double scale = p.i.v.norm() + p.j.v.norm() + p.i.w.norm() * p.i.radius +
                         p.j.w.norm() * p.j.radius + p.i.x.norm() + p.j.x.norm();
    const double tol = 64 * eps<double> * scale * (1 + p.i.w.norm() + p.j.w.norm());
    w.update(static_cast<double>((g.tangential_velocity.cast<long double>() - vt).norm()), tol,
             [&] { return "v_t, sample " + std::to_string(k); });
    w.update(static_cast<double>(std::fabs(static_cast<ld>(g.overlap_rate) - rate)), tol,
             [&] { return "overlap rate, sample " + std::to_string(k); });
    w.update(static_cast<double>(std::fabs(static_cast<ld>(g.overlap) - delta)), 16 * eps<double> * (p.i.x.norm() + p.j.x.norm() + p.i.radius + p.j.radius),
             [&] { return "overlap, sample " + std::to_string(k); });
    w.update(std::fabs(g.normal.norm() - 1), 4 * eps<double>, [&] { return "|n| = 1"; });
    w.update(static_cast<double>((g.normal.cast<long double>() - n).norm()), 8 * eps<double>,
             [&] { return "n, sample " + std::to_string(k); });
    w.update(std::fabs(g.arm_i + g.arm_j - static_cast<double>(r)), 8 * eps<double> * (p.i.radius + p.j.radius),
             [&] { return "a_i + a_j = |x_i − x_j|"; });
  }
  INFO(w.where);
  CHECK(w.ok());
}

TEMPLATE_TEST_CASE("geometry: the plain-array entry point equals the Eigen one, bit for bit",
                   "[contact][geometry]", float, double) {
  using S = TestType;
  random_source rng(9);
  for (int k = 0; k < 200; ++k) {
    {
      sequence<3> seq(rng);
      const auto p = seq.next().template cast<S>();
      const auto a = geometry_of(p);
      const auto b = cz::make_geometry<3>(p.i.x.data(), p.j.x.data(), p.i.v.data(), p.j.v.data(),
                                          p.i.w.data(), p.j.w.data(), p.i.radius, p.j.radius,
                                          p.i.mass, p.j.mass);
      CHECK(geometry_same_bits(a, b));
      // from a host's own array-of-structs layout (no Eigen types at all)
      S x[2][3], v[2][3], w[2][3];
      for (int c = 0; c < 3; ++c) {
        x[0][c] = p.i.x[c], x[1][c] = p.j.x[c], v[0][c] = p.i.v[c], v[1][c] = p.j.v[c];
        w[0][c] = p.i.w[c], w[1][c] = p.j.w[c];
      }
      const auto e = cz::make_geometry<3>(x[0], x[1], v[0], v[1], w[0], w[1], p.i.radius,
                                          p.j.radius, p.i.mass, p.j.mass);
      CHECK(geometry_same_bits(a, e));
    }
    {
      sequence<2> seq(rng);
      const auto p = seq.next().template cast<S>();
      const auto a = geometry_of(p);
      const auto b = cz::make_geometry<2>(p.i.x.data(), p.j.x.data(), p.i.v.data(), p.j.v.data(),
                                          &p.i.w, &p.j.w, p.i.radius, p.j.radius, p.i.mass, p.j.mass);
      CHECK(geometry_same_bits(a, b));
    }
  }
}

TEMPLATE_TEST_CASE("geometry: walls (infinite mass; infinite radius)", "[contact][geometry][wall]",
                   float, double) {
  using S = TestType;
  using V = vector_t<S, 3>;
  const S inf = std::numeric_limits<S>::infinity();
  const V vi(S(0.5), S(-0.25), S(-1)), wi(S(1), S(2), S(-0.5)), zero = V::Zero();

  SECTION("a fixed sphere, m_j = +inf: m_eff = m_i, the rest as for any pair") {
    for (S mi : {S(1), S(1.7), S(3), S(0.1)}) {
      const auto g = cz::make_geometry<S, 3>(V(S(0), S(0), S(1.375)), zero, vi, zero, wi, zero,
                                             S(1), S(0.5), mi, inf);
      CHECK(std::fabs(to_double(g.effective_mass) - to_double(mi)) <= 2 * eps<S> * to_double(mi));
      CHECK(g.overlap == S(0.125));
      CHECK(std::isfinite(g.overlap_rate));
      CHECK(g.tangential_velocity.allFinite());
      // and a whole contact on it is finite
      const auto law = jkr_law<S>();
      const contact<cz::jkr_hooke<S>, cz::cundall_strack<S, 3>, cz::rolling_sds<S, 3>,
                    cz::twisting_sds<S>>
          c(law, parts<cz::jkr_hooke<S>, 3>::cundall_strack(), parts<cz::jkr_hooke<S>, 3>::rolling(),
            parts<cz::jkr_hooke<S>, 3>::twisting());
      history_of<decltype(c)> h{};
      CHECK(all_finite(c.evaluate(g, S(time_step), h)));
    }
  }

  SECTION("a large sphere tends to the flat wall: n, δ, δ̇, v_t of the half-space") {
    // Flat wall z = 0 under a sphere of radius 1 at height 7/8 (δ = 1/8), wall at rest. The
    // half-space values: n = e_z, δ = 1/8, δ̇ = −v_i,z = 1, a_i = 15/16,
    // v_t = v_i,t − a_i ω_i × n = (1/2, −1/4) − 15/16 (ω_y, −ω_x) = (1/2 − 15/8, −1/4 + 15/16).
    // A sphere of radius R_j, centre at −(R_j − δ_j) e_z below i's contact point, approaches this
    // as 1/R_j; rounding of δ = R_i + R_j − r grows as ε R_j. R_j = 2^10 in float, 2^20 in double.
    const S big = std::is_same<S, float>::value ? S(1024) : S(1048576);
    const auto g = cz::make_geometry<S, 3>(V(S(0), S(0), S(0.875)), V(S(0), S(0), -big), vi, zero,
                                           wi, zero, S(1), big, S(1), inf);
    const double tol = 4 / to_double(big) + 64 * eps<S> * to_double(big);
    CHECK(std::fabs(to_double(g.overlap) - 0.125) <= tol);
    CHECK(std::fabs(to_double(g.overlap_rate) - 1.0) <= tol);
    CHECK(std::fabs(to_double(g.tangential_velocity.x()) - (0.5 - 15.0 / 8)) <= tol);
    CHECK(std::fabs(to_double(g.tangential_velocity.y()) - (-0.25 + 15.0 / 16)) <= tol);
    CHECK(std::fabs(to_double(g.tangential_velocity.z())) <= tol);
    CHECK(std::fabs(to_double(g.effective_radius) - 1.0) <= tol);
    CHECK(g.effective_mass == S(1));
  }

  SECTION("make_wall_geometry is the R_j -> inf limit: the half-space values exactly") {
    // The same flat wall z = 0 at rest under the same sphere: n = e_z, δ = 1/8, δ̇ = 1,
    // a_i = 15/16, v_t = (1/2 − 15/8, −1/4 + 15/16, 0), R_eff = R_i, m_eff = m_i.
    const auto g = cz::make_wall_geometry<S, 3>(V(S(0), S(0), S(0.875)), vi, wi, S(1), S(1), zero,
                                                V(S(0), S(0), S(1)), zero);
    const double tol = 16 * eps<S>;
    CHECK(g.normal == V(S(0), S(0), S(1)));
    CHECK(std::fabs(to_double(g.overlap) - 0.125) <= tol);
    CHECK(std::fabs(to_double(g.overlap_rate) - 1.0) <= tol);
    CHECK(std::fabs(to_double(g.arm_i) - 15.0 / 16) <= tol);
    CHECK(std::fabs(to_double(g.tangential_velocity.x()) - (0.5 - 15.0 / 8)) <= tol);
    CHECK(std::fabs(to_double(g.tangential_velocity.y()) - (-0.25 + 15.0 / 16)) <= tol);
    CHECK(std::fabs(to_double(g.tangential_velocity.z())) <= tol);
    CHECK(g.effective_radius == S(1));
    CHECK(g.effective_mass == S(1));
  }
}

TEMPLATE_TEST_CASE("geometry and contact: coincident centres stay finite", "[contact][geometry]",
                   float, double) {
  using S = TestType;
  using V = vector_t<S, 3>;
  const V x(S(0.25), S(-1), S(2));
  const auto g = cz::make_geometry<S, 3>(x, x, V(S(1), S(0), S(0)), V(S(0), S(1), S(0)),
                                         V(S(0), S(0), S(3)), V(S(1), S(0), S(0)), S(0.5), S(0.5),
                                         S(1), S(1));
  CHECK(g.normal == V::UnitX());
  CHECK(g.overlap == S(1));
  CHECK(std::isfinite(g.overlap_rate));
  CHECK(g.tangential_velocity.allFinite());
  CHECK(std::isfinite(g.arm_i));
  for_each_composition_all_laws<3, S>([&](const std::string& name, const auto& c) {
    INFO(name);
    history_of<std::decay_t<decltype(c)>> h{};
    power_breakdown<S> pw;
    for (int k = 0; k < 3; ++k) {
      CHECK(all_finite(c.evaluate(g, S(time_step), h)));
      CHECK(all_finite(c.evaluate(g, S(time_step), h, pw)));
      CHECK(std::isfinite(pw.total()));
    }
  });
  const auto g2 = cz::make_geometry<S, 2>(vector_t<S, 2>(S(1), S(1)), vector_t<S, 2>(S(1), S(1)),
                                          vector_t<S, 2>(S(1), S(0)), vector_t<S, 2>::Zero(), S(2),
                                          S(0), S(0.5), S(0.5), S(1), S(1));
  CHECK(g2.normal == vector_t<S, 2>::UnitX());
  for_each_composition_all_laws<2, S>([&](const std::string& name, const auto& c) {
    INFO(name);
    history_of<std::decay_t<decltype(c)>> h{};
    CHECK(all_finite(c.evaluate(g2, S(time_step), h)));
  });
}

// ============================================================================================
// action and reaction; angular momentum
// ============================================================================================

namespace {

/// Over random step sequences, the pair evaluated as (i, j) and as (j, i), each with its own
/// history: exchanging the bodies negates n and v_t and keeps δ, δ̇, the rolling velocity
/// R_eff (ω_i − ω_j) × n and the twisting rate (ω_i − ω_j)·n, so the swapped contact must return
/// the opposite force, the torques exchanged, the same normal force, and keep the opposite
/// tangential spring, the same rolling displacement and the same twist angle.
/// Also the balance of angular momentum about the origin: with the lever arms a_i = R_i − δ/2,
/// a_j = R_j − δ/2 the contact point x_i − a_i n = x_j + a_j n is the same for both bodies, so
///   x_i × F + τ_i + x_j × (−F) + τ_j = (x_i − x_j) × F − (a_i + a_j) n × F_t = 0
/// (x_i − x_j = (a_i + a_j) n; the normal force has no moment about the line of centres; the
/// rolling and twisting torques are equal and opposite).
template <int Dim, class S>
void check_action_reaction(std::uint64_t seed) {
  random_source rng(seed);
  for_each_composition_all_laws<Dim, S>([&](const std::string& name, const auto& c) {
    using C = std::decay_t<decltype(c)>;
    worst_case swap_err, momentum_err;
    for (int seq_index = 0; seq_index < 6; ++seq_index) {
      sequence<Dim> seq(rng);
      history_of<C> h{}, hs{};
      for (int k = 0; k < 80; ++k) {
        const auto p = seq.next().template cast<S>();
        const auto r = c.evaluate(geometry_of(p), S(time_step), h);
        const auto rs = c.evaluate(geometry_of(swapped(p)), S(time_step), hs);
        // scale of the rounded terms: forces and torques of the step, lever arms up to R_j
        const double f = to_double(r.force.norm()) + std::fabs(to_double(r.normal_force));
        const double tq = angular_norm(to_double(r.torque_i)) + angular_norm(to_double(r.torque_j));
        auto at = [&] { return name + ", sequence " + std::to_string(seq_index) + " step " + std::to_string(k); };
        swap_err.update(to_double((rs.force + r.force).norm()), 8 * eps<S> * f, [&] { return "F_swapped + F, " + at(); });
        swap_err.update(angular_norm(to_double(rs.torque_i - r.torque_j)), 8 * eps<S> * tq, [&] { return "τ_i,swapped − τ_j, " + at(); });
        swap_err.update(angular_norm(to_double(rs.torque_j - r.torque_i)), 8 * eps<S> * tq, [&] { return "τ_j,swapped − τ_i, " + at(); });
        swap_err.update(std::fabs(to_double(rs.normal_force - r.normal_force)), 8 * eps<S> * f, [&] { return "N, " + at(); });
        const double spring = to_double(spring_of<C, Dim>(h).norm());
        swap_err.update(to_double((spring_of<C, Dim>(hs) + spring_of<C, Dim>(h)).norm()), 8 * eps<S> * spring,
                        [&] { return "ξ_swapped + ξ, " + at(); });
        const double roll = to_double(rolling_of<C, Dim>(h).norm());
        swap_err.update(to_double((rolling_of<C, Dim>(hs) - rolling_of<C, Dim>(h)).norm()), 8 * eps<S> * roll,
                        [&] { return "ψ_swapped − ψ, " + at(); });
        swap_err.update(std::fabs(to_double(twist_of<C>(hs) - twist_of<C>(h))), 8 * eps<S> * std::fabs(to_double(twist_of<C>(h))),
                        [&] { return "φ_swapped − φ, " + at(); });
        // angular momentum about the origin; rounding ε (|x_i| + |x_j| + R_i + R_j) |F| per term
        const vector_t<S, Dim> F = r.force;
        const double lever = to_double(p.i.x.norm() + p.j.x.norm() + p.i.radius + p.j.radius);
        if constexpr (Dim == 3) {
          const vector_t<S, 3> total = cz::detail::cross(p.i.x, F) + r.torque_i -
                                       cz::detail::cross(p.j.x, F) + r.torque_j;
          momentum_err.update(to_double(total.norm()), 32 * eps<S> * (lever * to_double(F.norm()) + tq),
                              [&] { return "Σ torque about 0, " + at(); });
        } else {
          const S total = cz::detail::cross(p.i.x, F) + r.torque_i - cz::detail::cross(p.j.x, F) + r.torque_j;
          momentum_err.update(std::fabs(to_double(total)), 32 * eps<S> * (lever * to_double(F.norm()) + tq),
                              [&] { return "Σ torque about 0, " + at(); });
        }
      }
    }
    INFO(swap_err.where);
    CHECK(swap_err.ok());
    INFO(momentum_err.where);
    CHECK(momentum_err.ok());
  });
}

}  // namespace

TEST_CASE("action and reaction, and angular momentum balance, 3D", "[contact][reaction]") {
  check_action_reaction<3, double>(21);
  check_action_reaction<3, float>(22);
}

TEST_CASE("action and reaction, and angular momentum balance, 2D", "[contact][reaction]") {
  check_action_reaction<2, double>(23);
  check_action_reaction<2, float>(24);
}

// ============================================================================================
// a 3D contact confined to a plane gives the 2D result
// ============================================================================================

namespace {

template <class P>
struct lift;  // the 3D part with the parameters of a 2D one
template <>
struct lift<none> {
  using type = none;
  static none make(const none&) { return none{}; }
};
template <class S>
struct lift<cz::cundall_strack<S, 2>> {
  using type = cz::cundall_strack<S, 3>;
  static type make(const cz::cundall_strack<S, 2>& p) {
    const auto& q = p.parameters();
    return type(q.stiffness, q.damping, q.friction, q.limit);
  }
};
template <class S>
struct lift<cz::viscous_coulomb<S, 2>> {
  using type = cz::viscous_coulomb<S, 3>;
  static type make(const cz::viscous_coulomb<S, 2>& p) {
    const auto& q = p.parameters();
    return type(q.damping, q.friction, q.limit);
  }
};
template <class S>
struct lift<cz::rolling_sds<S, 2>> {
  using type = cz::rolling_sds<S, 3>;
  static type make(const cz::rolling_sds<S, 2>& p) {
    const auto& q = p.parameters();
    return type(q.stiffness, q.damping, q.friction, q.limit);
  }
};

template <class S>
pair_state<S, 3> embed(const pair_state<S, 2>& p) {
  pair_state<S, 3> o;
  auto one = [](const body<S, 2>& b, body<S, 3>& e) {
    e.x = vector_t<S, 3>(b.x.x(), b.x.y(), S(0));
    e.v = vector_t<S, 3>(b.v.x(), b.v.y(), S(0));
    e.w = vector_t<S, 3>(S(0), S(0), b.w);
    e.radius = b.radius;
    e.mass = b.mass;
  };
  one(p.i, o.i);
  one(p.j, o.j);
  return o;
}

template <class C2, class C3>
void compare_planar(const std::string& name, const C2& c2, const C3& c3, std::uint64_t seed) {
  using S = typename C2::scalar_type;
  random_source rng(seed);
  worst_case w;
  for (int s = 0; s < 8; ++s) {
    sequence<2> seq(rng);
    history_of<C2> h2{};
    history_of<C3> h3{};
    for (int k = 0; k < 80; ++k) {
      const auto p2 = seq.next().template cast<S>();
      const auto r2 = c2.evaluate(geometry_of(p2), S(time_step), h2);
      const auto r3 = c3.evaluate(geometry_of(embed(p2)), S(time_step), h3);
      // The 3D arithmetic adds exact zeros to the 2D one: equal up to the order of sums.
      const double f = to_double(r2.force.norm()) + std::fabs(to_double(r2.normal_force));
      const double tq = std::fabs(to_double(r2.torque_i)) + std::fabs(to_double(r2.torque_j));
      auto at = [&] { return name + ", sequence " + std::to_string(s) + " step " + std::to_string(k); };
      const vector_t<S, 3> f2(r2.force.x(), r2.force.y(), S(0));
      w.update(to_double((r3.force - f2).norm()), 4 * eps<S> * f, [&] { return "force, " + at(); });
      w.update(to_double((r3.torque_i - vector_t<S, 3>(S(0), S(0), r2.torque_i)).norm()), 4 * eps<S> * tq,
               [&] { return "torque_i, " + at(); });
      w.update(to_double((r3.torque_j - vector_t<S, 3>(S(0), S(0), r2.torque_j)).norm()), 4 * eps<S> * tq,
               [&] { return "torque_j, " + at(); });
      w.update(std::fabs(to_double(r3.normal_force - r2.normal_force)), 4 * eps<S> * f, [&] { return "N, " + at(); });
      const vector_t<S, 2> xi2 = spring_of<C2, 2>(h2);
      const vector_t<S, 3> xi3 = spring_of<C3, 3>(h3);
      w.update(to_double((xi3 - vector_t<S, 3>(xi2.x(), xi2.y(), S(0))).norm()), 4 * eps<S> * to_double(xi2.norm()),
               [&] { return "spring, " + at(); });
      const vector_t<S, 2> psi2 = rolling_of<C2, 2>(h2);
      const vector_t<S, 3> psi3 = rolling_of<C3, 3>(h3);
      w.update(to_double((psi3 - vector_t<S, 3>(psi2.x(), psi2.y(), S(0))).norm()), 4 * eps<S> * to_double(psi2.norm()),
               [&] { return "rolling displacement, " + at(); });
      w.update(std::fabs(to_double(twist_of<C3>(h3))), 0.0, [&] { return "twist angle stays 0, " + at(); });
    }
  }
  INFO(w.where);
  CHECK(w.ok());
}

template <class S>
void check_planar_all(std::uint64_t seed) {
  for_each_composition_all_laws<2, S>([&](const std::string& name, const auto& c2) {
    using C2 = std::decay_t<decltype(c2)>;
    using L = typename C2::normal_type;
    using T3 = typename lift<typename C2::tangential_type>::type;
    using R3 = typename lift<typename C2::rolling_type>::type;
    const T3 t3 = lift<typename C2::tangential_type>::make(c2.tangential());
    const R3 r3 = lift<typename C2::rolling_type>::make(c2.rolling());
    compare_planar(name, c2, contact<L, T3, R3>(c2.normal(), t3, r3), seed);
    // with twisting resistance added in 3D: the spin has no component along an in-plane normal,
    // so the twisting part adds nothing
    compare_planar(name + " (3D + twisting_sds)", c2,
                   contact<L, T3, R3, cz::twisting_sds<S>>(c2.normal(), t3, r3,
                                                           parts<L, 3>::twisting()),
                   seed);
    compare_planar(name + " (3D + twisting_marshall)", c2,
                   contact<L, T3, R3, cz::twisting_marshall<S>>(c2.normal(), t3, r3,
                                                                parts<L, 3>::marshall()),
                   seed);
  });
}

}  // namespace

TEST_CASE("a 3D contact confined to the plane z = 0 gives the 2D result", "[contact][planar]") {
  check_planar_all<double>(31);
  check_planar_all<float>(32);
}

// ============================================================================================
// the power overload returns bit-identical forces and histories
// ============================================================================================

namespace {

template <int Dim, class S>
void check_power_overload(std::uint64_t seed) {
  random_source rng(seed);
  for_each_composition_all_laws<Dim, S>([&](const std::string& name, const auto& c) {
    using C = std::decay_t<decltype(c)>;
    long mismatches = 0;
    std::string first;
    for (int s = 0; s < 4; ++s) {
      sequence<Dim> seq(rng);
      history_of<C> h{}, hp{};
      for (int k = 0; k < 80; ++k) {
        const auto g = geometry_of(seq.next().template cast<S>());
        power_breakdown<S> pw;
        const auto r = c.evaluate(g, S(time_step), h);
        const auto rp = c.evaluate(g, S(time_step), hp, pw);
        const bool same = same_bits(r.force, rp.force) && same_bits(r.torque_i, rp.torque_i) &&
                          same_bits(r.torque_j, rp.torque_j) &&
                          same_bits(r.normal_force, rp.normal_force) &&
                          (std::is_empty<history_of<C>>::value ||
                           std::memcmp(&h, &hp, sizeof h) == 0);
        if (!same && mismatches++ == 0)
          first = name + ", sequence " + std::to_string(s) + " step " + std::to_string(k);
      }
    }
    INFO(first);
    CHECK(mismatches == 0);
  });
}

}  // namespace

TEST_CASE("evaluate with and without the power breakdown: bit-identical results", "[contact][power]") {
  check_power_overload<3, double>(41);
  check_power_overload<3, float>(42);
  check_power_overload<2, double>(43);
  check_power_overload<2, float>(44);
}

TEST_CASE("cundall_strack with k_t = 0: the dashpot and the slider alone, as LAMMPS allows",
          "[contact][tangential]") {
  // LAMMPS's `tangential linear_history 0 gamma_t mu`: no spring force; F_t = −m_eff γ_t v_t
  // capped at μ F_n,crit, whatever ξ records.
  const cohesive::cundall_strack<double, 3> t(0.0, 2.0, 0.5);
  CHECK(cohesive::cundall_strack<double, 3>::check({0.0, 2.0, 0.5}).ok());
  CHECK_FALSE(cohesive::cundall_strack<double, 3>::check({-1.0, 2.0, 0.5}).ok());
  cohesive::contact_geometry<double, 3> g{};
  g.normal = cohesive::vector_t<double, 3>(0, 0, 1);
  g.effective_mass = 0.5;
  cohesive::cundall_strack<double, 3>::history_type h{};
  for (const double v : {1e-3, 0.1, 10.0}) {
    g.tangential_velocity = cohesive::vector_t<double, 3>(v, 0, 0);
    for (int step = 0; step < 5; ++step) {
      double power = 0;
      const auto f = t.force<true>(g, 1e-3, 4.0, 1.0, h, &power);  // μ |N_el + 2N_c| = 3
      const double expect = -std::min(0.5 * 2.0 * v, 3.0);
      CHECK(f.x() == Approx(expect).epsilon(1e-15));
      CHECK(f.y() == 0.0);
      CHECK(power == Approx(-expect * v).epsilon(1e-15));  // no spring energy: all dissipated
      CHECK(t.stored_energy(h) == 0.0);
    }
  }
}
