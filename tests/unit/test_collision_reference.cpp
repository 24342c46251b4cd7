// Tests of cohesive/collision.hpp against independent solutions:
//   - the large-Q limit of v_c² Q, by quadrature over the zero-energy orbit;
//   - F1(Q), F2(Q) against a fixed-step RK4 integration of SI Eq. 6 and 7, and the honesty of
//     critical_velocity's error estimate against it;
//   - the hysteretic collision against its piecewise-exact solution (restitution, contact time,
//     largest overlap, v_c and its error estimate);
//   - the capture proof: a stuck pair integrated on for many periods never separates;
//   - the outcome near the threshold, and the sign of the escape energy of a capture.
// The oracles are in tests/support/collision_oracle.hpp (no cohesive header in them).
#include <catch2/catch.hpp>

#include <cohesive/collision.hpp>

#include <cmath>
#include <limits>
#include <vector>

#include "collision_oracle.hpp"

namespace {

using namespace cohesive;
namespace oracle = collision_oracle;

constexpr double inf = std::numeric_limits<double>::infinity();

critical_velocity_options with_relative_tolerance(double rt) {
  critical_velocity_options o;
  o.relative_tolerance = rt;
  return o;
}

collision_options with_tolerance(double tol) {
  collision_options o;
  o.tolerance = tol;
  return o;
}

// ---- RK4 reference for v_c ------------------------------------------------------------------
// Fixed-step RK4 converges only like h^{3/2} here: sqrt(x) in SI Eq. 6 and x^{1/2}, x^{3/2} in
// SI Eq. 7 are not smooth at x = 0, where every collision starts and ends. Measured: the v_c
// error falls by 2.83 = 2^{3/2} per halving of h (h = 4e-4 → 2e-4 → 1e-4), e.g. JKR Q = 10:
// 5.2e-7, 1.9e-7, 6.5e-8. So the reference is the Richardson extrapolation of h = 4e-4 and
// 2e-4 with that exponent; it agrees with the h = 1e-4 extrapolation to ~1e-11.
struct rk4_reference {
  double coarse, fine, extrapolated;
};

constexpr double rk4_t_max = 1e4;  // never reached: every collision is decided in its first contact

template <class Eq>
rk4_reference rk4_vc(const Eq& eq) {
  const double coarse = oracle::rk4_critical_velocity(eq, 4e-4, rk4_t_max, 1e-3, 1e4, 4, 1e-12);
  // The h = 2e-4 boundary lies within 1e-5 of the h = 4e-4 one (their difference is ~1e-7).
  const double fine = oracle::rk4_bisect(eq, 2e-4, rk4_t_max, coarse * (1 - 1e-5), coarse * (1 + 1e-5), 1e-12);
  return {coarse, fine, fine + (fine - coarse) / (std::pow(2.0, 1.5) - 1)};
}

/// The error estimate is honest: |v − v_ref| <= 10 × error_estimate. The estimate is a
/// first-order model (the final bracket plus the root's shift under a 100× tighter
/// integration), and a tolerance does not bound a global error exactly, so a modest factor is
/// allowed; measured ratios |error|/estimate are 0.01-1.2 where the solver works. An estimate
/// off by orders of magnitude fails. `reference_error` is the reference's own uncertainty.
/// Also: the estimate is finite and not vacuous (<= 100 × the requested relative accuracy),
/// and the value meets the requested accuracy to a factor 10.
void check_honest(const critical_velocity_result& r, double v_ref, double rt, double reference_error) {
  const double error = std::fabs(r.value - v_ref);
  INFO("relative_tolerance = " << rt << ", value = " << r.value << ", reference = " << v_ref
       << ", |error| = " << error << " (relative " << error / v_ref
       << "), error_estimate = " << r.error_estimate);
  CHECK(r.regime == sticking_regime::threshold);
  if (r.regime != sticking_regime::threshold) return;
  CHECK(std::isfinite(r.error_estimate));
  CHECK(error <= 10 * r.error_estimate + reference_error);
  CHECK(r.error_estimate <= 100 * rt * v_ref);
  CHECK(error <= 10 * rt * v_ref + reference_error);
}

}  // namespace

// ---------------------------------------------------------------------------------------------

