// Unit tests of cohesive::luding (Luding, Granular Matter 10 (2008) 235, Eq. 2-3; docs/models.md,
// "Luding's elasto-plastic adhesive law").
//
// The oracle is the paper's piecewise form written here in long double: k_2(δ_max) and
// δ_0 = (1 − k_1/k_2) δ_max as the paper writes them, the three-case force, and δ_max on the
// adhesive line found by bisection on "the unloading line passes through (δ, −k_c δ)" (exact
// update) or by the first-order formula with the previous k_2. Nothing of the header's
// precomputed slopes or its closed-form root is used. On top: geometric loop areas (shoelace),
// quasi-static drives integrated by trapezoids, the undamped collision as an energy balance
// along the straight branches with its sticking window found by bisection, and the lane kernels
// against the scalar ones bit for bit.
//
// Parameters: k_1 ∈ [1e-3, 1e9], k̂_2/k_1 − 1 ∈ [1e-2, 1e2], k_c/k_1 ∈ [1e-3, 1e2] (or 0),
// φ_f ∈ [1e-4, 0.5], R* ∈ [1e-7, 1]. Rounding of the kernel in T: the line k_1 δ − G x (x − δ)
// carries a few ε of k_1 δ + k_2 x (G = (k̂_2 − k_1)/δ* is derived through three roundings), so
// tolerances use 32 ε (k_1 δ + k̂_2 (x + δ) + k_c δ).
#include <catch2/catch.hpp>
#include <cohesive/batch.hpp>
#include <cohesive/collision.hpp>
#include <cohesive/detail/lanes.hpp>
#include <cohesive/dmt_hooke_hysteretic.hpp>
#include <cohesive/luding.hpp>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <type_traits>
#include <vector>

#include "oracles.hpp"
#include "test_helpers.hpp"

using cohesive::luding;
using cohesive::luding_update;
using oracle::real;

namespace {

struct draw {
  real k1, k2, kc, phi, r;
  real limit() const { return k2 / (k2 - k1) * phi * 2 * r; }  // δ*
};

template <class T>
draw draw_parameters(oracle::random_source& g, bool allow_zero_kc = true) {
  draw d;
  d.k1 = oracle::representable<T>(g.log_uniform(1e-3L, 1e9L));
  d.k2 = oracle::representable<T>(d.k1 * (1 + g.log_uniform(1e-2L, 1e2L)));
  d.kc = oracle::representable<T>(d.k1 * g.log_uniform(1e-3L, 1e2L));
  if (allow_zero_kc && g.chance(0.1L)) d.kc = 0;
  d.phi = oracle::representable<T>(g.log_uniform(1e-4L, 0.5L));
  d.r = oracle::representable<T>(g.log_uniform(1e-7L, 1.0L));
  return d;
}

template <class T>
luding<T> make_law(const draw& d, luding_update u = luding_update::exact, real gamma = 0) {
  return luding<T>(typename luding<T>::params{static_cast<T>(d.k1), static_cast<T>(d.k2),
                                              static_cast<T>(d.kc), static_cast<T>(d.phi),
                                              static_cast<T>(d.r), static_cast<T>(gamma), u});
}

/// The paper's law in long double (Eq. 2 and 3 as printed), with its own history.
struct paper_oracle {
  draw p;
  luding_update rule;
  real max_overlap = 0;

  real k2_of(real x) const {
    const real ls = p.limit();
    return x >= ls ? p.k2 : p.k1 + (p.k2 - p.k1) * x / ls;
  }
  real offset_of(real x) const { return (1 - p.k1 / k2_of(x)) * x; }  // δ_0
  /// The force the paper's three cases give at δ for a given (already loaded) δ_max.
  real line(real d, real x) const { return k2_of(x) * (d - offset_of(x)); }
  real move(real d) {
    if (!(d > 0)) {
      max_overlap = 0;
      return 0;
    }
    const real ls = p.limit();
    const real x = std::min(ls, std::max(max_overlap, d));
    if (d >= x) {  // loading: δ = δ_max (below δ*), or the elastic line beyond δ*
      max_overlap = x;
      return d <= ls ? p.k1 * d : line(d, ls);
    }
    const real f = line(d, x);
    if (f >= -p.kc * d) {
      max_overlap = x;
      return f;
    }
    if (rule == luding_update::first_order) {
      const real k = k2_of(x);
      max_overlap = (k + p.kc) / (k - p.k1) * d;
    } else {
      // the δ_max whose unloading line passes through (δ, −k_c δ): φ(δ) > 0 ≥ φ(x)
      const auto phi = [&](real y) { return line(d, y) + p.kc * d; };
      max_overlap = oracle::bisect(phi, d, x);
    }
    return -p.kc * d;
  }
};

template <class T>
real tolerance(const draw& p, real d, real x) {
  return 32 * oracle::eps<T>() * (p.k1 * d + p.k2 * (x + d) + p.kc * d) +
         4 * static_cast<real>(std::numeric_limits<T>::denorm_min());
}

/// Quasi-static drive from the present state at `from` to `to` in n steps: ∫ N dδ by trapezoids
/// (the work done ON the contact).
template <class T>
real drive(const luding<T>& law, typename luding<T>::history_type& h, real from, real to, int n) {
  real work = 0;
  real d_prev = oracle::representable<T>(from);
  real f_prev = static_cast<real>(law.force(static_cast<T>(d_prev), T(0), T(0), h));
  for (int i = 1; i <= n; ++i) {
    const real target = i == n ? to : from + (to - from) * static_cast<real>(i) / n;
    const real d = oracle::representable<T>(target);
    const real f = static_cast<real>(law.force(static_cast<T>(d), T(0), T(0), h));
    work += (f + f_prev) / 2 * (d - d_prev);
    d_prev = d;
    f_prev = f;
  }
  return work;
}

/// Shoelace area of a polygon (counter-clockwise positive).
real polygon_area(const std::vector<std::pair<real, real>>& v) {
  real a = 0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const auto& p = v[i];
    const auto& q = v[(i + 1) % v.size()];
    a += p.first * q.second - q.first * p.second;
  }
  return a / 2;
}

}  // namespace

