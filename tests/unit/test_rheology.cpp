// Unit tests of cohesive/rheology.hpp (SI 8, SI Eq. 5; docs/analysis.md, "Rheology"):
//   μ(0, I)      = μ_s + (μ_m − μ_s) / (1 + I_0 / I)
//   μ(C^eff, I)  = μ(0, I) + 1.31 C^eff / (1 − β ln(1 − I / (1 + α C^eff)^{1/2}))
// Expected values are computed here in long double from the formulas as printed (with log(1 − x),
// not the header's log1p(−x)), or by hand. Tolerances: a handful of roundings of terms of size
// ≤ 1, so 8 ε_T absolute (μ is O(1)); float gets its own ε. Near the end of the domain the
// logarithm's argument 1 − x is formed by a subtraction that loses digits, so those points are
// checked against log1p in long double, and the value at the edge by its limit.
#include <catch2/catch.hpp>
#include <cohesive/rheology.hpp>

#include <cmath>
#include <limits>
#include <vector>

#include "oracles.hpp"
#include "test_helpers.hpp"

using cohesive::cohesive_mu_of_i;
using cohesive::mu_of_i;
using oracle::real;

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();
constexpr double not_a_number = std::numeric_limits<double>::quiet_NaN();

/// SI 8: μ(0, I) = μ_s + (μ_m − μ_s)/(1 + I_0/I).
real physics_mu(real mu_s, real mu_m, real i0, real i) { return mu_s + (mu_m - mu_s) / (1 + i0 / i); }

/// SI Eq. 5, the cohesive part: 1.31 C / (1 − β ln(1 − I/sqrt(1 + α C))).
real physics_cohesive_part(real beta, real alpha, real c, real i) {
  return 1.31L * c / (1 - beta * std::log(1 - i / std::sqrt(1 + alpha * c)));
}

}  // namespace

TEST_CASE("rheology: the presets hold the numbers SI 8 gives", "[rheology]") {
  const auto dry = mu_of_i<double>::cohesionless();
  CHECK(dry.static_friction == 0.36);
  CHECK(dry.limit_friction == 0.75);
  CHECK(dry.reference_inertial == 0.37);
  const auto fit = cohesive_mu_of_i<double>::paper_fit();
  CHECK(fit.base.static_friction == 0.37);
  CHECK(fit.base.limit_friction == 0.76);
  CHECK(fit.base.reference_inertial == 0.34);
  CHECK(fit.beta == 4.0);
  CHECK(fit.alpha == 0.1);
  CHECK(fit.prefactor == 1.31);
  // The same numbers in float.
  const auto fit_f = cohesive_mu_of_i<float>::paper_fit();
  CHECK(fit_f.base.static_friction == 0.37f);
  CHECK(fit_f.base.limit_friction == 0.76f);
  CHECK(fit_f.base.reference_inertial == 0.34f);
  CHECK(fit_f.beta == 4.0f);
  CHECK(fit_f.alpha == 0.1f);
  CHECK(fit_f.prefactor == 1.31f);
  CHECK(mu_of_i<float>::cohesionless().reference_inertial == 0.37f);
  // A law built without naming the prefactor gets SI Eq. 5's 1.31.
  const cohesive_mu_of_i<double> unnamed{dry, 4.0, 0.1};
  CHECK(unnamed.prefactor == 1.31);
}

