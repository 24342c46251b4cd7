// cohesive/tangential.hpp: tangential friction of a contact, 2D and 3D.
//
// cundall_strack (Cundall & Strack 1979; LAMMPS `tangential linear_history`): a spring ξ (the
// elastic tangential displacement, the per-contact history), a dashpot and a Coulomb slider.
// Each step (docs/contact.md):
//   1. ξ ← ξ − (ξ·n) n, rescaled to its old length (brought into the current tangent plane,
//      Luding 2008 Eq. 17, as LAMMPS `rotate_rescale_vec`);
//   2. ξ ← ξ + v_t dt                          (v_t: sliding velocity at the contact point)
//   3. F_t = −k_t ξ − m_eff γ_t v_t
//   4. if |F_t| > μ F_n,crit: F_t ← μ F_n,crit F_t/|F_t| (the slider slips), and the spring is
//      shortened, if it must, to what the slider transmits: ξ ← ξ min(1, μ F_n,crit/(k_t |ξ|)).
//      (LAMMPS sets ξ ← −(F_t + m_eff γ_t v_t)/k_t instead; when the dashpot alone exceeds the
//      limit that stretches the spring far beyond μ F_n,crit/k_t, energy no work put in, which
//      it gives back later: oblique collisions then gained energy in tests/unit/
//      test_contact_collision.cpp. Our rule never stores more than the trial stretch.)
// F_n,crit follows the Coulomb rule of coulomb.hpp (default Thornton's |N_el + 2 N_c|; docs/contact.md,
// "Coulomb limits"). Damping follows the normal laws' convention: γ_t is a rate, the dashpot force m_eff γ_t v_t.
// Defaults (docs/contact.md, "Tangential friction"): μ = 0.5 and, for the Hookean laws, k_t = (2/7) k_n, γ_t = γ_n.
// The history is reset when the contact is lost (δ ≤ 0; done by `contact`).
// k_t = 0 is allowed (LAMMPS's `linear_history 0 ...`): no spring force, the dashpot and the
// slider alone; ξ then still records the sliding distance, and is never shortened.
//
// viscous_coulomb (LAMMPS `tangential linear_nohistory`): F_t = −min(m_eff γ_t |v_t|, μ F_n,crit)
// v_t/|v_t|, no history.
#pragma once

#include <cmath>
#include <utility>

#include "coulomb.hpp"
#include "detail/spring_slider.hpp"
#include "errors.hpp"
#include "geometry.hpp"

namespace cohesive {

template <class Scalar = double, int Dim = 3>
class cundall_strack {
 public:
  using scalar_type = Scalar;
  static constexpr int dimension = Dim;
  using vector = vector_t<Scalar, Dim>;

  struct params {
    Scalar stiffness;                 ///< k_t [force/length], >= 0 (0: no spring, as LAMMPS allows)
    Scalar damping = Scalar(0);       ///< γ_t [1/time], >= 0: dashpot m_eff γ_t v_t
    Scalar friction = Scalar(0.5);    ///< μ, >= 0
    coulomb_limit limit = coulomb_limit::thornton;
  };
  using params_type = params;

  /// ξ, the elastic tangential displacement; `{}` = no stretch.
  struct history_type {
    Scalar spring[Dim];
  };

  static parameter_check check(const params& p) noexcept {
    return detail::first_violation(
        {detail::require_nonnegative_finite("cundall_strack", "stiffness", p.stiffness),
         detail::require_nonnegative_finite("cundall_strack", "damping", p.damping),
         detail::require_nonnegative_finite("cundall_strack", "friction", p.friction)});
  }
  explicit cundall_strack(const params& p) : p_(p) { detail::throw_if_invalid(check(p)); }
  cundall_strack(Scalar stiffness, Scalar damping, Scalar friction,
                 coulomb_limit limit = coulomb_limit::thornton)
      : cundall_strack(params{stiffness, damping, friction, limit}) {}

  /// k_t = (2/7) k_n and γ_t = γ_n for a Hookean normal law with `stiffness()` and `damping()`
  /// (equal normal and tangential periods for solid spheres; docs/contact.md).
  template <class HookeanLaw>
  static cundall_strack matching(const HookeanLaw& normal, Scalar friction = Scalar(0.5),
                                 coulomb_limit limit = coulomb_limit::thornton) {
    return cundall_strack(Scalar(2) / Scalar(7) * normal.stiffness(), normal.damping(), friction,
                          limit);
  }

  const params& parameters() const noexcept { return p_; }

