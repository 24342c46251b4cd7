// Unit tests of cohesive::mixing (docs/models.md, "Mixing rules for unlike
// particles"): each helper against the formula written out here in long double (Hertz's E*,
// Mindlin's G*, R*, m_eff, Dupré–Berthelot w_ij) and against the expressions of LAMMPS's
// `pair_style granular` (mix_stiffnessE, mix_stiffnessG, mix_stiffnessE_wall, mix_geom) and
// MercuryDPM's BaseSpecies::average, written out as those codes compute them; the identities of
// like particles, symmetry, the wall limit, ordering of the means, extreme magnitudes in float,
// and validation naming the argument.
//
// Tolerances: each helper is a handful of roundings in T (a quotient per term, a sum, a
// quotient): 8 ε_T relative against the long double formula.
#include <catch2/catch.hpp>
#include <cohesive/material.hpp>
#include <cohesive/mixing.hpp>

#include <cmath>
#include <limits>
#include <random>
#include <string>

namespace mx = cohesive::mixing;

namespace {

using real = long double;

template <class T>
real rel(T got, real want) {
  return std::fabs(static_cast<real>(got) - want) / std::fabs(want);
}

template <class T>
real eps() {
  return static_cast<real>(std::numeric_limits<T>::epsilon());
}

struct material_draw {
  real e, nu, r, m, g;
};

template <class T>
material_draw draw(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const auto log_uniform = [&](double lo, double hi) {
    return static_cast<real>(static_cast<T>(std::exp(std::log(lo) + (std::log(hi) - std::log(lo)) * u(rng))));
  };
  material_draw d;
  d.e = log_uniform(1e3, 1e12);      // soft gels to diamond, Pa
  d.nu = static_cast<real>(static_cast<T>(-0.99 + 1.49 * u(rng)));  // (−0.99, 0.5]
  if (d.nu > 0.5L) d.nu = 0.5L;
  d.r = log_uniform(1e-7, 1e0);
  d.m = log_uniform(1e-18, 1e3);
  d.g = log_uniform(1e-4, 1e1);      // J/m², one surface
  return d;
}

// LAMMPS src/GRANULAR/gran_sub_mod.cpp, as written there (double).
double lammps_mix_stiffnessE(double E1, double E2, double poiss1, double poiss2) {
  double factor1 = (1 - poiss1 * poiss1) / E1;
  double factor2 = (1 - poiss2 * poiss2) / E2;
  return 1 / (factor1 + factor2);
}
double lammps_mix_stiffnessG(double E1, double E2, double poiss1, double poiss2) {
  double factor1 = 2 * (2 - poiss1) * (1 + poiss1) / E1;
  double factor2 = 2 * (2 - poiss2) * (1 + poiss2) / E2;
  return 1 / (factor1 + factor2);
}
double lammps_mix_stiffnessE_wall(double E, double poiss) { return E / (2 * (1 - poiss * poiss)); }
double lammps_mix_stiffnessG_wall(double E, double poiss) { return E / (4.0 * (2 - poiss) * (1 + poiss)); }
double lammps_mix_geom(double a, double b) { return std::sqrt(a * b); }
// MercuryDPM Kernel/Species/BaseSpecies.cc, average().
double mercury_average(double a, double b) { return (a == 0 || b == 0) ? 0.0 : (2. / (1.0 / a + 1.0 / b)); }

}  // namespace

