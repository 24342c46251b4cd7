// tests/support/collision_oracle.hpp: independent reference solutions for the binary collision
// of SI 9, used by tests/unit/test_collision*.cpp to check cohesive/collision.hpp.
//
// Nothing here includes a cohesive header: every oracle works on the dimensionless equations
// written out again from Mandal, Nicolas & Pouliquen, PNAS 117 (2020), SI 1, 2, 9, so that a slip in the library's scaling or force
// cannot cancel against the same slip here.
//
//   Hookean-JKR   x = δ/δ_eq, t̃ = t sqrt(k_n/m):                x'' = −2x − x'/Q + 2 sqrt(x)   (SI Eq. 6)
//   Hertzian-DMT  x = δ/δ_eq, t̃ = t sqrt(k_n/m)(N_c/k_n)^{1/6}: x'' = −x^{1/2}(2x + (√3/Q)x') + 2 (SI Eq. 7)
//   hysteretic    x = δ/(N_c/k_n), t̃ = t sqrt(k_n/m), r = k'_n/k_n:
//                 x'' = −2 clamp(r(x − x_0), x − 1, x) − x'/Q       (SI 2, m_eff = m/2)
//
// The oracles:
//   - `simpson`: composite Simpson quadrature (for the large-Q constants);
//   - `undamped_contact_time`: the contact time of an undamped collision by quadrature;
//   - `rk4_collide`: a fixed-step classical RK4 on (x, x'), the last step cut at x = 0 (or at the
//     receding turning point) by a bisection on the length of one RK4 step from the last state.
//     A step in which x dips below 0 and comes back (near the threshold the excursion is shorter
//     than a step, and the force continued past x = 0 turns it round) is a separation: it is
//     recognised from x at the turning point. Capture: a receding turning point, or E < 0;
//   - `rk4_critical_velocity`, `rk4_bisect`: a log scan plus bisection on the sign of the escape
//     energy of `rk4_collide` (E = ½x'² at separation, E < 0 at the capture);
//   - `hysteretic_exact`: the hysteretic law with linear damping is a piecewise-linear damped
//     oscillator; each segment (loading line, unloading/reloading line, adhesive line) is solved
//     in closed form, the first zero of x' is bracketed on a fine grid (zeros of x' are half a
//     period apart), and the position events before it are decided from x there (x is monotone
//     up to it) and located by bisection to machine precision.
//
// A grazing excursion below x = 0 that begins and ends between two samples is the trap common to
// all of these; both oracles are written so that it cannot be missed.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>

