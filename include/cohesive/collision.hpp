// cohesive/collision.hpp: head-on binary collisions and the critical sticking velocity (seed SI 9).
//
// Two identical particles of mass m (reduced mass m_eff = m/2) touch at δ = 0 approaching with
// relative speed v. The overlap obeys
//     m_eff δ̈ = −N(δ, δ̇, h)                                       (SI Eq. 1, 6, 7)
// with N the law's normal force (positive repulsive). They stay glued when v is below the
// critical velocity v_c; made dimensionless v_c depends on Q alone (and on k'_n/k_n for the
// hysteretic law) (SI 9):
//     Hookean-JKR    v_c = δ_eq sqrt(k_n/m) F1(Q)
//     Hertzian-DMT   v_c = δ_eq sqrt(k_n/m) (N_c/k_n)^{1/6} F2(Q)
//     hysteretic     v_c = (N_c/k_n) sqrt(k_n/m) F_h(Q, k'_n/k_n)      (our scaling)
//     E_c = ½ m v_c² = N_c δ_eq G(Q)   (SI Eq. 8; m is ONE particle's mass, as the paper writes;
//     in terms of the reduced mass E_c = m_eff v_c², so G is twice the "½ m_eff v_c²" factor).
//
// How a collision is decided (docs/collision.md). With E = ½ m_eff δ̇² − W(δ, h), where W is the
// law's `separation_work` (the quasi-static work still needed to reach δ = 0 along the present
// branches), dE/dt ≤ 0 for every law (viscous damping and, for the hysteretic law, loading past
// δ_max only remove energy), and E = ½ m_eff δ̇² ≥ 0 at separation. So E < 0 proves capture.
// Conversely the outcome is settled within the first contact: the receding pair either reaches
// δ = 0 (separation) or turns round inside (where W > 0, hence E < 0: captured).
//
// Integration: GSL odeiv2 adaptive steppers on the scaled state (δ/L, δ̇/V), with a relative
// error control. The hysteretic law's history δ_0 is frozen during each step (the right-hand
// side is then continuous and piecewise smooth) and advanced after it by the law's own kernel;
// the integration restarts at the turning point where the force leaves the loading line, so no
// step straddles that switch. Events (δ = 0 receding, δ̇ = 0) are located to the tolerance by
// re-integrating the last step from its start with a root search on its length. GSL's default error handler (which aborts) is switched
// off for the duration of each call and restored afterwards (process-global state: do not run
// collision analysis concurrently with other GSL code that relies on the handler).
//
// Double precision only. Requires GSL (target cohesive::collision).
#pragma once

#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "dmt_hertz.hpp"
#include "dmt_hooke_hysteretic.hpp"
#include "errors.hpp"
#include "jkr_hooke.hpp"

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
  bool stop_when_captured = true;    ///< stop as soon as E < 0 proves capture
  unsigned long max_steps = 2000000; ///< hard limit on accepted steps (then collision_error)
  double max_time = 1e5;             ///< limit on the contact time, in units of the time scale T
  unsigned long stiffness_step_limit = 20000;  ///< automatic: explicit steps before msbdf takes over
};

/// How a collision ended.
enum class collision_end {
  separated,   ///< δ returned to 0 while receding
  captured,    ///< E < 0 (or a turning point inside the contact): the pair can never separate
  time_limit,  ///< still in contact after max_time without proof either way
  never_separates,  ///< N_c = 0 and an overdamped linear law: δ decays to 0 without reaching it
};

struct collision_outcome {
  bool stuck = false;             ///< true unless separated
  double rebound_velocity = 0;    ///< relative receding speed at separation (>= 0; 0 when stuck)
  double restitution = 0;         ///< rebound_velocity / impact velocity
  double contact_time = 0;        ///< touch to separation; +inf when stuck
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
};

