// cohesive/exponent_fit.hpp: the search for the exponents of N_c^eff (SI 4, Fig. S3; SI 6).
//
// Given flow records (N_c, k_n, Q, d, and two observables, e.g. the free-surface velocity v^s and
// the plug thickness h_c), each (a, b) of a grid defines x = N_c^eff(a, b) = N_c (N_c/(k_n d^c))^a
// Q^{−b} (scaling.hpp). A power law y = A x^p is fitted to each observable by linear least squares
// on (ln x, ln y) (Eigen), with coefficient of determination R²; the combined R² = R²_1 + R²_2
// (SI 4) is mapped over the grid, and its maximum locates the exponents (a = 1/2, b = 1/4 for the
// Hookean-JKR law in the paper; a = 1/3, b = 3/4 for the Hertzian-DMT law).
// Throws invalid_parameter for fewer than 3 records, an empty grid, or a non-positive value where
// a logarithm is taken.
#pragma once

#include <Eigen/Core>
#include <Eigen/QR>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include "errors.hpp"
#include "scaling.hpp"

namespace cohesive {

/// One simulation of the flow study: its contact parameters and two measured observables.
template <class Scalar = double>
struct flow_record {
  Scalar adhesion;        ///< N_c
  Scalar stiffness;       ///< k_n
  Scalar quality_factor;  ///< Q
  Scalar diameter;        ///< d
  Scalar observable_1;    ///< e.g. v^s / sqrt(g d), > 0
  Scalar observable_2;    ///< e.g. h_c / d, > 0
};

/// y = prefactor · x^exponent, fitted on logarithms, with its R² (on the logarithms).
template <class Scalar = double>
struct power_law_fit {
  Scalar prefactor;
  Scalar exponent;
  Scalar r2;
};

/// Least-squares power law through (x_k, y_k), all positive, at least 3 points.
template <class Scalar>
power_law_fit<Scalar> fit_power_law(const std::vector<Scalar>& x, const std::vector<Scalar>& y) {
  detail::throw_if_invalid(detail::first_violation(
      {detail::require(x.size() == y.size(), "fit_power_law", "size", y.size(),
                       "x and y must have the same length"),
       detail::require(x.size() >= 3, "fit_power_law", "size", x.size(), "needs at least 3 points")}));
  using matrix = Eigen::Matrix<Scalar, Eigen::Dynamic, 2>;
  using column = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
  const auto n = static_cast<Eigen::Index>(x.size());
  matrix a(n, 2);
  column b(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    const auto kk = static_cast<std::size_t>(k);
    detail::throw_if_invalid(detail::first_violation(
        {detail::require_positive_finite("fit_power_law", "x", x[kk]),
         detail::require_positive_finite("fit_power_law", "y", y[kk])}));
    a(k, 0) = Scalar(1);
    a(k, 1) = std::log(x[kk]);
    b(k) = std::log(y[kk]);
  }
  const Eigen::Matrix<Scalar, 2, 1> c = a.colPivHouseholderQr().solve(b);
  const column residual = b - a * c;
  const Scalar mean = b.mean();
  const Scalar total = (b.array() - mean).square().sum();
  const Scalar r2 = total > Scalar(0) ? Scalar(1) - residual.squaredNorm() / total : Scalar(1);
  return {std::exp(c(0)), c(1), r2};
}

/// The combined-R² map over (a, b) and its maximum.
template <class Scalar = double>
struct exponent_map {
  std::vector<Scalar> a_values, b_values;
  Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic> combined_r2;  ///< (a index, b index)
  Scalar best_a, best_b, best_r2;
};

/// Maps R²_1 + R²_2 of the power-law fits of both observables against N_c^eff(a, b), for every
/// a in `a_values` and b in `b_values`, with length power c (1: Hookean k_n, 3/2: Hertzian k_n).
template <class Scalar>
exponent_map<Scalar> fit_adhesion_exponents(const std::vector<flow_record<Scalar>>& records,
                                            const std::vector<Scalar>& a_values,
                                            const std::vector<Scalar>& b_values,
                                            Scalar length_power = Scalar(1)) {
  detail::throw_if_invalid(detail::first_violation(
      {detail::require(records.size() >= 3, "fit_adhesion_exponents", "records", records.size(),
                       "needs at least 3 records"),
       detail::require(!a_values.empty() && !b_values.empty(), "fit_adhesion_exponents", "grid",
                       a_values.size() * b_values.size(), "must not be empty")}));
  exponent_map<Scalar> m;
  m.a_values = a_values;
  m.b_values = b_values;
  m.combined_r2.resize(static_cast<Eigen::Index>(a_values.size()),
                       static_cast<Eigen::Index>(b_values.size()));
  m.best_r2 = -std::numeric_limits<Scalar>::infinity();
  m.best_a = a_values.front();
  m.best_b = b_values.front();
  std::vector<Scalar> x(records.size()), y1(records.size()), y2(records.size());
  for (std::size_t k = 0; k < records.size(); ++k) {
    y1[k] = records[k].observable_1;
    y2[k] = records[k].observable_2;
  }
  for (std::size_t i = 0; i < a_values.size(); ++i) {
    for (std::size_t j = 0; j < b_values.size(); ++j) {
      const adhesion_exponents<Scalar> e{a_values[i], b_values[j], length_power};
      for (std::size_t k = 0; k < records.size(); ++k) {
        const flow_record<Scalar>& r = records[k];
        x[k] = effective_adhesion(r.adhesion, r.stiffness, r.quality_factor, r.diameter, e);
      }
      const Scalar r2 = fit_power_law(x, y1).r2 + fit_power_law(x, y2).r2;
      m.combined_r2(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = r2;
      if (r2 > m.best_r2) {
        m.best_r2 = r2;
        m.best_a = a_values[i];
        m.best_b = b_values[j];
      }
    }
  }
  return m;
}

}  // namespace cohesive
