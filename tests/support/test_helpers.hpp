// tests/support/test_helpers.hpp: Catch2 glue shared by the unit tests.
//
// COHESIVE_CHECK_NEAR(actual, expected, tolerance) checks |actual − expected| <= tolerance in
// long double and, on failure, prints all three with 21 significant digits (Catch's default
// formatting of floating-point values hides the last digits that these tests are about).
#pragma once

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <string>
#include <type_traits>

#include "oracles.hpp"

namespace test_support {

inline std::string describe_near(long double actual, long double expected, long double tolerance) {
  char text[256];
  std::snprintf(text, sizeof text, "actual %.21Lg, expected %.21Lg, |diff| %.3Lg > tolerance %.3Lg",
                actual, expected, std::fabs(actual - expected), tolerance);
  return text;
}

inline std::string describe(const char* name, long double value) {
  char text[128];
  std::snprintf(text, sizeof text, "%s = %.21Lg", name, value);
  return text;
}

template <class T>
const char* type_name() {
  if (std::is_same<T, float>::value) return "float";
  if (std::is_same<T, double>::value) return "double";
  return "long double";
}

}  // namespace test_support

#define COHESIVE_CHECK_NEAR(actual, expected, tolerance)                                     \
  do {                                                                                       \
    const long double cohesive_a_ = static_cast<long double>(actual);                        \
    const long double cohesive_e_ = static_cast<long double>(expected);                      \
    const long double cohesive_t_ = static_cast<long double>(tolerance);                     \
    INFO(#actual " vs " #expected ": " +                                                     \
         test_support::describe_near(cohesive_a_, cohesive_e_, cohesive_t_));                \
    CHECK(std::fabs(cohesive_a_ - cohesive_e_) <= cohesive_t_);                              \
  } while (false)

/// INFO of a named long double with full precision.
#define COHESIVE_INFO_VALUE(name, value) \
  INFO(test_support::describe(name, static_cast<long double>(value)))
