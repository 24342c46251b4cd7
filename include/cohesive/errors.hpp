// cohesive/errors.hpp: how the library reports a wrong parameter.
//
// Parameters are checked once, when a law is built, never inside a kernel. Two ways:
//   - the constructors throw `cohesive::invalid_parameter` (a std::invalid_argument) whose
//     message names the law, the field, the value and the rule broken;
//   - `Law::check(const params&)` is noexcept and returns a `parameter_check`, for builds
//     with exceptions off: an empty check (`ok()`) means the parameters are valid.
#pragma once

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <initializer_list>
#include <string>

namespace cohesive {

/// The outcome of validating one parameter set: empty when valid, else the first violation.
struct parameter_check {
  const char* law = nullptr;    ///< the law or function that checked, e.g. "jkr_hooke"
  const char* field = nullptr;  ///< the parameter's field name, nullptr when all is valid
  long double value = 0;        ///< the offending value
  const char* rule = nullptr;   ///< the rule it breaks, in words

  constexpr bool ok() const noexcept { return field == nullptr; }
  constexpr explicit operator bool() const noexcept { return ok(); }

  /// "jkr_hooke: stiffness = -1 is invalid: must be positive and finite"
  std::string message() const {
    if (ok()) return std::string(law ? law : "cohesive") + ": parameters are valid";
    char number[64];
    std::snprintf(number, sizeof number, "%.17Lg", value);
    return std::string(law ? law : "cohesive") + ": " + field + " = " + number +
           " is invalid: " + (rule ? rule : "rejected");
  }
};

/// Thrown by constructors and analysis functions given a parameter outside its domain.
class invalid_parameter : public std::invalid_argument {
 public:
  explicit invalid_parameter(const parameter_check& c)
      : std::invalid_argument(c.message()), field_(c.field), value_(c.value), rule_(c.rule) {}

  const char* field() const noexcept { return field_; }  ///< the parameter's name
  long double value() const noexcept { return value_; }  ///< the value that was rejected
  const char* rule() const noexcept { return rule_; }    ///< the rule, in words

 private:
  const char* field_;
  long double value_;
  const char* rule_;
};

namespace detail {

/// Throws when `c` holds a violation.
inline void throw_if_invalid(const parameter_check& c) {
  if (!c.ok()) throw invalid_parameter(c);
}

/// Small validation vocabulary: each returns an empty check or the violation.
template <class Scalar>
parameter_check require_positive_finite(const char* law, const char* field, Scalar v) noexcept {
  if (std::isfinite(v) && v > Scalar(0)) return {};
  return {law, field, static_cast<long double>(v), "must be positive and finite"};
}

template <class Scalar>
parameter_check require_nonnegative_finite(const char* law, const char* field, Scalar v) noexcept {
  if (std::isfinite(v) && v >= Scalar(0)) return {};
  return {law, field, static_cast<long double>(v), "must be zero or positive, and finite"};
}

/// Positive, +∞ allowed (a quality factor of +∞ means no damping); NaN rejected.
template <class Scalar>
parameter_check require_positive(const char* law, const char* field, Scalar v) noexcept {
  if (v > Scalar(0)) return {};
  return {law, field, static_cast<long double>(v), "must be positive (+inf allowed)"};
}

/// An empty check when `ok`, else the violation. (A function rather than a conditional
/// expression of two parameter_check prvalues, which crashes nvcc 13's front end.)
template <class Scalar>
parameter_check require(bool ok, const char* law, const char* field, Scalar v,
                        const char* rule) noexcept {
  if (ok) return {};
  return {law, field, static_cast<long double>(v), rule};
}

/// A factory's derived parameter (`derived`, computed from the caller's `field` = `v`) must be
/// finite: otherwise the violation names the argument the caller passed, not the derived one.
template <class Scalar>
parameter_check require_derived_finite(const char* law, const char* field, Scalar v,
                                       Scalar derived, const char* rule) noexcept {
  if (std::isfinite(derived)) return {};
  return {law, field, static_cast<long double>(v), rule};
}

/// First violation of a list of checks, or an empty check.
inline parameter_check first_violation(std::initializer_list<parameter_check> checks) noexcept {
  for (const parameter_check& c : checks)
    if (!c.ok()) return c;
  return {};
}

}  // namespace detail
}  // namespace cohesive