TEMPLATE_TEST_CASE("mixing: E*, G*, R*, m_eff against the formulas in long double", "[mixing]",
                   float, double) {
  using T = TestType;
  std::mt19937_64 rng(20261001);
  real worst = 0;
  for (int i = 0; i < 2000; ++i) {
    const material_draw a = draw<T>(rng), b = draw<T>(rng);
    const T ei = T(a.e), ni = T(a.nu), ej = T(b.e), nj = T(b.nu);
    const real e_star = 1 / ((1 - a.nu * a.nu) / a.e + (1 - b.nu * b.nu) / b.e);
    const real gi = a.e / (2 * (1 + a.nu)), gj = b.e / (2 * (1 + b.nu));
    const real g_star = 1 / ((2 - a.nu) / gi + (2 - b.nu) / gj);
    const real r_star = a.r * b.r / (a.r + b.r), m_star = a.m * b.m / (a.m + b.m);
    const real errs[] = {
        rel(mx::effective_modulus(ei, ni, ej, nj), e_star),
        rel(mx::effective_shear_modulus_from_youngs(ei, ni, ej, nj), g_star),
        rel(mx::effective_shear_modulus(mx::shear_modulus(ei, ni), ni, mx::shear_modulus(ej, nj), nj),
            g_star),
        rel(mx::shear_modulus(ei, ni), gi),
        rel(mx::effective_radius(T(a.r), T(b.r)), r_star),
        rel(mx::effective_mass(T(a.m), T(b.m)), m_star)};
    for (real e : errs) worst = std::max(worst, e);
  }
  INFO("worst relative error " << static_cast<double>(worst / eps<T>()) << " eps");
  CHECK(worst <= 8 * eps<T>());
}

TEST_CASE("mixing: reproduces LAMMPS's mix_stiffnessE, mix_stiffnessG, mix_geom and MercuryDPM's average",
          "[mixing]") {
  std::mt19937_64 rng(20261002);
  real worst = 0;
  for (int i = 0; i < 2000; ++i) {
    const material_draw a = draw<double>(rng), b = draw<double>(rng);
    const double ei = double(a.e), ni = double(a.nu), ej = double(b.e), nj = double(b.nu);
    worst = std::max(worst, rel(mx::effective_modulus(ei, ni, ej, nj),
                                static_cast<real>(lammps_mix_stiffnessE(ei, ej, ni, nj))));
    worst = std::max(worst, rel(mx::effective_shear_modulus_from_youngs(ei, ni, ej, nj),
                                static_cast<real>(lammps_mix_stiffnessG(ei, ej, ni, nj))));
    worst = std::max(worst, rel(mx::geometric_mean(double(a.g), double(b.g)),
                                static_cast<real>(lammps_mix_geom(double(a.g), double(b.g)))));
    worst = std::max(worst, rel(mx::harmonic_mean(double(a.r), double(b.r)),
                                static_cast<real>(mercury_average(double(a.r), double(b.r)))));
    // LAMMPS mixes γ by mix_geom: the same pair energy as Dupré–Berthelot.
    const auto pair = mx::surface_energy_of_pair(cohesive::surface_energy<double>::per_surface(double(a.g)),
                                                 cohesive::surface_energy<double>::per_surface(double(b.g)));
    worst = std::max(worst, rel(pair.gamma(), static_cast<real>(lammps_mix_geom(double(a.g), double(b.g)))));
    worst = std::max(worst, rel(pair.work_of_adhesion(), 2 * std::sqrt(a.g * b.g)));
    worst = std::max(worst, rel(mx::work_of_adhesion(double(a.g), double(b.g)), 2 * std::sqrt(a.g * b.g)));
  }
  // two computations in double, each within 8 ε of the exact value
  CHECK(worst <= 16 * eps<double>());
  CHECK(mercury_average(0.0, 3.0) == mx::harmonic_mean(0.0, 3.0));
  CHECK(mx::harmonic_mean(0.0, 3.0) == 0.0);
}

