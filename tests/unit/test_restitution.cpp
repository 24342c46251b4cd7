// Unit tests of restitution.hpp (docs/collision.md, "Damping from a coefficient
// of restitution"):
//   - the linear closed form against `collide` and against its inverse, and its relation to the
//     quality factor of jkr_hooke and dmt_hooke_hysteretic (from_quality_factor);
//   - the first-order viscous-Hertz estimate: exact as γ_n → 0 (measured by `collide`), and the
//     scaling e(ε) with ε = γ_n (m_eff/k_n)^{3/5} v^{1/5};
//   - `damping_for_restitution`: recovers the linear closed form; for each cohesive law
//     (jkr_hooke, dmt_hertz, dmt_hooke_hysteretic, jkr) the damping found gives the target e
//     when fed back to `collide`; e(x) decreasing; the unreachable targets reported; and one
//     cohesive case against a fixed-step RK4 integration written here (not the library's
//     solver);
//   - validation.
#include <catch2/catch.hpp>
#include <cohesive/collision.hpp>
#include <cohesive/jkr.hpp>
#include <cohesive/restitution.hpp>

#include <cmath>
#include <limits>
#include <random>
#include <string>

using cohesive::collide;
using cohesive::damping_for_restitution;
using cohesive::dmt_hertz;
using cohesive::dmt_hooke_hysteretic;
using cohesive::jkr;
using cohesive::jkr_hooke;
using cohesive::restitution_search_options;
using cohesive::restitution_search_status;

namespace {

const double pi = 3.141592653589793238462643383279502884;

double log_uniform(std::mt19937_64& rng, double lo, double hi) {
  std::uniform_real_distribution<double> u(std::log(lo), std::log(hi));
  return std::exp(u(rng));
}

/// The full JKR law of the examples: E* = 1.5e6, R* = 0.25, pull-off 3πγR* = 100 (d = m = g = 1).
jkr<double> make_jkr(double eta) {
  jkr<double>::params p{1.5e6, 0.25, 100 / (3 * pi * 0.25), eta, cohesive::jkr_detachment::force_minimum};
  return jkr<double>(p);
}

/// Head-on collision of jkr_hooke by fixed-step RK4 on m_eff δ̈ = −(k δ − 2 sqrt(N_c k δ) + m_eff γ δ̇),
/// from δ = 0, δ̇ = v to the return to δ = 0 (cubic Hermite location of the crossing); the
/// restitution, or 0 when δ̇ turns before δ returns to 0 (a receding turning point in contact:
/// captured). Written from the formula, independent of the library's kernels and solver.
double rk4_restitution_jkr_hooke(double k, double nc, double gamma, double m, double v, int steps_per_tc) {
  const double meff = m / 2;
  const auto acc = [&](double d, double dv) {
    if (!(d > 0)) return -gamma * dv;  // at the very start δ = 0
    return -(k * d - 2 * std::sqrt(nc * k * d)) / meff - gamma * dv;
  };
  const double tc = pi * std::sqrt(meff / k);
  const double dt = tc / steps_per_tc;
  double d = 0, dv = v;
  bool receding = false;
  for (long i = 0; i < 400L * steps_per_tc; ++i) {
    const double k1x = dv, k1v = acc(d, dv);
    const double k2x = dv + 0.5 * dt * k1v, k2v = acc(d + 0.5 * dt * k1x, dv + 0.5 * dt * k1v);
    const double k3x = dv + 0.5 * dt * k2v, k3v = acc(d + 0.5 * dt * k2x, dv + 0.5 * dt * k2v);
    const double k4x = dv + dt * k3v, k4v = acc(d + dt * k3x, dv + dt * k3v);
    const double d1 = d + dt / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
    const double v1 = dv + dt / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    if (dv < 0) receding = true;
    if (receding && v1 > 0 && d1 > 0) return 0;  // turned round in contact: captured
    if (i > 0 && d1 <= 0) {
      // Hermite cubic through (d, dv) and (d1, v1): its root in (0, 1) by bisection, then the
      // derivative there.
      const auto h = [&](double s) {
        const double s2 = s * s, s3 = s2 * s;
        return (2 * s3 - 3 * s2 + 1) * d + (s3 - 2 * s2 + s) * dt * dv + (-2 * s3 + 3 * s2) * d1 +
               (s3 - s2) * dt * v1;
      };
      double lo = 0, hi = 1;
      for (int it = 0; it < 100; ++it) {
        const double mid = 0.5 * (lo + hi);
        (h(mid) > 0 ? lo : hi) = mid;
      }
      const double s = 0.5 * (lo + hi), s2 = s * s;
      const double slope = ((6 * s2 - 6 * s) * d + (3 * s2 - 4 * s + 1) * dt * dv +
                            (-6 * s2 + 6 * s) * d1 + (3 * s2 - 2 * s) * dt * v1) / dt;
      return -slope / v;
    }
    d = d1;
    dv = v1;
  }
  return -1;  // no outcome
}

/// A Hertz contact with the LIGGGHTS/EDEM dashpot: N = k δ^{3/2} − 2 sqrt(5/6) β sqrt(S_n m_eff) δ̇,
/// S_n = (3/2) k sqrt(δ): a law of no header here (the docs' measurement), written as a
/// user-defined law for `collide`.
struct liggghts_hertz {
  using scalar_type = double;
  using history_type = cohesive::stateless_history;
  double k, beta;
  double force(double d, double rate, double meff, history_type&) const noexcept {
    if (!(d > 0)) return 0;
    return k * d * std::sqrt(d) - 2 * std::sqrt(5.0 / 6.0) * beta * std::sqrt(1.5 * k * std::sqrt(d) * meff) * rate;
  }
  double elastic_force(double d, const history_type&) const noexcept { return d > 0 ? k * d * std::sqrt(d) : 0; }
  double adhesion() const noexcept { return 0; }
};

}  // namespace

