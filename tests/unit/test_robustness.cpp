// The extreme-parameter matrix of the three normal laws (docs/robustness.md, "The
// extreme-parameter matrix"): stiffness over twelve decades, adhesion from 0 to 1e4 times the weight scale, Q from 0.05 to
// 1e4, k'_n/k_n from 1 + 1e-9 to 1e3, overlaps from 1e-300 to 1e300 times the natural overlap
// (δ_eq, N_c/k_n for the hysteretic law, or the weight overlap m g/k_n when N_c = 0), in float and
// double. Every law must give finite, documented results or a clear error:
//   - construction succeeds, or (float only, k'_n = (1 + 1e-9) k_n rounding to k_n) throws
//     invalid_parameter naming unloading_stiffness;
//   - every kernel call passes robustness::check_step: NaN never appears for a finite overlap,
//     the force is finite wherever its terms are representable and agrees there with the long
//     double formula, the branch bounds hold, the hysteretic history stays consistent, δ ≤ 0 (an
//     overlap underflowing to 0) gives 0 and resets;
//   - beyond the range the force is +inf (repulsive overflow), never NaN, never −inf;
//   - the closed forms (δ_eq, pull-off force, recommended time step, restitution without
//     adhesion) are finite and in range;
//   - the hysteretic law's closed cycles create no energy;
//   - the non-cohesive limit is continuous: forces, δ_eq, the pull-off force tend to their N_c = 0
//     values as N_c → 0 (the restitution is checked in test_collision_robustness.cpp).
// Units: particle mass m = 1, g = 1, diameter d = 1, so the weight scale is m g = 1.
#include <catch2/catch.hpp>
#include <cohesive/dmt_hertz.hpp>
#include <cohesive/dmt_hooke_hysteretic.hpp>
#include <cohesive/errors.hpp>
#include <cohesive/jkr_hooke.hpp>

#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "robustness_checks.hpp"

namespace {

using robustness::ld;
using robustness::L;

const std::vector<ld> stiffnesses = {1e0L, 1e1L, 1e2L, 1e3L, 1e4L, 1e5L, 1e6L,
                                     1e7L, 1e8L, 1e9L, 1e10L, 1e11L, 1e12L};
const std::vector<ld> adhesions = {0, 1e-12L, 1e-6L, 1e-3L, 1, 1e2L, 1e4L};
const std::vector<ld> quality_factors = {0.05L, 0.2L, 1, 10, 100, 1e4L};
const std::vector<ld> ratios = {1 + 1e-9L, 1 + 1e-6L, 1.01L, 2, 10, 1e3L};
const std::vector<ld> overlaps = {1e-300L, 1e-200L, 1e-100L, 1e-30L, 1e-12L, 1e-3L, 0.5L, 1, 2,
                                  1e3L, 1e12L, 1e30L, 1e100L, 1e200L, 1e300L};

/// x as T, saturated at ±max and flushed towards 0 like a conversion would (never relying on an
/// out-of-range conversion).
template <class T>
T to(ld x) {
  const ld m = L(std::numeric_limits<T>::max());
  if (x > m) return std::numeric_limits<T>::max();
  if (x < -m) return -std::numeric_limits<T>::max();
  return static_cast<T>(x);
}

/// Beyond T's range the kernels overflow to +inf (repulsion), never to NaN or −inf.
template <class T>
void check_overflow_sign(robustness::verdict& v, T force) {
  v.require(!std::isnan(force), "NaN force for a finite overlap", L(force));
  v.require(!(std::isinf(force) && force < T(0)), "−inf force (tension is bounded by N_c)",
            L(force));
}

/// Drives one law through the overlap ladder: fresh contacts at each overlap (also approaching
/// and receding), and for the hysteretic law a load–unload–reload path and a closed cycle.
template <class Law>
void sweep(robustness::verdict& v, const Law& law, ld scale) {
  using T = typename Law::scalar_type;
  const T m_eff = T(0.5);
  for (const ld x : overlaps) {
    const T d = to<T>(x * scale);
    for (const T rate : {T(0), to<T>(scale), to<T>(-scale)}) {
      typename Law::history_type h{};
      robustness::check_step(v, law, d, rate, m_eff, h);
      check_overflow_sign(v, law.force(d, rate, m_eff, h));
    }
    if constexpr (robustness::law_traits<Law>::stateful) {
      // Load to δ, unload to δ/2, δ/1e3 and δ/1e9, reload to 2δ, then a closed cycle.
      typename Law::history_type h{};
      for (const ld f : {1.0L, 0.5L, 1e-3L, 1e-9L, 2.0L}) {
        robustness::check_step(v, law, to<T>(f * x * scale), T(0), m_eff, h);
      }
      const T a = to<T>(x * scale);
      if (a > T(0)) {
        std::vector<T> path;
        for (const ld f : {1.0L, 0.75L, 0.5L, 0.25L, 0.1L, 0.3L, 0.6L, 0.9L, 1.2L, 1.0L})
          path.push_back(to<T>(f * L(a)));
        robustness::check_cycle(v, law, path, h);
      }
    }
  }
  // Closed forms.
  const T m = T(1);
  v.require(std::isfinite(law.equilibrium_overlap()) && law.equilibrium_overlap() >= T(0),
            "equilibrium_overlap() not finite or negative", L(law.equilibrium_overlap()));
  v.require(law.pull_off_force() == law.adhesion(), "pull_off_force() is not N_c",
            L(law.pull_off_force()), L(law.adhesion()));
  const T dt = law.recommended_time_step(m, T(1));
  v.require(std::isfinite(dt) && dt > T(0), "recommended_time_step() not finite and positive",
            L(dt));
}

template <class Law>
void sweep_restitution(robustness::verdict& v, const Law& law) {
  using T = typename Law::scalar_type;
  const T e = law.restitution_without_adhesion(T(1));
  v.require(e >= T(0) && e < T(1), "restitution_without_adhesion() outside [0, 1)", L(e));
}

template <class T>
std::string where(ld k, ld nc, ld q, ld ratio = 0) {
  char text[160];
  std::snprintf(text, sizeof text, "%s k = %.3Lg, N_c = %.3Lg, Q = %.3Lg%s", sizeof(T) == 4 ? "float" : "double", k, nc, q,
                ratio > 0 ? (", k'/k = 1 + " + std::to_string(static_cast<double>(ratio - 1))).c_str() : "");
  return text;
}

}  // namespace