namespace collision_oracle {

constexpr double pi = 3.141592653589793238462643383279502884;

/// Composite Simpson rule on [a, b] with n (even) intervals.
template <class F>
double simpson(F f, double a, double b, int n) {
  if (n % 2 != 0) ++n;
  const double h = (b - a) / n;
  double s = f(a) + f(b);
  for (int i = 1; i < n; ++i) s += (i % 2 != 0 ? 4.0 : 2.0) * f(a + h * i);
  return s * h / 3.0;
}

// ---- the two smooth laws in dimensionless form ---------------------------------------------

/// SI Eq. 6: potential V(x) = x² − (4/3) x^{3/2}, damping x'/Q.
struct jkr_equation {
  double inverse_q;  ///< 1/Q (0: undamped)
  double acceleration(double x, double u) const {
    const double s = std::sqrt(x > 0 ? x : 0.0);
    return -2.0 * (x > 0 ? x : 0.0) - inverse_q * u + 2.0 * s;
  }
  static double potential(double x) { return x * x - 4.0 / 3.0 * x * std::sqrt(x); }
};

/// SI Eq. 7: potential V(x) = (4/5) x^{5/2} − 2x, damping (√3/Q) x^{1/2} x'.
struct dmt_equation {
  double inverse_q;
  double acceleration(double x, double u) const {
    const double xp = x > 0 ? x : 0.0;
    return -std::sqrt(xp) * (2.0 * xp + std::sqrt(3.0) * inverse_q * u) + 2.0;
  }
  static double potential(double x) { return 0.8 * x * x * std::sqrt(x) - 2.0 * x; }
};

/// The large-Q limit of v*² Q: v*² = (2/Q) ∮ D(x) x' dx along the zero-energy orbit, i.e.
/// (4/Q) ∫_0^{x1} D(x) sqrt(−2V(x)) dx with D the damping profile (1 for SI Eq. 6, √3 x^{1/2}
/// for SI Eq. 7) and x1 the outer zero of V. Substituting x = x1 sin²θ removes the square-root
/// singularity at the turning point x1 (the integrand becomes smooth there).
inline double jkr_large_q_constant(int intervals = 200000) {
  const double x1 = 16.0 / 9.0;  // V(x1) = 0: sqrt(x1) = 4/3
  auto f = [x1](double th) {
    const double s = std::sin(th), c = std::cos(th);
    const double x = x1 * s * s;
    const double w = -2.0 * jkr_equation::potential(x);
    return std::sqrt(w > 0 ? w : 0.0) * 2.0 * x1 * s * c;
  };
  return 4.0 * simpson(f, 0.0, pi / 2, intervals);
}

inline double dmt_large_q_constant(int intervals = 200000) {
  const double x1 = std::pow(2.5, 2.0 / 3.0);  // V(x1) = 0: (4/5) x1^{3/2} = 2
  auto f = [x1](double th) {
    const double s = std::sin(th), c = std::cos(th);
    const double x = x1 * s * s;
    const double w = -2.0 * dmt_equation::potential(x);
    return std::sqrt(3.0) * std::sqrt(x) * std::sqrt(w > 0 ? w : 0.0) * 2.0 * x1 * s * c;
  };
  return 4.0 * simpson(f, 0.0, pi / 2, intervals);
}

/// Contact time (dimensionless) of an undamped collision at impact speed v in the potential V
/// of `Eq` (V(0) = 0): t̃_c = 2 ∫_0^{x_m} dx / sqrt(v² − 2V(x)), x_m the turning point
/// (2V(x_m) = v², found by bisection beyond the well). x = x_m sin²θ makes the integrand smooth
/// at both ends (the 1/sqrt at x_m, and the half-integer powers of x in V at 0).
template <class Eq>
double undamped_contact_time(double v, int intervals = 4000) {
  // 2V < v² on all of (0, x_m) (V <= 0 in the well, increasing beyond it): bisect on [0, hi].
  double lo = 0, hi = 1;
  while (2 * Eq::potential(hi) < v * v) hi *= 2;
  for (int it = 0; it < 200; ++it) {
    const double m = 0.5 * (lo + hi);
    if (!(m > lo && m < hi)) break;
    if (2 * Eq::potential(m) < v * v) lo = m; else hi = m;
  }
  const double xm = 0.5 * (lo + hi);
  auto f = [&](double th) {
    const double s = std::sin(th), c = std::cos(th);
    const double x = xm * s * s;
    const double w = v * v - 2 * Eq::potential(x);
    if (c < 1e-6 || !(w > 0)) {  // θ → π/2: the limit 2 x_m s c / sqrt(2 V'(x_m) x_m c²)
      const double dv = (Eq::potential(xm * (1 + 1e-7)) - Eq::potential(xm * (1 - 1e-7))) / (2e-7 * xm);
      return 2 * xm * s / std::sqrt(2 * dv * xm);
    }
    return 2 * xm * s * c / std::sqrt(w);
  };
  return 2 * simpson(f, 0.0, pi / 2, intervals);
}

// ---- fixed-step RK4 ------------------------------------------------------------------------

struct rk4_state {
  double x, u;
};

template <class Eq>
rk4_state rk4_step(const Eq& eq, rk4_state s, double h) {
  const double k1x = s.u, k1u = eq.acceleration(s.x, s.u);
  const double k2x = s.u + 0.5 * h * k1u, k2u = eq.acceleration(s.x + 0.5 * h * k1x, k2x);
  const double k3x = s.u + 0.5 * h * k2u, k3u = eq.acceleration(s.x + 0.5 * h * k2x, k3x);
  const double k4x = s.u + h * k3u, k4u = eq.acceleration(s.x + h * k3x, k4x);
  return {s.x + h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x), s.u + h / 6 * (k1u + 2 * k2u + 2 * k3u + k4u)};
}

/// Length tau in (0, h] of one RK4 step from s at which component (0: x, 1: u) crosses 0, by
/// bisection (the step's end is a smooth function of its length).
template <class Eq>
double rk4_cut(const Eq& eq, rk4_state s, double h, int component) {
  auto value = [&](double tau) {
    const rk4_state e = rk4_step(eq, s, tau);
    return component == 0 ? e.x : e.u;
  };
  double a = 0, b = h;
  const double fa = component == 0 ? s.x : s.u;
  for (int it = 0; it < 200 && b - a > 0; ++it) {
    const double c = 0.5 * (a + b);
    if (!(c > a && c < b)) break;
    if ((value(c) > 0) == (fa > 0)) a = c; else b = c;
  }
  return b;
}

