// adapters/lammps/laws.hpp: the normal laws behind the cohesive/* pair styles, their pair_coeff
// parameters (in the order given) and their mixing (docs/lammps.md).
//
//   cohesive/jkr_hooke              kn Nc gamma_n           Hookean-JKR, jkr_hooke.hpp
//   cohesive/dmt_hertz              E eta_n0 nu gamma       Hertzian-DMT, dmt_hertz.hpp, in the
//                                                           parameters of LAMMPS's `granular dmt
//                                                           ... damping viscoelastic`
//   cohesive/dmt_hooke_hysteretic   kn kn_unload Nc gamma_n hysteretic Hookean-DMT,
//                                                           dmt_hooke_hysteretic.hpp
//   cohesive/jkr                    E eta_n0 nu gamma       full JKR theory, jkr.hpp, in the
//                                                           parameters of LAMMPS's `granular jkr
//                                                           ... damping viscoelastic`
//   cohesive/luding                 k1 k2 kc phi_f gamma_n  Luding's law, luding.hpp
//   cohesive/hertz_sjkr             E eta_n0 nu k_coh       Hertz + overlap-area cohesion, lens
//   cohesive/hertz_sjkr2            E eta_n0 nu k_coh       ... linear area (LIGGGHTS sjkr, sjkr2)
//   cohesive/hooke_reversible_adhesion    kn gamma_n f0 ka  Hooke + reversible_adhesion
//   cohesive/hooke_irreversible_adhesion  kn gamma_n f0 ka  Hooke + irreversible_adhesion
//                                                           (MercuryDPM's adhesive interactions)
//   cohesive/hooke_liquid_bridge    kn gamma_n V gamma_l theta eta_l h_min
//   cohesive/hertz_liquid_bridge    E eta_n0 nu V gamma_l theta eta_l h_min
//                                                           Hooke or Hertz + Willett's liquid
//                                                           bridge, liquid_bridge.hpp
// Aliases kept for one release (all_aliases below): cohesive/dmt = cohesive/dmt_hertz,
// cohesive/hysteretic = cohesive/dmt_hooke_hysteretic. The former cohesive/jkr (Hookean-JKR) is
// cohesive/jkr_hooke; cohesive/jkr rejects its parameter list with an error saying so.
//
// Hooke below is jkr_hooke with N_c = 0 (k_n δ + m_eff γ_n δ̇), Hertz is dmt_hertz with γ = 0
// (k_n = (4/3) E_eff sqrt(R_eff), γ_n = η_n0 sqrt(R_eff)): both exact (adhesive.hpp).
//
// Mixing (types I != J not given by pair_coeff), each trait's comment says which rule:
// mixing.hpp's rules where they exist (the modulus, exact: E_eff,IJ = 1/((1 − ν_I²)/E_I +
// (1 − ν_J²)/E_J), Johnson Eq. 4.22, which is the harmonic mean of the self pairs'
// E_eff = E/(2(1 − ν²)); the surface energy γ_IJ = sqrt(γ_I γ_J), surface_energy_of_pair),
// geometric means otherwise, as pair granular's mix_geom.
//
// Each law offers `material` (what a type pair's coefficients make, validated once by
// `make_material`, errors naming the field) and `at_radius(material, R_eff)`, the normal law of
// one contact (noexcept, unchecked): where the law depends on R_eff (the Hertzian, JKR, Luding,
// sjkr and liquid-bridge laws) it follows each pair's own R_eff (pair_law.hpp), so one atom type
// may hold a whole size distribution; the Hookean laws and the constant pulls do not depend on it.
#pragma once

#include <array>
#include <cmath>
#include <tuple>
#include <type_traits>

#include "cohesive/adhesion_parts.hpp"
#include "cohesive/adhesive.hpp"
#include "cohesive/contact.hpp"
#include "cohesive/dmt_hertz.hpp"
#include "cohesive/dmt_hooke_hysteretic.hpp"
#include "cohesive/errors.hpp"
#include "cohesive/jkr.hpp"
#include "cohesive/jkr_hooke.hpp"
#include "cohesive/liquid_bridge.hpp"
#include "cohesive/luding.hpp"
#include "cohesive/material.hpp"
#include "cohesive/mixing.hpp"
#include "cohesive/pair_law.hpp"
#include "cohesive/pairs.hpp"
#include "cohesive/rolling.hpp"
#include "cohesive/tangential.hpp"
#include "cohesive/twisting.hpp"

