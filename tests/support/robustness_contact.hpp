// tests/support/robustness_contact.hpp: the invariants of a composed contact (contact.hpp) and
// of its frictional parts, shared by fuzz/fuzz_contact.cpp and the unit tests.
//
// `check_contact_step` evaluates one step of a contact<Normal, Tangential, Rolling, Twisting> and
// checks, against an independent long double mirror of each part's algorithm started from the
// SAME history the part had before the step (so rounding never accumulates into a divergence):
//   - evaluate(g, dt, h) and evaluate(g, dt, h, power) give the same result and history;
//   - δ ≤ 0 (or NaN) gives zero force and torques and resets every part's history to {};
//   - the result is the sum of the parts (N n + F_t; torques −a_i n×F_t + R_eff n×F_r + M n);
//   - Coulomb: |F_t| ≤ μ F_crit, |F_r| ≤ μ_r F_crit, |M| ≤ μ_tw F_crit (F_crit from the normal
//     law's elastic force and adhesion by the part's coulomb_limit, in long double);
//   - sticking (trial below the limit): the force is the trial spring–dashpot force;
//     sliding (trial above it): the force is AT the limit, along the trial force;
//   - the spring left in the history is the one the force came from (F = −k ξ − damping);
//   - every mechanism's dissipated power is >= 0 (to rounding);
//   - angular momentum: (x_i − x_j) × F + τ_i + τ_j = 0 (only with distinct centres);
//   - finite outputs wherever every quantity the parts form is representable.
// "To rounding" is `contact_ulps` epsilons of the scale of the terms involved (as in
// robustness_checks.hpp), plus a few subnormal quanta.
#pragma once

#include <cohesive/contact.hpp>
#include <cohesive/mindlin.hpp>
#include <cohesive/coulomb.hpp>
#include <cohesive/geometry.hpp>
#include <cohesive/rolling.hpp>
#include <cohesive/tangential.hpp>
#include <cohesive/twisting.hpp>

#include <array>
#include <cmath>
#include <type_traits>

#include "robustness_checks.hpp"

