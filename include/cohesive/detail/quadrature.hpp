// cohesive/detail/quadrature.hpp: composite 5-point Gauss–Legendre quadrature (Abramowitz &
// Stegun, Handbook of Mathematical Functions (1964), Table 25.4), exact for piecewise
// polynomials of degree ≤ 9 whose kinks lie on panel ends. Needs nothing but <cstddef>.
#pragma once

#include <cstddef>

namespace cohesive {
namespace detail {

/// ∫_a^b f(x) dx on `panels` equal panels of 5 Gauss–Legendre points each (A&S Table 25.4).
template <class F>
double gauss_legendre(F&& f, double a, double b, int panels) noexcept {
  constexpr double x[5] = {0.0, -0.5384693101056831, 0.5384693101056831, -0.9061798459386640,
                           0.9061798459386640};
  constexpr double w[5] = {0.5688888888888889, 0.4786286704993665, 0.4786286704993665,
                           0.2369268850561891, 0.2369268850561891};
  const double width = (b - a) / panels;
  double sum = 0;
  for (int p = 0; p < panels; ++p) {
    const double mid = a + (p + 0.5) * width;
    double panel = 0;
    for (std::size_t i = 0; i < 5; ++i) panel += w[i] * f(mid + 0.5 * width * x[i]);
    sum += 0.5 * width * panel;
  }
  return sum;
}

}  // namespace detail
}  // namespace cohesive
