// Unit tests of cohesive::with_adhesion and the simple adhesion parts (adhesion_parts.hpp;
// docs/models.md, "Adhesion added to a repulsive law").
//
// Oracles written here, independent of the headers: the constant pull with a linear tail as a
// piecewise function in long double; the lens area from the intersection of two sphere
// equations (the plane of intersection at x = (r² + R_i² − R_j²)/(2r) from centre i, a² =
// R_i² − x²); works by adaptive Gauss–Kronrod quadrature (tests/support/oracles.hpp); the
// damped collision by a classical RK4 integration written in this file, with the crossing of
// each force junction located by bisection on the step. Parameters span many decades
// (log-uniform) with fixed seeds.
#include <catch2/catch.hpp>
#include <cohesive/adhesive.hpp>
#include <cohesive/batch.hpp>
#include <cohesive/collision.hpp>
#include <cohesive/contact.hpp>
#include <cohesive/dmt_hertz.hpp>
#include <cohesive/jkr_hooke.hpp>
#include <cohesive/tangential.hpp>

#include <cmath>
#include <limits>
#include <type_traits>
#include <vector>

#include "oracles.hpp"

using cohesive::irreversible_adhesion;
using cohesive::reversible_adhesion;
using cohesive::sjkr_area;
using cohesive::sjkr_cohesion;
using cohesive::with_adhesion;
using oracle::real;

namespace {

constexpr real pi_l = 3.141592653589793238462643383279502884L;

/// The constant pull with its linear tail, written from its definition.
real tail_oracle(real f0, real ka, real d) {
  const real r = f0 / ka;
  if (d >= 0) return -f0;
  if (d > -r) return -ka * d - f0;
  return 0;
}

/// The area of the circle where two spheres (radii a, b, centres r apart) intersect, from the
/// two sphere equations, in binary128: a² = a² − x² cancels at small overlap (relative error
/// about ε_q (a + b)²/a², ε_q = 2^-113), far below the double being checked.
__extension__ typedef __float128 quad;
real lens_oracle(real a_ld, real b_ld, real overlap_ld) {
  const quad a = static_cast<quad>(static_cast<double>(a_ld));
  const quad b = static_cast<quad>(static_cast<double>(b_ld));
  const quad r = a + b - static_cast<quad>(static_cast<double>(overlap_ld));
  const quad x = (r * r + a * a - b * b) / (2 * r);
  const quad radius2 = a * a - x * x;
  return radius2 > 0 ? pi_l * static_cast<real>(radius2) : 0;
}

template <class T>
using hooke = cohesive::jkr_hooke<T>;  // with N_c = 0: k_n δ + m_eff γ_n δ̇ for δ > 0

}  // namespace

// ---- the parts ---------------------------------------------------------------------------

