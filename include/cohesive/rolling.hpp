// cohesive/rolling.hpp: rolling resistance, 2D and 3D.
//
// rolling_sds (LAMMPS `rolling sds`; Wang et al., Particuology 23 (2015) 49, Eq. 31 for the
// rolling velocity): spring–dashpot–slider on the relative rolling displacement ψ (history).
//   v_roll = R_eff (ω_i − ω_j) × n
//   ψ ← ψ rotated into the tangent plane (length kept);  ψ ← ψ + v_roll dt
//   F_r = −k_r ψ − γ_r v_roll, limited to μ_r F_n,crit; on slip ψ is shortened, if it must, so
//   that k_r |ψ| <= μ_r F_n,crit (as the tangential spring, tangential.hpp)
//   torque on i: R_eff n × F_r;  on j: −R_eff n × F_r;  no net force.
// Units as LAMMPS's sds (so its coefficients carry over): k_r [force/length], γ_r
// [force·time/length] (a coefficient, NOT a rate), μ_r dimensionless. F_n,crit: coulomb.hpp.
#pragma once

#include <cmath>

#include "coulomb.hpp"
#include "detail/spring_slider.hpp"
#include "errors.hpp"
#include "geometry.hpp"

namespace cohesive {

template <class Scalar = double, int Dim = 3>
class rolling_sds {
 public:
  using scalar_type = Scalar;
  static constexpr int dimension = Dim;
  using vector = vector_t<Scalar, Dim>;
  using angular = angular_t<Scalar, Dim>;

  struct params {
    Scalar stiffness;                 ///< k_r [force/length], > 0
    Scalar damping = Scalar(0);       ///< γ_r [force·time/length], >= 0
    Scalar friction = Scalar(0.1);    ///< μ_r, >= 0
    coulomb_limit limit = coulomb_limit::thornton;
  };
  using params_type = params;

  /// ψ, the elastic rolling displacement.
  struct history_type {
    Scalar displacement[Dim];
  };

  static parameter_check check(const params& p) noexcept {
    return detail::first_violation(
        {detail::require_positive_finite("rolling_sds", "stiffness", p.stiffness),
         detail::require_nonnegative_finite("rolling_sds", "damping", p.damping),
         detail::require_nonnegative_finite("rolling_sds", "friction", p.friction)});
  }
  explicit rolling_sds(const params& p) : p_(p) { detail::throw_if_invalid(check(p)); }
  rolling_sds(Scalar stiffness, Scalar damping, Scalar friction,
              coulomb_limit limit = coulomb_limit::thornton)
      : rolling_sds(params{stiffness, damping, friction, limit}) {}

  const params& parameters() const noexcept { return p_; }

  /// Elastic energy held by the rolling spring, ½ k_r |ψ|².
  COHESIVE_HD Scalar stored_energy(const history_type& h) const noexcept {
    Scalar s2 = Scalar(0);
    for (int k = 0; k < Dim; ++k) s2 += h.displacement[k] * h.displacement[k];
    return p_.stiffness * s2 / Scalar(2);
  }

  /// The rolling-resistance force F_r (its torque on i is R_eff n × F_r); updates ψ. `power`
  /// receives the dissipated power −F_r·v_roll − d(½ k_r |ψ|²)/dt when asked for.
  template <bool Power = false>
  COHESIVE_HD COHESIVE_INLINE vector force(const contact_geometry<Scalar, Dim>& g, Scalar dt, Scalar elastic_normal,
                           Scalar adhesion, history_type& h, Scalar* power = nullptr) const noexcept {
    const vector v_roll = g.effective_radius * detail::cross(g.relative_rotation, g.normal);
    vector before = vector::Zero();
    if constexpr (Power) before = Eigen::Map<vector>(h.displacement);
    const Scalar f_max =
        p_.friction * detail::critical_normal_force(p_.limit, elastic_normal, adhesion);
    vector force_r;
    (void)detail::spring_slider_step<Dim>(p_.stiffness, p_.damping, g.normal, v_roll, dt, f_max,
                                          Eigen::Map<vector>(h.displacement), force_r);
    if constexpr (Power)
      *power = -force_r.dot(v_roll) -
               detail::energy_rate(p_.stiffness, before, vector(Eigen::Map<vector>(h.displacement)),
                                   dt);
    return force_r;
  }

  /// The torque on i of a rolling force F_r: R_eff n × F_r.
  COHESIVE_HD static angular torque(const contact_geometry<Scalar, Dim>& g, const vector& f) noexcept {
    return g.effective_radius * detail::cross(g.normal, f);
  }

 private:
  params p_;
};

}  // namespace cohesive
