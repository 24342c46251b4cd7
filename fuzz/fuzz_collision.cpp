// fuzz/fuzz_collision.cpp: the collision solver (collision.hpp): collide and critical_velocity.
//
// Input bytes → one law (Hookean-JKR, Hertzian-DMT, hysteretic; or one of the peer codes' laws:
// full JKR with either detachment rule, Luding with either update, Hooke + reversible adhesion,
// Hooke + a Willett liquid bridge; double) with parameters in the documented ranges (k_n 1e-6 …
// 1e9, N_c 0 or 1e-6 … 1e4, Q 0.05 … 1e4, k'_n/k_n 1 + 1e-9 … 1e3, particle mass 1e-6 … 1e6,
// impact speed 1e-4 … 1e4 natural velocities; the peer laws' from the same decades), and options (every
// stepper, tolerances 1e-12 … 1e-3, SMALL max_steps and max_time so that no input can run long);
// one input in sixteen asks for critical_velocity over a narrow scan instead.
// The call must return or throw cohesive::invalid_parameter or cohesive::collision_error, and
// nothing else; GSL's error handler must be the caller's again afterwards. A returned outcome
// must be self-consistent (stuck ⇔ not separated; a stuck pair has no rebound and an infinite
// contact time; 0 ≤ e ≤ 1; max_overlap below the undamped bound; at most max_steps steps), and for
// N_c = 0 Hookean laws the restitution must match exp(−π/sqrt(8Q² − 1)). A critical velocity
// must be ≥ 0 or +inf, consistent with its regime, with thresholds sorted inside the scan.
#include <cohesive/adhesion_parts.hpp>
#include <cohesive/adhesive.hpp>
#include <cohesive/collision.hpp>
#include <cohesive/jkr.hpp>
#include <cohesive/liquid_bridge.hpp>
#include <cohesive/luding.hpp>

#include <gsl/gsl_errno.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <limits>
#include <optional>
#include <string>

#include "fuzz_support.hpp"
#include "robustness_checks.hpp"
#include "robustness_collision.hpp"

namespace robustness {

// Failure-message prefixes of the peer codes' laws (the paper's laws have theirs in
// robustness_checks.hpp).
inline std::string describe(const cohesive::jkr<double>& l) {
  const auto& p = l.parameters();
  char text[200];
  std::snprintf(text, sizeof text, "jkr{E* = %.17g, R* = %.17g, γ = %.17g, η = %.17g, rule %d}: ",
                p.effective_modulus, p.effective_radius, p.surface_energy, p.damping,
                static_cast<int>(p.detachment));
  return text;
}
inline std::string describe(const cohesive::luding<double>& l) {
  const auto& p = l.parameters();
  char text[240];
  std::snprintf(text, sizeof text,
                "luding{k1 = %.17g, k2 = %.17g, kc = %.17g, phi = %.17g, R* = %.17g, γ = %.17g, "
                "update %d}: ",
                p.loading_stiffness, p.unloading_stiffness, p.adhesive_stiffness, p.plastic_depth,
                p.effective_radius, p.damping, static_cast<int>(p.update));
  return text;
}
template <class Rep, class Adh>
std::string describe(const cohesive::with_adhesion<Rep, Adh>& l) {
  char text[200];
  std::snprintf(text, sizeof text, "with_adhesion{k = %.17g, γ = %.17g, N_c = %.17g, range %.17g}: ",
                l.repulsive().stiffness(), l.repulsive().damping(), l.adhesion(),
                cohesive::interaction_range(l));
  return text;
}

}  // namespace robustness

