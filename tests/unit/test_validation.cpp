// Parameter validation (docs/concepts.md; docs/conventions.md, "Errors"; errors.hpp): every
// parameter is rejected when zero, negative, NaN or infinite where the physics forbids it, by
// both constructors (the `params` aggregate and the field-order one), by the noexcept `check()`,
// by the named factories (from_quality_factor, from_material, from_surface_energy) and by the
// material helpers, always
// with cohesive::invalid_parameter (a std::invalid_argument) whose message names the law, the
// field, the value and the rule, and whose field() names the field.
#include <catch2/catch.hpp>
#include <cohesive/dmt_hertz.hpp>
#include <cohesive/dmt_hooke_hysteretic.hpp>
#include <cohesive/errors.hpp>
#include <cohesive/jkr_hooke.hpp>
#include <cohesive/material.hpp>

#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "test_helpers.hpp"

using cohesive::invalid_parameter;

namespace {

template <class T>
std::vector<T> not_positive_finite() {
  using L = std::numeric_limits<T>;
  return {T(0), -T(0), T(-1), -L::denorm_min(), -L::max(), -L::infinity(), L::infinity(),
          L::quiet_NaN()};
}
template <class T>
std::vector<T> not_nonnegative_finite() {
  using L = std::numeric_limits<T>;
  return {T(-1), -L::denorm_min(), -L::max(), -L::infinity(), L::infinity(), L::quiet_NaN()};
}
template <class T>
std::vector<T> positive_finite_extremes() {
  using L = std::numeric_limits<T>;
  return {L::denorm_min(), L::min(), T(1), L::max()};
}

/// `make()` must throw invalid_parameter naming `law` and `field`, with `value`.
template <class T, class Make>
void expect_rejected(const Make& make, const char* law, const char* field, T value) {
  INFO("law " << law << ", field " << field << ", value " << static_cast<long double>(value));
  bool thrown = false;
  try {
    make();
  } catch (const invalid_parameter& e) {
    thrown = true;
    const std::string what = e.what();
    INFO("what(): " << what);
    REQUIRE(e.field() != nullptr);
    CHECK(std::strcmp(e.field(), field) == 0);
    CHECK(what.find(field) != std::string::npos);
    CHECK(what.find(law) != std::string::npos);
    CHECK(what.find("invalid") != std::string::npos);
    REQUIRE(e.rule() != nullptr);
    CHECK(std::strlen(e.rule()) > 0);
    CHECK(what.find(e.rule()) != std::string::npos);
    if (std::isnan(value))
      CHECK(std::isnan(e.value()));
    else
      CHECK(e.value() == static_cast<long double>(value));
  }
  CHECK(thrown);
  // The exception is a std::invalid_argument for callers that do not know the library's type.
  CHECK_THROWS_AS(make(), std::invalid_argument);
}

template <class Check>
void expect_check_fails(const Check& c, const char* field) {
  INFO("check(): " << c.message());
  CHECK_FALSE(c.ok());
  CHECK_FALSE(static_cast<bool>(c));
  REQUIRE(c.field != nullptr);
  CHECK(std::strcmp(c.field, field) == 0);
}

}  // namespace

TEMPLATE_TEST_CASE("validation: jkr_hooke", "[validation]", float, double, long double) {
  using T = TestType;
  using law = cohesive::jkr_hooke<T>;
  using P = typename law::params;
  static_assert(noexcept(law::check(P{})), "check() never throws");
  const P good{T(2), T(1), T(0.5)};
  CHECK(law::check(good).ok());
  CHECK(std::string(law::check(good).message()).find("valid") != std::string::npos);
  CHECK_NOTHROW(law(good));
  // Allowed edges: no adhesion, no damping, −0, the extremes of the finite range.
  CHECK_NOTHROW(law(T(2), T(0), T(0)));
  CHECK_NOTHROW(law(T(2), -T(0), -T(0)));
  for (const T v : positive_finite_extremes<T>()) {
    CHECK_NOTHROW(law(v, v, v));
    CHECK(law::check(P{v, v, v}).ok());
  }
  for (const T bad : not_positive_finite<T>()) {
    P p = good;
    p.stiffness = bad;
    expect_check_fails(law::check(p), "stiffness");
    expect_rejected([&] { law l(p); (void)l; }, "jkr_hooke", "stiffness", bad);
    expect_rejected([&] { law l(bad, T(1), T(0.5)); (void)l; }, "jkr_hooke", "stiffness", bad);
  }
  for (const T bad : not_nonnegative_finite<T>()) {
    P p = good;
    p.adhesion = bad;
    expect_check_fails(law::check(p), "adhesion");
    expect_rejected([&] { law l(p); (void)l; }, "jkr_hooke", "adhesion", bad);
    expect_rejected([&] { law l(T(2), bad, T(0.5)); (void)l; }, "jkr_hooke", "adhesion", bad);
    p = good;
    p.damping = bad;
    expect_check_fails(law::check(p), "damping");
    expect_rejected([&] { law l(p); (void)l; }, "jkr_hooke", "damping", bad);
    expect_rejected([&] { law l(T(2), T(1), bad); (void)l; }, "jkr_hooke", "damping", bad);
  }
  // The first violation in the contract's field order is the one reported.
  expect_check_fails(law::check(P{T(-1), T(-1), T(-1)}), "stiffness");
  expect_check_fails(law::check(P{T(1), T(-1), T(-1)}), "adhesion");
}

