// tests/support/oracles.hpp: independent numerical oracles for the unit tests.
//
// Everything here is written for the tests and shares no code with include/cohesive: a root
// finder (bisection to adjacent long doubles), a golden-section minimiser, adaptive
// Gauss-Kronrod (7, 15) quadrature, a classical RK4 step with event location, a least-squares
// fit of a damped linear oscillation, and a reproducible random source. All of it works in
// long double (64-bit mantissa on x86-64), so that an oracle is never the limiting error when a
// closed form in float or double is checked against it.
//
// The helpers are self-tested against known answers in tests/unit/test_oracles.cpp.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <random>
#include <utility>
#include <vector>

namespace oracle {

using real = long double;

/// ε of T, as a long double (tolerances are computed in long double).
template <class T>
constexpr real eps() noexcept {
  return static_cast<real>(std::numeric_limits<T>::epsilon());
}

/// The long double value of the T nearest to x: a parameter drawn in long double is first made
/// representable in T, so that the law in T and the oracle in long double see the same number.
template <class T>
real representable(real x) noexcept {
  return static_cast<real>(static_cast<T>(x));
}

// ---- random parameters ------------------------------------------------------------------

/// Reproducible random numbers: std::mt19937_64 (whose output sequence the standard fixes)
/// turned into uniforms by hand, because std::uniform_real_distribution is allowed to differ
/// between standard libraries.
class random_source {
 public:
  explicit random_source(std::uint64_t seed) : engine_(seed) {}

  /// Uniform on the open interval (0, 1), 53 random bits.
  real uniform() {
    const std::uint64_t bits = engine_() >> 11;
    return (static_cast<real>(bits) + 0.5L) * 0x1p-53L;
  }
  real uniform(real lo, real hi) { return lo + (hi - lo) * uniform(); }
  /// Log-uniform on [lo, hi], lo > 0: every decade equally likely.
  real log_uniform(real lo, real hi) { return std::exp(uniform(std::log(lo), std::log(hi))); }
  bool chance(real p) { return uniform() < p; }
  /// Uniform integer in [0, n).
  std::size_t index(std::size_t n) {
    return static_cast<std::size_t>(engine_() % static_cast<std::uint64_t>(n));
  }

