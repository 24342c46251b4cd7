// Unit tests of cohesive/scaling.hpp (main text Eq. 2, SI 4, SI 6 Eq. 4; docs/analysis.md):
// the dynamic effective adhesion N_c^eff = N_c (N_c/(k_n d^c))^a Q^{−b}, the cohesion number
// C = N_c/(P d²) and the inertial number I = γ̇ d / sqrt(P/ρ).
//
// Expected values are written out here from the formulas: hand arithmetic with numbers chosen so
// that every power is exact (0.01, 1/2, 1/3, ...), the formula evaluated in long double as
// exp(Σ exponent·log) (a different route from the header's pow of a quotient), and invariances
// derived below from the way Q depends on k_n and m. Tolerances are relative, c·ε_T: each pow,
// quotient and product of the header rounds once (≤ 1 ulp for glibc's pow), and the quotient
// N_c/(k_n d^c), rounded ~3 times, enters raised to a ≤ 1; c = 16 covers that sum with a margin of
// about 2. A scaled input is itself rounded to T (half an ulp, raised to an exponent ≤ 12/5·5/8)
// and the invariance tests add that, hence their c = 32.
#include <catch2/catch.hpp>
#include <cohesive/scaling.hpp>

#include <cmath>
#include <limits>
#include <vector>

#include "flow_support.hpp"
#include "oracles.hpp"
#include "test_helpers.hpp"

using cohesive::adhesion_exponents;
using cohesive::cohesion_number;
using cohesive::dmt_hertz;
using cohesive::effective_adhesion;
using cohesive::inertial_number;
using cohesive::jkr_hooke;
using flow_support::expect_rejection;
using oracle::real;

namespace {

constexpr double eps = std::numeric_limits<double>::epsilon();
constexpr double inf = std::numeric_limits<double>::infinity();
constexpr double not_a_number = std::numeric_limits<double>::quiet_NaN();

/// The effective adhesion of docs/analysis.md in long double by logarithms:
/// N_c^eff = exp((1+a) ln N_c − a ln k − a c ln d − b ln Q).
real physics_effective_adhesion(real nc, real k, real q, real d, real a, real b, real c) {
  return std::exp((1 + a) * std::log(nc) - a * std::log(k) - a * c * std::log(d) - b * std::log(q));
}

#define CHECK_REL(actual, expected, rel) \
  COHESIVE_CHECK_NEAR(actual, expected,                                           \
                      static_cast<long double>(rel) * std::fabs(static_cast<long double>(expected)))

}  // namespace

// ---- hand-computed values -----------------------------------------------------------------

TEST_CASE("effective_adhesion, Hookean-JKR: hand-computed values, the paper's exponents",
          "[scaling]") {
  const auto paper = adhesion_exponents<double>::hookean_jkr();
  CHECK(paper.a == 0.5);
  CHECK(paper.b == 0.25);
  CHECK(paper.length_power == 1.0);

  // N_c = 100, k_n = 1e6, d = 1, Q = 16: N_c/(k_n d) = 1e-4, its square root 0.01, 16^{-1/4} = 1/2:
  // N_c^eff = 100 · 0.01 · 0.5 = 0.5.
  CHECK_REL(effective_adhesion(100.0, 1e6, 16.0, 1.0, paper), 100 * 0.01 * 0.5, 8 * eps);
  // N_c = 36, k_n = 1e5, d = 0.4: 36/4e4 = 9e-4, sqrt = 0.03; Q = 81: 81^{-1/4} = 1/3:
  // N_c^eff = 36 · 0.03 / 3 = 0.36.
  CHECK_REL(effective_adhesion(36.0, 1e5, 81.0, 0.4, paper), 36 * 0.03 / 3, 8 * eps);

  // The law built from its quality factor (any particle mass: Q is then fixed).
  for (const double m : {1.0, 2.5, 1e-3, 7e4}) {
    const auto law = jkr_hooke<double>::from_quality_factor(1e6, 100.0, 16.0, m);
    CHECK_REL(effective_adhesion(law, 1.0, m), 0.5, 8 * eps);
  }
  // The law built from a damping γ_n = 62.5: Q = sqrt(k_n/m)/γ_n = 1000/62.5 = 16 for m = 1 ...
  const jkr_hooke<double> damped(1e6, 100.0, 62.5);
  CHECK_REL(effective_adhesion(damped, 1.0, 1.0), 0.5, 8 * eps);
  // ... and 500/62.5 = 8 for m = 4: N_c^eff = 100 · 0.01 · 8^{-1/4} = 2^{-3/4}.
  CHECK_REL(effective_adhesion(damped, 1.0, 4.0), 100 * 0.01 * std::exp2(-0.75), 8 * eps);
  // The default exponents of the law overload are the paper's.
  CHECK(effective_adhesion(damped, 1.0, 4.0) == effective_adhesion(damped, 1.0, 4.0, paper));
}