TEMPLATE_TEST_CASE("reversible and irreversible adhesion: closed form, junctions, range",
                   "[adhesive]", float, double) {
  using T = TestType;
  oracle::random_source rng(0xad4e51);
  for (int i = 0; i < 300; ++i) {
    const real f0 = oracle::representable<T>(rng.log_uniform(1e-6L, 1e6L));
    const real ka = oracle::representable<T>(rng.log_uniform(1e-4L, 1e8L));
    const reversible_adhesion<T> rev(static_cast<T>(f0), static_cast<T>(ka));
    const irreversible_adhesion<T> irr(static_cast<T>(f0), static_cast<T>(ka));
    const real r = f0 / ka;
    INFO("f0 = " << f0 << ", ka = " << ka);
    CHECK(std::fabs(real(rev.interaction_range()) / r - 1) < 2 * oracle::eps<T>());
    CHECK(real(irr.interaction_range()) == real(rev.interaction_range()));
    CHECK(real(rev.adhesion()) == f0);
    // values on each piece, relative to f0 (the tail's force is k_a(δ + r) ≤ f0)
    for (const real u : {-1.5L, -0.999L, -0.7L, -0.3L, -1e-3L, 0.0L, 1e-3L, 0.5L, 7.0L}) {
      const T d = static_cast<T>(u * r);
      const real expect = tail_oracle(f0, ka, real(d));
      const real got = real(rev.force(d, T(0), T(1)));
      CHECK(std::fabs(got - expect) <= 4 * oracle::eps<T>() * f0);
      CHECK(real(rev.elastic_force(d)) == got);
      CHECK(rev.engaged(d) == (real(d) > -real(rev.interaction_range())));
      CHECK(rev.touching(d) == (d > T(0)));
    }
    // continuity at δ = 0 and δ = −r, within the tail's slope over one rounding step
    const T tiny = static_cast<T>(r * 1e-4L);
    CHECK(std::fabs(real(rev.elastic_force(-tiny)) - real(rev.elastic_force(T(0)))) <=
          2e-4L * f0 + 4 * oracle::eps<T>() * f0);
    const T near_end = static_cast<T>(-r * (1 - 1e-4L));
    CHECK(std::fabs(real(rev.elastic_force(near_end))) <= 2e-4L * f0 + 4 * oracle::eps<T>() * f0);
    // the irreversible tail: nothing on approach, the same force once touched, reset beyond
    typename irreversible_adhesion<T>::history_type h{};
    const T half = static_cast<T>(-r / 2);
    CHECK(irr.force(half, T(0), T(1), h) == T(0));
    CHECK(h.touched == T(0));
    CHECK(irr.force(static_cast<T>(r), T(0), T(1), h) == static_cast<T>(-f0));
    CHECK(h.touched == T(1));
    CHECK(irr.force(half, T(0), T(1), h) == rev.force(half, T(0), T(1)));
    CHECK(h.touched == T(1));
    CHECK(irr.force(static_cast<T>(-2 * r), T(0), T(1), h) == T(0));
    CHECK(h.touched == T(0));
    CHECK(irr.force(half, T(0), T(1), h) == T(0));  // a fresh approach again
  }
}

TEST_CASE("adhesion parts: separation work against quadrature; NaN and inf", "[adhesive]") {
  const reversible_adhesion<double> rev(2.0, 50.0);
  const real f0 = 2, ka = 50, r = f0 / ka;
  for (const real d : {-0.03L, -0.01L, 0.0L, 0.02L, 1.0L}) {
    const real w =
        oracle::integrate([&](real x) { return -tail_oracle(f0, ka, x); }, -r, std::max(d, -r))
            .value;
    CHECK(std::fabs(real(rev.separation_work(double(d))) - w) < 1e-14L * (1 + w));
  }
  CHECK(std::fabs(real(rev.tail_work()) - f0 * f0 / (2 * ka)) < 1e-15L);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  CHECK(rev.force(nan, 0.0, 1.0) == 0.0);
  CHECK(rev.force(inf, 0.0, 1.0) == -2.0);
  CHECK(rev.force(-inf, 0.0, 1.0) == 0.0);
  irreversible_adhesion<double>::history_type h{1.0};
  const irreversible_adhesion<double> irr(2.0, 50.0);
  CHECK(irr.force(nan, 0.0, 1.0, h) == 0.0);
  CHECK(h.touched == 0.0);
  const sjkr_cohesion<double> lens({1e5, 1e-3, 2e-3});
  const sjkr_cohesion<double> lin({1e5, 1e-3, 2e-3, sjkr_area::linear});
  CHECK(lens.force(nan, 0.0, 1.0) == 0.0);
  CHECK(lens.force(inf, 0.0, 1.0) == 0.0);
  CHECK(lin.force(inf, 0.0, 1.0) == -inf);
  // validation names the field
  CHECK_THROWS_WITH(reversible_adhesion<double>(-1.0, 1.0),
                    Catch::Contains("adhesion") && Catch::Contains("-1"));
  CHECK_THROWS_WITH(irreversible_adhesion<double>(1.0, 0.0), Catch::Contains("stiffness"));
  CHECK_THROWS_WITH(sjkr_cohesion<double>({1.0, -2.0, 1.0}), Catch::Contains("radius_i"));
  CHECK_THROWS_WITH(reversible_adhesion<float>(1e30f, 1e-30f),
                    Catch::Contains("range"));  // f_0/k_a overflows float
}