TEMPLATE_TEST_CASE("robustness: extreme-parameter matrix, Hookean-JKR", "[robustness]", float,
                   double) {
  using T = TestType;
  using law = cohesive::jkr_hooke<T>;
  int laws = 0;
  for (const ld k : stiffnesses)
    for (const ld nc : adhesions)
      for (const ld q : quality_factors) {
        robustness::verdict v;
        const law l = law::from_quality_factor(to<T>(k), to<T>(nc), to<T>(q), T(1));
        const ld scale = nc > 0 ? L(l.equilibrium_overlap()) : 1 / k;
        sweep(v, l, scale);
        sweep_restitution(v, l);
        if (nc == 0) v.require(l.equilibrium_overlap() == T(0), "N_c = 0 but δ_eq ≠ 0");
        // The minimum −N_c at δ = N_c/k.
        if (nc > 0) {
          const T el = l.elastic_force(l.pull_off_overlap());
          v.near(L(el), -nc, 16 * robustness::num<T>::eps() * (nc + 1e-30L),
                 "N_el(N_c/k) is not −N_c");
        }
        INFO(where<T>(k, nc, q) << ": " << v.message());
        CHECK(v.ok());
        CHECK(v.checks() > 300);  // (the sweep did run its invariants)
        ++laws;
      }
  CHECK(laws == 13 * 7 * 6);
}

TEMPLATE_TEST_CASE("robustness: extreme-parameter matrix, Hertzian-DMT", "[robustness]", float,
                   double) {
  using T = TestType;
  using law = cohesive::dmt_hertz<T>;
  for (const ld k : stiffnesses)
    for (const ld nc : adhesions)
      for (const ld q : quality_factors) {
        robustness::verdict v;
        // A finite Q needs N_c > 0 (SI 1 linearises about δ_eq); without adhesion the factory
        // says so, and the law is built with γ_n = sqrt(k_n/m)/Q instead.
        if (nc == 0) {
          CHECK_THROWS_AS(law::from_quality_factor(to<T>(k), T(0), to<T>(q), T(1)),
                          cohesive::invalid_parameter);
        }
        const law l = nc > 0 ? law::from_quality_factor(to<T>(k), to<T>(nc), to<T>(q), T(1))
                             : law(to<T>(k), T(0), to<T>(std::sqrt(k) / q));
        const ld scale = nc > 0 ? L(l.equilibrium_overlap()) : std::pow(1 / k, 2.0L / 3);
        sweep(v, l, scale);
        if (nc > 0)
          v.near(L(l.elastic_force(l.equilibrium_overlap())), 0,
                 16 * robustness::num<T>::eps() * nc, "N_el(δ_eq) is not 0");
        INFO(where<T>(k, nc, q) << ": " << v.message());
        CHECK(v.ok());
      }
}

TEMPLATE_TEST_CASE("robustness: extreme-parameter matrix, hysteretic Hookean-DMT",
                   "[robustness]", float, double) {
  using T = TestType;
  using law = cohesive::dmt_hooke_hysteretic<T>;
  int rejected = 0;
  for (const ld k : stiffnesses)
    for (const ld ratio : ratios)
      for (const ld nc : adhesions)
        for (const ld q : quality_factors) {
          const T kn = to<T>(k), kp = to<T>(k * ratio);
          if (!(kp > kn)) {
            // k'_n = (1 + 1e-9) k_n rounds to k_n in float: a clear error naming the field.
            try {
              (void)law::from_quality_factor(kn, kp, to<T>(nc), to<T>(q), T(1));
              FAIL("k'_n == k_n accepted");
            } catch (const cohesive::invalid_parameter& e) {
              CHECK(std::strcmp(e.field(), "unloading_stiffness") == 0);
              CHECK(std::string(e.what()).find("must exceed loading_stiffness") != std::string::npos);
            }
            ++rejected;
            continue;
          }
          robustness::verdict v;
          const law l = law::from_quality_factor(kn, kp, to<T>(nc), to<T>(q), T(1));
          const ld scale = nc > 0 ? nc / k : 1 / k;
          sweep(v, l, scale);
          sweep_restitution(v, l);
          INFO(where<T>(k, nc, q, ratio) << ": " << v.message());
          CHECK(v.ok());
        }
  // In double every k'_n/k_n of the matrix is representable; in float 1 + 1e-9 never is, and
  // 1 + 1e-6 is everywhere on this ladder.
  CHECK(rejected == (sizeof(T) == 4 ? 13 * 7 * 6 : 0));
}

