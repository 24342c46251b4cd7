// cohesive/mindlin.hpp: Hertz–Mindlin tangential friction, a spring whose stiffness follows the
// contact radius, a dashpot and a Coulomb slider (a tangential part for contact.hpp, beside
// cundall_strack of tangential.hpp), 2D and 3D.
//
//   k_t = 8 G* a                    (Mindlin, J. Appl. Mech. 16 (1949) 259: the initial
//                                    tangential stiffness of a circular contact of radius a;
//                                    LAMMPS `tangential mindlin`, LIGGGHTS/EDEM Hertz–Mindlin)
//   G*  = [(2 − ν_i)/G_i + (2 − ν_j)/G_j]⁻¹   (mixing.hpp; like particles G/(2(2 − ν)))
//   c_t = m_eff (γ_t + η_t a)       the dashpot: a rate γ_t [1/time] as the library's other
//                                    parts, plus η_t [1/(time length)] for LAMMPS's
//                                    `damping viscoelastic` convention c_t = x_γt η_n0 m_eff a
//                                    (η_t = x_γt η_n0; `lammps_viscoelastic` builds it)
// and each step is the spring–slider step of detail/spring_slider.hpp (rotation into the tangent
// plane, ξ ← ξ + v_t dt, F_t = −k_t ξ − c_t v_t, Coulomb cap μ F_n,crit with the spring kept at
// most at what the slider transmits) with k_t and c_t evaluated at this step's a.
//
// Where a comes from (the `Radius` template parameter):
//   hertz_contact_radius        a = sqrt(R* δ) from the geometry's R* and δ (Hertz; 0 for δ ≤ 0
//                               or NaN, +inf for δ = +inf). The default, and the documented
//                               fallback for a normal law that has no contact radius (the Hookean
//                               laws, dmt_hertz, whose k_n need not be (4/3)E*sqrt(R*)).
//   law_contact_radius<Law>     a = law.contact_radius(δ), a copy of the normal law (jkr.hpp:
//                               the JKR radius, finite also at δ < 0 while the contact holds).
//                               A law without `contact_radius(δ)` is a compile-time error.
// `mindlin_for(law, params)` picks the second where the law has `contact_radius`, else the first.
//
// Convention traps:
//   - G* is the EFFECTIVE shear modulus of the pair, not G of one material (a factor 2(2 − ν)).
//   - F_t = −k_t ξ is the "total" form: the spring force is k_t(a) times the stored stretch, so
//     when a shrinks (unloading) with the spring stuck, the force drops with a, and when a grows
//     it rises without tangential work. Energy ½ k_t |ξ|² then changes through the normal motion;
//     the power this part reports (−F_t·v_t minus the rate of change of ½ k_t |ξ|², with k_t at
//     the radius of the step that stored ξ) telescopes over a contact but is not ≥ 0 step by
//     step when k_t grows with a stretched spring.
//   - LAMMPS `mindlin_rescale` also scales the stored stretch by a/a_prev whenever the contact
//     radius decreases (a Mindlin–Deresiewicz unloading approximation), so that the force falls
//     as (a/a_prev)² on unloading: `mindlin_unloading::rescale`. LAMMPS `mindlin/force` (the
//     incremental form dF_t = −k_t dξ, history a force) is not offered.
//   - The slip rule keeps the spring at min(|ξ|, μ F_n,crit / k_t), as cundall_strack does (not
//     LAMMPS's ξ ← −(F_t + c_t v_t)/k_t, see tangential.hpp).
//   - With a = 0 (a Hertz contact at δ → 0+) k_t = 0: the spring carries nothing, only the
//     dashpot γ_t acts.
//   - 8G*a is Mindlin's no-slip stiffness. The softening by micro-slip at the rim under a
//     growing tangential load (Mindlin & Deresiewicz, J. Appl. Mech. 20 (1953) 327:
//     k_t = 8G*a (1 − |F_t|/(μN))^{1/3} on first loading) is not modelled; as in LAMMPS and
//     LIGGGHTS, the Coulomb slider alone stands for slip.
//
// The history is ξ and the contact radius of the step that stored it; `{}` is a fresh contact,
// reset by `contact` when the contact is lost. The step is written once on a value type V (the
// scalar, or detail::lanes): batch_evaluate runs contact<Normal, mindlin> in lanes where the
// normal law and the radius source have lane kernels (batch.hpp). Out of domain: the kernel is
// total and never traps: a NaN or negative overlap has no Hertz radius (k_t = 0, the dashpot alone acts), δ = +inf gives an
// infinite stiffness, and NaN velocities or normals give a non-finite force.
#pragma once

