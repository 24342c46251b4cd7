// Errors (docs/robustness.md, "Errors"): every public constructor validates and says what is
// wrong; the noexcept check() of each law and part agrees with its throwing
// constructors on every parameter set; the analysis helpers, which do not validate (they are
// noexcept kernels of closed forms), do what docs/robustness.md's table says with out-of-domain
// arguments. (tests/unit/test_validation.cpp checks each field of the laws one at a time; this
// file checks all combinations, the frictional parts and the factories' derived parameters.)
#include <catch2/catch.hpp>
#include <cohesive/dmt_hertz.hpp>
#include <cohesive/dmt_hooke_hysteretic.hpp>
#include <cohesive/errors.hpp>
#include <cohesive/jkr_hooke.hpp>
#include <cohesive/rolling.hpp>
#include <cohesive/scaling.hpp>
#include <cohesive/tangential.hpp>
#include <cohesive/twisting.hpp>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

namespace {

using cohesive::invalid_parameter;
using cohesive::parameter_check;

/// Values every field is tried with: valid, edge and invalid ones.
template <class T>
std::vector<T> ladder() {
  using L = std::numeric_limits<T>;
  return {T(1), T(0), -T(0), T(-1), L::denorm_min(), L::max(), L::infinity(), -L::infinity(),
          L::quiet_NaN()};
}

/// Disagreements found, as text (first one kept); one Catch assertion per test case keeps these
/// hundred thousand comparisons fast.
struct tally {
  long compared = 0, failed = 0;
  std::string first;
  void fail(const std::string& why) {
    if (failed++ == 0) first = why;
  }
};

/// `make` must throw invalid_parameter exactly when `c` is not ok, with the same field, value,
/// rule and message; what() names the law or part, the field, the value and the rule.
template <class Make>
void expect_agreement(tally& t, const parameter_check& c, const Make& make, const char* name,
                      const std::string& where) {
  ++t.compared;
  bool threw = false;
  try {
    make();
  } catch (const invalid_parameter& e) {
    threw = true;
    const std::string what = e.what();
    const std::string ctx = where + ": what() = \"" + what + "\", check() = \"" + c.message() + "\"";
    if (c.ok()) return t.fail(ctx + ": threw although check() accepts");
    if (std::strcmp(e.field(), c.field) != 0) return t.fail(ctx + ": different field");
    if (std::strcmp(e.rule(), c.rule) != 0) return t.fail(ctx + ": different rule");
    if (!(e.value() == c.value || (std::isnan(e.value()) && std::isnan(c.value))))
      return t.fail(ctx + ": different value");
    if (what != c.message()) return t.fail(ctx + ": different message");
    if (what.find(name) != 0) return t.fail(ctx + ": message does not start with the name");
    if (what.find(std::string(": ") + c.field + " = ") == std::string::npos)
      return t.fail(ctx + ": message does not name the field");
    if (what.find(c.rule) == std::string::npos) return t.fail(ctx + ": message lacks the rule");
  } catch (...) {
    return t.fail(where + ": threw something other than cohesive::invalid_parameter");
  }
  if (!threw && !c.ok()) t.fail(where + ": accepted although check() says " + c.message());
}

template <class T>
std::string show(T x) {
  char text[64];
  std::snprintf(text, sizeof text, "%.9Lg", static_cast<long double>(x));
  return text;
}

template <class Part, class = void>
struct has_check : std::false_type {};
template <class Part>
struct has_check<Part, std::void_t<decltype(Part::check(std::declval<const typename Part::params&>()))>>
    : std::bool_constant<noexcept(Part::check(std::declval<const typename Part::params&>()))> {};

}  // namespace

