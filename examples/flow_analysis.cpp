// examples/flow_analysis.cpp: the flow-level tools of the paper for its typical parameters, and
// the CSV files behind docs/analysis.md.
//
//   flow_analysis [output_directory]      (default ".")
//
// Units: d = 1 (particle diameter), m = 1 (mass of ONE particle), g = 1. Forces are then in mg,
// lengths in d, times in sqrt(d/g), pressures in mg/d², stiffnesses in mg/d (Hookean) or
// mg/d^{3/2} (Hertzian). The grains' material density is ρ = m/(π d³/6) = 6/π.
//
// Parameters:
//   Hertzian-DMT  the ranges of SI Fig. S5: N_c/(mg) 25–100, k_n/(mg/d^{3/2}) 1e6–1e7, Q 9.5–22
//   Hookean-JKR   the SI gives parameter sets only for the Hertzian and hysteretic laws (Figs. S5
//                 and S6), and the main text's ranges were not checked; the example uses N_c/(mg)
//                 25–100 and k_n/(mg/d) 2e5 (the SI Fig. S6 stiffness) to 2e6, Q 1–10, as
//                 typical values, not the paper's.
//   the state at which C^eff and I are printed: P = 10 mg/d², γ̇ = 0.5 sqrt(g/d) (illustrative).
//
// Printed: N_c^eff, C^eff and I for those parameters; μ(I, C^eff) for the SI 8 presets; the
// exponent fit on synthetic data; the σ_zz profile of a lattice column under gravity-like loads.
// Files written:
//   mu_of_i.csv           μ(I) for the cohesionless preset and SI Eq. 5 at C^eff = 0, 0.02, 0.05,
//                         0.09 (NaN outside the domain of Eq. 5)
//   r2_map.csv            combined R² over (a, b) ∈ [0, 1]² (gnuplot grid: a blank line after
//                         each a), from synthetic Hookean-JKR records made with a = 1/2, b = 1/4
//   synthetic_records.csv the records behind r2_map.csv
//   stress_profile.csv    the lattice column's σ_zz, its analytic value and φ per slab
#include <cohesive/coarse_graining.hpp>
#include <cohesive/dmt_hertz.hpp>
#include <cohesive/exponent_fit.hpp>
#include <cohesive/jkr_hooke.hpp>
#include <cohesive/rheology.hpp>
#include <cohesive/scaling.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using cohesive::adhesion_exponents;
using cohesive::cohesion_number;
using cohesive::cohesive_mu_of_i;
using cohesive::dmt_hertz;
using cohesive::effective_adhesion;
using cohesive::flow_record;
using cohesive::inertial_number;
using cohesive::jkr_hooke;
using cohesive::mu_of_i;

// ---- units and parameters -----------------------------------------------------------------
constexpr double diameter = 1.0;       // d
constexpr double particle_mass = 1.0;  // m, one particle
constexpr double gravity = 1.0;        // g
constexpr double mg = particle_mass * gravity;
constexpr double pi = 3.14159265358979323846;
constexpr double density = particle_mass / (pi * diameter * diameter * diameter / 6);  // ρ = 6/π

constexpr double pressure = 10 * mg / (diameter * diameter);  // P, illustrative
constexpr double shear_rate = 0.5;                             // γ̇ in sqrt(g/d), illustrative

const std::vector<double> effective_cohesions{0.0, 0.02, 0.05, 0.09};  // SI Fig. S7's range

// ---- output helpers -----------------------------------------------------------------------
struct csv {
  std::FILE* file;
  explicit csv(const fs::path& path) : file(std::fopen(path.string().c_str(), "w")) {
    if (!file) throw std::runtime_error("cannot write " + path.string());
  }
  csv(const csv&) = delete;
  csv& operator=(const csv&) = delete;
  ~csv() {
    if (file) std::fclose(file);
  }
};

void print_rule(int width) { std::printf("%s\n", std::string(static_cast<std::size_t>(width), '-').c_str()); }

/// Standard normal deviates from std::mt19937_64 (whose sequence the standard fixes) by
/// Box-Muller, so that the synthetic data are the same with every standard library.
class gaussian_source {
 public:
  explicit gaussian_source(std::uint64_t seed) : engine_(seed) {}
  double uniform() { return (static_cast<double>(engine_() >> 11) + 0.5) * 0x1p-53; }
  double log_uniform(double lo, double hi) {
    return std::exp(std::log(lo) + (std::log(hi) - std::log(lo)) * uniform());
  }
  double normal() {
    const double u1 = uniform(), u2 = uniform();
    return std::sqrt(-2 * std::log(u1)) * std::cos(2 * pi * u2);
  }