#include <cmath>
#include <type_traits>
#include <utility>

#include "coulomb.hpp"
#include "detail/spring_slider.hpp"
#include "errors.hpp"
#include "geometry.hpp"

namespace cohesive {

/// a = sqrt(R* δ), the Hertz contact radius from the pair's geometry (0 for δ ≤ 0 or NaN).
template <class Scalar = double>
struct hertz_contact_radius {
  /// V the scalar or lanes.
  template <class V, std::enable_if_t<detail::is_value_of<V, Scalar>, int> = 0>
  COHESIVE_HD COHESIVE_INLINE V contact_radius(const V& overlap,
                                               const V& effective_radius) const noexcept {
    using std::sqrt;
    // sqrt(R*) sqrt(δ): no overflow of R* δ
    return detail::when(V(0) < overlap, [&] { return sqrt(effective_radius) * sqrt(overlap); },
                        V(0));
  }
  COHESIVE_HD Scalar contact_radius(Scalar overlap, Scalar effective_radius) const noexcept {
    return contact_radius<Scalar>(overlap, effective_radius);
  }
};

namespace detail {
template <class Law, class = void>
struct has_contact_radius : std::false_type {};
template <class Law>
struct has_contact_radius<Law, std::void_t<decltype(std::declval<const Law&>().contact_radius(
                                   std::declval<typename Law::scalar_type>()))>> : std::true_type {};
}  // namespace detail

/// a = law.contact_radius(δ), the radius the normal law itself reports (jkr.hpp).
template <class Law>
struct law_contact_radius {
  static_assert(detail::has_contact_radius<Law>::value,
                "law_contact_radius: the normal law has no contact_radius(overlap) member; use "
                "hertz_contact_radius (a = sqrt(R* δ)) instead");
  using scalar_type = typename Law::scalar_type;
  Law law;
  /// V the scalar, or lanes where the law's contact_radius takes them.
  template <class V>
  COHESIVE_HD COHESIVE_INLINE auto contact_radius(const V& overlap, const V& /*effective_radius*/)
      const noexcept -> decltype(std::declval<const Law&>().contact_radius(overlap)) {
    return law.contact_radius(overlap);
  }
  COHESIVE_HD scalar_type contact_radius(scalar_type overlap,
                                         scalar_type effective_radius) const noexcept {
    return contact_radius<scalar_type>(overlap, effective_radius);
  }
};

/// What the stored stretch does when the contact radius decreases.
enum class mindlin_unloading {
  keep,     ///< ξ kept (LAMMPS `mindlin`)
  rescale,  ///< ξ ← ξ a/a_prev when a < a_prev (LAMMPS `mindlin_rescale`)
};

template <class Scalar = double, int Dim = 3, class Radius = hertz_contact_radius<Scalar>>
class mindlin {
 public:
  using scalar_type = Scalar;
  static constexpr int dimension = Dim;
  using vector = vector_t<Scalar, Dim>;
  using radius_type = Radius;

  struct params {
    Scalar shear_modulus;                  ///< G* [pressure], > 0: k_t = 8 G* a
    Scalar damping = Scalar(0);            ///< γ_t [1/time], >= 0: dashpot m_eff γ_t v_t
    Scalar friction = Scalar(0.5);         ///< μ, >= 0
    Scalar damping_per_radius = Scalar(0); ///< η_t [1/(time length)], >= 0: dashpot m_eff η_t a v_t
    mindlin_unloading unloading = mindlin_unloading::keep;
    coulomb_limit limit = coulomb_limit::thornton;
  };
  using params_type = params;

  /// ξ, the elastic tangential displacement, and the contact radius at which it was stored.
  struct history_type {
    Scalar spring[Dim];
    Scalar radius;
  };