TEST_CASE("effective_adhesion, Hertzian-DMT: hand-computed values, the paper's exponents",
          "[scaling]") {
  const auto paper = adhesion_exponents<double>::hertzian_dmt();
  CHECK(paper.a == 1.0 / 3);
  CHECK(paper.b == 0.75);
  CHECK(paper.length_power == 1.5);

  // N_c = 125, k_n = 1e6, d = 1: N_c/(k_n d^{3/2}) = 1.25e-4 = 0.05³; Q = 16: 16^{-3/4} = 1/8:
  // N_c^eff = 125 · 0.05 / 8 = 0.78125.
  CHECK_REL(effective_adhesion(125.0, 1e6, 16.0, 1.0, paper), 125 * 0.05 / 8, 8 * eps);
  // d = 4 (d^{3/2} = 8), k_n = 1.25e5: the same quotient 125/(1.25e5 · 8) = 1.25e-4.
  CHECK_REL(effective_adhesion(125.0, 1.25e5, 16.0, 4.0, paper), 125 * 0.05 / 8, 8 * eps);
  // N_c = 8, k_n = 1e3, d = 1: 8e-3 = 0.2³; Q = 81: 81^{-3/4} = 1/27: N_c^eff = 8 · 0.2 / 27.
  CHECK_REL(effective_adhesion(8.0, 1e3, 81.0, 1.0, paper), 8 * 0.2 / 27, 8 * eps);

  for (const double m : {1.0, 3.0, 1e-2}) {
    const auto law = dmt_hertz<double>::from_quality_factor(1e6, 125.0, 16.0, m);
    CHECK_REL(effective_adhesion(law, 1.0, m), 0.78125, 8 * eps);
  }
  // From a damping: N_c = 64, k_n = 1e6, m = 1 and γ_n = sqrt(3) k_n^{2/3}/(Q m^{1/2} N_c^{1/6})
  // = sqrt(3) · 1e4 / (16 · 2) give Q = 16 (SI 1); N_c^eff = 64 · (6.4e-5)^{1/3} / 8
  // = 64 · 0.04 / 8 = 0.32.
  const dmt_hertz<double> damped(1e6, 64.0, std::sqrt(3.0) * 1e4 / 32);
  CHECK_REL(effective_adhesion(damped, 1.0, 1.0), 64 * 0.04 / 8, 16 * eps);
  // m = 16: Q ∝ m^{-1/2} is 4, 4^{-3/4} = 2^{-3/2}: N_c^eff = 64 · 0.04 · 2^{-3/2}.
  CHECK_REL(effective_adhesion(damped, 1.0, 16.0), 64 * 0.04 * std::exp2(-1.5), 16 * eps);
  CHECK(effective_adhesion(damped, 1.0, 16.0) == effective_adhesion(damped, 1.0, 16.0, paper));
}