struct critical_velocity_options {
  double relative_tolerance = 1e-8;   ///< wanted relative accuracy of v_c (root search)
  double integration_tolerance = 0;   ///< 0: chosen as 1e-3 × relative_tolerance, within [1e-13, 1e-6]
  double scan_min = 1e-4;             ///< scan range, in units of the law's natural velocity
  double scan_max = 1e4;
  int points_per_decade = 3;          ///< scan resolution: a window narrower than this may be missed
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

namespace detail {

template <class Law> struct is_hysteretic : std::false_type {};
template <class S> struct is_hysteretic<dmt_hooke_hysteretic<S>> : std::true_type {};

// Natural length: δ_eq for the smooth laws, N_c/k_n for the hysteretic one (SI 9).
inline double natural_length(const jkr_hooke<double>& l) { return l.equilibrium_overlap(); }
inline double natural_length(const dmt_hertz<double>& l) { return l.equilibrium_overlap(); }
inline double natural_length(const dmt_hooke_hysteretic<double>& l) {
  return l.adhesion() / l.loading_stiffness();
}

// Natural velocity of SI 9: δ_eq sqrt(k_n/m) (JKR), δ_eq sqrt(k_n/m) (N_c/k_n)^{1/6} (DMT),
// (N_c/k_n) sqrt(k_n/m) (hysteretic).
inline double natural_velocity(const jkr_hooke<double>& l, double m) {
  return l.equilibrium_overlap() * std::sqrt(l.stiffness() / m);
}
inline double natural_velocity(const dmt_hertz<double>& l, double m) {
  return l.equilibrium_overlap() * std::sqrt(l.stiffness() / m) *
         std::pow(l.adhesion() / l.stiffness(), 1.0 / 6.0);
}
inline double natural_velocity(const dmt_hooke_hysteretic<double>& l, double m) {
  return natural_length(l) * std::sqrt(l.loading_stiffness() / m);
}

// Linear stiffness at overlap scale L, for the time scale T = sqrt(m_eff / k(L)).
inline double stiffness_scale(const jkr_hooke<double>& l, double) { return l.stiffness(); }
inline double stiffness_scale(const dmt_hertz<double>& l, double L) { return l.stiffness_at(L); }
inline double stiffness_scale(const dmt_hooke_hysteretic<double>& l, double) {
  return l.loading_stiffness();
}

inline double adhesion_of(const jkr_hooke<double>& l) { return l.adhesion(); }
inline double adhesion_of(const dmt_hertz<double>& l) { return l.adhesion(); }
inline double adhesion_of(const dmt_hooke_hysteretic<double>& l) { return l.adhesion(); }

// Without adhesion the Hookean laws are a linear spring–dashpot on m_eff = m/2 (stiffness k_n):
// overdamped, it never returns to δ = 0 (PHYSICS.md §1). The Hertzian law's damping vanishes
// with δ, so it has no such shortcut.
inline bool is_overdamped_linear(const jkr_hooke<double>& l, double m) {
  return !(l.restitution_without_adhesion(m) > 0);
}
inline bool is_overdamped_linear(const dmt_hooke_hysteretic<double>& l, double m) {
  return !(l.restitution_without_adhesion(m) > 0);
}
inline bool is_overdamped_linear(const dmt_hertz<double>&, double) { return false; }

/// Restores the GSL error handler on scope exit.
class gsl_handler_guard {
 public:
  gsl_handler_guard() : previous_(gsl_set_error_handler_off()) {}
  ~gsl_handler_guard() { gsl_set_error_handler(previous_); }
  gsl_handler_guard(const gsl_handler_guard&) = delete;
  gsl_handler_guard& operator=(const gsl_handler_guard&) = delete;