  static parameter_check check(const params& p) noexcept {
    return detail::first_violation(
        {detail::require_positive_finite("mindlin", "shear_modulus", p.shear_modulus),
         detail::require_nonnegative_finite("mindlin", "damping", p.damping),
         detail::require_nonnegative_finite("mindlin", "friction", p.friction),
         detail::require_nonnegative_finite("mindlin", "damping_per_radius", p.damping_per_radius),
         detail::require(p.unloading == mindlin_unloading::keep ||
                             p.unloading == mindlin_unloading::rescale,
                         "mindlin", "unloading", static_cast<int>(p.unloading),
                         "must be keep or rescale")});
  }
  explicit mindlin(const params& p, const Radius& radius = Radius{}) : p_(p), radius_(radius) {
    detail::throw_if_invalid(check(p));
  }

  /// LAMMPS's `tangential mindlin G_t x_γt μ` under `damping viscoelastic η_n0`: dashpot
  /// x_γt η_n0 m_eff a, G* = shear_modulus (the pair's; LAMMPS's k_t/8 when given directly).
  static mindlin lammps_viscoelastic(Scalar shear_modulus, Scalar damping_ratio,
                                     Scalar viscoelastic_coefficient, Scalar friction,
                                     const Radius& radius = Radius{},
                                     mindlin_unloading unloading = mindlin_unloading::keep) {
    detail::throw_if_invalid(detail::first_violation(
        {detail::require_nonnegative_finite("mindlin", "damping_ratio", damping_ratio),
         detail::require_nonnegative_finite("mindlin", "viscoelastic_coefficient",
                                            viscoelastic_coefficient)}));
    const Scalar eta_t = damping_ratio * viscoelastic_coefficient;
    detail::throw_if_invalid(detail::require_derived_finite(
        "mindlin", "damping_ratio", damping_ratio, eta_t,
        "gives x_γt η_n0 beyond the range of the type"));
    return mindlin(params{shear_modulus, Scalar(0), friction, eta_t, unloading}, radius);
  }

  const params& parameters() const noexcept { return p_; }
  const Radius& radius_source() const noexcept { return radius_; }

  /// The contact radius a at overlap δ for a pair of effective radius R* (V the scalar or
  /// lanes).
  template <class V>
  COHESIVE_HD COHESIVE_INLINE auto contact_radius(const V& overlap, const V& effective_radius)
      const noexcept -> decltype(std::declval<const Radius&>().contact_radius(overlap,
                                                                              effective_radius)) {
    return radius_.contact_radius(overlap, effective_radius);
  }
  COHESIVE_HD Scalar contact_radius(Scalar overlap, Scalar effective_radius) const noexcept {
    return contact_radius<Scalar>(overlap, effective_radius);
  }
  /// k_t = 8 G* a at overlap δ.
  COHESIVE_HD Scalar stiffness(Scalar overlap, Scalar effective_radius) const noexcept {
    return stiffness_of_radius(contact_radius(overlap, effective_radius));
  }
  /// c_t = m_eff (γ_t + η_t a), the dashpot coefficient [force time/length] (V the scalar or
  /// lanes).
  template <class V, std::enable_if_t<detail::is_value_of<V, Scalar>, int> = 0>
  COHESIVE_HD COHESIVE_INLINE V dashpot(const V& contact_radius_a,
                                        const V& effective_mass) const noexcept {
    if (p_.damping_per_radius == Scalar(0)) return effective_mass * V(p_.damping);
    // m_eff (γ_t + η_t a); where γ_t + η_t a overflows, m_eff γ_t + (m_eff η_t) a, which stays
    // finite where c_t is (x − x == 0 tests finiteness in device code too).
    const V rate = V(p_.damping) + V(p_.damping_per_radius) * contact_radius_a;
    return detail::when(rate - rate == V(0), [&] { return effective_mass * rate; },
                        effective_mass * V(p_.damping) +
                            (effective_mass * V(p_.damping_per_radius)) * contact_radius_a);
  }
  COHESIVE_HD Scalar dashpot(Scalar contact_radius_a, Scalar effective_mass) const noexcept {
    return dashpot<Scalar>(contact_radius_a, effective_mass);
  }

  /// Elastic energy held by the spring, ½ k_t |ξ|² with k_t at the radius that stored ξ
  /// (released, i.e. dissipated, when the contact breaks and the history is reset).
  COHESIVE_HD Scalar stored_energy(const history_type& h) const noexcept {
    Scalar s2 = Scalar(0);
    for (int k = 0; k < Dim; ++k) s2 += h.spring[k] * h.spring[k];
    return stiffness_of_radius(h.radius) * s2 / Scalar(2);
  }

