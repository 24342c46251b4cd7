// Material helpers (material.hpp) and the material-property constructors of the laws, including
// dmt_hertz::from_material against the numbers LAMMPS's
//   pair_style granular
//   pair_coeff * * dmt E eta_n0 nu gamma ... damping viscoelastic
// uses, for the deck of adapters/lammps/checks/collision.in (E = 1e7 Pa, ν = 0.3, γ = 0.05 J/m² per surface, R = 1 mm,
// identical spheres, ρ = 2500 kg/m³). The LAMMPS numbers are computed here by hand from
// LAMMPS's own formulas (src/GRANULAR/pair_granular.cpp, 2022):
//   E_L   = (4/3) mix_stiffnessE(E, E, ν, ν),  mix_stiffnessE = 1/((1−ν_i²)/E_i + (1−ν_j²)/E_j)
//   R_eff = R_i R_j/(R_i + R_j),  a = sqrt(δ R_eff)
//   F_ne  = E_L a δ − 4π γ R_eff                     (DMT: knfac = E_L a; Fne = knfac δ − 4πγR)
//   F_d   = η_0 a m_eff δ̇                            (viscoelastic: damp_normal = a m_eff)
// so that k_n = E_L sqrt(R_eff) ≈ 1.638e5 N/m^{3/2} and N_c = 4πγR_eff ≈ 3.142e-4 N for the deck.
#include <catch2/catch.hpp>
#include <cohesive/dmt_hertz.hpp>
#include <cohesive/dmt_hooke_hysteretic.hpp>
#include <cohesive/jkr_hooke.hpp>
#include <cohesive/material.hpp>

#include <cmath>
#include <limits>

#include "oracles.hpp"
#include "test_helpers.hpp"

using oracle::real;

namespace {
const real pi = 3.141592653589793238462643383279502884L;
}

TEMPLATE_TEST_CASE("material: surface_energy says which convention it was given",
                   "[material]", float, double, long double) {
  using T = TestType;
  using E = cohesive::surface_energy<T>;
  oracle::random_source r(0x4d01);
  for (int i = 0; i < 100; ++i) {
    const T g = static_cast<T>(r.log_uniform(1e-6L, 1e3L));
    // γ per surface; the work of adhesion of two such surfaces is w = 2γ (exact in binary).
    CHECK(E::per_surface(g).gamma() == g);
    CHECK(E::per_surface(g).work_of_adhesion() == T(2) * g);
    CHECK(E::from_work_of_adhesion(T(2) * g).gamma() == g);
    CHECK(E::from_work_of_adhesion(g).gamma() == g / T(2));
    CHECK(E::from_work_of_adhesion(g).work_of_adhesion() == g);
    // The same physical surface through either door gives the same pull-off forces:
    // DMT 4πγR = 2πwR, JKR 3πγR = (3/2)πwR.
    const T radius = static_cast<T>(r.log_uniform(1e-6L, 1));
    const real tol = 4 * oracle::eps<T>();
    const real dmt = 4 * pi * static_cast<real>(g) * static_cast<real>(radius);
    COHESIVE_CHECK_NEAR(cohesive::dmt_pull_off_force(radius, E::per_surface(g)), dmt, tol * dmt);
    COHESIVE_CHECK_NEAR(cohesive::dmt_pull_off_force(radius, E::from_work_of_adhesion(T(2) * g)),
                        dmt, tol * dmt);
    const real jkr = 3 * pi * static_cast<real>(g) * static_cast<real>(radius);
    COHESIVE_CHECK_NEAR(cohesive::jkr_pull_off_force(radius, E::per_surface(g)), jkr, tol * jkr);
    COHESIVE_CHECK_NEAR(cohesive::jkr_pull_off_force(radius, E::from_work_of_adhesion(T(2) * g)),
                        jkr, tol * jkr);
  }
}

