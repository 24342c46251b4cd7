// cohesive/collide.hpp: the head-on collision of two identical particles (Mandal, Nicolas &
// Pouliquen, PNAS 117 (2020), SI 9), for any normal law that models the concept
// (collision_law.hpp lists what is asked of it). Include collision.hpp, which documents the
// method; this header holds `collide` and its events. Needs GSL.
#pragma once

#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "collision_law.hpp"
#include "collision_types.hpp"
#include "detail/collision_system.hpp"
#include "detail/gsl_ode.hpp"
#include "errors.hpp"

namespace cohesive {
namespace detail {

/// Length and time units of the integration: L = max(natural length, undamped maximum
/// overlap, interaction range), T = sqrt(m_eff / k(L)).
template <class Law>
void collision_scales(const Law& law, double m, double v, double& L, double& T) {
  const double natural = collision_law::natural_length(law);
  L = std::max(natural, collision_law::max_overlap(law, m, v));
  if (!(L > 0) || !std::isfinite(L)) L = natural > 0 ? natural : 1.0;
  L = std::max(L, -collision_law::release_overlap(law));
  const double k = collision_law::stiffness_scale(law, L);
  if (!(k > 0) || !std::isfinite(k))
    throw collision_error("cohesive::collide: the law's stiffness scale is not positive and finite");
  T = std::sqrt(0.5 * m / k);
}

/// One `collide` call: the integration state, its events and how each ends the collision.
template <class Law>
class collision_run {
 public:
  using system = collision_system<Law>;
  static constexpr std::size_t dim = system::dim;
  static constexpr double margin_time = 10;  ///< escape-margin mode, in units of T

  collision_run(const Law& law, double particle_mass, double impact_velocity,
                const collision_options& options, double length, double time)
      : m_(particle_mass), v_(impact_velocity), o_(options),
        sys_(law, particle_mass, length, time), gs_(sys_.gsl()), tol_(options.tolerance),
        current_(options.stepper == ode_stepper::automatic ? ode_stepper::rk8pd : options.stepper) {
    y_[0] = 0;
    y_[1] = impact_velocity / sys_.velocity();
  }

  collision_outcome run() {
    for (;;) {
      ode_driver driver(&gs_, current_, 1e-3, tol_);
      h_ = 1e-3;
      switch (integrate(driver.get())) {
        case verdict::settled: return finish();
        case verdict::switch_stepper: continue;
        case verdict::go_on: break;
      }
    }
  }

 private:
  enum class verdict { go_on, settled, switch_stepper };

  /// Steps with one driver until the outcome is settled or the stepper must change.
  verdict integrate(gsl_odeiv2_driver* d) {
    for (;;) {
      if (out_.steps >= o_.max_steps)
        throw collision_error("cohesive::collide: more than max_steps steps without an outcome");
      if (t_ >= o_.max_time) return time_limit();
      for (std::size_t i = 0; i < dim; ++i) y_prev_[i] = y_[i];
      t_prev_ = t_;
      const int status = gsl_odeiv2_evolve_apply(d->e, d->c, d->s, &gs_, &t_, o_.max_time, &h_, y_);
      if (status != GSL_SUCCESS) fail("integration step failed", status);
      ++out_.steps;
      step_ = t_ - t_prev_;
      if (approaching_ && y_[1] <= 0 && sys_.engaged(y_)) {
        const verdict r = on_max_overlap(d);
        if (r != verdict::go_on) return r;
        if constexpr (collision_law::has_history<Law>) continue;
      }
      if (!sys_.engaged(y_) && sys_.engaged(y_prev_)) return on_release();
      if (!approaching_ && y_prev_[1] < 0 && y_[1] >= 0) return on_receding_turn();
      if (capture_proven()) return settled_captured(t_, y_);
      sys_.commit(y_);
      if (o_.stepper == ode_stepper::automatic && current_ == ode_stepper::rk8pd &&
          ++explicit_steps_ > o_.stiffness_step_limit) {
        current_ = ode_stepper::msbdf;  // the explicit step count shows stiffness
        out_.switched_to_implicit = true;
        return verdict::switch_stepper;
      }
    }
  }

  /// The maximum overlap (δ̇ crosses 0 downwards on the way in). A law with a history (a
  /// branch that may switch there, as the hysteretic law leaves its loading line) restarts from
  /// that point with the history moved to it, so that no step straddles the switch.
  verdict on_max_overlap(gsl_odeiv2_driver* d) {
    double ye[dim];
    const double tau = locate(&gs_, tol_, y_prev_, step_, velocity_of, ye, false, current_);
    out_.max_overlap = std::max(out_.max_overlap, ye[0] * sys_.length());
    approaching_ = false;
    if (t_captured_ >= 0 && o_.stop_when_captured) return settled_captured(t_prev_ + tau, ye);
    if constexpr (collision_law::has_history<Law>) {
      for (std::size_t i = 0; i < dim; ++i) y_[i] = ye[i];
      t_ = t_prev_ + tau;
      sys_.commit(y_);
      gsl_odeiv2_driver_reset(d);
      h_ = std::max(tau, 1e-6);
    } else {
      (void)d;
    }
    return verdict::go_on;
  }

  /// The law let go while the pair receded (δ = 0 for a law acting in contact only).
  verdict on_release() {
    double ye[dim];
    const double tau = locate_release(step_, sys_.let_go_early(y_), ye);
    settle_separated(t_prev_ + tau, ye);
    return verdict::settled;
  }

