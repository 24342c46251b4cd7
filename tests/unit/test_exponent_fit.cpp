// Unit tests of cohesive/exponent_fit.hpp (SI 4, Fig. S3; SI 6; docs/analysis.md): power-law
// fits on logarithms, and the combined-R² map over the exponents (a, b) of N_c^eff.
//
// Synthetic flow records are made here: N_c, k_n, Q, d drawn log-uniformly with a fixed seed,
// x = N_c (N_c/(k_n d^c))^a Q^{−b} computed here in long double by logarithms (not by
// scaling.hpp), and two observables y_i = A_i x^{p_i} exp(σ g_i) with g_i standard normal. The fit
// must find the (a, b) used, on the grid and (on a fine grid) within a few standard errors. The
// map's entries are checked against a least-squares line fitted here in long double
// (flow_support::line_fit, two-pass formulas).
//
// Ranges: N_c 10–1000, k_n 1e4–1e7, Q 2–50, d 0.5–2. They are wider than the paper's (SI Fig. S5:
// N_c 25–100, k_n 1e6–1e7, Q 9.5–22) so that the three logarithms vary independently by O(1) and
// the optimum is resolved against the noise: with n records and noise σ on ln y, the standard
// error of a or b is about σ / (p sqrt(n) std(ln ·)) ≈ 0.03 / (0.6 · 10 · 0.9) ≈ 0.006 for the
// worst-determined one (b, through ln Q), so a fine grid of step 0.025 must put the maximum within
// 0.045 (5 standard errors plus half a step) of the truth.
#include <catch2/catch.hpp>
#include <cohesive/exponent_fit.hpp>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "flow_support.hpp"
#include "oracles.hpp"
#include "test_helpers.hpp"

using cohesive::exponent_map;
using cohesive::fit_adhesion_exponents;
using cohesive::fit_power_law;
using cohesive::flow_record;
using flow_support::expect_rejection;
using oracle::real;

namespace {

struct truth {
  double a, b, c;      // exponents of N_c^eff and the length power
  double p1, p2;       // exponents of the two observables against N_c^eff
  double noise;        // σ of the multiplicative log-normal noise
};

real physics_effective_adhesion(real nc, real k, real q, real d, real a, real b, real c) {
  return std::exp((1 + a) * std::log(nc) - a * std::log(k) - a * c * std::log(d) - b * std::log(q));
}

std::vector<flow_record<double>> synthetic_records(const truth& t, std::uint64_t seed, int count) {
  oracle::random_source r(seed);
  std::vector<flow_record<double>> records;
  for (int i = 0; i < count; ++i) {
    flow_record<double> f{};
    f.adhesion = static_cast<double>(r.log_uniform(10, 1000));
    f.stiffness = static_cast<double>(r.log_uniform(1e4L, 1e7L));
    f.quality_factor = static_cast<double>(r.log_uniform(2, 50));
    f.diameter = static_cast<double>(r.log_uniform(0.5L, 2));
    const real x = physics_effective_adhesion(
        static_cast<real>(f.adhesion), static_cast<real>(f.stiffness),
        static_cast<real>(f.quality_factor), static_cast<real>(f.diameter), static_cast<real>(t.a),
        static_cast<real>(t.b), static_cast<real>(t.c));
    // v^s-like (decreasing with the adhesion) and h_c-like (increasing) observables.
    f.observable_1 =
        static_cast<double>(3 * std::pow(x, static_cast<real>(t.p1)) * std::exp(static_cast<real>(t.noise) * flow_support::gaussian(r)));
    f.observable_2 =
        static_cast<double>(0.2L * std::pow(x, static_cast<real>(t.p2)) * std::exp(static_cast<real>(t.noise) * flow_support::gaussian(r)));
    records.push_back(f);
  }
  return records;
}

/// k/12 for k = 0 … 12: holds 1/4, 1/3, 1/2, 2/3, 3/4 exactly as the divisions 3/12 ... give them.
std::vector<double> twelfths() {
  std::vector<double> v;
  for (int k = 0; k <= 12; ++k) v.push_back(k / 12.0);
  return v;
}

std::size_t index_of(const std::vector<double>& v, double x) {
  for (std::size_t i = 0; i < v.size(); ++i)
    if (v[i] == x) return i;
  return v.size();
}

/// The combined R² for (a, b), computed here: two line fits of ln y on ln x in long double.
real independent_combined_r2(const std::vector<flow_record<double>>& records, real a, real b, real c) {
  std::vector<real> lx, ly1, ly2;
  for (const auto& f : records) {
    lx.push_back(std::log(physics_effective_adhesion(
        static_cast<real>(f.adhesion), static_cast<real>(f.stiffness),
        static_cast<real>(f.quality_factor), static_cast<real>(f.diameter), a, b, c)));
    ly1.push_back(std::log(static_cast<real>(f.observable_1)));
    ly2.push_back(std::log(static_cast<real>(f.observable_2)));
  }
  return flow_support::line_fit(lx, ly1).r2 + flow_support::line_fit(lx, ly2).r2;
}

}  // namespace

