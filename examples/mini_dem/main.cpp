// examples/mini_dem/main.cpp: runs the cohesive incline of incline.hpp and writes its profiles.
//
//   mini_dem [options] [output directory]          (docs/embedding.md; mini_dem --help)
//
// Prints a line every --progress-every time units (t, kinetic energy per grain, contacts, mean
// v_x), then writes OUT/mini_dem_profiles.csv (the time-averaged slab profiles) and
// OUT/mini_dem_series.csv (the progress lines). --check makes the exit status test the
// vertical balance σ_zz = weight above (and, with --check-friction, μ = tan θ).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string>
#include <vector>

#include <cohesive/dmt_hooke_hysteretic.hpp>
#include <cohesive/jkr_hooke.hpp>
#include <cohesive/scaling.hpp>
#include <cohesive/tangential.hpp>

#include "incline.hpp"

namespace {

struct options {
  mini_dem::incline_scene scene;
  int dim = 2;
  std::string law = "hysteretic";  // or "jkr"
  double stiffness = 2e4;          // k_n [mg/d] (SI Fig. S6: 2e5; docs/embedding.md)
  double unloading_ratio = 2;      // k'_n/k_n (SI Fig. S6)
  double adhesion = 10;            // N_c [mg]
  double quality = 0.94;           // Q (SI Fig. S6)
  double friction = 0.5;           // μ (docs/contact.md, "Tangential friction")
  double duration = 200;           // [sqrt(d/g)]
  double average_from = 100;       // start of the averaging window
  double sample_every = 0.05;      // time between snapshots (dense: σ is noisy)
  double progress_every = 5;
  std::string out = ".";
  bool check = false, check_friction = false;
};

void usage() {
  std::puts(
      "mini_dem [options] [output directory]\n"
      "  --dim 2|3              dimension (2)\n"
      "  --law hysteretic|jkr   normal law: dmt_hooke_hysteretic or jkr_hooke (hysteretic)\n"
      "  --stiffness K          k_n in mg/d (2e4)      --unloading-ratio R  k'_n/k_n (2)\n"
      "  --adhesion NC          N_c in mg (10)         --quality Q          Q (0.94)\n"
      "  --friction MU          Coulomb friction (0.5) --slope DEG          θ (22)\n"
      "  --grains N (1000)  --length L (50)  --width W (10, 3D)  --polydispersity P (0.2)\n"
      "  --seed S (1)  --time T (200)  --average-from T0 (100)  --sample-every DT (0.05)\n"
      "  --progress-every DT (5)\n"
      "  --quick                a run of seconds: 300 grains, L = 20, N_c = 50, T = 24, T0 = 8\n"
      "  --check                exit status: σ_zz within 2% of the weight above (bulk slabs)\n"
      "  --check-friction       also μ = −σ_xz/σ_zz within 10% of tan θ (steady flow only)");
}

bool parse(int argc, char** argv, options& o) {
  for (int a = 1; a < argc; ++a) {
    const std::string k = argv[a];
    auto value = [&]() -> double {
      if (a + 1 >= argc) throw std::invalid_argument("missing value after " + k);
      return std::stod(argv[++a]);
    };
    if (k == "--help" || k == "-h") { usage(); return false; }
    else if (k == "--dim") o.dim = int(value());
    else if (k == "--law") { if (a + 1 >= argc) throw std::invalid_argument("--law needs a name"); o.law = argv[++a]; }
    else if (k == "--stiffness") o.stiffness = value();
    else if (k == "--unloading-ratio") o.unloading_ratio = value();
    else if (k == "--adhesion") o.adhesion = value();
    else if (k == "--quality") o.quality = value();
    else if (k == "--friction") o.friction = value();
    else if (k == "--slope") o.scene.slope_degrees = value();
    else if (k == "--grains") o.scene.grains = static_cast<std::size_t>(value());
    else if (k == "--length") o.scene.length = value();
    else if (k == "--width") o.scene.width = value();
    else if (k == "--polydispersity") o.scene.polydispersity = value();
    else if (k == "--seed") o.scene.seed = static_cast<unsigned>(value());
    else if (k == "--time") o.duration = value();
    else if (k == "--average-from") o.average_from = value();
    else if (k == "--sample-every") o.sample_every = value();
    else if (k == "--progress-every") o.progress_every = value();
    else if (k == "--check") o.check = true;
    else if (k == "--check-friction") o.check = o.check_friction = true;
    else if (k == "--quick") {
      o.scene.grains = 300; o.scene.length = 20; o.adhesion = 50;
      o.duration = 24; o.average_from = 8; o.sample_every = 0.05; o.progress_every = 2;
    } else if (!k.empty() && k[0] == '-') throw std::invalid_argument("unknown option " + k);
    else o.out = k;
  }
  if (o.dim != 2 && o.dim != 3) throw std::invalid_argument("--dim must be 2 or 3");
  if (o.law != "hysteretic" && o.law != "jkr") throw std::invalid_argument("--law: hysteretic or jkr");
  return true;
}

/// Mean v_x of the flowing grains.
template <class Sim>
double mean_velocity(const Sim& sim) {
  double sum = 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < sim.size(); ++i)
    if (!sim.is_fixed(i)) { sum += sim.velocity(i)[0]; ++n; }
  return n > 0 ? sum / double(n) : 0;
}