 private:
  gsl_error_handler_t* previous_;
};

inline const gsl_odeiv2_step_type* gsl_type(ode_stepper s) {
  switch (s) {
    case ode_stepper::rk2: return gsl_odeiv2_step_rk2;
    case ode_stepper::rk4: return gsl_odeiv2_step_rk4;
    case ode_stepper::rkf45: return gsl_odeiv2_step_rkf45;
    case ode_stepper::rkck: return gsl_odeiv2_step_rkck;
    case ode_stepper::automatic:
    case ode_stepper::rk8pd: return gsl_odeiv2_step_rk8pd;
    case ode_stepper::rk1imp: return gsl_odeiv2_step_rk1imp;
    case ode_stepper::rk2imp: return gsl_odeiv2_step_rk2imp;
    case ode_stepper::rk4imp: return gsl_odeiv2_step_rk4imp;
    case ode_stepper::bsimp: return gsl_odeiv2_step_bsimp;
    case ode_stepper::msadams: return gsl_odeiv2_step_msadams;
    case ode_stepper::msbdf: return gsl_odeiv2_step_msbdf;
  }
  return gsl_odeiv2_step_rk8pd;
}

/// RAII owner of a gsl_odeiv2_driver.
class ode_driver {
 public:
  // Error control D_i = ε_abs + ε |y_i| with ε_abs = 1e-14 ε, in effect relative: a state
  // decaying towards 0 (an overdamped creep) keeps its relative precision instead of being stepped
  // across 0 once it falls below an absolute tolerance (tests/unit/test_collision.cpp). Near a
  // zero crossing of a component the steps shrink geometrically for a few steps, then cross.
  ode_driver(const gsl_odeiv2_system* sys, ode_stepper s, double h0, double tol)
      : d_(gsl_odeiv2_driver_alloc_y_new(sys, gsl_type(s), h0, 1e-14 * tol, tol)) {
    if (!d_) throw collision_error("cohesive::collide: GSL could not allocate the ODE driver");
  }
  ~ode_driver() { gsl_odeiv2_driver_free(d_); }
  ode_driver(const ode_driver&) = delete;
  ode_driver& operator=(const ode_driver&) = delete;
  gsl_odeiv2_driver* get() const noexcept { return d_; }

 private:
  gsl_odeiv2_driver* d_;
};

[[noreturn]] inline void fail(const char* what, int status) {
  throw collision_error(std::string("cohesive::collide: ") + what + " (GSL: " +
                        gsl_strerror(status) + ")");
}

/// The scaled collision ODE for one law: y = (δ/L, δ̇/V[, δ_0/L]), time in units of T.
template <class Law>
class collision_system {
 public:
  static constexpr std::size_t dim = 2;

  collision_system(const Law& law, double particle_mass, double length, double time)
      : law_(law), m_eff_(particle_mass / 2), L_(length), T_(time), V_(length / time),
        accel_(time * time / (m_eff_ * length)) {}

  double length() const noexcept { return L_; }
  double time() const noexcept { return T_; }
  double velocity() const noexcept { return V_; }
  unsigned long evaluations() const noexcept { return evaluations_; }

  /// The branch history, frozen during a step (the right-hand side is then a continuous,
  /// piecewise-smooth function of the state) and advanced by the law's own kernel after it.
  const typename Law::history_type& history(const double*) const noexcept { return h_; }

  /// Applies the kernel's history update at the accepted state y (a no-op for stateless laws).
  void commit(const double* y) noexcept {
    const double delta = L_ * y[0];
    if (delta > 0) (void)law_.force(delta, V_ * y[1], m_eff_, h_);
  }

  /// Right-hand side; the law is continued at δ ≤ 0 by its value at δ → 0+ (only trial stages
  /// beyond the separation event see it), so the step that ends on the event is smooth.
  int rhs(const double* y, double* f) noexcept {
    ++evaluations_;
    const double delta = std::max(L_ * y[0], std::numeric_limits<double>::min());
    const double rate = V_ * y[1];
    typename Law::history_type h = history(y);
    const double n = law_.force(delta, rate, m_eff_, h);
    f[0] = y[1];
    f[1] = -accel_ * n;
    return (std::isfinite(f[0]) && std::isfinite(f[1])) ? GSL_SUCCESS : GSL_EBADFUNC;
  }