 private:
  std::mt19937_64 engine_;
};

// ---- roots and minima -------------------------------------------------------------------

/// A root of f in [a, b], where f(a) and f(b) have opposite signs (or one is zero), by
/// bisection until the bracket holds adjacent long doubles. The midpoint is geometric while the
/// bracket spans more than a factor 4 on the positive axis, so that brackets over many decades
/// close in a few hundred steps. Returns the end point with the smaller |f|.
template <class F>
real bisect(const F& f, real a, real b) {
  real fa = f(a);
  real fb = f(b);
  if (fa == 0) return a;
  if (fb == 0) return b;
  for (int i = 0; i < 4000; ++i) {
    const real lo = std::min(a, b);
    const real hi = std::max(a, b);
    const real m = (lo > 0 && hi > 4 * lo) ? std::sqrt(lo) * std::sqrt(hi) : lo + (hi - lo) / 2;
    if (!(m > lo && m < hi)) break;
    const real fm = f(m);
    if (fm == 0) return m;
    if ((fm < 0) == (fa < 0)) {
      a = m;
      fa = fm;
    } else {
      b = m;
      fb = fm;
    }
  }
  return std::fabs(fa) < std::fabs(fb) ? a : b;
}

/// A bracket [a, b] of the sign change of a function negative at small x > 0 and positive at
/// large x, found by doubling and halving from x0 > 0.
template <class F>
std::pair<real, real> bracket_increasing(const F& f, real x0) {
  real b = x0;
  for (int i = 0; i < 20000 && !(f(b) > 0); ++i) b *= 2;
  real a = x0;
  for (int i = 0; i < 20000 && f(a) > 0; ++i) a /= 2;
  return {a, b};
}

/// The minimiser of a unimodal f on [a, b] by golden-section search, run until the bracket
/// stops shrinking. A minimum's location is only determined by function values to about
/// sqrt(ε |f| / f'') (the function is flat there), so callers check locations to ~√ε_ld.
template <class F>
real golden_section_minimum(const F& f, real a, real b) {
  const real inv_phi = (std::sqrt(5.0L) - 1) / 2;
  real c = b - inv_phi * (b - a);
  real d = a + inv_phi * (b - a);
  real fc = f(c);
  real fd = f(d);
  for (int i = 0; i < 400; ++i) {
    if (!(c < d) || !(a < c) || !(d < b)) break;
    if (fc < fd) {
      b = d;
      d = c;
      fd = fc;
      c = b - inv_phi * (b - a);
      fc = f(c);
    } else {
      a = c;
      c = d;
      fc = fd;
      d = a + inv_phi * (b - a);
      fd = f(d);
    }
  }
  return fc < fd ? c : d;
}

// ---- quadrature -------------------------------------------------------------------------

namespace detail {
// Gauss-Kronrod (7, 15) nodes and weights on [-1, 1] (Piessens et al., QUADPACK, qk15).
constexpr real kronrod_nodes[8] = {
    0.991455371120812639206854697526329L, 0.949107912342758524526189684047851L,
    0.864864423359769072789712788640926L, 0.741531185599394439863864773280788L,
    0.586087235467691130294144845693013L, 0.405845151377397166906606412076961L,
    0.207784955007898467600689403773245L, 0.000000000000000000000000000000000L};
constexpr real kronrod_weights[8] = {
    0.022935322010529224963732008058970L, 0.063092092629978553290700663189204L,
    0.104790010322250183839876322541518L, 0.140653259715525918745189590510238L,
    0.169004726639267902826583426598550L, 0.190350578064785409913256402421014L,
    0.204432940075298892414161999234649L, 0.209482141084727828012999174891714L};
// Gauss weights for the nodes kronrod_nodes[1], [3], [5], [7].
constexpr real gauss_weights[4] = {
    0.129484966168869693270611432679082L, 0.279705391489276667901467771423780L,
    0.381830050505118944950369775488975L, 0.417959183673469387755102040816327L};

struct rule_result {
  real value;
  real error;     // |K15 − G7|
  real absolute;  // K15 applied to |f|
};

template <class F>
rule_result gauss_kronrod_15(const F& f, real a, real b) {
  const real centre = (a + b) / 2;
  const real half = (b - a) / 2;
  const real f0 = f(centre);
  real kronrod = kronrod_weights[7] * f0;
  real gauss = gauss_weights[3] * f0;
  real absolute = kronrod_weights[7] * std::fabs(f0);
  for (int j = 0; j < 7; ++j) {
    const real dx = half * kronrod_nodes[j];
    const real f1 = f(centre - dx);
    const real f2 = f(centre + dx);
    kronrod += kronrod_weights[j] * (f1 + f2);
    absolute += kronrod_weights[j] * (std::fabs(f1) + std::fabs(f2));
    if (j % 2 == 1) gauss += gauss_weights[j / 2] * (f1 + f2);
  }
  return {kronrod * half, std::fabs((kronrod - gauss) * half), absolute * std::fabs(half)};
}

template <class F>
real adapt(const F& f, real a, real b, real tolerance, int depth, real& error) {
  const rule_result r = gauss_kronrod_15(f, a, b);
  if (r.error <= tolerance || depth == 0) {
    error += r.error;
    return r.value;
  }
  const real m = a + (b - a) / 2;
  if (!(m > a && m < b)) {
    error += r.error;
    return r.value;
  }
  return adapt(f, a, m, tolerance / 2, depth - 1, error) +
         adapt(f, m, b, tolerance / 2, depth - 1, error);
}
}  // namespace detail

struct integral {
  real value;
  real error;  ///< the sum of |K15 − G7| over the final intervals: a pessimistic estimate
};

/// ∫_a^b f by adaptive Gauss-Kronrod (7, 15), bisecting until each interval's |K15 − G7| is
/// below its share of rel · ∫|f| (or 60 levels deep, which only integrable end-point
/// singularities such as sqrt(x) reach, where the remaining intervals are negligibly short).
template <class F>
integral integrate(const F& f, real a, real b, real rel = 64 * eps<real>()) {
  const detail::rule_result first = detail::gauss_kronrod_15(f, a, b);
  const real tolerance = rel * std::max(first.absolute, std::numeric_limits<real>::min());
  real error = 0;
  const real value = detail::adapt(f, a, b, tolerance, 60, error);
  return {value, error};
}

// ---- ordinary differential equations ----------------------------------------------------

/// State of one relative coordinate x (the overlap) and its rate v.
struct phase {
  real x;
  real v;
};

/// One classical Runge-Kutta step of x'' = accel(x, x').
template <class A>
phase rk4_step(const A& accel, phase s, real h) {
  const real k1x = s.v;
  const real k1v = accel(s.x, s.v);
  const real k2x = s.v + h / 2 * k1v;
  const real k2v = accel(s.x + h / 2 * k1x, k2x);
  const real k3x = s.v + h / 2 * k2v;
  const real k3v = accel(s.x + h / 2 * k2x, k3x);
  const real k4x = s.v + h * k3v;
  const real k4v = accel(s.x + h * k3x, k4x);
  return {s.x + h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x),
          s.v + h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v)};
}

/// The step h in (0, h_max] after which g(rk4_step(accel, s, h)) changes sign, by bisection on
/// h (the event function g is positive at h = 0 and not positive at h_max).
template <class A, class G>
real locate_event(const A& accel, phase s, real h_max, const G& g) {
  real lo = 0;
  real hi = h_max;
  for (int i = 0; i < 200; ++i) {
    const real m = lo + (hi - lo) / 2;
    if (!(m > lo && m < hi)) break;
    if (g(rk4_step(accel, s, m)) > 0)
      lo = m;
    else
      hi = m;
  }
  return hi;
}