TEMPLATE_TEST_CASE("robustness: the non-cohesive limit is continuous", "[robustness]", float,
                   double) {
  using T = TestType;
  const ld eps = robustness::num<T>::eps();
  for (const ld k : {1.0L, 1e6L, 1e12L}) {
    const T kn = to<T>(k);
    const cohesive::jkr_hooke<T> jkr0(kn, T(0), T(0));
    const cohesive::dmt_hertz<T> hertz0(kn, T(0), T(0));
    const cohesive::dmt_hooke_hysteretic<T> hyst0(kn, to<T>(2 * k), T(0), T(0));
    for (const ld x : {1e-3L, 1.0L, 10.0L}) {
      const T d = to<T>(x / k);  // the overlap where k δ = x m g
      ld previous_jkr = std::numeric_limits<ld>::infinity();
      for (const ld nc : {1e-4L, 1e-8L, 1e-12L, 1e-16L}) {
        INFO("k = " << static_cast<double>(k) << ", δ k/(m g) = " << static_cast<double>(x)
                    << ", N_c = " << static_cast<double>(nc));
        // Hookean-JKR: N − N(N_c = 0) = −sqrt(4 N_c k δ) → 0, monotonically.
        const cohesive::jkr_hooke<T> jkr(kn, to<T>(nc), T(0));
        const ld dj = std::fabs(L(jkr.elastic_force(d)) - L(jkr0.elastic_force(d)));
        CHECK(dj <= 2 * std::sqrt(nc * k * L(d)) * (1 + 16 * eps) + 8 * eps * k * L(d));
        CHECK(dj <= previous_jkr + 8 * eps * k * L(d));
        previous_jkr = dj;
        CHECK(L(jkr.equilibrium_overlap()) <= 4 * nc / k * (1 + 4 * eps));
        // Hertzian-DMT: the difference is N_c itself.
        const cohesive::dmt_hertz<T> hertz(kn, to<T>(nc), T(0));
        CHECK(std::fabs(L(hertz.elastic_force(d)) - L(hertz0.elastic_force(d))) <=
              nc * (1 + 16 * eps) + 16 * eps * std::fabs(L(hertz0.elastic_force(d))));
        CHECK(L(hertz.equilibrium_overlap()) <= std::pow(nc / k, 2.0L / 3) * (1 + 16 * eps));
        // Hysteretic: the band is N_c wide, so along any path the force moves by ≤ N_c.
        const cohesive::dmt_hooke_hysteretic<T> hyst(kn, to<T>(2 * k), to<T>(nc), T(0));
        typename cohesive::dmt_hooke_hysteretic<T>::history_type h{}, h0{};
        for (const ld f : {1.0L, 0.9L, 0.5L, 0.2L, 0.6L, 1.5L}) {
          const T df = to<T>(f * L(d));
          const ld n = L(hyst.force(df, T(0), T(0), h));
          const ld n0 = L(hyst0.force(df, T(0), T(0), h0));
          CHECK(std::fabs(n - n0) <= nc * (1 + 16 * eps) + 16 * eps * 2 * k * L(df));
        }
        CHECK(L(hyst.equilibrium_overlap()) <= nc / k * (1 + 4 * eps));
      }
      CHECK(previous_jkr <= 2 * std::sqrt(1e-16L * k * L(d)) * (1 + 16 * eps) + 8 * eps * k * L(d));
    }
  }
}

TEMPLATE_TEST_CASE("detail::select is c ? a : b bit for bit, for every value", "[robustness]",
                   float, double, long double) {
  // The hysteretic law's branch-free selects (math.hpp): exact on NaN (payload kept), ±inf, ±0,
  // subnormals and the extremes, for both choices.
  using S = TestType;
  using lim = std::numeric_limits<S>;
  const std::vector<S> values{S(0), -S(0), S(1), -S(2.5), lim::denorm_min(), -lim::min(),
                              lim::max(), lim::lowest(), lim::infinity(), -lim::infinity(),
                              lim::quiet_NaN(), -lim::quiet_NaN()};
  for (const S a : values)
    for (const S b : values)
      for (const bool c : {true, false}) {
        const S got = cohesive::detail::select(c, a, b), want = c ? a : b;
        CHECK(std::memcmp(&got, &want, sizeof(S) == 16 ? 10 : sizeof(S)) == 0);  // (x87: 10 bytes)
      }
}