  /// Forward-difference Jacobian (for the implicit steppers); the system is autonomous.
  int jacobian(const double* y, double* dfdy, double* dfdt) noexcept {
    double f0[dim], f1[dim], yp[dim];
    if (rhs(y, f0) != GSL_SUCCESS) return GSL_EBADFUNC;
    for (std::size_t j = 0; j < dim; ++j) {
      for (std::size_t i = 0; i < dim; ++i) yp[i] = y[i];
      const double h = 1.5e-8 * std::max(std::fabs(y[j]), 1.0);
      yp[j] += h;
      if (rhs(yp, f1) != GSL_SUCCESS) return GSL_EBADFUNC;
      for (std::size_t i = 0; i < dim; ++i) dfdy[i * dim + j] = (f1[i] - f0[i]) / h;
    }
    for (std::size_t i = 0; i < dim; ++i) dfdt[i] = 0;
    return GSL_SUCCESS;
  }

  /// Scaled mechanical energy E / (m_eff V²) = ½ u² − W(δ, h) / (m_eff V²).
  double energy(const double* y) const noexcept {
    const double delta = L_ * y[0];
    return 0.5 * y[1] * y[1] - law_.separation_work(delta, history(y)) / (m_eff_ * V_ * V_);
  }

  static int rhs_thunk(double, const double y[], double f[], void* self) {
    return static_cast<collision_system*>(self)->rhs(y, f);
  }
  static int jac_thunk(double, const double y[], double* dfdy, double dfdt[], void* self) {
    return static_cast<collision_system*>(self)->jacobian(y, dfdy, dfdt);
  }

  gsl_odeiv2_system gsl() noexcept { return gsl_odeiv2_system{&rhs_thunk, &jac_thunk, dim, this}; }