 private:
  std::mt19937_64 engine_;
};

// ---- 1. N_c^eff, C^eff, I -------------------------------------------------------------------
void print_effective_adhesion() {
  const double i = inertial_number(shear_rate, diameter, pressure, density);
  std::printf("Effective adhesion N_c^eff = N_c (N_c/(k_n d^c))^a Q^-b, C = N_c/(P d^2), "
              "I = gamma_dot d/sqrt(P/rho)\n");
  std::printf("units d = m = g = 1; at P = %g mg/d^2 and gamma_dot = %g sqrt(g/d) "
              "(rho = 6/pi): I = %.4f\n\n",
              pressure, shear_rate, i);

  std::printf("Hookean-JKR (a = 1/2, b = 1/4, c = 1; main text Eq. 2). Typical values, not the "
              "paper's ranges.\n");
  print_rule(78);
  std::printf("%10s %12s %6s %12s %12s %10s %10s\n", "N_c [mg]", "k_n [mg/d]", "Q", "N_c^eff [mg]",
              "N_c^eff/N_c", "C", "C^eff");
  print_rule(78);
  for (const double nc : {25.0, 50.0, 100.0})
    for (const double k : {2e5, 2e6})
      for (const double q : {1.0, 10.0}) {
        const auto law = jkr_hooke<>::from_quality_factor(k, nc, q, particle_mass);
        const double eff = effective_adhesion(law, diameter, particle_mass);
        std::printf("%10g %12.3g %6g %12.5g %12.5g %10.4g %10.4g\n", nc, k, q, eff, eff / nc,
                    cohesion_number(nc, pressure, diameter),
                    cohesion_number(eff, pressure, diameter));
      }
  print_rule(78);

  std::printf("\nHertzian-DMT (a = 1/3, b = 3/4, c = 3/2; SI Eq. 4), the ranges of SI Fig. S5.\n");
  print_rule(82);
  std::printf("%10s %16s %6s %12s %12s %10s %10s\n", "N_c [mg]", "k_n [mg/d^1.5]", "Q",
              "N_c^eff [mg]", "N_c^eff/N_c", "C", "C^eff");
  print_rule(82);
  for (const double nc : {25.0, 50.0, 100.0})
    for (const double k : {1e6, 1e7})
      for (const double q : {9.5, 22.0}) {
        const auto law = dmt_hertz<>::from_quality_factor(k, nc, q, particle_mass);
        const double eff = effective_adhesion(law, diameter, particle_mass);
        std::printf("%10g %16.3g %6g %12.5g %12.5g %10.4g %10.4g\n", nc, k, q, eff, eff / nc,
                    cohesion_number(nc, pressure, diameter),
                    cohesion_number(eff, pressure, diameter));
      }
  print_rule(82);
  std::printf("SI 8 fitted mu(I, C^eff) only to data with C^eff <= 0.09.\n\n");
}

// ---- 2. μ(I, C^eff) ---------------------------------------------------------------------------
void print_and_write_rheology(const fs::path& path) {
  const auto dry = mu_of_i<>::cohesionless();
  const auto fit = cohesive_mu_of_i<>::paper_fit();
  std::printf("mu(I) (SI 8): cohesionless preset mu_s = %.2f, mu_m = %.2f, I_0 = %.2f; cohesive "
              "fit mu_s = %.2f, mu_m = %.2f, I_0 = %.2f, beta = %.1f, alpha = %.1f\n",
              dry.static_friction, dry.limit_friction, dry.reference_inertial,
              fit.base.static_friction, fit.base.limit_friction, fit.base.reference_inertial,
              fit.beta, fit.alpha);
  print_rule(70);
  std::printf("%8s %14s", "I", "cohesionless");
  for (const double c : effective_cohesions) std::printf("   C^eff=%-5g", c);
  std::printf("\n");
  print_rule(70);
  for (const double i : {0.0, 0.001, 0.01, 0.05, 0.1, 0.2, 0.3, 0.5, 0.8}) {
    std::printf("%8g %14.4f", i, dry(i));
    for (const double c : effective_cohesions) std::printf(" %12.4f", fit(c, i));
    std::printf("\n");
  }
  print_rule(70);
  std::printf("SI 8: Eq. 5 captures mu at high I but not the flat mu(I) at low I for high C^eff.\n\n");

  csv out(path);
  std::fprintf(out.file, "I,mu_cohesionless,mu_C0,mu_C0.02,mu_C0.05,mu_C0.09\n");
  const int n = 200;
  for (int k = 0; k <= n; ++k) {  // I log-spaced from 1e-3 to 0.95
    const double i = std::pow(10.0, -3 + (3 + std::log10(0.95)) * k / n);
    std::fprintf(out.file, "%.6g,%.8g", i, dry(i));
    for (const double c : effective_cohesions) std::fprintf(out.file, ",%.8g", fit(c, i));
    std::fprintf(out.file, "\n");
  }
}