struct rk4_outcome {
  bool separated = false;   ///< x returned to 0 while receding
  bool captured = false;    ///< a receding turning point inside the contact, or E < 0
  double exit_velocity = 0; ///< −x' at separation (> 0)
  double contact_time = 0;  ///< t̃ at separation
  double max_x = 0;         ///< largest x
  double turning_x = 0;     ///< x at the first receding turning point
  double escape_energy = 0; ///< ½x'² at separation, < 0 (E at the capture) when captured
  double min_x_after_capture = std::numeric_limits<double>::infinity();  ///< continue mode
  double final_energy = 0;  ///< ½x'² + V(x) at the end (continue mode)
  unsigned long steps = 0;
};

/// Fixed-step RK4 collision from x = 0, x' = v. Stops at separation; at the first receding
/// turning point too unless `continue_after_capture`, in which case it integrates up to t_max
/// and records the smallest x reached afterwards (a stuck pair must keep x > 0).
template <class Eq>
rk4_outcome rk4_collide(const Eq& eq, double v, double h, double t_max,
                        bool continue_after_capture = false) {
  rk4_outcome out;
  rk4_state s{0.0, v};
  double t = 0;
  bool approaching = true;
  while (t < t_max) {
    const rk4_state n = rk4_step(eq, s, h);
    ++out.steps;
    if (approaching && n.u <= 0) approaching = false;
    if (n.x <= 0 && s.x > 0 && n.u < 0) {  // separation inside this step
      const double tau = rk4_cut(eq, s, h, 0);
      const rk4_state e = rk4_step(eq, s, tau);
      out.separated = true;
      out.exit_velocity = -e.u;
      out.contact_time = t + tau;
      out.escape_energy = 0.5 * e.u * e.u;
      out.final_energy = out.escape_energy;
      return out;
    }
    if (!approaching && s.u < 0 && n.u >= 0 && !out.captured) {  // receding turning point
      const double tau = rk4_cut(eq, s, h, 1);
      const rk4_state e = rk4_step(eq, s, tau);
      if (e.x <= 0 && s.x > 0) {
        // A grazing separation: x dipped below 0 and came back inside this one step (the force
        // continued past x = 0 pulls it back). x falls monotonically until the turning point,
        // so the crossing lies in [0, tau].
        const double tx = rk4_cut(eq, s, tau, 0);
        const rk4_state ex = rk4_step(eq, s, tx);
        out.separated = true;
        out.exit_velocity = -ex.u;
        out.contact_time = t + tx;
        out.escape_energy = 0.5 * ex.u * ex.u;
        out.final_energy = out.escape_energy;
        return out;
      }
      out.captured = true;
      out.turning_x = e.x;
      out.escape_energy = Eq::potential(e.x) + 0.5 * e.u * e.u;
      if (!continue_after_capture) return out;
    }
    // Energy proof (docs/collision.md §2): E = ½x'² + V(x) only decreases and is >= 0 at x = 0, so
    // E < 0 at any time means capture (needed where the pair creeps into the well without
    // ever turning, e.g. the critically damped JKR case Q = 1/2 at low speed).
    const double energy = 0.5 * n.u * n.u + Eq::potential(n.x > 0 ? n.x : 0.0);
    if (!out.captured && energy < 0) {
      out.captured = true;
      out.turning_x = n.x;
      out.escape_energy = energy;
      if (!continue_after_capture) return out;
    }
    s = n;
    t += h;
    out.max_x = std::max(out.max_x, s.x);
    if (out.captured) out.min_x_after_capture = std::min(out.min_x_after_capture, s.x);
  }
  out.final_energy = 0.5 * s.u * s.u + Eq::potential(s.x > 0 ? s.x : 0.0);
  return out;
}

/// Escape energy of the RK4 collision: > 0 separates, < 0 sticks.
template <class Eq>
double rk4_escape_energy(const Eq& eq, double v, double h, double t_max) {
  const rk4_outcome o = rk4_collide(eq, v, h, t_max);
  if (!o.separated && !o.captured) throw std::runtime_error("rk4_collide: undecided at t_max");
  return o.escape_energy;
}

/// Bisection of the sticking boundary of the RK4 collision inside [lo, hi] (stuck at lo,
/// separated at hi) to a relative width `rel`; returns the midpoint.
template <class Eq>
double rk4_bisect(const Eq& eq, double h, double t_max, double lo, double hi, double rel) {
  if (!(rk4_escape_energy(eq, lo, h, t_max) < 0) || !(rk4_escape_energy(eq, hi, h, t_max) > 0))
    throw std::runtime_error("rk4_bisect: [lo, hi] does not bracket the sticking boundary");
  while (hi - lo > rel * hi) {
    const double c = 0.5 * (lo + hi);
    if (rk4_escape_energy(eq, c, h, t_max) < 0) lo = c; else hi = c;
  }
  return 0.5 * (lo + hi);
}