TEST_CASE("large Q: v_c² Q tends to the quadrature constants with an O(1/Q) correction",
          "[collision][reference][large_q]") {
  // For Q → ∞ the pair dissipates, during one contact on (almost) the zero-energy orbit,
  // (2/Q)∮ D x' dx = its impact energy ½v*², so v*² Q → 4 ∫_0^{x1} D sqrt(−2V) dx:
  //   SI Eq. 6: V = x² − (4/3)x^{3/2}, D = 1,           x1 = 16/9
  //   SI Eq. 7: V = (4/5)x^{5/2} − 2x, D = √3 x^{1/2},  x1 = (5/2)^{2/3}.
  // The correction is O(1/Q): the impact energy, and the energy change within the contact that
  // moves the orbit off the zero-energy one, are both O(1/Q).
  const double c_jkr = oracle::jkr_large_q_constant();
  const double c_dmt = oracle::dmt_large_q_constant();
  CHECK(std::fabs(c_jkr - oracle::jkr_large_q_constant(20000)) <= 1e-12 * c_jkr);  // converged
  CHECK(std::fabs(c_dmt - oracle::dmt_large_q_constant(20000)) <= 1e-12 * c_dmt);
  CHECK(c_jkr == Approx(80 * std::sqrt(2.0) * oracle::pi / 81).epsilon(1e-12));  // the light-damping limit of SI Eq. 6
  CHECK(c_dmt == Approx(14.38).epsilon(5e-4));                                    // "≈ 14.38"

  const critical_velocity_options o = with_relative_tolerance(1e-10);
  auto check_trend = [](double c, auto f_of_q) {
    const double qs[] = {1e3, 3e3, 1e4};
    double d[3];
    for (int i = 0; i < 3; ++i) {
      const double f = f_of_q(qs[i]);
      d[i] = f * f * qs[i] - c;
    }
    INFO("C = " << c << ", v*²Q − C at Q = 1e3, 3e3, 1e4: " << d[0] << ", " << d[1] << ", " << d[2]);
    CHECK(d[0] > d[1]);
    CHECK(d[1] > d[2]);
    CHECK(d[2] > 0);  // approached from above
    CHECK(d[2] < 1e-3 * c);
    // Q (v*² Q − C) is nearly constant: the correction is O(1/Q).
    CHECK(qs[0] * d[0] / (qs[2] * d[2]) == Approx(1).margin(0.2));
    CHECK(qs[1] * d[1] / (qs[2] * d[2]) == Approx(1).margin(0.2));
  };
  // Measured: JKR v*²Q = 4.4047529 (Q = 1e3), 4.3897941 (1e4) against 4.3880325;
  //           DMT v*²Q = 14.422932, 14.387315 against 14.383357.
  check_trend(c_jkr, [&](double q) { return critical_velocity_F1(q, o); });
  check_trend(c_dmt, [&](double q) { return critical_velocity_F2(q, o); });
  // The RK4 reference (extrapolated) gives Q (v*²Q − C) = 16.72, 17.19, 17.62 (JKR) and 39.57,
  // 39.57, 39.57 (DMT) at Q = 1e3, 3e3, 1e4; F at Q = 1e4 against it:
  CHECK(critical_velocity_F1(1e4, o) / rk4_vc(oracle::jkr_equation{1e-4}).extrapolated == Approx(1).epsilon(1e-8));
  CHECK(critical_velocity_F2(1e4, o) / rk4_vc(oracle::dmt_equation{1e-4}).extrapolated == Approx(1).epsilon(1e-8));
}

// ---------------------------------------------------------------------------------------------

