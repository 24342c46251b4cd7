// cohesive/detail/gsl_ode.hpp: the GSL odeiv2 pieces of the collision solver: the error-handler
// guard, the mapping of ode_stepper to GSL's step types, an RAII driver and the error report.
#pragma once

#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>

#include <string>

#include "../collision_types.hpp"

namespace cohesive {
namespace detail {

/// Switches GSL's aborting error handler off for its lifetime and restores the previous one.
class gsl_handler_guard {
 public:
  gsl_handler_guard() noexcept : previous_(gsl_set_error_handler_off()) {}
  ~gsl_handler_guard() { gsl_set_error_handler(previous_); }
  gsl_handler_guard(const gsl_handler_guard&) = delete;
  gsl_handler_guard& operator=(const gsl_handler_guard&) = delete;

 private:
  gsl_error_handler_t* previous_;
};

/// GSL's step type for `s`; `automatic` starts with rk8pd.
inline const gsl_odeiv2_step_type* gsl_type(ode_stepper s) noexcept {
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

/// Throws collision_error with GSL's description of `status`.
[[noreturn]] inline void fail(const char* what, int status) {
  throw collision_error(std::string("cohesive::collide: ") + what + " (GSL: " +
                        gsl_strerror(status) + ")");
}

/// RAII owner of a gsl_odeiv2_driver.
class ode_driver {
 public:
  // Error control D_i = ε_abs + ε |y_i| with ε_abs = 1e-14 ε, in effect relative: a state
  // decaying towards 0 (an overdamped creep) keeps its relative precision instead of being
  // stepped across 0 once it falls below an absolute tolerance. Near a zero crossing of a
  // component the steps shrink geometrically for a few steps, then cross.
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

}  // namespace detail
}  // namespace cohesive
