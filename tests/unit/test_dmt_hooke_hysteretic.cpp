// Unit tests of cohesive::dmt_hooke_hysteretic (SI 2 and Fig. S2; docs/models.md, "Hysteretic
// Hookean-DMT").
//
// The law is judged against an independent formulation written here, the "play operator":
// the present unloading/reloading line (slope k'_n) meets the loading line N = k_n δ at an
// anchor δ_a; a move to δ drags δ_a into [δ, δ + w], w = N_c/(k'_n − k_n), and
// N = k_n δ − (k'_n − k_n)(δ_a − δ). Dragging up is loading (δ_a = δ = δ_max), dragging down
// is the adhesive line (δ_a − w = δ = δ_min), in between the pair sits on an
// unloading/reloading line: the same three lines and the same δ_min/δ_max relations as SI 2,
// with no δ_0 and no clamp. On top: the scripted path A…J of Fig. S2, random sequences of
// 10^5 steps, closed loops (no energy created), and each closed form against a numerical
// oracle (bisection on the kernel's behaviour, a quasi-static drive integrated by trapezoids,
// RK4 collisions and oscillations).
//
// Parameters: k_n ∈ [1e-6, 1e7] (13 decades), k'_n/k_n − 1 ∈ [1e-2, 1e2], N_c ∈ [1e-3, 1e4]
// (7 decades), m ∈ [1e-4, 1e4]. Rounding of the kernel in T: loading k_n δ (½ ε), the offset
// δ_0 = (k'−k)/k' · δ (+ N_c/k') (≤ 2 ε δ_0), the unloading line k'(δ − δ_0) (≤ 2 ε k'|δ_0| +
// ε k' δ); the clamp is exact. Hence |N − N_exact| ≤ 3 ε S with
// S = k' δ + k' |δ_0| + k δ + N_c; tolerances below use c = 8 to cover a tie (a bound active in
// one precision and not in the other) carrying up to one more such error in δ_0.
#include <catch2/catch.hpp>
#include <cohesive/dmt_hooke_hysteretic.hpp>

#include <cmath>
#include <limits>
#include <type_traits>
#include <vector>

#include "oracles.hpp"
#include "test_helpers.hpp"

using cohesive::dmt_hooke_hysteretic;
using cohesive::hysteretic_branch;
using oracle::real;

namespace {

constexpr int samples = 200;
constexpr int dynamic_samples = 24;  // per ODE check (unoptimised builds are slow)

struct draw {
  real k, kp, nc, m;
  real width() const { return nc / (kp - k); }  // w = N_c/(k'_n − k_n): δ_max − δ_min
  /// δ_max beyond which unloading reaches zero force on the adhesive line, N_c k'/(k (k' − k)).
  real deep() const { return nc * kp / (k * (kp - k)); }
};

template <class T>
draw draw_parameters(oracle::random_source& r) {
  draw d;
  d.k = oracle::representable<T>(r.log_uniform(1e-6L, 1e7L));
  d.kp = oracle::representable<T>(d.k * (1 + r.log_uniform(1e-2L, 1e2L)));
  d.nc = oracle::representable<T>(r.log_uniform(1e-3L, 1e4L));
  d.m = oracle::representable<T>(r.log_uniform(1e-4L, 1e4L));
  return d;
}

template <class T>
dmt_hooke_hysteretic<T> make_law(const draw& p, real gamma = 0) {
  return dmt_hooke_hysteretic<T>(static_cast<T>(p.k), static_cast<T>(p.kp), static_cast<T>(p.nc),
                                 static_cast<T>(gamma));
}

const char* name(hysteretic_branch b) {
  switch (b) {
    case hysteretic_branch::loading: return "loading";
    case hysteretic_branch::unloading: return "unloading";
    case hysteretic_branch::adhesive: return "adhesive";
  }
  return "?";
}

/// The play-operator form of SI 2 (see the top of this file).
struct play_oracle {
  real k, kp, nc;
  real anchor = 0;  // δ_a; a fresh contact has δ_a = 0, so the first move drags it up

  real width() const { return nc / (kp - k); }
  /// The branch a move to δ lands on, judged before moving.
  hysteretic_branch classify(real d) const {
    if (d >= anchor) return hysteretic_branch::loading;
    if (d <= anchor - width()) return hysteretic_branch::adhesive;
    return hysteretic_branch::unloading;
  }
  /// The present line's force at δ, unclipped (for margins).
  real line(real d) const { return k * d - (kp - k) * (anchor - d); }
  real move(real d) {
    if (!(d > 0)) {
      anchor = 0;
      return 0;
    }
    anchor = std::min(std::max(anchor, d), d + width());
    return k * d - (kp - k) * (anchor - d);
  }
};

/// Rounding scale of the kernel at δ with offset δ_0 (see the top of the file).
real rounding_scale(const draw& p, real d, real offset) {
  return p.kp * std::fabs(d) + p.kp * std::fabs(offset) + p.k * std::fabs(d) + p.nc;
}

/// A quasi-static drive of a law from its present state at δ_from to δ_to in n equal steps:
/// returns ∫ N dδ along the path by the trapezoid rule (the work done ON the contact) and
/// updates the history; `min_force`, when given, takes the least force met.
template <class Law>
real drive(const Law& law, typename Law::history_type& h, real from, real to, int n,
           real* min_force = nullptr) {
  using S = typename Law::scalar_type;
  real work = 0;
  real d_prev = static_cast<real>(static_cast<S>(from));
  real n_prev = static_cast<real>(law.force(static_cast<S>(d_prev), S(0), S(0), h));
  if (min_force) *min_force = std::min(*min_force, n_prev);
  for (int i = 1; i <= n; ++i) {
    // The last point is `to` itself (interpolating would round a tiny 0+ end point to 0).
    const real target =
        i == n ? to : from + (to - from) * static_cast<real>(i) / static_cast<real>(n);
    const real d = static_cast<real>(static_cast<S>(target));
    const real f = static_cast<real>(law.force(static_cast<S>(d), S(0), S(0), h));
    if (min_force) *min_force = std::min(*min_force, f);
    work += (f + n_prev) / 2 * (d - d_prev);
    d_prev = d;
    n_prev = f;
  }
  return work;
}

/// The kernel's history in long double, for handing a state from T to the long double law.
template <class T>
typename dmt_hooke_hysteretic<real>::history_type widen(
    const typename dmt_hooke_hysteretic<T>::history_type& h) {
  return {static_cast<real>(h.unloading_offset)};
}

}  // namespace

// ---- the path of Fig. S2 ------------------------------------------------------------------