// ---- fit_power_law ---------------------------------------------------------------------------

TEST_CASE("fit_power_law: exact on noiseless data", "[exponent_fit]") {
  oracle::random_source r(0xf17);
  for (int trial = 0; trial < 50; ++trial) {
    const double prefactor = static_cast<double>(r.log_uniform(1e-3L, 1e3L));
    const double exponent = static_cast<double>(r.uniform(-3, 3));
    std::vector<double> x, y;
    const int n = 3 + static_cast<int>(r.index(40));
    for (int k = 0; k < n; ++k) {
      x.push_back(static_cast<double>(r.log_uniform(1e-4L, 1e4L)));
      y.push_back(static_cast<double>(static_cast<real>(prefactor) *
                                      std::pow(static_cast<real>(x.back()), static_cast<real>(exponent))));
    }
    const auto fit = fit_power_law(x, y);
    COHESIVE_INFO_VALUE("prefactor", prefactor);
    COHESIVE_INFO_VALUE("exponent", exponent);
    // y is rounded to double (ε/2 on ln y), ln x spans up to 18: the line is determined to a few ε
    // times the spread of |ln y| ≲ 35.
    COHESIVE_CHECK_NEAR(fit.exponent, exponent, 1e-13);
    COHESIVE_CHECK_NEAR(fit.prefactor, prefactor, 1e-12 * prefactor);
    COHESIVE_CHECK_NEAR(fit.r2, 1.0, 1e-13);
  }
}

TEST_CASE("fit_power_law: a hand-computed fit", "[exponent_fit]") {
  // ln x = (0, 1, 2), ln y = (0, 1, 3): means 1 and 4/3; S_xx = 1 + 0 + 1 = 2,
  // S_xy = (−1)(−4/3) + 0 + (1)(5/3) = 3: slope 3/2, intercept 4/3 − 3/2 = −1/6;
  // residuals (1/6, −1/3, 1/6): SS_res = 1/6; SS_tot = 16/9 + 1/9 + 25/9 = 14/3;
  // R² = 1 − (1/6)/(14/3) = 27/28.
  const double e = std::exp(1.0);
  const auto fit = fit_power_law(std::vector<double>{1, e, e * e}, std::vector<double>{1, e, e * e * e});
  COHESIVE_CHECK_NEAR(fit.exponent, 1.5, 1e-15);
  COHESIVE_CHECK_NEAR(fit.prefactor, std::exp(-1.0L / 6), 1e-15);
  COHESIVE_CHECK_NEAR(fit.r2, 27.0L / 28, 1e-15);
  // Scaling y rescales the prefactor only.
  const auto scaled =
      fit_power_law(std::vector<double>{1, e, e * e}, std::vector<double>{7, 7 * e, 7 * e * e * e});
  COHESIVE_CHECK_NEAR(scaled.exponent, 1.5, 1e-14);
  COHESIVE_CHECK_NEAR(scaled.prefactor, 7 * std::exp(-1.0L / 6), 1e-14);
  COHESIVE_CHECK_NEAR(scaled.r2, 27.0L / 28, 1e-14);
  // Constant y: a flat, perfect fit.
  const auto flat = fit_power_law(std::vector<double>{1, 2, 3}, std::vector<double>{5, 5, 5});
  COHESIVE_CHECK_NEAR(flat.exponent, 0.0, 1e-15);
  COHESIVE_CHECK_NEAR(flat.prefactor, 5.0, 1e-14);
  CHECK(flat.r2 == 1.0);
}