/// A head-on collision in the relative coordinate: x = 0, x' = v0 > 0 at t = 0, integrated by
/// RK4 with step dt until x returns to 0 (separation) or t_max passes. The turning point and
/// the separation are located inside their step by re-stepping from the step's start with a
/// bisected step length, so that their accuracy is RK4's, not the step's.
struct collision_measurement {
  bool separated = false;
  real contact_time = 0;      ///< time from touch to separation
  real rebound_velocity = 0;  ///< −x' at separation (> 0)
  real max_overlap = 0;       ///< the largest x reached
};

/// `commit` is called with each accepted state (a hysteretic law updates its history there;
/// `accel` must read that history without changing it). With `stop_at_turning_point` the
/// integration ends at the deepest overlap (for measuring it without waiting for a separation
/// that a sticking pair never reaches).
template <class A, class Commit>
collision_measurement collide(const A& accel, const Commit& commit, real v0, real dt,
                              real t_max, bool stop_at_turning_point = false) {
  collision_measurement out;
  phase s{0, v0};
  real t = 0;
  bool turned = false;
  while (t < t_max) {
    const phase n = rk4_step(accel, s, dt);
    if (!turned && !(n.v > 0)) {
      const real h = locate_event(accel, s, dt, [](const phase& p) { return p.v; });
      out.max_overlap = rk4_step(accel, s, h).x;
      turned = true;
      if (stop_at_turning_point) return out;
    }
    if (!(n.x > 0)) {
      const real h = locate_event(accel, s, dt, [](const phase& p) { return p.x; });
      const phase e = rk4_step(accel, s, h);
      out.separated = true;
      out.contact_time = t + h;
      out.rebound_velocity = -e.v;
      if (!turned) out.max_overlap = s.x;
      return out;
    }
    s = n;
    t += dt;
    commit(s);
  }
  return out;
}

/// Least-squares fit of a sampled damped linear oscillation x'' + Γ x' + ω0² x = c'. Samples
/// x_n = x(n h) of such an oscillation obey exactly x_{n+1} = a x_n + b x_{n−1} + c with
/// b = −exp(−Γ h) and a = 2 exp(−Γ h/2) cos(ω_d h), ω_d² = ω0² − Γ²/4; the fit returns ω0 and Γ.
struct oscillation_fit {
  real natural_frequency;  ///< ω0
  real decay_rate;         ///< Γ: the velocity-relaxation rate (amplitude ∝ exp(−Γ t / 2))
};

inline oscillation_fit fit_linear_oscillation(const std::vector<real>& samples, real h) {
  // Centre the samples first: an oscillation about a distant rest point would make the columns
  // x_n, x_{n−1} and 1 nearly collinear (the normal equations square that conditioning).
  real mean = 0;
  for (const real v : samples) mean += v;
  mean /= static_cast<real>(samples.size());
  std::vector<real> x(samples.size());
  for (std::size_t n = 0; n < x.size(); ++n) x[n] = samples[n] - mean;
  // Normal equations of min Σ (x_{n+1} − a x_n − b x_{n−1} − c)².
  real m[3][4] = {{0, 0, 0, 0}, {0, 0, 0, 0}, {0, 0, 0, 0}};
  for (std::size_t n = 1; n + 1 < x.size(); ++n) {
    const real row[3] = {x[n], x[n - 1], 1};
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) m[i][j] += row[i] * row[j];
      m[i][3] += row[i] * x[n + 1];
    }
  }
  // Gaussian elimination with partial pivoting.
  for (int col = 0; col < 3; ++col) {
    int pivot = col;
    for (int r = col + 1; r < 3; ++r)
      if (std::fabs(m[r][col]) > std::fabs(m[pivot][col])) pivot = r;
    for (int j = 0; j < 4; ++j) std::swap(m[col][j], m[pivot][j]);
    for (int r = col + 1; r < 3; ++r) {
      const real factor = m[r][col] / m[col][col];
      for (int j = col; j < 4; ++j) m[r][j] -= factor * m[col][j];
    }
  }
  real coef[3];
  for (int i = 2; i >= 0; --i) {
    real s = m[i][3];
    for (int j = i + 1; j < 3; ++j) s -= m[i][j] * coef[j];
    coef[i] = s / m[i][i];
  }
  const real r = -coef[1];  // exp(−Γ h)
  const real decay = -std::log(r) / h;
  const real omega_d = std::acos(coef[0] / (2 * std::sqrt(r))) / h;
  return {std::sqrt(omega_d * omega_d + decay * decay / 4), decay};
}

}  // namespace oracle