TEMPLATE_TEST_CASE("dmt_hooke_hysteretic: the path A…J of Fig. S2, segment by segment",
                   "[dmt_hooke_hysteretic][fig_s2]", float, double, long double) {
  using T = TestType;
  // Waypoints in units of w = N_c/(k'−k), chosen to look like the sketch: C at δ = w (where
  // the pull-off force first reaches N_c); loading A→B→C→D→E to δ_E = 4w; unloading E→F on the
  // line of slope k'; either back F→E and on along the loading line E→H, or on down F→G to
  // δ_min = δ_E − w = 3w (SI 2's "CFG"), along the adhesive line G→I, then reloading I→J→D
  // on a new line of slope k' that meets the loading line at δ_D = δ_I + w = 3w < δ_E, and on
  // along the loading line beyond D. Plus a shallow loading to B (below C) whose unloading
  // never reaches the adhesive line: pull-off (k'−k) δ_B < N_c.
  struct segment {
    const char* label;
    real to;                   // in units of w
    hysteretic_branch branch;  // of every point inside the segment
    bool corner_at_end;        // the end is where two lines meet (branch() there is a tie)
    int line;                  // 0 loading, 1 unloading from the last turn, 2 adhesive
  };
  const std::vector<segment> reload_before_g = {
      {"AB", 0.5L, hysteretic_branch::loading, false, 0},
      {"BC", 1, hysteretic_branch::loading, false, 0},
      {"CD", 3, hysteretic_branch::loading, false, 0},
      {"DE", 4, hysteretic_branch::loading, false, 0},
      {"EF", 3.5L, hysteretic_branch::unloading, false, 1},
      {"FE", 4, hysteretic_branch::unloading, true, 1},
      {"EH", 5, hysteretic_branch::loading, false, 0}};
  const std::vector<segment> through_g_i_j_d = {
      {"ABCDE", 4, hysteretic_branch::loading, false, 0},
      {"EF", 3.5L, hysteretic_branch::unloading, false, 1},
      {"FG", 3, hysteretic_branch::unloading, true, 1},
      {"GI", 2, hysteretic_branch::adhesive, false, 2},
      {"IJ", 2.5L, hysteretic_branch::unloading, false, 1},
      {"JD", 3, hysteretic_branch::unloading, true, 1},
      {"D on", 3.5L, hysteretic_branch::loading, false, 0}};
  const std::vector<segment> down_the_adhesive_line = {
      {"ABCDE", 4, hysteretic_branch::loading, false, 0},
      {"EG", 3, hysteretic_branch::unloading, true, 1},
      {"GI and on to 0+", 1e-9L, hysteretic_branch::adhesive, false, 2}};
  const std::vector<segment> shallow = {
      {"AB", 0.5L, hysteretic_branch::loading, false, 0},
      {"B down to 0+", 1e-9L, hysteretic_branch::unloading, false, 1}};

  oracle::random_source r(0x3c01);
  for (int set = 0; set < 8; ++set) {
    // First the sketch's proportions (k' = 3k, unit k and N_c), then random scales.
    draw p = draw_parameters<T>(r);
    if (set == 0) p = {1, 3, 1, 1};
    if (set == 1) p.kp = oracle::representable<T>(p.k * 1.05L);  // a nearly reversible law
    const dmt_hooke_hysteretic<T> law = make_law<T>(p);
    const real w = p.width();
    for (const std::vector<segment>* path :
         {&reload_before_g, &through_g_i_j_d, &down_the_adhesive_line, &shallow}) {
      typename dmt_hooke_hysteretic<T>::history_type h{};
      // The last turning point and the force there, from the expected line (not the kernel).
      real d = 0, turn = 0, turn_force = 0, expected = 0;
      real largest = 0;
      for (const segment& s : *path) {
        const real start = d;
        const int steps = 64;
        for (int i = 1; i <= steps; ++i) {
          const real target = start + (s.to - start / w) * w * static_cast<real>(i) / steps;
          const real x = oracle::representable<T>(target);
          largest = std::max(largest, x);
          INFO("parameter set " << set << ", segment " << s.label << ", step " << i
                                << ", δ/w = " << x / w);
          if (!(i == steps && s.corner_at_end)) {
            const hysteretic_branch b = law.branch(static_cast<T>(x), h);
            INFO("branch " << name(b) << ", expected " << name(s.branch));
            CHECK(b == s.branch);
          }
          const real n = static_cast<real>(law.force(static_cast<T>(x), T(0), T(0), h));
          if (s.line == 0) expected = p.k * x;
          if (s.line == 1) expected = turn_force + p.kp * (x - turn);
          if (s.line == 2) expected = p.k * x - p.nc;
          const real tol = (8 * oracle::eps<T>() + 8 * oracle::eps<real>()) *
                           (p.kp * (x + largest) + p.nc);
          COHESIVE_CHECK_NEAR(n, expected, tol);
          // Always between the adhesive and the loading line.
          CHECK(n >= p.k * x - p.nc - tol);
          CHECK(n <= p.k * x + tol);
          d = x;
        }
        // The end of this segment is the turning point of the next one.
        turn = d;
        turn_force = expected;
      }
    }
    INFO("parameter set " << set);
    // Named points, from SI 2's formulas: δ_min after E, δ_D after I, the two pull-offs. In T:
    // the argument's rounding, N_c/(k'−k) (two roundings, k'−k of exact values is one) and
    // the sum: ≤ 2 ε (4w + w).
    COHESIVE_CHECK_NEAR(law.minimum_overlap(static_cast<T>(4 * w)), 3 * w, 10 * oracle::eps<T>() * w);
    COHESIVE_CHECK_NEAR(law.reloading_overlap(static_cast<T>(2 * w)), 3 * w, 10 * oracle::eps<T>() * w);
    COHESIVE_CHECK_NEAR(law.pull_off_force(static_cast<T>(4 * w)), p.nc, 4 * oracle::eps<T>() * p.nc);
    COHESIVE_CHECK_NEAR(law.pull_off_force(static_cast<T>(w / 2)), p.nc / 2,
                        4 * oracle::eps<T>() * p.nc);
  }
}

// ---- random sequences -----------------------------------------------------------------------

namespace {

/// Random overlap sequences: runs of small moves in a persistent direction (log-uniform step
/// sizes over five decades of w), occasional jumps, occasional loss of contact (δ ≤ 0 or NaN).
struct sequence_generator {
  oracle::random_source r;
  real w;
  real d = 0;
  real direction = 1;
  bool continuous = true;  // whether the last move was a small, continuous one
  sequence_generator(std::uint64_t seed, real width) : r(seed), w(width) {}
  real next() {
    continuous = true;
    const real u = r.uniform();
    if (u < 0.0005L) {  // contact loss by a jump to δ ≤ 0 or NaN
      continuous = false;
      d = r.chance(0.2L) ? std::numeric_limits<real>::quiet_NaN() : -r.uniform() * w;
      return d;
    }
    if (u < 0.0015L || !(d > 0)) {  // a jump, and a new contact after a loss
      continuous = false;
      d = r.uniform(0, 12) * w;
      return d;
    }
    if (r.chance(0.02L)) direction = -direction;
    d += direction * r.log_uniform(1e-6L, 1e-1L) * w;  // may cross δ = 0: a continuous loss
    if (d > 12 * w) direction = -1;
    if (!(d > 0)) direction = 1;
    return d;
  }
};

}  // namespace