// ---- closed forms --------------------------------------------------------------------------

TEST_CASE("restitution: the linear closed form gives e in a collision (collide)", "[restitution]") {
  std::mt19937_64 rng(20262001);
  for (int i = 0; i < 24; ++i) {
    const double k = log_uniform(rng, 1e-3, 1e9), m = log_uniform(rng, 1e-6, 1e4);
    const double v = log_uniform(rng, 1e-3, 1e3);
    const double e = std::uniform_real_distribution<double>(0.02, 0.999)(rng);
    const double gamma = cohesive::linear_damping_for_restitution(k, m / 2, e);
    const auto o = collide(jkr_hooke<double>(k, 0.0, gamma), m, v);
    INFO("k " << k << " m " << m << " v " << v << " e " << e);
    REQUIRE_FALSE(o.stuck);
    CHECK(o.restitution == Approx(e).epsilon(1e-8));
    // the trap: the closed form wants m_eff; given the particle mass m it damps √2 less
    const double wrong = cohesive::linear_damping_for_restitution(k, m, e);
    CHECK(wrong == Approx(gamma / std::sqrt(2.0)).epsilon(1e-14));
    CHECK(collide(jkr_hooke<double>(k, 0.0, wrong), m, v).restitution > e + 1e-3 * (1 - e));
  }
}

