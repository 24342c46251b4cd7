// The collision solver over a coarse version of the extreme-parameter matrix
// (docs/robustness.md): every collision in the matrix returns a self-consistent outcome
// (robustness::check_outcome), the non-cohesive limit of the restitution is continuous, the
// dimensionless critical velocity does not depend on the scales (twelve decades of stiffness,
// ten of adhesion), out-of-domain arguments are rejected by name, and the findings of the
// fuzzing and of this matrix (C1, C2, C5, C6) are pinned.
// Units: particle mass m = 1, g = 1, d = 1; impact speeds in units of sqrt(g d) = 1.
#include <catch2/catch.hpp>
#include <cohesive/collision.hpp>

#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "robustness_checks.hpp"
#include "robustness_collision.hpp"

namespace {

using cohesive::collision_end;
using cohesive::collision_options;
using cohesive::critical_velocity_options;
using jkr = cohesive::jkr_hooke<double>;
using hertz = cohesive::dmt_hertz<double>;
using hyst = cohesive::dmt_hooke_hysteretic<double>;

const std::vector<double> stiffnesses = {1, 1e6, 1e12};
const std::vector<double> adhesions = {0, 1e-6, 1, 1e4};
const std::vector<double> quality_factors = {0.05, 1, 1e4};
const std::vector<double> ratios = {1 + 1e-9, 2, 1e3};
const std::vector<double> speeds = {1e-2, 1, 1e2};

void sentinel_handler(const char*, const char*, int, int) {}

collision_options matrix_options() {
  collision_options o;
  o.tolerance = 1e-8;
  return o;
}

template <class Law>
void collide_and_check(const Law& law, const std::string& where, int& collisions) {
  const collision_options o = matrix_options();
  for (const double v : speeds) {
    robustness::verdict verdict;
    INFO(where << ", v = " << v);
    cohesive::collision_outcome r;
    REQUIRE_NOTHROW(r = cohesive::collide(law, 1.0, v, o));
    robustness::check_outcome(verdict, law, 1.0, v, o, r);
    // The documented shortcut: a non-adhesive overdamped linear law never separates.
    if constexpr (!std::is_same<Law, hertz>::value) {
      if (law.adhesion() == 0) {
        const double e = law.restitution_without_adhesion(1.0);
        verdict.near(r.restitution, e, 1e-6, "N_c = 0: restitution is not exp(−π/sqrt(8Q² − 1))");
        if (e == 0) verdict.require(r.end == collision_end::never_separates, "overdamped end");
      }
    }
    INFO(verdict.message());
    CHECK(verdict.ok());
    ++collisions;
  }
}

std::string at(double k, double nc, double q, double ratio = 0) {
  return "k = " + std::to_string(k) + ", N_c = " + std::to_string(nc) + ", Q = " +
         std::to_string(q) + (ratio > 0 ? ", k'/k = " + std::to_string(ratio) : "");
}

}  // namespace

TEST_CASE("collision robustness: the coarse extreme-parameter matrix", "[robustness][collision]") {
  int collisions = 0;
  for (const double k : stiffnesses)
    for (const double nc : adhesions)
      for (const double q : quality_factors) {
        collide_and_check(jkr::from_quality_factor(k, nc, q, 1.0), "jkr " + at(k, nc, q), collisions);
        // Hertz: a finite Q needs N_c > 0; without adhesion γ_n = sqrt(k_n/m)/Q instead.
        const hertz h = nc > 0 ? hertz::from_quality_factor(k, nc, q, 1.0)
                               : hertz(k, 0.0, std::sqrt(k) / q);
        collide_and_check(h, "hertz " + at(k, nc, q), collisions);
        for (const double ratio : ratios)
          collide_and_check(hyst::from_quality_factor(k, k * ratio, nc, q, 1.0),
                            "hysteretic " + at(k, nc, q, ratio), collisions);
      }
  CHECK(collisions == 3 * 4 * 3 * 5 * 3);
}