TEMPLATE_TEST_CASE("mixing: like particles, symmetry and the wall limit", "[mixing]", float, double) {
  using T = TestType;
  std::mt19937_64 rng(20261003);
  for (int i = 0; i < 500; ++i) {
    const material_draw a = draw<T>(rng), b = draw<T>(rng);
    const T e = T(a.e), nu = T(a.nu), r = T(a.r), m = T(a.m);
    // like particles: E/(2(1 − ν²)), G/(2(2 − ν)), R/2, m/2
    CHECK(rel(mx::effective_modulus(e, nu, e, nu), a.e / (2 * (1 - a.nu * a.nu))) <= 4 * eps<T>());
    const T g = mx::shear_modulus(e, nu);
    CHECK(rel(mx::effective_shear_modulus(g, nu, g, nu), static_cast<real>(g) / (2 * (2 - a.nu))) <=
          4 * eps<T>());
    CHECK(mx::effective_radius(r, r) == r / T(2));
    CHECK(mx::effective_mass(m, m) == m / T(2));
    CHECK(mx::geometric_mean(r, r) == r);
    CHECK(rel(mx::harmonic_mean(r, r), a.r) <= 2 * eps<T>());
    CHECK(mx::arithmetic_mean(r, r) == r);
    // symmetric to the bit
    const T e2 = T(b.e), nu2 = T(b.nu), r2 = T(b.r);
    CHECK(mx::effective_modulus(e, nu, e2, nu2) == mx::effective_modulus(e2, nu2, e, nu));
    CHECK(mx::effective_shear_modulus_from_youngs(e, nu, e2, nu2) ==
          mx::effective_shear_modulus_from_youngs(e2, nu2, e, nu));
    CHECK(mx::effective_radius(r, r2) == mx::effective_radius(r2, r));
    CHECK(mx::harmonic_mean(r, r2) == mx::harmonic_mean(r2, r));
    CHECK(mx::geometric_mean(r, r2) == mx::geometric_mean(r2, r));
    // ordering of the means: harmonic ≤ geometric ≤ arithmetic (to rounding)
    CHECK(static_cast<real>(mx::harmonic_mean(r, r2)) <=
          static_cast<real>(mx::geometric_mean(r, r2)) * (1 + 4 * eps<T>()));
    CHECK(static_cast<real>(mx::geometric_mean(r, r2)) <=
          static_cast<real>(mx::arithmetic_mean(r, r2)) * (1 + 4 * eps<T>()));
    // traps: R* is HALF the harmonic mean of the radii; like surfaces have w = 2γ, not γ
    CHECK(rel(T(2) * mx::effective_radius(r, r2), static_cast<real>(mx::harmonic_mean(r, r2))) <=
          4 * eps<T>());
    const T gam = T(a.g);
    CHECK(mx::work_of_adhesion(gam, gam) == T(2) * gam);
    CHECK(mx::surface_energy_of_pair(cohesive::surface_energy<T>::per_surface(gam),
                                     cohesive::surface_energy<T>::per_surface(gam))
              .gamma() == gam);
    // a rigid flat wall: R_j, E_j, m_j → +inf
    const T inf = std::numeric_limits<T>::infinity();
    CHECK(mx::effective_radius(r, inf) == r);
    CHECK(mx::effective_radius(inf, r) == r);
    CHECK(mx::effective_mass(m, inf) == m);
    CHECK(rel(mx::effective_modulus(e, nu, inf, nu2), a.e / (1 - a.nu * a.nu)) <= 4 * eps<T>());
    CHECK(rel(mx::effective_shear_modulus(g, nu, inf, nu2), static_cast<real>(g) / (2 - a.nu)) <=
          4 * eps<T>());
    // a finite but huge partner converges to the wall
    CHECK(rel(mx::effective_radius(r, r * T(1e6)), a.r) <= 2e-6L);
  }
}

TEST_CASE("mixing: LAMMPS's wall moduli are those of a wall of the particle's material, not a rigid wall",
          "[mixing]") {
  const double e = 7e10, nu = 0.25;
  // mix_stiffnessE_wall(E, ν) = E/(2(1 − ν²)) = E*(E, ν, E, ν): half the rigid-wall value.
  CHECK(mx::effective_modulus(e, nu, e, nu) == Approx(lammps_mix_stiffnessE_wall(e, nu)).epsilon(1e-15));
  CHECK(mx::effective_modulus(e, nu, std::numeric_limits<double>::infinity(), nu) ==
        Approx(2 * lammps_mix_stiffnessE_wall(e, nu)).epsilon(1e-15));
  CHECK(mx::effective_shear_modulus_from_youngs(e, nu, e, nu) ==
        Approx(lammps_mix_stiffnessG_wall(e, nu)).epsilon(1e-15));
}