// ---- the branches ---------------------------------------------------------------------------

TEMPLATE_TEST_CASE("luding: branch points, lines and junctions against the paper's Eq. 2-3",
                   "[luding]", float, double) {
  using T = TestType;
  oracle::random_source g(0x1d01);
  for (int set = 0; set < 300; ++set) {
    const draw p = draw_parameters<T>(g);
    const luding<T> law = make_law<T>(p);
    const real ls = p.limit();
    INFO("set " << set << ": k1 " << p.k1 << " k2 " << p.k2 << " kc " << p.kc << " phi " << p.phi
                << " R " << p.r);
    const real e = oracle::eps<T>();
    COHESIVE_CHECK_NEAR(law.plastic_limit(), ls, 8 * e * ls);
    // plastic overlap at the limit is φ_f 2R*; δ_0 and k_2 on the interpolation
    COHESIVE_CHECK_NEAR(law.plastic_overlap(static_cast<T>(ls)), p.phi * 2 * p.r, 16 * e * ls);
    COHESIVE_CHECK_NEAR(law.equilibrium_overlap(), p.phi * 2 * p.r, 4 * e * ls);
    const real x = oracle::representable<T>(ls * g.uniform(0.01L, 0.99L));
    paper_oracle o{p, luding_update::exact};
    COHESIVE_CHECK_NEAR(law.unloading_stiffness(static_cast<T>(x)), o.k2_of(x), 16 * e * p.k2);
    COHESIVE_CHECK_NEAR(law.unloading_stiffness(static_cast<T>(2 * ls)), p.k2, 16 * e * p.k2);
    COHESIVE_CHECK_NEAR(law.plastic_overlap(static_cast<T>(x)), o.offset_of(x), 16 * e * x);
    // the adhesive point δ_a and the pull-off, from the oracle's lines by bisection
    const real da = p.kc > 0 ? oracle::bisect([&](real d) { return o.line(d, x) + p.kc * d; },
                                              0, x)
                             : o.offset_of(x);
    COHESIVE_CHECK_NEAR(law.adhesive_overlap(static_cast<T>(x)), da, 16 * e * x);
    COHESIVE_CHECK_NEAR(law.pull_off_force(static_cast<T>(x)), p.kc * da, 16 * e * p.kc * x);
    const real da_star = oracle::bisect([&](real d) { return o.line(d, ls) + p.kc * d; }, 0, ls);
    COHESIVE_CHECK_NEAR(law.adhesion(), p.kc * da_star, 16 * e * p.kc * ls);
    COHESIVE_CHECK_NEAR(law.pull_off_force(), p.kc * da_star, 16 * e * p.kc * ls);
    COHESIVE_CHECK_NEAR(law.pull_off_overlap(), p.kc > 0 ? da_star : p.phi * 2 * p.r, 16 * e * ls);
    // pull-off grows with δ_max up to δ*, constant beyond
    CHECK(law.pull_off_force(static_cast<T>(x)) <= law.adhesion());
    CHECK(law.pull_off_force(static_cast<T>(3 * ls)) == law.adhesion());

    // A path: load to x, unload through δ_a down the adhesive line, reload to beyond δ*.
    typename luding<T>::history_type h{};
    const std::vector<real> waypoints = {x, da, da / 3, x * 1.0001L, ls, 1.7L * ls, ls, 0.2L * ls};
    real at = 0;
    real prev_force = 0;
    for (real to : waypoints) {
      const int n = 97;
      for (int i = 1; i <= n; ++i) {
        const real d = oracle::representable<T>(at + (to - at) * i / n);
        const real f = static_cast<real>(law.force(static_cast<T>(d), T(0), T(0), h));
        const real expected = o.move(d);
        const real tol = tolerance<T>(p, d, std::max(o.max_overlap, d));
        INFO("segment to " << to / ls << " δ*, step " << i << ", δ/δ* = " << d / ls);
        COHESIVE_CHECK_NEAR(f, expected, tol);
        COHESIVE_CHECK_NEAR(h.max_overlap, o.max_overlap, 64 * e * std::max(o.max_overlap, d));
        // the force is bounded by the loading envelope and the adhesive line
        CHECK(f <= std::max(p.k1 * d, o.line(d, ls)) + tol);
        CHECK(f >= -p.kc * d - tol);
        // continuity along the path (the branches join: steps are 1/97 of a segment)
        const real step_scale = std::max(p.k2, p.kc) * std::fabs(to - at) / n * 1.01L + 2 * tol;
        if (i > 1) CHECK(std::fabs(f - prev_force) <= step_scale);
        prev_force = f;
      }
      at = to;
    }
  }
}

