// cohesive/critical_velocity.hpp: the critical sticking velocity of two identical particles
// (Mandal, Nicolas & Pouliquen, PNAS 117 (2020), SI 9) for any normal law, and the paper's
// dimensionless F1, F2, F_h and G for the shipped laws. Include collision.hpp, which documents
// the method. Needs GSL.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "collide.hpp"
#include "collision_law.hpp"
#include "collision_types.hpp"
#include "detail/illinois.hpp"
#include "dmt_hertz.hpp"
#include "dmt_hooke_hysteretic.hpp"
#include "errors.hpp"
#include "jkr_hooke.hpp"

namespace cohesive {

namespace detail {

/// Signed escape margin g(v): E at the decision point (positive: separates), and the count.
template <class Law>
double escape_margin(const Law& law, double m, double v, const collision_options& o,
                     unsigned long& count) {
  ++count;
  collision_options opt = o;
  opt.stop_when_captured = false;  // integrate to the receding turning point: g continuous in v
  const collision_outcome r = collide(law, m, v, opt);
  if (r.end == collision_end::time_limit) return -std::numeric_limits<double>::min();
  // Normalise by the impact energy so that g is O(1) over the whole scan.
  return r.escape_energy / (0.25 * m * v * v);
}

/// A refined threshold: the root, the half-width of the final bracket, and the secant slope
/// dg/dv across it (from the true g values).
struct refined {
  double root, half_width, slope;
};

/// The threshold of a final bracket in ln v.
inline refined refined_threshold(const illinois_bracket& r) noexcept {
  const double va = std::exp(r.a), vb = std::exp(r.b);
  return refined{0.5 * (va + vb), 0.5 * (vb - va), (r.fb - r.fa) / (vb - va)};
}

/// Throws invalid_parameter for options critical_velocity cannot scan with.
inline void validate_scan(double particle_mass, const critical_velocity_options& options) {
  const double scan_ratio = options.scan_max / options.scan_min;
  throw_if_invalid(first_violation(
      {require_positive_finite("critical_velocity", "particle_mass", particle_mass),
       require_positive_finite("critical_velocity", "relative_tolerance",
                               options.relative_tolerance),
       require_positive_finite("critical_velocity", "scan_min", options.scan_min),
       require_positive_finite("critical_velocity", "scan_max", options.scan_max),
       require(options.scan_max > options.scan_min, "critical_velocity", "scan_max",
               options.scan_max, "must exceed scan_min"),
       require(std::isfinite(scan_ratio), "critical_velocity", "scan_max", options.scan_max,
               "must be within the range of double times scan_min"),
       require(options.points_per_decade >= 1, "critical_velocity", "points_per_decade",
               options.points_per_decade, "must be at least 1"),
       require(!(std::log10(scan_ratio) * options.points_per_decade > 1e6), "critical_velocity",
               "points_per_decade", options.points_per_decade,
               "must give at most 1e6 scan points over log10(scan_max/scan_min) decades")}));
}

/// Throws invalid_parameter when the dimensional scan bounds are not positive and finite.
inline void validate_scan_bounds(const critical_velocity_result& res,
                                 const critical_velocity_options& options) {
  throw_if_invalid(first_violation(
      {require(res.scan_min > 0 && std::isfinite(res.scan_min), "critical_velocity",
               "scan_min", options.scan_min,
               "times the natural velocity of the law must be positive and finite"),
       require(res.scan_max > 0 && std::isfinite(res.scan_max), "critical_velocity",
               "scan_max", options.scan_max,
               "times the natural velocity of the law must be positive and finite")}));
}

/// The collision options of the scan: integration_tolerance, else 1e-3 × relative_tolerance
/// within [1e-13, 1e-6].
inline collision_options scan_collision_options(const critical_velocity_options& options) noexcept {
  collision_options co;
  co.stepper = options.stepper;
  co.tolerance = options.integration_tolerance > 0
                     ? options.integration_tolerance
                     : std::min(1e-6, std::max(1e-13, 1e-3 * options.relative_tolerance));
  return co;
}

/// Without adhesion (a law that never pulls, U ≥ 0): E = ½ m_eff δ̇² + U(δ) ≥ 0, so no pair is
/// captured at any speed; only an overdamped linear law never returns to δ = 0 (collide's own
/// shortcut). (A single probe collision would misreport a heavily damped Hertzian pair, whose
/// slow creep back to δ = 0 can outlast max_time.)
template <class Law>
critical_velocity_result without_adhesion(const Law& law, double particle_mass) {
  critical_velocity_result res;
  const bool stuck = collision_law::overdamped_without_adhesion(law, particle_mass);
  res.collisions = 0;
  res.value = stuck ? std::numeric_limits<double>::infinity() : 0.0;
  res.regime = stuck ? sticking_regime::always_sticks : sticking_regime::never_sticks;
  res.natural_velocity = 0;
  return res;
}

/// Number of scan points: points_per_decade per decade, at least 2.
inline int scan_points(const critical_velocity_options& options) noexcept {
  const double decades = std::log10(options.scan_max / options.scan_min);
  return std::max(2, static_cast<int>(std::ceil(decades * options.points_per_decade)) + 1);
}

/// Refines a sign change of g between impact speeds a and b (g values fa, fb) by Illinois in
/// ln v (detail/illinois.hpp), bisecting every 8th step against a one-sided crawl; g >= 0
/// counts as separated (as in the scan), so a point with g = 0 never collapses the bracket.
template <class Law>
refined refine_threshold(const Law& law, double m, const collision_options& co,
                         double relative_tolerance, double a, double b, double fa, double fb,
                         unsigned long& count) {
  illinois_options io;
  io.width = relative_tolerance * 0.5;
  io.zero_is_positive = true;
  io.bisect_every = 8;
  const auto margin = [&](double lv) { return escape_margin(law, m, std::exp(lv), co, count); };
  const auto ignore = [](double) noexcept {};
  return refined_threshold(illinois(margin, std::log(a), std::log(b), fa, fb, io, ignore));
}

/// An interior extremum of the escape margin on the grid that may hide a window: a local
/// minimum of a separated (g ≥ 0) stretch or a local maximum of a stuck (g < 0) one.
struct grid_extremum {
  std::size_t k;    ///< grid index of the extremum
  double depth;     ///< |g| there, normalised: the smallest first
};

/// The candidates of `window_searches`, those nearest a sign change first.
inline std::vector<grid_extremum> window_candidates(const std::vector<double>& gs,
                                                    std::size_t limit) {
  std::vector<grid_extremum> out;
  for (std::size_t k = 1; k + 1 < gs.size(); ++k) {
    const bool sep = !(gs[k] < 0);
    if (sep != !(gs[k - 1] < 0) || sep != !(gs[k + 1] < 0)) continue;  // a switch is seen anyway
    const bool dip = sep ? gs[k] <= gs[k - 1] && gs[k] <= gs[k + 1] && gs[k] < std::max(gs[k - 1], gs[k + 1])
                         : gs[k] >= gs[k - 1] && gs[k] >= gs[k + 1] && gs[k] > std::min(gs[k - 1], gs[k + 1]);
    if (dip) out.push_back(grid_extremum{k, std::fabs(gs[k])});
  }
  std::sort(out.begin(), out.end(),
            [](const grid_extremum& a, const grid_extremum& b) { return a.depth < b.depth; });
  if (out.size() > limit) out.resize(limit);
  return out;
}

/// Golden-section search in ln v on [a, b] (containing the grid extremum) for the extreme of
/// sign·g (sign = +1: the minimum of a separated stretch, −1: the maximum of a stuck one),
/// stopping at the first point of the other sign or when the bracket is relative_tolerance
/// wide. Returns (v, g) at the best point.
template <class Law>
std::pair<double, double> hidden_switch(const Law& law, double m, const collision_options& co,
                                        double relative_tolerance, double a, double b, double sign,
                                        unsigned long& count) {
  const double phi = 0.5 * (std::sqrt(5.0) - 1);
  double lo = std::log(a), hi = std::log(b);
  double x1 = hi - phi * (hi - lo), x2 = lo + phi * (hi - lo);
  double f1 = sign * escape_margin(law, m, std::exp(x1), co, count);
  double f2 = sign * escape_margin(law, m, std::exp(x2), co, count);
  while (f1 >= 0 && f2 >= 0 && hi - lo > relative_tolerance) {
    if (f1 <= f2) {
      hi = x2; x2 = x1; f2 = f1;
      x1 = hi - phi * (hi - lo);
      f1 = sign * escape_margin(law, m, std::exp(x1), co, count);
    } else {
      lo = x1; x1 = x2; f1 = f2;
      x2 = lo + phi * (hi - lo);
      f2 = sign * escape_margin(law, m, std::exp(x2), co, count);
    }
  }
  return f1 <= f2 ? std::make_pair(std::exp(x1), sign * f1) : std::make_pair(std::exp(x2), sign * f2);
}

/// Error of v_c: the final bracket plus the root shift when the collision at v_c is
/// re-integrated 10x more loosely, |g_loose(v_c) − g(v_c)| over the secant slope of g across
/// the bracket: for a convergent integration the error at the working tolerance is below the
/// change it undergoes when the tolerance is loosened tenfold, so this errs on the safe side.
/// Without a usable slope, the scan's grid spacing at v_c.
template <class Law>
double threshold_error(const Law& law, double m, const collision_options& co, const refined& b,
                       double v_c, double grid_ratio, unsigned long& count) {
  collision_options loose = co;
  loose.tolerance = co.tolerance * 10;
  const double g_loose = escape_margin(law, m, v_c, loose, count);
  const double g_here = escape_margin(law, m, v_c, co, count);
  double shift = 0;
  if (b.slope != 0 && std::isfinite(b.slope)) {
    shift = std::fabs(g_loose - g_here) / std::fabs(b.slope);
  } else {
    shift = v_c * (grid_ratio - 1);
  }
  return b.half_width + shift;
}

}  // namespace detail

/// The critical relative impact velocity below which two identical particles stay glued
/// (SI 9), for any normal law (collision_law.hpp), by a logarithmic scan of the escape margin
/// over [scan_min, scan_max] natural velocities (collision_law::natural_velocity; this also
/// checks whether the sticking set is one interval), a golden-section search at the interior
/// extrema of the margin on that grid for windows narrower than its spacing
/// (options.window_searches), then a bracketed root search (Illinois) on each switch found. `error_estimate` adds the final bracket width and the shift of the
/// root when the collision is re-integrated 10× more loosely.
/// Without adhesion (law.adhesion() <= 0) no collision is integrated: the answer is
/// never_sticks (v_c = 0), except for an overdamped linear law (Hookean, Q ≤ 1/(2√2)), which
/// never returns to δ = 0: always_sticks (+inf), as `collide` says.
/// Throws invalid_parameter for a non-positive or non-finite mass, relative tolerance or scan
/// bound, scan_max ≤ scan_min or scan_max/scan_min beyond the range, points_per_decade < 1 or
/// more than 1e6 scan points, or a scan whose dimensional velocities (scan bound × the law's
/// natural velocity) are not positive and finite; collision_error when an integration fails.
template <class Law>
critical_velocity_result critical_velocity(const Law& law, double particle_mass,
                                           const critical_velocity_options& options = {}) {
  detail::validate_scan(particle_mass, options);
  const collision_options co = detail::scan_collision_options(options);
  if (!(law.adhesion() > 0)) return detail::without_adhesion(law, particle_mass);

  critical_velocity_result res;
  const double v0 = collision_law::natural_velocity(law, particle_mass);
  res.natural_velocity = v0;
  res.scan_min = options.scan_min * v0;
  res.scan_max = options.scan_max * v0;
  detail::validate_scan_bounds(res, options);
  const int n = detail::scan_points(options);
  std::vector<double> vs(static_cast<std::size_t>(n)), gs(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    vs[k] = res.scan_min * std::pow(options.scan_max / options.scan_min, double(i) / double(n - 1));
    gs[k] = detail::escape_margin(law, particle_mass, vs[k], co, res.collisions);
  }

  // Windows narrower than the grid: a hidden sign change near an interior extremum of g.
  for (const detail::grid_extremum& e :
       detail::window_candidates(gs, static_cast<std::size_t>(std::max(0, options.window_searches)))) {
    const double sign = gs[e.k] < 0 ? -1.0 : 1.0;
    const std::pair<double, double> best = detail::hidden_switch(
        law, particle_mass, co, options.relative_tolerance, vs[e.k - 1], vs[e.k + 1], sign,
        res.collisions);
    if ((best.second < 0) == (gs[e.k] < 0)) continue;  // no switch there
    const auto at = std::upper_bound(vs.begin(), vs.end(), best.first) - vs.begin();
    vs.insert(vs.begin() + at, best.first);
    gs.insert(gs.begin() + at, best.second);
  }

  std::vector<detail::refined> brackets;
  for (std::size_t k = 0; k + 1 < vs.size(); ++k) {
    const bool sa = gs[k] < 0, sb = gs[k + 1] < 0;
    if (sa == sb) continue;
    const detail::refined rb =
        detail::refine_threshold(law, particle_mass, co, options.relative_tolerance, vs[k],
                                 vs[k + 1], gs[k], gs[k + 1], res.collisions);
    res.thresholds.push_back(sticking_threshold{rb.root, sa});
    brackets.push_back(rb);
  }

  if (!(gs.front() < 0)) {
    res.value = 0.0;
    res.regime = sticking_regime::never_sticks;
  } else if (res.thresholds.empty()) {
    res.value = std::numeric_limits<double>::infinity();
    res.regime = sticking_regime::always_sticks;
  } else {
    res.value = res.thresholds.front().velocity;
    const double grid_ratio = std::pow(options.scan_max / options.scan_min, 1.0 / double(n - 1));
    res.error_estimate = detail::threshold_error(law, particle_mass, co, brackets.front(),
                                                 res.value, grid_ratio, res.collisions);
    if (res.thresholds.size() >= 2 && !res.thresholds[1].sticks_below)
      res.upper_value = res.thresholds[1].velocity;
  }
  return res;
}

/// E_c = ½ m v_c², the critical relative kinetic energy as the paper writes it (SI Eq. 8), with m
/// the mass of ONE particle; +inf when the pair always sticks.
template <class Law>
double critical_energy(const Law& law, double particle_mass,
                       const critical_velocity_options& options = {}) {
  const double v = critical_velocity(law, particle_mass, options).value;
  return 0.5 * particle_mass * v * v;
}

/// G = E_c / (N_c L) (SI Eq. 8) with L = collision_law::natural_length(law): δ_eq for the
/// smooth laws; for the hysteretic law δ_eq is read as N_c/k_n.
template <class Law>
double critical_energy_factor(const Law& law, double particle_mass,
                              const critical_velocity_options& options = {}) {
  return critical_energy(law, particle_mass, options) /
         (law.adhesion() * collision_law::natural_length(law));
}

/// F1(Q) of SI 9: v_c / (δ_eq sqrt(k_n/m)) for the Hookean-JKR law (SI Eq. 6).
inline double critical_velocity_F1(double quality_factor, const critical_velocity_options& o = {}) {
  const auto law = jkr_hooke<double>::from_quality_factor(1.0, 0.25, quality_factor, 1.0);
  return critical_velocity(law, 1.0, o).value;  // k_n = m = 1, δ_eq = 4 N_c/k_n = 1
}

/// F2(Q) of SI 9: v_c / (δ_eq sqrt(k_n/m) (N_c/k_n)^{1/6}) for the Hertzian-DMT law (SI Eq. 7).
inline double critical_velocity_F2(double quality_factor, const critical_velocity_options& o = {}) {
  const auto law = dmt_hertz<double>::from_quality_factor(1.0, 1.0, quality_factor, 1.0);
  return critical_velocity(law, 1.0, o).value;  // k_n = N_c = m = 1, δ_eq = 1
}

/// F_h(Q, k'_n/k_n): v_c / ((N_c/k_n) sqrt(k_n/m)) for the hysteretic law.
inline double critical_velocity_F_hysteretic(double quality_factor, double stiffness_ratio,
                                             const critical_velocity_options& o = {}) {
  const auto law = dmt_hooke_hysteretic<double>::from_quality_factor(1.0, stiffness_ratio, 1.0,
                                                                     quality_factor, 1.0);
  return critical_velocity(law, 1.0, o).value;
}

/// G(Q) = E_c/(N_c δ_eq) = 2 F1² for the Hookean-JKR law (½ m v_c² with k_n δ_eq = 4 N_c).
inline double critical_energy_G_jkr(double quality_factor, const critical_velocity_options& o = {}) {
  const double f = critical_velocity_F1(quality_factor, o);
  return 2 * f * f;
}

/// G(Q) = E_c/(N_c δ_eq) = F2²/2 for the Hertzian-DMT law (k_n δ_eq^{3/2} = N_c).
inline double critical_energy_G_dmt(double quality_factor, const critical_velocity_options& o = {}) {
  const double f = critical_velocity_F2(quality_factor, o);
  return 0.5 * f * f;
}

/// G(Q, k'_n/k_n) = E_c/(N_c · N_c/k_n) = F_h²/2 for the hysteretic law.
inline double critical_energy_G_hysteretic(double quality_factor, double stiffness_ratio,
                                           const critical_velocity_options& o = {}) {
  const double f = critical_velocity_F_hysteretic(quality_factor, stiffness_ratio, o);
  return 0.5 * f * f;
}

}  // namespace cohesive