  /// A receding turning point (δ̇ crosses 0 upwards). δ is smallest there, so if the law no
  /// longer acts there the pair was let go first within the step (a grazing separation that
  /// the continued force turned round): locate that. Otherwise the pair is captured when
  /// E = −W < 0 (W > 0 wherever the receding motion can stop, where N_el <= 0); E >= 0 is a
  /// grazing separation below the resolution and is reported as one.
  verdict on_receding_turn() {
    double ye[dim];
    const double tau = locate(&gs_, tol_, y_prev_, step_, velocity_of, ye, false, current_);
    if (!sys_.engaged(ye)) {
      const double tau0 = locate_release(tau, sys_.let_go_early(ye), ye);
      settle_separated(t_prev_ + tau0, ye);
    } else if (sys_.energy(ye) < 0) {
      return settled_captured(t_prev_ + tau, ye);
    } else {
      settle_separated(t_prev_ + tau, ye);
      out_.rebound_velocity = 0;
      out_.restitution = 0;
      out_.escape_energy = physical_energy(ye);
    }
    return verdict::settled;
  }

  /// Capture proven by the energy (laws with separation_work only). Unless the caller wants
  /// the escape margin (the energy at the receding turning point, continuous across v_c),
  /// stop at once once the maximum overlap is located; with the margin, go on to that turning
  /// point, but for at most `margin_time` after the proof: a pair that creeps into the well
  /// without turning is deep inside it, far from any threshold.
  bool capture_proven() {
    out_.max_overlap = std::max(out_.max_overlap, y_[0] * sys_.length());
    if constexpr (collision_law::proves_capture_early<Law>) {
      if (t_captured_ < 0 && sys_.energy(y_) < 0) t_captured_ = t_;
      return t_captured_ >= 0 &&
             ((!approaching_ && o_.stop_when_captured) || t_ - t_captured_ > margin_time);
    } else {
      return false;
    }
  }

  /// Locates the release inside [t_prev, t_prev + h]: on release_gap, which crosses 0 at the
  /// release overlap, or by bisection on `engaged` where the law let go `early`, before it.
  double locate_release(double h, bool early, double* ye) {
    const auto gap = [this](const double* y) { return sys_.release_gap(y); };
    return locate(&gs_, tol_, y_prev_, h, gap, ye, early, current_);
  }

  static double velocity_of(const double* y) noexcept { return y[1]; }

  double physical_energy(const double* y) const {
    return sys_.energy(y) * 0.5 * m_ * sys_.velocity() * sys_.velocity();
  }

  void settle_separated(double t_end, const double* ye) {
    out_.stuck = false;
    out_.end = collision_end::separated;
    out_.rebound_velocity = std::max(0.0, -ye[1]) * sys_.velocity();
    out_.restitution = out_.rebound_velocity / v_;
    out_.contact_time = t_end * sys_.time();
    out_.decision_time = out_.contact_time;
    out_.escape_energy = 0.25 * m_ * out_.rebound_velocity * out_.rebound_velocity;
    out_.separation_overlap = ye[0] * sys_.length();
  }

  verdict settled_captured(double t_end, const double* ye) {
    out_.stuck = true;
    out_.end = collision_end::captured;
    out_.contact_time = std::numeric_limits<double>::infinity();
    out_.decision_time = t_end * sys_.time();
    out_.escape_energy = physical_energy(ye);
    return verdict::settled;
  }

  verdict time_limit() {
    out_.stuck = true;
    out_.end = collision_end::time_limit;
    out_.contact_time = std::numeric_limits<double>::infinity();
    out_.decision_time = t_ * sys_.time();
    out_.escape_energy = physical_energy(y_);
    return verdict::settled;
  }

  collision_outcome finish() {
    out_.function_evaluations = sys_.evaluations();
    out_.stepper_used = current_;
    return out_;
  }

  double m_, v_;
  const collision_options& o_;
  system sys_;
  gsl_odeiv2_system gs_;
  double tol_;
  ode_stepper current_;
  double y_[dim] = {0, 0}, y_prev_[dim] = {0, 0};
  double t_ = 0, t_prev_ = 0, step_ = 0, h_ = 1e-3;
  double t_captured_ = -1;   // when E < 0 was first seen
  bool approaching_ = true;  // before the first maximum of δ
  unsigned long explicit_steps_ = 0;
  collision_outcome out_;
};

}  // namespace detail

/// Head-on collision of two identical particles of mass `particle_mass` meeting at δ = 0 with
/// relative approach speed `impact_velocity` > 0 (SI 9), for any normal law (collision_law.hpp).
/// The collision ends when the law stops acting while the pair recedes (`engaged` turns false,
/// normal_law.hpp: at δ = 0 for the shipped laws), or when capture is settled. Throws
/// invalid_parameter for a non-positive or non-finite mass, velocity or tolerance,
/// collision_error when the integration fails.
template <class Law>
collision_outcome collide(const Law& law, double particle_mass, double impact_velocity,
                          const collision_options& options = {}) {
  detail::throw_if_invalid(detail::first_violation(
      {detail::require_positive_finite("collide", "particle_mass", particle_mass),
       detail::require_positive_finite("collide", "impact_velocity", impact_velocity),
       detail::require_positive_finite("collide", "tolerance", options.tolerance)}));
  if (!(law.adhesion() > 0) && collision_law::overdamped_without_adhesion(law, particle_mass)) {
    collision_outcome never;  // the overdamped linear oscillator never returns to δ = 0
    never.stuck = true;
    never.end = collision_end::never_separates;
    never.contact_time = std::numeric_limits<double>::infinity();
    never.max_overlap = collision_law::max_overlap(law, particle_mass, impact_velocity);  // a bound
    never.stepper_used = options.stepper;
    return never;
  }
  detail::gsl_handler_guard guard;
  double L = 0, T = 0;
  detail::collision_scales(law, particle_mass, impact_velocity, L, T);
  return detail::collision_run<Law>(law, particle_mass, impact_velocity, options, L, T).run();
}

}  // namespace cohesive
