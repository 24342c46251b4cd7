// Check (h') of docs/lammps.md, adapters/lammps/laws.hpp without LAMMPS: each pair style's law of one contact,
// Law::at_radius(Law::make_material(Law::normalise(coefficients)), R*), against the library's
// own construction of the same law for that R* (from_material, from_radii, with_adhesion), at
// radii from 1e-4 to 10 and overlaps across each law's range.
//
//   - forces (total, elastic, damping) and the history after the step: bit for bit where the
//     trait builds the same objects (every law but hertz_sjkr, whose pull-off is scaled);
//   - hertz_sjkr, hertz_sjkr2: the pull-off N_c(R*) = R*² N_c(1) used by the trait against
//     with_adhesion's own search at that R*: within 1e-12 (the search's golden section stops at
//     4 eps of its bracket; the R*² scaling is exact in exact arithmetic, rounding adds a few
//     ulp); the separation work of sjkr_part against a 64-panel Gauss-Legendre quadrature of
//     k_coh A(s): within 1e-12 relative (the closed form has no cancellation at small δ);
//   - the mixing of two equal self pairs gives the self pair (bit for bit), the mixed modulus is
//     LAMMPS's mix_stiffnessE, and entries a law leaves free (ν < 0, h_min without lubrication)
//     mix without an exception;
//   - validation names the field: a pair_coeff error must say what is wrong.
// Prints the sjkr measurements, every mismatch, and PASS or FAIL.
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>
#include <tuple>
#include <type_traits>

#include "laws.hpp"

namespace {

int failures = 0;

void expect(bool ok, const std::string& what) {
  if (!ok) {
    std::printf("mismatch: %s\n", what.c_str());
    ++failures;
  }
}

template <class A, class B, class H>
bool same_forces(const A& a, const B& b, H ha, H hb, double overlap, double rate, double mass) {
  const auto fa = a.force_parts(overlap, rate, mass, ha);
  const auto fb = b.force_parts(overlap, rate, mass, hb);
  bool same_history = true;  // (an empty history's one byte is indeterminate)
  if constexpr (!std::is_empty<H>::value) same_history = std::memcmp(&ha, &hb, sizeof(H)) == 0;
  return fa.total == fb.total && fa.elastic == fb.elastic && fa.damping == fb.damping &&
         same_history;
}

const double radii[] = {1e-4, 3e-3, 0.25, 1.0, 10.0};

/// Overlaps from −range to a few per cent of R*, and the history a formed contact has.
template <class Law, class Reference>
void compare(const char* name, const Law& law, const Reference& reference, double r_star) {
  using H = typename Reference::history_type;
  const double range = cohesive::interaction_range(reference);
  int n = 0;
  for (int k = -20; k <= 40; ++k) {
    const double overlap = k < 0 ? range * k / 20.0 : 0.05 * r_star * k / 40.0;
    for (const double rate : {-0.3, 0.0, 0.7}) {
      H fresh{};
      expect(same_forces(law, reference, fresh, fresh, overlap, rate, 2.5),
             std::string(name) + " fresh, delta = " + std::to_string(overlap));
      H formed{};
      (void)reference.force(0.01 * r_star, 0.0, 2.5, formed);  // a contact formed at touch
      expect(same_forces(law, reference, formed, formed, overlap, rate, 2.5),
             std::string(name) + " formed, delta = " + std::to_string(overlap));
      ++n;
    }
  }
  expect(law.adhesion() == reference.adhesion(), std::string(name) + " adhesion");
  expect(cohesive::interaction_range(law) == range, std::string(name) + " range");
}

template <class Law, std::size_t N>
typename Law::normal_type trait_law(const std::array<double, N>& c, double r_star) {
  return Law::at_radius(Law::make_material(Law::normalise(c)), r_star);
}

template <class Law, std::size_t N>
void check_mixing(const std::array<double, N>& c) {
  const auto self = Law::normalise(c);
  const auto mixed = Law::mix(self, self);
  for (std::size_t k = 0; k < N; ++k)
    expect(mixed[k] == self[k], std::string(Law::name) + " mix of equal self pairs, entry " +
                                    std::to_string(k));
}

template <class Law, std::size_t N>
void check_rejects(const std::array<double, N>& c, const char* field) {
  try {
    (void)Law::make_material(Law::normalise(c));
    expect(false, std::string(Law::name) + " accepted an invalid " + field);
  } catch (const cohesive::invalid_parameter& e) {
    expect(std::string(e.what()).find(field) != std::string::npos,
           std::string(Law::name) + ": '" + e.what() + "' does not name " + field);
  }
}

/// ∫_0^δ A(s) ds by 64-panel 5-point Gauss–Legendre (the reference of sjkr_part's closed form).
double area_integral(const cohesive::sjkr_cohesion<double>& part, double overlap) {
  const double x[5] = {0.0, -0.5384693101056831, 0.5384693101056831, -0.9061798459386640,
                       0.9061798459386640};
  const double w[5] = {0.5688888888888889, 0.4786286704993665, 0.4786286704993665,
                       0.2369268850561891, 0.2369268850561891};
  const int panels = 64;
  const double h = overlap / panels;
  double sum = 0.0;
  for (int p = 0; p < panels; ++p)
    for (int k = 0; k < 5; ++k) sum += w[k] * part.area((p + 0.5 + x[k] / 2.0) * h);
  return sum * h / 2.0;
}

}  // namespace