TEMPLATE_TEST_CASE("restitution: the linear closed form and its inverse, limits and Q", "[restitution]",
                   float, double) {
  using T = TestType;
  const T eps = std::numeric_limits<T>::epsilon();
  std::mt19937_64 rng(20262002);
  for (int i = 0; i < 2000; ++i) {
    const T k = T(log_uniform(rng, 1e-6, 1e12)), m = T(log_uniform(rng, 1e-12, 1e6));
    const T e = T(log_uniform(rng, 1e-6, 1.0));
    const T gamma = cohesive::linear_damping_for_restitution(k, m / T(2), e);
    // e(γ(e)) = e: e = exp(−πζ/sqrt(1 − ζ²)) has the condition number κ = L (1 + L²/π²) in ζ,
    // L = −ln e (ζ → 1 as e → 0): a few roundings of ζ give 8 ε κ e.
    const T L = -std::log(e);
    const T tol = T(8) * eps * e * (T(1) + L * (T(1) + L * L / T(9.8696)));
    CHECK(std::fabs(cohesive::linear_restitution(k, m / T(2), gamma) - e) <= tol);
    // the rate is below critical damping 2 sqrt(k/m_eff)
    CHECK(gamma < T(2) * std::sqrt(k / (m / T(2))) * (T(1) + T(4) * eps));
    // Q(e) for jkr_hooke and dmt_hooke_hysteretic: from_quality_factor gives the same rate and
    // the law's own N_c → 0 restitution is e.
    const T q = cohesive::quality_factor_for_restitution(e);
    const auto law = jkr_hooke<T>::from_quality_factor(k, T(0), q, m);
    CHECK(std::fabs(law.damping() - gamma) <= T(16) * eps * gamma);
    CHECK(std::fabs(law.restitution_without_adhesion(m) - e) <= T(2) * tol);
    const auto hyst = dmt_hooke_hysteretic<T>::from_quality_factor(k, T(2) * k, T(0), q, m);
    CHECK(std::fabs(hyst.damping() - gamma) <= T(16) * eps * gamma);
    CHECK(std::fabs(cohesive::restitution_for_quality_factor(q) - e) <= T(2) * tol);
  }
  CHECK(cohesive::linear_damping_for_restitution(T(1), T(1), T(1)) == T(0));
  CHECK(std::isinf(cohesive::quality_factor_for_restitution(T(1))));
  CHECK(cohesive::restitution_for_quality_factor(std::numeric_limits<T>::infinity()) == T(1));
  // Q ≤ 1/(2√2) is overdamped
  CHECK(cohesive::restitution_for_quality_factor(T(0.35)) == T(0));
  // e → 0: the critical rate 2 ω₀, e tiny without overflow of ln²e
  const T tiny = std::numeric_limits<T>::min();
  const T g0 = cohesive::linear_damping_for_restitution(T(4), T(1), tiny);
  CHECK(g0 < T(4));
  CHECK(g0 > T(4) * (T(1) - T(0.01)));
  // the paper's Q = 10 of jkr_hooke: e = exp(−π/sqrt(799)) = 0.8948 (docs/models.md)
  CHECK(cohesive::restitution_for_quality_factor(T(10)) == Approx(0.89480).epsilon(1e-4));
}

TEST_CASE("restitution: viscous Hertz, the first-order estimate is exact as damping vanishes",
          "[restitution]") {
  // dmt_hertz without adhesion, N = k δ^{3/2} + m_eff γ sqrt(δ) δ̇: 1 − e from `collide` against
  // the estimate; the relative error of 1 − e must fall linearly with γ.
  const double k = 1e6, m = 1, v = 1;
  double previous = 1;
  for (double gamma : {1000.0, 100.0, 10.0, 1.0}) {
    const auto o = collide(dmt_hertz<double>(k, 0.0, gamma), m, v);
    const double est = cohesive::hertz_restitution_estimate(k, m / 2, gamma, v);
    const double err = std::fabs((1 - est) - (1 - o.restitution)) / (1 - o.restitution);
    INFO("gamma " << gamma << " e " << o.restitution << " estimate " << est << " rel err of 1-e " << err);
    CHECK(err < previous);
    if (gamma <= 10) CHECK(err < 3e-3 * gamma / 10);  // measured: 2.1e-3 at 10, 2.1e-4 at 1
    previous = err;
  }
  // The damping estimate is the inverse of the restitution estimate.
  const double g = cohesive::hertz_damping_estimate(k, m / 2, v, 0.9);
  CHECK(cohesive::hertz_restitution_estimate(k, m / 2, g, v) == Approx(0.9).epsilon(1e-14));
}

TEST_CASE("restitution: viscous Hertz e depends on gamma (m_eff/k)^(3/5) v^(1/5) alone", "[restitution]") {
  // Scaling v → λ⁵ v with γ → γ/λ keeps ε, hence e; so does k → κ k with γ → κ^{3/5} γ.
  const double k = 1e6, m = 1, v = 0.5, gamma = 2000;
  const double e = collide(dmt_hertz<double>(k, 0.0, gamma), m, v).restitution;
  const double lambda = 1.7, kappa = 30;
  const double e_v = collide(dmt_hertz<double>(k, 0.0, gamma / lambda), m, v * std::pow(lambda, 5)).restitution;
  const double e_k = collide(dmt_hertz<double>(kappa * k, 0.0, gamma * std::pow(kappa, 0.6)), m, v).restitution;
  CHECK(e_v == Approx(e).epsilon(1e-8));
  CHECK(e_k == Approx(e).epsilon(1e-8));
  // and e falls with the impact speed at fixed γ (viscoelastic spheres, Brilliantov et al. 1996)
  const double e_fast = collide(dmt_hertz<double>(k, 0.0, gamma), m, 10 * v).restitution;
  CHECK(e_fast < e);
}

