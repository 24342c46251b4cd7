// cohesive/detail/illinois.hpp: the bracketed root finder of the collision solver, the Illinois
// variant of false position (Dowell & Jarratt, BIT 11 (1971) 168), used on an event inside an
// ODE step and on the escape margin across v_c. Needs nothing but <cmath>.
#pragma once

#include <cmath>

namespace cohesive {
namespace detail {

struct illinois_options {
  double width = 0;             ///< stop once b − a <= width
  double value_tolerance = 0;   ///< stop at a point with |f| < value_tolerance (0: never)
  bool zero_is_positive = false;  ///< the side a value f = 0 counts on
  int bisect_every = 0;         ///< force a bisection every that many iterations (0: never)
  int max_iterations = 200;
};

/// The final bracket [a, b] and the function's true values there (before Illinois halving).
struct illinois_bracket {
  double a, b, fa, fb;
};

/// Shrinks the bracket [a, b] of a sign change of f (fa = f(a), fb = f(b) given) by false
/// position, halving the retained end's value when the same end is kept twice (Illinois).
/// `on_upper(x)` is called whenever b moves to a new point x (and at a value stop, where the
/// result has a = b's predecessor and b = x), so a caller can keep what it computed there.
template <class F, class OnUpper>
illinois_bracket illinois(F&& f, double a, double b, double fa, double fb,
                          const illinois_options& o, OnUpper&& on_upper) {
  const auto positive = [&](double v) noexcept { return o.zero_is_positive ? v >= 0 : v > 0; };
  double ga = fa, gb = fb;  // true values at a and b
  int side = 0;
  for (int it = 0; it < o.max_iterations && (b - a) > o.width; ++it) {
    double c = b - fb * (b - a) / (fb - fa);
    if (!(c > a && c < b)) c = 0.5 * (a + b);  // also catches fa == fb and non-finite c
    if (o.bisect_every > 0 && it % o.bisect_every == o.bisect_every - 1) c = 0.5 * (a + b);
    const double fc = f(c);
    if (std::fabs(fc) < o.value_tolerance) {
      b = c;
      gb = fc;
      on_upper(c);
      break;
    }
    if (positive(fc) == positive(fb)) {
      b = c;
      fb = fc;
      gb = fc;
      on_upper(c);
      if (side == -1) fa /= 2;
      side = -1;
    } else {
      a = c;
      fa = fc;
      ga = fc;
      if (side == 1) fb /= 2;
      side = 1;
    }
  }
  return illinois_bracket{a, b, ga, gb};
}

}  // namespace detail
}  // namespace cohesive

namespace cohesive {
namespace detail {

/// Brackets, on x > 0 and scale-free, a point where g turns from negative to non-negative:
/// from x = 1 it halves (g(1) >= 0) or doubles (g(1) < 0) up to 1100 times. Returns false when
/// no such pair of neighbouring powers of two was found; else lo < hi with g(lo) < 0 <= g(hi).
template <class G>
bool bracket_on_powers_of_two(G&& g, double& lo, double& hi, double& g_lo, double& g_hi) {
  double x = 1, gx = g(x);
  const bool down = gx >= 0;
  for (int i = 0; i < 1100; ++i) {
    const double y = down ? 0.5 * x : 2 * x;
    const double gy = g(y);
    if (!(y > 0) || !std::isfinite(y) || std::isnan(gy)) return false;
    if (down && gy < 0) {
      lo = y, hi = x, g_lo = gy, g_hi = gx;
      return true;
    }
    if (!down && gy >= 0) {
      lo = x, hi = y, g_lo = gx, g_hi = gy;
      return true;
    }
    x = y;
    gx = gy;
  }
  return false;
}

/// A point x > 0 (to a relative 1e-12) where g turns non-negative, the one that
/// bracket_on_powers_of_two meets first walking from x = 1; 0 when there is no such bracket.
template <class G>
double first_nonnegative_point(G&& g) {
  double lo = 0, hi = 0, g_lo = 0, g_hi = 0;
  if (!bracket_on_powers_of_two(g, lo, hi, g_lo, g_hi)) return 0;
  illinois_options o;
  o.width = 1e-12 * hi;
  o.zero_is_positive = true;
  return illinois(g, lo, hi, g_lo, g_hi, o, [](double) noexcept {}).b;
}

}  // namespace detail
}  // namespace cohesive