namespace cohesive_lammps {

/// sqrt(a b), mixing.hpp's geometric_mean (LAMMPS's mix_geom), for a, b ≥ 0 and finite; the
/// arithmetic mean for the entries a law leaves free and does not use (ν, whose mixed value is
/// informative only; h_min without lubrication, where a mixed viscosity sqrt(0 η) is 0), so that
/// mixing never throws (init_one validates the mixed pair as it validates a pair_coeff line).
inline double mix_geom(double a, double b) {
  if (std::isfinite(a) && std::isfinite(b) && a >= 0.0 && b >= 0.0)
    return cohesive::mixing::geometric_mean(a, b);
  return 0.5 * (a + b);
}

template <std::size_t N>
std::array<double, N> geometric_means(const std::array<double, N>& a, const std::array<double, N>& b) {
  std::array<double, N> c{};
  for (std::size_t k = 0; k < N; ++k) c[k] = mix_geom(a[k], b[k]);
  return c;
}

/// The mixing of the material parameters {E_eff, η_n0, ν, ...} of the Hertzian laws: E_eff by
/// the exact rule (the harmonic mean of the self pairs' E_eff, mixing.hpp's effective_modulus),
/// ν as the arithmetic mean (informative only: the modulus already holds it), the rest by
/// geometric means (η_n0 as LAMMPS's mix_geom; a surface energy as surface_energy_of_pair).
template <std::size_t N>
std::array<double, N> mix_elastic(const std::array<double, N>& a, const std::array<double, N>& b) {
  static_assert(N >= 3, "{E_eff, eta_n0, nu, ...}");
  std::array<double, N> c = geometric_means(a, b);
  c[0] = cohesive::mixing::harmonic_mean(a[0], b[0]);
  c[2] = 0.5 * (a[2] + b[2]);  // informative only (ν may be negative)
  return c;
}

/// {E, η_n0, ν, ...} as given -> {E_eff = E/(2(1 − ν²)), η_n0, ν, ...}: the first entry is then
/// the self pair's effective modulus (validated by effective_modulus, naming youngs or poisson).
template <std::size_t N>
std::array<double, N> with_effective_modulus(std::array<double, N> c) {
  c[0] = cohesive::effective_modulus(c[0], c[2], c[0], c[2]);  // Johnson Eq. 4.22 for I = J
  return c;
}

/// The Hertzian repulsive part of a composition, from {E_eff, η_n0}: dmt_hertz with γ = 0,
/// k_n = (4/3) E_eff sqrt(R_eff) (Johnson, Contact Mechanics 1985, Eq. 4.23),
/// γ_n = η_n0 sqrt(R_eff) (LAMMPS's `damping viscoelastic`; dmt_hertz::at_radius), validated.
inline cohesive::dmt_hertz<double>::material hertz_material(double effective_modulus, double eta) {
  const cohesive::dmt_hertz<double>::material m{
      effective_modulus, cohesive::surface_energy<double>::per_surface(0.0), eta};
  (void)cohesive::pair_law<cohesive::dmt_hertz<double>>(m);
  return m;
}

/// The Hookean repulsive part of a composition: k_n δ + m_eff γ_n δ̇ (the linear spring-dashpot
/// of Cundall & Strack, Géotechnique 29 (1979) 47; jkr_hooke with N_c = 0).
inline cohesive::jkr_hooke<double> hooke(double stiffness, double damping) {
  return cohesive::jkr_hooke<double>(stiffness, 0.0, damping);
}

/// What the traits of a law with material constants (pair_law.hpp: Normal::material,
/// Normal::at_radius) share: the material validated once, and each contact's law from its R*.
template <class Normal>
struct material_law {
  using normal_type = Normal;
  using material = typename Normal::material;
  /// m, validated (throws cohesive::invalid_parameter naming the field).
  static material checked(const material& m) {
    (void)cohesive::pair_law<Normal>(m);
    return m;
  }
  static Normal at_radius(const material& m, double effective_radius) noexcept {
    return Normal::at_radius(m, effective_radius);
  }
};

/// What the traits of a law that does not depend on the pair's radii share (the Hookean laws):
/// the validated law is its own material, one law for a whole size distribution.
template <class Normal>
struct radius_free_law {
  using normal_type = Normal;
  using material = Normal;
  static constexpr bool same_at_every_radius = true;
  static constexpr const char* damping = "mass_velocity";  ///< m_eff γ_n δ̇
  static Normal at_radius(const material& m, double /*effective_radius*/) noexcept { return m; }
};

// ---- the laws of Mandal, Nicolas & Pouliquen (PNAS 2020) ------------------------------------

/// cohesive/jkr_hooke: N = k_n δ − sqrt(4 N_c k_n δ) + m_eff γ_n δ̇ (main text of Mandal et al.
/// 2020). Mixing: geometric means of k_n, N_c, γ_n.
struct jkr_hooke_law : radius_free_law<cohesive::jkr_hooke<double>> {
  static constexpr const char* name = "cohesive/jkr_hooke";
  static constexpr const char* usage = "kn Nc gamma_n";
  static constexpr int normal_count = 3;
  static std::array<double, 3> normalise(const std::array<double, 3>& c) { return c; }
  static std::array<double, 3> mix(const std::array<double, 3>& a, const std::array<double, 3>& b) {
    return geometric_means(a, b);
  }
  static material make_material(const std::array<double, 3>& c) {
    return normal_type(c[0], c[1], c[2]);
  }
};

/// cohesive/dmt_hertz: N = k_n δ^{3/2} − N_c + m_eff γ_n sqrt(δ) δ̇ (SI Eq. 1) with LAMMPS dmt's
/// k_n = (4/3) E_eff sqrt(R_eff), N_c = 4πγR_eff (γ per surface), γ_n = η_n0 sqrt(R_eff)
/// (dmt_hertz::at_radius). The stored coefficients are {E_eff of the self pair, η_n0, ν, γ}.
/// Mixing: mix_elastic (E_eff exact, η_n0 and γ geometric).
struct dmt_hertz_law : material_law<cohesive::dmt_hertz<double>> {
  static constexpr const char* name = "cohesive/dmt_hertz";
  static constexpr const char* damping = "viscoelastic";
  static constexpr const char* usage = "E eta_n0 nu gamma";
  static constexpr int normal_count = 4;
  static std::array<double, 4> normalise(const std::array<double, 4>& c) {
    return with_effective_modulus(c);
  }
  static std::array<double, 4> mix(const std::array<double, 4>& a, const std::array<double, 4>& b) {
    return mix_elastic(a, b);
  }
  /// {E_eff, γ per surface, η_n0}, validated.
  static material make_material(const std::array<double, 4>& c) {
    return checked({c[0], cohesive::surface_energy<double>::per_surface(c[3]), c[1]});
  }
};

/// cohesive/dmt_hooke_hysteretic: N_el = clamp(k'_n (δ − δ_0), k_n δ − N_c, k_n δ) + m_eff γ_n δ̇
/// (SI 2). Mixing: geometric means of k_n, k'_n, N_c, γ_n (k'_n > k_n is kept).
struct dmt_hooke_hysteretic_law : radius_free_law<cohesive::dmt_hooke_hysteretic<double>> {
  static constexpr const char* name = "cohesive/dmt_hooke_hysteretic";
  static constexpr const char* usage = "kn kn_unload Nc gamma_n";
  static constexpr int normal_count = 4;
  static std::array<double, 4> normalise(const std::array<double, 4>& c) { return c; }
  static std::array<double, 4> mix(const std::array<double, 4>& a, const std::array<double, 4>& b) {
    return geometric_means(a, b);
  }
  static material make_material(const std::array<double, 4>& c) {
    return normal_type(c[0], c[1], c[2], c[3]);
  }
};

// ---- the cohesion laws of the other DEM codes -----------------------------------------------

/// cohesive/jkr: the full JKR theory (jkr.hpp), N_el(a) = 4E*a³/(3R*) − 4 sqrt(πγE*a³) with
/// δ(a) = a²/R* − 2 sqrt(πγa/E*) (Johnson, Kendall & Roberts 1971, Eq. 3, γ per surface), the
/// dashpot η_n0 m_eff a δ̇, held down to δ = −δ_c: LAMMPS's `granular jkr E eta_n0 nu gamma`
/// with `damping viscoelastic`, in its order (jkr_detachment::force_minimum, LAMMPS's break).
/// The stored coefficients are {E_eff of the self pair, η_n0, ν, γ}. Mixing: mix_elastic
/// (E_eff exact, η_n0 and γ geometric), as LAMMPS's mix_stiffnessE and mix_geom.
struct jkr_law : material_law<cohesive::jkr<double>> {
  static constexpr const char* name = "cohesive/jkr";
  static constexpr const char* damping = "viscoelastic";
  static constexpr const char* usage = "E eta_n0 nu gamma";
  static constexpr int normal_count = 4;
  /// The former cohesive/jkr (the Hookean-JKR law, now cohesive/jkr_hooke) took this many
  /// numbers before `tangential`: such a pair_coeff stops with `retired_message`.
  static constexpr int retired_normal_count = 3;
  static constexpr const char* retired_message =
      "pair cohesive/jkr is now the full JKR theory (jkr.hpp; pair_coeff I J E eta_n0 nu gamma "
      "tangential ..., the parameters of pair granular's jkr): the Hookean-JKR law with "
      "pair_coeff I J kn Nc gamma_n is pair_style cohesive/jkr_hooke";
  static std::array<double, 4> normalise(const std::array<double, 4>& c) {
    return with_effective_modulus(c);
  }
  static std::array<double, 4> mix(const std::array<double, 4>& a, const std::array<double, 4>& b) {
    return mix_elastic(a, b);
  }
  /// {E_eff, γ per surface, η_n0, force_minimum}, validated (check_material: γ > 0 here).
  static material make_material(const std::array<double, 4>& c) {
    return checked({c[0], cohesive::surface_energy<double>::per_surface(c[3]), c[1],
                    cohesive::jkr_detachment::force_minimum});
  }
};

/// cohesive/luding: Luding's elasto-plastic adhesive law (luding.hpp; Luding, Granular Matter
/// 10 (2008) 235, Eq. 2–3): loading k_1 δ, unloading k_2(δ_max)(δ − δ_0), adhesive −k_c δ,
/// plastic limit δ* = k̂_2/(k̂_2 − k_1) φ_f 2R* with the pair's own R*; dashpot m_eff γ_n δ̇;
/// the `exact` update of δ_max on the adhesive line (the library's default). k2 is the
/// stiffness k̂_2 (LIGGGHTS's UnloadingStiffness is the ratio k̂_2/k_1). Mixing: geometric means
/// of k_1, k̂_2, k_c, φ_f, γ_n (k̂_2 > k_1 is kept); MercuryDPM's default would be harmonic.
struct luding_law : material_law<cohesive::luding<double>> {
  static constexpr const char* name = "cohesive/luding";
  static constexpr const char* damping = "mass_velocity";
  static constexpr const char* usage = "k1 k2 kc phi_f gamma_n";
  static constexpr int normal_count = 5;
  static std::array<double, 5> normalise(const std::array<double, 5>& c) { return c; }
  static std::array<double, 5> mix(const std::array<double, 5>& a, const std::array<double, 5>& b) {
    return geometric_means(a, b);
  }
  static material make_material(const std::array<double, 5>& c) {
    return checked({c[0], c[1], c[2], c[3], c[4], cohesive::luding_update::exact});
  }
};

/// sjkr_cohesion (adhesion_parts.hpp) with the pull-off of the sum given instead of searched
/// for: with_adhesion searches the largest tension of a Hertz + sjkr sum at construction (a
/// scan of 481 points), which a contact's law, built at every step from its own R*, cannot
/// afford. Hiding overlap_limit() turns the search off; adhesion() returns the pull-off that
/// hertz_sjkr_law found once, at a unit R*, scaled to this R*. With the separation work (the
/// integral of the area) that pair_cohesive's energy needs.
class sjkr_part : public cohesive::sjkr_cohesion<double> {
  using base = cohesive::sjkr_cohesion<double>;