TEMPLATE_TEST_CASE("luding: random overlap sequences follow the paper's law, both updates",
                   "[luding]", float, double) {
  using T = TestType;
  oracle::random_source g(0x1d02);
  for (int set = 0; set < 40; ++set) {
    const draw p = draw_parameters<T>(g);
    for (luding_update rule : {luding_update::exact, luding_update::first_order}) {
      const luding<T> law = make_law<T>(p, rule);
      paper_oracle o{p, rule};
      typename luding<T>::history_type h{};
      const real ls = p.limit();
      real d = 0, direction = 1;
      for (int step = 0; step < 4000; ++step) {
        if (g.chance(0.02L)) direction = -direction;
        d += direction * ls * g.log_uniform(1e-5L, 0.05L);
        if (g.chance(0.005L)) d = -ls * g.uniform();  // the contact ends now and then
        if (d > 2 * ls) direction = -1;
        const real dd = oracle::representable<T>(d);
        // the kernel and the oracle see the same δ_max before the step (no drift of T's history)
        o.max_overlap = static_cast<real>(h.max_overlap);
        const real expected = o.move(dd);
        const real f = static_cast<real>(law.force(static_cast<T>(dd), T(0), T(0), h));
        INFO("set " << set << " rule " << static_cast<int>(rule) << " step " << step
                    << " δ/δ* = " << dd / ls);
        COHESIVE_CHECK_NEAR(f, expected, tolerance<T>(p, std::fabs(dd), o.max_overlap + ls));
        COHESIVE_CHECK_NEAR(h.max_overlap, o.max_overlap,
                            64 * oracle::eps<T>() * (o.max_overlap + std::fabs(dd)) +
                                static_cast<real>(std::numeric_limits<T>::denorm_min()));
        if (!(dd > 0)) CHECK(h.max_overlap == T(0));
      }
    }
  }
}

// ---- energy -------------------------------------------------------------------------------

TEMPLATE_TEST_CASE("luding: a closed cycle dissipates the area of its loop", "[luding]", float,
                   double) {
  using T = TestType;
  oracle::random_source g(0x1d03);
  for (int set = 0; set < 60; ++set) {
    const draw p = draw_parameters<T>(g, false);
    const luding<T> law = make_law<T>(p);
    const real ls = p.limit();
    const real x0 = ls * g.uniform(0.05L, 0.95L);
    paper_oracle o{p, luding_update::exact};
    // The polygon by hand: P0 = (x0, k_1 x0) on the loading line; A0 its adhesive point; B a
    // point further down the adhesive line; C where the line through B (δ_max x1) meets the
    // loading line, at x1.
    const real k20 = o.k2_of(x0);
    const real a0 = (k20 - p.k1) * x0 / (k20 + p.kc);  // k_1 x0 + k20 (a − x0) = −k_c a
    const real b = a0 * g.uniform(0.1L, 0.9L);
    const real x1 = oracle::bisect([&](real y) { return o.line(b, y) + p.kc * b; }, b, x0);
    const std::vector<std::pair<real, real>> loop = {
        {x0, p.k1 * x0}, {a0, -p.kc * a0}, {b, -p.kc * b}, {x1, p.k1 * x1}};
    const real area = -polygon_area(loop);  // the path runs clockwise
    // and the first cycle from touch: the triangle O, P0, A0, back along the adhesive line
    const real triangle = -polygon_area({{0, 0}, {x0, p.k1 * x0}, {a0, -p.kc * a0}});
    INFO("set " << set);
    const real e = oracle::eps<T>();
    COHESIVE_CHECK_NEAR(law.loop_energy(static_cast<T>(x0)), triangle, 32 * e * triangle);
    typename luding<T>::history_type h{};
    const int n = 4000;
    (void)drive(law, h, 0, x0, n);
    real work = drive(law, h, x0, b, n);
    work += drive(law, h, b, x0, n);
    // exact: every segment of the path is straight and the trapezoids are exact on it, except
    // the two steps that straddle the corners A0 and x1 (error ≤ k̂_2 Δδ² each)
    const real step = x0 / n;
    const real tol = 4 * (p.k2 + p.kc) * step * step + 1e3L * e * (p.k2 + p.kc) * x0 * x0;
    COHESIVE_CHECK_NEAR(work, area, tol);
    CHECK(area > 0);
    // the state is back where it started
    COHESIVE_CHECK_NEAR(h.max_overlap, oracle::representable<T>(x0), 64 * e * x0);
  }
}

TEMPLATE_TEST_CASE("luding: separation work and hysteresis power against quasi-static drives",
                   "[luding]", float, double) {
  using T = TestType;
  oracle::random_source g(0x1d04);
  for (int set = 0; set < 60; ++set) {
    const draw p = draw_parameters<T>(g);
    const luding<T> law = make_law<T>(p);
    const real ls = p.limit();
    INFO("set " << set);
    const real e = oracle::eps<T>();
    // after loading to x (maybe beyond δ*), from an overlap d below it, pulled out to 0+
    const real x = ls * g.log_uniform(0.01L, 3.0L);
    typename luding<T>::history_type h{};
    (void)law.force(static_cast<T>(x), T(0), T(0), h);
    const real d = x * g.uniform(0.05L, 1.0L);
    (void)law.force(static_cast<T>(d), T(0), T(0), h);
    const T w = law.separation_work(static_cast<T>(d), h);
    typename luding<T>::history_type walk = h;
    const int n = 20000;
    const real work_on = drive(law, walk, d, d * 1e-9L, n);  // ∫ N dδ from d down to ~0
    const real scale = (p.k2 * x + p.kc * x) * x;
    COHESIVE_CHECK_NEAR(w, work_on, 4 * scale / n / n * 4 + 256 * e * scale);
    // the hysteresis power integrates to the loop energy along the first loading
    const real xl = std::min(x, ls * 0.999L);
    real dissipated = 0;
    typename luding<T>::history_type fresh{};
    for (int i = 0; i < n; ++i) {
      const real a = xl * i / n, b = xl * (i + 1) / n;
      // midpoint rule, rate 1: ∫ P dδ
      dissipated += static_cast<real>(law.hysteresis_power(static_cast<T>((a + b) / 2), T(1), fresh)) *
                    (b - a);
    }
    const real loop = static_cast<real>(law.loop_energy(static_cast<T>(xl)));
    COHESIVE_CHECK_NEAR(dissipated, loop, 1e-6L * loop + 256 * e * loop);
    // no power off the loading line
    (void)law.force(static_cast<T>(xl), T(0), T(0), fresh);
    CHECK(law.hysteresis_power(static_cast<T>(xl / 2), T(1), fresh) == T(0));
    CHECK(law.hysteresis_power(static_cast<T>(xl / 2), T(-1), fresh) == T(0));
    CHECK(law.hysteresis_power(static_cast<T>(2 * ls), T(1), fresh) == T(0));
    // well depth: from rest at φ_f 2R* after deep loading
    typename luding<T>::history_type deep{};
    (void)law.force(static_cast<T>(2 * ls), T(0), T(0), deep);
    COHESIVE_CHECK_NEAR(law.well_depth(),
                        law.separation_work(static_cast<T>(p.phi * 2 * p.r), deep),
                        64 * e * (p.k2 + p.kc) * ls * ls);
  }
}

