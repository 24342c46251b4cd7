// cohesive/twisting.hpp: twisting resistance (3D only: in 2D the normal lies in the plane and
// the spin has no component along it).
//
// Both variants follow LAMMPS (`twisting sds`, `twisting marshall`; Marshall, J. Comput. Phys.
// 228 (2009) 1541, Eqs. 29, 30, 32, 34, 44), with the twist angle φ as history:
//   ω_tw = (ω_i − ω_j)·n;  φ ← φ + ω_tw dt;  M = −k_tw φ − γ_tw ω_tw
//   |M| limited to μ_tw F_n,crit; when it slips φ ← φ min(1, μ_tw F_n,crit/(k_tw |φ|))
//   (LAMMPS: φ ← −(M + γ_tw ω_tw)/k_tw, which stores energy on a damped slip; tangential.hpp)
//   torque on i: M n; on j: −M n.
// sds: k_tw [torque/rad], γ_tw [torque·time], μ_tw [length], given.
// marshall: from the tangential spring and the contact radius a = sqrt(R_eff δ):
//   k_tw = ½ k_t a², γ_tw = ½ m_eff γ_t a², μ_tw = (2/3) μ_t a (Marshall 2009 Eq. 32).
// (One change from LAMMPS: on slip the torque keeps the sign of M, not of ω_tw, so a spring
// left over-stretched by a drop of F_n,crit relaxes to the limit instead of to zero.)
#pragma once

#include <cmath>

#include "coulomb.hpp"
#include "errors.hpp"
#include "geometry.hpp"
#include "tangential.hpp"

namespace cohesive {

namespace detail {
template <class Scalar, bool Power>
COHESIVE_HD inline Scalar twist_torque(Scalar k, Scalar damp, Scalar limit, Scalar omega, Scalar dt,
                                       Scalar& angle, Scalar* power) noexcept {
  const Scalar angle_before = angle;
  angle += omega * dt;
  Scalar m = -k * angle - damp * omega;
  using std::fabs;
  if (fabs(m) > limit) {
    m = m > Scalar(0) ? limit : -limit;
    // As the tangential spring (tangential.hpp, step 4): on slip the spring keeps at most its
    // trial twist and at most what the slider transmits, so it stores no energy no work put in.
    const Scalar spring = k * fabs(angle);
    if (spring > limit) angle *= limit / spring;
  }
  if constexpr (Power) *power = -m * omega - energy_rate(k, angle_before, angle, dt);
  else (void)angle_before;
  return m;
}
}  // namespace detail

template <class Scalar = double>
class twisting_sds {
 public:
  using scalar_type = Scalar;
  static constexpr int dimension = 3;

  struct params {
    Scalar stiffness;                 ///< k_tw [torque/rad], > 0
    Scalar damping = Scalar(0);       ///< γ_tw [torque·time], >= 0
    Scalar friction = Scalar(0);      ///< μ_tw [length], >= 0
    coulomb_limit limit = coulomb_limit::thornton;
  };
  using params_type = params;
  struct history_type {
    Scalar angle;  ///< φ
  };

  static parameter_check check(const params& p) noexcept {
    return detail::first_violation(
        {detail::require_positive_finite("twisting_sds", "stiffness", p.stiffness),
         detail::require_nonnegative_finite("twisting_sds", "damping", p.damping),
         detail::require_nonnegative_finite("twisting_sds", "friction", p.friction)});
  }
  explicit twisting_sds(const params& p) : p_(p) { detail::throw_if_invalid(check(p)); }
  twisting_sds(Scalar stiffness, Scalar damping, Scalar friction,
               coulomb_limit limit = coulomb_limit::thornton)
      : twisting_sds(params{stiffness, damping, friction, limit}) {}

  const params& parameters() const noexcept { return p_; }

  /// Elastic energy held by the twisting spring, ½ k_tw φ².
  COHESIVE_HD Scalar stored_energy(const history_type& h) const noexcept {
    return p_.stiffness * h.angle * h.angle / Scalar(2);
  }

  /// The twisting torque magnitude M along n (torque on i: M n); updates φ.
  template <bool Power = false>
  COHESIVE_HD Scalar torque(const contact_geometry<Scalar, 3>& g, Scalar dt, Scalar elastic_normal,
                            Scalar adhesion, history_type& h, Scalar* power = nullptr) const noexcept {
    const Scalar limit =
        p_.friction * detail::critical_normal_force(p_.limit, elastic_normal, adhesion);
    return detail::twist_torque<Scalar, Power>(p_.stiffness, p_.damping, limit,
                                               g.relative_rotation.dot(g.normal), dt, h.angle,
                                               power);
  }

 private:
  params p_;
};

template <class Scalar = double>
class twisting_marshall {
 public:
  using scalar_type = Scalar;
  static constexpr int dimension = 3;
  using params = typename cundall_strack<Scalar, 3>::params;  ///< the tangential spring's
  using params_type = params;
  struct history_type {
    Scalar angle;  ///< φ
  };

  /// Validation without exceptions (the tangential spring's rules, reported under this part's
  /// name): empty when `p` is valid.
  static parameter_check check(const params& p) noexcept {
    return detail::first_violation(
        {detail::require_nonnegative_finite("twisting_marshall", "stiffness", p.stiffness),
         detail::require_nonnegative_finite("twisting_marshall", "damping", p.damping),
         detail::require_nonnegative_finite("twisting_marshall", "friction", p.friction)});
  }
  explicit twisting_marshall(const params& tangential) : p_(tangential) {
    detail::throw_if_invalid(check(tangential));
  }
  explicit twisting_marshall(const cundall_strack<Scalar, 3>& tangential)
      : twisting_marshall(tangential.parameters()) {}

  const params& parameters() const noexcept { return p_; }

  /// Unknown once the contact is lost (k_tw = ½ k_t a² depends on the overlap): reported as 0.
  COHESIVE_HD Scalar stored_energy(const history_type&) const noexcept { return Scalar(0); }

  template <bool Power = false>
  COHESIVE_HD Scalar torque(const contact_geometry<Scalar, 3>& g, Scalar dt, Scalar elastic_normal,
                            Scalar adhesion, history_type& h, Scalar* power = nullptr) const noexcept {
    const Scalar a2 = g.effective_radius * detail::max(g.overlap, Scalar(0));  // a² = R_eff δ
    using std::sqrt;
    const Scalar k = p_.stiffness * a2 / Scalar(2);
    const Scalar damp = g.effective_mass * p_.damping * a2 / Scalar(2);
    // μ_tw F_n,crit = (2/3 μ_t) a F_n,crit, the three factors multiplied largest by smallest
    // first (finding F16: a huge μ_t a overflowed before a tiny F_n,crit multiplied it)
    const Scalar limit =
        detail::product3(Scalar(2) / Scalar(3) * p_.friction, sqrt(a2),
                         detail::critical_normal_force(p_.limit, elastic_normal, adhesion));
    return detail::twist_torque<Scalar, Power>(k, damp, limit, g.relative_rotation.dot(g.normal),
                                               dt, h.angle, power);
  }

 private:
  params p_;
};

}  // namespace cohesive