TEMPLATE_TEST_CASE("dmt_hooke_hysteretic: 10^5-step random sequences: continuous, bounded, "
                   "consistent with the play-operator form", "[dmt_hooke_hysteretic][sequence]",
                   float, double, long double) {
  using T = TestType;
  oracle::random_source pr(0x3c02);
  for (int run = 0; run < 2; ++run) {
    const draw p = draw_parameters<T>(pr);
    const dmt_hooke_hysteretic<T> law = make_law<T>(p);
    play_oracle ref{p.k, p.kp, p.nc};
    sequence_generator gen(0x3c10 + static_cast<std::uint64_t>(run), p.width());
    typename dmt_hooke_hysteretic<T>::history_type h{};
    real d_prev = 0, n_prev = 0;
    int mismatches = 0, branch_checked = 0, continuity_checked = 0;
    real worst = 0;  // largest |N − N_ref| / (ε_T S)
    for (int step = 0; step < 100000; ++step) {
      const real target = gen.next();
      const T x = static_cast<T>(target);
      const real d = static_cast<real>(x);
      if (!(d > 0)) {  // NaN or δ ≤ 0: no force and a fresh history
        const real n = static_cast<real>(law.force(x, T(0), T(0), h));
        ref.move(d);
        if (n != 0 || h.unloading_offset != T(0)) ++mismatches;
        d_prev = d;
        n_prev = 0;
        continue;
      }
      const real tol = (8 * oracle::eps<T>() + 8 * oracle::eps<real>()) *
                       rounding_scale(p, d, static_cast<real>(h.unloading_offset));
      // branch() before the update against the oracle's classification, away from ties.
      const hysteretic_branch b = law.branch(x, h);
      const hysteretic_branch expected_branch = ref.classify(d);
      const real margin_load = ref.line(d) - p.k * d;
      const real margin_adhesive = ref.line(d) - (p.k * d - p.nc);
      bool ok = true;
      if (std::fabs(margin_load) > tol && std::fabs(margin_adhesive) > tol) {
        ++branch_checked;
        ok = b == expected_branch;
      }
      const real n = static_cast<real>(law.force(x, T(0), T(0), h));
      const real n_ref = ref.move(d);
      const real offset = static_cast<real>(h.unloading_offset);
      const real t = std::max(tol, (8 * oracle::eps<T>() + 8 * oracle::eps<real>()) *
                                       rounding_scale(p, d, offset));
      worst = std::max(worst, std::fabs(n - n_ref) / (oracle::eps<T>() * rounding_scale(p, d, offset)));
      // The play operator's force.
      ok = ok && std::fabs(n - n_ref) <= t;
      // Between the adhesive and the loading line.
      ok = ok && n >= p.k * d - p.nc - t && n <= p.k * d + t;
      // Continuous where δ moved continuously: the jump is bounded by the steepest line.
      if (gen.continuous && d_prev > 0) {
        ++continuity_checked;
        ok = ok && std::fabs(n - n_prev) <= p.kp * std::fabs(d - d_prev) + 2 * t;
      }
      // The history: the point lies on the new unloading/reloading line, whose offset is the
      // oracle's (1 − k/k') δ_a; evaluating again changes nothing (beyond rounding).
      ok = ok && std::fabs(offset - (1 - p.k / p.kp) * ref.anchor) <= t / p.kp;
      ok = ok && std::fabs(static_cast<real>(law.elastic_force(x, h)) - n) <= t;
      typename dmt_hooke_hysteretic<T>::history_type again = h;
      ok = ok && std::fabs(static_cast<real>(law.force(x, T(0), T(0), again)) - n) <= t;
      ok = ok && std::fabs(static_cast<real>(again.unloading_offset) - offset) <= t / p.kp;
      if (!ok && ++mismatches < 5) {
        INFO("run " << run << ", step " << step << ", δ/w " << d / p.width() << ", N " << n
                    << ", oracle " << n_ref << ", previous N " << n_prev << ", branch "
                    << name(b) << ", oracle's " << name(expected_branch));
        CHECK(ok);
      }
      d_prev = d;
      n_prev = n;
    }
    INFO("run " << run << ": branch checked " << branch_checked << ", continuity checked "
                << continuity_checked << ", worst |N − N_ref|/(ε S) " << worst);
    CHECK(mismatches == 0);
    CHECK(worst <= 8);  // measured: below 1 in all three precisions
    // Ties (|margin| within rounding, where branch() may go either way) are skipped: about
    // 0.1% of the steps in double, up to 15% in float, where the small steps along the loading
    // line (down to 1e-6 w) move the line by less than float's rounding.
    CHECK(branch_checked > 80000);
    CHECK(continuity_checked > 99000);
  }
}

TEST_CASE("dmt_hooke_hysteretic: float agrees with double along random sequences",
          "[dmt_hooke_hysteretic][precision]") {
  oracle::random_source pr(0x3c03);
  for (int run = 0; run < 2; ++run) {
    const draw p = draw_parameters<float>(pr);
    const dmt_hooke_hysteretic<float> lf = make_law<float>(p);
    const dmt_hooke_hysteretic<double> ld = make_law<double>(p);
    sequence_generator gen(0x3c20 + static_cast<std::uint64_t>(run), p.width());
    dmt_hooke_hysteretic<float>::history_type hf{};
    dmt_hooke_hysteretic<double>::history_type hd{};
    real worst = 0;
    int failures = 0;
    for (int step = 0; step < 100000; ++step) {
      const float x = static_cast<float>(gen.next());
      const real nf = static_cast<real>(lf.force(x, 0.0f, 0.0f, hf));
      const real nd = static_cast<real>(ld.force(static_cast<double>(x), 0.0, 0.0, hd));
      // |N_f − N_d| ≤ 8 ε_f S + 8 ε_d S, S = k'δ + k'|δ_0| + kδ + N_c: 3 ε from each kernel's
      // evaluation, up to 3 ε more carried in a δ_0 that a tie set in one precision and kept
      // in the other (see the top of the file), and margin. The error is relative to S, not
      // to N: k'(δ − δ_0) cancels on every unloading line near its zero.
      const real s = rounding_scale(p, static_cast<real>(x), static_cast<real>(hd.unloading_offset));
      const real err = std::fabs(nf - nd);
      if (std::isnan(static_cast<real>(x))) continue;
      worst = std::max(worst, err / (oracle::eps<float>() * s));
      if (!(err <= (8 * oracle::eps<float>() + 8 * oracle::eps<double>()) * s) && ++failures < 5) {
        INFO("run " << run << ", step " << step << ", N_f " << nf << ", N_d " << nd);
        CHECK(false);
      }
    }
    INFO("largest |N_f − N_d| / (ε_f S) " << worst);
    CHECK(failures == 0);
    CHECK(worst <= 8);
  }
}

// ---- energy ---------------------------------------------------------------------------------

TEMPLATE_TEST_CASE("dmt_hooke_hysteretic: the work done on the contact over any closed loop of δ "
                   "is never negative", "[dmt_hooke_hysteretic][energy]", float, double,
                   long double) {
  using T = TestType;
  oracle::random_source r(0x3c04);
  for (int loop = 0; loop < samples; ++loop) {
    const draw p = draw_parameters<T>(r);
    const dmt_hooke_hysteretic<T> law = make_law<T>(p);
    const real w = p.width();
    typename dmt_hooke_hysteretic<T>::history_type h{};
    // A random history: a few moves.
    const int prefix = 1 + static_cast<int>(r.index(5));
    for (int i = 0; i < prefix; ++i)
      (void)law.force(static_cast<T>(r.uniform(0, 8) * w), T(0), T(0), h);
    const real start = oracle::representable<T>(r.uniform(0.01L, 8) * w);
    (void)law.force(static_cast<T>(start), T(0), T(0), h);
    // Waypoints, now and then through contact loss (δ ≤ 0), and back to the start.
    std::vector<real> waypoints;
    const int legs = 1 + static_cast<int>(r.index(4));
    for (int i = 0; i < legs; ++i)
      waypoints.push_back(r.chance(0.1L) ? -0.1L * w : r.uniform(0.01L, 8) * w);
    waypoints.push_back(start);
    const real step = w / 200;
    real work = 0, rounding = 0, d = start;
    for (const real target : waypoints) {
      const int n = std::max(1, static_cast<int>(std::ceil(std::fabs(target - d) / step)));
      real x_prev = d;
      real n_prev = static_cast<real>(law.elastic_force(static_cast<T>(d), h));
      for (int i = 1; i <= n; ++i) {
        const real x = oracle::representable<T>(d + (target - d) * static_cast<real>(i) /
                                                        static_cast<real>(n));
        const real f = static_cast<real>(law.force(static_cast<T>(x), T(0), T(0), h));
        work += (f + n_prev) / 2 * (x - x_prev);
        rounding += 8 * oracle::eps<T>() *
                    rounding_scale(p, x, static_cast<real>(h.unloading_offset)) *
                    std::fabs(x - x_prev);
        x_prev = x;
        n_prev = f;
      }
      d = x_prev;
    }
    // The exact integral along the path is ≥ 0; the trapezoid rule errs only on steps holding
    // a kink of the piecewise-linear force (≤ (k'−k) h²/8 each, at most 2 per leg, plus the
    // jump at contact loss, whose step the rule straddles: ≤ N_c h) and by rounding.
    const real tolerance = static_cast<real>(waypoints.size()) *
                               (2 * (p.kp - p.k) * step * step / 8 + p.nc * step) +
                           rounding;
    INFO("loop " << loop << ", W = " << work << ", tolerance " << tolerance);
    CHECK(work >= -tolerance);
  }
}