/// The run: build, integrate, sample, write; returns the exit status.
template <int Dim, class Contact>
int run(const options& o, const Contact& contact, double time_step) {
  using namespace mini_dem;
  simulation<Contact, Dim> sim(contact, incline_settings<Dim>(o.scene, time_step));
  const double base_top = build_incline(sim, o.scene);
  const double area = Dim == 3 ? o.scene.length * o.scene.width : o.scene.length;
  const double grain_volume = Dim == 3 ? 3.14159265358979323846 / 6 : 3.14159265358979323846 / 4;
  const double height = double(o.scene.grains) * grain_volume / (0.6 * area);  // φ ≳ 0.6
  const int slabs = int(std::ceil(height)) + 4;
  incline_profiles<Dim> profiles(o.scene, 0.0, slabs);

  std::FILE* series = std::fopen((o.out + "/mini_dem_series.csv").c_str(), "w");
  if (!series) { std::fprintf(stderr, "mini_dem: cannot write in %s\n", o.out.c_str()); return 1; }
  std::fprintf(series, "t,kinetic_per_grain,contacts,mean_vx\n");
  const auto steps = static_cast<long>(std::ceil(o.duration / time_step));
  const long progress = std::max(1L, static_cast<long>(std::lround(o.progress_every / time_step)));
  const long sampling = std::max(1L, static_cast<long>(std::lround(o.sample_every / time_step)));
  const auto grains = double(o.scene.grains);
  std::printf("# %dD incline, theta = %g deg, %zu grains on %zu base grains, dt = %.4g, %ld steps\n",
              Dim, o.scene.slope_degrees, o.scene.grains, sim.size() - o.scene.grains, time_step, steps);
  std::printf("#        t   kinetic/grain  contacts   mean v_x\n");
  for (long n = 1; n <= steps; ++n) {
    sim.step();
    if (sim.time() >= o.average_from && n % sampling == 0) profiles.sample(sim);
    if (n % progress == 0) {
      const double ke = sim.kinetic_energy() / grains, vx = mean_velocity(sim);
      std::printf("%10.2f %14.6g %9zu %10.4f\n", sim.time(), ke, sim.contact_count(), vx);
      std::fprintf(series, "%.6g,%.6g,%zu,%.6g\n", sim.time(), ke, sim.contact_count(), vx);
      std::fflush(stdout);
    }
  }
  std::fclose(series);

  const auto rows = profiles.rows();
  std::FILE* f = std::fopen((o.out + "/mini_dem_profiles.csv").c_str(), "w");
  if (!f) return 1;
  std::fprintf(f, "z,solid_fraction,vx,u_rms,sigma_zz,sigma_xz,sigma_xx,weight_above,mu,shear_rate,"
                  "inertial_number,cohesion_number\n");
  for (const auto& r : rows) {
    // C = N_c/(P d²) in 3D; in 2D the stress is a force per length and C = N_c/(P d)
    const double cohesion = r.sigma_zz > 0 ? o.adhesion / r.sigma_zz : 0;
    std::fprintf(f, "%.3f,%.5g,%.5g,%.5g,%.5g,%.5g,%.5g,%.5g,%.5g,%.5g,%.5g,%.5g\n", r.z,
                 r.solid_fraction, r.velocity, r.velocity_rms, r.sigma_zz, r.sigma_xz, r.sigma_xx,
                 r.weight_above, r.friction, r.shear_rate, r.inertial, cohesion);
  }
  std::fclose(f);
  std::printf("# %ld snapshots averaged; profiles in %s/mini_dem_profiles.csv\n", profiles.frames(),
              o.out.c_str());
  if (!o.check) return 0;

  // The bulk slabs: above the base's reach, and below at least one layer of grains (the weight
  // φ ρ d g cos θ of a layer one diameter thick at φ = 0.6; ρ = m / grain volume, m = 1).
  double worst_weight = 0, worst_friction = 0;
  int bulk = 0;
  const double tan_theta = std::tan(mini_dem::radians(o.scene.slope_degrees));
  const double layer = 0.6 / grain_volume * std::cos(mini_dem::radians(o.scene.slope_degrees));
  for (const auto& r : rows) {
    if (r.z < base_top + 1.5 || r.weight_above < layer) continue;
    ++bulk;
    worst_weight = std::max(worst_weight, std::fabs(r.sigma_zz / r.weight_above - 1));
    worst_friction = std::max(worst_friction, std::fabs(r.friction / tan_theta - 1));
  }
  std::printf("# check: %d bulk slabs, max |sigma_zz/weight - 1| = %.4f, max |mu/tan(theta) - 1| = %.4f\n",
              bulk, worst_weight, worst_friction);
  const bool ok = bulk >= 3 && worst_weight < 0.02 && (!o.check_friction || worst_friction < 0.10);
  std::printf("# check %s\n", ok ? "passed" : "FAILED");
  return ok ? 0 : 1;
}

