// cohesive/rheology.hpp: the μ(I) law and the cohesive μ(C^eff, I) law of Berger et al. as fitted
// in the paper's Supplementary Information (SI 8, SI Eq. 5).
//
//   μ(0, I)      = μ_s + (μ_m − μ_s) / (1 + I_0 / I)                           (SI 8)
//   μ(C^eff, I)  = μ(0, I) + 1.31 C^eff / (1 − β ln(1 − I / (1 + α C^eff)^{1/2}))   (SI Eq. 5)
// Presets (SI 8): the cohesive fit μ_s = 0.37, μ_m = 0.76, I_0 = 0.34, β = 4.0, α = 0.1; the
// cohesionless fit μ_s = 0.36, μ_m = 0.75, I_0 = 0.37.
// Where the fit fails (SI 8): it captures μ(I) at high I but not the flat μ(I) at low I for high
// C^eff; data with C^eff > 0.09 were left out of the fit. Domain: I >= 0, C^eff >= 0 and
// I < (1 + α C^eff)^{1/2} (else the logarithm is undefined: the function returns NaN, and
// `in_domain` says so). μ(0, 0) = μ_s.
#pragma once

#include <cmath>
#include <limits>

namespace cohesive {

/// μ(I) = μ_s + (μ_m − μ_s)/(1 + I_0/I) (Jop, Forterre & Pouliquen 2006; SI 8).
template <class Scalar = double>
struct mu_of_i {
  Scalar static_friction;    ///< μ_s
  Scalar limit_friction;     ///< μ_m
  Scalar reference_inertial; ///< I_0

  /// SI 8's cohesionless fit: μ_s = 0.36, μ_m = 0.75, I_0 = 0.37.
  static constexpr mu_of_i cohesionless() noexcept { return {Scalar(0.36), Scalar(0.75), Scalar(0.37)}; }

  /// μ(I); I <= 0 gives μ_s, NaN gives NaN.
  Scalar operator()(Scalar inertial_number) const noexcept {
    if (!(inertial_number > Scalar(0))) {
      return inertial_number == inertial_number ? static_friction
                                                : std::numeric_limits<Scalar>::quiet_NaN();
    }
    return static_friction +
           (limit_friction - static_friction) / (Scalar(1) + reference_inertial / inertial_number);
  }
};

/// The Berger et al. (EPL 2016) law as written in SI Eq. 5.
template <class Scalar = double>
struct cohesive_mu_of_i {
  mu_of_i<Scalar> base;       ///< μ(0, I)
  Scalar beta;                ///< β
  Scalar alpha;               ///< α
  Scalar prefactor = Scalar(1.31);  ///< the 1.31 of SI Eq. 5

  /// SI 8's cohesive fit: μ_s = 0.37, μ_m = 0.76, I_0 = 0.34, β = 4.0, α = 0.1.
  static constexpr cohesive_mu_of_i paper_fit() noexcept {
    return {mu_of_i<Scalar>{Scalar(0.37), Scalar(0.76), Scalar(0.34)}, Scalar(4), Scalar(0.1),
            Scalar(1.31)};
  }

  /// True where SI Eq. 5 is defined: C >= 0, I >= 0, both finite, and I < (1 + α C)^{1/2}.
  bool in_domain(Scalar effective_cohesion, Scalar inertial_number) const noexcept {
    using std::sqrt;
    using std::isfinite;
    return isfinite(effective_cohesion) && isfinite(inertial_number) &&
           effective_cohesion >= Scalar(0) && inertial_number >= Scalar(0) &&
           inertial_number < sqrt(Scalar(1) + alpha * effective_cohesion);
  }

  /// μ(C^eff, I) (SI Eq. 5); NaN outside `in_domain`.
  Scalar operator()(Scalar effective_cohesion, Scalar inertial_number) const noexcept {
    if (!in_domain(effective_cohesion, inertial_number)) return std::numeric_limits<Scalar>::quiet_NaN();
    using std::sqrt;
    const Scalar x = inertial_number / sqrt(Scalar(1) + alpha * effective_cohesion);
    using std::log1p;
    return base(inertial_number) +
           prefactor * effective_cohesion / (Scalar(1) - beta * log1p(-x));
  }
};

}  // namespace cohesive