TEMPLATE_TEST_CASE("dmt_hooke_hysteretic: a full cycle between δ_1 and δ_2 dissipates "
                   "N_c (δ_2 − δ_1 − w), nothing below w", "[dmt_hooke_hysteretic][energy]",
                   float, double, long double) {
  using T = TestType;
  oracle::random_source r(0x3c05);
  for (int i = 0; i < 64; ++i) {
    const draw p = draw_parameters<T>(r);
    const dmt_hooke_hysteretic<T> law = make_law<T>(p);
    const real w = p.width();
    // The parallelogram between the loading and adhesive lines (N_c apart vertically) and two
    // unloading/reloading lines: its width along δ is (δ_2 − δ_1) − w.
    const real d2 = oracle::representable<T>(r.uniform(2, 6) * w);
    const real d1 = oracle::representable<T>(d2 - r.uniform(0.2L, 1.9L) * w);
    typename dmt_hooke_hysteretic<T>::history_type h{};
    (void)drive(law, h, 0, d2, 64);  // onto the loading line at δ_2
    const int n = 4000;
    const real work = drive(law, h, d2, d1, n) + drive(law, h, d1, d2, n);
    const real expected = p.nc * std::max(real(0), d2 - d1 - w);
    const real h_step = (d2 - d1) / n;
    // Two kinks per cycle ((k'−k) h²/8 each) and the rounding of 2n forces.
    const real tol = 2 * (p.kp - p.k) * h_step * h_step / 8 +
                     16 * oracle::eps<T>() * rounding_scale(p, d2, d2) * (d2 - d1) +
                     64 * oracle::eps<real>() * p.nc * w;
    INFO("cycle " << i << ", (δ_2 − δ_1)/w = " << (d2 - d1) / w);
    COHESIVE_CHECK_NEAR(work, expected, tol);
    // Back where it started: on the loading line at δ_2.
    COHESIVE_CHECK_NEAR(law.elastic_force(static_cast<T>(d2), h), p.k * d2,
                        8 * oracle::eps<T>() * (2 * p.kp * d2 + p.nc));
  }
}

TEMPLATE_TEST_CASE("dmt_hooke_hysteretic: without adhesion the law is the loading line, "
                   "purely elastic", "[dmt_hooke_hysteretic][energy]", float, double,
                   long double) {
  using T = TestType;
  oracle::random_source r(0x3c06);
  const draw p0 = draw_parameters<T>(r);
  const draw p{p0.k, p0.kp, 0, p0.m};
  const dmt_hooke_hysteretic<T> law = make_law<T>(p);
  typename dmt_hooke_hysteretic<T>::history_type h{};
  const real scale = 1 / p.k;  // any length
  real d = 0, work = 0, n_prev = 0, d_prev = 0, rounding = 0;
  int exact = 0;
  for (int step = 0; step < 20000; ++step) {
    d = std::fabs(d + r.uniform(-1, 1) * 0.05L * scale);
    const T x = static_cast<T>(d);
    const T n = law.force(x, T(0), T(0), h);
    const T loading = static_cast<T>(p.k) * x;
    if (n == loading) ++exact;  // fl(k δ): the clamp between two equal bounds
    work += (static_cast<real>(n) + n_prev) / 2 * (static_cast<real>(x) - d_prev);
    rounding += oracle::eps<T>() * p.k * static_cast<real>(x) *
                std::fabs(static_cast<real>(x) - d_prev);
    n_prev = static_cast<real>(n);
    d_prev = static_cast<real>(x);
  }
  CHECK(exact == 20000);
  // Along any path the work done is the change of ½ k δ² (the trapezoid rule is exact on a
  // line): no hysteresis without adhesion. Rounding: ½ ε k δ per force, integrated.
  COHESIVE_CHECK_NEAR(work, p.k * d_prev * d_prev / 2, rounding + 64 * oracle::eps<real>() * work);
  CHECK(law.pull_off_force(static_cast<T>(3 * scale)) == T(0));
}

TEMPLATE_TEST_CASE("dmt_hooke_hysteretic: a monotone move in one step equals the same move in "
                   "many (rate independence)", "[dmt_hooke_hysteretic]", float, double,
                   long double) {
  using T = TestType;
  oracle::random_source r(0x3c07);
  for (int i = 0; i < samples; ++i) {
    const draw p = draw_parameters<T>(r);
    const dmt_hooke_hysteretic<T> law = make_law<T>(p);
    const real w = p.width();
    typename dmt_hooke_hysteretic<T>::history_type h{};
    for (int j = 0; j < 4; ++j) (void)law.force(static_cast<T>(r.uniform(0, 8) * w), T(0), T(0), h);
    const real from = oracle::representable<T>(r.uniform(0.01L, 8) * w);
    (void)law.force(static_cast<T>(from), T(0), T(0), h);
    const real to = oracle::representable<T>(r.uniform(0.01L, 8) * w);
    typename dmt_hooke_hysteretic<T>::history_type one = h, many = h;
    const real n_one = static_cast<real>(law.force(static_cast<T>(to), T(0), T(0), one));
    (void)drive(law, many, from, to, 1000);
    const real n_many = static_cast<real>(law.elastic_force(static_cast<T>(to), many));
    const real tol = 8 * oracle::eps<T>() * rounding_scale(p, 8 * w, 8 * w);
    INFO("sample " << i);
    COHESIVE_CHECK_NEAR(n_one, n_many, tol);
    COHESIVE_CHECK_NEAR(one.unloading_offset, many.unloading_offset, tol / p.kp);
  }
}