TEMPLATE_TEST_CASE("material: effective modulus, radius and mass", "[material]", float, double,
                   long double) {
  using T = TestType;
  oracle::random_source r(0x4d02);
  const real tol = 6 * oracle::eps<T>();
  for (int i = 0; i < 200; ++i) {
    const real e1 = oracle::representable<T>(r.log_uniform(1e3L, 1e12L));
    const real e2 = oracle::representable<T>(r.log_uniform(1e3L, 1e12L));
    const real n1 = oracle::representable<T>(r.uniform(-0.9L, 0.49L));
    const real n2 = oracle::representable<T>(r.uniform(-0.9L, 0.49L));
    // Johnson (1985) Eq. 4.22.
    const real expected = 1 / ((1 - n1 * n1) / e1 + (1 - n2 * n2) / e2);
    const T got = cohesive::effective_modulus(static_cast<T>(e1), static_cast<T>(n1),
                                              static_cast<T>(e2), static_cast<T>(n2));
    INFO("sample " << i);
    COHESIVE_CHECK_NEAR(got, expected, tol * expected);
    CHECK(got == cohesive::effective_modulus(static_cast<T>(e2), static_cast<T>(n2),
                                             static_cast<T>(e1), static_cast<T>(n1)));
    // Identical materials: E/(2(1 − ν²)).
    COHESIVE_CHECK_NEAR(cohesive::effective_modulus(static_cast<T>(e1), static_cast<T>(n1),
                                                    static_cast<T>(e1), static_cast<T>(n1)),
                        e1 / (2 * (1 - n1 * n1)), tol * e1 / (2 * (1 - n1 * n1)));
    const real r1 = oracle::representable<T>(r.log_uniform(1e-6L, 1));
    const real r2 = oracle::representable<T>(r.log_uniform(1e-6L, 1));
    COHESIVE_CHECK_NEAR(cohesive::effective_radius(static_cast<T>(r1), static_cast<T>(r2)),
                        r1 * r2 / (r1 + r2), tol * r1 * r2 / (r1 + r2));
    COHESIVE_CHECK_NEAR(cohesive::effective_radius(static_cast<T>(r1), static_cast<T>(r1)), r1 / 2,
                        tol * r1);
    // A flat wall: R_j = ∞ gives R_i; a fixed wall: m_j = ∞ gives m_i.
    CHECK(cohesive::effective_radius(static_cast<T>(r1), std::numeric_limits<T>::infinity()) ==
          static_cast<T>(r1));
    CHECK(cohesive::effective_radius(std::numeric_limits<T>::infinity(), static_cast<T>(r2)) ==
          static_cast<T>(r2));
    COHESIVE_CHECK_NEAR(cohesive::effective_mass(static_cast<T>(r1), static_cast<T>(r2)),
                        r1 * r2 / (r1 + r2), tol * r1 * r2 / (r1 + r2));
    CHECK(cohesive::effective_mass(static_cast<T>(r1), std::numeric_limits<T>::infinity()) ==
          static_cast<T>(r1));
    // Hertz: N = (4/3) E_eff sqrt(R_eff) δ^{3/2} (Johnson Eq. 4.23).
    COHESIVE_CHECK_NEAR(cohesive::hertz_stiffness(static_cast<T>(e1), static_cast<T>(r1)),
                        4 * e1 * std::sqrt(r1) / 3, tol * 4 * e1 * std::sqrt(r1) / 3);
  }
}