TEST_CASE("effective_adhesion: custom exponents", "[scaling]") {
  // N_c = 100, k_n = 1e6, d = 1, Q = 16 (quotient 1e-4):
  //   a = 1, b = 1:       100 · 1e-4 / 16 = 6.25e-4
  //   a = 1/4, b = 1/2:   100 · 0.1 / 4 = 2.5
  //   a = 0, b = 0:       N_c
  //   a = 0, b = 1/4:     100 / 2 = 50
  //   a = 1/2, b = 0:     100 · 0.01 = 1
  const double nc = 100, k = 1e6, q = 16;
  CHECK_REL(effective_adhesion(nc, k, q, 1.0, adhesion_exponents<double>{1, 1, 1}), 6.25e-4,
            8 * eps);
  CHECK_REL(effective_adhesion(nc, k, q, 1.0, adhesion_exponents<double>{0.25, 0.5, 1}), 2.5,
            8 * eps);
  CHECK(effective_adhesion(nc, k, q, 1.0, adhesion_exponents<double>{0, 0, 1}) == nc);
  CHECK_REL(effective_adhesion(nc, k, q, 1.0, adhesion_exponents<double>{0, 0.25, 1}), 50.0,
            8 * eps);
  CHECK_REL(effective_adhesion(nc, k, q, 1.0, adhesion_exponents<double>{0.5, 0, 1}), 1.0,
            8 * eps);
  // The length power: with c = 3/2 and d = 4, d^c = 8 (Hookean exponents on a Hertzian k_n):
  // 100 · sqrt(100/(1e6 · 8)) · 16^{-1/4}.
  CHECK_REL(effective_adhesion(nc, k, q, 4.0, adhesion_exponents<double>{0.5, 0.25, 1.5}),
            100 * std::sqrt(100 / (1e6 * 8)) * 0.5, 8 * eps);
  // ... and c = 1 with d = 4: 100 · sqrt(100/4e6) / 2 = 100 · 0.005 / 2 = 0.25.
  CHECK_REL(effective_adhesion(nc, k, q, 4.0, adhesion_exponents<double>{0.5, 0.25, 1}), 0.25,
            8 * eps);
  // Custom exponents through the law overloads: the Hertzian exponents on a Hookean-JKR law built
  // for Q = 16: 100 · (1e-4)^{1/3}... with c = 3/2 and d = 1 the quotient is 1e-4 again.
  const auto jkr = jkr_hooke<double>::from_quality_factor(k, nc, q, 1.0);
  CHECK_REL(effective_adhesion(jkr, 1.0, 1.0, adhesion_exponents<double>::hertzian_dmt()),
            100 * std::cbrt(1e-4) / 8, 8 * eps);
  const auto dmt = dmt_hertz<double>::from_quality_factor(k, nc, q, 1.0);
  CHECK_REL(effective_adhesion(dmt, 1.0, 1.0, adhesion_exponents<double>::hookean_jkr()), 0.5,
            8 * eps);
}

TEST_CASE("effective_adhesion: Q = +inf gives 0, zero adhesion gives 0", "[scaling]") {
  const auto jkr_e = adhesion_exponents<double>::hookean_jkr();
  const auto dmt_e = adhesion_exponents<double>::hertzian_dmt();
  CHECK(effective_adhesion(100.0, 1e6, inf, 1.0, jkr_e) == 0.0);
  CHECK(effective_adhesion(100.0, 1e6, inf, 1.0, dmt_e) == 0.0);
  // Undamped laws have Q = +inf ...
  const jkr_hooke<double> jkr(1e6, 100.0);
  const dmt_hertz<double> dmt(1e6, 100.0);
  CHECK(effective_adhesion(jkr, 1.0, 1.0) == 0.0);
  CHECK(effective_adhesion(dmt, 1.0, 1.0) == 0.0);
  CHECK(effective_adhesion(jkr_hooke<double>::from_quality_factor(1e6, 100.0, inf, 1.0), 1.0, 1.0) ==
        0.0);
  CHECK(effective_adhesion(dmt_hertz<double>::from_quality_factor(1e6, 100.0, inf, 1.0), 1.0, 1.0) ==
        0.0);
  // ... and with b = 0 the damping drops out: N_c (N_c/(k_n d))^{1/2} = 100 · 0.01 = 1.
  CHECK_REL(effective_adhesion(jkr, 1.0, 1.0, adhesion_exponents<double>{0.5, 0, 1}), 1.0,
            8 * eps);
  // N_c = 0: no adhesion, no effective adhesion (a Hertzian law without adhesion has Q = +inf).
  CHECK(effective_adhesion(0.0, 1e6, 16.0, 1.0, jkr_e) == 0.0);
  CHECK(effective_adhesion(jkr_hooke<double>(1e6, 0.0, 10.0), 1.0, 1.0) == 0.0);
  CHECK(effective_adhesion(dmt_hertz<double>(1e6, 0.0, 10.0), 1.0, 1.0) == 0.0);
}

// ---- the formula over random parameters ---------------------------------------------------