/// The lowest stuck→separated switch of the RK4 collision over a log scan of [lo, hi]
/// (dimensionless velocities), refined by bisection to a relative width `rel`. NaN when the
/// scan finds no such switch.
template <class Eq>
double rk4_critical_velocity(const Eq& eq, double h, double t_max, double lo, double hi,
                             int points_per_decade, double rel) {
  const int n = static_cast<int>(std::ceil(std::log10(hi / lo) * points_per_decade)) + 1;
  double prev_v = lo;
  bool prev_stuck = rk4_escape_energy(eq, lo, h, t_max) < 0;
  for (int i = 1; i < n; ++i) {
    const double vi = lo * std::pow(hi / lo, double(i) / double(n - 1));
    const bool stuck = rk4_escape_energy(eq, vi, h, t_max) < 0;
    if (prev_stuck && !stuck) return rk4_bisect(eq, h, t_max, prev_v, vi, rel);
    prev_v = vi;
    prev_stuck = stuck;
  }
  return std::numeric_limits<double>::quiet_NaN();
}

// ---- the hysteretic law, piecewise in closed form ------------------------------------------

/// x'' + c x' + 2a (x − x_c) = 0 from (x, u) at t = 0, underdamped (2a > c²/4).
struct damped_segment {
  double c, a, xc, y0, u0, omega, b;
  damped_segment(double damping, double stiffness, double centre, double x, double u)
      : c(damping), a(stiffness), xc(centre), y0(x - centre), u0(u) {
    const double w2 = 2.0 * a - c * c / 4.0;
    if (!(w2 > 0)) throw std::domain_error("damped_segment: overdamped segment not supported");
    omega = std::sqrt(w2);
    b = (u0 + 0.5 * c * y0) / omega;
  }
  double x(double t) const {
    return xc + std::exp(-0.5 * c * t) * (y0 * std::cos(omega * t) + b * std::sin(omega * t));
  }
  double u(double t) const {
    const double co = std::cos(omega * t), si = std::sin(omega * t);
    return std::exp(-0.5 * c * t) *
           (-0.5 * c * (y0 * co + b * si) + omega * (-y0 * si + b * co));
  }
  double half_period() const { return pi / omega; }
};

enum class hysteretic_line { loading, unloading, adhesive };

struct hysteretic_result {
  bool separated = false;
  bool captured = false;            ///< a receding turning point inside the contact occurred
  double exit_velocity = 0;         ///< −x' at separation
  double contact_time = 0;          ///< t̃ at separation
  double max_x = 0;                 ///< largest x
  double capture_time = 0;          ///< t̃ of the first receding turning point
  double min_x_after_capture = std::numeric_limits<double>::infinity();
  bool reached_adhesive = false;    ///< the adhesive line was used before separation/capture
  int segments = 0;
};