// ---- the two updates -----------------------------------------------------------------------

TEST_CASE("luding: the two updates at a coarse step and in the limit of small steps", "[luding]") {
  using T = double;
  // k_1 = 1, k̂_2 = 5, k_c = 1/2, δ* = 1 (φ_f 2R* = 0.8)
  const draw p{1, 5, 0.5L, 0.4L, 1};
  const luding<T> exact = make_law<T>(p, luding_update::exact);
  const luding<T> first = make_law<T>(p, luding_update::first_order);
  REQUIRE(exact.plastic_limit() == Approx(1).epsilon(1e-15));
  // load to δ* / 2 (k_2 = 3): δ_a = 2·0.5/3.5 = 2/7; one step to δ_a/2 = 1/7
  const T x0 = 0.5, d1 = 1.0 / 7.0;
  typename luding<T>::history_type he{}, hf{};
  exact.force(x0, 0, 0, he);
  first.force(x0, 0, 0, hf);
  CHECK(exact.force(d1, 0.0, 0.0, he) == Approx(-0.5 / 7).epsilon(1e-14));
  CHECK(first.force(d1, 0.0, 0.0, hf) == Approx(-0.5 / 7).epsilon(1e-14));
  // exact: δ_max² − δ δ_max − (k_1 + k_c) δ δ*/(k̂_2 − k_1) = 0 → ½(1/7 + sqrt(1/49 + 6/28))
  const double root = 0.5 * (1.0 / 7 + std::sqrt(1.0 / 49 + 6.0 / 28));
  CHECK(he.max_overlap == Approx(root).epsilon(1e-14));
  // first order: (k_2 + k_c)/(k_2 − k_1) δ with k_2 = 3: 3.5/2 · 1/7 = 1/4
  CHECK(hf.max_overlap == Approx(0.25).epsilon(1e-14));
  CHECK(1 - hf.max_overlap / he.max_overlap == Approx(0.2029).margin(1e-4));  // 20.3% low
  // evaluated again at the same overlap: exact stays on −k_c δ, first order jumps to +½ k_c δ
  CHECK(exact.elastic_force(d1, he) == Approx(-0.5 / 7).epsilon(1e-13));
  CHECK(first.elastic_force(d1, hf) == Approx(0.25 / 7).epsilon(1e-13));

  // the same descent in N steps: first order converges to exact at first order in 1/N
  double previous_error = 0;
  for (int n : {10, 100, 1000, 10000}) {
    typename luding<T>::history_type a{}, b{};
    exact.force(x0, 0, 0, a);
    first.force(x0, 0, 0, b);
    const double da = 2.0 / 7.0;
    for (int i = 0; i <= n; ++i) {
      const double d = da - (da - d1) * i / n;
      exact.force(d, 0, 0, a);
      first.force(d, 0, 0, b);
    }
    CHECK(a.max_overlap == Approx(root).epsilon(1e-14));  // exact does not depend on the steps
    const double err = std::fabs(b.max_overlap - a.max_overlap) / a.max_overlap;
    INFO("n = " << n << ", relative error of first order " << err);
    CHECK(b.max_overlap <= a.max_overlap);
    if (previous_error > 0) CHECK(err == Approx(previous_error / 10).epsilon(0.1));
    previous_error = err;
  }
  CHECK(previous_error < 1e-4);
}

// ---- history, domain, extremes -----------------------------------------------------------

TEMPLATE_TEST_CASE("luding: the history resets when the contact ends, whatever the host does",
                   "[luding]", float, double) {
  using T = TestType;
  const luding<T> law(T(1e3), T(5e3), T(500), T(0.02), T(5e-4));
  const T ls = law.plastic_limit();
  for (T end : {T(0), T(-1e-9), -std::numeric_limits<T>::denorm_min(),
                std::numeric_limits<T>::quiet_NaN(), -std::numeric_limits<T>::infinity()}) {
    typename luding<T>::history_type h{};
    law.force(ls / 2, T(0), T(0), h);
    law.force(ls / 8, T(0), T(0), h);  // on the adhesive line
    REQUIRE(h.max_overlap > T(0));
    CHECK(law.force(end, T(1), T(1), h) == T(0));
    CHECK(h.max_overlap == T(0));
    // the next contact starts on the loading line: k_1 δ at touch, no tension
    CHECK(law.force(ls / 100, T(0), T(0), h) == T(1e3) * (ls / 100));
  }
  // engaged is δ > 0 and the law has no range
  CHECK(cohesive::interaction_range(law) == T(0));
  CHECK_FALSE(cohesive::acts_beyond_contact<luding<T>>);
  STATIC_REQUIRE(std::is_trivially_copyable<typename luding<T>::history_type>::value);
}