TEMPLATE_TEST_CASE("sjkr: the lens area against the intersection of two spheres",
                   "[adhesive][sjkr]", float, double) {
  using T = TestType;
  oracle::random_source rng(0x51c2);
  for (int i = 0; i < 400; ++i) {
    const real ri = oracle::representable<T>(rng.log_uniform(1e-6L, 1e2L));
    const real rj = oracle::representable<T>(ri * rng.log_uniform(1e-2L, 1e2L));
    const real kc = oracle::representable<T>(rng.log_uniform(1e-2L, 1e8L));
    const sjkr_cohesion<T> lens({static_cast<T>(kc), static_cast<T>(ri), static_cast<T>(rj)});
    const sjkr_cohesion<T> lin(
        {static_cast<T>(kc), static_cast<T>(ri), static_cast<T>(rj), sjkr_area::linear});
    const real small = std::min(ri, rj);
    const real rstar = ri * rj / (ri + rj);
    // across the whole overlap range (1e-6 … 0.999 of the lens's closure)
    const real d = oracle::representable<T>(2 * small * rng.log_uniform(1e-6L, 0.999L));
    const real expect = lens_oracle(ri, rj, d);
    const real got = real(lens.area(static_cast<T>(d)));
    INFO("R_i = " << ri << ", R_j = " << rj << ", δ = " << d);
    // The oracle's cancellation (binary128, see lens_oracle): ε_q (R_i + R_j)²/a² relative;
    // the kernel's factored form is good to a few ε_T.
    const real oracle_error = 8 * 0x1p-113L * (ri + rj) * (ri + rj) / (expect / pi_l);
    CHECK(std::fabs(got / expect - 1) <= 16 * oracle::eps<T>() + oracle_error);
    CHECK(std::fabs(real(lens.force(static_cast<T>(d), T(0), T(1))) + kc * got) <=
          2 * oracle::eps<T>() * kc * got);
    // linear: 2π(2R*)δ, twice the lens at small overlap
    CHECK(std::fabs(real(lin.area(static_cast<T>(d))) / (4 * pi_l * rstar * d) - 1) <=
          8 * oracle::eps<T>());
    const T tiny = static_cast<T>(small * 1e-5L);
    CHECK(std::fabs(real(lens.area(tiny)) / (2 * pi_l * rstar * real(tiny)) - 1) < 1e-4L);
    CHECK(std::fabs(real(lin.area(tiny)) / real(lens.area(tiny)) - 2) < 2e-4L);
    CHECK(std::fabs(real(lens.area_slope()) / (2 * pi_l * rstar) - 1) < 8 * oracle::eps<T>());
  }
  // closure at δ = 2 min R: continuous to 0, and 0 beyond
  const sjkr_cohesion<T> lens({T(1), T(1), T(3)});
  CHECK(real(lens.area(T(2) * T(0.99999f))) < 1e-3L);
  CHECK(lens.area(T(2)) == T(0));
  CHECK(lens.area(T(5)) == T(0));
  CHECK(lens.area(T(0)) == T(0));
  CHECK(lens.area(T(-1)) == T(0));
}

// ---- the composition ------------------------------------------------------------------------

