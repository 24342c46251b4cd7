// cohesive/collision_types.hpp: the options and results of `collide` and `critical_velocity`
// (collision.hpp), and the ODE steppers they offer. Needs neither GSL nor any law.
#pragma once

#include <limits>
#include <stdexcept>
#include <vector>

namespace cohesive {

/// The GSL steppers offered; `automatic` starts with rk8pd and switches to msbdf when the
/// explicit step count shows stiffness (collision_options::stiffness_step_limit).
enum class ode_stepper { automatic, rk2, rk4, rkf45, rkck, rk8pd, rk1imp, rk2imp, rk4imp, bsimp, msadams, msbdf };

inline const char* stepper_name(ode_stepper s) noexcept {
  switch (s) {
    case ode_stepper::automatic: return "automatic";
    case ode_stepper::rk2: return "rk2";
    case ode_stepper::rk4: return "rk4";
    case ode_stepper::rkf45: return "rkf45";
    case ode_stepper::rkck: return "rkck";
    case ode_stepper::rk8pd: return "rk8pd";
    case ode_stepper::rk1imp: return "rk1imp";
    case ode_stepper::rk2imp: return "rk2imp";
    case ode_stepper::rk4imp: return "rk4imp";
    case ode_stepper::bsimp: return "bsimp";
    case ode_stepper::msadams: return "msadams";
    case ode_stepper::msbdf: return "msbdf";
  }
  return "unknown";
}

/// Thrown when the integration itself fails (a GSL error, a non-finite state, a step limit).
class collision_error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct collision_options {
  double tolerance = 1e-10;          ///< local error tolerance, relative and absolute (scaled state)
  ode_stepper stepper = ode_stepper::automatic;
  /// Stop as soon as E < 0 proves capture (laws with `separation_work`; without it the outcome
  /// is always settled at the first receding turning point, collision_law.hpp).
  bool stop_when_captured = true;
  unsigned long max_steps = 2000000; ///< hard limit on accepted steps (then collision_error)
  double max_time = 1e5;             ///< limit on the contact time, in units of the time scale T
  unsigned long stiffness_step_limit = 20000;  ///< automatic: explicit steps before msbdf takes over
};

/// How a collision ended.
enum class collision_end {
  separated,   ///< the law stopped acting while the pair receded (δ = 0 for the shipped laws)
  captured,    ///< E < 0 (or a turning point while engaged): the pair can never separate
  time_limit,  ///< still in contact after max_time without proof either way
  never_separates,  ///< N_c = 0 and an overdamped linear law: δ decays to 0 without reaching it
};

struct collision_outcome {
  bool stuck = false;             ///< true unless separated
  double rebound_velocity = 0;    ///< relative receding speed where the law lets go (>= 0; 0 when stuck)
  double restitution = 0;         ///< rebound_velocity / impact velocity
  double contact_time = 0;        ///< touch (δ = 0) to separation; +inf when stuck
  double max_overlap = 0;         ///< largest δ reached
  collision_end end = collision_end::separated;
  double decision_time = 0;       ///< time at which the outcome was settled
  /// E at the decision point, ½ m_eff δ̇² − W(δ, h): at separation ½ m_eff v_out² > 0; at a receding
  /// turning point −W < 0; continuous in the impact velocity across v_c.
  double escape_energy = 0;
  unsigned long steps = 0;                 ///< accepted steps (main integration)
  unsigned long function_evaluations = 0;  ///< right-hand-side evaluations, event location included
  ode_stepper stepper_used = ode_stepper::rk8pd;  ///< the last stepper used
  bool switched_to_implicit = false;       ///< automatic mode: msbdf took over
  /// δ where the law let go (0 for a law acting in contact only; down to −interaction_range for
  /// a law acting beyond contact); 0 when stuck.
  double separation_overlap = 0;
};

struct critical_velocity_options {
  double relative_tolerance = 1e-8;   ///< wanted relative accuracy of v_c (root search)
  double integration_tolerance = 0;   ///< 0: chosen as 1e-3 × relative_tolerance, within [1e-13, 1e-6]
  double scan_min = 1e-4;             ///< scan range, in units of the law's natural velocity
  double scan_max = 1e4;
  int points_per_decade = 3;          ///< scan resolution (see window_searches)
  /// Narrow windows: at most this many interior extrema of the escape margin on the scan grid
  /// (a dip towards sticking between two separated points, or a bump towards separation between
  /// two stuck ones) are searched by golden section for a hidden sign change; a window narrower
  /// than the grid is then found wherever the grid sees its dip. 0: the grid alone.
  int window_searches = 8;
  ode_stepper stepper = ode_stepper::automatic;
};

/// One switch of the outcome along the impact velocity.
struct sticking_threshold {
  double velocity;          ///< impact velocity of the switch
  bool sticks_below;        ///< true: stuck just below, separated just above
};

/// What the scan found at the lowest impact velocities.
enum class sticking_regime {
  threshold,      ///< stuck below `value`, separated just above it
  always_sticks,  ///< stuck at every scanned velocity: value = +inf
  never_sticks,   ///< separated at the lowest scanned velocity: value = 0
};

struct critical_velocity_result {
  sticking_regime regime = sticking_regime::threshold;
  /// The relative impact velocity below which the pair stays glued (the lowest stuck→separated
  /// switch); +inf when it sticks at every scanned velocity; 0 when it never sticks at the
  /// lowest velocities.
  double value = 0;
  double error_estimate = 0;          ///< root bracket plus integration error, absolute
  /// Above this velocity the pair sticks again (the Hertzian window), +inf when no such switch
  /// was found in the scanned range.
  double upper_value = std::numeric_limits<double>::infinity();
  std::vector<sticking_threshold> thresholds;  ///< every switch found, in increasing velocity
  unsigned long collisions = 0;       ///< collisions integrated
  double natural_velocity = 0;        ///< the velocity unit of the scan and of F1, F2, F_h
  double scan_min = 0, scan_max = 0;  ///< the scanned velocities (dimensional)
};

}  // namespace cohesive