TEMPLATE_TEST_CASE("effective_adhesion equals the formula of main text Eq. 2 over random inputs",
                   "[scaling]", float, double) {
  using T = TestType;
  const real tol = 16 * oracle::eps<T>();
  oracle::random_source r(0x5ca1e);
  for (int i = 0; i < 500; ++i) {
    const real nc = oracle::representable<T>(r.log_uniform(1e-2L, 1e4L));
    const real k = oracle::representable<T>(r.log_uniform(1e2L, 1e8L));
    const real q = oracle::representable<T>(r.log_uniform(0.5L, 1e3L));
    const real d = oracle::representable<T>(r.log_uniform(1e-3L, 1e2L));
    const real a = oracle::representable<T>(r.uniform(0, 1));
    const real b = oracle::representable<T>(r.uniform(0, 1));
    const real c = r.chance(0.5L) ? 1.0L : 1.5L;
    const adhesion_exponents<T> e{static_cast<T>(a), static_cast<T>(b), static_cast<T>(c)};
    const T got = effective_adhesion(static_cast<T>(nc), static_cast<T>(k), static_cast<T>(q),
                                     static_cast<T>(d), e);
    COHESIVE_INFO_VALUE("N_c", nc);
    COHESIVE_INFO_VALUE("k_n", k);
    COHESIVE_INFO_VALUE("Q", q);
    COHESIVE_INFO_VALUE("d", d);
    COHESIVE_INFO_VALUE("a", a);
    COHESIVE_INFO_VALUE("b", b);
    COHESIVE_INFO_VALUE("c", c);
    CHECK_REL(got, physics_effective_adhesion(nc, k, q, d, a, b, c), tol);
  }
}

// ---- invariances --------------------------------------------------------------------------
//
// At fixed Q (laws built with from_quality_factor, or the raw form), N_c^eff depends on N_c and on
// the product k_n d^c only:
//   (I1) k_n → λ k_n, d → λ^{-1/c} d                        leaves N_c^eff unchanged;
//   (I2) N_c → λ N_c, k_n → λ^{1 + 1/a} k_n                 leaves it unchanged
//        (λ³ for the Hookean a = 1/2, λ⁴ for the Hertzian a = 1/3);
//   (I3) N_c → λ N_c, k_n → λ k_n                           multiplies it by λ (degree 1);
//   (I4) the particle mass does not enter.
// At fixed damping γ_n, Q carries k_n and m (and N_c for the Hertzian law):
//   Hookean-JKR  Q = sqrt(k_n/m)/γ_n, so N_c^eff = N_c^{3/2} k_n^{−5/8} d^{−1/2} m^{1/8} γ_n^{1/4}:
//     (D1) N_c → λ N_c, k_n → λ^{12/5} k_n                  unchanged (3/2 − (12/5)(5/8) = 0);
//     (D2) k_n → λ k_n, m → λ m, d → d/λ                    unchanged (Q and k_n d fixed);
//     (D3) N_c → λ N_c, k_n → λ³ k_n (I2 at fixed γ_n)      multiplies it by λ^{3/2 − 15/8} = λ^{−3/8};
//   Hertzian-DMT Q = sqrt(3) k_n^{2/3}/(γ_n m^{1/2} N_c^{1/6}), so N_c^eff = 3^{−3/8} N_c^{35/24}
//     k_n^{−5/6} d^{−1/2} γ_n^{3/4} m^{3/8}:
//     (D4) N_c → λ N_c, k_n → λ^{7/4} k_n                   unchanged (35/24 − (7/4)(5/6) = 0);
//     (D5) k_n → λ k_n, d → λ^{−5/3} d                      unchanged;
//     (D6) m → λ m                                          multiplies it by λ^{3/8}.
// Units (both laws, any exponents): lengths ×L, masses ×M, times ×T scale N_c^eff as a force,
// ×M L T^{−2} (N_c/(k_n d^c) and Q are dimensionless).