 public:
  sjkr_part(const base::params& p, double pull_off) noexcept
      : base(p, cohesive::detail::unchecked_t{}), pull_off_(pull_off) {}
  /// The largest tension of the Hertz + sjkr sum at this R* (the Coulomb limit's N_c).
  double adhesion() const noexcept { return pull_off_; }
  /// k_coh ∫_0^δ A(s) ds. Lens: (π/4) δ² [(2S + r)/3 − D²/r], S = R_i + R_j, D = R_i − R_j,
  /// r = S − δ (the lens a² of adhesion_parts.hpp, LIGGGHTS `sjkr`, integrated in closed form),
  /// constant beyond δ = 2 min R where the area is 0; linear: 2πR* δ² (A = 4πR*δ, LIGGGHTS
  /// `sjkr2`).
  double separation_work(double overlap, const cohesive::stateless_history& = {}) const noexcept {
    if (!(overlap > 0.0)) return 0.0;
    const base::params& p = parameters();
    const double pi = cohesive::detail::pi<double>();
    if (p.area == cohesive::sjkr_area::linear)
      return p.cohesion_energy_density * 2.0 * pi * effective_radius() * overlap * overlap;
    const double d = std::fmin(overlap, base::overlap_limit());
    const double s = p.radius_i + p.radius_j, diff = p.radius_i - p.radius_j, r = s - d;
    const double unequal = diff == 0.0 ? 0.0 : diff * diff / r;  // (r = 0 only for D = 0)
    return p.cohesion_energy_density * pi / 4.0 * d * d * ((2.0 * s + r) / 3.0 - unequal);
  }