TEMPLATE_TEST_CASE("mu_of_i: limits, midpoint, monotonicity", "[rheology]", float, double) {
  using T = TestType;
  const real tol = 8 * oracle::eps<T>();
  for (const auto law : {mu_of_i<T>::cohesionless(), cohesive_mu_of_i<T>::paper_fit().base,
                         mu_of_i<T>{T(0.2), T(0.9), T(0.05)}}) {
    const real ms = static_cast<real>(law.static_friction), mm = static_cast<real>(law.limit_friction),
               i0 = static_cast<real>(law.reference_inertial);
    // μ(0) = μ_s exactly.
    CHECK(law(T(0)) == law.static_friction);
    // μ(I_0) = (μ_s + μ_m)/2.
    COHESIVE_CHECK_NEAR(law(law.reference_inertial), (ms + mm) / 2, tol);
    // μ(∞) = μ_m (I_0/∞ = 0) and μ(I) → μ_m as I → ∞: μ_m − μ(I) = (μ_m − μ_s) I_0/(I + I_0).
    COHESIVE_CHECK_NEAR(law(std::numeric_limits<T>::infinity()), mm, tol);
    for (const real i : {1e2L, 1e4L, 1e6L})
      COHESIVE_CHECK_NEAR(mm - static_cast<real>(law(static_cast<T>(i))), (mm - ms) * i0 / (i + i0), tol);
    // Strictly increasing on a grid from 1e-6 to 1e3, and between μ_s and μ_m.
    T previous = law(T(0));
    for (int k = 0; k <= 90; ++k) {
      const T i = static_cast<T>(std::pow(10.0L, -6 + k / 10.0L));
      const T mu = law(i);
      INFO("I = " << i);
      CHECK(mu > previous);
      CHECK(mu >= law.static_friction);
      CHECK(mu <= law.limit_friction);
      previous = mu;
    }
  }
}

TEST_CASE("mu_of_i: hand-computed values and the formula", "[rheology]") {
  const auto dry = mu_of_i<double>::cohesionless();
  // I = 0.1: 0.36 + 0.39 / (1 + 3.7) = 0.36 + 0.39/4.7.
  COHESIVE_CHECK_NEAR(dry(0.1), 0.36L + 0.39L / 4.7L, 8 * oracle::eps<double>());
  // I = 0.74 = 2 I_0: 0.36 + 0.39 / 1.5 = 0.62.
  COHESIVE_CHECK_NEAR(dry(0.74), 0.62L, 8 * oracle::eps<double>());
  // The cohesive fit's base at I = 0.34 · 3 = 1.02: 0.37 + 0.39 · 3/4 = 0.6625.
  COHESIVE_CHECK_NEAR(cohesive_mu_of_i<double>::paper_fit().base(1.02), 0.6625L,
                      8 * oracle::eps<double>());
  oracle::random_source r(0x3a);
  for (int k = 0; k < 200; ++k) {
    const double i = static_cast<double>(r.log_uniform(1e-5L, 1e2L));
    COHESIVE_CHECK_NEAR(dry(i), physics_mu(0.36L, 0.75L, 0.37L, static_cast<real>(i)),
                        8 * oracle::eps<double>());
  }
  // Documented edge cases: I <= 0 gives μ_s, NaN gives NaN.
  CHECK(dry(-1.0) == 0.36);
  CHECK(std::isnan(dry(not_a_number)));
}

TEST_CASE("cohesive_mu_of_i: at C = 0 it is mu(0, I)", "[rheology]") {
  const auto fit = cohesive_mu_of_i<double>::paper_fit();
  for (const double i : {0.0, 1e-4, 0.01, 0.1, 0.34, 0.5, 0.9, 0.999}) {
    INFO("I = " << i);
    CHECK(fit(0.0, i) == fit.base(i));
  }
  // With the cohesionless base, SI Eq. 5 at C = 0 is the cohesionless μ(I) ...
  const cohesive_mu_of_i<double> dry{mu_of_i<double>::cohesionless(), 4.0, 0.1};
  CHECK(dry(0.0, 0.2) == mu_of_i<double>::cohesionless()(0.2));
  // ... which is not the cohesive fit's μ(0, I) (SI 8: "slightly different"):
  // 0.36 + 0.39/(1 + 1.85) versus 0.37 + 0.39/(1 + 1.7).
  COHESIVE_CHECK_NEAR(fit(0.0, 0.2) - dry(0.0, 0.2),
                      (0.37L + 0.39L / 2.7L) - (0.36L + 0.39L / 2.85L), 8 * oracle::eps<double>());
}