TEMPLATE_TEST_CASE("validation: dmt_hertz", "[validation]", float, double, long double) {
  using T = TestType;
  using law = cohesive::dmt_hertz<T>;
  using P = typename law::params;
  static_assert(noexcept(law::check(P{})), "check() never throws");
  const P good{T(2), T(1), T(0.5)};
  CHECK(law::check(good).ok());
  CHECK_NOTHROW(law(good));
  CHECK_NOTHROW(law(T(2), T(0), T(0)));
  for (const T v : positive_finite_extremes<T>()) CHECK(law::check(P{v, v, v}).ok());
  for (const T bad : not_positive_finite<T>()) {
    P p = good;
    p.stiffness = bad;
    expect_check_fails(law::check(p), "stiffness");
    expect_rejected([&] { law l(p); (void)l; }, "dmt_hertz", "stiffness", bad);
    expect_rejected([&] { law l(bad, T(1)); (void)l; }, "dmt_hertz", "stiffness", bad);
  }
  for (const T bad : not_nonnegative_finite<T>()) {
    P p = good;
    p.adhesion = bad;
    expect_check_fails(law::check(p), "adhesion");
    expect_rejected([&] { law l(p); (void)l; }, "dmt_hertz", "adhesion", bad);
    expect_rejected([&] { law l(T(2), bad); (void)l; }, "dmt_hertz", "adhesion", bad);
    p = good;
    p.damping = bad;
    expect_check_fails(law::check(p), "damping");
    expect_rejected([&] { law l(p); (void)l; }, "dmt_hertz", "damping", bad);
    expect_rejected([&] { law l(T(2), T(1), bad); (void)l; }, "dmt_hertz", "damping", bad);
  }
}

TEMPLATE_TEST_CASE("validation: dmt_hooke_hysteretic", "[validation]", float, double,
                   long double) {
  using T = TestType;
  using law = cohesive::dmt_hooke_hysteretic<T>;
  using P = typename law::params;
  static_assert(noexcept(law::check(P{})), "check() never throws");
  const P good{T(1), T(3), T(1), T(0.5)};
  CHECK(law::check(good).ok());
  CHECK_NOTHROW(law(good));
  CHECK_NOTHROW(law(T(1), T(3), T(0), T(0)));
  // The smallest admissible k'_n: the next T above k_n.
  CHECK_NOTHROW(law(T(1), std::nextafter(T(1), T(2)), T(1)));
  for (const T bad : not_positive_finite<T>()) {
    P p = good;
    p.loading_stiffness = bad;
    expect_check_fails(law::check(p), "loading_stiffness");
    expect_rejected([&] { law l(p); (void)l; }, "dmt_hooke_hysteretic", "loading_stiffness", bad);
    expect_rejected([&] { law l(bad, T(3), T(1)); (void)l; }, "dmt_hooke_hysteretic",
                    "loading_stiffness", bad);
    p = good;
    p.unloading_stiffness = bad;
    expect_check_fails(law::check(p), "unloading_stiffness");
    expect_rejected([&] { law l(p); (void)l; }, "dmt_hooke_hysteretic", "unloading_stiffness",
                    bad);
  }
  // k'_n ≤ k_n is rejected (SI 2 needs k'_n > k_n), naming unloading_stiffness and saying why.
  for (const T bad : {T(1), T(0.5), std::nextafter(T(1), T(0))}) {
    P p = good;
    p.unloading_stiffness = bad;
    expect_check_fails(law::check(p), "unloading_stiffness");
    expect_rejected([&] { law l(p); (void)l; }, "dmt_hooke_hysteretic", "unloading_stiffness",
                    bad);
    expect_rejected([&] { law l(T(1), bad, T(1)); (void)l; }, "dmt_hooke_hysteretic",
                    "unloading_stiffness", bad);
    try {
      law l(p);
      (void)l;
    } catch (const invalid_parameter& e) {
      CHECK(std::string(e.what()).find("loading_stiffness") != std::string::npos);
    }
  }
  for (const T bad : not_nonnegative_finite<T>()) {
    P p = good;
    p.adhesion = bad;
    expect_check_fails(law::check(p), "adhesion");
    expect_rejected([&] { law l(p); (void)l; }, "dmt_hooke_hysteretic", "adhesion", bad);
    p = good;
    p.damping = bad;
    expect_check_fails(law::check(p), "damping");
    expect_rejected([&] { law l(T(1), T(3), T(1), bad); (void)l; }, "dmt_hooke_hysteretic",
                    "damping", bad);
  }
}