TEMPLATE_TEST_CASE("dmt_hooke_hysteretic: hysteresis_power integrates to the energy that a "
                   "separation now would leave dissipated", "[dmt_hooke_hysteretic][energy]",
                   float, double, long double) {
  using T = TestType;
  // D(t) = (work done on the contact so far) + separation_work(now): what the excursion from
  // first touch back to δ = 0 would have dissipated if the pair were pulled apart now. It may
  // only grow, and only while the pair moves up the loading line, at the rate
  // hysteresis_power (docs/models.md); elsewhere dD = N dδ − N dδ = 0.
  oracle::random_source r(0x3c11);
  for (int run = 0; run < 16; ++run) {
    const draw p = draw_parameters<T>(r);
    const dmt_hooke_hysteretic<T> law = make_law<T>(p);
    const real w = p.width();
    typename dmt_hooke_hysteretic<T>::history_type h{};
    real d = 0, n_prev = 0, work = 0, dissipated = 0, tol = 0, direction = 1, deepest = 0;
    bool nonnegative = true;
    for (int step = 0; step < 4000; ++step) {
      if (r.chance(0.01L)) direction = -direction;
      const real dd = direction * r.log_uniform(1e-4L, 1e-2L) * w;
      const real next = oracle::representable<T>(std::min(std::max(d + dd, 0.01L * w), 10 * w));
      if (next == d) continue;
      const T power = law.hysteresis_power(static_cast<T>(next), static_cast<T>(next - d), h);
      nonnegative = nonnegative && power >= T(0);
      const real f = static_cast<real>(law.force(static_cast<T>(next), T(0), T(0), h));
      deepest = std::max(deepest, next);
      // P evaluated at the step's end (a rectangle rule: error ≤ ½ (k'−k) Δδ² per step) against
      // the trapezoid rule for the work (≤ (k'−k) Δδ²/8 at a kink), and rounding.
      dissipated += static_cast<real>(power);
      work += (f + n_prev) / 2 * (next - d);
      tol += (p.kp - p.k) * (next - d) * (next - d) +
             16 * oracle::eps<T>() * rounding_scale(p, deepest, deepest) * std::fabs(next - d);
      d = next;
      n_prev = f;
      if (step % 500 == 499) {
        const real now = work + static_cast<real>(law.separation_work(static_cast<T>(d), h));
        INFO("run " << run << ", step " << step << ", δ/w = " << d / w);
        COHESIVE_CHECK_NEAR(dissipated, now,
                            tol + 16 * oracle::eps<T>() * rounding_scale(p, deepest, deepest) * deepest);
      }
    }
    CHECK(nonnegative);
    CHECK(dissipated > 0);  // the walk starts on the loading line
  }
  // Not on the loading line or not moving into it: no power.
  const dmt_hooke_hysteretic<T> law(T(1), T(3), T(1));
  typename dmt_hooke_hysteretic<T>::history_type h{};
  (void)law.force(T(2), T(0), T(0), h);
  CHECK(law.hysteresis_power(T(2.5), T(1), h) == T(1));           // min(N_c, 2 · 2.5) δ̇
  CHECK(law.hysteresis_power(T(1.9), T(-1), h) == T(0));          // moving down
  CHECK(law.hysteresis_power(T(1.9), T(1), h) == T(0));           // reloading below δ_max
  CHECK(law.hysteresis_power(T(-1), T(1), h) == T(0));            // no contact
  typename dmt_hooke_hysteretic<T>::history_type fresh{};
  CHECK(law.hysteresis_power(T(0.25), T(2), fresh) == T(1));      // (k'−k) δ δ̇ = 2·0.25·2
}

TEMPLATE_TEST_CASE("dmt_hooke_hysteretic: force_parts is force, split, with the same history",
                   "[dmt_hooke_hysteretic]", float, double, long double) {
  using T = TestType;
  oracle::random_source r(0x3c12);
  for (int run = 0; run < 8; ++run) {
    const draw p = draw_parameters<T>(r);
    const real gamma = oracle::representable<T>(std::sqrt(p.k / p.m) / r.log_uniform(0.5L, 1e3L));
    const dmt_hooke_hysteretic<T> law = make_law<T>(p, gamma);
    sequence_generator gen(0x3c30 + static_cast<std::uint64_t>(run), p.width());
    typename dmt_hooke_hysteretic<T>::history_type a{}, b{};
    const T m_eff = static_cast<T>(p.m / 2);
    int failures = 0;
    for (int step = 0; step < 5000; ++step) {
      const T d = static_cast<T>(gen.next());
      const T rate = static_cast<T>(r.uniform(-1, 1) * std::sqrt(p.k / p.m) * p.width());
      typename dmt_hooke_hysteretic<T>::history_type c = a;
      const cohesive::normal_force_parts<T> parts = law.force_parts(d, rate, m_eff, a);
      const T total = law.force(d, rate, m_eff, b);
      const T elastic = law.force(d, T(0), T(0), c);
      const T viscous = d > T(0) ? m_eff * static_cast<T>(gamma) * rate : T(0);  // no contact: 0
      const bool ok = parts.total == total && parts.elastic == elastic && parts.damping == viscous &&
                      a.unloading_offset == b.unloading_offset && parts.total == parts.elastic + parts.damping;
      if (!ok && ++failures < 5) {
        INFO("run " << run << ", step " << step << ": total " << parts.total << " vs " << total
                    << ", elastic " << parts.elastic << " vs " << elastic << ", damping "
                    << parts.damping << " vs " << viscous);
        CHECK(ok);
      }
    }
    CHECK(failures == 0);
  }
}

// ---- closed forms -------------------------------------------------------------------------

TEMPLATE_TEST_CASE("dmt_hooke_hysteretic: minimum_overlap and reloading_overlap are where the "
                   "kernel changes branch", "[dmt_hooke_hysteretic]", float, double, long double) {
  using T = TestType;
  oracle::random_source r(0x3c08);
  for (int i = 0; i < samples; ++i) {
    const draw p = draw_parameters<T>(r);
    const dmt_hooke_hysteretic<T> law = make_law<T>(p);
    const dmt_hooke_hysteretic<real> ref = make_law<real>(p);
    const real w = p.width();
    const real d_max = oracle::representable<T>(r.log_uniform(0.1L, 10) * w);
    typename dmt_hooke_hysteretic<real>::history_type h{};
    (void)ref.force(d_max, 0, 0, h);  // on the loading line at δ_max
    // The threshold of the adhesive branch below δ_max, by bisection on branch().
    const auto adhesive = [&](real d) {
      return ref.branch(d, h) == hysteretic_branch::adhesive ? real(-1) : real(1);
    };
    // Rounding of δ_max − N_c/(k'−k) in T: N_c/(k'−k) carries 2 roundings, the difference 1;
    // the oracle's threshold is known to the long double rounding of the line (ε_ld S/(k'−k)).
    const real tol = 2 * oracle::eps<T>() * (d_max + w) +
                     8 * oracle::eps<real>() * (p.kp * d_max + p.nc) / (p.kp - p.k);
    INFO("sample " << i << ", δ_max/w = " << d_max / w);
    if (adhesive(std::numeric_limits<real>::min()) < 0) {
      const real d_min = oracle::bisect(adhesive, std::numeric_limits<real>::min(), d_max);
      COHESIVE_CHECK_NEAR(law.minimum_overlap(static_cast<T>(d_max)), d_min, tol);
      COHESIVE_CHECK_NEAR(d_min, d_max - p.nc / (p.kp - p.k), tol);  // SI 2's formula
      // Reloading from a point on the adhesive line below δ_min.
      const real d_low = oracle::representable<T>(d_min * r.uniform(0.05L, 0.95L));
      typename dmt_hooke_hysteretic<real>::history_type ha = h;
      (void)ref.force(d_low, 0, 0, ha);
      REQUIRE(ref.branch(d_low, ha) != hysteretic_branch::loading);
      const auto loading = [&](real d) {
        return ref.branch(d, ha) == hysteretic_branch::loading ? real(1) : real(-1);
      };
      const real d_reload = oracle::bisect(loading, d_low, d_max);
      COHESIVE_CHECK_NEAR(law.reloading_overlap(static_cast<T>(d_low)), d_reload, tol);
      COHESIVE_CHECK_NEAR(d_reload, d_low + p.nc / (p.kp - p.k), tol);  // SI 2's formula
    } else {
      // Unloading never reaches the adhesive line: the contact breaks first (δ_min ≤ 0).
      CHECK(law.minimum_overlap(static_cast<T>(d_max)) <= static_cast<T>(tol));
      for (int j = 1; j < 16; ++j)
        CHECK(ref.branch(d_max * static_cast<real>(j) / 16, h) == hysteretic_branch::unloading);
    }
  }
}