TEST_CASE("effective_adhesion: invariances at fixed Q", "[scaling]") {
  const real tol = 32 * oracle::eps<double>();
  oracle::random_source r(0x1a2b);
  for (int i = 0; i < 200; ++i) {
    const double nc = static_cast<double>(r.log_uniform(1, 1e3L));
    const double k = static_cast<double>(r.log_uniform(1e3L, 1e8L));
    const double q = static_cast<double>(r.log_uniform(0.5L, 100));
    const double d = static_cast<double>(r.log_uniform(0.1L, 10));
    const double m = static_cast<double>(r.log_uniform(1e-2L, 1e2L));
    const double m2 = static_cast<double>(r.log_uniform(1e-2L, 1e2L));
    const double lambda = static_cast<double>(r.log_uniform(0.1L, 10));
    COHESIVE_INFO_VALUE("lambda", lambda);

    const auto jkr = [&](double nc_, double k_, double d_, double m_) {
      return effective_adhesion(jkr_hooke<double>::from_quality_factor(k_, nc_, q, m_), d_, m_);
    };
    const auto dmt = [&](double nc_, double k_, double d_, double m_) {
      return effective_adhesion(dmt_hertz<double>::from_quality_factor(k_, nc_, q, m_), d_, m_);
    };
    const double jkr0 = jkr(nc, k, d, m);
    const double dmt0 = dmt(nc, k, d, m);
    // (I1)
    CHECK_REL(jkr(nc, lambda * k, d / lambda, m), jkr0, tol);
    CHECK_REL(dmt(nc, lambda * k, d * std::pow(lambda, -2.0 / 3), m), dmt0, tol);
    // (I2)
    CHECK_REL(jkr(lambda * nc, std::pow(lambda, 3.0) * k, d, m), jkr0, tol);
    CHECK_REL(dmt(lambda * nc, std::pow(lambda, 4.0) * k, d, m), dmt0, tol);
    // (I2) with custom exponents a = 0.2 (λ^6), length power 1.
    const adhesion_exponents<double> custom{0.2, 0.6, 1};
    CHECK_REL(effective_adhesion(lambda * nc, std::pow(lambda, 6.0) * k, q, d, custom),
              effective_adhesion(nc, k, q, d, custom), tol);
    // (I3)
    CHECK_REL(jkr(lambda * nc, lambda * k, d, m), lambda * jkr0, tol);
    CHECK_REL(dmt(lambda * nc, lambda * k, d, m), lambda * dmt0, tol);
    // (I4)
    CHECK_REL(jkr(nc, k, d, m2), jkr0, tol);
    CHECK_REL(dmt(nc, k, d, m2), dmt0, tol);
  }
}

TEST_CASE("effective_adhesion: invariances at fixed damping, through Q(k_n, m, N_c)",
          "[scaling]") {
  const real tol = 32 * oracle::eps<double>();
  oracle::random_source r(0x3c4d);
  for (int i = 0; i < 200; ++i) {
    const double nc = static_cast<double>(r.log_uniform(1, 1e3L));
    const double k = static_cast<double>(r.log_uniform(1e3L, 1e7L));
    const double gamma = static_cast<double>(r.log_uniform(1e-1L, 1e2L));
    const double d = static_cast<double>(r.log_uniform(0.1L, 10));
    const double m = static_cast<double>(r.log_uniform(1e-2L, 1e2L));
    const double lambda = static_cast<double>(r.log_uniform(0.2L, 5));
    COHESIVE_INFO_VALUE("lambda", lambda);

    const auto jkr = [&](double nc_, double k_, double d_, double m_) {
      return effective_adhesion(jkr_hooke<double>(k_, nc_, gamma), d_, m_);
    };
    const auto dmt = [&](double nc_, double k_, double d_, double m_) {
      return effective_adhesion(dmt_hertz<double>(k_, nc_, gamma), d_, m_);
    };
    const double jkr0 = jkr(nc, k, d, m);
    const double dmt0 = dmt(nc, k, d, m);
    // The closed forms at fixed damping, written out above.
    CHECK_REL(jkr0,
              std::pow(nc, 1.5L) * std::pow(k, -0.625L) * std::pow(d, -0.5L) *
                  std::pow(m, 0.125L) * std::pow(gamma, 0.25L),
              tol);
    CHECK_REL(dmt0,
              std::pow(3.0L, -0.375L) * std::pow(nc, 35.0L / 24) * std::pow(k, -5.0L / 6) *
                  std::pow(d, -0.5L) * std::pow(gamma, 0.75L) * std::pow(m, 0.375L),
              tol);
    // (D1)
    CHECK_REL(jkr(lambda * nc, std::pow(lambda, 2.4) * k, d, m), jkr0, tol);
    // (D2)
    CHECK_REL(jkr(nc, lambda * k, d / lambda, lambda * m), jkr0, tol);
    // (D3): the fixed-Q invariance (I2) is not one at fixed damping.
    CHECK_REL(jkr(lambda * nc, std::pow(lambda, 3.0) * k, d, m), std::pow(lambda, -0.375) * jkr0,
              tol);
    // (D4)
    CHECK_REL(dmt(lambda * nc, std::pow(lambda, 1.75) * k, d, m), dmt0, tol);
    // (D5)
    CHECK_REL(dmt(nc, lambda * k, d * std::pow(lambda, -5.0 / 3), m), dmt0, tol);
    // (D6)
    CHECK_REL(dmt(nc, k, d, lambda * m), std::pow(lambda, 0.375) * dmt0, tol);
  }
}