TEST_CASE("F1 and F2 agree with a fixed-step RK4 integration; the error estimate is honest",
          "[collision][reference][rk4]") {
  // F at relative tolerance 1e-10 against the extrapolated RK4 reference to 1e-8 relative
  // (the reference's own error is ~1e-11; the RK4 at h = 2e-4 alone is within 1e-6).
  const critical_velocity_options precise = with_relative_tolerance(1e-10);
  const double honesty_tolerances[] = {1e-4, 1e-6, 1e-8};

  SECTION("Hookean-JKR, SI Eq. 6") {
    for (double q : {0.5, 1.0, 3.0, 10.0, 30.0, 100.0, 1e3}) {
      CAPTURE(q);
      const rk4_reference ref = rk4_vc(oracle::jkr_equation{1 / q});
      const double f = critical_velocity_F1(q, precise);
      CHECK(std::fabs(f / ref.fine - 1) <= 1e-6);
      CHECK(std::fabs(f / ref.extrapolated - 1) <= 1e-8);
      const auto law = jkr_hooke<double>::from_quality_factor(1, 0.25, q, 1);
      for (double rt : honesty_tolerances)
        check_honest(critical_velocity(law, 1.0, with_relative_tolerance(rt)), ref.extrapolated, rt,
                     2e-10 * ref.extrapolated);
    }
  }
  SECTION("Hertzian-DMT, SI Eq. 7") {
    for (double q : {1.5, 2.0, 3.0, 10.0, 30.0, 100.0, 1e3}) {
      CAPTURE(q);
      const rk4_reference ref = rk4_vc(oracle::dmt_equation{1 / q});
      const double f = critical_velocity_F2(q, precise);
      CHECK(std::fabs(f / ref.fine - 1) <= 1e-6);
      CHECK(std::fabs(f / ref.extrapolated - 1) <= 1e-8);
      const auto law = dmt_hertz<double>::from_quality_factor(1, 1, q, 1);
      for (double rt : honesty_tolerances)
        check_honest(critical_velocity(law, 1.0, with_relative_tolerance(rt)), ref.extrapolated, rt,
                     2e-10 * ref.extrapolated);
    }
  }
  SECTION("the RK4 oracle converges like h^{3/2}") {
    // The basis of the extrapolation: successive differences at h = 8e-4, 4e-4, 2e-4 shrink by
    // 2^{3/2} = 2.83.
    const oracle::jkr_equation jkr{1 / 10.0};
    const oracle::dmt_equation dmt{1 / 10.0};
    const double j8 = oracle::rk4_critical_velocity(jkr, 8e-4, rk4_t_max, 1e-3, 1e4, 4, 1e-12);
    const rk4_reference j = rk4_vc(jkr);
    CHECK((j8 - j.coarse) / (j.coarse - j.fine) == Approx(2.83).margin(0.4));
    const double d8 = oracle::rk4_critical_velocity(dmt, 8e-4, rk4_t_max, 1e-3, 1e4, 4, 1e-12);
    const rk4_reference d = rk4_vc(dmt);
    CHECK((d8 - d.coarse) / (d.coarse - d.fine) == Approx(2.83).margin(0.4));
  }
}

// ---------------------------------------------------------------------------------------------

TEST_CASE("hysteretic collisions match the piecewise-exact solution", "[collision][reference][hysteretic]") {
  // With linear damping the hysteretic law is a piecewise-linear damped oscillator (loading
  // line, unloading/reloading line from δ_max, adhesive line), solved in closed form with the
  // switching times found to machine precision. Dimensional parameters, converted with
  // x = δ/(N_c/k_n), t̃ = t sqrt(k_n/m). The solver at tolerance 1e-12 agrees to ~1e-11;
  // checked to 1e-9.
  const double k = 3e5, nc = 2e-2, m = 7e-4;
  const double length = nc / k, time = std::sqrt(m / k), v0 = length / time;
  const collision_options o = with_tolerance(1e-12);
  int separated = 0, stuck = 0, via_adhesive = 0;
  for (double ratio : {1.5, 2.0, 3.0}) {
    for (double q : {0.94, 3.0, 10.0, inf}) {
      for (double f : {0.5, 2.0, 5.0, 20.0}) {
        // k'/k = 2 without damping and below the adhesive line is the grazing case (the
        // unloading line returns exactly to δ = 0 with zero speed): no outcome to compare.
        if (ratio == 2.0 && std::isinf(q) && f < 2 * std::sqrt(2.0)) continue;
        CAPTURE(ratio, q, f);
        const oracle::hysteretic_result ex = oracle::hysteretic_exact(f, ratio, 1 / q);
        const auto law = dmt_hooke_hysteretic<double>::from_quality_factor(k, ratio * k, nc, q, m);
        const collision_outcome r = collide(law, m, f * v0, o);
        CHECK(r.stuck == !ex.separated);
        if (r.stuck == ex.separated) continue;
        CHECK(r.max_overlap / length == Approx(ex.max_x).epsilon(1e-9));
        if (ex.separated) {
          ++separated;
          if (ex.reached_adhesive) ++via_adhesive;
          CHECK(std::fabs(r.restitution - ex.exit_velocity / f) <= 1e-9);
          CHECK(r.contact_time / time == Approx(ex.contact_time).epsilon(1e-9));
        } else {
          ++stuck;
          CHECK(r.restitution == 0);
        }
      }
    }
  }
  // Both outcomes, and separations after the adhesive line as well as before it, were tested.
  CHECK(separated >= 10);
  CHECK(stuck >= 10);
  CHECK(via_adhesive >= 5);
  CHECK(separated - via_adhesive >= 3);
}

