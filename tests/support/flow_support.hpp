// tests/support/flow_support.hpp: helpers for the flow-level tests (test_scaling, test_rheology,
// test_coarse_graining, test_exponent_fit).
//
// Everything here is written for the tests and shares no code with include/cohesive:
//   - flow_support::gaussian: standard normal deviates (Box-Muller) from oracle::random_source,
//     so that the sequence is fixed by the seed on every standard library;
//   - flow_support::line_fit: ordinary least squares of a straight line in long double, by the
//     two-pass textbook formulas (means, then centred sums), with R² = 1 − SS_res/SS_tot;
//   - flow_support::expect_rejection: runs a callable that must throw cohesive::invalid_parameter
//     and checks that the exception names the function and the field.
#pragma once

#include <catch2/catch.hpp>

#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include <cohesive/errors.hpp>

#include "oracles.hpp"

namespace flow_support {

using real = long double;

/// One standard normal deviate (Box-Muller, the cosine branch only: one deviate per call keeps
/// the sequence a simple function of the seed).
inline real gaussian(oracle::random_source& r) {
  const real u1 = r.uniform();  // in (0, 1): the logarithm is finite
  const real u2 = r.uniform();
  const real two_pi = 6.283185307179586476925286766559005768L;
  return std::sqrt(-2 * std::log(u1)) * std::cos(two_pi * u2);
}

/// y = intercept + slope x by least squares, with the coefficient of determination.
struct line {
  real intercept;
  real slope;
  real r2;
};

inline line line_fit(const std::vector<real>& x, const std::vector<real>& y) {
  const auto n = static_cast<real>(x.size());
  real mx = 0, my = 0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    mx += x[k];
    my += y[k];
  }
  mx /= n;
  my /= n;
  real sxx = 0, sxy = 0, syy = 0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    sxx += (x[k] - mx) * (x[k] - mx);
    sxy += (x[k] - mx) * (y[k] - my);
    syy += (y[k] - my) * (y[k] - my);
  }
  line l;
  l.slope = sxy / sxx;
  l.intercept = my - l.slope * mx;
  real ss_res = 0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    const real e = y[k] - (l.intercept + l.slope * x[k]);
    ss_res += e * e;
  }
  l.r2 = syy > 0 ? 1 - ss_res / syy : 1;
  return l;
}

/// `call()` must throw cohesive::invalid_parameter whose field() is `field` and whose message
/// starts with "`function`: `field` =".
template <class Call>
void expect_rejection(Call call, const char* function, const char* field) {
  INFO(std::string("expected ") + function + " to reject " + field);
  bool thrown = false;
  try {
    call();
  } catch (const cohesive::invalid_parameter& e) {
    thrown = true;
    INFO(std::string("message: ") + e.what());
    REQUIRE(e.field() != nullptr);
    CHECK(std::string(e.field()) == field);
    CHECK(std::string(e.what()).rfind(std::string(function) + ": " + field + " =", 0) == 0);
  }
  CHECK(thrown);
}

}  // namespace flow_support