TEMPLATE_TEST_CASE("errors: check() agrees with both constructors of every law, on every combination",
                   "[robustness][errors]", float, double) {
  using T = TestType;
  static_assert(has_check<cohesive::jkr_hooke<T>>::value, "jkr_hooke::check is noexcept");
  static_assert(has_check<cohesive::dmt_hertz<T>>::value, "dmt_hertz::check is noexcept");
  static_assert(has_check<cohesive::dmt_hooke_hysteretic<T>>::value,
                "dmt_hooke_hysteretic::check is noexcept");
  int combinations = 0;
  tally t;
  for (const T k : ladder<T>())
    for (const T nc : ladder<T>())
      for (const T g : ladder<T>()) {
        const std::string at = "k = " + show(k) + ", N_c = " + show(nc) + ", γ = " + show(g);
        {
          using law = cohesive::jkr_hooke<T>;
          const typename law::params p{k, nc, g};
          expect_agreement(t, law::check(p), [&] { (void)law(p); }, "jkr_hooke", at);
          expect_agreement(t, law::check(p), [&] { (void)law(k, nc, g); }, "jkr_hooke", at);
        }
        {
          using law = cohesive::dmt_hertz<T>;
          const typename law::params p{k, nc, g};
          expect_agreement(t, law::check(p), [&] { (void)law(p); }, "dmt_hertz", at);
          expect_agreement(t, law::check(p), [&] { (void)law(k, nc, g); }, "dmt_hertz", at);
        }
        for (const T kp : {T(2) * k, k, k / T(2), std::nextafter(k, std::numeric_limits<T>::infinity()),
                           std::numeric_limits<T>::quiet_NaN()}) {
          using law = cohesive::dmt_hooke_hysteretic<T>;
          const typename law::params p{k, kp, nc, g};
          const std::string at2 = at + ", k' = " + show(kp);
          expect_agreement(t, law::check(p), [&] { (void)law(p); }, "dmt_hooke_hysteretic", at2);
          expect_agreement(t, law::check(p), [&] { (void)law(k, kp, nc, g); },
                           "dmt_hooke_hysteretic", at2);
        }
        ++combinations;
      }
  CHECK(combinations == 9 * 9 * 9);
  INFO(t.failed << " of " << t.compared << " disagree; first: " << t.first);
  CHECK(t.failed == 0);
  CHECK(t.compared == 9 * 9 * 9 * 14);
}

TEMPLATE_TEST_CASE("errors: check() agrees with the constructors of every frictional part",
                   "[robustness][errors]", float, double) {
  using T = TestType;
  using cs3 = cohesive::cundall_strack<T, 3>;
  using cs2 = cohesive::cundall_strack<T, 2>;
  using vc3 = cohesive::viscous_coulomb<T, 3>;
  using rs3 = cohesive::rolling_sds<T, 3>;
  using rs2 = cohesive::rolling_sds<T, 2>;
  using tw = cohesive::twisting_sds<T>;
  using twm = cohesive::twisting_marshall<T>;
  static_assert(has_check<cs3>::value && has_check<cs2>::value && has_check<vc3>::value &&
                    has_check<rs3>::value && has_check<rs2>::value && has_check<tw>::value &&
                    has_check<twm>::value,
                "every part with parameters has a noexcept check()");
  tally t;
  for (const T a : ladder<T>())
    for (const T b : ladder<T>())
      for (const T c : ladder<T>()) {
        const std::string at = "a = " + show(a) + ", b = " + show(b) + ", c = " + show(c);
        for (const cohesive::coulomb_limit rule :
             {cohesive::coulomb_limit::thornton, cohesive::coulomb_limit::repulsive,
              cohesive::coulomb_limit::net}) {
          expect_agreement(t, cs3::check({a, b, c, rule}), [&] { (void)cs3(a, b, c, rule); },
                           "cundall_strack", at);
          expect_agreement(t, cs2::check({a, b, c, rule}), [&] { (void)cs2(typename cs2::params{a, b, c, rule}); },
                           "cundall_strack", at);
          expect_agreement(t, rs3::check({a, b, c, rule}), [&] { (void)rs3(a, b, c, rule); },
                           "rolling_sds", at);
          expect_agreement(t, rs2::check({a, b, c, rule}), [&] { (void)rs2(typename rs2::params{a, b, c, rule}); },
                           "rolling_sds", at);
          expect_agreement(t, tw::check({a, b, c, rule}), [&] { (void)tw(a, b, c, rule); },
                           "twisting_sds", at);
          // twisting_marshall takes the tangential spring's parameters and validates them by
          // the same rules under its own name (finding F12: it had no check() and its messages
          // said "cundall_strack").
          expect_agreement(t, twm::check({a, b, c, rule}),
                           [&] { (void)twm(typename cs3::params{a, b, c, rule}); },
                           "twisting_marshall", at);
          const parameter_check mine = twm::check({a, b, c, rule}), theirs = cs3::check({a, b, c, rule});
          if (mine.ok() != theirs.ok() ||
              (!mine.ok() && (std::strcmp(mine.field, theirs.field) != 0 ||
                              std::strcmp(mine.rule, theirs.rule) != 0)))
            t.fail(at + ": twisting_marshall::check and cundall_strack::check differ");
        }
        expect_agreement(t, vc3::check({a, b}), [&] { (void)vc3(a, b); }, "viscous_coulomb", at);
      }
  INFO(t.failed << " of " << t.compared << " disagree; first: " << t.first);
  CHECK(t.failed == 0);
  CHECK(t.compared == 9 * 9 * 9 * 19);
}