  /// μ F_n,crit, the slider's limit (coulomb.hpp); V the scalar or lanes.
  template <class V>
  COHESIVE_HD COHESIVE_INLINE V slider_limit(const V& elastic_normal,
                                             const V& adhesion) const noexcept {
    return V(p_.friction) * detail::critical_normal_force(p_.limit, elastic_normal, adhesion);
  }

  /// The tangential force on i; updates ξ and the stored radius. `power`, when asked for,
  /// receives −F_t·v_t minus the rate of change of ½ k_t |ξ|² over the step.
  template <bool Power = false>
  COHESIVE_HD COHESIVE_INLINE vector force(const contact_geometry<Scalar, Dim>& g, Scalar dt,
                                           Scalar elastic_normal, Scalar adhesion,
                                           history_type& h, Scalar* power = nullptr) const noexcept {
    Scalar energy_before = Scalar(0);
    if constexpr (Power) energy_before = stored_energy(h);
    const Scalar a = contact_radius(g.overlap, g.effective_radius);
    Eigen::Map<vector> spring(h.spring);
    vector force_on_i;
    (void)step(g.normal, g.tangential_velocity, g.effective_mass, dt,
               slider_limit(elastic_normal, adhesion), a, spring, h.radius, force_on_i);
    if constexpr (Power) {
      const Scalar energy_after = stored_energy(h);
      *power = -force_on_i.dot(g.tangential_velocity) -
               (dt > Scalar(0) ? (energy_after - energy_before) / dt : Scalar(0));
    }
    return force_on_i;
  }

  /// One step on a value type V (the scalar, or lanes in the batch drivers), on vectors of V
  /// (detail::vector_of): this step's contact radius a in; the spring ξ and the radius that
  /// stored it in and out (ξ ← ξ a/a_prev first where `rescale` and a < a_prev); F_t on i out.
  /// Then the spring–slider step of detail/spring_slider.hpp with k_t = 8G*a and c_t at a.
  /// Returns the lanes that left the common path (never set for a scalar).
  template <class V, class Vector, class Spring>
  COHESIVE_HD COHESIVE_INLINE detail::mask_of<V> step(const Vector& normal,
                                                      const Vector& tangential_velocity,
                                                      const V& effective_mass, const V& dt,
                                                      const V& limit, const V& radius_now,
                                                      Spring&& spring, V& stored_radius,
                                                      Vector& force) const noexcept {
    // LAMMPS mindlin_rescale: on unloading the stretch shrinks with the radius.
    if (p_.unloading == mindlin_unloading::rescale)
      detail::scale_where(radius_now < stored_radius,
                          [&] { return radius_now / stored_radius; }, spring);
    const auto rare = detail::spring_slider_step<Dim>(
        stiffness_of_radius(radius_now), dashpot(radius_now, effective_mass), normal,
        tangential_velocity, dt, limit, std::forward<Spring>(spring), force);
    stored_radius = radius_now;
    return rare;
  }

 private:
  // 8 (G* a): G* a first, so that a huge G* with a small a stays finite where k_t is.
  template <class V>
  COHESIVE_HD COHESIVE_INLINE V stiffness_of_radius(const V& a) const noexcept {
    return V(8) * (V(p_.shear_modulus) * a);
  }

  params p_;
  Radius radius_;
};

/// The Mindlin part for a normal law: its own contact radius where it reports one
/// (law_contact_radius), else the Hertz radius sqrt(R* δ) of the geometry.
template <int Dim = 3, class Law>
auto mindlin_for(const Law& law, const typename mindlin<typename Law::scalar_type, Dim>::params& p) {
  using S = typename Law::scalar_type;
  if constexpr (detail::has_contact_radius<Law>::value) {
    return mindlin<S, Dim, law_contact_radius<Law>>(
        typename mindlin<S, Dim, law_contact_radius<Law>>::params{
            p.shear_modulus, p.damping, p.friction, p.damping_per_radius, p.unloading, p.limit},
        law_contact_radius<Law>{law});
  } else {
    (void)law;
    return mindlin<S, Dim>(p);
  }
}

}  // namespace cohesive