TEST_CASE("fit_power_law: noisy data against a least-squares line computed here",
          "[exponent_fit]") {
  oracle::random_source r(0xabc);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<double> x, y;
    std::vector<real> lx, ly;
    for (int k = 0; k < 30; ++k) {
      x.push_back(static_cast<double>(r.log_uniform(0.1L, 100)));
      y.push_back(static_cast<double>(2 * std::pow(static_cast<real>(x.back()), -0.7L) *
                                      std::exp(0.1L * flow_support::gaussian(r))));
      lx.push_back(std::log(static_cast<real>(x.back())));
      ly.push_back(std::log(static_cast<real>(y.back())));
    }
    const auto fit = fit_power_law(x, y);
    const auto line = flow_support::line_fit(lx, ly);
    COHESIVE_CHECK_NEAR(fit.exponent, line.slope, 1e-13);
    COHESIVE_CHECK_NEAR(std::log(fit.prefactor), line.intercept, 1e-13);
    COHESIVE_CHECK_NEAR(fit.r2, line.r2, 1e-13);
    CHECK(fit.r2 < 1.0);
  }
}

// ---- fit_adhesion_exponents ------------------------------------------------------------------

TEST_CASE("fit_adhesion_exponents recovers the exponents of synthetic data", "[exponent_fit]") {
  const truth t = GENERATE(truth{0.5, 0.25, 1, -0.8, 0.6, 0.03},        // the paper's Hookean-JKR
                           truth{1.0 / 3, 0.75, 1.5, -0.8, 0.6, 0.03},  // the paper's Hertzian-DMT
                           truth{0.25, 0.5, 1, 1.2, -0.5, 0.03},
                           truth{2.0 / 3, 1.0 / 12, 1.5, -0.6, 1.0, 0.03},
                           truth{5.0 / 12, 11.0 / 12, 1, 0.7, 0.4, 0.05});
  INFO("truth a = " << t.a << ", b = " << t.b << ", c = " << t.c);
  const auto records = synthetic_records(t, 0x5e3d + static_cast<std::uint64_t>(1000 * t.a + 100 * t.b), 100);
  const std::vector<double> grid = twelfths();
  const exponent_map<double> m = fit_adhesion_exponents(records, grid, grid, t.c);

  REQUIRE(m.combined_r2.rows() == 13);
  REQUIRE(m.combined_r2.cols() == 13);
  CHECK(m.a_values == grid);
  CHECK(m.b_values == grid);
  // The maximum is at the truth ...
  CHECK(m.best_a == t.a);
  CHECK(m.best_b == t.b);
  const std::size_t ia = index_of(grid, t.a), ib = index_of(grid, t.b);
  REQUIRE(ia < grid.size());
  REQUIRE(ib < grid.size());
  const auto ra = static_cast<Eigen::Index>(ia), rb = static_cast<Eigen::Index>(ib);
  CHECK(m.best_r2 == m.combined_r2(ra, rb));
  CHECK(m.best_r2 == m.combined_r2.maxCoeff());
  // ... strictly above every other entry of the map,
  for (Eigen::Index i = 0; i < m.combined_r2.rows(); ++i)
    for (Eigen::Index j = 0; j < m.combined_r2.cols(); ++j)
      if (i != ra || j != rb) {
        INFO("a = " << grid[static_cast<std::size_t>(i)] << ", b = " << grid[static_cast<std::size_t>(j)]);
        CHECK(m.combined_r2(i, j) < m.best_r2);
      }
  // ... and close to 2 (two fits, each leaving only the noise: 1 − R² ≈ σ² / var(ln y)).
  CHECK(m.best_r2 > 1.9);
  CHECK(m.best_r2 <= 2.0);
  // Every entry equals the combined R² computed here.
  for (Eigen::Index i = 0; i < m.combined_r2.rows(); ++i)
    for (Eigen::Index j = 0; j < m.combined_r2.cols(); ++j) {
      INFO("a = " << grid[static_cast<std::size_t>(i)] << ", b = " << grid[static_cast<std::size_t>(j)]);
      COHESIVE_CHECK_NEAR(m.combined_r2(i, j),
                          independent_combined_r2(records, static_cast<real>(grid[static_cast<std::size_t>(i)]),
                                                  static_cast<real>(grid[static_cast<std::size_t>(j)]),
                                                  static_cast<real>(t.c)),
                          1e-11);
    }
}