TEMPLATE_TEST_CASE("material: dmt_hertz::from_material reproduces LAMMPS's dmt model with "
                   "viscoelastic damping", "[material][lammps]", float, double, long double) {
  using T = TestType;
  // The deck of adapters/lammps/checks/collision.in: pair_coeff * * dmt 1.0e7 eta_n0 0.3 0.05
  // ... damping viscoelastic, two identical spheres of radius 1 mm and density 2500.
  const real youngs = 1e7L, poisson = 0.3L, gamma = 0.05L, radius = 1e-3L, density = 2500;
  // LAMMPS, by hand.
  const real mix = 1 / ((1 - poisson * poisson) / youngs + (1 - poisson * poisson) / youngs);
  const real e_lammps = 4 * mix / 3;                  // normal_coeffs[0]
  const real r_eff = radius * radius / (radius + radius);
  const real pull_off = 4 * pi * gamma * r_eff;       // 4π coh R_eff
  const real mass = density * 4 * pi * radius * radius * radius / 3;
  const real m_eff = mass * mass / (mass + mass);
  const auto lammps_force = [&](real delta, real rate, real eta) {
    const real a = std::sqrt(delta * r_eff);          // a = sqrt(dR), dR = δ R_eff
    const real fne = e_lammps * a * delta - pull_off; // knfac δ − 4π coh R_eff
    const real damp_normal = a * m_eff;               // viscoelastic
    return fne + eta * damp_normal * rate;            // −η_0 damp_normal vnnr, vnnr = −δ̇
  };
  // The deck's values: k_n = E_L sqrt(R_eff) = 163 814.50… and N_c = 3.14159…e-4, recomputed
  // from the expressions above (no value of the code under test is written down here).
  INFO("LAMMPS k_n " << e_lammps * std::sqrt(r_eff) << ", N_c " << pull_off);
  CHECK(std::fabs(e_lammps * std::sqrt(r_eff) - 163814.504L) < 1e-3L);
  CHECK(std::fabs(pull_off - 3.14159e-4L) < 1e-9L);

  for (const real eta : {0.0L, 0.3L, 50.0L}) {
    const auto energy = cohesive::surface_energy<T>::per_surface(static_cast<T>(gamma));
    const T e_eff = cohesive::effective_modulus(static_cast<T>(youngs), static_cast<T>(poisson),
                                                static_cast<T>(youngs), static_cast<T>(poisson));
    const T reff = cohesive::effective_radius(static_cast<T>(radius), static_cast<T>(radius));
    const cohesive::dmt_hertz<T> law =
        cohesive::dmt_hertz<T>::from_material(e_eff, reff, energy, static_cast<T>(eta));
    INFO("eta_n0 " << eta);
    // Rounding of the inputs in T (ν, E, γ, R are not all representable) and of the chain of
    // material helpers: 16 ε_T relative; for double and long double the LAMMPS formulas in long
    // double are the reference.
    const real tol = 16 * oracle::eps<T>() + 16 * oracle::eps<real>();
    COHESIVE_CHECK_NEAR(law.stiffness(), e_lammps * std::sqrt(r_eff),
                        tol * e_lammps * std::sqrt(r_eff));
    COHESIVE_CHECK_NEAR(law.adhesion(), pull_off, tol * pull_off);
    COHESIVE_CHECK_NEAR(law.damping(), eta * std::sqrt(r_eff), tol * eta * std::sqrt(r_eff));
    // The force along a collision's range of overlaps and rates (δ_eq ≈ 1.5 µm here).
    for (const real delta : {1e-9L, 1e-7L, 1.5e-6L, 1e-5L, 1e-4L}) {
      for (const real rate : {-0.05L, 0.0L, 0.05L}) {
        const real expected = lammps_force(delta, rate, eta);
        const real scale = e_lammps * std::sqrt(delta * r_eff) * delta + pull_off +
                           std::fabs(eta * std::sqrt(delta * r_eff) * m_eff * rate);
        INFO("δ " << delta << ", δ̇ " << rate);
        COHESIVE_CHECK_NEAR(law.force(static_cast<T>(delta), static_cast<T>(rate),
                                      static_cast<T>(m_eff)),
                            expected, (tol + 4 * oracle::eps<T>()) * scale);
      }
    }
    // LAMMPS's equilibrium: F_ne(δ_eq) = 0 ⇔ δ_eq = (4πγR_eff / (E_L sqrt(R_eff)))^{2/3}.
    const real d_eq = std::pow(pull_off / (e_lammps * std::sqrt(r_eff)), 2.0L / 3.0L);
    COHESIVE_CHECK_NEAR(law.equilibrium_overlap(), d_eq, (tol + 8 * oracle::eps<T>()) * d_eq);
  }
}

TEMPLATE_TEST_CASE("material: the Hookean laws' surface-energy constructors", "[material]", float,
                   double, long double) {
  using T = TestType;
  const auto energy = cohesive::surface_energy<T>::per_surface(T(0.05));
  const T r_eff = T(5e-4);
  const real tol = 8 * oracle::eps<T>();
  // Hookean-JKR: N_c from JKR theory, 3πγR_eff (LAMMPS jkr's pull-off, γ per surface).
  const auto jkr = cohesive::jkr_hooke<T>::from_surface_energy(T(1e3), r_eff, energy, T(2));
  const real jkr_nc = 3 * pi * static_cast<real>(T(0.05)) * static_cast<real>(r_eff);
  COHESIVE_CHECK_NEAR(jkr.adhesion(), jkr_nc, tol * jkr_nc);
  CHECK(jkr.stiffness() == T(1e3));
  CHECK(jkr.damping() == T(2));
  // Hysteretic Hookean-DMT: N_c from DMT theory, 4πγR_eff.
  const auto hyst =
      cohesive::dmt_hooke_hysteretic<T>::from_surface_energy(T(1e3), T(2e3), r_eff, energy);
  const real dmt_nc = 4 * pi * static_cast<real>(T(0.05)) * static_cast<real>(r_eff);
  COHESIVE_CHECK_NEAR(hyst.adhesion(), dmt_nc, tol * dmt_nc);
  CHECK(hyst.loading_stiffness() == T(1e3));
  CHECK(hyst.unloading_stiffness() == T(2e3));
  // The same surface given as a work of adhesion gives the same laws.
  const auto from_w = cohesive::surface_energy<T>::from_work_of_adhesion(T(0.1));
  CHECK(cohesive::jkr_hooke<T>::from_surface_energy(T(1e3), r_eff, from_w).adhesion() ==
        jkr.adhesion());
  CHECK(cohesive::dmt_hooke_hysteretic<T>::from_surface_energy(T(1e3), T(2e3), r_eff, from_w)
            .adhesion() == hyst.adhesion());
}