// ---- 3. the exponent fit on synthetic data ----------------------------------------------------
void fit_synthetic(const fs::path& map_path, const fs::path& records_path) {
  // Synthetic Hookean-JKR records: N_c 25–100 mg, k_n 1e5–1e7 mg/d, Q 1–30, d = 1; observables
  // v^s = 3 (N_c^eff)^{-0.8} and h_c = 0.2 (N_c^eff)^{0.6} with N_c^eff at a = 1/2, b = 1/4, each
  // with 3% log-normal noise. (Invented power laws: the shape of the map, not the paper's data.)
  const double true_a = 0.5, true_b = 0.25, noise = 0.03;
  gaussian_source r(20200101);
  std::vector<flow_record<>> records;
  for (int k = 0; k < 60; ++k) {
    flow_record<> f{};
    f.adhesion = r.log_uniform(25, 100);
    f.stiffness = r.log_uniform(1e5, 1e7);
    f.quality_factor = r.log_uniform(1, 30);
    f.diameter = diameter;
    const double x = effective_adhesion(f.adhesion, f.stiffness, f.quality_factor, f.diameter,
                                        adhesion_exponents<>{true_a, true_b, 1.0});
    f.observable_1 = 3 * std::pow(x, -0.8) * std::exp(noise * r.normal());
    f.observable_2 = 0.2 * std::pow(x, 0.6) * std::exp(noise * r.normal());
    records.push_back(f);
  }
  std::vector<double> grid;
  for (int k = 0; k <= 60; ++k) grid.push_back(k / 60.0);  // holds 1/4, 1/3, 1/2, 3/4
  const auto m = cohesive::fit_adhesion_exponents(records, grid, grid, 1.0);

  std::printf("Exponent fit (SI 4, Fig. S3) on %zu synthetic Hookean-JKR records made with "
              "a = %g, b = %g, %g%% noise:\n",
              records.size(), true_a, true_b, 100 * noise);
  std::printf("  grid (a, b) in [0, 1]^2, step 1/60: maximum combined R^2 = %.6f at a = %.4f, "
              "b = %.4f\n",
              m.best_r2, m.best_a, m.best_b);
  const auto at = [&](double a, double b) {
    return m.combined_r2(static_cast<Eigen::Index>(std::lround(a * 60)),
                         static_cast<Eigen::Index>(std::lround(b * 60)));
  };
  std::printf("  R^2 at (1/2, 1/4) = %.6f, at (1/3, 3/4) = %.6f, at (0, 0) = %.6f\n\n",
              at(0.5, 0.25), at(1.0 / 3, 0.75), at(0, 0));

  csv map(map_path);
  std::fprintf(map.file, "# combined R^2 = R^2_1 + R^2_2 of power-law fits against N_c^eff(a, b); "
                         "best %.6f at a = %.4f, b = %.4f\n# a,b,R2\n",
               m.best_r2, m.best_a, m.best_b);
  for (std::size_t i = 0; i < grid.size(); ++i) {
    for (std::size_t j = 0; j < grid.size(); ++j)
      std::fprintf(map.file, "%.4f,%.4f,%.8f\n", grid[i], grid[j],
                   m.combined_r2(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)));
    std::fprintf(map.file, "\n");
  }
  csv rec(records_path);
  std::fprintf(rec.file, "N_c,k_n,Q,d,observable_1,observable_2\n");
  for (const auto& f : records)
    std::fprintf(rec.file, "%.10g,%.10g,%.10g,%.10g,%.10g,%.10g\n", f.adhesion, f.stiffness,
                 f.quality_factor, f.diameter, f.observable_1, f.observable_2);
}