TEST_CASE("with_adhesion: history layout, concept members, the sum part by part",
          "[adhesive]") {
  using rev_t = with_adhesion<hooke<double>, reversible_adhesion<double>>;
  using irr_t = with_adhesion<hooke<double>, irreversible_adhesion<double>>;
  using hertz_lens_t = with_adhesion<cohesive::dmt_hertz<float>, sjkr_cohesion<float>>;
  static_assert(std::is_empty<rev_t::history_type>::value, "two stateless parts: no bytes");
  static_assert(std::is_empty<hertz_lens_t::history_type>::value, "");
  static_assert(sizeof(irr_t::history_type) == sizeof(double), "only the touched flag");
  static_assert(std::is_trivially_copyable<irr_t::history_type>::value, "");
  static_assert(cohesive::acts_beyond_contact<rev_t>, "");
  static_assert(std::is_same<rev_t::scalar_type, double>::value, "");

  const hooke<double> spring(1e3, 0.0, 5.0);  // k_n = 1e3, N_c = 0, γ_n = 5
  const reversible_adhesion<double> tail(2.0, 100.0);
  const rev_t law(spring, tail);
  CHECK(law.adhesion() == 2.0);
  CHECK(law.interaction_range() == Approx(0.02).epsilon(1e-15));
  CHECK(law.stiffness() == 1e3);
  CHECK(law.damping() == 5.0);
  const double me = 0.3;
  for (const double d : {-0.03, -0.015, -1e-9, 0.0, 1e-6, 0.01, 0.2}) {
    for (const double v : {-2.0, 0.0, 1.5}) {
      rev_t::history_type h{};
      const auto p = law.force_parts(d, v, me, h);
      const real rep = d > 0 ? 1e3L * real(d) + real(me) * 5.0L * real(v) : 0;
      const real expect = rep + tail_oracle(2, 100, real(d));
      CHECK(std::fabs(real(p.total) - expect) < 1e-13L * (1 + std::fabs(expect)));
      CHECK(p.total == p.elastic + p.damping);
      CHECK(p.damping == (d > 0 ? me * 5.0 * v : 0.0));
      CHECK(law.force(d, v, me) == p.total);
      CHECK(law.elastic_force(d) == p.elastic);
      CHECK(law.engaged(d, h) == (d > -0.02));
      CHECK(law.touching(d, h) == (d > 0));
      CHECK(law.separation_work(d) == Approx(double(
                                          oracle::integrate(
                                              [&](real x) {
                                                return -(x > 0 ? 1e3L * x : 0) -
                                                       tail_oracle(2, 100, x);
                                              },
                                              -0.02L, std::max(real(d), -0.02L))
                                              .value))
                                          .margin(1e-15));
    }
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  irr_t::history_type h{};
  const irr_t held(spring, irreversible_adhesion<double>(2.0, 100.0));
  CHECK(held.force(-0.01, 0.0, me, h) == 0.0);  // no pull on approach
  CHECK(held.force(0.001, 0.0, me, h) == Approx(1.0 - 2.0));
  CHECK(h.adhesion().touched == 1.0);
  CHECK(held.force(-0.01, 0.0, me, h) == Approx(-1.0));  // the tail once touched
  CHECK(held.force(nan, 0.0, me, h) == 0.0);
  CHECK(h.adhesion().touched == 0.0);
  // parameters: both parts validated, the field named
  CHECK_THROWS_WITH(rev_t(rev_t::params{{1.0, 0.0, 0.0}, {-3.0, 1.0}}),
                    Catch::Contains("reversible_adhesion") && Catch::Contains("adhesion"));
  CHECK_THROWS_WITH(rev_t(rev_t::params{{-1.0, 0.0, 0.0}, {3.0, 1.0}}),
                    Catch::Contains("jkr_hooke") && Catch::Contains("stiffness"));
  CHECK_FALSE(rev_t::check({{1.0, 0.0, 0.0}, {3.0, 0.0}}).ok());
  CHECK(rev_t(rev_t::params{{1.0, 0.0, 0.0}, {3.0, 1.0}}).adhesion() == 3.0);
}

TEMPLATE_TEST_CASE("Hertz + sjkr: the pull-off of the sum found at construction",
                   "[adhesive][sjkr]", float, double) {
  // N = k δ^{3/2} − c δ with c = k_coh · 4πR* (linear area): the tension is largest at
  // δ* = (2c/(3k))², N(δ*) = −4c³/(27k²). For the lens the same to O(δ*/R).
  using T = TestType;
  oracle::random_source rng(0x4e27);
  for (int i = 0; i < 60; ++i) {
    const real k = oracle::representable<T>(rng.log_uniform(1e3L, 1e9L));
    const real rad = oracle::representable<T>(rng.log_uniform(1e-4L, 1e-1L));
    // choose k_coh so that δ* lies between 1e-6 and 1e-2 of the radius
    const real frac = rng.log_uniform(1e-6L, 1e-2L);
    const real c_target = 1.5L * k * std::sqrt(frac * rad);
    const real kc = oracle::representable<T>(c_target / (4 * pi_l * rad / 2));
    const cohesive::dmt_hertz<T> hertz(static_cast<T>(k), T(0));
    const sjkr_cohesion<T> lin({static_cast<T>(kc), static_cast<T>(rad), static_cast<T>(rad),
                                sjkr_area::linear});
    const auto law = cohesive::add_adhesion(hertz, lin);
    const real c = kc * 4 * pi_l * real(static_cast<T>(rad)) / 2;
    const real expect = 4 * c * c * c / (27 * k * k);
    INFO("k = " << k << ", R = " << rad << ", k_coh = " << kc);
    // golden section in T: the minimum is flat, the value good to a few ε_T
    CHECK(std::fabs(real(law.adhesion()) / expect - 1) < 64 * oracle::eps<T>());
    const sjkr_cohesion<T> lens({static_cast<T>(kc), static_cast<T>(rad), static_cast<T>(rad)});
    const auto law2 = cohesive::add_adhesion(hertz, lens);
    const real c2 = c / 2;  // the lens's small-overlap area is half the linear one
    const real expect2 = 4 * c2 * c2 * c2 / (27 * k * k);
    const real dstar2 = std::pow(2 * c2 / (3 * k), 2.0L);
    CHECK(std::fabs(real(law2.adhesion()) / expect2 - 1) < 64 * oracle::eps<T>() + 4 * dstar2 / rad);
  }
  // no tension at all: a repulsive law stronger than the cohesion everywhere on (0, 2R]
  const cohesive::dmt_hertz<T> stiff(T(1e9), T(0));
  const auto none = cohesive::add_adhesion(stiff, sjkr_cohesion<T>({T(1e-3), T(1), T(1)}));
  CHECK(real(none.adhesion()) < 1e-15L);
}

TEST_CASE("with_adhesion in a contact: no friction across the gap; batch drivers", "[adhesive][contact]") {
  using law_t = with_adhesion<hooke<double>, reversible_adhesion<double>>;
  using contact_t = cohesive::contact<law_t, cohesive::cundall_strack<double, 3>>;
  const law_t law(hooke<double>(1e4, 0.0, 0.0), reversible_adhesion<double>(1e-2, 1.0));
  const contact_t c(law, cohesive::cundall_strack<double, 3>(1e3, 0.0, 0.5));
  contact_t::history_type h{};
  cohesive::contact_geometry<double, 3> g{};
  g.normal = cohesive::vector_t<double, 3>(1, 0, 0);
  g.tangential_velocity = cohesive::vector_t<double, 3>(0, 1e-2, 0);
  g.relative_rotation = cohesive::vector_t<double, 3>::Zero();
  g.arm_i = g.arm_j = 1e-3;
  g.effective_mass = 1e-6;
  g.overlap = 1e-6;  // touching: the spring loads
  const auto r1 = c.evaluate(g, 1e-4, h);
  CHECK(r1.force[1] != 0.0);
  CHECK(h.tangential().spring[1] != 0.0);
  CHECK(r1.normal_force == Approx(1e4 * 1e-6 - 1e-2));
  g.overlap = -5e-3;  // on the tail: pulled, no friction, spring released
  cohesive::power_breakdown<double> pw;
  const auto r2 = c.evaluate(g, 1e-4, h, pw);
  CHECK(r2.normal_force == Approx(-(1.0 * (-5e-3 + 1e-2))));
  CHECK(r2.force[0] == r2.normal_force);
  CHECK(r2.force[1] == 0.0);
  CHECK(r2.torque_i.norm() == 0.0);
  CHECK(h.tangential().spring[1] == 0.0);
  CHECK(pw.tangential > 0.0);  // the spring's energy counted as released
  g.overlap = -2e-2;  // beyond the range: nothing at all
  const auto r3 = c.evaluate(g, 1e-4, h);
  CHECK(r3.normal_force == 0.0);

  // batch_force (scalar path; an irreversible history per contact) equals the scalar kernel
  using irr_t = with_adhesion<hooke<double>, irreversible_adhesion<double>>;
  const irr_t held(hooke<double>(1e4, 0.0, 3.0), irreversible_adhesion<double>(1e-2, 1.0));
  const std::size_t n = 37;
  std::vector<double> d(n), v(n), m(n, 1e-3), f(n);
  std::vector<irr_t::history_type> hist(n), ref(n);
  for (std::size_t i = 0; i < n; ++i) {
    d[i] = -1.5e-2 + 1e-3 * double(i);
    v[i] = 0.1 * std::sin(double(i));
    hist[i].adhesion_slot::value.touched = double(i % 2);
    ref[i] = hist[i];
  }
  cohesive::batch_force(held, n, d.data(), v.data(), m.data(), hist.data(), f.data());
  for (std::size_t i = 0; i < n; ++i) {
    CHECK(f[i] == held.force(d[i], v[i], m[i], ref[i]));
    CHECK(hist[i].adhesion().touched == ref[i].adhesion().touched);
  }
  // batch_evaluate with one history object per contact equals contact::evaluate
  std::vector<double> nx(n, 1.0), ny(n, 0.0), nz(n, 0.0), tx(n, 0.0), ty(n, 1e-2), tz(n, 0.0),
      arm(n, 1e-3), fx(n), fy(n), fz(n), ti0(n), ti1(n), ti2(n), tj0(n), tj1(n), tj2(n), nf(n);
  cohesive::batch_geometry<double, 3> bg{};
  bg.normal[0] = nx.data();
  bg.normal[1] = ny.data();
  bg.normal[2] = nz.data();
  bg.tangential_velocity[0] = tx.data();
  bg.tangential_velocity[1] = ty.data();
  bg.tangential_velocity[2] = tz.data();
  bg.overlap = d.data();
  bg.overlap_rate = v.data();
  bg.arm_i = arm.data();
  bg.arm_j = arm.data();
  bg.effective_mass = m.data();
  cohesive::batch_contact_result<double, 3> out{};
  out.force[0] = fx.data();
  out.force[1] = fy.data();
  out.force[2] = fz.data();
  out.torque_i[0] = ti0.data();
  out.torque_i[1] = ti1.data();
  out.torque_i[2] = ti2.data();
  out.torque_j[0] = tj0.data();
  out.torque_j[1] = tj1.data();
  out.torque_j[2] = tj2.data();
  out.normal_force = nf.data();
  using c2_t = cohesive::contact<irr_t, cohesive::cundall_strack<double, 3>>;
  const c2_t c2(held, cohesive::cundall_strack<double, 3>(1e3, 0.0, 0.5));
  std::vector<c2_t::history_type> hc(n), hr(n);
  for (std::size_t i = 0; i < n; ++i) {
    static_cast<c2_t::history_type::normal_slot&>(hc[i]).value = ref[i];
    hr[i] = hc[i];
  }
  cohesive::batch_evaluate(c2, n, bg, 1e-4, hc.data(), out);
  for (std::size_t i = 0; i < n; ++i) {
    cohesive::contact_geometry<double, 3> one{};
    one.normal = cohesive::vector_t<double, 3>(1, 0, 0);
    one.tangential_velocity = cohesive::vector_t<double, 3>(0, 1e-2, 0);
    one.relative_rotation = cohesive::vector_t<double, 3>::Zero();
    one.overlap = d[i];
    one.overlap_rate = v[i];
    one.arm_i = one.arm_j = 1e-3;
    one.effective_mass = m[i];
    const auto r = c2.evaluate(one, 1e-4, hr[i]);
    CHECK(nf[i] == r.normal_force);
    CHECK(fy[i] == r.force[1]);
    CHECK((fy[i] != 0.0) == (d[i] > 0));  // friction only while touching
  }
}

// ---- collisions ---------------------------------------------------------------------------

namespace {

/// Hooke (k, dashpot m_eff γ δ̇ for δ > 0) plus the constant pull with its tail, m_eff δ̈ = −N.
struct hooke_tail_oracle {
  real k, gamma, f0, ka, me;
  real accel(real d, real u) const {
    const real rep = d > 0 ? k * d + me * gamma * u : 0;
    return -(rep + tail_oracle(f0, ka, d)) / me;
  }
};

struct rk4_result {
  bool stuck;
  real rebound;  // receding speed at δ = −r
};

/// A collision from δ = 0 at speed v by classical RK4 with a fixed step, each crossing of
/// δ = 0 and δ = −r located by bisection on the step length (so that no step straddles a
/// junction of the force); captured at a receding turning point inside the range.
rk4_result rk4_collision(const hooke_tail_oracle& o, real v, real dt) {
  struct st {
    real d, u;
  };
  const auto step = [&](st s, real h) {
    const auto a = [&](real d, real u) { return o.accel(d, u); };
    const real k1d = s.u, k1u = a(s.d, s.u);
    const real k2d = s.u + h / 2 * k1u, k2u = a(s.d + h / 2 * k1d, s.u + h / 2 * k1u);
    const real k3d = s.u + h / 2 * k2u, k3u = a(s.d + h / 2 * k2d, s.u + h / 2 * k2u);
    const real k4d = s.u + h * k3u, k4u = a(s.d + h * k3d, s.u + h * k3u);
    return st{s.d + h / 6 * (k1d + 2 * k2d + 2 * k3d + k4d),
              s.u + h / 6 * (k1u + 2 * k2u + 2 * k3u + k4u)};
  };
  const real r = o.f0 / o.ka;
  const auto region = [&](real d) { return d > 0 ? 1 : (d > -r ? 0 : -1); };
  st s{0, v};
  // start just inside contact (the tail at δ < 0 is behind the pair)
  s = step(s, dt * 1e-9L);
  bool receded = false;
  for (long i = 0; i < 50000000L; ++i) {
    st n = step(s, dt);
    if (region(n.d) != region(s.d)) {
      // bisect the step to the junction, then finish the step from there
      real lo = 0, hi = dt;
      for (int j = 0; j < 200; ++j) {
        const real mid = (lo + hi) / 2;
        if (region(step(s, mid).d) == region(s.d)) lo = mid; else hi = mid;
        if (hi - lo < dt * 1e-18L) break;
      }
      const st at = step(s, hi);
      if (region(at.d) == -1) return {false, -at.u};
      n = step(at, dt - hi);
      if (region(n.d) == -1) return {false, -n.u};
    }
    if (n.u < 0) receded = true;
    if (receded && n.u >= 0 && region(n.d) != -1) return {true, 0};
    s = n;
  }
  return {true, 0};
}

}  // namespace

TEST_CASE("Hooke + constant pull: undamped capture iff ½ m_eff v² < f_0²/(2 k_a)",
          "[adhesive][collision]") {
  // Undamped the whole law is conservative: the pair returns to δ = 0 with its impact speed and
  // must climb the tail, whose work is f_0²/(2k_a): v_c = f_0/sqrt(k_a m_eff), m_eff = m/2.
  const double m = 2.0;  // particle_mass: ONE of two identical particles
  // k_n from soft to stiff (k_n/k_a up to 2e7). The collision's time unit is set by the spring,
  // sqrt(m_eff/k_n), and collide gives up after 1e5 of them, while near v_c the climb out of the
  // tail takes about ln(1/ΔE)/sqrt(k_a/m_eff): for k_n/k_a ≳ 1e8 the slowest escapes within 1e-6
  // of v_c run out of time and count as captured (measured at k_n/k_a = 2e8: v_c high by 1.4e-6).
  for (const double k : {100.0, 1e7})
  for (const double ka : {0.5, 20.0, 1e3}) {
    const double f0 = 0.3;
    const double expect = f0 / std::sqrt(ka * m / 2);
    const auto rev = cohesive::add_adhesion(hooke<double>(k, 0.0, 0.0),
                                            reversible_adhesion<double>(f0, ka));
    const auto irr = cohesive::add_adhesion(hooke<double>(k, 0.0, 0.0),
                                            irreversible_adhesion<double>(f0, ka));
    INFO("k_n = " << k << ", k_a = " << ka << ", expected v_c = " << expect);
    const auto a = cohesive::critical_velocity(rev, m);
    const auto b = cohesive::critical_velocity(irr, m);
    REQUIRE(a.regime == cohesive::sticking_regime::threshold);
    REQUIRE(b.regime == cohesive::sticking_regime::threshold);
    CHECK(std::fabs(a.value / expect - 1) < 1e-7);
    CHECK(std::fabs(b.value / expect - 1) < 1e-7);
    CHECK(cohesive::collide(rev, m, 0.99 * expect).stuck);
    const auto out = cohesive::collide(rev, m, 1.5 * expect);
    CHECK_FALSE(out.stuck);
    // rebound: ½ m_eff v_out² = ½ m_eff v² − f_0²/(2k_a)
    CHECK(out.rebound_velocity == Approx(std::sqrt(2.25 * expect * expect - expect * expect))
                                      .epsilon(1e-7));
    CHECK(out.separation_overlap == Approx(-f0 / ka).epsilon(1e-9));
  }
}

TEST_CASE("Hooke + constant pull, damped: collide and critical_velocity against RK4",
          "[adhesive][collision]") {
  const double m = 2.0, k = 100.0, gamma = 1.5, f0 = 0.3, ka = 20.0;
  const auto law = cohesive::add_adhesion(hooke<double>(k, 0.0, gamma),
                                          reversible_adhesion<double>(f0, ka));
  const hooke_tail_oracle o{real(k), real(gamma), real(f0), real(ka), real(m) / 2};
  const real T = std::sqrt(real(m) / 2 / real(k));
  // restitution at one speed, two step sizes to bound the oracle's own error
  const double v = 0.6;
  const rk4_result a = rk4_collision(o, real(v), T * 2e-4L), b = rk4_collision(o, real(v), T * 1e-4L);
  REQUIRE_FALSE(a.stuck);
  REQUIRE_FALSE(b.stuck);
  const real oracle_error = std::fabs(a.rebound - b.rebound);
  const auto out = cohesive::collide(law, m, v);
  INFO("RK4 rebound " << double(b.rebound) << " (±" << double(oracle_error) << "), collide "
                      << out.rebound_velocity);
  CHECK(std::fabs(real(out.rebound_velocity) - b.rebound) < 1e-8L + 10 * oracle_error);
  // the critical velocity by bisection on the RK4 outcome
  real lo = 0.01L, hi = 2;
  for (int i = 0; i < 40; ++i) {
    const real mid = std::sqrt(lo * hi);
    (rk4_collision(o, mid, T * 1e-3L).stuck ? lo : hi) = mid;
  }
  const real vc = (lo + hi) / 2;
  const auto res = cohesive::critical_velocity(law, m);
  INFO("RK4 v_c " << double(vc) << ", critical_velocity " << res.value);
  REQUIRE(res.regime == cohesive::sticking_regime::threshold);
  CHECK(std::fabs(real(res.value) / vc - 1) < 1e-8L);
  // more than the undamped threshold (the dashpot takes energy)
  CHECK(res.value > f0 / std::sqrt(ka * m / 2));
}

TEST_CASE("Hertz + sjkr2, damped: critical_velocity is consistent with collide",
          "[adhesive][collision][sjkr]") {
  // Undamped the sum is conservative and acts in contact only: the pair always leaves δ = 0
  // with its impact speed (never sticks). With the dashpot it sticks below v_c.
  const double m = 1e-6;
  const cohesive::dmt_hertz<double> hertz(1e7, 0.0, 0.0);
  const sjkr_cohesion<double> lin({5e4, 1e-3, 1e-3, sjkr_area::linear});
  const auto undamped = cohesive::add_adhesion(hertz, lin);
  CHECK(cohesive::critical_velocity(undamped, m).regime ==
        cohesive::sticking_regime::never_sticks);
  const auto damped = cohesive::add_adhesion(cohesive::dmt_hertz<double>(1e7, 0.0, 3e4), lin);
  const auto res = cohesive::critical_velocity(damped, m);
  REQUIRE(res.regime == cohesive::sticking_regime::threshold);
  INFO("v_c = " << res.value);
  CHECK(cohesive::collide(damped, m, 0.999 * res.value).stuck);
  CHECK_FALSE(cohesive::collide(damped, m, 1.001 * res.value).stuck);
}
