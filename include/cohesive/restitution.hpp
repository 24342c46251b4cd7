// cohesive/restitution.hpp: the damping that gives a wanted coefficient of restitution e.
//
// Damping conventions of the library (docs/models.md): the viscous force is positive (repulsive)
// while approaching, and
//   jkr_hooke, dmt_hooke_hysteretic   m_eff γ_n δ̇            γ_n a rate [1/time]
//   dmt_hertz                         m_eff γ_n sqrt(δ) δ̇    γ_n [1/(time length^{1/2})]
//   jkr (full JKR)                    η_n0 m_eff a δ̇         η_n0 [1/(time length)]
// with m_eff = m/2 for two identical particles of mass m (`collide`'s `particle_mass` is m).
//
// Closed forms (no adhesion):
//   linear spring–dashpot, exact     γ_n = −2 ln e ω₀ / sqrt(π² + ln²e),  ω₀ = sqrt(k/m_eff)
//                                    (the half period of the damped oscillator; Schäfer,
//                                    Dippel & Wolf, J. Phys. I France 6 (1996) 5)
//                                    inverse e = exp(−π ζ/sqrt(1 − ζ²)), ζ = γ_n/(2ω₀)
//   quality factor of jkr_hooke      Q = sqrt(k_n/m)/γ_n (m ONE particle's mass) gives, as
//                                    N_c → 0, e = exp(−π/sqrt(8Q² − 1)), so
//                                    Q(e) = sqrt((1 + π²/ln²e)/8)
//   viscous Hertz, first order       dmt_hertz's dashpot m_eff γ_n sqrt(δ) δ̇ (the viscoelastic
//                                    form of Kuwabara & Kono, Jpn. J. Appl. Phys. 26 (1987) 1230,
//                                    and Brilliantov et al., Phys. Rev. E 53 (1996) 5382)
//                                    makes e depend on the impact speed v. To first order in γ_n
//                                    the energy lost along the undamped Hertz path gives
//                                    1 − e² = 4 I γ_n δ_max^{3/2}/v,  I = (2/5) B(3/5, 3/2),
//                                    δ_max = (5 m_eff v²/(4 k_n))^{2/5}; an estimate, whose
//                                    error docs/collision.md measures.
// The LIGGGHTS/EDEM Hertz rule γ = −2 sqrt(5/6) β sqrt(S_n m_eff), S_n = 2E* sqrt(R*δ), is a
// dashpot ∝ δ^{1/4} (Tsuji's form), which none of this library's laws has: not offered here.
// (For that dashpot it is exact: ds = δ^{1/4} dt, y = δ^{5/4} make the motion a linear damped
// oscillator; cf. Antypov & Elliott, EPL 94 (2011) 50004.)
//
// Any law (`damping_for_restitution`): the damping value x at which `collide(make_law(x), m, v)`
// rebounds with restitution e_target, found by bracketing on powers of two from a starting
// guess and the Illinois root finder (detail/illinois.hpp), each evaluation one collision.
// x is whatever `make_law` reads it as (γ_n, η_n0, ...). It assumes e non-increasing in x, as
// for every law here (more damping never returns more energy). For a law that lets go where
// it stops being engaged, the rebound speed falls continuously to 0 as x approaches the
// damping at which the pair is captured (the escape energy is continuous), so every target
// below the undamped restitution is met (checked down to e = 1e-4 for jkr_hooke, jkr and
// dmt_hooke_hysteretic). The solver reports, rather than forces, the targets no damping
// reaches: e above the undamped restitution (hysteresis already takes more), a pair that
// sticks undamped, and a law whose e(x) jumps to 0 at capture or jumps across e_target.
//
// Needs GSL (collision.hpp). Closed forms: Scalar templates; the solver: double.
#pragma once

#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "collide.hpp"
#include "collision_types.hpp"
#include "detail/illinois.hpp"
#include "errors.hpp"
#include "math.hpp"