TEMPLATE_TEST_CASE("validation: from_quality_factor checks its own arguments", "[validation]",
                   float, double, long double) {
  using T = TestType;
  using L = std::numeric_limits<T>;
  using jkr = cohesive::jkr_hooke<T>;
  using hertz = cohesive::dmt_hertz<T>;
  using hyst = cohesive::dmt_hooke_hysteretic<T>;
  const std::vector<T> bad_q = {T(0), -T(0), T(-1), -L::infinity(), L::quiet_NaN()};
  // Q = +∞ is allowed (no damping); every other non-positive or NaN Q is not.
  CHECK(jkr::from_quality_factor(T(2), T(1), L::infinity(), T(1)).damping() == T(0));
  CHECK(hertz::from_quality_factor(T(2), T(1), L::infinity(), T(1)).damping() == T(0));
  CHECK(hyst::from_quality_factor(T(1), T(2), T(1), L::infinity(), T(1)).damping() == T(0));
  for (const T q : bad_q) {
    expect_rejected([&] { (void)jkr::from_quality_factor(T(2), T(1), q, T(1)); }, "jkr_hooke",
                    "quality_factor", q);
    expect_rejected([&] { (void)hertz::from_quality_factor(T(2), T(1), q, T(1)); }, "dmt_hertz",
                    "quality_factor", q);
    expect_rejected([&] { (void)hyst::from_quality_factor(T(1), T(2), T(1), q, T(1)); },
                    "dmt_hooke_hysteretic", "quality_factor", q);
  }
  for (const T bad : not_positive_finite<T>()) {
    expect_rejected([&] { (void)jkr::from_quality_factor(bad, T(1), T(2), T(1)); }, "jkr_hooke",
                    "stiffness", bad);
    expect_rejected([&] { (void)jkr::from_quality_factor(T(2), T(1), T(2), bad); }, "jkr_hooke",
                    "particle_mass", bad);
    expect_rejected([&] { (void)hertz::from_quality_factor(bad, T(1), T(2), T(1)); }, "dmt_hertz",
                    "stiffness", bad);
    expect_rejected([&] { (void)hertz::from_quality_factor(T(2), T(1), T(2), bad); }, "dmt_hertz",
                    "particle_mass", bad);
    expect_rejected([&] { (void)hyst::from_quality_factor(bad, T(2), T(1), T(2), T(1)); },
                    "dmt_hooke_hysteretic", "loading_stiffness", bad);
    expect_rejected([&] { (void)hyst::from_quality_factor(T(1), T(2), T(1), T(2), bad); },
                    "dmt_hooke_hysteretic", "particle_mass", bad);
    expect_rejected([&] { (void)hyst::from_quality_factor(T(1), bad, T(1), T(2), T(1)); },
                    "dmt_hooke_hysteretic", "unloading_stiffness", bad);
  }
  for (const T bad : not_nonnegative_finite<T>()) {
    expect_rejected([&] { (void)jkr::from_quality_factor(T(2), bad, T(2), T(1)); }, "jkr_hooke",
                    "adhesion", bad);
    expect_rejected([&] { (void)hertz::from_quality_factor(T(2), bad, T(2), T(1)); }, "dmt_hertz",
                    "adhesion", bad);
    expect_rejected([&] { (void)hyst::from_quality_factor(T(1), T(2), bad, T(2), T(1)); },
                    "dmt_hooke_hysteretic", "adhesion", bad);
  }
  // k'_n ≤ k_n through the factory.
  expect_rejected([&] { (void)hyst::from_quality_factor(T(2), T(1), T(1), T(2), T(1)); },
                  "dmt_hooke_hysteretic", "unloading_stiffness", T(1));
  // The Hertzian Q needs N_c > 0 (it linearises about δ_eq = (N_c/k)^{2/3}): a finite Q with
  // N_c = 0 is rejected, naming the adhesion; with Q = +∞ it is fine.
  expect_rejected([&] { (void)hertz::from_quality_factor(T(2), T(0), T(2), T(1)); }, "dmt_hertz",
                  "adhesion", T(0));
  CHECK_NOTHROW(hertz::from_quality_factor(T(2), T(0), L::infinity(), T(1)));
}