/// The contact of the run: the chosen normal law + Cundall–Strack friction with k_t = (2/7) k_n,
/// γ_t = γ_n (docs/contact.md, "Tangential friction"). dt is the law's recommended step for the lightest grain.
template <int Dim>
int run_with_law(const options& o) {
  const double m = 1;  // the mean grain's mass, which Q refers to
  using tangential = cohesive::cundall_strack<double, Dim>;
  const auto friction = [&](double normal_damping) {
    return tangential(2.0 / 7.0 * o.stiffness, normal_damping, o.friction);  // Thornton limit
  };
  if (o.law == "jkr") {
    using law = cohesive::jkr_hooke<double>;
    const law normal = law::from_quality_factor(o.stiffness, o.adhesion, o.quality, m);
    const auto contact = cohesive::contact<law, tangential>(
        normal, friction(normal.damping()));
    std::printf("# jkr_hooke: k_n = %g, N_c = %g, Q = %g, N_c^eff = %.4g (main text Eq. 2)\n",
                o.stiffness, o.adhesion, o.quality, cohesive::effective_adhesion(normal, 1.0, m));
    return run<Dim>(o, contact, normal.recommended_time_step(mini_dem::lightest_mass(o.scene)));
  }
  using law = cohesive::dmt_hooke_hysteretic<double>;
  const law normal = law::from_quality_factor(o.stiffness, o.unloading_ratio * o.stiffness,
                                              o.adhesion, o.quality, m);
  const auto contact = cohesive::contact<law, tangential>(
      normal, friction(normal.damping()));
  std::printf("# dmt_hooke_hysteretic: k_n = %g, k'_n = %g, N_c = %g, Q = %g\n", o.stiffness,
              o.unloading_ratio * o.stiffness, o.adhesion, o.quality);
  return run<Dim>(o, contact, normal.recommended_time_step(mini_dem::lightest_mass(o.scene)));
}

}  // namespace

int main(int argc, char** argv) {
  try {
    options o;  // the defaults are the documented run
    if (!parse(argc, argv, o)) return 0;
    return o.dim == 2 ? run_with_law<2>(o) : run_with_law<3>(o);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mini_dem: %s\n", e.what());
    return 2;
  }
}