int main() {
  using namespace cohesive_lammps;
  using cohesive::surface_energy;

  // cohesive/jkr_hooke, cohesive/dmt_hooke_hysteretic: no R* dependence.
  {
    const std::array<double, 3> c{1.0e5, 10.0, 20.0};
    for (const double r : radii)
      compare("jkr_hooke", trait_law<jkr_hooke_law>(c, r), cohesive::jkr_hooke<double>(1e5, 10, 20), r);
    check_mixing<jkr_hooke_law>(c);
    check_rejects<jkr_hooke_law>(std::array<double, 3>{-1.0, 10.0, 20.0}, "stiffness");
  }
  {
    const std::array<double, 4> c{1.0e5, 2.0e5, 10.0, 20.0};
    for (const double r : radii)
      compare("dmt_hooke_hysteretic", trait_law<dmt_hooke_hysteretic_law>(c, r),
              cohesive::dmt_hooke_hysteretic<double>(1e5, 2e5, 10, 20), r);
    check_mixing<dmt_hooke_hysteretic_law>(c);
    check_rejects<dmt_hooke_hysteretic_law>(std::array<double, 4>{1.0e5, 0.5e5, 10.0, 20.0},
                                            "unloading_stiffness");
  }
  // cohesive/dmt_hertz and cohesive/jkr: LAMMPS's E eta_n0 nu gamma, E* = E/(2(1 − ν²)).
  const double E = 1.0e7, nu = 0.3, gamma = 0.05, eta = 5.0e7;
  const double e_star = E / (2.0 * (1.0 - nu * nu));
  {
    const std::array<double, 4> c{E, eta, nu, gamma};
    for (const double r : radii) {
      compare("dmt_hertz", trait_law<dmt_hertz_law>(c, r),
              cohesive::dmt_hertz<double>::from_material(
                  cohesive::effective_modulus(E, nu, E, nu), r,
                  surface_energy<double>::per_surface(gamma), eta),
              r);
      compare("jkr", trait_law<jkr_law>(c, r),
              cohesive::jkr<double>::from_material(
                  {cohesive::effective_modulus(E, nu, E, nu),
                   surface_energy<double>::per_surface(gamma), eta},
                  r),
              r);
    }
    expect(std::fabs(dmt_hertz_law::normalise(c)[0] / e_star - 1.0) < 1e-15, "E* = E/(2(1 - nu^2))");
    check_mixing<dmt_hertz_law>(c);
    check_mixing<jkr_law>(c);
    check_rejects<jkr_law>(std::array<double, 4>{E, eta, nu, 0.0}, "surface_energy");
    check_rejects<dmt_hertz_law>(std::array<double, 4>{E, -1.0, nu, gamma},
                                 "viscoelastic_coefficient");
    // The mixed modulus: LAMMPS's mix_stiffnessE, 1/((1 − ν_i²)/E_i + (1 − ν_j²)/E_j).
    const std::array<double, 4> c2{3.0 * E, eta, 0.2, gamma};
    const double mixed = jkr_law::mix(jkr_law::normalise(c), jkr_law::normalise(c2))[0];
    const double exact = 1.0 / ((1.0 - nu * nu) / E + (1.0 - 0.04) / (3.0 * E));
    expect(std::fabs(mixed / exact - 1.0) < 4e-16, "mixed E* against mix_stiffnessE");
  }
  // cohesive/luding: δ* = k̂_2/(k̂_2 − k_1) φ_f 2R* with each pair's R*.
  {
    const std::array<double, 5> c{1.0e5, 5.0e5, 1.0e5, 0.02, 20.0};
    for (const double r : radii)
      compare("luding", trait_law<luding_law>(c, r),
              cohesive::luding<double>(1e5, 5e5, 1e5, 0.02, r, 20.0), r);
    check_mixing<luding_law>(c);
    check_rejects<luding_law>(std::array<double, 5>{1.0e5, 5.0e5, 1.0e5, 0.0, 20.0},
                              "plastic_depth");
  }
  // Hooke + reversible / irreversible adhesion: no R* dependence.
  {
    const std::array<double, 4> c{1.0e5, 20.0, 10.0, 1.0e4};
    for (const double r : radii) {
      compare("hooke_reversible_adhesion", trait_law<hooke_reversible_adhesion_law>(c, r),
              cohesive::add_adhesion(cohesive::jkr_hooke<double>(1e5, 0, 20),
                                     cohesive::reversible_adhesion<double>(10, 1e4)),
              r);
      compare("hooke_irreversible_adhesion", trait_law<hooke_irreversible_adhesion_law>(c, r),
              cohesive::add_adhesion(cohesive::jkr_hooke<double>(1e5, 0, 20),
                                     cohesive::irreversible_adhesion<double>(10, 1e4)),
              r);
    }
    check_mixing<hooke_reversible_adhesion_law>(c);
    check_rejects<hooke_irreversible_adhesion_law>(std::array<double, 4>{1.0e5, 20.0, 10.0, 0.0},
                                                   "stiffness");
  }
  // Liquid bridges: liquid_bridge::from_radii(2R*, 2R*, ...) (R = 2R*, lubrication with R*).
  {
    const double V = 1.0e-3, tension = 1.0, theta = 0.2, visc = 1.0e-3, gap = 1.0e-4;
    const std::array<double, 7> hooke_c{1.0e5, 20.0, V, tension, theta, visc, gap};
    const std::array<double, 8> hertz_c{E, eta, nu, V, tension, theta, visc, gap};
    for (const double r : {0.1, 0.25, 1.0, 10.0}) {  // pendular: V < 9.6 (2R*)³
      const auto bridge = cohesive::liquid_bridge<double>::from_radii(
          2.0 * r, 2.0 * r, V, tension, theta, cohesive::capillary_model::willett, visc, gap);
      compare("hooke_liquid_bridge", trait_law<hooke_liquid_bridge_law>(hooke_c, r),
              cohesive::add_adhesion(cohesive::jkr_hooke<double>(1e5, 0, 20), bridge), r);
      compare("hertz_liquid_bridge", trait_law<hertz_liquid_bridge_law>(hertz_c, r),
              cohesive::add_adhesion(
                  cohesive::dmt_hertz<double>::from_material(
                      cohesive::effective_modulus(E, nu, E, nu), r,
                      surface_energy<double>::per_surface(0.0), eta),
                  bridge),
              r);
      expect(trait_law<hooke_liquid_bridge_law>(hooke_c, r).adhesion_part().parameters().radius ==
                 2.0 * r,
             "bridge radius 2R*");
    }
    check_mixing<hooke_liquid_bridge_law>(hooke_c);
    check_mixing<hertz_liquid_bridge_law>(hertz_c);
    // the entries a law leaves free mix without an exception, and the mixed pair is valid: a
    // negative ν, and h_min without lubrication
    try {
      const auto a = hertz_liquid_bridge_law::normalise({E, eta, -0.2, V, tension, theta, 0.0, -1.0});
      const auto b = hertz_liquid_bridge_law::normalise(hertz_c);
      (void)hertz_liquid_bridge_law::make_material(hertz_liquid_bridge_law::mix(a, b));
    } catch (const std::exception& e) {
      expect(false, std::string("mixing free entries: ") + e.what());
    }
    check_rejects<hooke_liquid_bridge_law>(
        std::array<double, 7>{1.0e5, 20.0, V, tension, 2.0, 0.0, 0.0}, "contact_angle");
    check_rejects<hooke_liquid_bridge_law>(
        std::array<double, 7>{1.0e5, 20.0, V, tension, theta, visc, 0.0}, "minimum_gap");
  }
  // Hertz + sjkr: the lens of two equal spheres of radius 2R*, and the linear area.
  {
    const std::array<double, 4> c{E, eta, nu, 1.0e3};
    for (const cohesive::sjkr_area area : {cohesive::sjkr_area::lens, cohesive::sjkr_area::linear}) {
      const bool lens = area == cohesive::sjkr_area::lens;
      const char* name = lens ? "hertz_sjkr" : "hertz_sjkr2";
      double worst_pull = 0.0, worst_work = 0.0;
      for (const double r : radii) {
        const auto law = lens ? trait_law<hertz_sjkr_law>(c, r) : trait_law<hertz_sjkr2_law>(c, r);
        const cohesive::sjkr_cohesion<double> part({1.0e3, 2.0 * r, 2.0 * r, area});
        const auto reference = cohesive::add_adhesion(
            cohesive::dmt_hertz<double>::from_material(cohesive::effective_modulus(E, nu, E, nu), r,
                                                       surface_energy<double>::per_surface(0.0),
                                                       eta),
            part);
        using H = decltype(reference)::history_type;
        for (int k = 1; k <= 40; ++k) {
          const double overlap = 0.05 * r * k / 40.0;
          H h{};
          const auto fa = law.force_parts(overlap, 0.7, 2.5, h);
          const auto fb = reference.force_parts(overlap, 0.7, 2.5, h);
          expect(fa.total == fb.total && fa.elastic == fb.elastic, std::string(name) + " force");
          const double w = law.adhesion_part().separation_work(overlap);
          const double q = 1.0e3 * area_integral(part, overlap);
          worst_work = std::fmax(worst_work, std::fabs(w / q - 1.0));
        }
        worst_pull = std::fmax(worst_pull, std::fabs(law.adhesion() / reference.adhesion() - 1.0));
      }
      std::printf("%s: pull-off R*^2 N_c(1) against the search at R*: max relative difference "
                  "%.3e; separation work against quadrature: %.3e\n",
                  name, worst_pull, worst_work);
      expect(worst_pull <= 1e-12, std::string(name) + " pull-off");
      expect(worst_work <= 1e-12, std::string(name) + " separation work");
    }
    // the exact lens of unequal spheres (at_radii): the work against quadrature too
    const cohesive::sjkr_cohesion<double> part({1.0e3, 1.0e-3, 3.0e-3});
    const auto m = hertz_sjkr_law::make_material(hertz_sjkr_law::normalise(c));
    const auto law = hertz_sjkr_law::at_radii(m, 1.0e-3, 3.0e-3);
    double worst = 0.0;
    for (int k = 1; k <= 40; ++k) {
      const double overlap = 2.0e-3 * k / 40.0;
      worst = std::fmax(worst, std::fabs(law.adhesion_part().separation_work(overlap) /
                                             (1.0e3 * area_integral(part, overlap)) - 1.0));
    }
    std::printf("hertz_sjkr, R_i = 1e-3, R_j = 3e-3: separation work against quadrature: %.3e\n",
                worst);
    expect(worst <= 1e-12, "unequal lens separation work");
    check_mixing<hertz_sjkr_law>(c);
    check_rejects<hertz_sjkr2_law>(std::array<double, 4>{E, eta, nu, -1.0},
                                   "cohesion_energy_density");
  }
  std::printf("%d laws, %d mismatches\n", static_cast<int>(std::tuple_size<all_laws>::value),
              failures);
  std::printf(failures == 0 ? "PASS\n" : "FAIL\n");
  return failures == 0 ? 0 : 1;
}