TEMPLATE_TEST_CASE("validation: material constructors and helpers", "[validation][material]",
                   float, double, long double) {
  using T = TestType;
  using E = cohesive::surface_energy<T>;
  CHECK_NOTHROW(E::per_surface(T(0)));
  CHECK_NOTHROW(E::from_work_of_adhesion(T(0)));
  for (const T bad : not_nonnegative_finite<T>()) {
    expect_rejected([&] { (void)E::per_surface(bad); }, "surface_energy", "gamma", bad);
    // The factory taking w names w, with the value the caller gave.
    expect_rejected([&] { (void)E::from_work_of_adhesion(bad); }, "surface_energy",
                    "work_of_adhesion", bad);
  }
  // A rigid body (E = +inf, a wall) is allowed: E_eff is then the other body's E/(1 − ν²).
  CHECK(cohesive::effective_modulus(std::numeric_limits<T>::infinity(), T(0.3), T(1), T(0.25)) ==
        Approx(T(1) / (T(1) - T(0.0625))));
  for (const T bad : not_positive_finite<T>()) {
    if (!(std::isinf(bad) && bad > T(0))) {
      expect_rejected([&] { (void)cohesive::effective_modulus(bad, T(0.3), T(1), T(0.3)); },
                      "effective_modulus", "youngs_i", bad);
      expect_rejected([&] { (void)cohesive::effective_modulus(T(1), T(0.3), bad, T(0.3)); },
                      "effective_modulus", "youngs_j", bad);
    }
    const E gamma = E::per_surface(T(0.05));
    expect_rejected([&] { (void)cohesive::dmt_hertz<T>::from_material(bad, T(1), gamma); },
                    "dmt_hertz", "effective_modulus", bad);
    expect_rejected([&] { (void)cohesive::dmt_hertz<T>::from_material(T(1), bad, gamma); },
                    "dmt_hertz", "effective_radius", bad);
    expect_rejected([&] { (void)cohesive::jkr_hooke<T>::from_surface_energy(T(1), bad, gamma); },
                    "jkr_hooke", "effective_radius", bad);
    expect_rejected([&] { (void)cohesive::jkr_hooke<T>::from_surface_energy(bad, T(1), gamma); },
                    "jkr_hooke", "stiffness", bad);
    expect_rejected(
        [&] { (void)cohesive::dmt_hooke_hysteretic<T>::from_surface_energy(T(1), T(2), bad, gamma); },
        "dmt_hooke_hysteretic", "effective_radius", bad);
  }
  for (const T bad : not_nonnegative_finite<T>()) {
    expect_rejected(
        [&] {
          (void)cohesive::dmt_hertz<T>::from_material(T(1), T(1), E::per_surface(T(0.05)), bad);
        },
        "dmt_hertz", "viscoelastic_coefficient", bad);
  }
  // Poisson's ratio: the open interval (−1, 1/2) of a stable isotropic solid.
  using L = std::numeric_limits<T>;
  for (const T bad : {T(-1), T(0.5), T(-2), T(1), L::infinity(), -L::infinity(), L::quiet_NaN()}) {
    expect_rejected([&] { (void)cohesive::effective_modulus(T(1), bad, T(1), T(0.3)); },
                    "effective_modulus", "poisson_i", bad);
    expect_rejected([&] { (void)cohesive::effective_modulus(T(1), T(0.3), T(1), bad); },
                    "effective_modulus", "poisson_j", bad);
  }
  for (const T ok : {T(-0.99), T(0), T(0.3), T(0.49)})
    CHECK_NOTHROW(cohesive::effective_modulus(T(1), ok, T(1), ok));
}

TEST_CASE("validation: the message reads law, field, value and rule", "[validation]") {
  try {
    cohesive::jkr_hooke<double> l(-1.5, 1.0);
    (void)l;
    FAIL("accepted a negative stiffness");
  } catch (const invalid_parameter& e) {
    CHECK(std::string(e.what()) == "jkr_hooke: stiffness = -1.5 is invalid: must be positive and finite");
  }
  const cohesive::parameter_check c =
      cohesive::dmt_hooke_hysteretic<double>::check({2.0, 1.0, 1.0, 0.0});
  CHECK(c.message() ==
        "dmt_hooke_hysteretic: unloading_stiffness = 1 is invalid: must exceed loading_stiffness "
        "(k'_n > k_n, SI 2)");
}