TEST_CASE("mixing: agrees with material.hpp's effective_modulus where both apply", "[mixing]") {
  std::mt19937_64 rng(20261004);
  for (int i = 0; i < 200; ++i) {
    const material_draw a = draw<double>(rng), b = draw<double>(rng);
    if (a.nu >= 0.5L || b.nu >= 0.5L) continue;  // material.hpp excludes ν = 0.5
    CHECK(mx::effective_modulus(double(a.e), double(a.nu), double(b.e), double(b.nu)) ==
          Approx(cohesive::effective_modulus(double(a.e), double(a.nu), double(b.e), double(b.nu)))
              .epsilon(4e-16));
    CHECK(mx::effective_radius(double(a.r), double(b.r)) ==
          Approx(cohesive::effective_radius(double(a.r), double(b.r))).epsilon(4e-16));
  }
}

TEST_CASE("mixing: extreme magnitudes in float neither overflow nor underflow", "[mixing]") {
  const float big = 3e38f, small = 1e-38f;
  CHECK(mx::geometric_mean(big, big) == Approx(big).epsilon(1e-6));
  CHECK(mx::geometric_mean(small, small) == Approx(small).epsilon(1e-6));
  CHECK(mx::geometric_mean(big, small) == Approx(std::sqrt(3.0) * 1e0).epsilon(1e-6));
  CHECK(mx::harmonic_mean(big, big) == Approx(big).epsilon(1e-6));
  CHECK(mx::arithmetic_mean(big, big) == big);
  CHECK(mx::effective_radius(big, big) == big / 2);
  CHECK(mx::effective_modulus(1e38f, 0.3f, 1e38f, 0.3f) == Approx(1e38 / (2 * 0.91)).epsilon(1e-6));
  CHECK(std::isfinite(mx::effective_mass(1e-30f, 1e-30f)));
}

TEST_CASE("mixing: validation names the argument, the value and the rule", "[mixing]") {
  using cohesive::invalid_parameter;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto field_of = [](auto&& f) -> std::string {
    try {
      f();
    } catch (const invalid_parameter& e) {
      return e.field();
    }
    return "";
  };
  CHECK(field_of([&] { mx::effective_modulus(1.0, 0.5, 1.0, 0.3); }).empty());  // ν = 0.5 allowed
  CHECK(field_of([&] { mx::effective_modulus(1.0, 0.51, 1.0, 0.3); }) == "poisson_i");
  CHECK(field_of([&] { mx::effective_modulus(1.0, 0.3, 1.0, -1.0); }) == "poisson_j");
  CHECK(field_of([&] { mx::effective_modulus(0.0, 0.3, 1.0, 0.3); }) == "youngs_i");
  CHECK(field_of([&] { mx::effective_modulus(1.0, 0.3, nan, 0.3); }) == "youngs_j");
  CHECK(field_of([&] { mx::effective_modulus(1.0, nan, 1.0, 0.3); }) == "poisson_i");
  CHECK(field_of([&] { mx::effective_shear_modulus(-1.0, 0.3, 1.0, 0.3); }) == "shear_i");
  CHECK(field_of([&] { mx::effective_shear_modulus_from_youngs(1.0, 0.3, 1.0, 0.7); }) == "poisson_j");
  CHECK(field_of([&] { mx::shear_modulus(1.0, -1.5); }) == "poisson");
  CHECK(field_of([&] { mx::effective_radius(1.0, 0.0); }) == "radius_j");
  CHECK(field_of([&] { mx::effective_mass(-1.0, 1.0); }) == "mass_i");
  CHECK(field_of([&] { mx::geometric_mean(-1.0, 1.0); }) == "a");
  CHECK(field_of([&] { mx::harmonic_mean(1.0, std::numeric_limits<double>::infinity()); }) == "b");
  CHECK(field_of([&] { mx::arithmetic_mean(nan, 1.0); }) == "a");
  CHECK(field_of([&] { mx::work_of_adhesion(1.0, -2.0); }) == "gamma_j");
  try {
    mx::effective_modulus(1.0, 0.7, 1.0, 0.3);
    FAIL("no exception");
  } catch (const invalid_parameter& e) {
    const std::string msg = e.what();
    CHECK(msg.find("effective_modulus") != std::string::npos);
    CHECK(msg.find("poisson_i = 0.69999999999999996") != std::string::npos);
    CHECK(msg.find("(-1, 0.5]") != std::string::npos);
  }
}