/// The hysteretic collision in closed form (dimensionless, see the top of the file): impact
/// speed v, stiffness ratio r = k'_n/k_n > 1, damping c = 1/Q (>= 0, underdamped segments only).
/// Stops at separation, or at the first receding turning point unless `continue_after_capture`,
/// then runs up to `t_max` (or `max_segments`) and records the smallest x reached.
inline hysteretic_result hysteretic_exact(double v, double r, double c, bool continue_after_capture = false,
                                          double t_max = 1e3, int max_segments = 100000) {
  hysteretic_result out;
  double x = 0, u = v, x0 = 0, t = 0;
  hysteretic_line line = hysteretic_line::loading;
  const int grid = 400;
  while (out.segments < max_segments && t < t_max) {
    ++out.segments;
    double stiff = 1, centre = 0;
    if (line == hysteretic_line::unloading) { stiff = r; centre = x0; }
    if (line == hysteretic_line::adhesive) { stiff = 1; centre = 1; }
    const damped_segment seg(c, stiff, centre, x, u);
    // Events. The zeros of u are exactly half a period apart, so the first one after t = 0,
    // t_u, is bracketed safely on a grid; x is monotone on [0, t_u], so whether x reaches a
    // switching line before t_u is decided by x(t_u) alone, and the crossing is then unique
    // (no grazing crossing can hide between two grid points).
    const double x_load = r * x0 / (r - 1);          // unloading line meets the loading line
    const double x_adh = (r * x0 - 1) / (r - 1);     // unloading line meets the adhesive line
    const double x_floor = line == hysteretic_line::unloading ? std::max(x_adh, 0.0) : 0.0;
    auto bisect = [](auto f, double lo, double hi) {
      const bool lo_positive = f(lo) > 0;
      for (int it = 0; it < 200; ++it) {
        const double m = 0.5 * (lo + hi);
        if (!(m > lo && m < hi)) break;
        if ((f(m) > 0) == lo_positive) lo = m; else hi = m;
      }
      return hi;
    };
    const double horizon = 1.02 * seg.half_period();
    const double dt = horizon / grid;
    double t_u = -1;
    // After a turning point u(0) = 0 exactly and the first cell is skipped; otherwise a zero of
    // u close to t = 0 (a switch of line just before a turning point) is found in the first cell.
    for (int i = (u == 0 ? 2 : 1); i <= grid && t_u < 0; ++i)
      if ((seg.u(dt * (i - 1)) > 0) != (seg.u(dt * i) > 0))
        t_u = bisect([&](double tt) { return seg.u(tt); }, dt * (i - 1), dt * i);
    if (t_u < 0) throw std::runtime_error("hysteretic_exact: no turning point within a half period");
    const bool receding = seg.u(0.5 * t_u) < 0;
    int kind_found = 2;  // 0: x falls to x_floor; 1: x rises to x_load; 2: u = 0
    double te = t_u;
    if (receding && line != hysteretic_line::loading && seg.x(t_u) <= x_floor) {
      kind_found = 0;
      te = bisect([&](double tt) { return seg.x(tt) - x_floor; }, 0.0, t_u);
    } else if (!receding && line == hysteretic_line::unloading && seg.x(t_u) >= x_load) {
      kind_found = 1;
      te = bisect([&](double tt) { return seg.x(tt) - x_load; }, 0.0, t_u);
    }
    const double xe = seg.x(te), ue = seg.u(te);
    // Track the largest x on a loading segment (its end is the maximum).
    if (line == hysteretic_line::loading && kind_found == 2) out.max_x = std::max(out.max_x, xe);
    if (out.captured) {
      for (int i = 1; i <= 64; ++i) out.min_x_after_capture = std::min(out.min_x_after_capture, seg.x(te * i / 64));
    }
    t += te;
    x = xe;
    u = ue;
    if (kind_found == 0) {
      if (line == hysteretic_line::unloading && x_floor > 0) {
        line = hysteretic_line::adhesive;   // x0 now follows the adhesive line
        out.reached_adhesive = true;
        x0 = (1 - 1 / r) * x + 1 / r;
        x = x_adh;
        continue;
      }
      out.separated = true;
      out.exit_velocity = -ue;
      out.contact_time = t;
      return out;
    }
    if (kind_found == 1) {  // reloading reached the loading line
      line = hysteretic_line::loading;
      x0 = (1 - 1 / r) * x;
      continue;
    }
    // u = 0: a turning point
    u = 0;
    if (line == hysteretic_line::loading) {
      x0 = (1 - 1 / r) * x;
      line = hysteretic_line::unloading;
      continue;
    }
    if (line == hysteretic_line::adhesive) {
      x0 = (1 - 1 / r) * x + 1 / r;
      line = hysteretic_line::unloading;
    }
    // A turning point reached while receding (u went from < 0 to 0) is a capture.
    if (receding && !out.captured) {
      out.captured = true;
      out.capture_time = t;
      out.min_x_after_capture = x;
      if (!continue_after_capture) return out;
    }
  }
  return out;
}

/// The lowest stuck→separated switch of `hysteretic_exact` over a log scan, bisected to `rel`.
inline double hysteretic_exact_critical_velocity(double r, double c, double lo, double hi,
                                                 int points_per_decade, double rel) {
  auto stuck = [&](double v) { return !hysteretic_exact(v, r, c).separated; };
  const int n = static_cast<int>(std::ceil(std::log10(hi / lo) * points_per_decade)) + 1;
  double prev_v = lo;
  bool prev_stuck = stuck(lo);
  for (int i = 1; i < n; ++i) {
    const double vi = lo * std::pow(hi / lo, double(i) / double(n - 1));
    const bool s = stuck(vi);
    if (prev_stuck && !s) {
      double a = prev_v, b = vi;
      while (b - a > rel * b) {
        const double m = 0.5 * (a + b);
        if (stuck(m)) a = m; else b = m;
      }
      return 0.5 * (a + b);
    }
    prev_v = vi;
    prev_stuck = s;
  }
  return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace collision_oracle