TEST_CASE("effective_adhesion: a change of units scales it as a force", "[scaling]") {
  const real tol = 32 * oracle::eps<double>();
  oracle::random_source r(0x77aa);
  for (int i = 0; i < 100; ++i) {
    const double nc = static_cast<double>(r.log_uniform(1, 1e3L));
    const double k = static_cast<double>(r.log_uniform(1e3L, 1e7L));
    const double gamma = static_cast<double>(r.log_uniform(1e-1L, 1e2L));
    const double d = static_cast<double>(r.log_uniform(0.1L, 10));
    const double m = static_cast<double>(r.log_uniform(1e-2L, 1e2L));
    const double L = static_cast<double>(r.log_uniform(1e-3L, 1e3L));
    const double M = static_cast<double>(r.log_uniform(1e-3L, 1e3L));
    const double T = static_cast<double>(r.log_uniform(1e-3L, 1e3L));
    const double force = M * L / (T * T);
    // Hookean-JKR: k_n [M T^-2], γ_n [T^-1].
    CHECK_REL(effective_adhesion(jkr_hooke<double>(k * M / (T * T), nc * force, gamma / T), d * L,
                                 m * M),
              force * effective_adhesion(jkr_hooke<double>(k, nc, gamma), d, m), tol);
    // Hertzian-DMT: k_n [M L^{-1/2} T^-2], γ_n [T^-1 L^{-1/2}].
    CHECK_REL(effective_adhesion(dmt_hertz<double>(k * M / (std::sqrt(L) * T * T), nc * force,
                                                   gamma / (T * std::sqrt(L))),
                                 d * L, m * M),
              force * effective_adhesion(dmt_hertz<double>(k, nc, gamma), d, m), tol);
  }
}

// ---- cohesion and inertial numbers --------------------------------------------------------

TEST_CASE("cohesion_number and inertial_number: hand-computed values", "[scaling]") {
  // C = N_c/(P d²): 100 / (50 · 2²) = 0.5.
  CHECK_REL(cohesion_number(100.0, 50.0, 2.0), 0.5, 4 * eps);
  // C^eff = N_c^eff/(P d²) with N_c^eff = 0.5 (the first hand value above), P = 10, d = 1: 0.05.
  const double nc_eff = effective_adhesion(100.0, 1e6, 16.0, 1.0,
                                           adhesion_exponents<double>::hookean_jkr());
  CHECK_REL(cohesion_number(nc_eff, 10.0, 1.0), 0.05, 16 * eps);
  CHECK(cohesion_number(0.0, 10.0, 1.0) == 0.0);
  // I = γ̇ d / sqrt(P/ρ): 0.5 · 2 / sqrt(4/1) = 0.5.
  CHECK_REL(inertial_number(0.5, 2.0, 4.0, 1.0), 0.5, 4 * eps);
  // ρ = 6/π (a sphere of mass 1 and diameter 1), P = 10, γ̇ = 0.3: 0.3 / sqrt(10 π / 6).
  const double pi = 3.14159265358979323846;
  CHECK_REL(inertial_number(0.3, 1.0, 10.0, 6 / pi), 0.3 / std::sqrt(10 * pi / 6), 8 * eps);
  CHECK(inertial_number(0.0, 1.0, 10.0, 1.0) == 0.0);
}