TEST_CASE("fit_adhesion_exponents: on a fine grid the maximum lies within a few standard "
          "errors of the truth", "[exponent_fit]") {
  const truth t = GENERATE(truth{0.5, 0.25, 1, -0.8, 0.6, 0.03},
                           truth{1.0 / 3, 0.75, 1.5, -0.8, 0.6, 0.03},
                           truth{0.62, 0.37, 1.5, 0.9, -0.6, 0.03});
  INFO("truth a = " << t.a << ", b = " << t.b << ", c = " << t.c);
  const auto records = synthetic_records(t, 0xf19e, 100);
  std::vector<double> grid;
  for (int k = 0; k <= 40; ++k) grid.push_back(k / 40.0);  // step 0.025
  const auto m = fit_adhesion_exponents(records, grid, grid, t.c);
  // 5 standard errors (0.006) + half a step (0.0125). (Over 20 seeds on a grid of step 0.01 the
  // largest error seen was 0.02.)
  CHECK(std::fabs(m.best_a - t.a) <= 0.045);
  CHECK(std::fabs(m.best_b - t.b) <= 0.045);
}

TEST_CASE("fit_adhesion_exponents: the length power matters when d varies", "[exponent_fit]") {
  // Data made with c = 3/2 (Hertzian k_n): fitted with c = 3/2 the maximum is at the truth; with
  // c = 1 the best combined R² is lower, since N_c/(k_n d) misses a factor d^{−a/2} that varies
  // by a factor 4^{1/6} over the records.
  const truth t{1.0 / 3, 0.75, 1.5, -0.8, 0.6, 0.02};
  const auto records = synthetic_records(t, 0x1e9, 100);
  const std::vector<double> grid = twelfths();
  const auto right = fit_adhesion_exponents(records, grid, grid, 1.5);
  const auto wrong = fit_adhesion_exponents(records, grid, grid, 1.0);
  CHECK(right.best_a == t.a);
  CHECK(right.best_b == t.b);
  CHECK(wrong.best_r2 < right.best_r2);
  // And the default length power is 1 (the Hookean k_n).
  const auto defaulted = fit_adhesion_exponents(records, grid, grid);
  CHECK(defaulted.combined_r2 == wrong.combined_r2);
  // With a single diameter the length power only shifts the prefactor: the maps agree.
  auto same_d = records;
  for (auto& f : same_d) f.diameter = 1.7;
  const auto m1 = fit_adhesion_exponents(same_d, grid, grid, 1.0);
  const auto m15 = fit_adhesion_exponents(same_d, grid, grid, 1.5);
  CHECK(m1.best_a == m15.best_a);
  CHECK(m1.best_b == m15.best_b);
  for (Eigen::Index i = 0; i < m1.combined_r2.rows(); ++i)
    for (Eigen::Index j = 0; j < m1.combined_r2.cols(); ++j)
      COHESIVE_CHECK_NEAR(m1.combined_r2(i, j), m15.combined_r2(i, j), 1e-12);
}

TEST_CASE("fit_adhesion_exponents: a single point grid, and an exact tie keeps the first", "[exponent_fit]") {
  const truth t{0.5, 0.25, 1, -0.8, 0.6, 0.03};
  const auto records = synthetic_records(t, 0x77, 20);
  const auto m = fit_adhesion_exponents(records, std::vector<double>{0.3}, std::vector<double>{0.9});
  CHECK(m.best_a == 0.3);
  CHECK(m.best_b == 0.9);
  CHECK(m.combined_r2.size() == 1);
  COHESIVE_CHECK_NEAR(m.best_r2, independent_combined_r2(records, 0.3L, 0.9L, 1), 1e-11);
  // An exact tie: with Q = 1 in every record, Q^{-b} = 1 for every b and the map is the same,
  // to the bit, along b; the first b listed wins.
  auto flat_q = records;
  for (auto& f : flat_q) f.quality_factor = 1;
  const std::vector<double> bs{0.7, 0.1, 0.4};
  const auto tied = fit_adhesion_exponents(flat_q, std::vector<double>{0.5}, bs);
  CHECK(tied.combined_r2(0, 0) == tied.combined_r2(0, 1));
  CHECK(tied.combined_r2(0, 0) == tied.combined_r2(0, 2));
  CHECK(tied.best_b == 0.7);
  CHECK(tied.best_a == 0.5);
}

// ---- validation ------------------------------------------------------------------------------