 private:
  using base::overlap_limit;  // no search in with_adhesion's constructor
  double pull_off_;
};
static_assert(!cohesive::detail::has_overlap_limit<sjkr_part>::value,
              "with_adhesion must not search the pull-off of a contact's law");

/// cohesive/hertz_sjkr (lens) and cohesive/hertz_sjkr2 (linear area): Hertz + the overlap-area
/// cohesion −k_coh A(δ) of LIGGGHTS's `cohesion sjkr` and `sjkr2` (adhesion_parts.hpp), with
/// k_coh the cohesion energy density [energy/volume]. The lens needs both radii, which
/// pair_cohesive's per-contact law does not receive (only R*): it is the lens of two equal
/// spheres of radius 2R* (R_i = R_j = 2R*, exact for equal spheres; for unequal ones it differs
/// from LIGGGHTS's lens at second order in δ, docs/lammps.md), `at_radii` builds the exact one.
/// The pull-off N_c of the sum scales as R*² (every length of the sum scales with R*: N(R* x) =
/// R*² N_1(x)), so it is found once, at R* = 1, by with_adhesion's search. Mixing: mix_elastic
/// (E_eff exact, η_n0 and k_coh geometric).
template <cohesive::sjkr_area Area>
struct hertz_sjkr_law_of {
  using normal_type = cohesive::with_adhesion<cohesive::dmt_hertz<double>, sjkr_part>;
  static constexpr const char* name =
      Area == cohesive::sjkr_area::lens ? "cohesive/hertz_sjkr" : "cohesive/hertz_sjkr2";
  static constexpr const char* damping = "viscoelastic";
  static constexpr const char* usage = "E eta_n0 nu k_coh";
  static constexpr int normal_count = 4;
  struct material {
    cohesive::dmt_hertz<double>::material hertz;
    double cohesion;         // k_coh
    double unit_pull_off;    // N_c of the sum at R* = 1
  };
  static std::array<double, 4> normalise(const std::array<double, 4>& c) {
    return with_effective_modulus(c);
  }
  static std::array<double, 4> mix(const std::array<double, 4>& a, const std::array<double, 4>& b) {
    return mix_elastic(a, b);
  }
  static material make_material(const std::array<double, 4>& c) {
    const cohesive::dmt_hertz<double>::material hertz = hertz_material(c[0], c[1]);
    const cohesive::sjkr_cohesion<double> unit({c[3], 2.0, 2.0, Area});  // validates k_coh
    const cohesive::with_adhesion<cohesive::dmt_hertz<double>, cohesive::sjkr_cohesion<double>>
        sum(cohesive::dmt_hertz<double>::at_radius(hertz, 1.0), unit);
    return {hertz, c[3], sum.adhesion()};
  }
  static normal_type at_radius(const material& m, double effective_radius) noexcept {
    const double r = 2.0 * effective_radius;
    return make(m, effective_radius, r, r);
  }
  /// The law of two spheres of radii R_i, R_j: the exact lens (its N_c is the equal-sphere one
  /// at the same R*, which differs at second order).
  static normal_type at_radii(const material& m, double radius_i, double radius_j) noexcept {
    return make(m, cohesive::effective_radius(radius_i, radius_j), radius_i, radius_j);
  }