TEST_CASE("cohesive_mu_of_i: hand-computed values at a few (C, I)", "[rheology]") {
  const auto fit = cohesive_mu_of_i<double>::paper_fit();
  const real tol = 8 * oracle::eps<double>();
  // I = 0: ln 1 = 0, so μ = μ_s + 1.31 C. C = 0.09: 0.37 + 0.1179 = 0.4879.
  COHESIVE_CHECK_NEAR(fit(0.09, 0.0), 0.4879L, tol);
  COHESIVE_CHECK_NEAR(fit(0.05, 0.0), 0.37L + 1.31L * 0.05L, tol);
  // C = 0.05, I = 0.2: μ(0, 0.2) = 0.37 + 0.39/(1 + 1.7) = 0.37 + 0.39/2.7;
  // x = 0.2/sqrt(1.005), cohesive part 1.31 · 0.05 / (1 − 4 ln(1 − x)).
  {
    const real x = 0.2L / std::sqrt(1.005L);
    const real expected = 0.37L + 0.39L / 2.7L + 0.0655L / (1 - 4 * std::log(1 - x));
    COHESIVE_CHECK_NEAR(fit(0.05, 0.2), expected, tol);
  }
  // C = 0.09, I = 0.5: μ(0, 0.5) = 0.37 + 0.39/(1 + 0.68); x = 0.5/sqrt(1.009).
  {
    const real x = 0.5L / std::sqrt(1.009L);
    const real expected = 0.37L + 0.39L / 1.68L + 1.31L * 0.09L / (1 - 4 * std::log(1 - x));
    COHESIVE_CHECK_NEAR(fit(0.09, 0.5), expected, tol);
  }
  // C = 0.02, I = 0.01: μ(0, 0.01) = 0.37 + 0.39/35; x = 0.01/sqrt(1.002).
  {
    const real x = 0.01L / std::sqrt(1.002L);
    const real expected = 0.37L + 0.39L / 35 + 1.31L * 0.02L / (1 - 4 * std::log(1 - x));
    COHESIVE_CHECK_NEAR(fit(0.02, 0.01), expected, tol);
  }
  // Large C is in the domain too (the fit was made for C <= 0.09): C = 1, I = 1 < sqrt(1.1).
  {
    const real x = 1 / std::sqrt(1.1L);
    const real expected = 0.37L + 0.39L / 1.34L + 1.31L / (1 - 4 * std::log(1 - x));
    COHESIVE_CHECK_NEAR(fit(1.0, 1.0), expected, 64 * oracle::eps<double>());
  }
}

TEMPLATE_TEST_CASE("cohesive_mu_of_i: the formula over random (C, I), monotonic in both",
                   "[rheology]", float, double) {
  using T = TestType;
  const auto fit = cohesive_mu_of_i<T>::paper_fit();
  const real b = static_cast<real>(fit.beta), al = static_cast<real>(fit.alpha);
  const real ms = static_cast<real>(fit.base.static_friction),
             mm = static_cast<real>(fit.base.limit_friction),
             i0 = static_cast<real>(fit.base.reference_inertial);
  oracle::random_source r(0x5e5);
  for (int k = 0; k < 300; ++k) {
    const real c = oracle::representable<T>(r.uniform(0, 0.2L));
    // I up to 90% of the domain's end: 1 − x >= 0.1 keeps the condition number of the
    // logarithm below 10, and the tolerance 8 ε covers it.
    const real i = oracle::representable<T>(r.uniform(0, 0.9L) * std::sqrt(1 + al * c));
    INFO("C = " << static_cast<double>(c) << ", I = " << static_cast<double>(i));
    const real expected = physics_mu(ms, mm, i0, i) + physics_cohesive_part(b, al, c, i);
    COHESIVE_CHECK_NEAR(fit(static_cast<T>(c), static_cast<T>(i)), expected, 16 * oracle::eps<T>());
  }
  // Increasing in C at fixed I (the cohesive part grows and its denominator shrinks) ...
  for (const T i : {T(0), T(0.05), T(0.3), T(0.8)}) {
    T previous = fit(T(0), i);
    for (int k = 1; k <= 20; ++k) {
      const T mu = fit(static_cast<T>(k) * T(0.01), i);
      CHECK(mu > previous);
      previous = mu;
    }
  }
  // ... and the cohesive part decreasing in I at fixed C > 0.
  for (const T c : {T(0.02), T(0.05), T(0.09)}) {
    T previous = fit(c, T(0)) - fit.base(T(0));
    for (int k = 1; k <= 19; ++k) {
      const T i = static_cast<T>(k) * T(0.05);
      const T part = fit(c, i) - fit.base(i);
      INFO("C = " << c << ", I = " << i);
      CHECK(part < previous);
      CHECK(part > T(0));
      previous = part;
    }
  }
}