TEMPLATE_TEST_CASE("luding: NaN and infinite inputs give defined results", "[luding]", float,
                   double) {
  using T = TestType;
  const T inf = std::numeric_limits<T>::infinity(), nan = std::numeric_limits<T>::quiet_NaN();
  const luding<T> law(T(10), T(40), T(3), T(0.05), T(1e-3), T(2));
  typename luding<T>::history_type h{};
  CHECK(law.force(inf, T(0), T(1), h) == inf);
  CHECK(h.max_overlap == law.plastic_limit());
  h = {};
  CHECK(law.force(nan, T(1), T(1), h) == T(0));
  CHECK(h.max_overlap == T(0));
  CHECK(law.elastic_force(nan) == T(0));
  CHECK(law.elastic_force(-inf) == T(0));
  CHECK(law.elastic_force(inf) == inf);
  CHECK(law.separation_work(nan) == T(0));
  // a NaN history propagates (it is outside the domain)
  typename luding<T>::history_type bad{nan};
  CHECK(std::isnan(law.force(T(1e-4), T(0), T(1), bad)));
  // the dashpot is the plain product: finite rate, finite result
  typename luding<T>::history_type k{};
  const auto parts = law.force_parts(T(1e-5), T(3), T(0.5), k);
  CHECK(parts.damping == T(0.5) * T(2) * T(3));
  CHECK(parts.total == parts.elastic + parts.damping);
  CHECK(parts.elastic == T(10) * T(1e-5));
}

TEMPLATE_TEST_CASE("luding: stiff and extreme parameters", "[luding]", float, double) {
  using T = TestType;
  // k ~ 1e12 N/m, δ ~ 1e-12 m
  const luding<T> law(T(1e12), T(3e12), T(2e12), T(1e-9), T(5e-4));
  const T ls = law.plastic_limit();  // 1.5 · 1e-12
  CHECK(static_cast<real>(ls) == Approx(1.5e-12L).epsilon(1e-6));
  typename luding<T>::history_type h{};
  for (T d : {T(1e-13), T(5e-13), T(1e-12)}) {
    const T f = law.force(d, T(0), T(0), h);
    CHECK(f == T(1e12) * d);
    CHECK(std::isfinite(f));
  }
  // unload into tension and back: finite, bounded, continuous
  const T f_a = law.force(T(2e-13), T(0), T(0), h);
  CHECK(f_a == -(T(2e12) * T(2e-13)));
  CHECK(std::isfinite(law.separation_work(T(2e-13), h)));
  CHECK(law.adhesion() > T(0));
  CHECK(std::isfinite(law.recommended_time_step(T(1e-9))));
  // a law beyond the range of the type is refused, naming the field
  const T big = std::numeric_limits<T>::max() / T(4);
  CHECK_THROWS_AS(luding<T>(T(1), std::nextafter(T(1), T(2)), T(0), big, big),
                  cohesive::invalid_parameter);
}

TEMPLATE_TEST_CASE("luding: invalid parameters are named", "[luding]", float, double) {
  using T = TestType;
  using P = typename luding<T>::params;
  const P good{T(1), T(5), T(0.5), T(0.05), T(1e-3), T(0), luding_update::exact};
  CHECK(luding<T>::check(good).ok());
  const T nan = std::numeric_limits<T>::quiet_NaN(), inf = std::numeric_limits<T>::infinity();
  struct bad_case {
    P p;
    const char* field;
  };
  auto with = [&](auto f) {
    P p = good;
    f(p);
    return p;
  };
  const std::vector<bad_case> cases = {
      {with([&](P& p) { p.loading_stiffness = 0; }), "loading_stiffness"},
      {with([&](P& p) { p.loading_stiffness = nan; }), "loading_stiffness"},
      {with([&](P& p) { p.unloading_stiffness = T(1); }), "unloading_stiffness"},
      {with([&](P& p) { p.unloading_stiffness = T(0.5); }), "unloading_stiffness"},
      {with([&](P& p) { p.unloading_stiffness = inf; }), "unloading_stiffness"},
      {with([&](P& p) { p.adhesive_stiffness = T(-1); }), "adhesive_stiffness"},
      {with([&](P& p) { p.plastic_depth = 0; }), "plastic_depth"},
      {with([&](P& p) { p.effective_radius = T(-1); }), "effective_radius"},
      {with([&](P& p) { p.effective_radius = inf; }), "effective_radius"},
      {with([&](P& p) { p.damping = T(-1); }), "damping"},
      {with([&](P& p) { p.update = static_cast<luding_update>(7); }), "update"},
  };
  for (const bad_case& c : cases) {
    const cohesive::parameter_check r = luding<T>::check(c.p);
    INFO(r.message());
    CHECK(std::strcmp(r.field, c.field) == 0);
    CHECK_THROWS_AS(luding<T>(c.p), cohesive::invalid_parameter);
  }
  // k_c = 0 is valid: no adhesion, the law never pulls
  const luding<T> dry(T(1), T(5), T(0), T(0.05), T(1e-3));
  CHECK(dry.adhesion() == T(0));
  typename luding<T>::history_type h{};
  dry.force(T(1e-5), T(0), T(0), h);
  CHECK(dry.force(T(1e-7), T(0), T(0), h) == T(0));
  // the material form gives the same law as the fields
  const typename luding<T>::material m{T(1), T(5), T(0.5), T(0.05)};
  CHECK(luding<T>::check_material(m).ok());
  CHECK(luding<T>::at_radius(m, T(1e-3)).plastic_limit() == luding<T>(good).plastic_limit());
}