TEST_CASE("hysteretic v_c matches the piecewise-exact threshold; the error estimate is honest",
          "[collision][reference][hysteretic]") {
  for (double ratio : {1.5, 2.0, 3.0}) {
    for (double q : {0.94, 3.0, 10.0}) {
      CAPTURE(ratio, q);
      const double exact = oracle::hysteretic_exact_critical_velocity(ratio, 1 / q, 1e-3, 1e4, 4, 1e-14);
      const auto law = dmt_hooke_hysteretic<double>::from_quality_factor(1, ratio, 1, q, 1);
      const critical_velocity_result r = critical_velocity(law, 1.0, with_relative_tolerance(1e-10));
      if (std::isnan(exact)) {  // k'/k = 1.5 at Q = 3 and 10: never sticks
        CHECK(r.regime == sticking_regime::never_sticks);
        CHECK(r.value == 0);
        continue;
      }
      CHECK(r.value / exact == Approx(1).epsilon(1e-9));
      CHECK(critical_velocity_F_hysteretic(q, ratio, with_relative_tolerance(1e-10)) / exact ==
            Approx(1).epsilon(1e-9));
      for (double rt : {1e-4, 1e-6, 1e-8})
        check_honest(critical_velocity(law, 1.0, with_relative_tolerance(rt)), exact, rt, 1e-13 * exact);
    }
  }
}

// ---------------------------------------------------------------------------------------------

TEST_CASE("capture proof: a stuck pair integrated on for many periods never separates",
          "[collision][reference][capture]") {
  // Below v_c the solver stops at the first proof of capture (E < 0, or with
  // stop_when_captured = false at the receding turning point). An independent integration
  // carried on to t̃ = 400 (tens of oscillations about the well, several damping times 2Q)
  // never brings the pair back to δ = 0.
  SECTION("smooth laws, RK4 with h = 2e-3") {
    struct smooth_case {
      const char* name;
      bool jkr;
      double q;
    };
    for (const smooth_case c : {smooth_case{"jkr", true, 3}, smooth_case{"jkr", true, 30},
                                smooth_case{"dmt", false, 3}, smooth_case{"dmt", false, 30}}) {
      const double vc = c.jkr ? critical_velocity_F1(c.q, with_relative_tolerance(1e-8))
                              : critical_velocity_F2(c.q, with_relative_tolerance(1e-8));
      for (double f : {0.5, 0.9, 0.99}) {
        CAPTURE(c.name, c.q, f);
        const double v = f * vc;
        collision_options go_on;
        go_on.stop_when_captured = false;
        go_on.max_time = 1e4;
        collision_outcome quick, full;
        oracle::rk4_outcome own;
        if (c.jkr) {
          const auto law = jkr_hooke<double>::from_quality_factor(1, 0.25, c.q, 1);
          quick = collide(law, 1.0, v);
          full = collide(law, 1.0, v, go_on);
          own = oracle::rk4_collide(oracle::jkr_equation{1 / c.q}, v, 2e-3, 400, true);
        } else {
          const auto law = dmt_hertz<double>::from_quality_factor(1, 1, c.q, 1);
          quick = collide(law, 1.0, v);
          full = collide(law, 1.0, v, go_on);
          own = oracle::rk4_collide(oracle::dmt_equation{1 / c.q}, v, 2e-3, 400, true);
        }
        CHECK(quick.stuck);
        CHECK(quick.end == collision_end::captured);
        CHECK(full.stuck);
        CHECK(full.end == collision_end::captured);
        CHECK(full.escape_energy < 0);
        CHECK(quick.decision_time <= full.decision_time * (1 + 1e-12));
        CHECK_FALSE(own.separated);
        CHECK(own.captured);
        CHECK(own.min_x_after_capture > 0);
        CHECK(own.final_energy < 0);
      }
    }
  }
  SECTION("hysteretic, piecewise-exact") {
    for (double ratio : {2.0, 3.0}) {
      for (double q : {3.0, 10.0}) {
        const double vc = critical_velocity_F_hysteretic(q, ratio, with_relative_tolerance(1e-8));
        const auto law = dmt_hooke_hysteretic<double>::from_quality_factor(1, ratio, 1, q, 1);
        for (double f : {0.5, 0.9, 0.99}) {
          CAPTURE(ratio, q, f);
          const oracle::hysteretic_result ex = oracle::hysteretic_exact(f * vc, ratio, 1 / q, true, 400);
          CHECK_FALSE(ex.separated);
          CHECK(ex.captured);
          CHECK(ex.min_x_after_capture > 0);
          collision_options go_on;
          go_on.stop_when_captured = false;
          const collision_outcome full = collide(law, 1.0, f * vc, go_on);
          CHECK(full.stuck);
          CHECK(full.end == collision_end::captured);
          CHECK(full.escape_energy < 0);
          // The solver's receding turning point is the exact one.
          CHECK(full.decision_time == Approx(ex.capture_time).epsilon(1e-6));
        }
      }
    }
  }
}