  /// Elastic energy held by the spring, ½ k_t |ξ|² (released, i.e. dissipated, when the contact
  /// breaks and the history is reset).
  COHESIVE_HD Scalar stored_energy(const history_type& h) const noexcept {
    Scalar s2 = Scalar(0);
    for (int k = 0; k < Dim; ++k) s2 += h.spring[k] * h.spring[k];
    return p_.stiffness * s2 / Scalar(2);
  }

  /// The tangential force on i; updates ξ. `power`, when asked for, receives the power
  /// dissipated this step: −F_t·v_t minus the rate of change of the spring energy ½ k_t |ξ|².
  template <bool Power = false>
  COHESIVE_HD COHESIVE_INLINE vector force(const contact_geometry<Scalar, Dim>& g, Scalar dt,
                                           Scalar elastic_normal, Scalar adhesion,
                                           history_type& h, Scalar* power = nullptr) const noexcept {
    Eigen::Map<vector> spring(h.spring);
    vector before = vector::Zero();
    if constexpr (Power) before = spring;
    vector force_on_i;
    (void)step(g.normal, g.tangential_velocity, g.effective_mass, dt,
               slider_limit(elastic_normal, adhesion), spring, force_on_i);
    if constexpr (Power)
      *power = -force_on_i.dot(g.tangential_velocity) -
               detail::energy_rate(p_.stiffness, before, vector(spring), dt);
    return force_on_i;
  }

  /// μ F_n,crit, the slider's limit (coulomb.hpp).
  template <class V>
  COHESIVE_HD COHESIVE_INLINE V slider_limit(const V& elastic_normal, const V& adhesion) const noexcept {
    return V(p_.friction) * detail::critical_normal_force(p_.limit, elastic_normal, adhesion);
  }

  /// Steps 1–4 on a value type V (the scalar, or lanes in the batch drivers), on vectors of V
  /// (detail::vector_of: Eigen's for a scalar): the spring ξ in and out, the force F_t on i out
  /// (detail/spring_slider.hpp). Returns the lanes that left the common path (never set for a
  /// scalar).
  template <class V, class Vector, class Spring>
  COHESIVE_HD COHESIVE_INLINE detail::mask_of<V> step(const Vector& normal,
                                                      const Vector& tangential_velocity,
                                                      const V& effective_mass, const V& dt,
                                                      const V& limit, Spring&& spring,
                                                      Vector& force) const noexcept {
    return detail::spring_slider_step<Dim>(V(p_.stiffness), effective_mass * V(p_.damping), normal,
                                           tangential_velocity, dt, limit,
                                           std::forward<Spring>(spring), force);
  }

 private:
  params p_;
};

template <class Scalar = double, int Dim = 3>
class viscous_coulomb {
 public:
  using scalar_type = Scalar;
  static constexpr int dimension = Dim;
  using vector = vector_t<Scalar, Dim>;

  struct params {
    Scalar damping;                   ///< γ_t [1/time], >= 0: force m_eff γ_t v_t below the limit
    Scalar friction = Scalar(0.5);    ///< μ
    coulomb_limit limit = coulomb_limit::thornton;
  };
  using params_type = params;
  struct history_type {};

  static parameter_check check(const params& p) noexcept {
    return detail::first_violation(
        {detail::require_nonnegative_finite("viscous_coulomb", "damping", p.damping),
         detail::require_nonnegative_finite("viscous_coulomb", "friction", p.friction)});
  }
  explicit viscous_coulomb(const params& p) : p_(p) { detail::throw_if_invalid(check(p)); }
  viscous_coulomb(Scalar damping, Scalar friction, coulomb_limit limit = coulomb_limit::thornton)
      : viscous_coulomb(params{damping, friction, limit}) {}

  const params& parameters() const noexcept { return p_; }

  template <bool Power = false>
  COHESIVE_HD COHESIVE_INLINE vector force(const contact_geometry<Scalar, Dim>& g, Scalar /*dt*/,
                           Scalar elastic_normal, Scalar adhesion, history_type& /*h*/,
                           Scalar* power = nullptr) const noexcept {
    vector f = -(g.effective_mass * p_.damping) * g.tangential_velocity;
    const Scalar f_max =
        p_.friction * detail::critical_normal_force(p_.limit, elastic_normal, adhesion);
    detail::coulomb_cap(f, f_max);  // |F| ≤ μ F_n,crit, also where |F|² under- or overflows
    if constexpr (Power) *power = -f.dot(g.tangential_velocity);
    return f;
  }

 private:
  params p_;
};

}  // namespace cohesive
