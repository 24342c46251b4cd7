// Tests of cohesive/collision.hpp: the contract, validation and GSL
// hygiene, the closed forms (undamped, no adhesion), the sticking regimes, dimensional scaling,
// extreme parameters, the stiffness switch and every GSL stepper.
//
// The comparisons with independent integrations (RK4, the piecewise-exact hysteretic
// collision, the large-Q quadrature, honest error estimates, the capture proof) are in
// test_collision_reference.cpp; the oracles are in tests/support/collision_oracle.hpp.
//
// Units: every dimensionless velocity below is in the law's natural velocity of SI 9, written
// out here from Mandal, Nicolas & Pouliquen, PNAS 117 (2020), SI 9, rather than taken from
// the library:
//   Hookean-JKR    v0 = δ_eq sqrt(k_n/m),                  δ_eq = 4 N_c/k_n
//   Hertzian-DMT   v0 = δ_eq sqrt(k_n/m) (N_c/k_n)^{1/6},  δ_eq = (N_c/k_n)^{2/3}
//   hysteretic     v0 = (N_c/k_n) sqrt(k_n/m)
// m is the mass of ONE particle; the reduced mass is m/2.
#include <catch2/catch.hpp>

#include <cohesive/collision.hpp>
#include <gsl/gsl_errno.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "collision_oracle.hpp"