TEMPLATE_TEST_CASE("errors: the factories reject what they derive, naming what the caller passed",
                   "[robustness][errors]", float, double) {
  using T = TestType;
  using L = std::numeric_limits<T>;
  using jkr = cohesive::jkr_hooke<T>;
  using hertz = cohesive::dmt_hertz<T>;
  using hyst = cohesive::dmt_hooke_hysteretic<T>;
  // Arguments each valid on its own whose derived damping γ_n = sqrt(k_n/m)/Q overflows: the
  // factory throws invalid_parameter (a clear error, never a law with γ_n = inf).
  const T big = L::max() / T(4), small = L::min();
  CHECK_THROWS_AS(jkr::from_quality_factor(big, T(1), T(1), small), invalid_parameter);
  CHECK_THROWS_AS(jkr::from_quality_factor(T(1), T(1), L::denorm_min(), T(1)), invalid_parameter);
  CHECK_THROWS_AS(hyst::from_quality_factor(big, big * T(2), T(1), T(1), small), invalid_parameter);
  CHECK_THROWS_AS(hertz::from_quality_factor(big, L::denorm_min(), T(1), small), invalid_parameter);
  // A huge quality factor gives a tiny (possibly subnormal) rate: a valid, nearly undamped law.
  const T g = jkr::from_quality_factor(T(1), T(1), L::max(), T(1)).damping();
  CHECK((g >= T(0) && g < L::min()));
}

TEMPLATE_TEST_CASE("errors: a factory's derived parameter is reported under the argument that caused it (finding F5)",
                   "[robustness][errors]", float, double) {
  // The field named was `damping`, a parameter the caller of from_quality_factor never passed;
  // now it is `quality_factor` (the argument that made γ_n overflow), with the value passed and
  // a rule that says what was derived.
  using T = TestType;
  using L = std::numeric_limits<T>;
  auto names_quality_factor = [](const auto& call, const char* law) {
    try {
      call();
      FAIL("accepted");
    } catch (const invalid_parameter& e) {
      INFO(e.what());
      CHECK(std::strcmp(e.field(), "quality_factor") == 0);
      CHECK(std::string(e.rule()).find("damping rate") != std::string::npos);
      CHECK(std::string(e.what()).find(std::string(law) + ": quality_factor = ") == 0);
    }
  };
  names_quality_factor([] { (void)cohesive::jkr_hooke<T>::from_quality_factor(T(1), T(1), L::denorm_min(), T(1)); },
                       "jkr_hooke");
  names_quality_factor([] { (void)cohesive::dmt_hertz<T>::from_quality_factor(T(1), T(1), L::denorm_min(), T(1)); },
                       "dmt_hertz");
  names_quality_factor([] { (void)cohesive::dmt_hooke_hysteretic<T>::from_quality_factor(T(1), T(2), T(1), L::denorm_min(), T(1)); },
                       "dmt_hooke_hysteretic");
  try {
    (void)cohesive::jkr_hooke<T>::from_quality_factor(T(1), T(1), L::denorm_min(), T(1));
  } catch (const invalid_parameter& e) {
    CHECK(e.value() == static_cast<long double>(L::denorm_min()));
  }
  // Q = +inf with k/m beyond the range is still the undamped law (not inf/inf = NaN).
  CHECK(cohesive::jkr_hooke<T>::from_quality_factor(L::max(), T(1), L::infinity(), L::min()).damping() == T(0));
}