 private:
  const Law& law_;
  double m_eff_, L_, T_, V_, accel_;
  typename Law::history_type h_{};
  unsigned long evaluations_ = 0;
};

/// Re-integrates from (t0, y0) over a length tau with an accurate explicit driver.
template <class System>
void advance(System& sys, const gsl_odeiv2_system* gs, double tol, const double* y0, double tau,
             double* y) {
  for (std::size_t i = 0; i < System::dim; ++i) y[i] = y0[i];
  if (!(tau > 0)) return;
  ode_driver d(gs, ode_stepper::rk8pd, std::min(tau, 1e-3), tol);
  double t = 0;
  const int status = gsl_odeiv2_driver_apply(d.get(), &t, tau, y);
  if (status != GSL_SUCCESS) fail("event location failed", status);
  (void)sys;
}

/// Locates the zero of component `k` of the state inside the last step (t0, y0) → (t0 + h, y1)
/// by the Illinois false-position method on the step length; returns the length and the state.
template <class System>
double locate(System& sys, const gsl_odeiv2_system* gs, double tol, const double* y0, double h,
              std::size_t k, double* y_event) {
  double a = 0, b = h;
  double fa = y0[k];
  double yb[3];
  advance(sys, gs, tol, y0, b, yb);
  double fb = yb[k];
  int side = 0;
  for (int it = 0; it < 200 && (b - a) > tol * std::max(h, 1e-300) * 1e-2; ++it) {
    const double c = (fa == fb) ? 0.5 * (a + b) : b - fb * (b - a) / (fb - fa);
    const double cc = (c > a && c < b) ? c : 0.5 * (a + b);
    double yc[3];
    advance(sys, gs, tol, y0, cc, yc);
    const double fc = yc[k];
    if (fc == 0) { a = b = cc; fb = 0; for (std::size_t i = 0; i < System::dim; ++i) yb[i] = yc[i]; break; }
    if ((fc > 0) == (fb > 0)) {
      b = cc; fb = fc;
      for (std::size_t i = 0; i < System::dim; ++i) yb[i] = yc[i];
      if (side == -1) fa /= 2;
      side = -1;
    } else {
      a = cc; fa = fc;
      if (side == 1) fb /= 2;
      side = 1;
    }
    if (std::fabs(fc) < tol * 1e-3) { b = cc; for (std::size_t i = 0; i < System::dim; ++i) yb[i] = yc[i]; break; }
  }
  for (std::size_t i = 0; i < System::dim; ++i) y_event[i] = yb[i];
  return b;
}

/// Length and time scales of the integration: L = max(natural length, undamped max overlap),
/// T = sqrt(m_eff / k(L)).
template <class Law>
void collision_scales(const Law& law, double m, double v, double& L, double& T) {
  L = std::max(natural_length(law), law.max_overlap(m, v));
  if (!(L > 0) || !std::isfinite(L)) L = natural_length(law) > 0 ? natural_length(law) : 1.0;
  T = std::sqrt(0.5 * m / stiffness_scale(law, L));
}

}  // namespace detail

/// Head-on collision of two identical particles of mass `particle_mass` meeting at δ = 0 with
/// relative approach speed `impact_velocity` > 0 (SI 9). Throws invalid_parameter for a
/// non-positive or non-finite mass or velocity, collision_error when the integration fails.
template <class Law>
collision_outcome collide(const Law& law, double particle_mass, double impact_velocity,
                          const collision_options& options = {}) {
  detail::throw_if_invalid(detail::first_violation(
      {detail::require_positive_finite("collide", "particle_mass", particle_mass),
       detail::require_positive_finite("collide", "impact_velocity", impact_velocity),
       detail::require_positive_finite("collide", "tolerance", options.tolerance)}));
  if (!(detail::adhesion_of(law) > 0) && detail::is_overdamped_linear(law, particle_mass)) {
    collision_outcome never;  // the overdamped linear oscillator never returns to δ = 0
    never.stuck = true;
    never.end = collision_end::never_separates;
    never.contact_time = std::numeric_limits<double>::infinity();
    never.max_overlap = law.max_overlap(particle_mass, impact_velocity);  // upper bound
    never.stepper_used = options.stepper;
    return never;
  }
  detail::gsl_handler_guard guard;

  double L = 0, T = 0;
  detail::collision_scales(law, particle_mass, impact_velocity, L, T);
  detail::collision_system<Law> sys(law, particle_mass, L, T);
  gsl_odeiv2_system gs = sys.gsl();
  constexpr std::size_t dim = detail::collision_system<Law>::dim;
  const double tol = options.tolerance;

  double y[3] = {0, impact_velocity / sys.velocity(), 0};
  double y_prev[3];
  double t = 0;
  collision_outcome out;
  ode_stepper current = options.stepper == ode_stepper::automatic ? ode_stepper::rk8pd : options.stepper;
  bool approaching = true;  // before the first maximum of δ
  double t_captured = -1;   // when E < 0 was first seen (escape-margin mode)
  constexpr double margin_time = 10;  // in units of T
  unsigned long explicit_steps = 0;

  auto finish_separated = [&](double t_end, const double* ye) {
    out.stuck = false;
    out.end = collision_end::separated;
    out.rebound_velocity = std::max(0.0, -ye[1]) * sys.velocity();
    out.restitution = out.rebound_velocity / impact_velocity;
    out.contact_time = t_end * T;
    out.decision_time = out.contact_time;
    out.escape_energy = 0.25 * particle_mass * out.rebound_velocity * out.rebound_velocity;
  };
  auto finish_captured = [&](double t_end, const double* ye) {
    out.stuck = true;
    out.end = collision_end::captured;
    out.contact_time = std::numeric_limits<double>::infinity();
    out.decision_time = t_end * T;
    out.escape_energy = sys.energy(ye) * 0.5 * particle_mass * sys.velocity() * sys.velocity();
  };

  for (;;) {
    detail::ode_driver driver(&gs, current, 1e-3, tol);
    gsl_odeiv2_driver* d = driver.get();
    double h = 1e-3;
    bool restart = false;
    while (!restart) {
      if (out.steps >= options.max_steps)
        throw collision_error("cohesive::collide: more than max_steps steps without an outcome");
      if (t >= options.max_time) {
        out.stuck = true;
        out.end = collision_end::time_limit;
        out.contact_time = std::numeric_limits<double>::infinity();
        out.decision_time = t * T;
        out.escape_energy = sys.energy(y) * 0.5 * particle_mass * sys.velocity() * sys.velocity();
        out.function_evaluations = sys.evaluations();
        out.stepper_used = current;
        return out;
      }
      for (std::size_t i = 0; i < dim; ++i) y_prev[i] = y[i];
      const double t_prev = t;
      const int status = gsl_odeiv2_evolve_apply(d->e, d->c, d->s, &gs, &t, options.max_time, &h, y);
      if (status != GSL_SUCCESS) detail::fail("integration step failed", status);
      ++out.steps;
      const double step = t - t_prev;
      double ye[3];
      // Event: the maximum overlap (δ̇ crosses 0 downwards on the way in).
      if (approaching && y[1] <= 0 && y[0] > 0) {
        const double tau = detail::locate(sys, &gs, tol, y_prev, step, 1, ye);
        out.max_overlap = std::max(out.max_overlap, ye[0] * L);
        approaching = false;
        if (t_captured >= 0 && options.stop_when_captured) {
          finish_captured(t_prev + tau, ye);
          break;
        }
        if constexpr (detail::is_hysteretic<Law>::value) {
          // The force leaves the loading line here: restart from the turning point with the
          // history moved to it, so that no step straddles the switch.
          for (std::size_t i = 0; i < dim; ++i) y[i] = ye[i];
          t = t_prev + tau;
          sys.commit(y);
          gsl_odeiv2_driver_reset(d);
          h = std::max(tau, 1e-6);
          continue;
        }
      }
      // Event: separation (δ crosses 0 while receding).
      if (y[0] <= 0 && y_prev[0] > 0) {
        const double tau = detail::locate(sys, &gs, tol, y_prev, step, 0, ye);
        finish_separated(t_prev + tau, ye);
        break;
      }
      // Event: a receding turning point (δ̇ crosses 0 upwards). δ is smallest there, so if it
      // is <= 0 the pair crossed δ = 0 first within the step (a grazing separation that the
      // continued force turned round): locate that crossing. Otherwise the pair is captured,
      // since W > 0 wherever the receding motion can stop (N_el <= 0); a turning point with
      // E >= 0 is a grazing separation below the resolution and is reported as one.
      if (!approaching && y_prev[1] < 0 && y[1] >= 0) {
        const double tau = detail::locate(sys, &gs, tol, y_prev, step, 1, ye);
        if (ye[0] <= 0) {
          const double tau0 = detail::locate(sys, &gs, tol, y_prev, tau, 0, ye);
          finish_separated(t_prev + tau0, ye);
        } else if (sys.energy(ye) < 0) {
          finish_captured(t_prev + tau, ye);
        } else {
          finish_separated(t_prev + tau, ye);
          out.rebound_velocity = 0;
          out.restitution = 0;
          out.escape_energy = sys.energy(ye) * 0.5 * particle_mass * sys.velocity() * sys.velocity();
        }
        break;
      }
      // Capture proven by the energy. Unless the caller wants the escape margin (the energy at
      // the receding turning point, continuous across v_c), stop at once. With the margin, go on
      // to that turning point, but for at most `margin_time` after the proof: a pair that creeps
      // into the well without turning is deep inside it, far from any threshold.
      // (While approaching, the maximum overlap is still to be located first; a pair that creeps
      // into the well without a maximum is stopped `margin_time` after the proof.)
      out.max_overlap = std::max(out.max_overlap, y[0] * L);
      if (t_captured < 0 && sys.energy(y) < 0) t_captured = t;
      if (t_captured >= 0 && ((!approaching && options.stop_when_captured) ||
                              t - t_captured > margin_time)) {
        finish_captured(t, y);
        break;
      }
      sys.commit(y);
      if (options.stepper == ode_stepper::automatic &&
          current == ode_stepper::rk8pd && ++explicit_steps > options.stiffness_step_limit) {
        current = ode_stepper::msbdf;  // the explicit step count shows stiffness
        out.switched_to_implicit = true;
        restart = true;
      }
    }
    if (!restart) break;
  }
  out.function_evaluations = sys.evaluations();
  out.stepper_used = current;
  return out;
}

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

}  // namespace detail