namespace cohesive {

// ---- closed forms --------------------------------------------------------------------------

namespace detail {
template <class Scalar>
parameter_check require_restitution(const char* fn, Scalar e) noexcept {
  return require(e > Scalar(0) && e <= Scalar(1), fn, "restitution", e, "must lie in (0, 1]");
}
}  // namespace detail

/// γ_n = −2 ln e sqrt(k/m_eff)/sqrt(π² + ln²e): the dashpot rate of a linear spring k with
/// viscous force m_eff γ_n δ̇ whose restitution is exactly e (e = 1 gives 0; e → 0 gives the
/// critical rate 2 sqrt(k/m_eff)). m_eff is the reduced mass (m/2 for two particles of mass m).
template <class Scalar>
Scalar linear_damping_for_restitution(Scalar stiffness, Scalar effective_mass, Scalar restitution) {
  detail::throw_if_invalid(detail::first_violation(
      {detail::require_positive_finite("linear_damping_for_restitution", "stiffness", stiffness),
       detail::require_positive_finite("linear_damping_for_restitution", "effective_mass",
                                       effective_mass),
       detail::require_restitution("linear_damping_for_restitution", restitution)}));
  using std::log;
  using std::sqrt;
  const Scalar minus_log = -log(restitution);  // ≥ 0
  const Scalar pi = detail::pi<Scalar>();
  const Scalar omega0 = sqrt(stiffness) / sqrt(effective_mass);
  // 2 ω₀ L/sqrt(π² + L²) = 2 ω₀ / sqrt((π/L)² + 1): no overflow of L² for tiny e.
  if (minus_log == Scalar(0)) return Scalar(0);
  const Scalar r = pi / minus_log;
  return Scalar(2) * omega0 / sqrt(r * r + Scalar(1));
}

/// e = exp(−π ζ/sqrt(1 − ζ²)), ζ = γ_n/(2 sqrt(k/m_eff)), of the same oscillator; 0 for ζ ≥ 1
/// (it never returns to δ = 0).
template <class Scalar>
Scalar linear_restitution(Scalar stiffness, Scalar effective_mass, Scalar damping) {
  detail::throw_if_invalid(detail::first_violation(
      {detail::require_positive_finite("linear_restitution", "stiffness", stiffness),
       detail::require_positive_finite("linear_restitution", "effective_mass", effective_mass),
       detail::require_nonnegative_finite("linear_restitution", "damping", damping)}));
  return detail::linear_restitution(stiffness, effective_mass, damping);
}

/// Q(e) = sqrt((1 + π²/ln²e)/8): the quality factor Q = sqrt(k_n/m)/γ_n of jkr_hooke and
/// dmt_hooke_hysteretic (m ONE particle's mass) whose restitution without adhesion is e;
/// +inf for e = 1. `from_quality_factor(k_n, N_c, Q(e), m)` then has the damping of
/// linear_damping_for_restitution(k_n, m/2, e).
template <class Scalar>
Scalar quality_factor_for_restitution(Scalar restitution) {
  detail::throw_if_invalid(detail::require_restitution("quality_factor_for_restitution", restitution));
  using std::log;
  using std::sqrt;
  const Scalar minus_log = -log(restitution);
  if (minus_log == Scalar(0)) return std::numeric_limits<Scalar>::infinity();
  const Scalar r = detail::pi<Scalar>() / minus_log;
  return sqrt((Scalar(1) + r * r) / Scalar(8));
}

/// e(Q) = exp(−π/sqrt(8Q² − 1)), 0 for Q ≤ 1/(2√2) (overdamped); the inverse of the above.
template <class Scalar>
Scalar restitution_for_quality_factor(Scalar quality_factor) {
  detail::throw_if_invalid(
      detail::require_positive("restitution_for_quality_factor", "quality_factor", quality_factor));
  using std::exp;
  using std::sqrt;
  if (std::isinf(quality_factor)) return Scalar(1);
  const Scalar s = Scalar(8) * quality_factor * quality_factor - Scalar(1);
  if (!(s > Scalar(0))) return Scalar(0);
  return exp(-detail::pi<Scalar>() / sqrt(s));
}

namespace detail {
/// I = (2/5) B(3/5, 3/2) = ∫₀¹ x^{1/2} sqrt(1 − x^{5/2}) dx.
template <class Scalar>
Scalar hertz_dissipation_integral() noexcept {
  using std::tgamma;
  return Scalar(2) / Scalar(5) * tgamma(Scalar(3) / Scalar(5)) * tgamma(Scalar(3) / Scalar(2)) /
         tgamma(Scalar(21) / Scalar(10));
}
}  // namespace detail

/// First-order restitution of dmt_hertz without adhesion (N = k_n δ^{3/2} + m_eff γ_n sqrt(δ) δ̇)
/// at impact speed v: e ≈ sqrt(1 − 4 I γ_n δ_max^{3/2}/v), δ_max = (5 m_eff v²/(4 k_n))^{2/5}
/// (0 where the bracket is negative). Exact as γ_n → 0; an estimate beyond.
template <class Scalar>
Scalar hertz_restitution_estimate(Scalar stiffness, Scalar effective_mass, Scalar damping,
                                  Scalar impact_velocity) {
  detail::throw_if_invalid(detail::first_violation(
      {detail::require_positive_finite("hertz_restitution_estimate", "stiffness", stiffness),
       detail::require_positive_finite("hertz_restitution_estimate", "effective_mass", effective_mass),
       detail::require_nonnegative_finite("hertz_restitution_estimate", "damping", damping),
       detail::require_positive_finite("hertz_restitution_estimate", "impact_velocity",
                                       impact_velocity)}));
  using std::pow;
  using std::sqrt;
  const Scalar d = pow(Scalar(5) * effective_mass * impact_velocity * impact_velocity /
                           (Scalar(4) * stiffness),
                       Scalar(2) / Scalar(5));
  const Scalar loss =
      Scalar(4) * detail::hertz_dissipation_integral<Scalar>() * damping * d * sqrt(d) / impact_velocity;
  return loss < Scalar(1) ? sqrt(Scalar(1) - loss) : Scalar(0);
}

/// The inverse of hertz_restitution_estimate: γ_n ≈ (1 − e²) v/(4 I δ_max^{3/2}). A first-order
/// estimate (a good starting guess for damping_for_restitution).
template <class Scalar>
Scalar hertz_damping_estimate(Scalar stiffness, Scalar effective_mass, Scalar impact_velocity,
                              Scalar restitution) {
  detail::throw_if_invalid(detail::first_violation(
      {detail::require_positive_finite("hertz_damping_estimate", "stiffness", stiffness),
       detail::require_positive_finite("hertz_damping_estimate", "effective_mass", effective_mass),
       detail::require_positive_finite("hertz_damping_estimate", "impact_velocity", impact_velocity),
       detail::require_restitution("hertz_damping_estimate", restitution)}));
  using std::pow;
  using std::sqrt;
  const Scalar d = pow(Scalar(5) * effective_mass * impact_velocity * impact_velocity /
                           (Scalar(4) * stiffness),
                       Scalar(2) / Scalar(5));
  return (Scalar(1) - restitution) * (Scalar(1) + restitution) * impact_velocity /
         (Scalar(4) * detail::hertz_dissipation_integral<Scalar>() * d * sqrt(d));
}

// ---- any law: the root of e(x) = e_target ---------------------------------------------------

/// How `damping_for_restitution` ended.
enum class restitution_search_status {
  found,                   ///< |e(x) − e_target| ≤ tolerance at x = damping
  above_undamped,          ///< e_target > e(0): the law loses more without damping (damping = 0)
  sticks_without_damping,  ///< the pair sticks at this speed even undamped (damping = 0)
  sticks_before_target,    ///< e(x) falls to 0 (capture) while still above e_target: damping is
                           ///< the capture threshold, restitution the last rebound's e
  discontinuity,           ///< e(x) jumps across e_target at `damping` without capture
  not_bracketed,           ///< e stays above e_target up to the largest damping tried
  iteration_limit,         ///< max_collisions reached: damping is the best point so far
};

inline const char* status_name(restitution_search_status s) noexcept {
  switch (s) {
    case restitution_search_status::found: return "found";
    case restitution_search_status::above_undamped: return "above_undamped";
    case restitution_search_status::sticks_without_damping: return "sticks_without_damping";
    case restitution_search_status::sticks_before_target: return "sticks_before_target";
    case restitution_search_status::discontinuity: return "discontinuity";
    case restitution_search_status::not_bracketed: return "not_bracketed";
    case restitution_search_status::iteration_limit: return "iteration_limit";
  }
  return "unknown";
}

struct restitution_search_options {
  double tolerance = 1e-7;        ///< absolute tolerance on e (stop when |e − e_target| ≤ it)
  double initial_damping = 1;     ///< start of the bracketing, > 0: a guess saves collisions
  unsigned long max_collisions = 400;
  collision_options collision{};  ///< passed to every `collide` (its tolerance ≪ `tolerance`)
};

struct restitution_search_result {
  restitution_search_status status = restitution_search_status::found;
  double damping = 0;                 ///< the damping value found (see status)
  double restitution = 0;             ///< e measured by `collide` at `damping`
  /// Absolute error bound on `damping`: the distance to the root along the final secant, plus
  /// what the integration error on e (10 × the collision tolerance) moves it; for
  /// sticks_before_target / discontinuity the width of the bracket of the jump; 0 when e(0)
  /// already meets the target.
  double error_estimate = 0;
  double undamped_restitution = 0;    ///< e at zero damping (0 when it sticks)
  unsigned long collisions = 0;       ///< collisions integrated
  bool ok() const noexcept { return status == restitution_search_status::found; }
};

/// The damping x with e(collide(make_law(x), particle_mass, impact_velocity)) = target_restitution.
/// `make_law(double x)` returns a law for `collide` (double); x = 0 must be accepted (the
/// undamped law). particle_mass is ONE of two identical particles (m_eff = m/2). Throws
/// invalid_parameter for a mass, speed, tolerance or initial damping that is not positive and
/// finite, or a target outside (0, 1]; collision_error from `collide`.
template <class Factory>
restitution_search_result damping_for_restitution(Factory&& make_law, double particle_mass,
                                                  double impact_velocity,
                                                  double target_restitution,
                                                  const restitution_search_options& options = {}) {
  detail::throw_if_invalid(detail::first_violation(
      {detail::require_positive_finite("damping_for_restitution", "particle_mass", particle_mass),
       detail::require_positive_finite("damping_for_restitution", "impact_velocity",
                                       impact_velocity),
       detail::require_restitution("damping_for_restitution", target_restitution),
       detail::require_positive_finite("damping_for_restitution", "tolerance", options.tolerance),
       detail::require_positive_finite("damping_for_restitution", "initial_damping",
                                       options.initial_damping)}));
  using status = restitution_search_status;
  restitution_search_result r;
  struct sample {
    double x, e;
    bool stuck;
  };
  std::vector<sample> seen;
  const auto evaluate = [&](double x) {
    const collision_outcome o = collide(make_law(x), particle_mass, impact_velocity, options.collision);
    ++r.collisions;
    const double e = o.stuck ? 0.0 : o.restitution;
    seen.push_back({x, e, o.stuck});
    return e;
  };
  const auto at = [&](double x) {
    for (auto it = seen.rbegin(); it != seen.rend(); ++it)
      if (it->x == x) return *it;
    return sample{x, std::numeric_limits<double>::quiet_NaN(), false};
  };
  const double tol = options.tolerance;
  const double e_int = 10 * options.collision.tolerance;
  const auto done = [&](status s, double x) {
    const sample p = at(x);
    r.status = s;
    r.damping = x;
    r.restitution = p.e;
    return r;
  };

  // Zero damping.
  const double e0 = evaluate(0.0);
  r.undamped_restitution = e0;
  if (at(0.0).stuck) return done(status::sticks_without_damping, 0.0);
  if (std::fabs(e0 - target_restitution) <= tol) return done(status::found, 0.0);
  if (e0 < target_restitution) return done(status::above_undamped, 0.0);

  // g(x) = e(x) − e_target: g(0) > tol. Bracket lo < hi with g(lo) > 0 ≥ g(hi) on powers of two.
  const auto g = [&](double x) { return evaluate(x) - target_restitution; };
  // Found at x during the bracketing: the error along the secant to the previous point y.
  const auto found_at = [&](double x, double gx, double y, double gy) {
    const double slope = std::fabs((gy - gx) / (y - x));
    r.error_estimate = slope > 0 ? (std::fabs(gx) + e_int) / slope : std::fabs(y - x);
    return done(status::found, x);
  };
  double lo = 0, hi = options.initial_damping, g_lo = e0 - target_restitution, g_hi = g(hi);
  if (std::fabs(g_hi) <= tol) return found_at(hi, g_hi, lo, g_lo);
  if (g_hi > 0) {
    for (;;) {
      if (r.collisions >= options.max_collisions) return done(status::iteration_limit, hi);
      const double next = 2 * hi;
      if (!std::isfinite(next)) return done(status::not_bracketed, hi);
      lo = hi, g_lo = g_hi;
      hi = next, g_hi = g(hi);
      if (std::fabs(g_hi) <= tol) return found_at(hi, g_hi, lo, g_lo);
      if (g_hi < 0) break;
    }
  } else {
    for (int i = 0; i < 1100; ++i) {
      if (r.collisions >= options.max_collisions) return done(status::iteration_limit, hi);
      const double next = 0.5 * hi;
      if (!(next > 0)) break;  // g stays ≤ 0 down to the smallest double: keep lo = 0
      const double g_next = g(next);
      if (std::fabs(g_next) <= tol) return found_at(next, g_next, hi, g_hi);
      if (g_next > 0) {
        lo = next, g_lo = g_next;
        break;
      }
      hi = next, g_hi = g_next;
    }
  }

  // Illinois on [lo, hi], every fourth step a bisection (e(x) may jump where the pair sticks).
  detail::illinois_options io;
  io.width = 1e-13 * hi;
  io.value_tolerance = tol;
  io.bisect_every = 4;
  io.zero_is_positive = false;
  io.max_iterations = static_cast<int>(options.max_collisions > r.collisions
                                           ? options.max_collisions - r.collisions
                                           : 0);
  const detail::illinois_bracket b = detail::illinois(g, lo, hi, g_lo, g_hi, io, [](double) noexcept {});
  const sample upper = at(b.b), lower = at(b.a);
  const double slope = (b.fa - b.fb) / (b.b - b.a);  // > 0: e falls with damping
  if (std::fabs(upper.e - target_restitution) <= tol) {
    r.error_estimate = std::fmin(b.b - b.a, std::fabs(b.fb) / slope) + e_int / slope;
    return done(status::found, b.b);
  }
  if (std::fabs(lower.e - target_restitution) <= tol) {
    r.error_estimate = std::fmin(b.b - b.a, std::fabs(b.fa) / slope) + e_int / slope;
    return done(status::found, b.a);
  }
  r.error_estimate = b.b - b.a;
  if (b.b - b.a > io.width && r.collisions >= options.max_collisions)
    return done(status::iteration_limit, std::fabs(b.fa) < std::fabs(b.fb) ? b.a : b.b);
  if (upper.stuck) {
    // The last rebound's restitution is the smallest reachable at this speed.
    restitution_search_result out = done(status::sticks_before_target, b.b);
    out.restitution = lower.e;
    return out;
  }
  return done(status::discontinuity, b.b);
}

}  // namespace cohesive
