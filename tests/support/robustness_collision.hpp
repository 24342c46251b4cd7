// tests/support/robustness_collision.hpp: what every result of the collision solver must
// satisfy (collision.hpp), shared by fuzz/fuzz_collision.cpp and
// tests/unit/test_collision_robustness.cpp.
#pragma once

#include <cohesive/collision.hpp>

#include <cmath>
#include <cstddef>

#include "robustness_checks.hpp"

namespace robustness {

/// A collision outcome is self-consistent: stuck ⇔ not separated; a stuck pair has no rebound
/// and an infinite contact time; a separated one a finite positive contact time and
/// 0 ≤ e = v_out/v_in ≤ 1 (energy is never created, up to the integration error); max_overlap finite and, for a tolerance of
/// 1e-6 or tighter, below the undamped bound law.max_overlap(m, v); at most max_steps steps.
template <class Law>
void check_outcome(verdict& v, const Law& law, double m, double impact,
                   const cohesive::collision_options& o, const cohesive::collision_outcome& r) {
  using cohesive::collision_end;
  v.require(r.stuck == (r.end != collision_end::separated), "stuck disagrees with end");
  v.require(std::isfinite(r.max_overlap) && r.max_overlap >= 0, "max_overlap not finite or < 0",
            r.max_overlap);
  v.require(r.steps <= o.max_steps, "more steps than max_steps", double(r.steps),
            double(o.max_steps));
  v.require(std::isfinite(r.escape_energy) || r.end == collision_end::never_separates,
            "escape_energy not finite", r.escape_energy);
  if (r.stuck) {
    v.require(r.rebound_velocity == 0 && r.restitution == 0, "stuck with a rebound",
              r.rebound_velocity);
    v.require(std::isinf(r.contact_time) && r.contact_time > 0,
              "stuck with a finite contact time", r.contact_time);
  } else {
    v.require(std::isfinite(r.rebound_velocity) && r.rebound_velocity >= 0,
              "rebound velocity not finite or negative", r.rebound_velocity);
    // (The rebound speed carries the integration error, 1–10× the tolerance typically and
    // 12.6× in finding C7 (msadams at 1.5e-6, an impact 10⁷× the natural velocity): the slack
    // scales with it, as the closed-form restitution check of fuzz_collision does.)
    v.require(r.restitution >= 0 && r.restitution <= 1 + 1e-6 + 1e3 * o.tolerance,
              "restitution outside [0, 1] (energy created)", r.restitution, 1);
    v.require(std::fabs(r.restitution - r.rebound_velocity / impact) <= 1e-12 * (1 + r.restitution),
              "restitution is not rebound/impact", r.restitution, r.rebound_velocity / impact);
    v.require(std::isfinite(r.contact_time) && r.contact_time > 0,
              "separated with a non-finite or non-positive contact time", r.contact_time);
  }
  // Undamped energy bound on the deepest overlap (damping and hysteresis only remove energy).
  const double bound = cohesive::collision_law::max_overlap(law, m, impact);
  if (o.tolerance <= 1e-6 && std::isfinite(bound))
    v.require(r.max_overlap <= bound * (1 + 1e-4) + 1e-300, "max_overlap above the undamped bound",
              r.max_overlap, bound);
}

/// A critical velocity is ≥ 0 or +inf and agrees with its regime; the thresholds found are
/// increasing and inside the scanned range; the upper threshold, if any, is above v_c.
inline void check_critical(verdict& v, const cohesive::critical_velocity_result& r) {
  using cohesive::sticking_regime;
  v.require(!std::isnan(r.value) && r.value >= 0, "critical velocity NaN or negative", r.value);
  switch (r.regime) {
    case sticking_regime::threshold:
      v.require(std::isfinite(r.value) && r.value > 0, "threshold regime without a finite v_c",
                r.value);
      v.require(std::isfinite(r.error_estimate) && r.error_estimate >= 0,
                "error estimate not finite or negative", r.error_estimate);
      break;
    case sticking_regime::always_sticks:
      v.require(std::isinf(r.value), "always_sticks without v_c = +inf", r.value);
      break;
    case sticking_regime::never_sticks:
      v.require(r.value == 0, "never_sticks without v_c = 0", r.value);
      break;
  }
  v.require(!(r.upper_value < r.value), "upper threshold below v_c", r.upper_value, r.value);
  for (std::size_t i = 0; i < r.thresholds.size(); ++i) {
    const double t = r.thresholds[i].velocity;
    v.require(std::isfinite(t) && t >= r.scan_min * (1 - 1e-9) && t <= r.scan_max * (1 + 1e-9),
              "threshold outside the scanned range", t, r.scan_min);
    if (i > 0)
      v.require(t >= r.thresholds[i - 1].velocity, "thresholds not increasing", t,
                r.thresholds[i - 1].velocity);
  }
}

}  // namespace robustness
