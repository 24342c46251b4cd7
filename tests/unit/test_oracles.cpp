// Self-tests of the numerical oracles in tests/support/oracles.hpp against known answers, so
// that a failure elsewhere can be blamed on the law, not on its judge.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "oracles.hpp"
#include "test_helpers.hpp"

using oracle::real;

TEST_CASE("oracle: Gauss-Kronrod integrates polynomials up to degree 22 exactly on one panel",
          "[oracle]") {
  for (int p = 0; p <= 22; ++p) {
    const auto f = [p](real x) { return std::pow(x, static_cast<real>(p)); };
    const oracle::detail::rule_result r = oracle::detail::gauss_kronrod_15(f, 0.0L, 1.0L);
    INFO("degree " << p);
    COHESIVE_CHECK_NEAR(r.value, 1.0L / static_cast<real>(p + 1), 8 * oracle::eps<real>());
    // The embedded Gauss rule is exact to degree 13 only: the error estimate must vanish there.
    if (p <= 13) CHECK(r.error <= 8 * oracle::eps<real>());
  }
}

TEST_CASE("oracle: adaptive quadrature of smooth and end-point singular integrands", "[oracle]") {
  const real pi = 3.141592653589793238462643383279502884L;
  // ∫_0^π sin = 2; ∫_0^1 sqrt(x) = 2/3 (derivative singular at 0, as in the JKR force);
  // ∫_0^1 x^{3/2} = 2/5 (as in the Hertz force); ∫_0^1 1/sqrt(x) = 2 (an unbounded integrand,
  // which no law here has: the 60-level depth limit leaves [0, 2^-60], holding 2^-29 of the
  // integral, to one panel, hence the looser 1e-10).
  COHESIVE_CHECK_NEAR(oracle::integrate([](real x) { return std::sin(x); }, 0, pi).value, 2.0L,
                      64 * oracle::eps<real>());
  COHESIVE_CHECK_NEAR(oracle::integrate([](real x) { return std::sqrt(x); }, 0, 1).value,
                      2.0L / 3.0L, 64 * oracle::eps<real>());
  COHESIVE_CHECK_NEAR(oracle::integrate([](real x) { return x * std::sqrt(x); }, 0, 1).value,
                      0.4L, 64 * oracle::eps<real>());
  COHESIVE_CHECK_NEAR(
      oracle::integrate([](real x) { return x > 0 ? 1 / std::sqrt(x) : 0.0L; }, 0, 1).value, 2.0L,
      1e-10L);
}

TEST_CASE("oracle: bisection and golden section reach long double resolution", "[oracle]") {
  const real r = oracle::bisect([](real x) { return x * x - 2; }, 0, 2);
  COHESIVE_CHECK_NEAR(r, std::sqrt(2.0L), 2 * oracle::eps<real>());
  // A bracket over 600 decades closes too (geometric midpoints).
  const real tiny = oracle::bisect([](real x) { return x - 1e-300L; }, 1e-600L, 1.0L);
  COHESIVE_CHECK_NEAR(tiny / 1e-300L, 1.0L, 4 * oracle::eps<real>());
  const auto b = oracle::bracket_increasing([](real x) { return x - 1e5L; }, 1.0L);
  CHECK(b.first <= 1e5L);
  CHECK(b.second >= 1e5L);
  // (x − 0.3)² + 1: location to √ε, value exact.
  const real m = oracle::golden_section_minimum([](real x) { return (x - 0.3L) * (x - 0.3L) + 1; },
                                                0, 1);
  COHESIVE_CHECK_NEAR(m, 0.3L, 4 * std::sqrt(oracle::eps<real>()));
}

TEST_CASE("oracle: RK4, event location and the oscillation fit on a damped linear oscillator",
          "[oracle]") {
  // x'' = −ω0² x − Γ x', from x = 0, x' = 1: x = e^{−Γt/2} sin(ω_d t)/ω_d; it returns to 0 at
  // t = π/ω_d with speed e^{−Γπ/(2ω_d)}; its maximum is at tan(ω_d t) = 2ω_d/Γ.
  const real w0 = 3.0L, g = 0.7L;
  const real wd = std::sqrt(w0 * w0 - g * g / 4);
  const auto accel = [&](real x, real v) { return -w0 * w0 * x - g * v; };
  const real period = 2 * 3.141592653589793238462643383279502884L / wd;
  const oracle::collision_measurement c =
      oracle::collide(accel, [](const oracle::phase&) {}, 1.0L, period / 4000, 10 * period);
  REQUIRE(c.separated);
  const real pi = 3.141592653589793238462643383279502884L;
  COHESIVE_CHECK_NEAR(c.contact_time, pi / wd, 1e-12L);
  COHESIVE_CHECK_NEAR(c.rebound_velocity, std::exp(-g * pi / (2 * wd)), 1e-12L);
  const real t_max = std::atan(2 * wd / g) / wd;
  COHESIVE_CHECK_NEAR(c.max_overlap, std::exp(-g * t_max / 2) * std::sin(wd * t_max) / wd,
                      1e-12L);

  std::vector<real> samples;
  oracle::phase s{1e-3L, 0};
  const real dt = period / 1000;
  for (int n = 0; n < 4000; ++n) {
    if (n % 50 == 0) samples.push_back(s.x + 0.25L);  // an offset the fit must absorb
    s = oracle::rk4_step([&](real x, real v) { return -w0 * w0 * x - g * v; }, s, dt);
  }
  const oracle::oscillation_fit fit = oracle::fit_linear_oscillation(samples, 50 * dt);
  COHESIVE_CHECK_NEAR(fit.natural_frequency / w0, 1.0L, 1e-9L);
  COHESIVE_CHECK_NEAR(fit.decay_rate / g, 1.0L, 1e-9L);
}

TEST_CASE("oracle: the random source is reproducible and log-uniform", "[oracle]") {
  oracle::random_source a(42), b(42);
  for (int i = 0; i < 100; ++i) CHECK(a.uniform() == b.uniform());
  oracle::random_source r(7);
  int per_decade[12] = {0};
  for (int i = 0; i < 12000; ++i) {
    const real x = r.log_uniform(1e-6L, 1e6L);
    REQUIRE(x >= 1e-6L);
    REQUIRE(x <= 1e6L);
    per_decade[std::min(11, static_cast<int>(std::floor(std::log10(x) + 6)))]++;
  }
  for (int d = 0; d < 12; ++d) {
    INFO("decade " << d);
    CHECK(per_decade[d] > 800);  // 1000 expected, sd ≈ 30
    CHECK(per_decade[d] < 1200);
  }
}