namespace {

using namespace cohesive;
namespace oracle = collision_oracle;

constexpr double inf = std::numeric_limits<double>::infinity();
constexpr double nan_value = std::numeric_limits<double>::quiet_NaN();

double jkr_v0(double k, double nc, double m) { return 4 * nc / k * std::sqrt(k / m); }
double dmt_v0(double k, double nc, double m) {
  const double ratio = nc / k;
  return std::pow(ratio, 2.0 / 3.0) * std::sqrt(k / m) * std::pow(ratio, 1.0 / 6.0);
}
double hys_v0(double k, double nc, double m) { return nc / k * std::sqrt(k / m); }

collision_options with_tolerance(double tol) {
  collision_options o;
  o.tolerance = tol;
  return o;
}

critical_velocity_options with_relative_tolerance(double rt) {
  critical_velocity_options o;
  o.relative_tolerance = rt;
  return o;
}

bool all_finite(const collision_outcome& r) {
  return std::isfinite(r.rebound_velocity) && std::isfinite(r.restitution) &&
         std::isfinite(r.max_overlap) && std::isfinite(r.decision_time) &&
         std::isfinite(r.escape_energy) && (r.stuck ? std::isinf(r.contact_time) : std::isfinite(r.contact_time));
}

// The closed forms of the linear spring-dashpot on the reduced mass m/2 (the damped linear oscillator).
double linear_restitution(double q) { return std::exp(-oracle::pi / std::sqrt(8 * q * q - 1)); }
double linear_contact_time(double k, double m, double gamma) {
  return oracle::pi / std::sqrt(2 * k / m - gamma * gamma / 4);
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Validation and GSL hygiene
// ---------------------------------------------------------------------------------------------

namespace {

template <class Call>
void expect_invalid(Call call, const std::string& field) {
  INFO("expected cohesive::invalid_parameter naming " << field);
  bool thrown = false;
  try {
    call();
  } catch (const invalid_parameter& e) {
    thrown = true;
    CHECK(std::string(e.field()) == field);
  }
  CHECK(thrown);
}

template <class Law>
void check_rejections(const Law& law) {
  for (double m : {0.0, -1.0, nan_value, inf})
    expect_invalid([&] { (void)collide(law, m, 1.0); }, "particle_mass");
  for (double v : {0.0, -1.0, nan_value, inf})
    expect_invalid([&] { (void)collide(law, 1.0, v); }, "impact_velocity");
  for (double tol : {0.0, -1e-8, nan_value})
    expect_invalid([&] { (void)collide(law, 1.0, 1.0, with_tolerance(tol)); }, "tolerance");
  for (double m : {0.0, nan_value})
    expect_invalid([&] { (void)critical_velocity(law, m); }, "particle_mass");
  for (double rt : {0.0, nan_value})
    expect_invalid([&] { (void)critical_velocity(law, 1.0, with_relative_tolerance(rt)); },
                   "relative_tolerance");
  critical_velocity_options bad_scan;
  bad_scan.scan_min = 0;
  expect_invalid([&] { (void)critical_velocity(law, 1.0, bad_scan); }, "scan_min");
}

int g_gsl_handler_calls = 0;
void counting_gsl_handler(const char*, const char*, int, int) { ++g_gsl_handler_calls; }

// Whether the counting handler is still installed (gsl_set_error_handler returns the previous
// handler; the counting one is put back at once).
bool counting_handler_installed() {
  return gsl_set_error_handler(&counting_gsl_handler) == &counting_gsl_handler;
}

}  // namespace

TEST_CASE("collide and critical_velocity reject invalid inputs", "[collision][validation]") {
  check_rejections(jkr_hooke<double>::from_quality_factor(1, 0.25, 10, 1));
  check_rejections(dmt_hertz<double>::from_quality_factor(1, 1, 10, 1));
  check_rejections(dmt_hooke_hysteretic<double>::from_quality_factor(1, 2, 1, 10, 1));
}

TEST_CASE("the caller's GSL error handler is restored after every call", "[collision][gsl]") {
  gsl_error_handler_t* const original = gsl_set_error_handler(&counting_gsl_handler);
  g_gsl_handler_calls = 0;
  const auto law = dmt_hooke_hysteretic<double>::from_quality_factor(1, 2, 1, 3, 1);

  SECTION("after a collision and a critical velocity") {
    (void)collide(law, 1.0, 5.0);
    CHECK(counting_handler_installed());
    (void)critical_velocity(law, 1.0, with_relative_tolerance(1e-4));
    CHECK(counting_handler_installed());
    (void)collide(jkr_hooke<double>::from_quality_factor(1, 0.25, 3, 1), 1.0, 5.0);
    CHECK(counting_handler_installed());
  }
  SECTION("after an invalid_parameter") {
    CHECK_THROWS_AS(collide(law, 1.0, nan_value), invalid_parameter);
    CHECK(counting_handler_installed());
    CHECK_THROWS_AS(critical_velocity(law, -1.0), invalid_parameter);
    CHECK(counting_handler_installed());
  }
  SECTION("after a collision_error (step limit)") {
    collision_options few;
    few.max_steps = 3;
    CHECK_THROWS_AS(collide(law, 1.0, 5.0, few), collision_error);
    CHECK(counting_handler_installed());
  }
  // GSL statuses become results or exceptions, never calls of the caller's handler.
  CHECK(g_gsl_handler_calls == 0);
  gsl_set_error_handler(original);
}

// ---------------------------------------------------------------------------------------------
// Closed forms
// ---------------------------------------------------------------------------------------------

TEST_CASE("undamped collisions conserve energy: restitution 1", "[collision][energy]") {
  // Tolerance 1e-12 on the scaled state; the restitution is then 1 to ~2e-9 at the slowest
  // impact (0.01 v0, where the velocity is small against the velocity unit of the scaling) and
  // to ~1e-11 elsewhere; 1e-8 is the bound asked for.
  const collision_options o = with_tolerance(1e-12);
  const double m = 0.3;

  SECTION("Hookean-JKR with adhesion") {
    const double k = 2.5, nc = 0.7;
    const jkr_hooke<double> law(k, nc, 0.0);
    const double v0 = jkr_v0(k, nc, m);
    for (double f : {0.01, 0.3, 1.0, 10.0, 1e3}) {
      CAPTURE(f);
      const collision_outcome r = collide(law, m, f * v0, o);
      REQUIRE_FALSE(r.stuck);
      CHECK(r.end == collision_end::separated);
      CHECK(std::fabs(r.restitution - 1) <= 1e-8);
      CHECK(std::fabs(r.rebound_velocity / (f * v0) - 1) <= 1e-8);
      // The largest overlap stores all the kinetic energy: U(δ_max) = ¼ m v². The residual is
      // measured against the size of U's two terms (at low speed U is their small difference).
      const double d = r.max_overlap, kinetic = 0.25 * m * f * v0 * f * v0;
      const double t1 = 0.5 * k * d * d, t2 = 2.0 / 3.0 * std::sqrt(4 * nc * k) * d * std::sqrt(d);
      CHECK(std::fabs(t1 - t2 - kinetic) <= 1e-9 * (t1 + t2 + kinetic));
      // Contact time against the quadrature of SI Eq. 6 (time unit sqrt(m/k)).
      const double tc = oracle::undamped_contact_time<oracle::jkr_equation>(f) / std::sqrt(k / m);
      CHECK(std::fabs(r.contact_time / tc - 1) <= 1e-8);
    }
  }
  SECTION("Hertzian-DMT with adhesion") {
    const double k = 40.0, nc = 3.0;
    const dmt_hertz<double> law(k, nc, 0.0);
    const double v0 = dmt_v0(k, nc, m);
    for (double f : {0.01, 0.3, 1.0, 10.0, 1e3}) {
      CAPTURE(f);
      const collision_outcome r = collide(law, m, f * v0, o);
      REQUIRE_FALSE(r.stuck);
      CHECK(std::fabs(r.restitution - 1) <= 1e-8);
      const double d = r.max_overlap, kinetic = 0.25 * m * f * v0 * f * v0;
      const double t1 = 0.4 * k * d * d * std::sqrt(d), t2 = nc * d;
      CHECK(std::fabs(t1 - t2 - kinetic) <= 1e-9 * (t1 + t2 + kinetic));
      const double t_unit = 1 / (std::sqrt(k / m) * std::pow(nc / k, 1.0 / 6.0));
      const double tc = oracle::undamped_contact_time<oracle::dmt_equation>(f) * t_unit;
      CHECK(std::fabs(r.contact_time / tc - 1) <= 1e-8);
    }
  }
  SECTION("Hertz without adhesion: the classical contact time") {
    const double k = 40.0;
    const dmt_hertz<double> law(k, 0.0, 0.0);
    for (double v : {1e-3, 1.0, 1e3}) {
      CAPTURE(v);
      const collision_outcome r = collide(law, m, v, o);
      REQUIRE_FALSE(r.stuck);
      CHECK(std::fabs(r.restitution - 1) <= 1e-8);
      // t_c = (4/5) B(2/5, 1/2) δ_max / v, δ_max = (5 m_eff v² / (4 k))^{2/5}.
      const double beta = std::tgamma(0.4) * std::tgamma(0.5) / std::tgamma(0.9);
      const double dmax = std::pow(5 * (m / 2) * v * v / (4 * k), 0.4);
      CHECK(std::fabs(r.max_overlap / dmax - 1) <= 1e-8);
      CHECK(std::fabs(r.contact_time / (0.8 * beta * dmax / v) - 1) <= 1e-8);
    }
  }
  SECTION("hysteretic without adhesion is purely elastic") {
    const double k = 2.5;
    const dmt_hooke_hysteretic<double> law(k, 2 * k, 0.0, 0.0);
    for (double v : {1e-3, 1.0, 1e3}) {
      CAPTURE(v);
      const collision_outcome r = collide(law, m, v, o);
      REQUIRE_FALSE(r.stuck);
      CHECK(std::fabs(r.restitution - 1) <= 1e-8);
      CHECK(std::fabs(r.contact_time / (oracle::pi * std::sqrt(m / (2 * k))) - 1) <= 1e-8);
    }
  }
  SECTION("hysteretic with adhesion is not conservative") {
    const double k = 2.5, nc = 0.7;
    const dmt_hooke_hysteretic<double> law(k, 3 * k, nc, 0.0);
    const collision_outcome r = collide(law, m, 5 * hys_v0(k, nc, m), o);
    REQUIRE_FALSE(r.stuck);
    CHECK(r.restitution < 0.99);  // 0.6887 exactly (test_collision_reference.cpp)
  }
}

TEST_CASE("without adhesion: the linear spring-dashpot restitution and contact time",
          "[collision][closed_form]") {
  // e = exp(−π/sqrt(8Q² − 1)), t_c = π/sqrt(2k/m − γ²/4), for Q above 1/(2√2). Tolerance 1e-11
  // on the integration gives both to ~1e-10; checked to 1e-8.
  const double k = 4e3, m = 2e-3;
  const collision_options o = with_tolerance(1e-11);
  for (double q : {0.4, 0.5, 0.75, 1.0, 3.0, 10.0, 100.0, 1e4}) {
    CAPTURE(q);
    const double gamma = std::sqrt(k / m) / q;
    const double e = linear_restitution(q), tc = linear_contact_time(k, m, gamma);
    for (double v : {1e-3, 0.7, 1e3}) {
      CAPTURE(v);
      const collision_outcome rj = collide(jkr_hooke<double>(k, 0.0, gamma), m, v, o);
      REQUIRE_FALSE(rj.stuck);
      CHECK(std::fabs(rj.restitution - e) <= 1e-8);
      CHECK(std::fabs(rj.contact_time / tc - 1) <= 1e-8);
      const collision_outcome rh = collide(dmt_hooke_hysteretic<double>(k, 2 * k, 0.0, gamma), m, v, o);
      REQUIRE_FALSE(rh.stuck);
      CHECK(std::fabs(rh.restitution - e) <= 1e-8);
      CHECK(std::fabs(rh.contact_time / tc - 1) <= 1e-8);
    }
  }
}

TEST_CASE("N_c -> 0: the restitution tends continuously to the adhesionless one",
          "[collision][closed_form]") {
  // At a fixed impact speed, the deficit e(N_c) − e(0) is negative (adhesion only takes energy)
  // and vanishes like (v/v0)^{-1/2} ∝ N_c^{1/2} for the Hookean-JKR law (the attraction
  // sqrt(4 N_c k δ) against k δ at δ ~ δ_max) and like v0/v ∝ N_c for the hysteretic law.
  // Measured: JKR Q = 1: −9.59e-4 at N_c = 1e-6, −9.57e-5 at 1e-8; hysteretic −1.68e-6, −1.68e-8.
  const collision_options o = with_tolerance(1e-11);
  for (double q : {1.0, 10.0}) {
    CAPTURE(q);
    const double e0 = linear_restitution(q);
    auto deficit_jkr = [&](double nc) {
      return collide(jkr_hooke<double>::from_quality_factor(1, nc, q, 1), 1.0, 1.0, o).restitution - e0;
    };
    auto deficit_hys = [&](double nc) {
      return collide(dmt_hooke_hysteretic<double>::from_quality_factor(1, 2, nc, q, 1), 1.0, 1.0, o)
                 .restitution - e0;
    };
    const double j6 = deficit_jkr(1e-6), j8 = deficit_jkr(1e-8), j10 = deficit_jkr(1e-10);
    CHECK(j6 < 0);
    CHECK(j8 < 0);
    CHECK(std::fabs(j8) <= 2e-4);
    CHECK(std::fabs(j10) <= 2e-5);
    CHECK(j8 / j6 == Approx(0.1).margin(0.02));
    const double h6 = deficit_hys(1e-6), h8 = deficit_hys(1e-8);
    CHECK(h6 < 0);
    CHECK(h8 < 0);
    CHECK(std::fabs(h8) <= 1e-7);
    CHECK(h8 / h6 == Approx(0.01).margin(0.003));
  }
}

TEST_CASE("without adhesion an overdamped pair never separates", "[collision][closed_form]") {
  // Q <= 1/(2√2): the linear spring-dashpot started at δ = 0 with δ̇ > 0 has δ(t) > 0 for all t
  // (δ = A(e^{λ1 t} − e^{λ2 t}), λ2 < λ1 < 0). Nothing proves capture by energy (there is no
  // well), so the documented outcome is `time_limit` (collision_end's comment names this very
  // case); in any case the pair must not be reported as separated. max_time is shortened to
  // keep the test fast: the decay reaches the scale of the tolerance well before t = 200 T.
  for (double q : {0.05, 0.2, 0.3, 0.35}) {
    for (double tol : {1e-8, 1e-10, 1e-12}) {
      for (double v : {1e-3, 1.0, 1e3}) {
        INFO("q = " << q << ", tolerance = " << tol << ", v = " << v);
        collision_options o = with_tolerance(tol);
        o.max_time = 200;
        const collision_outcome rj = collide(jkr_hooke<double>::from_quality_factor(1, 0, q, 1), 1.0, v, o);
        CHECK(rj.stuck);
        CHECK(rj.end != collision_end::separated);
        CHECK(rj.restitution == 0);
        CHECK(std::isinf(rj.contact_time));
        const collision_outcome rh =
            collide(dmt_hooke_hysteretic<double>::from_quality_factor(1, 2, 0, q, 1), 1.0, v, o);
        CHECK(rh.stuck);
        CHECK(rh.end != collision_end::separated);
      }
    }
  }
  // Without adhesion an overdamped linear law is decided analytically (the damped linear oscillator: the
  // overdamped oscillator never returns to δ = 0), whatever the time limit.
  for (double q : {0.2, 0.3}) {
    CAPTURE(q);
    collision_options o;
    o.max_time = 5;
    const collision_outcome r = collide(jkr_hooke<double>::from_quality_factor(1, 0, q, 1), 1.0, 1.0, o);
    CHECK(r.stuck);
    CHECK(r.end == collision_end::never_separates);
    CHECK(std::isinf(r.contact_time));
    CHECK(r.restitution == 0);
  }
  // Stopped before the outcome is settled (this pair separates at t ≈ 5 T): the time limit,
  // reported as such.
  {
    collision_options o;
    o.max_time = 1;
    const collision_outcome r =
        collide(jkr_hooke<double>::from_quality_factor(1, 0.25, 10, 1), 1.0, 1.0, o);
    CHECK(r.stuck);
    CHECK(r.end == collision_end::time_limit);
    CHECK(std::isinf(r.contact_time));
    CHECK(r.restitution == 0);
  }
}

// ---------------------------------------------------------------------------------------------
// Sticking regimes
// ---------------------------------------------------------------------------------------------

TEST_CASE("always-stick and never-stick are reported explicitly", "[collision][regime]") {
  const critical_velocity_options o = with_relative_tolerance(1e-6);

  SECTION("Hookean-JKR below Q = 1/(2√2) always sticks") {
    for (double q : {0.05, 0.2, 0.3, 0.35}) {
      CAPTURE(q);
      const auto r = critical_velocity(jkr_hooke<double>::from_quality_factor(1, 0.25, q, 1), 1.0, o);
      CHECK(r.regime == sticking_regime::always_sticks);
      CHECK(std::isinf(r.value));
      CHECK(r.value > 0);
      CHECK(r.thresholds.empty());
    }
    // Not an artefact of the scan range: with 14 decades scanned Q = 0.35 still always sticks
    // (the adhesionless part alone is overdamped there and the adhesion only attracts),
    critical_velocity_options wide = o;
    wide.scan_max = 1e10;
    const auto below = critical_velocity(jkr_hooke<double>::from_quality_factor(1, 0.25, 0.35, 1), 1.0, wide);
    CHECK(below.regime == sticking_regime::always_sticks);
    // while just above the threshold v_c is finite but huge (~7e8 v0 at Q = 0.36: the
    // adhesionless restitution there is 7.6e-8) and beyond the default scan.
    const auto above = critical_velocity(jkr_hooke<double>::from_quality_factor(1, 0.25, 0.36, 1), 1.0, wide);
    CHECK(above.regime == sticking_regime::threshold);
    CHECK(above.value > 1e8);
    CHECK(std::isfinite(above.value));
    for (double q : {0.4, 0.5}) {
      CAPTURE(q);
      const auto r = critical_velocity(jkr_hooke<double>::from_quality_factor(1, 0.25, q, 1), 1.0, o);
      CHECK(r.regime == sticking_regime::threshold);
      CHECK(std::isfinite(r.value));
      CHECK(r.value > 0);
    }
  }
  SECTION("Hertzian-DMT at low Q always sticks, finite v_c above Q ≈ 1.05") {
    for (double q : {0.05, 0.5, 0.9}) {
      CAPTURE(q);
      const auto r = critical_velocity(dmt_hertz<double>::from_quality_factor(1, 1, q, 1), 1.0, o);
      CHECK(r.regime == sticking_regime::always_sticks);
      CHECK(std::isinf(r.value));
    }
    for (double q : {1.5, 2.0, 10.0}) {
      CAPTURE(q);
      const auto r = critical_velocity(dmt_hertz<double>::from_quality_factor(1, 1, q, 1), 1.0, o);
      CHECK(r.regime == sticking_regime::threshold);
      CHECK(std::isfinite(r.value));
    }
  }
  SECTION("hysteretic: k'/k = 1.5 at large Q never sticks, k'/k >= 2 with damping has a v_c") {
    for (double q : {10.0, 1e3}) {
      CAPTURE(q);
      const auto law = dmt_hooke_hysteretic<double>::from_quality_factor(1, 1.5, 1, q, 1);
      const auto r = critical_velocity(law, 1.0, o);
      CHECK(r.regime == sticking_regime::never_sticks);
      CHECK(r.value == 0);
      // Scale-free below the adhesive line (x_max < 1/(k'/k − 1) = 2, i.e. v < 2√2 v0): the
      // same restitution at every small speed (to 1e-7: at 1e-3 v0 the scaled state is ~1e-3 of
      // its unit, so the absolute part of the tolerance 1e-11 is relatively 1e3 times looser).
      const collision_outcome a = collide(law, 1.0, 1e-3, with_tolerance(1e-11));
      const collision_outcome b = collide(law, 1.0, 1e-1, with_tolerance(1e-11));
      REQUIRE_FALSE(a.stuck);
      REQUIRE_FALSE(b.stuck);
      CHECK(std::fabs(a.restitution - b.restitution) <= 1e-7);
    }
    for (double ratio : {2.0, 3.0}) {
      for (double q : {0.94, 10.0}) {
        CAPTURE(ratio, q);
        const auto r = critical_velocity(dmt_hooke_hysteretic<double>::from_quality_factor(1, ratio, 1, q, 1), 1.0, o);
        CHECK(r.regime == sticking_regime::threshold);
        CHECK(r.value > 0);
        CHECK(std::isfinite(r.value));
      }
    }
  }
  SECTION("N_c = 0: the scale-free outcome of one collision") {
    const auto j = critical_velocity(jkr_hooke<double>::from_quality_factor(1, 0, 10, 1), 1.0, o);
    CHECK(j.regime == sticking_regime::never_sticks);
    CHECK(j.value == 0);
    const auto h = critical_velocity(dmt_hooke_hysteretic<double>::from_quality_factor(1, 2, 0, 10, 1), 1.0, o);
    CHECK(h.regime == sticking_regime::never_sticks);
    CHECK(h.value == 0);
    const auto d = critical_velocity(dmt_hertz<double>(1, 0, 0.3), 1.0, o);
    CHECK(d.regime == sticking_regime::never_sticks);
    CHECK(d.value == 0);
    // Overdamped without adhesion: the pair never comes back, at any speed.
    for (double rt : {1e-4, 1e-6, 1e-8, 1e-10}) {
      INFO("relative_tolerance = " << rt);
      const auto s = critical_velocity(jkr_hooke<double>::from_quality_factor(1, 0, 0.3, 1), 1.0,
                                       with_relative_tolerance(rt));
      CHECK(s.regime == sticking_regime::always_sticks);
      CHECK(std::isinf(s.value));
    }
  }
}

TEST_CASE("v_c decreases with Q", "[collision][critical]") {
  const critical_velocity_options o = with_relative_tolerance(1e-7);
  auto decreasing = [](const std::vector<double>& qs, auto f_of_q) {
    double previous = inf;
    for (double q : qs) {
      const double f = f_of_q(q);
      CAPTURE(q, f, previous);
      CHECK(std::isfinite(f));
      CHECK(f > 0);
      CHECK(f < previous);
      previous = f;
    }
  };
  decreasing({0.5, 1, 2, 5, 10, 30, 100, 300, 1e3}, [&](double q) { return critical_velocity_F1(q, o); });
  decreasing({1.5, 2, 5, 10, 30, 100, 300, 1e3}, [&](double q) { return critical_velocity_F2(q, o); });
  decreasing({0.5, 0.94, 2, 5, 10, 100, 1e3},
             [&](double q) { return critical_velocity_F_hysteretic(q, 2.0, o); });
  decreasing({0.5, 0.94, 2, 5, 10, 100, 1e3},
             [&](double q) { return critical_velocity_F_hysteretic(q, 3.0, o); });
}

// ---------------------------------------------------------------------------------------------
// Dimensional scaling and extreme parameters
// ---------------------------------------------------------------------------------------------

namespace {

struct random_material {
  double stiffness, adhesion, mass;
};

// k_n log-uniform over twelve decades, m over six, N_c over ten decades of the weight scale m g
// (g = 9.81), with a fixed seed.
std::vector<random_material> random_materials(unsigned seed, int count) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<random_material> out;
  for (int i = 0; i < count; ++i) {
    const double k = std::pow(10.0, -3 + 12 * unit(rng));
    const double m = std::pow(10.0, -6 + 6 * unit(rng));
    const double nc = m * 9.81 * std::pow(10.0, -6 + 10 * unit(rng));
    out.push_back({k, nc, m});
  }
  return out;
}

}  // namespace

TEST_CASE("dimensional scaling: v_c/v0 depends on Q alone", "[collision][scaling]") {
  // rt = 1e-8 for each v_c; the dimensionless values agree to 1e-6 (the scaled ODE is the same
  // problem up to rounding, so anything larger is a scaling error, not integration noise).
  const critical_velocity_options o = with_relative_tolerance(1e-8);
  const std::vector<random_material> materials = random_materials(20240601u, 8);

  SECTION("Hookean-JKR: v_c/(δ_eq sqrt(k_n/m))") {
    for (double q : {1.0, 30.0}) {
      const double f_ref = critical_velocity_F1(q, o);
      for (const random_material& p : materials) {
        CAPTURE(q, p.stiffness, p.adhesion, p.mass);
        const auto law = jkr_hooke<double>::from_quality_factor(p.stiffness, p.adhesion, q, p.mass);
        const auto r = critical_velocity(law, p.mass, o);
        const double v0 = jkr_v0(p.stiffness, p.adhesion, p.mass);
        CHECK(r.natural_velocity / v0 == Approx(1).epsilon(1e-12));
        CHECK(r.value / v0 == Approx(f_ref).epsilon(1e-6));
        // One collision at twice v_c: the same restitution and the same contact time in units
        // of sqrt(m/k_n).
        const collision_outcome c = collide(law, p.mass, 2 * r.value);
        const collision_outcome c_ref = collide(jkr_hooke<double>::from_quality_factor(1, 0.25, q, 1), 1.0, 2 * f_ref);
        REQUIRE_FALSE(c.stuck);
        REQUIRE_FALSE(c_ref.stuck);
        CHECK(c.restitution == Approx(c_ref.restitution).epsilon(1e-6));
        CHECK(c.contact_time * std::sqrt(p.stiffness / p.mass) == Approx(c_ref.contact_time).epsilon(1e-6));
      }
    }
  }
  SECTION("Hertzian-DMT: v_c/(δ_eq sqrt(k_n/m) (N_c/k_n)^{1/6})") {
    for (double q : {3.0, 30.0}) {
      const double f_ref = critical_velocity_F2(q, o);
      for (const random_material& p : materials) {
        CAPTURE(q, p.stiffness, p.adhesion, p.mass);
        const auto law = dmt_hertz<double>::from_quality_factor(p.stiffness, p.adhesion, q, p.mass);
        const auto r = critical_velocity(law, p.mass, o);
        const double v0 = dmt_v0(p.stiffness, p.adhesion, p.mass);
        CHECK(r.natural_velocity / v0 == Approx(1).epsilon(1e-12));
        CHECK(r.value / v0 == Approx(f_ref).epsilon(1e-6));
      }
    }
  }
  SECTION("hysteretic at fixed k'/k: v_c/((N_c/k_n) sqrt(k_n/m))") {
    for (double ratio : {2.0, 3.0}) {
      for (double q : {0.94, 10.0}) {
        const double f_ref = critical_velocity_F_hysteretic(q, ratio, o);
        for (const random_material& p : materials) {
          CAPTURE(ratio, q, p.stiffness, p.adhesion, p.mass);
          const auto law = dmt_hooke_hysteretic<double>::from_quality_factor(
              p.stiffness, ratio * p.stiffness, p.adhesion, q, p.mass);
          const auto r = critical_velocity(law, p.mass, o);
          const double v0 = hys_v0(p.stiffness, p.adhesion, p.mass);
          CHECK(r.natural_velocity / v0 == Approx(1).epsilon(1e-12));
          CHECK(r.value / v0 == Approx(f_ref).epsilon(1e-6));
        }
      }
    }
  }
}

namespace {

// One collision at v = f v0 for a random material must give the dimensionless outcome of the
// canonical material (k = m = 1 and unit natural length): the same outcome, restitution and
// contact time in the law's time unit; every field finite.
template <class MakeLaw>
void check_extreme(const char* name, MakeLaw make_law, double (*v0_of)(double, double, double),
                   double (*time_unit_of)(double, double, double), double q, double f,
                   const random_material& p, const random_material& canonical) {
  CAPTURE(name, q, f, p.stiffness, p.adhesion, p.mass);
  const auto law = make_law(p, q);
  const auto law_ref = make_law(canonical, q);
  const collision_outcome r = collide(law, p.mass, f * v0_of(p.stiffness, p.adhesion, p.mass));
  const collision_outcome r_ref =
      collide(law_ref, canonical.mass, f * v0_of(canonical.stiffness, canonical.adhesion, canonical.mass));
  CHECK(all_finite(r));
  CHECK(r.steps > 0);
  CHECK(r.function_evaluations > r.steps);
  CHECK(r.restitution >= 0);
  CHECK(r.restitution < 1);
  CHECK(r.stuck == r_ref.stuck);
  CHECK(r.end == r_ref.end);
  CHECK(r.restitution == Approx(r_ref.restitution).margin(1e-7));
  if (!r.stuck && !r_ref.stuck)
    CHECK(r.contact_time / time_unit_of(p.stiffness, p.adhesion, p.mass) ==
          Approx(r_ref.contact_time / time_unit_of(canonical.stiffness, canonical.adhesion, canonical.mass))
              .epsilon(1e-6));
}

double hooke_time_unit(double k, double, double m) { return std::sqrt(m / k); }
double hertz_time_unit(double k, double nc, double m) {
  return 1 / (std::sqrt(k / m) * std::pow(nc / k, 1.0 / 6.0));
}

}  // namespace

TEST_CASE("extreme parameters: finite outcomes consistent with the dimensionless problem",
          "[collision][extreme]") {
  // Q from 0.05 to 1e4, k_n over twelve decades (1e-3 .. 1e9), N_c from 1e-6 to 1e4 weights,
  // impact speeds from 1e-2 to 1e2 natural velocities.
  std::vector<random_material> materials;
  for (double k : {1e-3, 1.0, 1e3, 1e6, 1e9})
    for (double w : {1e-6, 1.0, 1e4}) materials.push_back({k, w * 0.02 * 9.81, 0.02});
  const random_material jkr_canonical{1, 0.25, 1}, unit{1, 1, 1};
  auto jkr = [](const random_material& p, double q) {
    return jkr_hooke<double>::from_quality_factor(p.stiffness, p.adhesion, q, p.mass);
  };
  auto dmt = [](const random_material& p, double q) {
    return dmt_hertz<double>::from_quality_factor(p.stiffness, p.adhesion, q, p.mass);
  };
  auto hys = [](const random_material& p, double q) {
    return dmt_hooke_hysteretic<double>::from_quality_factor(p.stiffness, 2 * p.stiffness, p.adhesion, q, p.mass);
  };
  for (double q : {0.05, 0.3, 1.0, 10.0, 1e3, 1e4}) {
    for (double f : {1e-2, 1.0, 1e2}) {
      for (const random_material& p : materials) {
        check_extreme("jkr_hooke", jkr, jkr_v0, hooke_time_unit, q, f, p, jkr_canonical);
        check_extreme("dmt_hertz", dmt, dmt_v0, hertz_time_unit, q, f, p, unit);
        check_extreme("dmt_hooke_hysteretic", hys, hys_v0, hooke_time_unit, q, f, p, unit);
      }
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Steppers
// ---------------------------------------------------------------------------------------------

namespace {

template <class Law>
void check_switch(const char* name, const Law& law, double v) {
  CAPTURE(name, v);
  collision_options explicit_only = with_tolerance(1e-10);
  explicit_only.stepper = ode_stepper::rk8pd;
  const collision_outcome a = collide(law, 1.0, v, explicit_only);
  CHECK_FALSE(a.switched_to_implicit);
  CHECK(a.stepper_used == ode_stepper::rk8pd);
  // Limits well below the explicit path's own step count, so the switch must happen.
  for (unsigned long limit : {3ul, std::max(4ul, a.steps / 2)}) {
    CAPTURE(limit);
    collision_options automatic = with_tolerance(1e-10);
    automatic.stiffness_step_limit = limit;
    // The explicit path needs 20 to 60 steps for these collisions; 2e5 steps is a generous bound
    // that keeps a failing implicit path from running for seconds.
    automatic.max_steps = 200000;
    collision_outcome b;
    try {
      b = collide(law, 1.0, v, automatic);
    } catch (const collision_error& e) {
      FAIL_CHECK("collide threw: " << e.what());
      continue;
    }
    CHECK(b.switched_to_implicit);
    CHECK(b.stepper_used == ode_stepper::msbdf);
    CHECK(b.stuck == a.stuck);
    // msbdf's global error at tolerance 1e-10 is ~5e-8 here (measured on the smooth laws).
    CHECK(b.restitution == Approx(a.restitution).margin(1e-6));
    if (!a.stuck && !b.stuck) CHECK(b.contact_time == Approx(a.contact_time).epsilon(1e-6));
    CHECK(b.steps < 20000);
  }
}

}  // namespace

TEST_CASE("the automatic stepper switches to msbdf and agrees with the explicit path",
          "[collision][stepper]") {
  // A small stiffness_step_limit forces the switch early in the collision.
  SECTION("Hookean-JKR") {
    const auto law = jkr_hooke<double>::from_quality_factor(1, 0.25, 3, 1);
    for (double f : {0.5, 3.0}) check_switch("jkr_hooke", law, f * 1.912085);
    const auto stiff = jkr_hooke<double>::from_quality_factor(1, 0.25, 0.05, 1);
    check_switch("jkr_hooke Q=0.05", stiff, 10.0);
  }
  SECTION("Hertzian-DMT") {
    const auto law = dmt_hertz<double>::from_quality_factor(1, 1, 3, 1);
    for (double f : {0.5, 3.0}) check_switch("dmt_hertz", law, f * 3.533978);
  }
  SECTION("hysteretic") {
    const auto law = dmt_hooke_hysteretic<double>::from_quality_factor(1, 2, 1, 3, 1);
    for (double f : {0.5, 3.0}) check_switch("dmt_hooke_hysteretic", law, f * 3.208407);
  }
}

namespace {

struct stepper_allowance {
  ode_stepper stepper;
  double allowance;  ///< |e − e_ref| allowed at tolerance 1e-8
};

// Allowances at tolerance 1e-8, 20-50× the deviations measured (g++ 12, x86-64) so that they
// hold across compilers yet catch a stepper that is wrong: the local error control bounds each
// step's error, not the global one, so the allowance follows the method's order: the embedded
// RK pairs of order >= 4 and bsimp ~1e-7 → 2e-6; rk2 and rk2imp ~5e-8 (many small steps) →
// 2e-6; the variable-order multistep methods msadams and msbdf ~4e-6 → 1e-4; the first-order
// rk1imp ~2e-4 → 5e-3.
const stepper_allowance stepper_allowances[] = {
    {ode_stepper::rk2, 2e-6},     {ode_stepper::rk4, 2e-6},     {ode_stepper::rkf45, 2e-5},
    {ode_stepper::rkck, 2e-5},    {ode_stepper::rk8pd, 2e-6},   {ode_stepper::rk1imp, 5e-3},
    {ode_stepper::rk2imp, 2e-6},  {ode_stepper::rk4imp, 2e-6},  {ode_stepper::bsimp, 2e-6},
    {ode_stepper::msadams, 1e-4}, {ode_stepper::msbdf, 1e-4},
};

template <class Law>
void check_every_stepper(const char* name, const Law& law, double v, double multiplier = 1) {
  collision_options reference = with_tolerance(1e-13);
  reference.stepper = ode_stepper::rk8pd;
  const collision_outcome ref = collide(law, 1.0, v, reference);
  REQUIRE_FALSE(ref.stuck);
  for (const stepper_allowance& s : stepper_allowances) {
    const double allowance = s.allowance * multiplier;
    CAPTURE(name, stepper_name(s.stepper), allowance);
    collision_options o = with_tolerance(1e-8);
    o.stepper = s.stepper;
    o.max_steps = 200000;  // 8x what rk1imp, the slowest, needs here
    collision_outcome r;
    try {
      r = collide(law, 1.0, v, o);
    } catch (const collision_error& e) {
      FAIL_CHECK("collide threw: " << e.what());
      continue;
    }
    CHECK(r.stepper_used == s.stepper);
    CHECK_FALSE(r.switched_to_implicit);
    CHECK_FALSE(r.stuck);
    CHECK(std::fabs(r.restitution - ref.restitution) <= allowance);
    CHECK(std::fabs(r.contact_time - ref.contact_time) <= allowance * ref.contact_time * 10);
  }
}

}  // namespace

TEST_CASE("every named GSL stepper gives the same restitution", "[collision][stepper]") {
  SECTION("Hookean-JKR, Q = 10, v = 2 v0") {
    check_every_stepper("jkr_hooke", jkr_hooke<double>::from_quality_factor(1, 0.25, 10, 1), 2.0);
  }
  SECTION("Hertzian-DMT, Q = 10, v = 3 v0") {
    check_every_stepper("dmt_hertz", dmt_hertz<double>::from_quality_factor(1, 1, 10, 1), 3.0);
  }
  SECTION("hysteretic, k'/k = 2, Q = 10, v = 4 v0") {
    // The force has kinks where the branch switches (loading → unloading → adhesive); a
    // high-order method's local error estimate is unreliable across a kink, so its global error
    // is larger: measured up to 8e-6 (bsimp) and 3e-6 (rk4imp) at tolerance 1e-8. Allowances ×20.
    const auto law = dmt_hooke_hysteretic<double>::from_quality_factor(1, 2, 1, 10, 1);
    // The reference (rk8pd at 1e-13) is the exact piecewise solution here:
    const oracle::hysteretic_result exact = oracle::hysteretic_exact(4.0, 2.0, 0.1);
    REQUIRE(exact.separated);
    collision_options reference = with_tolerance(1e-13);
    reference.stepper = ode_stepper::rk8pd;
    CHECK(std::fabs(collide(law, 1.0, 4.0, reference).restitution - exact.exit_velocity / 4.0) <= 1e-10);
    check_every_stepper("dmt_hooke_hysteretic", law, 4.0, 20);
  }
}
