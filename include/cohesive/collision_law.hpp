// cohesive/collision_law.hpp: what `collide` and `critical_velocity` (collision.hpp) ask a normal
// law, as customisation points: an optional member is used when the law has it, and a fallback
// built on what every law has otherwise. Needs no GSL.
//
// A law must model the normal-law concept (docs/concepts.md): scalar_type (double here),
// history_type, force(δ, δ̇, m_eff, h) (updating h) and adhesion() (N_c ≥ 0, 0 for a law that
// never pulls); elastic_force(δ, h) is used where present, else force(δ, 0, 0, h) on a copy
// of h. Where it acts is normal_law.hpp's business: `engaged` and `interaction_range`.
//
//   point                           member used                  fallback
//   natural_length(law)             natural_length(),            the zero of the elastic force on
//                                   else equilibrium_overlap()   δ > 0 (the rest overlap), found
//                                                                numerically; 0 when none
//   stiffness_scale(law, L)         stiffness_at(L), else        the secant of the elastic force
//                                   loading_stiffness(), else    over [L/2, L]
//                                   max_stiffness()
//   natural_velocity(law, m)        natural_velocity(m)          L sqrt(k(L)/m), L the natural
//                                                                length, k its stiffness scale
//   max_overlap(law, m, v)          max_overlap(m, v)            the undamped energy balance
//                                                                ∫_0^δ N_el = ½ m_eff v², solved
//                                                                numerically
//   overdamped_without_adhesion     !(restitution_without_       false (integrate)
//                                   adhesion(m) > 0)
//   separation_work(law, δ, h)      separation_work(δ, h)        −∫ N_el(x, h) dx from δ down to
//                                                                −interaction_range (quadrature)
//   proves_capture_early<Law>       true with the member         false: the outcome is settled
//                                                                at the first receding turning
//                                                                point (collision.hpp)
//   has_history<Law>                history_type not empty       —
//   release_overlap(law)            −interaction_range(law)      0
//
// The Hertzian-DMT law keeps the velocity unit of Mandal, Nicolas & Pouliquen, PNAS 117 (2020),
// SI 9, δ_eq sqrt(k_n/m) (N_c/k_n)^{1/6}, through a specialisation (it has no natural_velocity
// member); the other two shipped laws get theirs, δ_eq sqrt(k_n/m) and (N_c/k_n) sqrt(k_n/m),
// from the fallback.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>
#include <utility>

#include "detail/illinois.hpp"
#include "detail/quadrature.hpp"
#include "dmt_hertz.hpp"
#include "normal_law.hpp"