TEST_CASE("errors: the scaling functions name the argument and the rule", "[robustness][errors]") {
  const cohesive::jkr_hooke<double> law = cohesive::jkr_hooke<double>::from_quality_factor(2e5, 100, 10, 1);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto rejects = [](const auto& call, const char* field) {
    try {
      call();
      FAIL("accepted");
    } catch (const invalid_parameter& e) {
      INFO(e.what());
      CHECK(std::strcmp(e.field(), field) == 0);
      CHECK(std::string(e.what()).find(field) != std::string::npos);
    }
  };
  rejects([&] { (void)cohesive::effective_adhesion(law, -1.0, 1.0); }, "diameter");
  rejects([&] { (void)cohesive::effective_adhesion(law, 1.0, nan); }, "particle_mass");
  rejects([&] { (void)cohesive::cohesion_number(-1.0, 1.0, 1.0); }, "adhesion");
  rejects([&] { (void)cohesive::cohesion_number(1.0, 0.0, 1.0); }, "pressure");
  rejects([&] { (void)cohesive::inertial_number(-1.0, 1.0, 1.0, 1.0); }, "shear_rate");
  rejects([&] { (void)cohesive::inertial_number(1.0, 1.0, 1.0, 0.0); }, "density");
}

TEMPLATE_TEST_CASE("errors: the analysis helpers with out-of-domain arguments (docs/robustness.md)",
                   "[robustness][errors]", float, double) {
  // These members are noexcept and do not validate. What they return is pinned here and tabled in
  // docs/robustness.md; none of them throws or crashes, and a non-positive or NaN mass gives NaN
  // or ±inf (restitution_without_adhesion used to return 0: finding F11, fixed).
  using T = TestType;
  using L = std::numeric_limits<T>;
  const cohesive::jkr_hooke<T> jkr = cohesive::jkr_hooke<T>::from_quality_factor(T(1), T(0.25), T(10), T(1));
  const cohesive::dmt_hooke_hysteretic<T> hyst =
      cohesive::dmt_hooke_hysteretic<T>::from_quality_factor(T(1), T(2), T(1), T(10), T(1));
  const cohesive::dmt_hertz<T> hertz = cohesive::dmt_hertz<T>::from_quality_factor(T(1), T(1), T(10), T(1));
  for (const T m : {T(-1), L::quiet_NaN()}) {
    INFO("m = " << show(m));
    CHECK(std::isnan(jkr.quality_factor(m)));
    CHECK(std::isnan(jkr.recommended_time_step(m)));
    CHECK(std::isnan(hyst.recommended_time_step(m)));
    CHECK(std::isnan(hertz.recommended_time_step(m, T(1))));
    CHECK(std::isnan(jkr.linearised_frequency(m)));
    // F11: a linear oscillator of negative or NaN mass was reported as overdamped (e = 0); it is
    // NaN, as the other helpers.
    CHECK(std::isnan(jkr.restitution_without_adhesion(m)));
    CHECK(std::isnan(hyst.restitution_without_adhesion(m)));
    CHECK(std::isnan(jkr.contact_time(m)));
  }
  // m = 0: infinitely fast (Q and ω infinite), a zero time step.
  CHECK(std::isinf(jkr.quality_factor(T(0))));
  CHECK(jkr.recommended_time_step(T(0)) == T(0));
  // A negative impact speed counts as its magnitude (only v² enters).
  CHECK(jkr.max_overlap(T(1), T(-2)) == jkr.max_overlap(T(1), T(2)));
  CHECK(hertz.max_overlap(T(1), T(-2)) == hertz.max_overlap(T(1), T(2)));
  // Hertz without adhesion and v = 0: no collision, no stiffness, an infinite time step
  // (documented: "Needs v > 0 when N_c = 0").
  const cohesive::dmt_hertz<T> hertz0(T(1), T(0), T(0));
  CHECK(std::isinf(hertz0.recommended_time_step(T(1), T(0))));
}