// ---------------------------------------------------------------------------------------------

TEST_CASE("near the threshold: outcomes match the reference, a capture has negative escape energy",
          "[collision][reference][threshold]") {
  // Just above v_c the receding pair crosses δ = 0 slowly; just below it turns round close to
  // δ = 0. The outcome must follow the reference on both sides at the default tolerance, and a
  // reported capture must carry E = −W < 0 (collision_outcome::escape_energy's contract; the
  // root search of critical_velocity relies on that sign).
  const double offsets[] = {1e-5, 3e-5, 1e-4, 3e-4, 1e-3, 3e-3};

  SECTION("smooth laws against RK4") {
    struct smooth_case {
      const char* name;
      bool jkr;
      double q;
    };
    for (const smooth_case c : {smooth_case{"jkr", true, 10}, smooth_case{"dmt", false, 3},
                                smooth_case{"dmt", false, 30}, smooth_case{"dmt", false, 100}}) {
      const double vc = c.jkr ? rk4_vc(oracle::jkr_equation{1 / c.q}).extrapolated
                              : rk4_vc(oracle::dmt_equation{1 / c.q}).extrapolated;
      for (double off : offsets) {
        for (double side : {-1.0, 1.0}) {
          const double v = vc * (1 + side * off);
          INFO(c.name << " Q = " << c.q << ", v = v_c (1 " << (side > 0 ? "+ " : "- ") << off << ")");
          // The RK4 reference itself (h = 2e-4, error ~1e-7 in v_c) is decisive at these offsets.
          const double g = c.jkr ? oracle::rk4_escape_energy(oracle::jkr_equation{1 / c.q}, v, 2e-4, rk4_t_max)
                                 : oracle::rk4_escape_energy(oracle::dmt_equation{1 / c.q}, v, 2e-4, rk4_t_max);
          REQUIRE((g > 0) == (side > 0));
          for (bool stop : {true, false}) {
            CAPTURE(stop);
            collision_options o;
            o.stop_when_captured = stop;
            const collision_outcome r =
                c.jkr ? collide(jkr_hooke<double>::from_quality_factor(1, 0.25, c.q, 1), 1.0, v, o)
                      : collide(dmt_hertz<double>::from_quality_factor(1, 1, c.q, 1), 1.0, v, o);
            CHECK(r.stuck == (side < 0));
            if (r.stuck) CHECK(r.escape_energy < 0);
            if (!r.stuck) CHECK(r.escape_energy > 0);
          }
        }
      }
    }
  }
  SECTION("hysteretic against the piecewise-exact solution") {
    for (double ratio : {1.5, 2.0}) {
      const double q = ratio == 1.5 ? 0.94 : 10.0;
      const double vc = oracle::hysteretic_exact_critical_velocity(ratio, 1 / q, 1e-3, 1e4, 4, 1e-14);
      const auto law = dmt_hooke_hysteretic<double>::from_quality_factor(1, ratio, 1, q, 1);
      for (double off : offsets) {
        for (double side : {-1.0, 1.0}) {
          const double v = vc * (1 + side * off);
          INFO("k'/k = " << ratio << ", Q = " << q << ", v = v_c (1 " << (side > 0 ? "+ " : "- ") << off << ")");
          REQUIRE(oracle::hysteretic_exact(v, ratio, 1 / q).separated == (side > 0));
          for (double tol : {1e-8, 1e-10}) {
            INFO("tolerance = " << tol);
            const collision_outcome r = collide(law, 1.0, v, with_tolerance(tol));
            CHECK(r.stuck == (side < 0));
            if (r.stuck) CHECK(r.escape_energy < 0);
          }
        }
      }
    }
  }
  SECTION("overdamped creeping: a capture far inside is not a positive escape energy") {
    // Hookean-JKR at Q = 0.35 < 1/(2√2) always sticks. At 3e9 and 5e9 v0 the receding pair
    // creeps (overdamped) towards the well; the capture reported there must still have E < 0.
    const auto law = jkr_hooke<double>::from_quality_factor(1, 0.25, 0.35, 1);
    for (double v : {3.1e9, 5e9}) {
      collision_options o = with_tolerance(1e-9);  // what critical_velocity uses at rt = 1e-6
      o.stop_when_captured = false;
      const collision_outcome r = collide(law, 1.0, v, o);
      INFO("v = " << v << ", escape_energy = " << r.escape_energy << ", decision_time = " << r.decision_time);
      CHECK(r.stuck);
      CHECK(r.escape_energy < 0);
    }
  }
}