TEMPLATE_TEST_CASE("dmt_hooke_hysteretic: equilibrium_overlap(δ_max), equilibrium_overlap() and "
                   "pull_off_force(δ_max) from quasi-static unloading", "[dmt_hooke_hysteretic]",
                   float, double, long double) {
  using T = TestType;
  oracle::random_source r(0x3c09);
  for (int i = 0; i < samples; ++i) {
    const draw p = draw_parameters<T>(r);
    const dmt_hooke_hysteretic<T> law = make_law<T>(p);
    const dmt_hooke_hysteretic<real> ref = make_law<real>(p);
    // δ_max from a tenth to ten times the depth beyond which the rest point is on the adhesive line.
    const real d_max = oracle::representable<T>(r.log_uniform(0.1L, 10) * p.deep());
    typename dmt_hooke_hysteretic<real>::history_type h{};
    (void)ref.force(d_max, 0, 0, h);
    // Zero force after unloading from δ_max (one move is as good as many; see above).
    const auto force_after_unloading = [&](real d) {
      typename dmt_hooke_hysteretic<real>::history_type c = h;
      return ref.force(d, 0, 0, c);
    };
    const real zero = oracle::bisect(force_after_unloading, std::numeric_limits<real>::min(), d_max);
    const real s = p.kp * d_max + p.nc;
    INFO("sample " << i << ", δ_max / deep = " << d_max / p.deep());
    // min((1 − k/k') δ_max, N_c/k): ≤ 3 roundings; the bisection: ε_ld S over the slope ≥ k.
    COHESIVE_CHECK_NEAR(law.equilibrium_overlap(static_cast<T>(d_max)), zero,
                        3 * oracle::eps<T>() * zero + 8 * oracle::eps<real>() * s / p.k);
    if (d_max >= p.deep())
      COHESIVE_CHECK_NEAR(law.equilibrium_overlap(), zero,
                          3 * oracle::eps<T>() * zero + 8 * oracle::eps<real>() * s / p.k);
    // The largest tension on the way down to contact loss: a fine drive to 1e-15 δ_max.
    real least = 0;
    typename dmt_hooke_hysteretic<real>::history_type c = h;
    (void)drive(ref, c, d_max, 1e-15L * d_max, 2000, &least);
    COHESIVE_CHECK_NEAR(law.pull_off_force(static_cast<T>(d_max)), -least,
                        3 * oracle::eps<T>() * s + 1e-14L * s);
    CHECK(law.pull_off_force() == static_cast<T>(p.nc));
    CHECK(law.pull_off_force(static_cast<T>(d_max)) <= law.pull_off_force());
    CHECK(law.pull_off_overlap() == T(0));
  }
}

TEMPLATE_TEST_CASE("dmt_hooke_hysteretic: separation_work and well_depth are the work of a "
                   "quasi-static separation", "[dmt_hooke_hysteretic][energy]", float, double,
                   long double) {
  using T = TestType;
  oracle::random_source r(0x3c0a);
  for (int i = 0; i < samples; ++i) {
    const draw p = draw_parameters<T>(r);
    const dmt_hooke_hysteretic<T> law = make_law<T>(p);
    const dmt_hooke_hysteretic<real> ref = make_law<real>(p);
    const real w = p.width();
    // A random history in T, handed to the long double law as the same line.
    typename dmt_hooke_hysteretic<T>::history_type h{};
    const int prefix = static_cast<int>(r.index(4));
    for (int j = 0; j < prefix; ++j) (void)law.force(static_cast<T>(r.uniform(0, 8) * w), T(0), T(0), h);
    const real d = oracle::representable<T>(r.uniform(0.01L, 8) * w);
    typename dmt_hooke_hysteretic<real>::history_type hr = widen<T>(h);
    const int n = 4000;
    // drive() from d to d/n in n−1 steps, then to 0+ (the force's limit at 0+ is −N_c or the
    // unloading line's, not the 0 the law gives at δ = 0).
    const real work_on = drive(ref, hr, d, d / n, n - 1) +
                         drive(ref, hr, d / n, std::numeric_limits<real>::min(), 1);
    const real h_step = d / n;
    const real offset = std::max(std::fabs(static_cast<real>(h.unloading_offset)), d);
    const real tol = 2 * (p.kp - p.k) * h_step * h_step / 8 +
                     12 * oracle::eps<T>() * (p.kp * d * d + p.kp * d * offset + p.nc * d) +
                     64 * oracle::eps<real>() * (p.kp * d * d + p.kp * d * offset + p.nc * d);
    INFO("sample " << i << ", δ/w = " << d / w);
    COHESIVE_CHECK_NEAR(law.separation_work(static_cast<T>(d), h), work_on, tol);
  }
  for (int i = 0; i < 64; ++i) {
    const draw p = draw_parameters<T>(r);
    const dmt_hooke_hysteretic<T> law = make_law<T>(p);
    const dmt_hooke_hysteretic<real> ref = make_law<real>(p);
    // Deep loading, then quasi-static unloading to rest on the adhesive line at N_c/k.
    typename dmt_hooke_hysteretic<T>::history_type h{};
    (void)law.force(static_cast<T>(3 * p.deep()), T(0), T(0), h);
    const real rest = oracle::representable<T>(p.nc / p.k);
    (void)law.force(static_cast<T>(rest), T(0), T(0), h);
    typename dmt_hooke_hysteretic<real>::history_type hr = widen<T>(h);
    const int n = 4000;
    const real work_on = drive(ref, hr, rest, rest / n, n - 1) +
                         drive(ref, hr, rest / n, std::numeric_limits<real>::min(), 1);
    const real tol = 8 * oracle::eps<T>() * p.nc * rest + 64 * oracle::eps<real>() * p.nc * rest;
    INFO("sample " << i);
    COHESIVE_CHECK_NEAR(law.well_depth(), work_on, tol);
    COHESIVE_CHECK_NEAR(law.separation_work(static_cast<T>(rest), h), law.well_depth(),
                        8 * oracle::eps<T>() * (p.kp * 3 * p.deep() * rest + p.nc * rest));
  }
}

// ---- dynamics -------------------------------------------------------------------------------