 private:
  static normal_type make(const material& m, double effective_radius, double radius_i,
                          double radius_j) noexcept {
    return normal_type(cohesive::dmt_hertz<double>::at_radius(m.hertz, effective_radius),
                       sjkr_part({m.cohesion, radius_i, radius_j, Area},
                                 m.unit_pull_off * effective_radius * effective_radius));
  }
};
using hertz_sjkr_law = hertz_sjkr_law_of<cohesive::sjkr_area::lens>;
using hertz_sjkr2_law = hertz_sjkr_law_of<cohesive::sjkr_area::linear>;

/// cohesive/hooke_reversible_adhesion and cohesive/hooke_irreversible_adhesion: Hooke + the
/// constant pull f_0 with a linear tail −k_a(δ + f_0/k_a) beyond contact (adhesion_parts.hpp;
/// MercuryDPM's ReversibleAdhesiveInteraction, acting on approach too, and
/// IrreversibleAdhesiveInteraction, held on the tail only after touching). γ_n is a rate (force
/// m_eff γ_n δ̇; MercuryDPM's dissipation is a force per velocity, m_eff γ_n). Mixing: geometric
/// means of k_n, γ_n, f_0, k_a.
template <class Adhesion>
struct hooke_adhesion_law_of
    : radius_free_law<cohesive::with_adhesion<cohesive::jkr_hooke<double>, Adhesion>> {
  using typename radius_free_law<
      cohesive::with_adhesion<cohesive::jkr_hooke<double>, Adhesion>>::normal_type;
  using typename radius_free_law<
      cohesive::with_adhesion<cohesive::jkr_hooke<double>, Adhesion>>::material;
  static constexpr const char* name =
      std::is_same<Adhesion, cohesive::reversible_adhesion<double>>::value
          ? "cohesive/hooke_reversible_adhesion"
          : "cohesive/hooke_irreversible_adhesion";
  static constexpr const char* usage = "kn gamma_n f0 ka";
  static constexpr int normal_count = 4;
  static std::array<double, 4> normalise(const std::array<double, 4>& c) { return c; }
  static std::array<double, 4> mix(const std::array<double, 4>& a, const std::array<double, 4>& b) {
    return geometric_means(a, b);
  }
  static material make_material(const std::array<double, 4>& c) {
    return normal_type(hooke(c[0], c[1]), Adhesion(c[2], c[3]));
  }
};
using hooke_reversible_adhesion_law = hooke_adhesion_law_of<cohesive::reversible_adhesion<double>>;
using hooke_irreversible_adhesion_law =
    hooke_adhesion_law_of<cohesive::irreversible_adhesion<double>>;

/// The liquid bridge's parameters {V, γ_l, θ [rad], η_l, h_min} and the bridge of a pair of
/// effective radius R*: Willett's capillary force with R = 2R* (the Derjaguin radius, Willett et
/// al., Langmuir 16 (2000) 9396; liquid_bridge::from_radii) and the lubrication
/// 6πη_l R*² δ̇/max(s, h_min) (Reynolds' squeeze film; Nase et al., Powder Technol. 116 (2001)
/// 214).
struct bridge_material {
  double volume, surface_tension, contact_angle, viscosity, minimum_gap;