namespace cohesive {
namespace collision_law {

namespace detail {

template <class Law>
using history_t = typename Law::history_type;

#define COHESIVE_COLLISION_MEMBER_TRAIT(trait, expr)                                          \
  template <class Law, class = void>                                                        \
  struct trait : std::false_type {};                                                        \
  template <class Law>                                                                      \
  struct trait<Law, std::void_t<decltype(expr)>> : std::true_type {};

COHESIVE_COLLISION_MEMBER_TRAIT(has_natural_length, std::declval<const Law&>().natural_length())
COHESIVE_COLLISION_MEMBER_TRAIT(has_equilibrium_overlap,
                                std::declval<const Law&>().equilibrium_overlap())
COHESIVE_COLLISION_MEMBER_TRAIT(has_stiffness_at, std::declval<const Law&>().stiffness_at(1.0))
COHESIVE_COLLISION_MEMBER_TRAIT(has_loading_stiffness,
                                std::declval<const Law&>().loading_stiffness())
COHESIVE_COLLISION_MEMBER_TRAIT(has_max_stiffness, std::declval<const Law&>().max_stiffness())
COHESIVE_COLLISION_MEMBER_TRAIT(has_natural_velocity,
                                std::declval<const Law&>().natural_velocity(1.0))
COHESIVE_COLLISION_MEMBER_TRAIT(has_max_overlap, std::declval<const Law&>().max_overlap(1.0, 1.0))
COHESIVE_COLLISION_MEMBER_TRAIT(has_restitution_without_adhesion,
                                std::declval<const Law&>().restitution_without_adhesion(1.0))
COHESIVE_COLLISION_MEMBER_TRAIT(has_separation_work,
                                std::declval<const Law&>().separation_work(
                                    1.0, std::declval<const history_t<Law>&>()))
COHESIVE_COLLISION_MEMBER_TRAIT(has_elastic_force,
                                std::declval<const Law&>().elastic_force(
                                    1.0, std::declval<const history_t<Law>&>()))

#undef COHESIVE_COLLISION_MEMBER_TRAIT

/// A velocity unit fixed by the paper for a shipped law without a natural_velocity member.
template <class Law>
struct paper_velocity_unit : std::false_type {};

/// Hertzian-DMT: δ_eq sqrt(k_n/m) (N_c/k_n)^{1/6} (Mandal et al., PNAS 117 (2020), SI Eq. 7).
template <>
struct paper_velocity_unit<dmt_hertz<double>> : std::true_type {
  static double of(const dmt_hertz<double>& l, double m) noexcept {
    return l.equilibrium_overlap() * std::sqrt(l.stiffness() / m) *
           std::pow(l.adhesion() / l.stiffness(), 1.0 / 6.0);
  }
};

/// Panels of the fallback quadratures (5 Gauss–Legendre points each).
constexpr int quadrature_panels = 16;

}  // namespace detail

/// Whether the law's history carries anything (a branch, a formed contact): then `collide`
/// restarts its integration at the maximum overlap, where such a law may switch branch.
template <class Law>
constexpr bool has_history = !std::is_empty<typename Law::history_type>::value;

/// Whether `collide` can prove capture from the energy before the receding turning point.
template <class Law>
constexpr bool proves_capture_early = detail::has_separation_work<Law>::value;

/// The elastic force N_el(δ, h): law.elastic_force(δ, h), else the force at zero rate on a
/// copy of h.
template <class Law>
double elastic_force(const Law& law, double overlap, const typename Law::history_type& h) noexcept {
  if constexpr (detail::has_elastic_force<Law>::value) {
    return law.elastic_force(overlap, h);
  } else {
    typename Law::history_type copy = h;
    return law.force(overlap, 0.0, 0.0, copy);
  }
}

/// The overlap below which the law lets go at the latest, −interaction_range (0 by default).
template <class Law>
double release_overlap(const Law& law) noexcept {
  return -static_cast<double>(interaction_range(law));
}

/// The length unit: law.natural_length(), else law.equilibrium_overlap(), else the zero of the
/// elastic force of a fresh contact on δ > 0 (numerically, scale-free); 0 when the elastic
/// force never turns non-negative from below (no adhesion, or no rest overlap).
template <class Law>
double natural_length(const Law& law) {
  if constexpr (detail::has_natural_length<Law>::value) {
    return law.natural_length();
  } else if constexpr (detail::has_equilibrium_overlap<Law>::value) {
    return law.equilibrium_overlap();
  } else {
    const typename Law::history_type fresh{};
    return cohesive::detail::first_nonnegative_point(
        [&](double d) { return elastic_force(law, d, fresh); });
  }
}

/// The linear stiffness at overlap scale L > 0, for the time unit T = sqrt(m_eff / k(L)):
/// law.stiffness_at(L), else law.loading_stiffness(), else law.max_stiffness(), else the secant
/// (N_el(L) − N_el(L/2)) / (L/2) of a fresh contact (|N_el(L)|/L when that is not positive).
template <class Law>
double stiffness_scale(const Law& law, double length) {
  if constexpr (detail::has_stiffness_at<Law>::value) {
    return law.stiffness_at(length);
  } else if constexpr (detail::has_loading_stiffness<Law>::value) {
    (void)length;
    return law.loading_stiffness();
  } else if constexpr (detail::has_max_stiffness<Law>::value) {
    (void)length;
    return law.max_stiffness();
  } else {
    const typename Law::history_type fresh{};
    const double upper = elastic_force(law, length, fresh);
    const double secant = (upper - elastic_force(law, 0.5 * length, fresh)) / (0.5 * length);
    return secant > 0 && std::isfinite(secant) ? secant : std::fabs(upper) / length;
  }
}

/// The velocity unit of the scan of critical_velocity and of F1, F2, F_h, for a particle mass
/// m: law.natural_velocity(m), else the paper's unit of a shipped law (SI 9), else
/// L sqrt(k(L)/m) with L = natural_length(law) and k = stiffness_scale(law, L).
template <class Law>
double natural_velocity(const Law& law, double particle_mass) {
  if constexpr (detail::has_natural_velocity<Law>::value) {
    return law.natural_velocity(particle_mass);
  } else if constexpr (detail::paper_velocity_unit<Law>::value) {
    return detail::paper_velocity_unit<Law>::of(law, particle_mass);
  } else {
    const double length = natural_length(law);
    if (!(length > 0)) return 0;
    return length * std::sqrt(stiffness_scale(law, length) / particle_mass);
  }
}

/// Largest overlap of an undamped collision at relative speed v (a length scale: exact when
/// undamped): law.max_overlap(m, v), else the root of ∫_0^δ N_el(x, {}) dx = ½ m_eff v² nearest
/// δ = 1 on the side where the balance is first met (numerically; 0 when none is found).
template <class Law>
double max_overlap(const Law& law, double particle_mass, double impact_velocity) {
  if constexpr (detail::has_max_overlap<Law>::value) {
    return law.max_overlap(particle_mass, impact_velocity);
  } else {
    const typename Law::history_type fresh{};
    const double kinetic = 0.25 * particle_mass * impact_velocity * impact_velocity;
    const auto stored = [&](double d) {
      return cohesive::detail::gauss_legendre(
                 [&](double x) { return elastic_force(law, x, fresh); }, 0.0, d,
                 detail::quadrature_panels) -
             kinetic;
    };
    return cohesive::detail::first_nonnegative_point(stored);
  }
}

/// Whether, without adhesion, the law is an overdamped linear oscillator that never returns to
/// δ = 0: !(law.restitution_without_adhesion(m) > 0), else false (the collision is integrated).
template <class Law>
bool overdamped_without_adhesion(const Law& law, double particle_mass) {
  if constexpr (detail::has_restitution_without_adhesion<Law>::value) {
    return !(law.restitution_without_adhesion(particle_mass) > 0);
  } else {
    (void)law;
    (void)particle_mass;
    return false;
  }
}

/// W(δ, h): the quasi-static work still needed to separate the pair COMPLETELY from overlap δ
/// with history h, i.e. until the law no longer acts: law.separation_work(δ, h), else
/// −∫_{δ_r}^{δ} N_el(x, h) dx with δ_r = release_overlap(law), by quadrature split at δ = 0 and
/// with h as it stands at δ (exact for a stateless law whose force is polynomial of degree ≤ 9
/// on each side of 0; an approximation where the history would change along the way out).
template <class Law>
double separation_work(const Law& law, double overlap, const typename Law::history_type& h) {
  if constexpr (detail::has_separation_work<Law>::value) {
    return law.separation_work(overlap, h);
  } else {
    const double release = release_overlap(law);
    if (!(overlap > release)) return 0;
    const auto n = [&](double x) { return elastic_force(law, x, h); };
    constexpr int panels = detail::quadrature_panels;
    if (release < 0 && overlap > 0) {
      return -(cohesive::detail::gauss_legendre(n, release, 0.0, panels) +
               cohesive::detail::gauss_legendre(n, 0.0, overlap, panels));
    }
    return -cohesive::detail::gauss_legendre(n, release, overlap, panels);
  }
}

}  // namespace collision_law
}  // namespace cohesive