// ---- relation to the hysteretic Hookean-DMT law ----------------------------------------------

TEST_CASE("luding: unloading from δ* follows the hysteretic Hookean-DMT law's line", "[luding]") {
  // k_n ↔ k_1, k'_n ↔ k̂_2: up to δ* the loading lines agree and, from δ_max = δ*, so do the
  // unloading lines k̂_2 (δ − φ_f 2R*); they differ in the adhesive line (−k_c δ against
  // k_n δ − N_c) and beyond δ*, where Luding's law turns elastic and the hysteretic one stays
  // plastic.
  const double k1 = 2e3, k2 = 8e3, kc = 1e3, phi = 0.03, r = 1e-3;
  const luding<double> law(k1, k2, kc, phi, r);
  const cohesive::dmt_hooke_hysteretic<double> hyst(k1, k2, 1e9);  // N_c so large it never binds
  const double ls = law.plastic_limit();
  luding<double>::history_type h{};
  cohesive::dmt_hooke_hysteretic<double>::history_type hh{};
  for (int i = 1; i <= 100; ++i) {
    const double d = ls * i / 100;
    CHECK(law.force(d, 0.0, 0.0, h) == Approx(hyst.force(d, 0.0, 0.0, hh)).epsilon(1e-12));
  }
  for (double d = ls; d > law.pull_off_overlap() * 1.01; d -= 0.01 * ls) {
    const double f = law.force(d, 0.0, 0.0, h);
    CHECK(f == Approx(hyst.force(d, 0.0, 0.0, hh)).margin(1e-12 * k2 * ls));
    CHECK(f == Approx(k2 * (d - phi * 2 * r)).margin(1e-12 * k2 * ls));
  }
  // beyond δ*: elastic k̂_2 line against the plastic k_n line
  luding<double>::history_type h2{};
  cohesive::dmt_hooke_hysteretic<double>::history_type hh2{};
  law.force(ls, 0.0, 0.0, h2);
  hyst.force(ls, 0.0, 0.0, hh2);
  CHECK(law.force(1.5 * ls, 0.0, 0.0, h2) == Approx(k2 * (1.5 * ls - phi * 2 * r)));
  CHECK(hyst.force(1.5 * ls, 0.0, 0.0, hh2) == Approx(k1 * 1.5 * ls));
}

// ---- lanes -------------------------------------------------------------------------------

TEMPLATE_TEST_CASE("luding: lane kernels equal the scalar kernels bit for bit", "[luding][generic]",
                   float, double) {
  using S = TestType;
  using V = cohesive::detail::lanes<S>;
  constexpr std::size_t W = V::width;
  STATIC_REQUIRE(cohesive::detail::lane_law<luding<S>> ==
                 cohesive::detail::packet_info<S>::vectorised);
  for (luding_update rule : {luding_update::exact, luding_update::first_order}) {
    const luding<S> law(S(2e5), S(6e5), S(1e5), S(0.02), S(5e-4), S(30), rule);
    const S ls = law.plastic_limit();
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-0.3, 1.6), rate(-1, 1), small(-0.02, 0.02);
    std::vector<cohesive::luding_history<S>> scalar_h(W);
    cohesive::luding_history<V> lane_h{};
    S d[W];
    for (std::size_t k = 0; k < W; ++k) d[k] = static_cast<S>(u(rng)) * ls;
    for (int step = 0; step < 6000; ++step) {
      S v[W], m[W], out[W], el[W], damp[W], hist[W];
      for (std::size_t k = 0; k < W; ++k) {
        // mostly small moves (so that lanes travel along the adhesive line), sometimes jumps
        d[k] = step % 50 == 0 ? static_cast<S>(u(rng)) * ls : d[k] + static_cast<S>(small(rng)) * ls;
        v[k] = static_cast<S>(rate(rng));
        m[k] = S(0.5);
        hist[k] = scalar_h[k].max_overlap;
      }
      if (step % 13 == 0) d[0] = std::numeric_limits<S>::quiet_NaN();
      if (step % 17 == 0) d[W - 1] = ls;  // exactly at δ*
      lane_h.max_overlap = V::load(hist);
      const auto parts = law.force_parts(V::load(d), V::load(v), V::load(m), lane_h);
      parts.total.store(out);
      parts.elastic.store(el);
      parts.damping.store(damp);
      lane_h.max_overlap.store(hist);
      for (std::size_t k = 0; k < W; ++k) {
        auto copy = scalar_h[k];
        const auto sp = law.force_parts(d[k], v[k], m[k], scalar_h[k]);
        const S f = law.force(d[k], v[k], m[k], copy);
        CHECK(std::memcmp(&out[k], &sp.total, sizeof(S)) == 0);
        CHECK(std::memcmp(&el[k], &sp.elastic, sizeof(S)) == 0);
        CHECK(std::memcmp(&damp[k], &sp.damping, sizeof(S)) == 0);
        CHECK(std::memcmp(&hist[k], &scalar_h[k].max_overlap, sizeof(S)) == 0);
        CHECK(f == sp.total);
      }
    }
  }
}