TEST_CASE("exponent_fit: invalid inputs are rejected, naming the field",
          "[exponent_fit][validation]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const char* f = "fit_power_law";
  expect_rejection([] { return fit_power_law(std::vector<double>{1, 2, 3}, std::vector<double>{1, 2}); },
                   f, "size");
  expect_rejection([] { return fit_power_law(std::vector<double>{1, 2}, std::vector<double>{1, 2}); },
                   f, "size");
  expect_rejection([] { return fit_power_law(std::vector<double>{}, std::vector<double>{}); }, f,
                   "size");
  for (const double bad : {0.0, -1.0, nan, inf}) {
    expect_rejection([&] { return fit_power_law(std::vector<double>{1, bad, 3}, std::vector<double>{1, 2, 3}); },
                     f, "x");
    expect_rejection([&] { return fit_power_law(std::vector<double>{1, 2, 3}, std::vector<double>{1, 2, bad}); },
                     f, "y");
  }

  const truth t{0.5, 0.25, 1, -0.8, 0.6, 0.03};
  const auto records = synthetic_records(t, 0x99, 10);
  const std::vector<double> grid{0.0, 0.5, 1.0};
  const char* g = "fit_adhesion_exponents";
  expect_rejection(
      [&] { return fit_adhesion_exponents(std::vector<flow_record<double>>(records.begin(), records.begin() + 2), grid, grid); },
      g, "records");
  expect_rejection([&] { return fit_adhesion_exponents(records, std::vector<double>{}, grid); }, g,
                   "grid");
  expect_rejection([&] { return fit_adhesion_exponents(records, grid, std::vector<double>{}); }, g,
                   "grid");
  // A bad record is reported by the function that meets it: effective_adhesion for the contact
  // parameters, fit_power_law for the observables (as y) and for a zero N_c^eff (as x).
  auto bad = records;
  bad[3].stiffness = -1;
  expect_rejection([&] { return fit_adhesion_exponents(bad, grid, grid); }, "effective_adhesion",
                   "stiffness");
  bad = records;
  bad[4].quality_factor = 0;
  expect_rejection([&] { return fit_adhesion_exponents(bad, grid, grid); }, "effective_adhesion",
                   "quality_factor");
  bad = records;
  bad[5].observable_2 = 0;
  expect_rejection([&] { return fit_adhesion_exponents(bad, grid, grid); }, f, "y");
  bad = records;
  bad[6].adhesion = 0;
  expect_rejection([&] { return fit_adhesion_exponents(bad, grid, grid); }, f, "x");
}

TEST_CASE("exponent_fit in float", "[exponent_fit]") {
  // Single precision: ln y carries ε_float/2, so the line is determined to ~1e-6 here.
  std::vector<float> x, y;
  for (int k = 0; k < 10; ++k) {
    x.push_back(std::exp2(static_cast<float>(k)));              // 1 … 512
    y.push_back(0.5f * std::pow(x.back(), -0.75f));              // 0.5 x^{−3/4}
  }
  const auto fit = fit_power_law(x, y);
  COHESIVE_CHECK_NEAR(fit.exponent, -0.75, 1e-5);
  COHESIVE_CHECK_NEAR(fit.prefactor, 0.5, 1e-5);
  COHESIVE_CHECK_NEAR(fit.r2, 1.0, 1e-5);
  // The map in float: records of the paper's Hookean-JKR form, exact data (no noise).
  std::vector<flow_record<float>> records;
  oracle::random_source r(0xf10a7);
  for (int i = 0; i < 30; ++i) {
    flow_record<float> f{};
    f.adhesion = static_cast<float>(r.log_uniform(10, 1000));
    f.stiffness = static_cast<float>(r.log_uniform(1e4L, 1e7L));
    f.quality_factor = static_cast<float>(r.log_uniform(2, 50));
    f.diameter = 1.0f;
    const real xe = physics_effective_adhesion(static_cast<real>(f.adhesion), static_cast<real>(f.stiffness),
                                               static_cast<real>(f.quality_factor), 1, 0.5L, 0.25L, 1);
    f.observable_1 = static_cast<float>(std::pow(xe, -0.8L));
    f.observable_2 = static_cast<float>(std::pow(xe, 0.6L));
    records.push_back(f);
  }
  std::vector<float> grid;
  for (int k = 0; k <= 12; ++k) grid.push_back(static_cast<float>(k) / 12.0f);
  const auto m = fit_adhesion_exponents(records, grid, grid, 1.0f);
  CHECK(m.best_a == 0.5f);
  CHECK(m.best_b == 0.25f);
  COHESIVE_CHECK_NEAR(m.best_r2, 2.0, 1e-4);
}