TEMPLATE_TEST_CASE("dmt_hooke_hysteretic: linearised_frequency and quality_factor from "
                   "oscillations on an unloading line", "[dmt_hooke_hysteretic][dynamics]",
                   float, double, long double) {
  using T = TestType;
  oracle::random_source r(0x3c0b);
  for (int i = 0; i < dynamic_samples; ++i) {
    const draw p = draw_parameters<T>(r);
    const real gamma = oracle::representable<T>(std::sqrt(p.k / p.m) / r.log_uniform(1, 300));
    const dmt_hooke_hysteretic<T> law = make_law<T>(p, gamma);
    const dmt_hooke_hysteretic<real> ref = make_law<real>(p, gamma);
    const real m_eff = p.m / 2;
    // Load to a shallow δ_max, so that the rest point is on the unloading line.
    const real d_max = r.uniform(0.1L, 0.9L) * p.deep();
    typename dmt_hooke_hysteretic<real>::history_type h{};
    (void)ref.force(d_max, 0, 0, h);
    const real rest = oracle::bisect([&](real d) { return ref.elastic_force(d, h); },
                                     std::numeric_limits<real>::min(), d_max);
    const real lower = std::max(d_max - p.width(), real(0));
    const real amplitude = 0.2L * std::min(d_max - rest, rest - lower);
    const real kappa = (ref.elastic_force(rest + amplitude, h) -
                        ref.elastic_force(rest - amplitude, h)) / (2 * amplitude);
    const real period = 2 * cohesive::detail::pi<real>() * std::sqrt(m_eff / kappa);
    const real dt = period / 800;
    const real t_end = std::min(20 * period, 14 / gamma);
    const auto accel = [&](real x, real v) {
      typename dmt_hooke_hysteretic<real>::history_type c = h;  // stages do not commit
      return -ref.force(x, v, m_eff, c) / m_eff;
    };
    oracle::phase s{rest + amplitude, 0};
    std::vector<real> x;
    for (long n = 0; static_cast<real>(n) * dt < t_end; ++n) {
      if (n % 50 == 0) x.push_back(s.x);
      s = oracle::rk4_step(accel, s, dt);
      (void)ref.force(s.x, s.v, m_eff, h);  // commit: the line does not change
    }
    const oracle::oscillation_fit fit = oracle::fit_linear_oscillation(x, 50 * dt);
    INFO("sample " << i);
    // The motion is exactly linear (one line, never clipped): the fit's error is RK4's. Its
    // numerical damping, (ω dt)^6/144 per step, biases Γ by (ω/Γ)(ω dt)^5/144 relative, which
    // reaches 1e-9 here (ω/Γ up to 300 sqrt(2 k'/k) ≈ 4000, ω dt = 2π/800; measured: 1e-10).
    COHESIVE_CHECK_NEAR(static_cast<real>(law.linearised_frequency(static_cast<T>(p.m))) / fit.natural_frequency, 1,
                        4 * oracle::eps<T>() + 1e-9L);
    COHESIVE_CHECK_NEAR(fit.decay_rate / gamma, 1, 4e-9L);
    // Q is defined with k_n (SI 7), not with the k'_n that sets this oscillation: Q = sqrt(k/m)/Γ.
    COHESIVE_CHECK_NEAR(static_cast<real>(law.quality_factor(static_cast<T>(p.m))) * fit.decay_rate /
                            std::sqrt(p.k / p.m),
                        1, 4 * oracle::eps<T>() + 4e-9L);
  }
}

TEMPLATE_TEST_CASE("dmt_hooke_hysteretic: from_quality_factor and damping_for_quality_factor",
                   "[dmt_hooke_hysteretic]", float, double, long double) {
  using T = TestType;
  oracle::random_source r(0x3c0c);
  for (int i = 0; i < samples; ++i) {
    const draw p = draw_parameters<T>(r);
    const real q = oracle::representable<T>(r.log_uniform(1e-2L, 1e4L));
    const dmt_hooke_hysteretic<T> law = dmt_hooke_hysteretic<T>::from_quality_factor(
        static_cast<T>(p.k), static_cast<T>(p.kp), static_cast<T>(p.nc), static_cast<T>(q),
        static_cast<T>(p.m));
    INFO("sample " << i);
    CHECK(law.loading_stiffness() == static_cast<T>(p.k));
    CHECK(law.unloading_stiffness() == static_cast<T>(p.kp));
    CHECK(law.adhesion() == static_cast<T>(p.nc));
    COHESIVE_CHECK_NEAR(law.damping(), std::sqrt(p.k / p.m) / q,
                        2 * oracle::eps<T>() * std::sqrt(p.k / p.m) / q);
    COHESIVE_CHECK_NEAR(law.quality_factor(static_cast<T>(p.m)), q, 4 * oracle::eps<T>() * q);
    COHESIVE_CHECK_NEAR(law.damping_for_quality_factor(static_cast<T>(q), static_cast<T>(p.m)),
                        law.damping(), 2 * oracle::eps<T>() * static_cast<real>(law.damping()));
  }
  const auto undamped = dmt_hooke_hysteretic<T>::from_quality_factor(
      T(1), T(2), T(1), std::numeric_limits<T>::infinity(), T(1));
  CHECK(undamped.damping() == T(0));
  CHECK(undamped.quality_factor(T(1)) == std::numeric_limits<T>::infinity());
}

TEMPLATE_TEST_CASE("dmt_hooke_hysteretic: restitution_without_adhesion, contact_time and "
                   "max_overlap match integrated collisions", "[dmt_hooke_hysteretic][dynamics]",
                   float, double, long double) {
  using T = TestType;
  oracle::random_source r(0x3c0d);
  for (int i = 0; i < dynamic_samples; ++i) {
    const draw p = draw_parameters<T>(r);
    const real gamma = oracle::representable<T>(std::sqrt(p.k / p.m) / r.log_uniform(0.4L, 1e3L));
    const dmt_hooke_hysteretic<T> law = make_law<T>(p, gamma);
    const real m_eff = p.m / 2;
    const real v0 = oracle::representable<T>(r.log_uniform(1e-3L, 1e3L));
    const real t_scale = cohesive::detail::pi<real>() * std::sqrt(m_eff / p.k);
    INFO("sample " << i);
    {  // N_c = 0: the loading line and the dashpot.
      const dmt_hooke_hysteretic<real> linear(p.k, p.kp, 0, gamma);
      typename dmt_hooke_hysteretic<real>::history_type h{};
      const auto accel = [&](real x, real v) {
        typename dmt_hooke_hysteretic<real>::history_type c = h;
        return -linear.force(std::max(x, std::numeric_limits<real>::min()), v, m_eff, c) / m_eff;
      };
      const auto commit = [&](const oracle::phase& s) { (void)linear.force(s.x, s.v, m_eff, h); };
      const oracle::collision_measurement c =
          oracle::collide(accel, commit, v0, t_scale / 4000, 200 * t_scale);
      REQUIRE(c.separated);
      const real e = c.rebound_velocity / v0;
      const real y = -std::log(e);
      COHESIVE_CHECK_NEAR(law.restitution_without_adhesion(static_cast<T>(p.m)), e,
                          (8 * oracle::eps<T>() * (1 + y) + 1e-12L) * e);
      COHESIVE_CHECK_NEAR(law.contact_time(static_cast<T>(p.m)), c.contact_time,
                          (8 * oracle::eps<T>() + 1e-12L) * c.contact_time);
    }
    for (const bool damped : {false, true}) {  // with adhesion: the depth
      const dmt_hooke_hysteretic<real> ref(p.k, p.kp, p.nc, damped ? gamma : 0);
      typename dmt_hooke_hysteretic<real>::history_type h{};
      const auto accel = [&](real x, real v) {
        typename dmt_hooke_hysteretic<real>::history_type c = h;
        return -ref.force(x, v, m_eff, c) / m_eff;
      };
      const auto commit = [&](const oracle::phase& s) { (void)ref.force(s.x, s.v, m_eff, h); };
      const oracle::collision_measurement c =
          oracle::collide(accel, commit, v0, t_scale / 4000, 200 * t_scale, true);
      const real predicted =
          static_cast<real>(law.max_overlap(static_cast<T>(p.m), static_cast<T>(v0)));
      INFO((damped ? "damped" : "undamped"));
      if (damped)
        CHECK(c.max_overlap <= predicted * (1 + 1e-12L + 4 * oracle::eps<T>()));
      else
        COHESIVE_CHECK_NEAR(c.max_overlap, predicted, (1e-12L + 4 * oracle::eps<T>()) * predicted);
    }
  }
}