TEST_CASE("collision robustness: the restitution is continuous in the non-cohesive limit",
          "[robustness][collision]") {
  // As N_c → 0 at a fixed impact speed the adhesion's share of the impact energy vanishes and
  // the restitution tends to the adhesion-free value: the analytic exp(−π/sqrt(8Q² − 1)) for the
  // Hookean laws, the N_c = 0 collision for the Hertzian law (same γ_n).
  const collision_options o = matrix_options();
  for (const double q : {0.5, 1.0, 10.0}) {
    for (const double k : {1.0, 1e6}) {
      INFO("Q = " << q << ", k = " << k);
      const double e_hooke = jkr::from_quality_factor(k, 0.0, q, 1.0).restitution_without_adhesion(1.0);
      const hertz h0(k, 0.0, std::sqrt(k) / q);
      const double e_hertz = cohesive::collide(h0, 1.0, 1.0, o).restitution;
      double previous_jkr = 1, previous_hyst = 1, previous_hertz = 1;
      for (const double nc : {1e-2, 1e-4, 1e-6, 1e-8}) {
        INFO("N_c = " << nc);
        const double ej = cohesive::collide(jkr::from_quality_factor(k, nc, q, 1.0), 1.0, 1.0, o).restitution;
        const double eh = cohesive::collide(hyst::from_quality_factor(k, 2 * k, nc, q, 1.0), 1.0, 1.0, o).restitution;
        const double ez = cohesive::collide(hertz(k, nc, std::sqrt(k) / q), 1.0, 1.0, o).restitution;
        const double dj = std::fabs(ej - e_hooke), dh = std::fabs(eh - e_hooke), dz = std::fabs(ez - e_hertz);
        CHECK(dj <= previous_jkr + 1e-7);
        CHECK(dh <= previous_hyst + 1e-7);
        CHECK(dz <= previous_hertz + 1e-7);
        previous_jkr = dj;
        previous_hyst = dh;
        previous_hertz = dz;
      }
      CHECK(previous_jkr < 1e-3);
      CHECK(previous_hyst < 1e-3);
      CHECK(previous_hertz < 1e-3);
    }
  }
}

TEST_CASE("collision robustness: the dimensionless critical velocity is scale-free",
          "[robustness][collision]") {
  // v_c / v_natural depends on Q (and k'/k) only (SI 9): the same over twelve decades of k_n and
  // eight of N_c, to the requested tolerance.
  critical_velocity_options o;
  o.relative_tolerance = 1e-4;
  o.scan_min = 1e-2;
  o.scan_max = 1e2;
  o.points_per_decade = 2;
  for (const double q : {1.0, 100.0}) {
    double reference[3] = {0, 0, 0};
    bool first = true;
    for (const double k : {1.0, 1e12})
      for (const double nc : {1e-4, 1e4}) {
        INFO("Q = " << q << ", k = " << k << ", N_c = " << nc);
        const jkr lj = jkr::from_quality_factor(k, nc, q, 1.0);
        const hertz lz = hertz::from_quality_factor(k, nc, q, 1.0);
        const hyst lh = hyst::from_quality_factor(k, 2 * k, nc, q, 1.0);
        const cohesive::critical_velocity_result rj = cohesive::critical_velocity(lj, 1.0, o);
        const cohesive::critical_velocity_result rz = cohesive::critical_velocity(lz, 1.0, o);
        const cohesive::critical_velocity_result rh = cohesive::critical_velocity(lh, 1.0, o);
        robustness::verdict v;
        robustness::check_critical(v, rj);
        robustness::check_critical(v, rz);
        robustness::check_critical(v, rh);
        INFO(v.message());
        CHECK(v.ok());
        const double f[3] = {rj.value / rj.natural_velocity, rz.value / rz.natural_velocity,
                             rh.value / rh.natural_velocity};
        for (int i = 0; i < 3; ++i) {
          if (first) {
            reference[i] = f[i];
          } else if (std::isfinite(reference[i])) {
            CHECK(std::fabs(f[i] / reference[i] - 1) < 1e-3);
          } else {
            CHECK(f[i] == reference[i]);
          }
        }
        first = false;
      }
  }
}