namespace robustness {

constexpr int contact_ulps = 32;

template <int Dim>
using lvec = std::array<ld, Dim>;

template <int Dim, class V>
lvec<Dim> to_l(const V& v) {
  lvec<Dim> r{};
  for (int i = 0; i < Dim; ++i) r[static_cast<std::size_t>(i)] = L(v[i]);
  return r;
}
template <int Dim>
ld dot(const lvec<Dim>& a, const lvec<Dim>& b) {
  ld s = 0;
  for (std::size_t i = 0; i < Dim; ++i) s += a[i] * b[i];
  return s;
}
template <int Dim>
ld norm(const lvec<Dim>& a) {
  ld m = 0;
  for (std::size_t i = 0; i < Dim; ++i) {
    if (std::isnan(a[i])) return a[i];
    m = std::fmax(m, std::fabs(a[i]));
  }
  if (!(m > 0) || std::isinf(m)) return m;
  ld s = 0;
  for (std::size_t i = 0; i < Dim; ++i) s += (a[i] / m) * (a[i] / m);
  return m * std::sqrt(s);
}
template <int Dim>
lvec<Dim> axpy(ld a, const lvec<Dim>& x, const lvec<Dim>& y) {  // a x + y
  lvec<Dim> r{};
  for (std::size_t i = 0; i < Dim; ++i) r[i] = a * x[i] + y[i];
  return r;
}
template <int Dim>
bool all_finite(const lvec<Dim>& a) {
  for (std::size_t i = 0; i < Dim; ++i)
    if (!std::isfinite(a[i])) return false;
  return true;
}
template <class V>
bool finite_vector(const V& v) {
  for (int i = 0; i < static_cast<int>(v.size()); ++i)
    if (!std::isfinite(v[i])) return false;
  return true;
}
template <class T>
bool finite_angular(T w) {
  return std::isfinite(w);
}
template <class T>
bool finite_angular(const cohesive::vector_t<T, 3>& w) {
  return finite_vector(w);
}

/// F_crit in long double, by the part's rule (coulomb.hpp).
inline ld critical_force(cohesive::coulomb_limit rule, ld elastic, ld adhesion) {
  switch (rule) {
    case cohesive::coulomb_limit::repulsive: return std::fmax(elastic + adhesion, 0.0L);
    case cohesive::coulomb_limit::net: return std::fmax(elastic, 0.0L);
    case cohesive::coulomb_limit::thornton: break;
  }
  return std::fabs(elastic + 2 * adhesion);
}
/// The magnitudes F_crit is formed from (for its rounding).
inline ld critical_scale(ld elastic, ld adhesion) { return std::fabs(elastic) + 2 * adhesion; }

/// A spring ξ brought into the tangent plane of n with its length kept, in long double; also
/// returns the uncertainty of the result's direction when ξ is nearly parallel to n (the
/// projection cancels): |ξ| eps |ξ| / |p| (0 when ξ = 0).
template <class T, int Dim>
lvec<Dim> rotate_into_plane(const lvec<Dim>& xi, const lvec<Dim>& n, ld& uncertainty) {
  const ld along = dot<Dim>(xi, n);
  const lvec<Dim> p = axpy<Dim>(-along, n, xi);
  const ld old_len = norm<Dim>(xi), new_len = norm<Dim>(p);
  uncertainty = 0;
  if (!(old_len > 0)) return p;
  if (!(new_len > 0)) {
    uncertainty = old_len;
    return lvec<Dim>{};
  }
  uncertainty = contact_ulps * num<T>::eps() * old_len * (1 + old_len / new_len);
  lvec<Dim> r{};
  for (std::size_t i = 0; i < Dim; ++i) r[i] = p[i] * (old_len / new_len);
  return r;
}

/// F7 (docs/robustness.md): the sliders compare squared norms, |F|² > F_max², which underflow to
/// 0 below sqrt(min) (float 1.1e-19, double 1.5e-154: the cap is skipped and |F| may exceed F_max
/// by any factor) and overflow above sqrt(max) (float 1.8e19, double 1.3e154: the force becomes 0
/// or NaN instead of F_max). coulomb.hpp now has the robust cap (detail::coulomb_cap) and a
/// robust detail::rotate_into_plane; until tangential.hpp and rolling.hpp call the cap, the
/// slider is checked only where these squares are normal numbers.
template <class T>
bool squares_representable(ld x) {
#ifdef ROBUSTNESS_STRICT
  (void)x;
  return true;
#else
  return x == 0 || (x > 2 * std::sqrt(num<T>::tiny()) && x < std::sqrt(num<T>::max()) / 2);
#endif
}

/// One spring–dashpot–slider step (tangential or rolling), mirrored in long double:
/// spring ξ_b before, velocity u, stiffness k, dashpot force −c u, limit f_max.
/// Checks the part's output force f and spring ξ_a against it.
template <class T, int Dim>
void check_slider_impl(verdict& v, const char* part, const lvec<Dim>& xi_b, const lvec<Dim>& n,
                       const lvec<Dim>& u, ld u_scale, ld dt, ld k, ld c, ld f_max,
                       ld f_max_scale, const lvec<Dim>& f, const lvec<Dim>& xi_a, ld power,
                       bool power_known);

template <int Dim>
std::string show(const lvec<Dim>& a) {
  std::string s = "(";
  for (std::size_t i = 0; i < Dim; ++i) {
    char t[40];
    std::snprintf(t, sizeof t, "%s%.9Lg", i ? ", " : "", a[i]);
    s += t;
  }
  return s + ")";
}

template <class T, int Dim>
void check_slider(verdict& v, const char* part, const lvec<Dim>& xi_b, const lvec<Dim>& n,
                  const lvec<Dim>& u, ld u_scale, ld dt, ld k, ld c, ld f_max, ld f_max_scale,
                  const lvec<Dim>& f, const lvec<Dim>& xi_a, ld power, bool power_known) {
  const bool was_ok = v.ok();
  check_slider_impl<T, Dim>(v, part, xi_b, n, u, std::fmax(u_scale, norm<Dim>(u)), dt, k, c,
                            f_max, f_max_scale, f, xi_a, power, power_known);
  if (was_ok && !v.ok()) {
    char text[200];
    std::snprintf(text, sizeof text, ", dt = %.9Lg, k = %.9Lg, c = %.9Lg, F_max = %.9Lg, P = %.9Lg]",
                  dt, k, c, f_max, power);
    v.annotate(" [ξ_b = " + show<Dim>(xi_b) + ", n = " + show<Dim>(n) + ", u = " + show<Dim>(u) +
               ", F = " + show<Dim>(f) + ", ξ_a = " + show<Dim>(xi_a) + text);
  }
}

template <class T, int Dim>
void check_slider_impl(verdict& v, const char* part, const lvec<Dim>& xi_b, const lvec<Dim>& n,
                       const lvec<Dim>& u, ld u_scale, ld dt, ld k, ld c, ld f_max,
                       ld f_max_scale, const lvec<Dim>& f, const lvec<Dim>& xi_a, ld power,
                       bool power_known) {
  // u_scale: the magnitude of the terms u was formed from (its rounding is u_scale eps).
  using N = num<T>;
  const ld e = contact_ulps * N::eps();
  // Subnormal quanta: any coefficient (k, c, or k_t a² etc. formed by the part) may carry an
  // absolute error of a few denorm_min, which the displacements and velocities then multiply.
  // (a non-finite spring left behind is judged below, not allowed to poison the tolerances)
  const ld xi_a_size = all_finite<Dim>(xi_a) ? norm<Dim>(xi_a) : 0;
  const ld slack = 64 * N::denorm() * (1 + k + c + std::fabs(dt)) *
                   (1 + norm<Dim>(xi_b) + xi_a_size + u_scale * (1 + std::fabs(dt)));
  const ld f_len = norm<Dim>(f);
  ld rot_unc = 0;
  const lvec<Dim> xi_r = rotate_into_plane<T, Dim>(xi_b, n, rot_unc);
  const lvec<Dim> xi_t = axpy<Dim>(dt, u, xi_r);
  lvec<Dim> trial{};
  for (std::size_t i = 0; i < Dim; ++i) trial[i] = -k * xi_t[i] - c * u[i];
  const ld trial_len = norm<Dim>(trial);
  const ld trial_tol = k * (rot_unc + e * (norm<Dim>(xi_r) + std::fabs(dt) * u_scale)) +
                       e * (c * u_scale + trial_len) + slack;
  const ld limit_tol = e * (f_max + f_max_scale) + slack;
  if (!all_finite<Dim>(xi_b)) return;  // a history already beyond T's range: no claim
  if (!(u_scale < N::comfortable())) return;  // a sliding velocity the part cannot form
  // The coefficients the part forms (m_eff γ_t, k_t a², …) must be representable (L1).
  if (!(k < N::comfortable()) || !(c < N::comfortable())) return;
  if (!squares_representable<T>(trial_len) || !squares_representable<T>(f_max) ||
      !squares_representable<T>(norm<Dim>(xi_b)) || !squares_representable<T>(norm<Dim>(xi_t)))
    return;  // F7
  if (!(f_max < N::comfortable())) return;  // a limit beyond T's range bounds nothing
  // Coulomb bound.
  v.require(f_len <= f_max + limit_tol, (std::string(part) + ": Coulomb bound exceeded").c_str(),
            f_len, f_max, limit_tol);
  // The rest needs every term of the trial force (and the spring) representable in T.
  const ld terms = k * (norm<Dim>(xi_r) + std::fabs(dt) * u_scale) + c * u_scale;
  if (!(terms < N::comfortable()) || !(f_max < N::comfortable())) return;
  if (trial_len - trial_tol > f_max + limit_tol) {
    // Sliding: at the limit, along the trial force.
    v.require(std::fabs(f_len - f_max) <= limit_tol,
              (std::string(part) + ": sliding but the force is not at the Coulomb limit").c_str(),
              f_len, f_max, limit_tol);
    if (f_max > 64 * limit_tol && trial_len > 64 * trial_tol) {
      const ld cosine = dot<Dim>(f, trial) / (f_len * trial_len);
      v.require(cosine >= 1 - 1e-3L,
                (std::string(part) + ": sliding force not along the trial force").c_str(), cosine,
                1, 1e-3L);
    }
  } else if (trial_len + trial_tol < f_max - limit_tol) {
    // Sticking: the spring–dashpot force.
    lvec<Dim> diff{};
    for (std::size_t i = 0; i < Dim; ++i) diff[i] = f[i] - trial[i];
    v.require(norm<Dim>(diff) <= trial_tol,
              (std::string(part) + ": sticking but the force is not −k ξ − damping").c_str(),
              norm<Dim>(diff), 0, trial_tol);
  }
  // The spring left behind (tangential.hpp, rolling.hpp): sticking, the trial stretch ξ_t;
  // sliding, ξ_t shortened so that k |ξ_a| ≤ F_max, never lengthened ("the spring keeps at most
  // what the slider transmits, and never more than its trial stretch"). A pure dashpot–slider
  // (k = 0) has no spring; a stiffness below the normal range may round to 0 in T.
  const bool sticking = trial_len + trial_tol < f_max - limit_tol;
  const bool sliding = trial_len - trial_tol > f_max + limit_tol;
  if (k > 4 * N::tiny()) {
    const ld xt_len = norm<Dim>(xi_t);
    const ld xi_tol = rot_unc + e * (norm<Dim>(xi_r) + std::fabs(dt) * u_scale + xt_len) + slack / k;
    lvec<Dim> expected = xi_t;
    if (sliding && k * xt_len > f_max) {
      for (std::size_t i = 0; i < Dim; ++i) expected[i] = xi_t[i] * (f_max / (k * xt_len));
    }
    const bool ambiguous = !sticking && !sliding;
    if (!ambiguous) {
      lvec<Dim> diff{};
      for (std::size_t i = 0; i < Dim; ++i) diff[i] = xi_a[i] - expected[i];
      v.require(norm<Dim>(diff) <= xi_tol,
                (std::string(part) + ": spring in the history is not the rule's").c_str(),
                norm<Dim>(diff), 0, xi_tol);
    }
    v.require(norm<Dim>(xi_a) <= xt_len + xi_tol,
              (std::string(part) + ": the spring was lengthened beyond its trial stretch").c_str(),
              norm<Dim>(xi_a), xt_len, xi_tol);
  }
  // Dissipated power >= 0 (to rounding).
  if (power_known && dt > 0) {
    const ld p_tol = e * (f_len * u_scale +
                          k * (dot<Dim>(xi_b, xi_b) + dot<Dim>(xi_a, xi_a)) / (2 * dt)) +
                     k * rot_unc * (norm<Dim>(xi_b) + norm<Dim>(xi_a)) / dt + slack * (1 + 1 / dt);
    if (p_tol / e < N::comfortable())  // (the power's own terms representable)
      v.require(power >= -p_tol, (std::string(part) + ": negative dissipated power").c_str(),
                power, 0, p_tol);
  }
}

template <class T>
void check_twist_impl(verdict& v, const char* part, ld phi_b, ld omega, ld omega_scale, ld dt,
                      ld k, ld c, ld limit, ld limit_scale, ld m, ld phi_a, ld power,
                      bool power_known);

/// The twisting slider (scalar): angle φ_b before, rate ω, stiffness k, dashpot −c ω, limit.
template <class T>
void check_twist(verdict& v, const char* part, ld phi_b, ld omega, ld omega_scale, ld dt, ld k,
                 ld c, ld limit, ld limit_scale, ld m, ld phi_a, ld power, bool power_known) {
  using N = num<T>;
  const bool was_ok = v.ok();
  check_twist_impl<T>(v, part, phi_b, omega, std::fmax(omega_scale, std::fabs(omega)), dt, k, c,
                      limit, limit_scale, m, phi_a, power, power_known);
  if (was_ok && !v.ok()) {
    char text[400];
    std::snprintf(text, sizeof text,
                  " [φ_b = %.17Lg, ω = %.17Lg, dt = %.17Lg, k = %.17Lg, c = %.17Lg, limit = %.17Lg, "
                  "M = %.17Lg, φ_a = %.17Lg]",
                  phi_b, omega, dt, k, c, limit, m, phi_a);
    v.annotate(text);
  }
  (void)N::eps();
}

template <class T>
void check_twist_impl(verdict& v, const char* part, ld phi_b, ld omega, ld omega_scale, ld dt,
                      ld k, ld c, ld limit, ld limit_scale, ld m, ld phi_a, ld power,
                      bool power_known) {
  using N = num<T>;
  const ld e = contact_ulps * N::eps();
  // (a non-finite angle left behind is judged below, not allowed to poison the tolerances)
  const ld phi_a_size = std::isfinite(phi_a) ? std::fabs(phi_a) : 0;
  const ld slack = 64 * N::denorm() * (1 + k + c + std::fabs(dt)) *
                   (1 + std::fabs(phi_b) + phi_a_size + omega_scale * (1 + std::fabs(dt)));
  const ld phi_t = phi_b + omega * dt;
  const ld trial = -k * phi_t - c * omega;
  const ld trial_tol = e * (k * (std::fabs(phi_b) + omega_scale * std::fabs(dt)) + c * omega_scale) + slack;
  const ld limit_tol = e * (limit + limit_scale) + slack;
  if (!std::isfinite(phi_b)) return;  // a history already beyond T's range: no claim
  if (!(omega_scale < N::comfortable())) return;
  if (!(k < N::comfortable()) || !(c < N::comfortable())) return;  // (L1)
  if (!(limit < N::comfortable())) return;
  v.require(std::fabs(m) <= limit + limit_tol,
            (std::string(part) + ": twisting Coulomb bound exceeded").c_str(), m, limit, limit_tol);
  const ld terms = k * (std::fabs(phi_b) + omega_scale * std::fabs(dt)) + c * omega_scale;
  if (!(terms < N::comfortable()) || !(limit < N::comfortable())) return;
  // The trial angle φ_b + ω dt itself must be representable in T (as the slider's stretch).
  if (!(std::fabs(phi_t) + omega_scale * std::fabs(dt) < N::comfortable())) return;
  if (std::fabs(trial) - trial_tol > limit + limit_tol) {
    v.require(std::fabs(std::fabs(m) - limit) <= limit_tol &&
                  (limit <= limit_tol || (m > 0) == (trial > 0)),
              (std::string(part) + ": twisting slides but not at the limit along the trial").c_str(),
              m, trial > 0 ? limit : -limit, limit_tol);
  } else if (std::fabs(trial) + trial_tol < limit - limit_tol) {
    v.near(m, trial, trial_tol, (std::string(part) + ": twisting sticks but M ≠ −k φ − c ω").c_str());
  }
  // The angle left behind (twisting.hpp): sticking, the trial twist φ_t; sliding, φ_t shortened
  // so that k |φ_a| ≤ limit, never lengthened.
  const bool sticking = std::fabs(trial) + trial_tol < limit - limit_tol;
  const bool sliding = std::fabs(trial) - trial_tol > limit + limit_tol;
  if (k > 4 * N::tiny()) {  // (a spring stiffness below the normal range may round to 0 in T)
    const ld phi_tol = e * (std::fabs(phi_b) + omega_scale * std::fabs(dt) + std::fabs(phi_t)) + slack / k;
    // Sliding, the spring is cut to limit/k where k |φ_t| exceeds the limit: the part's limit is
    // known to limit_tol only (F14: a subnormal limit carries few digits), so the cut angle is
    // known to limit_tol/k, and where k |φ_t| lies within limit_tol of the limit either rule's
    // outcome is right.
    const ld spring = k * std::fabs(phi_t);
    const bool cut = sliding && spring > limit + limit_tol;
    const bool ambiguous = sliding && !cut && spring >= limit - limit_tol;
    const ld expected = cut ? phi_t * (limit / spring) : phi_t;
    const ld cut_tol = cut ? limit_tol / k : 0;
    if ((sticking || sliding) && !ambiguous)
      v.require(std::fabs(phi_a - expected) <= phi_tol + cut_tol,
                (std::string(part) + ": twist angle in the history is not the rule's").c_str(),
                phi_a, expected, phi_tol + cut_tol);
    if (ambiguous)
      v.require(std::fabs(phi_a) + phi_tol >= std::fmax(limit - limit_tol, 0.0L) / k,
                (std::string(part) + ": twist angle cut below the limit").c_str(), phi_a,
                (limit - limit_tol) / k, phi_tol);
    v.require(std::fabs(phi_a) <= std::fabs(phi_t) + phi_tol,
              (std::string(part) + ": the twist spring was lengthened beyond its trial").c_str(),
              phi_a, phi_t, phi_tol);
  }
  if (power_known && dt > 0) {
    // (slack / dt: energies below the normal range carry subnormal quanta, which ÷ dt amplifies)
    const ld p_tol = e * (std::fabs(m) * omega_scale + k * (phi_b * phi_b + phi_a * phi_a) / (2 * dt)) +
                     slack * (1 + 1 / dt);
    if (p_tol / e < N::comfortable())
      v.require(power >= -p_tol,
                (std::string(part) + ": twisting: negative dissipated power").c_str(), power, 0,
                p_tol);
  }
}

// ---- the parts, mirrored ------------------------------------------------------------------------

template <class Part>
struct is_none : std::is_same<Part, cohesive::none> {};

template <class T, int Dim>
lvec<Dim> history_vector(const T (&a)[Dim]) {
  lvec<Dim> r{};
  for (std::size_t i = 0; i < Dim; ++i) r[i] = L(a[i]);
  return r;
}

/// Tangential part checks; `f` its force, `hb`/`ha` its history before/after.
template <class T, int Dim>
void check_tangential(verdict& v, const cohesive::cundall_strack<T, Dim>& part,
                      const cohesive::contact_geometry<T, Dim>& g, T dt, ld el, ld nc,
                      const typename cohesive::cundall_strack<T, Dim>::history_type& hb,
                      const typename cohesive::cundall_strack<T, Dim>::history_type& ha,
                      const lvec<Dim>& f, ld power, bool power_known) {
  const auto& p = part.parameters();
  const ld mu = L(p.friction);
  const ld f_max = mu * critical_force(p.limit, el, nc);
  check_slider<T, Dim>(v, "cundall_strack", history_vector<T, Dim>(hb.spring), to_l<Dim>(g.normal),
                       to_l<Dim>(g.tangential_velocity), 0, L(dt), L(p.stiffness),
                       L(g.effective_mass) * L(p.damping), f_max, mu * critical_scale(el, nc), f,
                       history_vector<T, Dim>(ha.spring), power, power_known);
}

template <class T, int Dim>
void check_tangential(verdict& v, const cohesive::viscous_coulomb<T, Dim>& part,
                      const cohesive::contact_geometry<T, Dim>& g, T dt, ld el, ld nc,
                      const typename cohesive::viscous_coulomb<T, Dim>::history_type&,
                      const typename cohesive::viscous_coulomb<T, Dim>::history_type&,
                      const lvec<Dim>& f, ld power, bool power_known) {
  // A slider without a spring: the mirror with k = 0 and a spring that stays zero.
  const auto& p = part.parameters();
  const ld mu = L(p.friction);
  const ld f_max = mu * critical_force(p.limit, el, nc);
  const lvec<Dim> zero{};
  check_slider<T, Dim>(v, "viscous_coulomb", zero, to_l<Dim>(g.normal),
                       to_l<Dim>(g.tangential_velocity), 0, L(dt), 0,
                       L(g.effective_mass) * L(p.damping), f_max, mu * critical_scale(el, nc), f,
                       zero, power, power_known);
}

/// Hertz–Mindlin (mindlin.hpp, Hertz radius a = sqrt(R* δ)): the slider mirror with this step's
/// k_t = 8G*a and c_t = m_eff (γ_t + η_t a), the spring first rescaled by a/a_prev on unloading
/// in the `rescale` mode; the stored radius is this step's a. Its power is not ≥ 0 step by step
/// (k_t grows with a stretched spring), so only the slider's force and spring are mirrored.
template <class T, int Dim>
void check_tangential(verdict& v, const cohesive::mindlin<T, Dim>& part,
                      const cohesive::contact_geometry<T, Dim>& g, T dt, ld el, ld nc,
                      const typename cohesive::mindlin<T, Dim>::history_type& hb,
                      const typename cohesive::mindlin<T, Dim>::history_type& ha,
                      const lvec<Dim>& f, ld, bool) {
  using N = num<T>;
  const auto& p = part.parameters();
  const ld mu = L(p.friction);
  const ld f_max = mu * critical_force(p.limit, el, nc);
  const ld a = g.overlap > T(0) ? std::sqrt(L(g.effective_radius) * L(g.overlap)) : 0;
  v.near(L(ha.radius), a, 4 * N::eps() * a + 4 * N::denorm(),
         "mindlin: the stored contact radius is not sqrt(R* δ)");
  lvec<Dim> xi_b = history_vector<T, Dim>(hb.spring);
  if (p.unloading == cohesive::mindlin_unloading::rescale && L(ha.radius) < L(hb.radius))
    for (std::size_t i = 0; i < Dim; ++i) xi_b[i] *= L(ha.radius) / L(hb.radius);
  const ld k = 8 * L(p.shear_modulus) * L(ha.radius);
  const ld c = L(g.effective_mass) * (L(p.damping) + L(p.damping_per_radius) * L(ha.radius));
  check_slider<T, Dim>(v, "mindlin", xi_b, to_l<Dim>(g.normal), to_l<Dim>(g.tangential_velocity),
                       0, L(dt), k, c, f_max, mu * critical_scale(el, nc), f,
                       history_vector<T, Dim>(ha.spring), 0, false);
}

template <class T, int Dim>
void check_rolling(verdict& v, const cohesive::rolling_sds<T, Dim>& part,
                   const cohesive::contact_geometry<T, Dim>& g, T dt, ld el, ld nc,
                   const typename cohesive::rolling_sds<T, Dim>::history_type& hb,
                   const typename cohesive::rolling_sds<T, Dim>::history_type& ha,
                   const lvec<Dim>& f, ld power, bool power_known) {
  const auto& p = part.parameters();
  const ld mu = L(p.friction);
  const ld f_max = mu * critical_force(p.limit, el, nc);
  // v_roll = R_eff (ω_i − ω_j) × n.
  // Its rounding in T is eps R_eff |ω_i − ω_j| |n| (the cross product may cancel).
  lvec<Dim> u{};
  const lvec<Dim> n = to_l<Dim>(g.normal);
  const ld R = L(g.effective_radius);
  ld u_scale = 0;
  if constexpr (Dim == 3) {
    const lvec<3> w = to_l<3>(g.relative_rotation);
    u = {R * (w[1] * n[2] - w[2] * n[1]), R * (w[2] * n[0] - w[0] * n[2]),
         R * (w[0] * n[1] - w[1] * n[0])};
    // (the part forms ω × n before multiplying by R_eff: it must be representable itself)
    if (!(norm<3>(w) * norm<3>(n) * 2 < num<T>::comfortable())) return;
    u_scale = R * norm<3>(w) * norm<3>(n) * 2;
    u_scale += 4 * R * num<T>::denorm() / num<T>::eps();  // (a subnormal ω × n component)
  } else {
    const ld w = L(g.relative_rotation);
    if (!(std::fabs(w) * norm<2>(n) * 2 < num<T>::comfortable())) return;
    u = {-R * w * n[1], R * w * n[0]};
    u_scale = R * std::fabs(w) * norm<2>(n) + 4 * R * num<T>::denorm() / num<T>::eps();
  }
  check_slider<T, Dim>(v, "rolling_sds", history_vector<T, Dim>(hb.displacement), n, u, u_scale, L(dt),
                       L(p.stiffness), L(p.damping), f_max, mu * critical_scale(el, nc), f,
                       history_vector<T, Dim>(ha.displacement), power, power_known);
}

template <class T>
void check_twisting(verdict& v, const cohesive::twisting_sds<T>& part,
                    const cohesive::contact_geometry<T, 3>& g, T dt, ld el, ld nc,
                    const typename cohesive::twisting_sds<T>::history_type& hb,
                    const typename cohesive::twisting_sds<T>::history_type& ha, ld m, ld power,
                    bool power_known) {
  const auto& p = part.parameters();
  const ld mu = L(p.friction);
  const ld omega = dot<3>(to_l<3>(g.relative_rotation), to_l<3>(g.normal));
  const ld omega_scale = norm<3>(to_l<3>(g.relative_rotation)) * 2 +  // (ω·n may cancel)
                         4 * num<T>::denorm() / num<T>::eps();          // (or be subnormal)
  check_twist<T>(v, "twisting_sds", L(hb.angle), omega, omega_scale, L(dt), L(p.stiffness), L(p.damping),
                 mu * critical_force(p.limit, el, nc), mu * critical_scale(el, nc), m, L(ha.angle),
                 power, power_known);
}

template <class T>
void check_twisting(verdict& v, const cohesive::twisting_marshall<T>& part,
                    const cohesive::contact_geometry<T, 3>& g, T dt, ld el, ld nc,
                    const typename cohesive::twisting_marshall<T>::history_type& hb,
                    const typename cohesive::twisting_marshall<T>::history_type& ha, ld m,
                    ld power, bool power_known) {
  const auto& p = part.parameters();
  const ld a2 = L(g.effective_radius) * std::fmax(L(g.overlap), 0.0L);
  // The part forms a² = R_eff δ and k_t a², m_eff γ_t a²: all must be representable.
  if (!(a2 * (1 + L(p.stiffness) + L(g.effective_mass) * L(p.damping)) < num<T>::comfortable()))
    return;
  // … and not below the normal range (a subnormal a², k_t or m_eff γ_t loses its digits before
  // the next factor multiplies it).
  const ld mg = L(g.effective_mass) * L(p.damping);
  if ((a2 > 0 && a2 < 4 * num<T>::tiny()) || L(p.stiffness) < 4 * num<T>::tiny() ||
      (mg > 0 && mg < 4 * num<T>::tiny()) || !(mg < num<T>::comfortable()))
    return;
  const ld mu = 2.0L / 3.0L * L(p.friction) * std::sqrt(a2);
  const ld omega = dot<3>(to_l<3>(g.relative_rotation), to_l<3>(g.normal));
  const ld omega_scale = norm<3>(to_l<3>(g.relative_rotation)) * 2 +
                         4 * num<T>::denorm() / num<T>::eps();
  // The limit is the product ((2/3 μ) sqrt(a²)) F_crit: a subnormal partial product loses its
  // digits before F_crit multiplies it, an absolute error up to (min normal) F_crit.
  const ld crit = critical_force(p.limit, el, nc);
  check_twist<T>(v, "twisting_marshall", L(hb.angle), omega, omega_scale, L(dt), L(p.stiffness) * a2 / 2,
                 L(g.effective_mass) * L(p.damping) * a2 / 2, mu * crit,
                 mu * critical_scale(el, nc) + 8 * num<T>::tiny() / num<T>::eps() * (1 + crit), m,
                 L(ha.angle), power, power_known);
}

// ---- the whole contact ---------------------------------------------------------------------------

/// Every history field of a part is zero (a fresh contact).
template <class H>
bool history_is_fresh(const H& h) {
  if constexpr (std::is_empty<H>::value) {
    (void)h;
    return true;
  } else {
    const unsigned char* b = reinterpret_cast<const unsigned char*>(&h);
    for (std::size_t i = 0; i < sizeof(H); ++i)
      if (b[i] != 0) return false;
    return true;
  }
}
template <class H>
bool history_equal(const H& a, const H& b) {
  if constexpr (std::is_empty<H>::value) {
    (void)a;
    (void)b;
    return true;
  } else {
    return std::memcmp(&a, &b, sizeof(H)) == 0;
  }
}

// (F9, make_geometry's |x_i − x_j| under- or overflowing as sqrt of the squared norm, is fixed
// in geometry.hpp: the normal is checked at every distance.)

/// What the caller knows about the pair besides the geometry (for angular momentum).
template <class T, int Dim>
struct pair_state {
  cohesive::vector_t<T, Dim> x_i, x_j;
  T radius_i, radius_j;
};

template <class Contact, int Dim>
cohesive::contact_result<typename Contact::scalar_type, Dim> check_contact_step_impl(
    verdict& v, const Contact& c, const cohesive::contact_geometry<typename Contact::scalar_type, Dim>& g,
    typename Contact::scalar_type dt, typename Contact::history_type& h,
    const pair_state<typename Contact::scalar_type, Dim>& pair, bool demand_finite);

/// One step of `c` at geometry `g`, history `h` (updated), with every invariant above. Returns
/// the result. `demand_finite`: the caller vouches that every quantity is representable.
template <class Contact, int Dim>
cohesive::contact_result<typename Contact::scalar_type, Dim> check_contact_step(
    verdict& v, const Contact& c, const cohesive::contact_geometry<typename Contact::scalar_type, Dim>& g,
    typename Contact::scalar_type dt, typename Contact::history_type& h,
    const pair_state<typename Contact::scalar_type, Dim>& pair, bool demand_finite) {
  using T = typename Contact::scalar_type;
  const bool was_ok = v.ok();
  const cohesive::contact_result<T, Dim> r =
      check_contact_step_impl<Contact, Dim>(v, c, g, dt, h, pair, demand_finite);
  if (was_ok && !v.ok()) {
    char text[300];
    std::snprintf(text, sizeof text,
                  " [geometry: δ = %.17Lg, δ̇ = %.17Lg, R_eff = %.17Lg, m_eff = %.17Lg, a_i = %.17Lg, "
                  "dt = %.17Lg; ",
                  L(g.overlap), L(g.overlap_rate), L(g.effective_radius), L(g.effective_mass),
                  L(g.arm_i), L(dt));
    std::string w;
    if constexpr (Dim == 3) w = show<3>(to_l<3>(g.relative_rotation));
    else w = show<1>(lvec<1>{L(g.relative_rotation)});
    v.annotate(text + std::string("n = ") + show<Dim>(to_l<Dim>(g.normal)) + ", v_t = " +
               show<Dim>(to_l<Dim>(g.tangential_velocity)) + ", Δω = " + w + "]");
  }
  return r;
}

template <class Contact, int Dim>
cohesive::contact_result<typename Contact::scalar_type, Dim> check_contact_step_impl(
    verdict& v, const Contact& c, const cohesive::contact_geometry<typename Contact::scalar_type, Dim>& g,
    typename Contact::scalar_type dt, typename Contact::history_type& h,
    const pair_state<typename Contact::scalar_type, Dim>& pair, bool demand_finite) {
  using T = typename Contact::scalar_type;
  using H = typename Contact::history_type;
  using Normal = typename Contact::normal_type;
  using Tang = typename Contact::tangential_type;
  using Roll = typename Contact::rolling_type;
  using Twist = typename Contact::twisting_type;
  using N = num<T>;
  const H before = h;
  H h_plain = before, h_power = before;
  cohesive::power_breakdown<T> power;
  const cohesive::contact_result<T, Dim> r = c.evaluate(g, dt, h_plain);
  const cohesive::contact_result<T, Dim> rp = c.evaluate(g, dt, h_power, power);
  h = h_power;
  auto same_vec = [](const auto& a, const auto& b) {
    for (int i = 0; i < static_cast<int>(a.size()); ++i)
      if (!same(a[i], b[i])) return false;
    return true;
  };
  auto same_ang = [&](const auto& a, const auto& b) {
    if constexpr (Dim == 3) return same_vec(a, b);
    else return same(a, b);
  };
  v.require(same_vec(r.force, rp.force) && same_ang(r.torque_i, rp.torque_i) &&
                same_ang(r.torque_j, rp.torque_j) && same(r.normal_force, rp.normal_force),
            "evaluate() with and without the power breakdown give different results");
  v.require(history_equal(h_plain, h_power),
            "evaluate() with and without the power breakdown leave different histories");
  // Where the normal law does not act (normal_law.hpp; δ ≤ 0 or NaN for the paper's laws).
  if (!cohesive::engaged(c.normal(), g.overlap, before.normal())) {
    bool zero = r.force.isZero(0) && r.normal_force == T(0);
    if constexpr (Dim == 3) zero = zero && r.torque_i.isZero(0) && r.torque_j.isZero(0);
    else zero = zero && r.torque_i == T(0) && r.torque_j == T(0);
    v.require(zero, "law not engaged (δ ≤ 0 or NaN): force and torques must be zero");
    v.require(history_is_fresh(h_power), "law not engaged (δ ≤ 0 or NaN): history not reset to {}");
    // At separation the springs' energy leaves with the history and is booked as dissipated
    // in this step (contact.hpp, release_springs): never negative, zero for the normal parts.
    v.require(power.normal_damping == T(0) && power.hysteresis == T(0),
              "δ ≤ 0: normal dissipated power not zero", L(power.normal_damping));
    v.require(!(power.tangential < T(0)) && !(power.rolling < T(0)) && !(power.twisting < T(0)),
              "δ ≤ 0: negative released spring energy", L(power.total()));
    if (demand_finite)
      v.require(std::isfinite(power.total()), "δ ≤ 0: released spring energy not finite",
                L(power.total()));
    return r;
  }
  // 1. Normal.
  typename Normal::history_type hn = before.normal();
  const cohesive::normal_force_parts<T> np =
      c.normal().force_parts(g.overlap, g.overlap_rate, g.effective_mass, hn);
  v.require(same(r.normal_force, np.total), "normal force differs from the law's", L(r.normal_force),
            L(np.total));
  v.require(history_equal(h_power.normal(), hn), "normal history differs from the law's");
  v.require(!(power.normal_damping < T(0)) || !(g.effective_mass >= T(0)),
            "negative normal-damping power", L(power.normal_damping));
  v.require(!(power.hysteresis < T(0)), "negative hysteresis power", L(power.hysteresis));
  const T adhesion = c.normal().adhesion();
  const ld el = L(np.elastic), nc = L(adhesion);
  // The mirrors need finite inputs (garbage in, e.g. an infinite overlap, is only checked for
  // the structural invariants above and below).
  const bool finite_in = std::isfinite(np.elastic) && std::isfinite(dt) && std::isfinite(g.overlap) &&
                   std::isfinite(g.effective_mass) && std::isfinite(g.effective_radius) &&
                   finite_vector(g.normal) && finite_vector(g.tangential_velocity) &&
                   finite_angular(g.relative_rotation) && std::isfinite(g.arm_i) &&
                   std::isfinite(g.arm_j) &&
                   critical_scale(el, nc) < N::comfortable();  // (F_crit forms N_el + 2 N_c)
  cohesive::vector_t<T, Dim> force = np.total * g.normal;
  cohesive::angular_t<T, Dim> tau_i{}, tau_j{};
  if constexpr (Dim == 3) {
    tau_i.setZero();
    tau_j.setZero();
  } else {
    tau_i = T(0);
    tau_j = T(0);
  }
  ld force_scale = std::fabs(L(np.total));
  ld torque_scale = 0;
  // 2. Tangential.
  if constexpr (!is_none<Tang>::value) {
    typename Tang::history_type ht = before.tangential();
    T pw = T(0);
    const cohesive::vector_t<T, Dim> ft =
        c.tangential().template force<true>(g, dt, np.elastic, adhesion, ht, &pw);
    v.require(history_equal(h_power.tangential(), ht), "tangential history differs from the part's");
    v.require(same(power.tangential, pw), "tangential power differs from the part's");
    if (finite_in) check_tangential<T, Dim>(v, c.tangential(), g, dt, el, nc, before.tangential(), ht, to_l<Dim>(ft),
                     L(pw), true);
    force += ft;
    force_scale += norm<Dim>(to_l<Dim>(ft));
    if constexpr (Dim == 3) {
      const cohesive::vector_t<T, 3> nxf = cohesive::detail::cross(g.normal, ft);
      tau_i -= g.arm_i * nxf;
      tau_j -= g.arm_j * nxf;
    } else {
      const T nxf = cohesive::detail::cross(g.normal, ft);
      tau_i -= g.arm_i * nxf;
      tau_j -= g.arm_j * nxf;
    }
    torque_scale += (std::fabs(L(g.arm_i)) + std::fabs(L(g.arm_j))) * norm<Dim>(to_l<Dim>(ft));
  }
  // 3. Rolling.
  if constexpr (!is_none<Roll>::value) {
    typename Roll::history_type hr = before.rolling();
    T pw = T(0);
    const cohesive::vector_t<T, Dim> fr =
        c.rolling().template force<true>(g, dt, np.elastic, adhesion, hr, &pw);
    v.require(history_equal(h_power.rolling(), hr), "rolling history differs from the part's");
    v.require(same(power.rolling, pw), "rolling power differs from the part's");
    if (finite_in) check_rolling<T, Dim>(v, c.rolling(), g, dt, el, nc, before.rolling(), hr, to_l<Dim>(fr), L(pw), true);
    const cohesive::angular_t<T, Dim> tr = Roll::torque(g, fr);
    tau_i += tr;
    tau_j -= tr;
    torque_scale += 2 * L(g.effective_radius) * norm<Dim>(to_l<Dim>(fr));
  }
  // 4. Twisting.
  if constexpr (!is_none<Twist>::value) {
    typename Twist::history_type hw = before.twisting();
    T pw = T(0);
    const T m = c.twisting().template torque<true>(g, dt, np.elastic, adhesion, hw, &pw);
    v.require(history_equal(h_power.twisting(), hw), "twisting history differs from the part's");
    v.require(same(power.twisting, pw), "twisting power differs from the part's");
    if (finite_in) check_twisting(v, c.twisting(), g, dt, el, nc, before.twisting(), hw, L(m), L(pw), true);
    tau_i += m * g.normal;
    tau_j -= m * g.normal;
    torque_scale += 2 * std::fabs(L(m));
  }
  // The contact is the sum of its parts.
  v.require(same_vec(r.force, force), "contact force is not N n + F_t");
  v.require(same_ang(r.torque_i, tau_i) && same_ang(r.torque_j, tau_j),
            "contact torques are not the sum of the parts'");
  // Angular momentum about the origin: (x_i − x_j) × F + τ_i + τ_j = 0.
  const lvec<Dim> d = to_l<Dim>(cohesive::vector_t<T, Dim>(pair.x_i - pair.x_j));
  const ld dn = norm<Dim>(d);
  const bool finite_out = finite_vector(r.force) && finite_angular(r.torque_i) &&
                          finite_angular(r.torque_j);
  if (finite_out && dn > 0 && all_finite<Dim>(d)) {
    const lvec<Dim> F = to_l<Dim>(r.force);
    const ld tol = contact_ulps * N::eps() *
                       ((dn + std::fabs(L(pair.radius_i)) + std::fabs(L(pair.radius_j))) *
                            force_scale +
                        torque_scale) +
                   64 * N::denorm() * (1 + dn);
    if constexpr (Dim == 3) {
      const lvec<3> ti = to_l<3>(r.torque_i), tj = to_l<3>(r.torque_j);
      const lvec<3> res = {d[1] * F[2] - d[2] * F[1] + ti[0] + tj[0],
                           d[2] * F[0] - d[0] * F[2] + ti[1] + tj[1],
                           d[0] * F[1] - d[1] * F[0] + ti[2] + tj[2]};
      v.require(norm<3>(res) <= tol, "angular momentum not conserved by the pair", norm<3>(res), 0,
                tol);
    } else {
      const ld res = d[0] * F[1] - d[1] * F[0] + L(r.torque_i) + L(r.torque_j);
      v.require(std::fabs(res) <= tol, "angular momentum not conserved by the pair", res, 0, tol);
    }
  }
  if (demand_finite) {
    v.require(finite_vector(r.force) && std::isfinite(r.normal_force) &&
                  finite_angular(r.torque_i) && finite_angular(r.torque_j),
              "non-finite contact output although every quantity is representable");
    v.require(std::isfinite(power.total()), "non-finite dissipated power", L(power.total()));
  }
  return r;
}

}  // namespace robustness