namespace {

using fuzz::byte_source;
using fuzz::ld;

void sentinel_handler(const char*, const char*, int, int) {}

double in_decades(byte_source& in, double lo, double hi) {
  return static_cast<double>(in.log_uniform(static_cast<ld>(lo), static_cast<ld>(hi)));
}

double quality_factor(byte_source& in) { return in_decades(in, std::log10(0.05), 4); }

cohesive::ode_stepper stepper(byte_source& in) {
  return static_cast<cohesive::ode_stepper>(in.below(12));
}

template <class Law>
void run(byte_source& in, const std::optional<Law>& made) {
  if (!made) return;
  const Law& law = *made;
  robustness::verdict v;
  v.set_context(robustness::describe(law));
  const double m = in_decades(in, -6, 6);
  const double nc = law.adhesion();
  const double v0 = nc > 0 ? cohesive::collision_law::natural_velocity(law, m) : 1.0;
  gsl_error_handler_t* const mine = &sentinel_handler;
  gsl_set_error_handler(mine);
  const bool critical = in.below(16) == 0;
  try {
    if (!critical) {
      const double impact = v0 * in_decades(in, -4, 4);
      cohesive::collision_options o;
      o.tolerance = in_decades(in, -12, -3);
      o.stepper = stepper(in);
      o.max_steps = 1 + in.below(5000);
      o.max_time = in_decades(in, -1, 5);
      o.stop_when_captured = in.flag();
      o.stiffness_step_limit = 1 + in.below(30000);
      char text[200];
      std::snprintf(text, sizeof text, "m = %.17g, v = %.17g, tol = %.3g, %s, max_steps %lu: ", m,
                    impact, o.tolerance, cohesive::stepper_name(o.stepper), o.max_steps);
      v.set_context(v.context() + text);
      const cohesive::collision_outcome r = cohesive::collide(law, m, impact, o);
      robustness::check_outcome(v, law, m, impact, o, r);
      // Without adhesion the Hookean laws are a linear spring–dashpot on m_eff = m/2.
      if constexpr (std::is_same<Law, cohesive::jkr_hooke<double>>::value ||
                    std::is_same<Law, cohesive::dmt_hooke_hysteretic<double>>::value) {
        if (nc == 0 && o.tolerance <= 1e-9 && r.end != cohesive::collision_end::time_limit) {
          const double e = law.restitution_without_adhesion(m);
          v.near(r.restitution, e, 1e-5 * (1 + e) + 1e3 * o.tolerance,
                 "N_c = 0: restitution differs from exp(−π/sqrt(8Q² − 1))");
        }
      }
    } else {
      cohesive::critical_velocity_options o;
      o.relative_tolerance = in_decades(in, -4, -1.5);
      o.integration_tolerance = in.flag() ? 0.0 : in_decades(in, -10, -6);
      o.scan_min = in_decades(in, -3, 0);
      o.scan_max = o.scan_min * in_decades(in, 0.5, 3);
      o.points_per_decade = 1 + static_cast<int>(in.below(3));
      o.stepper = in.flag() ? cohesive::ode_stepper::automatic : cohesive::ode_stepper::rk8pd;
      const cohesive::critical_velocity_result r = cohesive::critical_velocity(law, m, o);
      robustness::check_critical(v, r);
    }
  } catch (const cohesive::invalid_parameter&) {
  } catch (const cohesive::collision_error&) {
  } catch (const std::exception& e) {
    std::fprintf(stderr, "\n*** unexpected exception: %s: %s\n", v.context().c_str(), e.what());
    __builtin_trap();
  } catch (...) {
    std::fprintf(stderr, "\n*** unexpected non-standard exception: %s\n", v.context().c_str());
    __builtin_trap();
  }
  v.require(gsl_set_error_handler(nullptr) == mine, "GSL error handler not restored");
  fuzz::require(v);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  byte_source in(data, size);
  const double k = in_decades(in, -6, 9);
  const double nc = in.below(6) == 0 ? 0.0 : in_decades(in, -6, 4);
  const double q = quality_factor(in);
  try {
    switch (in.below(7)) {
      case 3: {  // full JKR: E* from k_n, R* and γ over decades, η_n0 from Q at the rest overlap
        cohesive::jkr<double>::params p{};
        p.effective_modulus = in_decades(in, 3, 12);
        p.effective_radius = in_decades(in, -7, 0);
        p.surface_energy = in_decades(in, -4, 1);
        p.detachment = in.flag() ? cohesive::jkr_detachment::displacement_limit
                                 : cohesive::jkr_detachment::force_minimum;
        const cohesive::jkr<double> undamped(p);
        const double d_eq = undamped.equilibrium_overlap();
        const double a_eq = undamped.contact_radius(d_eq);
        p.damping = std::sqrt(undamped.stiffness_at(d_eq) / 0.5) / (q * a_eq);  // m_eff = 1/2
        run(in, std::optional<cohesive::jkr<double>>(cohesive::jkr<double>(p)));
        break;
      }
      case 4: {  // Luding
        cohesive::luding<double>::params p{};
        p.loading_stiffness = k;
        p.unloading_stiffness = k * (1 + in_decades(in, -3, 2));
        p.adhesive_stiffness = k * in_decades(in, -3, 1);
        p.plastic_depth = in_decades(in, -4, -1);
        p.effective_radius = in_decades(in, -6, 0);
        p.damping = std::sqrt(k) / q;
        p.update = in.flag() ? cohesive::luding_update::first_order : cohesive::luding_update::exact;
        run(in, std::optional<cohesive::luding<double>>(cohesive::luding<double>(p)));
        break;
      }
      case 5: {  // Hooke + reversible adhesion
        const cohesive::jkr_hooke<double> spring(k, 0, std::sqrt(k) / q);
        const double f0 = nc > 0 ? nc : 1e-3;
        run(in, std::optional<cohesive::with_adhesion<cohesive::jkr_hooke<double>,
                                                      cohesive::reversible_adhesion<double>>>(
                    cohesive::add_adhesion(spring, cohesive::reversible_adhesion<double>(
                                                       f0, k * in_decades(in, -3, 1)))));
        break;
      }
      case 6: {  // Hooke + Willett liquid bridge, R = 2R* of two equal spheres
        const cohesive::jkr_hooke<double> spring(k, 0, std::sqrt(k) / q);
        const double r = in_decades(in, -6, 0);
        const auto bridge = cohesive::liquid_bridge<double>::from_radii(
            r, r, r * r * r * in_decades(in, -5, -1), in_decades(in, -3, 0), 0.2);
        run(in, std::optional<cohesive::with_adhesion<cohesive::jkr_hooke<double>,
                                                      cohesive::liquid_bridge<double>>>(
                    cohesive::add_adhesion(spring, bridge)));
        break;
      }
      case 0:
        run(in, std::optional<cohesive::jkr_hooke<double>>(
                    cohesive::jkr_hooke<double>::from_quality_factor(k, nc, q, 1.0)));
        break;
      case 1: {
        if (nc == 0) {
          run(in, std::optional<cohesive::dmt_hertz<double>>(
                      cohesive::dmt_hertz<double>(k, 0.0, in_decades(in, -3, 3))));
        } else {
          run(in, std::optional<cohesive::dmt_hertz<double>>(
                      cohesive::dmt_hertz<double>::from_quality_factor(k, nc, q, 1.0)));
        }
        break;
      }
      default: {
        const double ratio = 1 + in_decades(in, -9, 3);
        run(in, std::optional<cohesive::dmt_hooke_hysteretic<double>>(
                    cohesive::dmt_hooke_hysteretic<double>::from_quality_factor(k, k * ratio, nc,
                                                                                q, 1.0)));
        break;
      }
    }
  } catch (const cohesive::invalid_parameter& e) {
    // Parameters in the documented ranges must be accepted.
    std::fprintf(stderr, "\n*** documented parameters rejected: %s\n", e.what());
    __builtin_trap();
  }
  return 0;
}
