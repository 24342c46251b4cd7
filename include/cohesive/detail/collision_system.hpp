// cohesive/detail/collision_system.hpp: the scaled ODE of a head-on collision for one law, and
// the location of an event inside an accepted step. Needs GSL (odeiv2).
//
// The overlap obeys m_eff δ̈ = −N(δ, δ̇, h) (Mandal, Nicolas & Pouliquen, PNAS 117 (2020),
// SI Eq. 1, 6, 7), integrated on the scaled state y = (δ/L, δ̇/V) in the time unit T, V = L/T.
#pragma once

#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

#include "../collision_law.hpp"
#include "../normal_law.hpp"
#include "gsl_ode.hpp"
#include "illinois.hpp"

namespace cohesive {
namespace detail {

/// The scaled collision ODE for one law: y = (δ/L, δ̇/V), time in units of T.
template <class Law>
class collision_system {
 public:
  static constexpr std::size_t dim = 2;
  using history_type = typename Law::history_type;

  collision_system(const Law& law, double particle_mass, double length, double time)
      : law_(law), m_eff_(particle_mass / 2), L_(length), T_(time), V_(length / time),
        accel_(time * time / (m_eff_ * length)),
        release_(collision_law::release_overlap(law) / length),
        floor_(continuation_overlap(collision_law::release_overlap(law))) {}

  double length() const noexcept { return L_; }
  double time() const noexcept { return T_; }
  double velocity() const noexcept { return V_; }
  unsigned long evaluations() const noexcept { return evaluations_; }

  /// The branch history, frozen during a step (the right-hand side is then a continuous,
  /// piecewise-smooth function of the state) and advanced by the law's own kernel after it.
  const history_type& history() const noexcept { return h_; }

  /// Whether the law acts at the state y given the history committed so far (normal_law.hpp).
  bool engaged(const double* y) const noexcept {
    return static_cast<bool>(cohesive::engaged(law_, L_ * y[0], h_));
  }

  /// Applies the kernel's history update at the accepted state y (a no-op for stateless laws).
  void commit(const double* y) noexcept {
    const double delta = L_ * y[0];
    if (engaged(y)) (void)law_.force(delta, V_ * y[1], m_eff_, h_);
  }

  /// The separation event function: δ/L − δ_r/L with δ_r = −interaction_range, so it crosses 0
  /// where the law lets go at the latest; it is pinned to the sign of `engaged` where the two
  /// disagree (a law letting go earlier), so its sign always says whether the law acts.
  double release_gap(const double* y) const noexcept {
    double gap = y[0] - release_;
    const bool on = engaged(y);
    if (on && !(gap > 0)) gap = std::numeric_limits<double>::denorm_min();
    if (!on && gap > 0) gap = -std::numeric_limits<double>::denorm_min();
    return gap;
  }

  /// Whether the law let go before its release overlap (release_gap pinned at the state y).
  bool let_go_early(const double* y) const noexcept { return !engaged(y) && y[0] - release_ > 0; }

  /// Right-hand side; the law is continued beyond its release overlap (δ = 0+ by default) by
  /// its value there (only trial stages beyond the separation event see it), so the step that
  /// ends on the event is smooth.
  int rhs(const double* y, double* f) noexcept {
    ++evaluations_;
    const double delta = std::max(L_ * y[0], floor_);
    const double rate = V_ * y[1];
    history_type h = h_;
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

  /// Scaled mechanical energy E / (m_eff V²) = ½ u² − W(δ, h) / (m_eff V²), W the work to
  /// separate completely (collision_law::separation_work).
  double energy(const double* y) const {
    const double delta = L_ * y[0];
    return 0.5 * y[1] * y[1] -
           collision_law::separation_work(law_, delta, h_) / (m_eff_ * V_ * V_);
  }

  /// E in physical units, for a particle mass m = 2 m_eff.
  double physical_energy(const double* y) const { return energy(y) * m_eff_ * V_ * V_; }

  static int rhs_thunk(double, const double y[], double f[], void* self) {
    return static_cast<collision_system*>(self)->rhs(y, f);
  }
  static int jac_thunk(double, const double y[], double* dfdy, double dfdt[], void* self) {
    return static_cast<collision_system*>(self)->jacobian(y, dfdy, dfdt);
  }

  gsl_odeiv2_system gsl() noexcept { return gsl_odeiv2_system{&rhs_thunk, &jac_thunk, dim, this}; }

 private:
  /// Just above the release overlap δ_r: DBL_MIN for δ_r = 0, else δ_r (1 − 4ε).
  static double continuation_overlap(double release) noexcept {
    return release < 0 ? release * (1 - 4 * std::numeric_limits<double>::epsilon())
                       : std::numeric_limits<double>::min();
  }

  const Law& law_;
  double m_eff_, L_, T_, V_, accel_;
  double release_;  // δ_r / L
  double floor_;    // the continuation overlap, just above δ_r
  history_type h_{};
  unsigned long evaluations_ = 0;
};

/// The stepper that locates events inside a step of `main`: the accurate explicit rk8pd, or, when
/// the main integration runs an implicit stepper (a stiff collision: an explicit driver would
/// crawl at its stability limit, finding C8), that stepper.
inline ode_stepper location_stepper(ode_stepper main) noexcept {
  switch (main) {
    case ode_stepper::rk1imp:
    case ode_stepper::rk2imp:
    case ode_stepper::rk4imp:
    case ode_stepper::bsimp:
    case ode_stepper::msbdf:
      return main;
    default:
      return ode_stepper::rk8pd;
  }
}

/// Re-integrates from y0 over a length tau with the event-location driver of `stepper`.
inline void advance(const gsl_odeiv2_system* gs, double tol, const double* y0, double tau,
                    double* y, ode_stepper stepper = ode_stepper::rk8pd) {
  for (std::size_t i = 0; i < 2; ++i) y[i] = y0[i];
  if (!(tau > 0)) return;
  ode_driver d(gs, location_stepper(stepper), std::min(tau, 1e-3), tol);
  double t = 0;
  const int status = gsl_odeiv2_driver_apply(d.get(), &t, tau, y);
  if (status != GSL_SUCCESS) fail("event location failed", status);
}

/// Locates the zero of event(y) inside the last step y0 → y0 + h (event(y0) on the other side)
/// by Illinois on the step length (bisection when `bisect`); returns the length and the state.
/// `stepper` is the main integration's (location_stepper picks the driver from it).
template <class Event>
double locate(const gsl_odeiv2_system* gs, double tol, const double* y0, double h,
              Event&& event, double* y_event, bool bisect = false,
              ode_stepper stepper = ode_stepper::rk8pd) {
  double yb[2], yc[2];
  advance(gs, tol, y0, h, yb, stepper);
  const auto at = [&](double tau) {
    advance(gs, tol, y0, tau, yc, stepper);
    return event(yc);
  };
  const auto keep = [&](double) noexcept {
    for (std::size_t i = 0; i < 2; ++i) yb[i] = yc[i];
  };
  illinois_options o;
  o.width = tol * std::max(h, 1e-300) * 1e-2;
  o.value_tolerance = bisect ? 0 : tol * 1e-3;
  o.bisect_every = bisect ? 1 : 0;
  const illinois_bracket r = illinois(at, 0.0, h, event(y0), event(yb), o, keep);
  for (std::size_t i = 0; i < 2; ++i) y_event[i] = yb[i];
  return r.b;
}

}  // namespace detail
}  // namespace cohesive