TEMPLATE_TEST_CASE("luding: batch_force over an array of histories equals the scalar loop",
                   "[luding][generic]", float, double) {
  using S = TestType;
  const luding<S> law(S(2e5), S(6e5), S(1e5), S(0.02), S(5e-4), S(30));
  const S ls = law.plastic_limit();
  const std::size_t n = 37;  // packets and a tail
  std::vector<S> d(n), v(n), m(n, S(0.5)), f(n), scalar_f(n), flat(n);
  std::vector<cohesive::luding_history<S>> objects(n), scalar(n);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-0.2, 1.5), rate(-1, 1);
  for (int step = 0; step < 200; ++step) {
    for (std::size_t i = 0; i < n; ++i) {
      d[i] = static_cast<S>(u(rng)) * ls;
      v[i] = static_cast<S>(rate(rng));
      scalar_f[i] = law.force(d[i], v[i], m[i], scalar[i]);
    }
    cohesive::batch_force(law, n, d.data(), v.data(), m.data(), objects.data(), f.data());
    for (std::size_t i = 0; i < n; ++i) {
      CHECK(f[i] == scalar_f[i]);
      CHECK(objects[i].max_overlap == scalar[i].max_overlap);
    }
    cohesive::batch_force(law, n, d.data(), v.data(), m.data(), flat.data(), f.data());
    for (std::size_t i = 0; i < n; ++i) {  // the one-scalar history array, δ_max per contact
      CHECK(f[i] == scalar_f[i]);
      CHECK(flat[i] == scalar[i].max_overlap);
    }
  }
}

// ---- collisions ------------------------------------------------------------------------------

namespace {

/// Undamped head-on collision of two particles of mass m at speed v, by hand: the energy at
/// the deepest overlap, and what the straight branches return on the way out (trapezoids).
struct hand_collision {
  real k1, k2, kc, limit, m;
  real rebound_energy(real v) const {
    const real me = m / 2;
    const real kinetic = me * v * v / 2;
    // deepest overlap x on the loading line (capped at δ*); the elastic excess beyond δ* comes
    // back in full on the way down the same line
    const real plastic_capacity = k1 * limit * limit / 2;
    const real x = kinetic <= plastic_capacity ? v * std::sqrt(me / k1) : limit;
    const real k2x = k1 + (k2 - k1) * x / limit;
    const real a = (k2x - k1) * x / (k2x + kc);  // where the unloading line meets −k_c δ
    const real returned_line = (k1 * x + (-kc * a)) / 2 * (x - a);
    const real returned_adhesive = (-kc * a) / 2 * a;
    const real excess = kinetic - k1 * x * x / 2;  // stored beyond δ*, returned
    return excess + returned_line + returned_adhesive;
  }
};

}  // namespace

TEST_CASE("luding: the undamped sticking window, both edges, against an energy balance",
          "[luding][collision]") {
  // k_1 = 1000 N/m, k̂_2/k_1 = 5, k_c/k_1 = 0.5, particles of radius 1 mm and ρ = 2500 kg/m³
  // (R* = 0.5 mm), φ_f = 0.02: the window is 0.259 … 0.361 m/s.
  const double rad = 1e-3, rho = 2500, m = rho * 4.0 / 3.0 * 3.14159265358979323846 * rad * rad * rad;
  const luding<double> law(1000, 5000, 500, 0.02, rad / 2);
  const real mr = static_cast<real>(m);
  const hand_collision hand{1000, 5000, 500, static_cast<real>(law.plastic_limit()), mr};
  // the edges of {v : rebound energy < 0} by bisection on the hand balance
  const real ls = hand.limit, v_unit = ls * std::sqrt(1000 / (mr / 2));
  const real v_low = oracle::bisect([&](real v) { return -hand.rebound_energy(v); }, 0.5L * v_unit,
                                    0.8L * v_unit);
  const real v_high = oracle::bisect([&](real v) { return hand.rebound_energy(v); }, 0.8L * v_unit,
                                     2 * v_unit);
  // in closed form: k_2 = 4 k_1 at the lower edge (δ_max = 3δ*/4) and ½ m_eff v² = loop(δ*)
  COHESIVE_CHECK_NEAR(v_low, 0.75L * v_unit, 1e-12L * v_unit);
  COHESIVE_CHECK_NEAR(v_low, 0.2591L, 1e-4L);
  COHESIVE_CHECK_NEAR(v_high, 0.3609L, 1e-4L);
  const real loop_star = static_cast<real>(law.loop_energy(law.plastic_limit()));
  COHESIVE_CHECK_NEAR(mr / 4 * v_high * v_high, loop_star, 1e-12L * loop_star);

  cohesive::critical_velocity_options o;
  o.scan_min = 0.3;  // natural velocity δ* sqrt(k_1/m) = 0.244 m/s
  o.scan_max = 3;
  o.points_per_decade = 30;
  o.relative_tolerance = 1e-8;
  {
    const cohesive::critical_velocity_result res = cohesive::critical_velocity(law, m, o);
    REQUIRE(res.thresholds.size() == 2);
    CHECK_FALSE(res.thresholds[0].sticks_below);  // rebounds below the window
    CHECK(res.thresholds[1].sticks_below);
    CHECK(res.regime == cohesive::sticking_regime::never_sticks);
    COHESIVE_CHECK_NEAR(res.thresholds[0].velocity, v_low, 1e-6L * v_low);
    COHESIVE_CHECK_NEAR(res.thresholds[1].velocity, v_high, 1e-6L * v_high);
  }
  // With the default scan (3 points per decade over 1e-4 … 1e4 natural velocities): the
  // window, a factor 1.39 wide, falls between grid points, and the golden-section search at
  // the grid's dip in the escape margin finds it.
  {
    const cohesive::critical_velocity_result res = cohesive::critical_velocity(law, m);
    REQUIRE(res.thresholds.size() == 2);
    CHECK(res.regime == cohesive::sticking_regime::never_sticks);
    COHESIVE_CHECK_NEAR(res.thresholds[0].velocity, v_low, 1e-6L * v_low);
    COHESIVE_CHECK_NEAR(res.thresholds[1].velocity, v_high, 1e-6L * v_high);
    cohesive::critical_velocity_options grid_only;
    grid_only.window_searches = 0;
    CHECK(cohesive::critical_velocity(law, m, grid_only).thresholds.empty());  // the grid misses it
  }
  // The first-order update: collide commits the history after each accepted step, so the
  // result depends on those steps (a force jump after every commit on the adhesive line); the
  // window is found, its edges within 1% of the exact ones.
  {
    const luding<double> l(
        luding<double>::params{1000, 5000, 500, 0.02, rad / 2, 0, luding_update::first_order});
    const cohesive::critical_velocity_result res = cohesive::critical_velocity(l, m, o);
    REQUIRE(res.thresholds.size() == 2);
    const double low = res.thresholds[0].velocity, high = res.thresholds[1].velocity;
    INFO("first order: " << low << " … " << high);
    CHECK(std::fabs(low / static_cast<double>(v_low) - 1) < 1e-2);
    CHECK(std::fabs(high / static_cast<double>(v_high) - 1) < 1e-2);
    CHECK(std::fabs(low / static_cast<double>(v_low) - 1) > 1e-4);  // and not equal to them
  }
  // restitution outside the window against the hand balance
  for (double f : {0.1, 0.5, 0.7, 1.1, 1.6, 3.0, 10.0}) {
    const double v = f * static_cast<double>(v_unit);
    const cohesive::collision_outcome out = cohesive::collide(law, m, v);
    const real vr = static_cast<real>(v);
    const real e2 = hand.rebound_energy(vr) / (mr / 4 * vr * vr);
    INFO("v = " << v);
    REQUIRE_FALSE(out.stuck);
    COHESIVE_CHECK_NEAR(out.restitution, std::sqrt(e2), 1e-7L);
    COHESIVE_CHECK_NEAR(out.max_overlap, law.max_overlap(m, v), 1e-8L * static_cast<real>(out.max_overlap));
  }
  for (double f : {0.76, 0.9, 1.04}) {
    const cohesive::collision_outcome out = cohesive::collide(law, m, f * static_cast<double>(v_unit));
    CHECK(out.stuck);
  }
}