TEST_CASE("restitution: the LIGGGHTS/EDEM rule is exact for its own delta^(1/4) dashpot", "[restitution]") {
  // ds = δ^{1/4} dt, y = δ^{5/4} turn the motion into a linear damped oscillator with ζ = −β.
  for (double e : {0.001, 0.1, 0.5, 0.9, 0.99})
    for (double v : {0.1, 10.0}) {
      const double beta = std::log(e) / std::sqrt(std::log(e) * std::log(e) + pi * pi);
      CHECK(collide(liggghts_hertz{1e6, beta}, 1.0, v).restitution == Approx(e).margin(1e-9));
    }
}

// ---- any law -------------------------------------------------------------------------------

TEST_CASE("damping_for_restitution: recovers the linear closed form", "[restitution]") {
  std::mt19937_64 rng(20262003);
  for (int i = 0; i < 8; ++i) {
    const double k = log_uniform(rng, 1e-2, 1e8), m = log_uniform(rng, 1e-4, 1e3);
    const double v = log_uniform(rng, 1e-2, 1e2);
    const double e = std::uniform_real_distribution<double>(0.05, 0.98)(rng);
    const auto r = damping_for_restitution([&](double x) { return jkr_hooke<double>(k, 0.0, x); }, m, v, e);
    const double exact = cohesive::linear_damping_for_restitution(k, m / 2, e);
    INFO("k " << k << " m " << m << " e " << e << " collisions " << r.collisions);
    REQUIRE(r.ok());
    CHECK(std::fabs(r.damping - exact) <= r.error_estimate);
    CHECK(r.error_estimate <= 1e-5 * exact);
    CHECK(std::fabs(r.restitution - e) <= 1e-7);
    CHECK(r.undamped_restitution == Approx(1).epsilon(1e-9));
    CHECK(r.collisions < 80);
  }
}

TEST_CASE("damping_for_restitution: cohesive laws, fed back to collide", "[restitution]") {
  const double m = 1;
  const restitution_search_options o;
  struct target {
    double v, e;
  };
  // jkr_hooke k = 2e5, N_c = 100; dmt_hertz k = 1e6, N_c = 100; hysteretic k = 2e5, k' = 2k,
  // N_c = 100; jkr E* = 1.5e6, R* = 0.25, F_c = 100 (the examples' units d = m = g = 1).
  const auto check_law = [&](auto make, target t, const char* name) {
    const auto r = damping_for_restitution(make, m, t.v, t.e, o);
    INFO(name << " v " << t.v << " e " << t.e << " status " << cohesive::status_name(r.status));
    REQUIRE(r.ok());
    const auto back = collide(make(r.damping), m, t.v);
    REQUIRE_FALSE(back.stuck);
    CHECK(std::fabs(back.restitution - t.e) <= o.tolerance);
    CHECK(r.error_estimate > 0);
    CHECK(r.error_estimate < 1e-4 * r.damping);
    // half the damping rebounds faster, twice the damping slower (or sticks)
    CHECK(collide(make(0.5 * r.damping), m, t.v).restitution > t.e);
    CHECK(collide(make(2 * r.damping), m, t.v).restitution < t.e);
  };
  for (target t : {target{3, 0.8}, target{3, 0.3}, target{20, 0.5}, target{1.5, 0.02}}) {
    check_law([](double x) { return jkr_hooke<double>(2e5, 100.0, x); }, t, "jkr_hooke");
    check_law([](double x) { return dmt_hertz<double>(1e6, 100.0, x); }, t, "dmt_hertz");
    check_law([](double x) { return make_jkr(x); }, t, "jkr");
  }
  // the hysteretic law dissipates undamped: targets below e(0)
  const double e0 = collide(dmt_hooke_hysteretic<double>(2e5, 4e5, 100.0, 0.0), m, 5.0).restitution;
  REQUIRE(e0 < 1);
  for (double frac : {0.9, 0.5, 0.1})
    check_law([](double x) { return dmt_hooke_hysteretic<double>(2e5, 4e5, 100.0, x); },
              target{5.0, frac * e0}, "dmt_hooke_hysteretic");
}