TEST_CASE("cohesion_number and inertial_number are dimensionless", "[scaling]") {
  const real tol = 16 * oracle::eps<double>();
  oracle::random_source r(0xc1);
  for (int i = 0; i < 100; ++i) {
    const double nc = static_cast<double>(r.log_uniform(1e-2L, 1e3L));
    const double p = static_cast<double>(r.log_uniform(1e-2L, 1e3L));
    const double d = static_cast<double>(r.log_uniform(1e-2L, 1e2L));
    const double rate = static_cast<double>(r.log_uniform(1e-3L, 1e2L));
    const double rho = static_cast<double>(r.log_uniform(1e-2L, 1e3L));
    const double L = static_cast<double>(r.log_uniform(1e-3L, 1e3L));
    const double M = static_cast<double>(r.log_uniform(1e-3L, 1e3L));
    const double T = static_cast<double>(r.log_uniform(1e-3L, 1e3L));
    const double pressure_unit = M / (L * T * T);
    CHECK_REL(cohesion_number(nc * M * L / (T * T), p * pressure_unit, d * L),
              cohesion_number(nc, p, d), tol);
    CHECK_REL(inertial_number(rate / T, d * L, p * pressure_unit, rho * M / (L * L * L)),
              inertial_number(rate, d, p, rho), tol);
    // And both against the formula in long double.
    CHECK_REL(cohesion_number(nc, p, d),
              static_cast<real>(nc) / (static_cast<real>(p) * static_cast<real>(d) * static_cast<real>(d)),
              4 * eps);
    CHECK_REL(inertial_number(rate, d, p, rho),
              static_cast<real>(rate) * static_cast<real>(d) /
                  std::sqrt(static_cast<real>(p) / static_cast<real>(rho)),
              8 * eps);
  }
}

// ---- validation ---------------------------------------------------------------------------

TEST_CASE("scaling: invalid inputs are rejected, naming the field", "[scaling][validation]") {
  const auto e = adhesion_exponents<double>::hookean_jkr();
  const char* f = "effective_adhesion";
  for (const double bad : {-1.0, not_a_number, inf}) {
    expect_rejection([&] { return effective_adhesion(bad, 1e6, 10.0, 1.0, e); }, f, "adhesion");
    expect_rejection([&] { return effective_adhesion(1.0, 1e6, 10.0, bad, e); }, f, "diameter");
    expect_rejection([&] { return effective_adhesion(1.0, bad, 10.0, 1.0, e); }, f, "stiffness");
  }
  for (const double bad : {0.0, -1.0, not_a_number}) {
    expect_rejection([&] { return effective_adhesion(1.0, bad, 10.0, 1.0, e); }, f, "stiffness");
    expect_rejection([&] { return effective_adhesion(1.0, 1e6, bad, 1.0, e); }, f,
                     "quality_factor");
    expect_rejection([&] { return effective_adhesion(1.0, 1e6, 10.0, bad, e); }, f, "diameter");
  }
  // +inf is a valid quality factor (no damping), zero a valid adhesion.
  CHECK_NOTHROW(effective_adhesion(1.0, 1e6, inf, 1.0, e));
  CHECK_NOTHROW(effective_adhesion(0.0, 1e6, 10.0, 1.0, e));

  const jkr_hooke<double> jkr(1e6, 100.0, 10.0);
  const dmt_hertz<double> dmt(1e6, 100.0, 10.0);
  for (const double bad : {0.0, -1.0, not_a_number, inf}) {
    expect_rejection([&] { return effective_adhesion(jkr, 1.0, bad); }, f, "particle_mass");
    expect_rejection([&] { return effective_adhesion(dmt, 1.0, bad); }, f, "particle_mass");
    expect_rejection([&] { return effective_adhesion(jkr, bad, 1.0); }, f, "diameter");
    expect_rejection([&] { return effective_adhesion(dmt, bad, 1.0); }, f, "diameter");
  }

  const char* c = "cohesion_number";
  for (const double bad : {-1.0, not_a_number, inf})
    expect_rejection([&] { return cohesion_number(bad, 1.0, 1.0); }, c, "adhesion");
  for (const double bad : {0.0, -1.0, not_a_number, inf}) {
    expect_rejection([&] { return cohesion_number(1.0, bad, 1.0); }, c, "pressure");
    expect_rejection([&] { return cohesion_number(1.0, 1.0, bad); }, c, "diameter");
  }

  const char* in = "inertial_number";
  for (const double bad : {-1.0, not_a_number, inf})
    expect_rejection([&] { return inertial_number(bad, 1.0, 1.0, 1.0); }, in, "shear_rate");
  for (const double bad : {0.0, -1.0, not_a_number, inf}) {
    expect_rejection([&] { return inertial_number(1.0, bad, 1.0, 1.0); }, in, "diameter");
    expect_rejection([&] { return inertial_number(1.0, 1.0, bad, 1.0); }, in, "pressure");
    expect_rejection([&] { return inertial_number(1.0, 1.0, 1.0, bad); }, in, "density");
  }
}