TEST_CASE("collision robustness: out-of-domain arguments", "[robustness][collision][errors]") {
  const jkr law = jkr::from_quality_factor(1.0, 0.25, 10.0, 1.0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  auto rejects = [](const auto& call, const char* field) {
    try {
      call();
      FAIL("accepted");
    } catch (const cohesive::invalid_parameter& e) {
      INFO(e.what());
      CHECK(std::strcmp(e.field(), field) == 0);
      CHECK(std::string(e.what()).find(field) != std::string::npos);
      CHECK(std::string(e.what()).find("invalid") != std::string::npos);
    }
  };
  for (const double bad : {0.0, -1.0, nan, inf}) {
    rejects([&] { (void)cohesive::collide(law, bad, 1.0); }, "particle_mass");
    rejects([&] { (void)cohesive::collide(law, 1.0, bad); }, "impact_velocity");
    collision_options o;
    o.tolerance = bad;
    rejects([&] { (void)cohesive::collide(law, 1.0, 1.0, o); }, "tolerance");
    rejects([&] { (void)cohesive::critical_velocity(law, bad); }, "particle_mass");
    critical_velocity_options c;
    c.relative_tolerance = bad;
    rejects([&] { (void)cohesive::critical_velocity(law, 1.0, c); }, "relative_tolerance");
    c = critical_velocity_options{};
    c.scan_min = bad;
    rejects([&] { (void)cohesive::critical_velocity(law, 1.0, c); }, "scan_min");
    c = critical_velocity_options{};
    c.scan_max = bad;
    rejects([&] { (void)cohesive::critical_velocity(law, 1.0, c); }, "scan_max");
  }
  // The documented limits: max_steps exhausted → collision_error; max_time reached → time_limit.
  collision_options o;
  o.max_steps = 0;
  CHECK_THROWS_AS(cohesive::collide(law, 1.0, 1.0, o), cohesive::collision_error);
  o = collision_options{};
  o.max_time = 0;
  const cohesive::collision_outcome r = cohesive::collide(law, 1.0, 1.0, o);
  CHECK(r.end == collision_end::time_limit);
  CHECK(r.stuck);
  // GSL's handler is the caller's again after a failed call.
  gsl_error_handler_t* const before = gsl_set_error_handler(&sentinel_handler);
  o = collision_options{};
  o.max_steps = 0;
  CHECK_THROWS_AS(cohesive::collide(law, 1.0, 1.0, o), cohesive::collision_error);
  CHECK(gsl_set_error_handler(before) == &sentinel_handler);
}

namespace {
/// `call` must throw invalid_parameter naming `field` in critical_velocity's message.
template <class Call>
void rejects_option(const Call& call, const char* field) {
  try {
    call();
    FAIL("accepted");
  } catch (const cohesive::invalid_parameter& e) {
    INFO(e.what());
    CHECK(std::strcmp(e.field(), field) == 0);
    CHECK(std::string(e.what()).find(std::string("critical_velocity: ") + field + " = ") == 0);
  }
}
}  // namespace

TEST_CASE("collision robustness: a reversed or empty scan range is rejected (finding C2)",
          "[robustness][collision][errors]") {
  // scan_min > scan_max was accepted and answered "never sticks, v_c = 0" for a law whose v_c is
  // 0.77 natural velocities: a wrong answer without an error.
  const jkr law = jkr::from_quality_factor(1.0, 0.25, 10.0, 1.0);
  critical_velocity_options c;
  c.relative_tolerance = 1e-3;
  c.scan_min = 1e2;
  c.scan_max = 1e-2;
  rejects_option([&] { (void)cohesive::critical_velocity(law, 1.0, c); }, "scan_max");
  c.scan_max = c.scan_min;
  rejects_option([&] { (void)cohesive::critical_velocity(law, 1.0, c); }, "scan_max");
}

TEST_CASE("collision robustness: the scan resolution is validated (finding C1)",
          "[robustness][collision][errors]") {
  const jkr law = jkr::from_quality_factor(1.0, 0.25, 10.0, 1.0);
  critical_velocity_options c;
  c.relative_tolerance = 1e-3;
  // Was silently a 2-point scan.
  for (const int bad : {0, -1, std::numeric_limits<int>::min()}) {
    c.points_per_decade = bad;
    rejects_option([&] { (void)cohesive::critical_velocity(law, 1.0, c); }, "points_per_decade");
  }
  // Was a conversion of an out-of-range double to int (undefined behaviour, UBSan stopped here).
  c.points_per_decade = std::numeric_limits<int>::max();
  rejects_option([&] { (void)cohesive::critical_velocity(law, 1.0, c); }, "points_per_decade");
  c.points_per_decade = 3;
  c.scan_min = 1e-300;
  c.scan_max = 1e300;  // scan_max/scan_min = inf
  rejects_option([&] { (void)cohesive::critical_velocity(law, 1.0, c); }, "scan_max");
}

TEST_CASE("collision robustness: a scan beyond the range of double is rejected by its own name (finding C6)",
          "[robustness][collision][errors]") {
  // The natural velocity of this law is 4e150 (δ_eq = 4e150, k/m = 1): scan_max = 1e300 gives a
  // dimensional speed of inf, which collide used to reject as "impact_velocity = inf".
  const jkr law(1.0, 1e150);
  critical_velocity_options c;
  c.relative_tolerance = 1e-3;
  c.scan_min = 1;
  c.scan_max = 1e300;
  rejects_option([&] { (void)cohesive::critical_velocity(law, 1.0, c); }, "scan_max");
  // And one whose lowest speed underflows to 0.
  const jkr tiny(1.0, 1e-170);  // v0 = 4e-170
  c.scan_min = 1e-200;
  c.scan_max = 1;
  rejects_option([&] { (void)cohesive::critical_velocity(tiny, 1.0, c); }, "scan_min");
}

TEST_CASE("collision robustness: a heavily damped Hertzian pair without adhesion never sticks (finding C5)",
          "[robustness][collision]") {
  // Without adhesion critical_velocity used to collide once, at v = 1 in the caller's units. For
  // the Hertzian law the restitution depends on v (the damping grows with sqrt(δ)); with
  // γ_n = 1e4 the collision at v = 1 ends on the time limit and critical_velocity reported
  // "always sticks" (+inf), although at v = 1e-3 the same pair separates, and a pair without
  // adhesion can never be captured (E = ½ m_eff δ̇² + (2/5) k δ^{5/2} ≥ 0).
  const hertz law(1.0, 0.0, 1e4);
  CHECK_FALSE(cohesive::collide(law, 1.0, 1e-3).stuck);
  const cohesive::critical_velocity_result r = cohesive::critical_velocity(law, 1.0);
  CHECK(r.regime == cohesive::sticking_regime::never_sticks);
  CHECK(r.value == 0.0);
  // The Hookean laws without adhesion: never_sticks unless overdamped (Q ≤ 1/(2√2)), which
  // never returns to δ = 0 (collide's own answer: never_separates).
  for (const double q : {0.05, 0.35, 0.36, 1.0, 1e4}) {
    INFO("Q = " << q);
    const jkr j = jkr::from_quality_factor(1.0, 0.0, q, 1.0);
    const hyst h = hyst::from_quality_factor(1.0, 2.0, 0.0, q, 1.0);
    const bool overdamped = q <= 1 / std::sqrt(8.0);
    const auto expected = overdamped ? cohesive::sticking_regime::always_sticks
                                     : cohesive::sticking_regime::never_sticks;
    CHECK(cohesive::critical_velocity(j, 1.0).regime == expected);
    CHECK(cohesive::critical_velocity(h, 1.0).regime == expected);
    CHECK(cohesive::collide(j, 1.0, 1.0).stuck == overdamped);
  }
}

TEST_CASE("collision robustness: event location in a stiff collision uses the implicit stepper (finding C8)",
          "[robustness][collision]") {
  // fuzz_collision: an overdamped Hertzian pair (k_n = 1.1e-6, γ_n = 703, m = 9.6e5) integrated
  // with rk4imp. Each event inside a step (the turning point, the release) was located by
  // re-integrating with the explicit rk8pd, which on this stiff system crawled at its
  // stability limit: over 150 s for one collision. Event location now uses the main
  // integration's implicit stepper; the collision completes within max_steps and satisfies the
  // outcome's invariants (a hang would end at ctest's time limit).
  const cohesive::dmt_hertz<double> law(1.1450428921905841e-06, 0.0, 703.39371963283952);
  cohesive::collision_options o;
  o.tolerance = 1e-3;
  o.stepper = cohesive::ode_stepper::rk4imp;
  o.max_steps = 3059;
  o.max_time = 10366.3;
  o.stop_when_captured = false;
  o.stiffness_step_limit = 1;
  const double m = 960993.80157468654, v = 11.245541975846331;
  const cohesive::collision_outcome r = cohesive::collide(law, m, v, o);
  robustness::verdict verdict;
  robustness::check_outcome(verdict, law, m, v, o, r);
  INFO(verdict.context());
  CHECK(verdict.ok());
  CHECK(r.steps <= o.max_steps);
  CHECK(r.stepper_used == cohesive::ode_stepper::rk4imp);
}