// ---- 4. coarse graining of a loaded lattice column ---------------------------------------------
void coarse_grain_column(const fs::path& path) {
  // A simple cubic lattice, 4 × 4 columns (plus one halo column on each side, outside the bins,
  // so that the lateral rows are complete) and H = 12 layers on a base of glued grains at
  // z = −d/2. Each contact between layers k and k+1 carries the weight of the H − 1 − k layers
  // above it, F_k = (H − 1 − k) mg (the base contact k = −1 carries H mg); lateral contacts carry
  // 0.3 mg. Slabs of height d, 4d × 4d in cross-section. Expected (hydrostatic):
  //   σ_zz(slab k) = (F_{k−1} + F_k)/(2 d²) = (H − k − ½) mg/d² = ρ_bulk g (H d − z_k),
  // σ_xx = σ_yy = 0.3 mg/d², φ = π/6.
  using cg = cohesive::coarse_grained_stress<double, 3>;
  using vec = cg::vector;
  const int n = 4, layers = 12, halo = 1;
  const double lateral = 0.3 * mg;
  cg acc(cg::slabs(2, 0.0, diameter, layers, vec::Zero(), vec(n * diameter, n * diameter, 0)));
  const auto centre = [](int i, int j, int k) {
    return vec((i + 0.5) * diameter, (j + 0.5) * diameter, (k + 0.5) * diameter);
  };
  const auto load = [&](int k) { return (layers - 1 - k) * mg; };
  for (int i = -halo; i < n + halo; ++i)
    for (int j = -halo; j < n + halo; ++j) {
      acc.add_contact(vec(0, 0, load(-1)), centre(i, j, 0), centre(i, j, -1));
      for (int k = 0; k < layers; ++k) {
        acc.add_particle(particle_mass, diameter / 2, centre(i, j, k), vec::Zero());
        if (k + 1 < layers) acc.add_contact(vec(0, 0, load(k)), centre(i, j, k + 1), centre(i, j, k));
        if (i + 1 < n + halo) acc.add_contact(vec(lateral, 0, 0), centre(i + 1, j, k), centre(i, j, k));
        if (j + 1 < n + halo) acc.add_contact(vec(0, lateral, 0), centre(i, j + 1, k), centre(i, j, k));
      }
    }
  acc.end_frame();

  std::printf("Coarse-grained stress (SI Eq. 3) of a %d x %d lattice column of %d layers under "
              "gravity-like loads (slabs of height d):\n",
              n, n, layers);
  print_rule(72);
  std::printf("%8s %14s %14s %12s %10s %8s\n", "z [d]", "sigma_zz", "(H-k-1/2)mg/d2", "sigma_xx",
              "sigma_xz", "phi");
  print_rule(72);
  csv out(path);
  std::fprintf(out.file, "z,sigma_zz,sigma_zz_analytic,sigma_xx,sigma_xz,solid_fraction\n");
  double worst = 0;
  for (std::size_t b = acc.size(); b-- > 0;) {
    const auto r = acc.result(b);
    const double analytic = (layers - static_cast<double>(b) - 0.5) * mg / (diameter * diameter);
    worst = std::max(worst, std::fabs(r.stress()(2, 2) - analytic));
    std::printf("%8.2f %14.6f %14.6f %12.6f %10.3g %8.5f\n", r.centre[2], r.stress()(2, 2),
                analytic, r.stress()(0, 0), r.stress()(0, 2), r.solid_fraction);
    std::fprintf(out.file, "%.6g,%.10g,%.10g,%.10g,%.10g,%.10g\n", r.centre[2], r.stress()(2, 2),
                 analytic, r.stress()(0, 0), r.stress()(0, 2), r.solid_fraction);
  }
  print_rule(72);
  std::printf("largest |sigma_zz - analytic| = %.3g mg/d^2; pi/6 = %.5f\n\n", worst, pi / 6);
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const fs::path dir = argc > 1 ? fs::path(argv[1]) : fs::path(".");
    fs::create_directories(dir);
    const fs::path mu_csv = dir / "mu_of_i.csv";
    const fs::path map_csv = dir / "r2_map.csv";
    const fs::path records_csv = dir / "synthetic_records.csv";
    const fs::path stress_csv = dir / "stress_profile.csv";

    print_effective_adhesion();
    print_and_write_rheology(mu_csv);
    fit_synthetic(map_csv, records_csv);
    coarse_grain_column(stress_csv);

    std::printf("CSV files written:\n");
    for (const fs::path& p : {mu_csv, map_csv, records_csv, stress_csv})
      std::printf("  %s\n", fs::absolute(p).lexically_normal().string().c_str());
    return 0;
  } catch (const std::exception& ex) {
    std::fprintf(stderr, "flow_analysis: %s\n", ex.what());
    return 1;
  }
}