TEST_CASE("damping_for_restitution: e falls monotonically with damping, to 0 at capture", "[restitution]") {
  const double m = 1, v = 3;
  const auto make = [](double x) { return jkr_hooke<double>(2e5, 100.0, x); };
  double previous = 2;
  bool captured = false;
  for (double x = 0; x < 2000; x += 25) {
    const auto o = collide(make(x), m, v);
    const double e = o.stuck ? 0 : o.restitution;
    CHECK(e <= previous);
    if (o.stuck) captured = true;
    previous = e;
  }
  CHECK(captured);
  // lower targets need more damping
  double last = 0;
  for (double e : {0.9, 0.7, 0.5, 0.3, 0.1, 0.01}) {
    const auto r = damping_for_restitution(make, m, v, e);
    REQUIRE(r.ok());
    CHECK(r.damping > last);
    last = r.damping;
  }
}

TEST_CASE("damping_for_restitution: e falls continuously to 0 at capture, so tiny targets are met",
          "[restitution]") {
  const double m = 1, v = 3, e = 1e-4;
  const auto r1 = damping_for_restitution([](double x) { return jkr_hooke<double>(2e5, 100.0, x); }, m, v, e);
  const auto r2 = damping_for_restitution([](double x) { return make_jkr(x); }, m, v, e);
  const auto r3 = damping_for_restitution([](double x) { return dmt_hooke_hysteretic<double>(2e5, 4e5, 100.0, x); }, m, v, e);
  for (const auto& r : {r1, r2, r3}) {
    INFO("status " << cohesive::status_name(r.status) << " e " << r.restitution << " collisions " << r.collisions);
    CHECK(r.ok());
    CHECK(std::fabs(r.restitution - e) <= 1e-7);
  }
  // just beyond the damping found, the pair is captured
  CHECK(collide(jkr_hooke<double>(2e5, 100.0, r1.damping * (1 + 1e-3)), m, v).stuck);
}

TEST_CASE("damping_for_restitution: unreachable targets are reported", "[restitution]") {
  const double m = 1;
  SECTION("above the undamped restitution (hysteretic losses)") {
    const auto make = [](double x) { return dmt_hooke_hysteretic<double>(2e5, 4e5, 100.0, x); };
    const auto r = damping_for_restitution(make, m, 5.0, 0.999);
    CHECK(r.status == restitution_search_status::above_undamped);
    CHECK(r.damping == 0);
    CHECK(r.restitution == r.undamped_restitution);
    CHECK(r.undamped_restitution < 0.999);
    CHECK(r.collisions == 1);
  }
  SECTION("sticks without damping (full JKR below its undamped sticking speed)") {
    const auto r = damping_for_restitution([](double x) { return make_jkr(x); }, m, 1e-3, 0.5);
    CHECK(r.status == restitution_search_status::sticks_without_damping);
    CHECK(r.undamped_restitution == 0);
  }
  SECTION("capture before the target: e jumps to 0") {
    // damping up to 1 on a linear law, beyond it a law that sticks at this speed
    const auto make = [](double x) {
      return x <= 1 ? jkr_hooke<double>(100.0, 0.0, x) : jkr_hooke<double>(100.0, 1e6, x);
    };
    const double e_at_1 = collide(make(1.0), m, 1.0).restitution;
    const auto r = damping_for_restitution(make, m, 1.0, 0.5 * e_at_1);
    CHECK(r.status == restitution_search_status::sticks_before_target);
    CHECK(r.damping == Approx(1).epsilon(1e-9));
    CHECK(r.error_estimate <= 1e-9);
    CHECK(r.restitution == Approx(e_at_1).epsilon(1e-6));
  }
  SECTION("a jump without capture") {
    const auto make = [](double x) { return jkr_hooke<double>(100.0, 0.0, x <= 1 ? x : 10 * x); };
    const double e_at_1 = collide(make(1.0), m, 1.0).restitution;
    const double e_above = collide(make(1.0 + 1e-9), m, 1.0).restitution;
    const auto r = damping_for_restitution(make, m, 1.0, 0.5 * (e_at_1 + e_above));
    CHECK(r.status == restitution_search_status::discontinuity);
    CHECK(r.damping == Approx(1).epsilon(1e-9));
  }
  SECTION("never low enough: the damping saturates") {
    const auto make = [](double x) { return jkr_hooke<double>(100.0, 0.0, std::fmin(x, 1.0)); };
    restitution_search_options o;
    o.initial_damping = 1e300;
    o.max_collisions = 50;
    const auto r = damping_for_restitution(make, m, 1.0, 0.1, o);
    CHECK(r.status == restitution_search_status::not_bracketed);
    restitution_search_options few;
    few.max_collisions = 20;
    CHECK(damping_for_restitution(make, m, 1.0, 0.1, few).status == restitution_search_status::iteration_limit);
  }
  SECTION("the target equals the undamped restitution") {
    const auto r = damping_for_restitution([](double x) { return jkr_hooke<double>(2e5, 100.0, x); }, m, 3.0, 1.0);
    CHECK(r.ok());
    CHECK(r.damping == 0);
  }
}