TEMPLATE_TEST_CASE("dmt_hooke_hysteretic: recommended_time_step follows its stated rule",
                   "[dmt_hooke_hysteretic]", float, double, long double) {
  using T = TestType;
  oracle::random_source r(0x3c0e);
  for (int i = 0; i < samples; ++i) {
    const draw p = draw_parameters<T>(r);
    const real gamma = i % 4 == 0 ? 0
                                  : oracle::representable<T>(std::sqrt(p.k / p.m) /
                                                             r.log_uniform(1e-3L, 1e3L));
    const dmt_hooke_hysteretic<T> law = make_law<T>(p, gamma);
    // docs/models.md: dt = min(t_el/N, 0.1/γ_n), t_el = π sqrt(m_eff/k_max), k_max = k'_n.
    // N: the law's steps per elastic half period, a policy constant of the header (chosen by
    // the velocity-Verlet study of docs/collision.md); the rule around it is what is checked.
    const real n_steps = static_cast<real>(dmt_hooke_hysteretic<T>::steps_per_half_period);
    REQUIRE(n_steps >= 50);
    const real t_el = cohesive::detail::pi<real>() * std::sqrt(p.m / 2 / p.kp);
    const real expected = gamma > 0 ? std::min(t_el / n_steps, 0.1L / gamma) : t_el / n_steps;
    INFO("sample " << i);
    COHESIVE_CHECK_NEAR(law.recommended_time_step(static_cast<T>(p.m)), expected,
                        6 * oracle::eps<T>() * expected);
    CHECK(law.max_stiffness() == static_cast<T>(p.kp));
    // k'_n bounds every secant slope of the kernel along a random sequence.
    const dmt_hooke_hysteretic<real> ref = make_law<real>(p);
    typename dmt_hooke_hysteretic<real>::history_type h{};
    real d_prev = r.uniform(0.01L, 8) * p.width();
    real n_prev = ref.force(d_prev, 0, 0, h);
    bool bounded = true;
    real deepest = d_prev;  // bounds δ_0 too
    for (int j = 0; j < 200; ++j) {
      const real d = std::max(real(1e-3L) * p.width(), d_prev + r.uniform(-1, 1) * p.width());
      deepest = std::max(deepest, d);
      const real n = ref.force(d, 0, 0, h);
      bounded = bounded && std::fabs(n - n_prev) <=
                               p.kp * std::fabs(d - d_prev) +
                                   16 * oracle::eps<real>() * rounding_scale(p, deepest, deepest);
      d_prev = d;
      n_prev = n;
    }
    CHECK(bounded);
  }
}

// ---- contact loss, extremes -----------------------------------------------------------------

TEMPLATE_TEST_CASE("dmt_hooke_hysteretic: overlap <= 0 or NaN gives 0 and a fresh history",
                   "[dmt_hooke_hysteretic]", float, double, long double) {
  using T = TestType;
  const dmt_hooke_hysteretic<T> law(T(1), T(3), T(1), T(0.5));
  for (const T d : {T(0), -T(0), T(-1e-30), T(-1), -std::numeric_limits<T>::infinity(),
                    std::numeric_limits<T>::quiet_NaN()}) {
    typename dmt_hooke_hysteretic<T>::history_type h{};
    (void)law.force(T(4), T(0), T(1), h);  // deep loading
    (void)law.force(T(2), T(0), T(1), h);  // on the adhesive line
    REQUIRE(h.unloading_offset != T(0));
    INFO("overlap " << static_cast<long double>(d));
    CHECK(law.force(d, T(3), T(1), h) == T(0));
    CHECK(h.unloading_offset == T(0));
    CHECK(law.elastic_force(d, h) == T(0));
    CHECK(law.separation_work(d, h) == T(0));
    // The next touch starts on the loading line again.
    CHECK(law.branch(T(0.5), h) == hysteretic_branch::loading);
    CHECK(law.force(T(0.5), T(0), T(1), h) == T(0.5));
  }
  typename dmt_hooke_hysteretic<T>::history_type fresh{};
  CHECK(fresh.unloading_offset == T(0));
  static_assert(std::is_trivially_copyable<typename dmt_hooke_hysteretic<T>::history_type>::value,
                "");
  static_assert(std::is_same<typename dmt_hooke_hysteretic<T>::scalar_type, T>::value, "");
  static_assert(noexcept(law.force(T(1), T(1), T(1), fresh)), "kernels never throw");
  static_assert(noexcept(law.elastic_force(T(1), fresh)), "kernels never throw");
}

TEMPLATE_TEST_CASE("dmt_hooke_hysteretic: the dashpot adds m_eff γ_n δ̇ on every branch",
                   "[dmt_hooke_hysteretic]", float, double, long double) {
  using T = TestType;
  oracle::random_source r(0x3c0f);
  for (int i = 0; i < samples; ++i) {
    const draw p = draw_parameters<T>(r);
    const real gamma = oracle::representable<T>(std::sqrt(p.k / p.m) / r.log_uniform(0.5L, 1e3L));
    const dmt_hooke_hysteretic<T> law = make_law<T>(p, gamma);
    typename dmt_hooke_hysteretic<T>::history_type h{};
    for (int j = 0; j < 3; ++j)
      (void)law.force(static_cast<T>(r.uniform(0.01L, 8) * p.width()), T(0), T(0), h);
    const real d = oracle::representable<T>(r.uniform(0.01L, 8) * p.width());
    const real rate = oracle::representable<T>(r.uniform(-1, 1) * d * std::sqrt(p.k / p.m));
    const real m_eff = oracle::representable<T>(p.m / 2);
    typename dmt_hooke_hysteretic<T>::history_type a = h, b = h;
    const real damped = static_cast<real>(law.force(static_cast<T>(d), static_cast<T>(rate),
                                                    static_cast<T>(m_eff), a));
    const real elastic = static_cast<real>(law.force(static_cast<T>(d), T(0), T(0), b));
    INFO("sample " << i);
    CHECK(a.unloading_offset == b.unloading_offset);  // the rate does not move the history
    COHESIVE_CHECK_NEAR(damped - elastic, m_eff * gamma * rate,
                        2 * oracle::eps<T>() * (std::fabs(damped) + std::fabs(m_eff * gamma * rate)));
  }
}

TEMPLATE_TEST_CASE("dmt_hooke_hysteretic: finite input gives finite, accurate output far from "
                   "the length scale N_c/k_n", "[dmt_hooke_hysteretic][precision]", float, double,
                   long double) {
  using T = TestType;
  const real factor = std::is_same<T, float>::value ? 1e30L : 1e300L;
  oracle::random_source r(0x3c10);
  int checked = 0;
  for (int i = 0; i < samples; ++i) {
    const draw p = draw_parameters<T>(r);
    const dmt_hooke_hysteretic<T> law = make_law<T>(p);
    const real hi = static_cast<real>(std::numeric_limits<T>::max());
    for (const real rel : {1 / factor, factor}) {
      const real scale = p.nc / p.k;  // the rest point on the adhesive line
      const real d1 = oracle::representable<T>(rel * scale);
      const real d2 = oracle::representable<T>(d1 * r.uniform(0.2L, 0.99L));
      const real d3 = oracle::representable<T>(d2 * r.uniform(1.0L, 1.5L));
      // Skipped: overlaps or forces outside T's range, and subnormal forces (whose error is
      // half the smallest subnormal, not relative).
      const real lo = static_cast<real>(std::numeric_limits<T>::min());
      if (!(p.k * d2 >= lo && p.kp * 2 * d3 + p.nc <= hi && d3 <= hi)) continue;
      ++checked;
      play_oracle ref{p.k, p.kp, p.nc};
      typename dmt_hooke_hysteretic<T>::history_type h{};
      for (const real d : {d1, d2, d3}) {
        const T n = law.force(static_cast<T>(d), T(0), T(0), h);
        const real expected = ref.move(d);
        INFO("sample " << i << ", δ k/N_c = " << d / scale);
        CHECK(std::isfinite(n));
        CHECK(std::isfinite(h.unloading_offset));
        COHESIVE_CHECK_NEAR(n, expected, (8 * oracle::eps<T>() + 8 * oracle::eps<real>()) *
                                             rounding_scale(p, d, 2 * d));
      }
    }
  }
  CHECK(checked >= samples);
}