TEST_CASE("luding: random parameter sets, the window exists exactly where the paper's "
          "condition says", "[luding][collision]") {
  oracle::random_source g(0x1d05);
  for (int set = 0; set < 6; ++set) {
    const real k1 = g.log_uniform(1e-2L, 1e6L), ratio = 1 + g.log_uniform(0.5L, 20.0L);
    const real kc = k1 * g.log_uniform(0.05L, 5.0L);
    const real k2 = k1 * ratio;
    const real m = g.log_uniform(1e-9L, 1.0L);
    const luding<double> law(static_cast<double>(k1), static_cast<double>(k2),
                             static_cast<double>(kc), static_cast<double>(g.uniform(0.01L, 0.2L)),
                             static_cast<double>(g.log_uniform(1e-5L, 1e-1L)));
    const hand_collision hand{k1, static_cast<real>(law.unloading_stiffness()), kc,
                              static_cast<real>(law.plastic_limit()), m};
    // sticks after loading to δ* when k_c (k̂_2 − k_1)² > k_1² (k̂_2 + k_c)
    const bool window = kc * (k2 - k1) * (k2 - k1) > k1 * k1 * (k2 + kc);
    cohesive::critical_velocity_options o;
    o.scan_min = 0.05;
    o.scan_max = 20;
    o.points_per_decade = 40;
    const auto res = cohesive::critical_velocity(law, static_cast<double>(m), o);
    INFO("set " << set << " k2/k1 " << ratio << " kc/k1 " << kc / k1);
    const real v_unit = hand.limit * std::sqrt(k1 / (m / 2));
    if (!window) {
      CHECK(res.thresholds.empty());
      continue;
    }
    REQUIRE(res.thresholds.size() == 2);
    // lower edge: k_2 solves k_c (k_2 − k_1)² = k_1² (k_2 + k_c), δ_max/δ* = (k_2 − k_1)/(k̂_2 − k_1)
    const real k2_low =
        oracle::bisect([&](real k) { return kc * (k - k1) * (k - k1) - k1 * k1 * (k + kc); }, k1,
                       k2);
    const real v_low = (k2_low - k1) / (k2 - k1) * v_unit;
    // the same in closed form: k_2 = 2 k_1 + k_1²/k_c at the lower edge
    COHESIVE_CHECK_NEAR(v_low, (1 + k1 / kc) / (k2 / k1 - 1) * v_unit, 1e-12L * v_low);
    const real v_high = oracle::bisect([&](real v) { return hand.rebound_energy(v); }, v_unit,
                                       100 * v_unit);
    COHESIVE_CHECK_NEAR(res.thresholds[0].velocity, v_low, 1e-6L * v_low);
    COHESIVE_CHECK_NEAR(res.thresholds[1].velocity, v_high, 1e-6L * v_high);
  }
}