TEST_CASE("damping_for_restitution: a cohesive case against an independent RK4 integration",
          "[restitution]") {
  const double k = 2e5, nc = 100, m = 1, v = 2, e = 0.4;
  const auto r = damping_for_restitution([&](double x) { return jkr_hooke<double>(k, nc, x); }, m, v, e);
  REQUIRE(r.ok());
  const double coarse = rk4_restitution_jkr_hooke(k, nc, r.damping, m, v, 20000);
  const double fine = rk4_restitution_jkr_hooke(k, nc, r.damping, m, v, 80000);
  INFO("rk4 " << (coarse - e) << " " << (fine - e) << " damping " << r.damping);
  // the hand integration has converged (measured: 4e-8 between the two step sizes)
  CHECK(std::fabs(fine - coarse) < 2e-7);
  // the solver's tolerance on e (1e-7) plus that (measured 3.7e-8)
  CHECK(std::fabs(fine - e) < 2e-7);
  // and it sees the capture at twice the damping where collide does
  const bool stuck = collide(jkr_hooke<double>(k, nc, 4 * r.damping), m, v).stuck;
  CHECK(stuck == (rk4_restitution_jkr_hooke(k, nc, 4 * r.damping, m, v, 20000) == 0));
}

TEST_CASE("restitution: validation names the argument", "[restitution]") {
  using cohesive::invalid_parameter;
  const auto field_of = [](auto&& f) -> std::string {
    try {
      f();
    } catch (const invalid_parameter& ex) {
      return ex.field();
    }
    return "";
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto make = [](double x) { return jkr_hooke<double>(1.0, 0.0, x); };
  CHECK(field_of([&] { damping_for_restitution(make, 1.0, 1.0, 0.0); }) == "restitution");
  CHECK(field_of([&] { damping_for_restitution(make, 1.0, 1.0, 1.5); }) == "restitution");
  CHECK(field_of([&] { damping_for_restitution(make, 1.0, 1.0, nan); }) == "restitution");
  CHECK(field_of([&] { damping_for_restitution(make, 0.0, 1.0, 0.5); }) == "particle_mass");
  CHECK(field_of([&] { damping_for_restitution(make, 1.0, -1.0, 0.5); }) == "impact_velocity");
  restitution_search_options o;
  o.tolerance = 0;
  CHECK(field_of([&] { damping_for_restitution(make, 1.0, 1.0, 0.5, o); }) == "tolerance");
  o = {};
  o.initial_damping = -1;
  CHECK(field_of([&] { damping_for_restitution(make, 1.0, 1.0, 0.5, o); }) == "initial_damping");
  CHECK(field_of([&] { cohesive::linear_damping_for_restitution(1.0, 1.0, 0.0); }) == "restitution");
  CHECK(field_of([&] { cohesive::linear_damping_for_restitution(-1.0, 1.0, 0.5); }) == "stiffness");
  CHECK(field_of([&] { cohesive::linear_damping_for_restitution(1.0, nan, 0.5); }) == "effective_mass");
  CHECK(field_of([&] { cohesive::linear_restitution(1.0, 1.0, -2.0); }) == "damping");
  CHECK(field_of([&] { cohesive::quality_factor_for_restitution(2.0); }) == "restitution");
  CHECK(field_of([&] { cohesive::restitution_for_quality_factor(0.0); }) == "quality_factor");
  CHECK(field_of([&] { cohesive::hertz_damping_estimate(1.0, 1.0, 0.0, 0.5); }) == "impact_velocity");
  CHECK(field_of([&] { cohesive::hertz_restitution_estimate(1.0, 1.0, nan, 1.0); }) == "damping");
}