  /// Validated (naming the field) at R = 10 V^{1/3}, where the bridge is pendular: every other
  /// rule of liquid_bridge::check does not depend on R. The pendular limit, the half-filling
  /// angle (2V/(πR³))^{1/4} < π/2 at R = 2R* (liquid_bridge.hpp, "Validity"), i.e.
  /// V < 9.6 (2R*)³, is the user's to keep (docs/lammps.md); Willett's force stays finite beyond.
  static bridge_material make(double volume, double surface_tension, double contact_angle,
                              double viscosity, double minimum_gap) {
    const bridge_material b{volume, surface_tension, contact_angle, viscosity, minimum_gap};
    const double r = 10.0 * std::cbrt(std::fabs(volume));
    (void)cohesive::liquid_bridge<double>(b.at(r > 0.0 && std::isfinite(r) ? r / 2.0 : 1.0));
    return b;
  }
  cohesive::liquid_bridge<double>::params at(double effective_radius) const noexcept {
    return {volume,    surface_tension,  contact_angle, 2.0 * effective_radius,
            cohesive::capillary_model::willett, viscosity, effective_radius, minimum_gap};
  }
};

/// cohesive/hooke_liquid_bridge: Hooke + the liquid bridge (liquid_bridge.hpp; MercuryDPM's
/// LiquidBridgeWilletInteraction on a linear spring-dashpot): F = F_0/(1 + 2.1 S⁺ + 10 S⁺²),
/// F_0 = 2πRγ_l cos θ, S⁺ = (s/2) sqrt(R/V) (Willett et al., Langmuir 16 (2000) 9396, Eq.
/// 12–13), R = 2R*, formed at touch and held to s_c = (1 + θ/2) V^{1/3} (Lian et al. 1993); in
/// contact F_0. Mixing: geometric means of every coefficient.
struct hooke_liquid_bridge_law {
  using normal_type =
      cohesive::with_adhesion<cohesive::jkr_hooke<double>, cohesive::liquid_bridge<double>>;
  static constexpr const char* name = "cohesive/hooke_liquid_bridge";
  static constexpr const char* damping = "mass_velocity";
  static constexpr const char* usage = "kn gamma_n V gamma_l theta eta_l h_min";
  static constexpr int normal_count = 7;
  struct material {
    cohesive::jkr_hooke<double> spring;
    bridge_material bridge;
  };
  static std::array<double, 7> normalise(const std::array<double, 7>& c) { return c; }
  static std::array<double, 7> mix(const std::array<double, 7>& a, const std::array<double, 7>& b) {
    return geometric_means(a, b);
  }
  static material make_material(const std::array<double, 7>& c) {
    return {hooke(c[0], c[1]), bridge_material::make(c[2], c[3], c[4], c[5], c[6])};
  }
  static normal_type at_radius(const material& m, double effective_radius) noexcept {
    return normal_type(m.spring, cohesive::liquid_bridge<double>(m.bridge.at(effective_radius),
                                                                 cohesive::detail::unchecked_t{}));
  }
};

/// cohesive/hertz_liquid_bridge: Hertz (E, η_n0, ν as cohesive/dmt_hertz, γ = 0) + the liquid
/// bridge of cohesive/hooke_liquid_bridge. Mixing: mix_elastic (E_eff exact, the rest
/// geometric, ν arithmetic).
struct hertz_liquid_bridge_law {
  using normal_type =
      cohesive::with_adhesion<cohesive::dmt_hertz<double>, cohesive::liquid_bridge<double>>;
  static constexpr const char* name = "cohesive/hertz_liquid_bridge";
  static constexpr const char* damping = "viscoelastic";
  static constexpr const char* usage = "E eta_n0 nu V gamma_l theta eta_l h_min";
  static constexpr int normal_count = 8;
  struct material {
    cohesive::dmt_hertz<double>::material hertz;
    bridge_material bridge;
  };
  static std::array<double, 8> normalise(const std::array<double, 8>& c) {
    return with_effective_modulus(c);
  }
  static std::array<double, 8> mix(const std::array<double, 8>& a, const std::array<double, 8>& b) {
    return mix_elastic(a, b);
  }
  static material make_material(const std::array<double, 8>& c) {
    return {hertz_material(c[0], c[1]), bridge_material::make(c[3], c[4], c[5], c[6], c[7])};
  }
  static normal_type at_radius(const material& m, double effective_radius) noexcept {
    return normal_type(cohesive::dmt_hertz<double>::at_radius(m.hertz, effective_radius),
                       cohesive::liquid_bridge<double>(m.bridge.at(effective_radius),
                                                       cohesive::detail::unchecked_t{}));
  }
};

/// The contact of a style of Law (the pair styles and fix cohesive/wall): its normal law, the
/// Cundall–Strack tangential spring and, where pair_coeff names them, the rolling and twisting
/// parts (rolling.hpp, twisting.hpp; cohesive::no_part otherwise), whose history a LAMMPS fix
/// stores as doubles.
template <class Law, class Rolling = cohesive::no_part, class Twisting = cohesive::no_part>
struct contact_of {
  using normal_type = typename Law::normal_type;
  using tangential_type = cohesive::cundall_strack<double, 3>;
  using rolling_type = Rolling;
  using twisting_type = Twisting;
  using contact_type = cohesive::contact<normal_type, tangential_type, Rolling, Twisting>;
  using history_type = typename contact_type::history_type;
  static constexpr int history_width = static_cast<int>(sizeof(history_type) / sizeof(double));
  static_assert(sizeof(history_type) == static_cast<std::size_t>(history_width) * sizeof(double),
                "the history must be a whole number of doubles");
  static_assert(std::is_trivially_copyable<history_type>::value, "history is copied as bytes");
};

/// The rolling and twisting models of pair_coeff's `rolling` and `twisting` keywords, as
/// pair_style granular names them: `rolling sds k_r gamma_r mu_r`, `twisting sds k_tw gamma_tw
/// mu_tw`, `twisting marshall` (from the tangential coefficients).
enum class rolling_model : int { none = 0, sds = 1 };
enum class twisting_model : int { none = 0, sds = 1, marshall = 2 };

/// The library's part of each model.
template <rolling_model M>
using rolling_part = std::conditional_t<M == rolling_model::sds, cohesive::rolling_sds<double, 3>,
                                        cohesive::no_part>;
template <twisting_model M>
using twisting_part = std::conditional_t<
    M == twisting_model::sds, cohesive::twisting_sds<double>,
    std::conditional_t<M == twisting_model::marshall, cohesive::twisting_marshall<double>,
                       cohesive::no_part>>;

/// The damping model of Law in pair_style granular's words (`damping` keyword): each law's
/// dashpot is one of its own parameters, `mass_velocity` (m_eff γ_n δ̇) or `viscoelastic`
/// (η_n0 m_eff a δ̇, a the contact radius); Law::damping names it.
template <class Law>
constexpr const char* damping_model = Law::damping;

/// Whether Law's normal law is the same at every radius (Law::same_at_every_radius).
template <class Law, class = void>
struct same_at_every_radius : std::false_type {};
template <class Law>
struct same_at_every_radius<Law, std::enable_if_t<Law::same_at_every_radius>> : std::true_type {};

template <class Law, class = void>
struct has_at_radii : std::false_type {};
template <class Law>
struct has_at_radii<Law, std::void_t<decltype(Law::at_radii(
                             std::declval<const typename Law::material&>(), 1.0, 1.0))>>
    : std::true_type {};

/// The normal law of a contact between spheres of radii R_i and R_j of effective radius R*:
/// Law::at_radii where the law needs both radii (the sjkr lens), Law::at_radius otherwise.
template <class Law>
typename Law::normal_type law_between(const typename Law::material& m, double radius_i,
                                      double radius_j, double effective_radius) noexcept {
  if constexpr (has_at_radii<Law>::value) {
    (void)effective_radius;
    return Law::at_radii(m, radius_i, radius_j);
  } else {
    (void)radius_i;
    (void)radius_j;
    return Law::at_radius(m, effective_radius);
  }
}

/// Whether the batch kernels build Law's normal law in lanes from each contact's R*
/// (Normal::law_at_radius, pairs.hpp's per_radius_contact): a size distribution then runs in
/// lanes. Not for a law that needs both radii (at_radii).
template <class Law, class = void>
struct takes_per_radius : std::false_type {};
template <class Law>
struct takes_per_radius<Law, std::enable_if_t<cohesive::detail::has_lane_law_at_radius<
                                 typename Law::normal_type>::value>>
    : std::bool_constant<!has_at_radii<Law>::value &&
                         std::is_same<typename Law::material,
                                      typename Law::normal_type::material>::value> {};
template <class Law>
constexpr bool per_radius_lanes = takes_per_radius<Law>::value;

/// Every law above, in the order the styles are registered (register_styles.cpp); the pair
/// styles and fix cohesive/wall are made for each. `name` is each law's one canonical name.
using all_laws =
    std::tuple<jkr_hooke_law, dmt_hertz_law, dmt_hooke_hysteretic_law, jkr_law, luding_law,
               hertz_sjkr_law, hertz_sjkr2_law, hooke_reversible_adhesion_law,
               hooke_irreversible_adhesion_law, hooke_liquid_bridge_law, hertz_liquid_bridge_law>;

/// The former style names kept for one release: the same law (and parameters) under `name`;
/// the pair style warns at pair_style that the name is deprecated in favour of `law::name`.
struct dmt_alias {
  using law = dmt_hertz_law;
  static constexpr const char* name = "cohesive/dmt";
};
struct hysteretic_alias {
  using law = dmt_hooke_hysteretic_law;
  static constexpr const char* name = "cohesive/hysteretic";
};
using all_aliases = std::tuple<dmt_alias, hysteretic_alias>;

}  // namespace cohesive_lammps