/// The critical relative impact velocity below which two identical particles stay glued
/// (SI 9), by a logarithmic scan of the escape margin over [scan_min, scan_max] natural
/// velocities (which also checks whether the sticking set is one interval), then a bracketed
/// root search (Illinois) on each switch found. `error_estimate` adds the final bracket width
/// and the shift of the root when the collision is re-integrated 10× more loosely.
/// Without adhesion no collision is integrated: a pair whose energy ½ m_eff δ̇² + U(δ) ≥ 0 cannot
/// be captured, so the answer is never_sticks (v_c = 0), except for an overdamped linear law
/// (Hookean, Q ≤ 1/(2√2)), which never returns to δ = 0: always_sticks (+inf), as `collide` says.
/// Throws invalid_parameter for a non-positive or non-finite mass, relative tolerance or scan
/// bound, scan_max ≤ scan_min or scan_max/scan_min beyond the range, points_per_decade < 1 or
/// more than 1e6 scan points, or a scan whose dimensional velocities (scan bound × the law's
/// natural velocity) are not positive and finite; collision_error when an integration fails.
template <class Law>
critical_velocity_result critical_velocity(const Law& law, double particle_mass,
                                           const critical_velocity_options& options = {}) {
  const double scan_ratio = options.scan_max / options.scan_min;
  detail::throw_if_invalid(detail::first_violation(
      {detail::require_positive_finite("critical_velocity", "particle_mass", particle_mass),
       detail::require_positive_finite("critical_velocity", "relative_tolerance",
                                       options.relative_tolerance),
       detail::require_positive_finite("critical_velocity", "scan_min", options.scan_min),
       detail::require_positive_finite("critical_velocity", "scan_max", options.scan_max),
       detail::require(options.scan_max > options.scan_min, "critical_velocity", "scan_max",
                       options.scan_max, "must exceed scan_min"),
       detail::require(std::isfinite(scan_ratio), "critical_velocity", "scan_max",
                       options.scan_max, "must be within the range of double times scan_min"),
       detail::require(options.points_per_decade >= 1, "critical_velocity", "points_per_decade",
                       options.points_per_decade, "must be at least 1"),
       detail::require(!(std::log10(scan_ratio) * options.points_per_decade > 1e6),
                       "critical_velocity", "points_per_decade", options.points_per_decade,
                       "must give at most 1e6 scan points over log10(scan_max/scan_min) decades")}));
  critical_velocity_result res;
  collision_options co;
  co.stepper = options.stepper;
  co.tolerance = options.integration_tolerance > 0
                     ? options.integration_tolerance
                     : std::min(1e-6, std::max(1e-13, 1e-3 * options.relative_tolerance));

  const double nc = detail::adhesion_of(law);
  if (!(nc > 0)) {
    // No adhesion: E = ½ m_eff δ̇² + U(δ) ≥ 0 with U ≥ 0, so no pair is captured at any speed;
    // only the overdamped linear oscillator never returns to δ = 0 (collide's own shortcut).
    // (A single probe collision would misreport a heavily damped Hertzian pair, whose slow
    // creep back to δ = 0 can outlast max_time.)
    const bool stuck = detail::is_overdamped_linear(law, particle_mass);
    res.collisions = 0;
    res.value = stuck ? std::numeric_limits<double>::infinity() : 0.0;
    res.regime = stuck ? sticking_regime::always_sticks : sticking_regime::never_sticks;
    res.natural_velocity = 0;
    return res;
  }

  const double v0 = detail::natural_velocity(law, particle_mass);
  res.natural_velocity = v0;
  res.scan_min = options.scan_min * v0;
  res.scan_max = options.scan_max * v0;
  detail::throw_if_invalid(detail::first_violation(
      {detail::require(res.scan_min > 0 && std::isfinite(res.scan_min), "critical_velocity",
                       "scan_min", options.scan_min,
                       "times the natural velocity of the law must be positive and finite"),
       detail::require(res.scan_max > 0 && std::isfinite(res.scan_max), "critical_velocity",
                       "scan_max", options.scan_max,
                       "times the natural velocity of the law must be positive and finite")}));
  const double decades = std::log10(scan_ratio);
  const int n = std::max(2, static_cast<int>(std::ceil(decades * options.points_per_decade)) + 1);
  std::vector<double> vs(static_cast<std::size_t>(n)), gs(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    vs[k] = res.scan_min * std::pow(options.scan_max / options.scan_min, double(i) / double(n - 1));
    gs[k] = detail::escape_margin(law, particle_mass, vs[k], co, res.collisions);
  }

  // Illinois false position in log v on g; g >= 0 counts as separated (as in the scan), so a
  // point with g = 0 never collapses the bracket. Returns the root, the half-width of the
  // final bracket, and the secant slope dg/dv across it (from the true g values).
  struct refined {
    double root, half_width, slope;
  };
  auto refine = [&](double a, double b, double fa, double fb) {
    double la = std::log(a), lb = std::log(b);
    double ga = fa, gb = fb;  // true values (fa, fb get halved by Illinois)
    int side = 0;
    for (int it = 0; it < 200 && (lb - la) > options.relative_tolerance * 0.5; ++it) {
      double lc = lb - fb * (lb - la) / (fb - fa);
      if (!(lc > la && lc < lb) || !std::isfinite(lc)) lc = 0.5 * (la + lb);
      // Guard against a one-sided crawl: bisect when the bracket did not halve recently.
      if (it % 8 == 7) lc = 0.5 * (la + lb);
      const double fc = detail::escape_margin(law, particle_mass, std::exp(lc), co, res.collisions);
      if ((fc >= 0) == (fb >= 0)) {
        lb = lc; fb = fc; gb = fc;
        if (side == -1) fa /= 2;
        side = -1;
      } else {
        la = lc; fa = fc; ga = fc;
        if (side == 1) fb /= 2;
        side = 1;
      }
    }
    const double va = std::exp(la), vb = std::exp(lb);
    return refined{0.5 * (va + vb), 0.5 * (vb - va), (gb - ga) / (vb - va)};
  };

  std::vector<refined> brackets;
  for (int i = 0; i + 1 < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const bool sa = gs[k] < 0, sb = gs[k + 1] < 0;
    if (sa == sb) continue;
    const refined rb = refine(vs[k], vs[k + 1], gs[k], gs[k + 1]);
    res.thresholds.push_back(sticking_threshold{rb.root, sa});
    brackets.push_back(rb);
  }

  const bool stuck_low = gs.front() < 0;
  if (!stuck_low) {
    res.value = 0.0;
    res.regime = sticking_regime::never_sticks;
  } else if (res.thresholds.empty()) {
    res.value = std::numeric_limits<double>::infinity();
    res.regime = sticking_regime::always_sticks;
  } else {
    const sticking_threshold& first = res.thresholds.front();
    res.value = first.velocity;
    // Error: the final bracket plus the root shift when the collision at v_c is re-integrated
    // 10x more loosely, |g_loose(v_c) − g(v_c)| over the secant slope of g across the bracket:
    // for a convergent integration the error at the working tolerance is below the change it
    // undergoes when the tolerance is loosened tenfold, so this errs on the safe side.
    collision_options loose = co;
    loose.tolerance = co.tolerance * 10;
    const refined& b = brackets.front();
    const double g_loose = detail::escape_margin(law, particle_mass, res.value, loose, res.collisions);
    const double g_here = detail::escape_margin(law, particle_mass, res.value, co, res.collisions);
    double shift = 0;
    if (b.slope != 0 && std::isfinite(b.slope)) {
      shift = std::fabs(g_loose - g_here) / std::fabs(b.slope);
    } else {
      shift = res.value * (std::pow(options.scan_max / options.scan_min, 1.0 / double(n - 1)) - 1);
    }
    res.error_estimate = b.half_width + shift;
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

/// G = E_c / (N_c δ_eq) (SI Eq. 8); for the hysteretic law δ_eq is read as N_c/k_n.
template <class Law>
double critical_energy_factor(const Law& law, double particle_mass,
                              const critical_velocity_options& options = {}) {
  return critical_energy(law, particle_mass, options) /
         (detail::adhesion_of(law) * detail::natural_length(law));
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