TEST_CASE("cohesive_mu_of_i: near the end of the domain", "[rheology]") {
  const auto fit = cohesive_mu_of_i<double>::paper_fit();
  // At C = 0.05 the domain ends at I* = sqrt(1.005); the cohesive part vanishes there like
  // 1.31 C / (−β ln(1 − I/I*)). Against log1p in long double (no cancellation in 1 − x).
  const double c = 0.05;
  const real edge = std::sqrt(1.005L);
  for (const real gap : {1e-2L, 1e-4L, 1e-8L}) {
    const double i = static_cast<double>(edge * (1 - gap));
    const real x = static_cast<real>(i) / std::sqrt(1 + 0.1L * static_cast<real>(c));
    const real expected = physics_mu(0.37L, 0.76L, 0.34L, static_cast<real>(i)) +
                          1.31L * static_cast<real>(c) / (1 - 4 * std::log1p(-x));
    INFO("gap " << static_cast<double>(gap));
    // The argument I/I* is known to ~ε·I, the relative error of 1 − x is then ε/gap, and that of
    // the logarithm ε/(gap |ln gap|); the cohesive part is ≤ 0.07.
    COHESIVE_CHECK_NEAR(fit(c, i), expected, 8 * oracle::eps<double>() * (1 + 1 / gap));
  }
  // The last double below the edge is still in the domain and gives a finite μ, just above μ(0, I).
  const double below = std::nextafter(std::sqrt(1 + 0.1 * c), 0.0);  // the header's I*
  CHECK(fit.in_domain(c, below));
  CHECK(std::isfinite(fit(c, below)));
  CHECK(fit(c, below) > fit.base(below));
  CHECK(fit(c, below) - fit.base(below) < 1.31 * c / (1 - 4 * std::log(1e-15)));
}

TEST_CASE("cohesive_mu_of_i: NaN outside the domain, and in_domain", "[rheology]") {
  const auto fit = cohesive_mu_of_i<double>::paper_fit();
  struct point {
    double c, i;
    bool inside;
  };
  const double edge = std::sqrt(1 + 0.1 * 0.05);  // the header's own I* for C = 0.05
  for (const point p : {point{0.0, 0.0, true}, point{0.05, 0.5, true}, point{0.0, 0.999, true},
                        point{0.0, 1.0, false},  // I = (1 + α·0)^{1/2}: ln 0
                        point{0.0, 1.5, false}, point{0.05, edge, false},
                        point{0.05, std::nextafter(edge, 0.0), true}, point{-0.01, 0.1, false},
                        point{0.05, -0.01, false}, point{not_a_number, 0.1, false},
                        point{0.05, not_a_number, false},
                        point{0.05, inf, false}, point{10.0, 1.2, true},  // sqrt(2) > 1.2
                        point{10.0, 1.5, false}}) {
    INFO("C = " << p.c << ", I = " << p.i);
    CHECK(fit.in_domain(p.c, p.i) == p.inside);
    if (p.inside)
      CHECK(std::isfinite(fit(p.c, p.i)));
    else
      CHECK(std::isnan(fit(p.c, p.i)));
  }
}
