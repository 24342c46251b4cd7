// examples/paper/paper_study.cpp: does the dynamic effective adhesion N_c^eff collapse cohesive
// flows? The study of docs/paper.md, with the library's laws in the mini_dem host.
//
//   paper_study [--quick] [--law jkr|dmt|all] [--reuse] [--check] OUT
//
// Runs a documented set of 2D incline flows (SI 7's 2D set-up; incline.hpp): for each law, runs
// with the same N_c^eff but different (N_c, k_n, Q), runs with the same N_c but different
// N_c^eff, and (Hookean-JKR) a replica with another seed, the noise floor. Each run writes
// OUT/runs/NAME/ (summary.csv, series.csv, blocks.csv); --reuse skips a run whose summary is
// already there.
// Then the analysis, read back from those files: steady state detected on the series, profiles
// of the steady window in five time sets, the collapse metric within and between sets with
// jackknife errors, the μ(I, C^eff) data against SI Eq. 5 (rheology.hpp) and a fit of our own,
// and the R² map of exponent_fit.hpp over (a, b). Analysis files: OUT/runs.csv, collapse.csv,
// profiles.csv, mu_of_i.csv, r2_map_<law>.csv, results.md. --check makes the exit status test
// the plumbing (every output exists and parses, every run has a steady-state verdict).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <exception>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <sys/stat.h>
#include <vector>

#include <cohesive/contact.hpp>
#include <cohesive/dmt_hertz.hpp>
#include <cohesive/exponent_fit.hpp>
#include <cohesive/jkr_hooke.hpp>
#include <cohesive/rheology.hpp>
#include <cohesive/scaling.hpp>
#include <cohesive/tangential.hpp>

#include "incline.hpp"

namespace {

constexpr double pi = 3.14159265358979323846;
constexpr int time_sets = 5;  // profiles averaged in five sets (SI 3), the error bars' blocks

// ---- the study --------------------------------------------------------------------------------

/// The scene and run length shared by every run of a study.
struct study_scene {
  mini_dem::incline_scene scene;
  double duration;      ///< T [sqrt(d/g)]
  double block;         ///< profiles accumulated in blocks of this length
  double first_block;   ///< start of the first block (the flow's start-up is never steady)
  double min_window;    ///< the shortest steady window accepted
  double sample_every;  ///< time between snapshots of the profiles
  double series_every;  ///< time between two points of the series
};

study_scene full_scene() {
  study_scene s;
  s.scene.slope_degrees = 22;  // SI 7
  s.scene.grains = 600;
  s.scene.length = 30;
  s.scene.polydispersity = 0.2;
  s.scene.seed = 1;
  s.duration = 400;
  s.block = 10;
  s.first_block = 40;
  s.min_window = 100;
  s.sample_every = 0.05;
  s.series_every = 0.5;
  return s;
}

study_scene quick_scene() {  // plumbing only: seconds per run, no physics
  study_scene s = full_scene();
  s.scene.grains = 120;
  s.scene.length = 12;
  s.duration = 16;
  s.block = 2;
  s.first_block = 4;
  s.min_window = 10;
  s.sample_every = 0.1;
  s.series_every = 0.25;
  return s;
}

/// One run: the law and its parameters. `set` names the comparison it belongs to:
///   "eff" the runs with the same N_c^eff (N_c solved from the target for the given k_n, Q),
///   "nc"  the runs with the same N_c as the reference run of "eff" and other N_c^eff,
///   "rep" a replica of the reference run with another seed.
struct run_spec {
  std::string name, law, set;
  double stiffness, quality;
  double adhesion;   ///< N_c; NaN: solved from `target`
  double target;     ///< N_c^eff aimed at (NaN: none)
  unsigned seed;
  double duration;   ///< T of this run (NaN: the scene's)
};

const double none = std::numeric_limits<double>::quiet_NaN();

cohesive::adhesion_exponents<double> exponents_of(const std::string& law) {
  return law == "jkr" ? cohesive::adhesion_exponents<double>::hookean_jkr()
                      : cohesive::adhesion_exponents<double>::hertzian_dmt();
}

/// N_c giving N_c^eff = target at (k_n, Q, d = 1): N_c^eff ∝ N_c^{1+a} at fixed k_n, Q (main text
/// Eq. 2; SI Eq. 4), so one rescaling of the library's value at N_c = 1 is exact.
double solve_adhesion(double target, double stiffness, double quality,
                      const cohesive::adhesion_exponents<double>& e) {
  const double at_unit = cohesive::effective_adhesion(1.0, stiffness, quality, 1.0, e);
  return std::pow(target / at_unit, 1 / (1 + e.a));
}

/// The documented N_c^eff of each law's set [mg] (docs/paper.md, "The set-up": choosing N_c^eff).
constexpr double default_jkr_effective = 0.2;
constexpr double default_dmt_effective = 0.2;

/// The documented runs. Hookean-JKR: k_n over a factor 16, Q over a factor 10 and so N_c over a
/// factor 3.7 at the same N_c^eff; at the reference run's N_c and Q, k_n/2.25 and 2.25 k_n give
/// 1.5 and 1/1.5 times its N_c^eff. Hertzian-DMT: k_n over a factor 16 (softer than the paper's,
/// for cost), the paper's Q range (SI Fig. S5: 9.5 to 22), N_c over a factor 3.2; at the reference
/// run's N_c and k_n, Q = 9.5 and 22 give 1.41 and 0.75 times its N_c^eff. The Hertzian runs are
/// shorter (T = 200): their time step is 2 to 4 times smaller.
std::vector<run_spec> study_runs(bool quick, double jkr_eff, double dmt_eff) {
  std::vector<run_spec> r;
  const double jkr_t = none, dmt_t = quick ? none : 200;
  // Hookean-JKR [k_n in mg/d]
  const double jkr_q = std::sqrt(10.0);
  r.push_back({"jkr_eff_a", "jkr", "eff", 2.5e3, 1.0, none, jkr_eff, 1, jkr_t});
  r.push_back({"jkr_eff_b", "jkr", "eff", 1e4, jkr_q, none, jkr_eff, 1, jkr_t});
  r.push_back({"jkr_eff_c", "jkr", "eff", 4e4, 10.0, none, jkr_eff, 1, jkr_t});
  const double jkr_nc = solve_adhesion(jkr_eff, 1e4, jkr_q, exponents_of("jkr"));
  r.push_back({"jkr_nc_soft", "jkr", "nc", 1e4 / 2.25, jkr_q, jkr_nc, none, 1, jkr_t});
  r.push_back({"jkr_nc_stiff", "jkr", "nc", 1e4 * 2.25, jkr_q, jkr_nc, none, 1, jkr_t});
  r.push_back({"jkr_eff_b_seed2", "jkr", "rep", 1e4, jkr_q, none, jkr_eff, 2, jkr_t});
  // Hertzian-DMT [k_n in mg/d^{3/2}]
  r.push_back({"dmt_eff_a", "dmt", "eff", 1e4, 9.5, none, dmt_eff, 1, dmt_t});
  r.push_back({"dmt_eff_b", "dmt", "eff", 4e4, 15.0, none, dmt_eff, 1, dmt_t});
  r.push_back({"dmt_eff_c", "dmt", "eff", 1.6e5, 22.0, none, dmt_eff, 1, dmt_t});
  const double dmt_nc = solve_adhesion(dmt_eff, 4e4, 15.0, exponents_of("dmt"));
  r.push_back({"dmt_nc_q9.5", "dmt", "nc", 4e4, 9.5, dmt_nc, none, 1, dmt_t});
  r.push_back({"dmt_nc_q22", "dmt", "nc", 4e4, 22.0, dmt_nc, none, 1, dmt_t});
  if (quick) {  // three runs of each law's set, the others left out
    std::vector<run_spec> q;
    for (const auto& s : r)
      if (s.name == "jkr_eff_a" || s.name == "jkr_eff_b" || s.name == "jkr_nc_soft" ||
          s.name == "dmt_eff_a" || s.name == "dmt_eff_b" || s.name == "dmt_nc_q22")
        q.push_back(s);
    return q;
  }
  return r;
}

// ---- files --------------------------------------------------------------------------------

void make_directory(const std::string& path) {
  std::string partial;
  std::stringstream parts(path);
  std::string piece;
  if (!path.empty() && path[0] == '/') partial = "/";
  while (std::getline(parts, piece, '/')) {
    if (piece.empty()) continue;
    partial += piece + "/";
    ::mkdir(partial.c_str(), 0755);
  }
}

bool file_exists(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0;
}

std::FILE* open_or_throw(const std::string& path, const char* mode) {
  std::FILE* f = std::fopen(path.c_str(), mode);
  if (!f) throw std::runtime_error("cannot open " + path);
  return f;
}

/// A CSV table: the header's names and the rows' numbers (text fields kept apart).
struct table {
  std::vector<std::string> names;
  std::vector<std::vector<std::string>> rows;
  std::size_t column(const std::string& name) const {
    for (std::size_t k = 0; k < names.size(); ++k)
      if (names[k] == name) return k;
    throw std::runtime_error("no column " + name);
  }
  double number(std::size_t row, const std::string& name) const {
    const std::string& s = rows[row].at(column(name));
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (end == s.c_str()) throw std::runtime_error("not a number in column " + name + ": " + s);
    return v;
  }
  const std::string& text(std::size_t row, const std::string& name) const {
    return rows[row].at(column(name));
  }
};

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream in(line);
  std::string field;
  while (std::getline(in, field, ',')) out.push_back(field);
  return out;
}

table read_table(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  table t;
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error("empty file " + path);
  t.names = split(line);
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    t.rows.push_back(split(line));
    if (t.rows.back().size() != t.names.size())
      throw std::runtime_error("ragged row in " + path + ": " + line);
  }
  return t;
}

// ---- one run --------------------------------------------------------------------------------

/// Mean v_x of the flowing grains.
template <class Sim>
double mean_velocity(const Sim& sim) {
  double sum = 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < sim.size(); ++i)
    if (!sim.is_fixed(i)) {
      sum += sim.velocity(i)[0];
      ++n;
    }
  return n > 0 ? sum / double(n) : 0;
}

int slab_count(const study_scene& st) {
  // φ ≳ 0.6 as in mini_dem, four slabs of margin above
  const double height = double(st.scene.grains) * pi / 4 / (0.6 * st.scene.length);
  return int(std::ceil(height)) + 4;
}

/// Integrates one run and writes its series, its blocks of profiles and its summary.
template <class Law>
void integrate(const run_spec& r, const study_scene& st, const Law& normal, double tangential_stiffness,
               double tangential_damping, double effective, const std::string& dir) {
  using namespace mini_dem;
  using tangential = cohesive::cundall_strack<double, 2>;
  // Cundall–Strack friction with μ = 0.5, Thornton's limit (docs/contact.md, "Tangential friction")
  const auto contact = cohesive::contact<Law, tangential>(
      normal, tangential(tangential_stiffness, tangential_damping, 0.5));
  incline_scene scene = st.scene;
  scene.seed = r.seed;
  // the lightest grain's contacts are the fastest; the characteristic speed (Hertzian law only)
  // is that of the velocity fluctuations, u ≲ (gd)^{1/2}
  const double dt = normal.recommended_time_step(lightest_mass(scene), 1.0);
  simulation<decltype(contact), 2> sim(contact, incline_settings<2>(scene, dt));
  build_incline(sim, scene);
  const int slabs = slab_count(st);

  make_directory(dir);
  std::FILE* series = open_or_throw(dir + "/series.csv", "w");
  std::fprintf(series, "t,mean_vx,kinetic_per_grain,contacts_per_grain\n");
  std::FILE* blocks = open_or_throw(dir + "/blocks.csv", "w");
  std::fprintf(blocks, "block,t0,t1,frames,z,solid_fraction,vx,u_rms,sigma_zz,sigma_xz,weight_above,"
                       "shear_rate\n");

  const auto steps = static_cast<long>(std::ceil(st.duration / dt));
  const long every = std::max(1L, static_cast<long>(std::lround(st.series_every / dt)));
  const long sampling = std::max(1L, static_cast<long>(std::lround(st.sample_every / dt)));
  const auto grains = double(scene.grains);
  std::printf("# %s: %s, N_c = %.4g, k_n = %.4g, Q = %.4g, N_c^eff = %.4g, dt = %.4g, %ld steps\n",
              r.name.c_str(), r.law.c_str(), normal.adhesion(), normal.stiffness(), r.quality,
              effective, dt, steps);
  std::fflush(stdout);
  const std::clock_t start = std::clock();
  int block = -1;
  double block_start = 0;
  std::vector<incline_profiles<2>> open;  // the block being accumulated (0 or 1 of them)
  double contacts = 0;
  long contact_samples = 0;
  auto close_block = [&](double t_end) {
    if (open.empty()) return;
    for (const auto& row : open.front().rows())
      std::fprintf(blocks, "%d,%.6g,%.6g,%ld,%.3f,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g\n", block,
                   block_start, t_end, open.front().frames(), row.z, row.solid_fraction, row.velocity,
                   row.velocity_rms, row.sigma_zz, row.sigma_xz, row.weight_above, row.shear_rate);
    open.clear();
  };
  for (long n = 1; n <= steps; ++n) {
    sim.step();
    const double t = sim.time();
    if (t >= st.first_block) {
      const int b = int(std::floor((t - st.first_block) / st.block));
      if (b != block && t - st.first_block - double(b) * st.block >= 0) {
        close_block(st.first_block + double(b) * st.block);
        block = b;
        block_start = st.first_block + double(b) * st.block;
        open.emplace_back(scene, 0.0, slabs);
      }
      if (n % sampling == 0 && !open.empty()) open.front().sample(sim);
    }
    if (n % every == 0) {
      const double c = double(sim.contact_count()) / grains;
      std::fprintf(series, "%.6g,%.6g,%.6g,%.5g\n", t, mean_velocity(sim),
                   sim.kinetic_energy() / grains, c);
      contacts += c;
      ++contact_samples;
    }
  }
  close_block(sim.time());
  std::fclose(series);
  std::fclose(blocks);
  const double cpu = double(std::clock() - start) / CLOCKS_PER_SEC;

  std::FILE* s = open_or_throw(dir + "/summary.csv", "w");
  std::fprintf(s, "name,law,set,seed,adhesion,stiffness,quality,effective_adhesion,slope,grains,length,"
                  "duration,time_step,steps,cpu_seconds,contacts_per_grain\n");
  std::fprintf(s, "%s,%s,%s,%u,%.10g,%.10g,%.10g,%.10g,%.6g,%zu,%.6g,%.6g,%.6g,%ld,%.4g,%.4g\n",
               r.name.c_str(), r.law.c_str(), r.set.c_str(), r.seed, normal.adhesion(),
               normal.stiffness(), r.quality, effective, scene.slope_degrees, scene.grains,
               scene.length, st.duration, dt, steps, cpu,
               contact_samples > 0 ? contacts / double(contact_samples) : 0.0);
  std::fclose(s);
  std::printf("# %s: %.1f s of CPU\n", r.name.c_str(), cpu);
  std::fflush(stdout);
}

void run_one(const run_spec& r, const study_scene& scene, const std::string& dir) {
  study_scene st = scene;
  if (!std::isnan(r.duration)) st.duration = r.duration;
  const double m = 1;  // the mean grain's mass, which Q refers to
  const auto e = exponents_of(r.law);
  const double adhesion =
      std::isnan(r.adhesion) ? solve_adhesion(r.target, r.stiffness, r.quality, e) : r.adhesion;
  if (r.law == "jkr") {
    using law = cohesive::jkr_hooke<double>;
    const law normal = law::from_quality_factor(r.stiffness, adhesion, r.quality, m);
    // k_t = (2/7) k_n, γ_t = γ_n (docs/contact.md, "Tangential friction")
    integrate(r, st, normal, 2.0 / 7.0 * r.stiffness, normal.damping(),
              cohesive::effective_adhesion(normal, 1.0, m), dir);
  } else {
    using law = cohesive::dmt_hertz<double>;
    const law normal = law::from_quality_factor(r.stiffness, adhesion, r.quality, m);
    // the Hertzian law's stiffness and damping rate at its equilibrium overlap δ_eq (SI 1),
    // k_t = (2/7) k(δ_eq), γ_t = γ_n sqrt(δ_eq): the Hookean defaults at the contact's rest state
    const double rest = normal.equilibrium_overlap();
    integrate(r, st, normal, 2.0 / 7.0 * normal.stiffness_at(rest),
              normal.damping() * std::sqrt(rest), cohesive::effective_adhesion(normal, 1.0, m), dir);
  }
}

// ---- analysis ---------------------------------------------------------------------------------

/// One slab of a profile: value and standard error over the time sets.
struct slab {
  double z = 0, phi = 0, vx = 0, u = 0, szz = 0, sxz = 0, weight = 0, shear = 0;
};

struct steady_state {
  bool found = false;  ///< a window passed the flatness test
  bool arrested = false;  ///< ... with the layer at rest: mean v_x and its drift below 0.05 (gd)^{1/2}
  double t0 = 0, t1 = 0;
  double mean = 0, drift = 0, drift_error = 0;  ///< mean v_x, its change over the window ± error
};

/// A run read back from its files.
struct run_data {
  std::string name, law, set;
  unsigned seed = 0;
  double adhesion = 0, stiffness = 0, quality = 0, effective = 0, slope = 0, length = 0;
  double duration = 0, time_step = 0, cpu = 0, contacts = 0;
  long steps = 0;
  std::vector<double> t, vx;  // the series
  // blocks: index -> (t0, t1, slabs)
  struct block {
    double t0, t1;
    std::vector<slab> slabs;
  };
  std::vector<block> blocks;
  steady_state steady;
  std::vector<std::vector<slab>> sets;  ///< the steady window's time sets
  std::vector<slab> mean;               ///< their average
  double surface_velocity = 0, depth_velocity = 0, bulk_u = 0;
};

/// Drift test on [t0, t1]: the window cut in five equal parts, a straight line through the mean
/// v_x of each; its rise over the window (4 parts' spacing) ± the error from the scatter about
/// the line. Flat: the rise is within twice its error or within 2% of the mean v_x, and in any
/// case within 10% of the mean v_x (a noisy series that still accelerates does not pass); or the
/// layer has stopped (mean v_x and its rise below 0.05 (gd)^{1/2}: arrested, steady at rest).
steady_state drift_test(const run_data& r, double t0, double t1) {
  steady_state s;
  s.t0 = t0;
  s.t1 = t1;
  const int parts = 5;
  double m[parts] = {0, 0, 0, 0, 0};
  int n[parts] = {0, 0, 0, 0, 0};
  for (std::size_t k = 0; k < r.t.size(); ++k) {
    if (r.t[k] <= t0 || r.t[k] > t1 + 1e-9) continue;
    const int p = std::min(parts - 1, int((r.t[k] - t0) / (t1 - t0) * parts));
    m[p] += r.vx[k];
    ++n[p];
  }
  double mean = 0;
  for (int p = 0; p < parts; ++p) {
    if (n[p] == 0) return s;
    m[p] /= n[p];
    mean += m[p] / parts;
  }
  double sxy = 0, sxx = 0;
  for (int p = 0; p < parts; ++p) {
    sxy += (p - 2) * (m[p] - mean);
    sxx += (p - 2) * (p - 2);
  }
  const double slope = sxy / sxx;
  double residual = 0;
  for (int p = 0; p < parts; ++p) residual += std::pow(m[p] - mean - slope * (p - 2), 2);
  s.mean = mean;
  s.drift = slope * (parts - 1);
  s.drift_error = (parts - 1) * std::sqrt(residual / (parts - 2) / sxx);
  s.arrested = std::fabs(mean) < 0.05 && std::fabs(s.drift) < 0.05;
  s.found = s.arrested || (std::fabs(s.drift) <= std::max(2 * s.drift_error, 0.02 * std::fabs(mean)) &&
                           std::fabs(s.drift) <= 0.1 * std::fabs(mean));
  return s;
}

/// The steady window: the earliest block start t0 such that [t0', T] is flat for every block start
/// t0' >= t0 that leaves at least `min_window`. Not found: the last `min_window`, flagged.
steady_state detect_steady(const run_data& r, double min_window) {
  const double t_end = r.blocks.empty() ? r.duration : r.blocks.back().t1;
  steady_state best = drift_test(r, t_end - min_window, t_end);
  best.found = false;
  for (std::size_t b = r.blocks.size(); b-- > 0;) {
    const double t0 = r.blocks[b].t0;
    if (t_end - t0 < min_window - 1e-9) continue;
    const steady_state s = drift_test(r, t0, t_end);
    if (!s.found) break;
    best = s;
  }
  return best;
}

slab average(const std::vector<const std::vector<slab>*>& profiles, std::size_t k) {
  slab a;
  const double n = double(profiles.size());
  for (const auto* p : profiles) {
    const slab& s = (*p)[k];
    a.z = s.z;
    a.phi += s.phi / n;
    a.vx += s.vx / n;
    a.u += s.u / n;
    a.szz += s.szz / n;
    a.sxz += s.sxz / n;
    a.weight += s.weight / n;
    a.shear += s.shear / n;
  }
  return a;
}

std::vector<slab> average_profiles(const std::vector<const std::vector<slab>*>& profiles) {
  std::vector<slab> out;
  if (profiles.empty()) return out;
  for (std::size_t k = 0; k < profiles.front()->size(); ++k) out.push_back(average(profiles, k));
  return out;
}

bool dense(const slab& s) { return s.z >= 2.5 && s.phi >= 0.3; }  // above the base's reach

/// A bulk slab: dense, and with at least one layer of grains above it (its weight φ ρ_2D g cos θ d
/// at φ = 0.6, ρ_2D = 4/π the grains' areal density; mini_dem's --check): the free surface's
/// transition, where φ falls to 0 over a slab or two, is left out.
bool bulk(const slab& s, double slope_degrees) {
  return dense(s) && s.weight >= 0.6 * 4 / pi * std::cos(mini_dem::radians(slope_degrees));
}

/// The blocks from t0 on, in `time_sets` contiguous sets, each set's profiles averaged.
std::vector<std::vector<slab>> time_sets_from(const run_data& r, double t0) {
  std::vector<std::size_t> in_window;
  for (std::size_t k = 0; k < r.blocks.size(); ++k)
    if (r.blocks[k].t0 >= t0 - 1e-9) in_window.push_back(k);
  const std::size_t n = in_window.size();
  if (n < std::size_t(time_sets)) throw std::runtime_error(r.name + ": fewer blocks than time sets");
  std::vector<std::vector<slab>> sets;
  for (int set = 0; set < time_sets; ++set) {
    std::vector<const std::vector<slab>*> members;
    for (std::size_t k = n * std::size_t(set) / time_sets; k < n * std::size_t(set + 1) / time_sets; ++k)
      members.push_back(&r.blocks[in_window[k]].slabs);
    sets.push_back(average_profiles(members));
  }
  return sets;
}

std::vector<slab> mean_of(const std::vector<std::vector<slab>>& sets) {
  std::vector<const std::vector<slab>*> all;
  for (const auto& p : sets) all.push_back(&p);
  return average_profiles(all);
}

run_data load_run(const std::string& dir, const study_scene& st) {
  run_data r;
  const table s = read_table(dir + "/summary.csv");
  if (s.rows.size() != 1) throw std::runtime_error(dir + "/summary.csv: one row expected");
  r.name = s.text(0, "name");
  r.law = s.text(0, "law");
  r.set = s.text(0, "set");
  r.seed = static_cast<unsigned>(s.number(0, "seed"));
  r.adhesion = s.number(0, "adhesion");
  r.stiffness = s.number(0, "stiffness");
  r.quality = s.number(0, "quality");
  r.effective = s.number(0, "effective_adhesion");
  r.slope = s.number(0, "slope");
  r.length = s.number(0, "length");
  r.duration = s.number(0, "duration");
  r.time_step = s.number(0, "time_step");
  r.steps = static_cast<long>(s.number(0, "steps"));
  r.cpu = s.number(0, "cpu_seconds");
  r.contacts = s.number(0, "contacts_per_grain");
  const table series = read_table(dir + "/series.csv");
  for (std::size_t k = 0; k < series.rows.size(); ++k) {
    r.t.push_back(series.number(k, "t"));
    r.vx.push_back(series.number(k, "mean_vx"));
  }
  const table b = read_table(dir + "/blocks.csv");
  std::map<int, std::size_t> index;
  for (std::size_t k = 0; k < b.rows.size(); ++k) {
    const int id = int(b.number(k, "block"));
    if (!index.count(id)) {
      index[id] = r.blocks.size();
      r.blocks.push_back({b.number(k, "t0"), b.number(k, "t1"), {}});
    }
    slab x;
    x.z = b.number(k, "z");
    x.phi = b.number(k, "solid_fraction");
    x.vx = b.number(k, "vx");
    x.u = b.number(k, "u_rms");
    x.szz = b.number(k, "sigma_zz");
    x.sxz = b.number(k, "sigma_xz");
    x.weight = b.number(k, "weight_above");
    x.shear = b.number(k, "shear_rate");
    r.blocks[index[id]].slabs.push_back(x);
  }
  if (r.blocks.empty()) throw std::runtime_error(dir + ": no blocks");
  // a block cut short by the end of the run (less than half its length) is left out
  if (r.blocks.back().t1 - r.blocks.back().t0 < 0.5 * st.block) r.blocks.pop_back();

  r.steady = detect_steady(r, st.min_window);
  r.sets = time_sets_from(r, r.steady.t0);
  r.mean = mean_of(r.sets);
  // v^s: v_x of the top slab with φ >= 0.3; depth-averaged v_x and u over the dense slabs
  double phi_sum = 0, v_sum = 0, u_sum = 0;
  for (const slab& x : r.mean) {
    if (x.phi >= 0.3) r.surface_velocity = x.vx;
    if (!dense(x)) continue;
    phi_sum += x.phi;
    v_sum += x.phi * x.vx;
    u_sum += x.phi * x.u;
  }
  r.depth_velocity = phi_sum > 0 ? v_sum / phi_sum : 0;
  r.bulk_u = phi_sum > 0 ? u_sum / phi_sum : 0;
  return r;
}

/// The collapse metric of two profiles: D_f = max_z |f_A − f_B| / max_z (f_A + f_B)/2 over the
/// bulk slabs of both, for f = v_x/sqrt(gd), φ, u/sqrt(gd). The velocities' denominator is at
/// least 0.05 (gd)^{1/2}, the speed below which a layer counts as at rest (drift_test): two layers
/// at rest have D ≈ 0, a layer at rest against a flowing one D ≈ 2.
struct distance {
  double v, phi, u;
};

distance profile_distance(const std::vector<slab>& a, const std::vector<slab>& b,
                          const std::vector<slab>& mask_a, const std::vector<slab>& mask_b,
                          double slope_degrees) {
  double dv = 0, dphi = 0, du = 0, nv = 0, nphi = 0, nu = 0;
  for (std::size_t k = 0; k < a.size() && k < b.size(); ++k) {
    if (!bulk(mask_a[k], slope_degrees) || !bulk(mask_b[k], slope_degrees)) continue;
    dv = std::max(dv, std::fabs(a[k].vx - b[k].vx));
    dphi = std::max(dphi, std::fabs(a[k].phi - b[k].phi));
    du = std::max(du, std::fabs(a[k].u - b[k].u));
    nv = std::max(nv, 0.5 * (a[k].vx + b[k].vx));
    nphi = std::max(nphi, 0.5 * (a[k].phi + b[k].phi));
    nu = std::max(nu, 0.5 * (a[k].u + b[k].u));
  }
  auto ratio = [](double d, double n) { return n > 0 ? d / n : 0.0; };
  const double rest = 0.05;
  return {ratio(dv, std::max(nv, rest)), ratio(dphi, nphi), ratio(du, std::max(nu, rest))};
}

struct pair_result {
  std::string a, b, law, relation;
  double t0, t1;  ///< the window compared: the later of the two steady windows' starts to T
  distance value, error;
};

/// D of two runs' profiles over their common steady window, with its jackknife error over the
/// time sets (set k of both runs left out in turn; the same dense slabs throughout).
pair_result compare(const run_data& a, const run_data& b, const std::string& relation) {
  const double t0 = std::max(a.steady.t0, b.steady.t0);
  const auto sa = time_sets_from(a, t0), sb = time_sets_from(b, t0);
  const auto ma = mean_of(sa), mb = mean_of(sb);
  pair_result p{a.name, b.name, a.law, relation, t0, std::min(a.steady.t1, b.steady.t1),
                profile_distance(ma, mb, ma, mb, a.slope), {}};
  std::vector<distance> jack;
  for (int k = 0; k < time_sets; ++k) {
    std::vector<const std::vector<slab>*> pa, pb;
    for (int j = 0; j < time_sets; ++j)
      if (j != k) {
        pa.push_back(&sa[std::size_t(j)]);
        pb.push_back(&sb[std::size_t(j)]);
      }
    jack.push_back(profile_distance(average_profiles(pa), average_profiles(pb), ma, mb, a.slope));
  }
  auto error = [&](double distance::*f) {
    double mean = 0, sq = 0;
    for (const auto& d : jack) mean += d.*f / time_sets;
    for (const auto& d : jack) sq += (d.*f - mean) * (d.*f - mean);
    return std::sqrt(double(time_sets - 1) / time_sets * sq);
  };
  p.error = {error(&distance::v), error(&distance::phi), error(&distance::u)};
  return p;
}

/// Which comparison a pair of runs of one law makes.
std::string relation_of(const run_data& a, const run_data& b) {
  const bool same_eff = std::fabs(a.effective / b.effective - 1) < 1e-6;
  const bool same_nc = std::fabs(a.adhesion / b.adhesion - 1) < 1e-6;
  const bool same_all = same_nc && std::fabs(a.stiffness / b.stiffness - 1) < 1e-9 &&
                        std::fabs(a.quality / b.quality - 1) < 1e-9;
  if (same_all) return "replica";          // same parameters, another seed: the noise floor
  if (same_eff) return "same_effective";   // the claim: these collapse
  if (same_nc) return "same_adhesion";     // the contrast: these should not
  return "between_sets";
}

/// One μ(I) point: a dense slab with at least one layer of grains above it.
struct mu_point {
  std::string run, law;
  double z, inertial, cohesion, mu, mu_error, paper, cohesionless;
};

std::vector<mu_point> mu_points(const run_data& r) {
  std::vector<mu_point> out;
  if (r.steady.arrested) return out;  // a layer at rest has no I
  const double rho = 4 / pi;  // 2D areal density of the grains (incline.hpp)
  const auto fit = cohesive::cohesive_mu_of_i<double>::paper_fit();
  const auto dry = cohesive::mu_of_i<double>::cohesionless();
  for (std::size_t k = 0; k < r.mean.size(); ++k) {
    const slab& s = r.mean[k];
    if (!bulk(s, r.slope) || !(s.szz > 0) || !(s.shear > 0)) continue;
    mu_point p;
    p.run = r.name;
    p.law = r.law;
    p.z = s.z;
    p.inertial = cohesive::inertial_number(s.shear, 1.0, s.szz, rho);
    // 2D: σ_zz is a force per length, the pressure of a slice one diameter deep is σ_zz/d
    p.cohesion = cohesive::cohesion_number(r.effective, s.szz / 1.0, 1.0);
    p.mu = -s.sxz / s.szz;
    double sq = 0;
    for (const auto& set : r.sets) sq += std::pow(-set[k].sxz / set[k].szz - p.mu, 2);
    p.mu_error = std::sqrt(sq / (time_sets * (time_sets - 1)));
    p.paper = fit(p.cohesion, p.inertial);
    p.cohesionless = dry(p.inertial);
    out.push_back(p);
  }
  return out;
}

/// SI Eq. 5 with (μ_s, μ_m, I_0) fitted to the points, β, α and 1.31 kept at SI 8's values: a
/// grid search (μ_s 0–0.6, μ_m − μ_s 0–1, I_0 0.02–2) for the least mean square of
/// μ − μ(C^eff, I) over the points in the domain.
struct mu_fit {
  cohesive::cohesive_mu_of_i<double> law;
  double rms;
  std::size_t points;
};

double rms_of(const cohesive::cohesive_mu_of_i<double>& law, const std::vector<mu_point>& p,
              std::size_t* used = nullptr) {
  double sq = 0;
  std::size_t n = 0;
  for (const auto& x : p) {
    const double m = law(x.cohesion, x.inertial);
    if (std::isnan(m)) continue;
    sq += (x.mu - m) * (x.mu - m);
    ++n;
  }
  if (used) *used = n;
  return n > 0 ? std::sqrt(sq / double(n)) : std::numeric_limits<double>::quiet_NaN();
}

mu_fit fit_mu(const std::vector<mu_point>& p) {
  mu_fit best{cohesive::cohesive_mu_of_i<double>::paper_fit(), std::numeric_limits<double>::infinity(), 0};
  auto law = cohesive::cohesive_mu_of_i<double>::paper_fit();
  for (int i = 0; i <= 60; ++i)
    for (int j = 0; j <= 50; ++j)
      for (int k = 1; k <= 100; ++k) {
        law.base = {0.01 * i, 0.01 * i + 0.02 * j, 0.02 * k};
        std::size_t used = 0;
        const double r = rms_of(law, p, &used);
        if (used > 0 && r < best.rms) best = {law, r, used};
      }
  return best;
}

std::string fixed(double v, int digits) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", digits, v);
  return b;
}
std::string general(double v, int digits = 3) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*g", digits, v);
  return b;
}


/// Reads the runs back, analyses them, writes the analysis files; returns the number of problems
/// found by the plumbing check.
int analyse(const std::string& out, const study_scene& st, const std::vector<run_spec>& specs,
            bool quick) {
  std::vector<run_data> runs;
  for (const auto& s : specs) {
    const std::string dir = out + "/runs/" + s.name;
    if (!file_exists(dir + "/summary.csv")) continue;
    runs.push_back(load_run(dir, st));
  }
  int problems = 0;
  if (runs.size() != specs.size()) {
    std::fprintf(stderr, "paper_study: %zu of %zu runs found in %s/runs\n", runs.size(), specs.size(),
                 out.c_str());
    ++problems;
  }

  // runs.csv and the steady-state report
  std::FILE* f = open_or_throw(out + "/runs.csv", "w");
  std::fprintf(f, "name,law,set,seed,adhesion,stiffness,quality,effective_adhesion,time_step,steps,"
                  "cpu_seconds,contacts_per_grain,steady,arrested,window_start,window_end,mean_vx,drift,"
                  "drift_error,surface_velocity,depth_velocity,bulk_u\n");
  for (const auto& r : runs)
    std::fprintf(f, "%s,%s,%s,%u,%.6g,%.6g,%.6g,%.6g,%.6g,%ld,%.4g,%.4g,%d,%d,%.6g,%.6g,%.6g,%.6g,%.6g,"
                    "%.6g,%.6g,%.6g\n",
                 r.name.c_str(), r.law.c_str(), r.set.c_str(), r.seed, r.adhesion, r.stiffness,
                 r.quality, r.effective, r.time_step, r.steps, r.cpu, r.contacts, r.steady.found ? 1 : 0,
                 r.steady.arrested ? 1 : 0, r.steady.t0, r.steady.t1, r.steady.mean, r.steady.drift, r.steady.drift_error,
                 r.surface_velocity, r.depth_velocity, r.bulk_u);
  std::fclose(f);

  // the steady profiles with their errors over the time sets
  f = open_or_throw(out + "/profiles.csv", "w");
  std::fprintf(f, "run,law,set,z,solid_fraction,solid_fraction_error,vx,vx_error,u_rms,u_rms_error,"
                  "sigma_zz,mu\n");
  for (const auto& r : runs)
    for (std::size_t k = 0; k < r.mean.size(); ++k) {
      double e[3] = {0, 0, 0};
      for (const auto& set : r.sets) {
        e[0] += std::pow(set[k].phi - r.mean[k].phi, 2);
        e[1] += std::pow(set[k].vx - r.mean[k].vx, 2);
        e[2] += std::pow(set[k].u - r.mean[k].u, 2);
      }
      for (double& x : e) x = std::sqrt(x / (time_sets * (time_sets - 1)));
      const slab& s = r.mean[k];
      std::fprintf(f, "%s,%s,%s,%.3f,%.6g,%.3g,%.6g,%.3g,%.6g,%.3g,%.6g,%.6g\n", r.name.c_str(),
                   r.law.c_str(), r.set.c_str(), s.z, s.phi, e[0], s.vx, e[1], s.u, e[2], s.szz,
                   s.szz > 0 ? -s.sxz / s.szz : 0.0);
    }
  std::fclose(f);

  // the collapse metric of every pair of runs of one law
  std::vector<pair_result> pairs;
  for (std::size_t i = 0; i < runs.size(); ++i)
    for (std::size_t j = i + 1; j < runs.size(); ++j)
      if (runs[i].law == runs[j].law) pairs.push_back(compare(runs[i], runs[j], relation_of(runs[i], runs[j])));
  f = open_or_throw(out + "/collapse.csv", "w");
  std::fprintf(f, "law,relation,a,b,window_start,window_end,effective_ratio,adhesion_ratio,d_vx,"
                  "d_vx_error,d_phi,d_phi_error,d_u,d_u_error\n");
  std::map<std::string, const run_data*> by_name;
  for (const auto& r : runs) by_name[r.name] = &r;
  for (const auto& p : pairs) {
    const run_data& a = *by_name[p.a];
    const run_data& b = *by_name[p.b];
    std::fprintf(f, "%s,%s,%s,%s,%.6g,%.6g,%.4g,%.4g,%.4g,%.2g,%.4g,%.2g,%.4g,%.2g\n", p.law.c_str(),
                 p.relation.c_str(), p.a.c_str(), p.b.c_str(), p.t0, p.t1, b.effective / a.effective,
                 b.adhesion / a.adhesion, p.value.v, p.error.v, p.value.phi, p.error.phi, p.value.u,
                 p.error.u);
  }
  std::fclose(f);

  // μ(I) points, SI Eq. 5 with SI 8's parameters, and our own fit of (μ_s, μ_m, I_0)
  std::vector<mu_point> points;
  for (const auto& r : runs) {
    const auto p = mu_points(r);
    points.insert(points.end(), p.begin(), p.end());
  }
  f = open_or_throw(out + "/mu_of_i.csv", "w");
  std::fprintf(f, "run,law,z,inertial_number,effective_cohesion,mu,mu_error,mu_paper_fit,mu_cohesionless\n");
  for (const auto& p : points)
    std::fprintf(f, "%s,%s,%.3f,%.5g,%.5g,%.5g,%.2g,%.5g,%.5g\n", p.run.c_str(), p.law.c_str(), p.z,
                 p.inertial, p.cohesion, p.mu, p.mu_error, p.paper, p.cohesionless);
  std::fclose(f);

  // results.md: the tables of docs/paper.md
  std::ostringstream md;
  md << "<!-- results: generated by examples/paper/paper_study" << (quick ? " --quick" : "") << " -->\n";
  md << "### Runs\n\n";
  md << "| run | law | set | N_c [mg] | k_n | Q | N_c^eff [mg] | dt | steps | CPU [s] | steady window | "
        "mean v_x | drift over window | verdict | v^s | ⟨v_x⟩ |\n";
  md << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  double cpu_total = 0;
  for (const auto& r : runs) {
    cpu_total += r.cpu;
    md << "| " << r.name << " | " << r.law << " | " << r.set << " | " << general(r.adhesion, 4) << " | "
       << general(r.stiffness, 3) << " | " << general(r.quality, 3) << " | " << general(r.effective, 4)
       << " | " << general(r.time_step, 3) << " | " << general(double(r.steps), 3) << " | "
       << fixed(r.cpu, 0) << " | " << fixed(r.steady.t0, 0) << "–" << fixed(r.steady.t1, 0) << " | "
       << fixed(r.steady.mean, 3) << " | " << fixed(r.steady.drift, 3) << " ± "
       << fixed(r.steady.drift_error, 3) << " | "
       << (r.steady.arrested ? "arrested" : r.steady.found ? "steady" : "NOT steady") << " | "
       << fixed(r.surface_velocity, 3) << " | " << fixed(r.depth_velocity, 3) << " |\n";
  }
  md << "\nTotal CPU time of the runs: " << fixed(cpu_total, 0) << " s (" << fixed(cpu_total / 60, 1)
     << " min).\n\n";

  md << "### Collapse metric\n\n";
  md << "D_f = max_z |f_A − f_B| / max_z (f_A + f_B)/2 over the bulk slabs of both runs and their "
        "common window, ± jackknife error over the five time sets.\n\n";
  md << "| law | comparison | A | B | window | N_c^eff ratio | N_c ratio | D(v_x) | D(φ) | D(u) |\n";
  md << "|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& p : pairs) {
    const run_data& a = *by_name[p.a];
    const run_data& b = *by_name[p.b];
    md << "| " << p.law << " | " << p.relation << " | " << p.a << " | " << p.b << " | "
       << fixed(p.t0, 0) << "–" << fixed(p.t1, 0) << " | " << fixed(b.effective / a.effective, 2) << " | " << fixed(b.adhesion / a.adhesion, 2) << " | "
       << fixed(p.value.v, 3) << " ± " << fixed(p.error.v, 3) << " | " << fixed(p.value.phi, 3) << " ± "
       << fixed(p.error.phi, 3) << " | " << fixed(p.value.u, 3) << " ± " << fixed(p.error.u, 3) << " |\n";
  }
  md << "\nLargest D of each comparison (± the error of that pair):\n\n";
  md << "| law | comparison | pairs | max D(v_x) | max D(φ) | max D(u) |\n|---|---|---|---|---|---|\n";
  for (const char* law : {"jkr", "dmt"})
    for (const char* rel : {"replica", "same_effective", "same_adhesion", "between_sets"}) {
      int n = 0;
      const pair_result* mv = nullptr;
      const pair_result* mp = nullptr;
      const pair_result* mu = nullptr;
      for (const auto& p : pairs) {
        if (p.law != law || p.relation != rel) continue;
        ++n;
        if (!mv || p.value.v > mv->value.v) mv = &p;
        if (!mp || p.value.phi > mp->value.phi) mp = &p;
        if (!mu || p.value.u > mu->value.u) mu = &p;
      }
      if (n == 0) continue;
      md << "| " << law << " | " << rel << " | " << n << " | " << fixed(mv->value.v, 3) << " ± "
         << fixed(mv->error.v, 3) << " | " << fixed(mp->value.phi, 3) << " ± " << fixed(mp->error.phi, 3)
         << " | " << fixed(mu->value.u, 3) << " ± " << fixed(mu->error.u, 3) << " |\n";
    }

  md << "\n### μ(I, C^eff) against SI Eq. 5\n\n";
  md << "| law | points | I range | C^eff range | μ range | mean μ − SI Eq. 5 (SI 8 fit) | rms | "
        "mean μ − μ(I) (cohesionless fit) | own fit μ_s, μ_m, I_0 (β = 4, α = 0.1) | rms of own fit |\n";
  md << "|---|---|---|---|---|---|---|---|---|---|\n";
  // each law, and both; all points, and those within SI 8's fitted range C^eff <= 0.09
  for (const char* law : {"jkr", "dmt", "all"})
    for (const double c_max : {std::numeric_limits<double>::infinity(), 0.09}) {
    std::vector<mu_point> p;
    for (const auto& x : points)
      if ((std::string(law) == "all" || x.law == law) && x.cohesion <= c_max) p.push_back(x);
    if (p.empty()) continue;
    double i0 = 1e300, i1 = -1e300, c0 = 1e300, c1 = -1e300, m0 = 1e300, m1 = -1e300;
    double dev = 0, dry = 0;
    std::size_t n_dev = 0;
    for (const auto& x : p) {
      i0 = std::min(i0, x.inertial); i1 = std::max(i1, x.inertial);
      c0 = std::min(c0, x.cohesion); c1 = std::max(c1, x.cohesion);
      m0 = std::min(m0, x.mu); m1 = std::max(m1, x.mu);
      dry += (x.mu - x.cohesionless) / double(p.size());
      if (!std::isnan(x.paper)) { dev += x.mu - x.paper; ++n_dev; }
    }
    std::size_t used = 0;
    const double rms = rms_of(cohesive::cohesive_mu_of_i<double>::paper_fit(), p, &used);
    const mu_fit own = fit_mu(p);
    md << "| " << law << (std::isinf(c_max) ? "" : ", C^eff ≤ 0.09") << " | " << p.size() << " ("
       << used << " in the domain) | " << fixed(i0, 3) << "–"
       << fixed(i1, 3) << " | " << fixed(c0, 3) << "–" << fixed(c1, 3) << " | " << fixed(m0, 3) << "–"
       << fixed(m1, 3) << " | " << fixed(n_dev > 0 ? dev / double(n_dev) : 0.0, 3) << " | " << fixed(rms, 3)
       << " | " << fixed(dry, 3) << " | " << fixed(own.law.base.static_friction, 2) << ", "
       << fixed(own.law.base.limit_friction, 2) << ", " << fixed(own.law.base.reference_inertial, 2)
       << " | " << fixed(own.rms, 3) << " |\n";
    }

  // the R² map over (a, b) (exponent_fit.hpp) with v^s and ⟨v_x⟩ as the two observables
  md << "\n### Exponents of N_c^eff: the R² map\n\n";
  md << "| law | records | observables | best (a, b) | R² at best | R² at the paper's (a, b) | "
        "best b at the paper's a (R²) |\n";
  md << "|---|---|---|---|---|---|---|\n";
  for (const char* law : {"jkr", "dmt"}) {
    std::vector<cohesive::flow_record<double>> records;
    for (const auto& r : runs)
      if (r.law == law && !r.steady.arrested && r.surface_velocity > 0 && r.depth_velocity > 0)
        records.push_back({r.adhesion, r.stiffness, r.quality, 1.0, r.surface_velocity, r.depth_velocity});
    if (records.size() < 3) {
      std::remove((out + "/r2_map_" + law + ".csv").c_str());  // none left from an earlier analysis
      md << "| " << law << " | " << records.size() << " flowing | v^s, ⟨v_x⟩ | not mapped: fewer than 3 "
         << "flowing runs | | | |\n";
      continue;
    }
    std::vector<double> a_values, b_values;
    for (int k = 0; k <= 40; ++k) {
      a_values.push_back(0.025 * k);
      b_values.push_back(0.025 * k);
    }
    const auto e = exponents_of(law);
    const auto map = cohesive::fit_adhesion_exponents(records, a_values, b_values, e.length_power);
    const auto at_paper =
        cohesive::fit_adhesion_exponents(records, {e.a}, {e.b}, e.length_power).best_r2;
    f = open_or_throw(out + "/r2_map_" + law + ".csv", "w");
    std::fprintf(f, "a,b,combined_r2\n");
    for (std::size_t i = 0; i < a_values.size(); ++i)
      for (std::size_t j = 0; j < b_values.size(); ++j)
        std::fprintf(f, "%.4g,%.4g,%.6g\n", a_values[i], b_values[j],
                     map.combined_r2(Eigen::Index(i), Eigen::Index(j)));
    std::fclose(f);
    // the map's maximum is a ridge where these runs cannot tell (a, b) apart: its b at the paper's a
    const auto along = cohesive::fit_adhesion_exponents(records, {e.a}, b_values, e.length_power);
    md << "| " << law << " | " << records.size() << " | v^s, ⟨v_x⟩ | (" << fixed(map.best_a, 3) << ", "
       << fixed(map.best_b, 3) << ") | " << fixed(map.best_r2, 3) << " | " << fixed(at_paper, 3)
       << " at (" << fixed(e.a, 3) << ", " << fixed(e.b, 3) << ") | " << fixed(along.best_b, 3) << " ("
       << fixed(along.best_r2, 3) << ") |\n";
  }
  std::FILE* m = open_or_throw(out + "/results.md", "w");
  std::fputs(md.str().c_str(), m);
  std::fclose(m);
  std::fputs(md.str().c_str(), stdout);

  // the plumbing check: every file parses, every run has a window and a verdict
  for (const char* name : {"runs.csv", "collapse.csv", "profiles.csv", "mu_of_i.csv"}) {
    const table t = read_table(out + "/" + name);
    if (t.rows.empty()) {
      std::fprintf(stderr, "paper_study: %s is empty\n", name);
      ++problems;
    }
  }
  const table t = read_table(out + "/runs.csv");
  for (std::size_t k = 0; k < t.rows.size(); ++k) {
    const double verdict = t.number(k, "steady");
    if (!(verdict == 0 || verdict == 1) || !(t.number(k, "window_end") > t.number(k, "window_start"))) {
      std::fprintf(stderr, "paper_study: run %s has no steady-state verdict\n", t.text(k, "name").c_str());
      ++problems;
    }
  }
  return problems;
}

void usage() {
  std::puts(
      "paper_study [--quick] [--law jkr|dmt|all] [--reuse] [--analyse-only] [--check] OUT\n"
      "  runs the documented study of docs/paper.md (2D incline flows, Hookean-JKR and\n"
      "  Hertzian-DMT) into OUT/runs/NAME/ and writes the analysis into OUT/\n"
      "  --quick         a plumbing run of seconds (small scene, short runs, three runs a law)\n"
      "  --law L         only the runs of one law (jkr or dmt)\n"
      "  --reuse         skip a run whose OUT/runs/NAME/summary.csv exists\n"
      "  --analyse-only  no runs: analyse what OUT/runs holds\n"
      "  --check         exit status: every output exists and parses, every run has a verdict\n"
      "  exploring (not the documented study): --runs NAME,NAME  --jkr-effective X\n"
      "  --dmt-effective X  --slope DEG  --time T");
}

}  // namespace

int main(int argc, char** argv) {
  try {
    bool quick = false, reuse = false, check = false, analyse_only = false;
    std::string law = "all", only, out;
    double jkr_eff = default_jkr_effective, dmt_eff = default_dmt_effective, slope = 0, duration = 0;
    for (int a = 1; a < argc; ++a) {
      const std::string k = argv[a];
      if (k == "--help" || k == "-h") { usage(); return 0; }
      else if (k == "--quick") quick = true;
      else if (k == "--reuse") reuse = true;
      else if (k == "--check") check = true;
      else if (k == "--analyse-only") analyse_only = true;
      else if (k == "--jkr-effective" && a + 1 < argc) jkr_eff = std::stod(argv[++a]);
      else if (k == "--dmt-effective" && a + 1 < argc) dmt_eff = std::stod(argv[++a]);
      else if (k == "--slope" && a + 1 < argc) slope = std::stod(argv[++a]);
      else if (k == "--time" && a + 1 < argc) duration = std::stod(argv[++a]);
      else if (k == "--runs" && a + 1 < argc) only = "," + std::string(argv[++a]) + ",";
      else if (k == "--law") {
        if (a + 1 >= argc) throw std::invalid_argument("--law needs jkr, dmt or all");
        law = argv[++a];
      } else if (!k.empty() && k[0] == '-') throw std::invalid_argument("unknown option " + k);
      else out = k;
    }
    if (out.empty()) { usage(); return 2; }
    if (law != "all" && law != "jkr" && law != "dmt") throw std::invalid_argument("--law: jkr, dmt or all");
    study_scene st = quick ? quick_scene() : full_scene();
    if (slope > 0) st.scene.slope_degrees = slope;
    if (duration > 0) st.duration = duration;
    std::vector<run_spec> specs;
    for (const auto& s : study_runs(quick, jkr_eff, dmt_eff))
      if ((law == "all" || s.law == law) && (only.empty() || only.find("," + s.name + ",") != std::string::npos))
        specs.push_back(s);
    make_directory(out + "/runs");
    if (!analyse_only)
      for (const auto& s : specs) {
        const std::string dir = out + "/runs/" + s.name;
        if (reuse && file_exists(dir + "/summary.csv")) {
          std::printf("# %s: reused\n", s.name.c_str());
          continue;
        }
        run_one(s, st, dir);
      }
    const int problems = analyse(out, st, specs, quick);
    if (check) {
      std::printf("# check %s (%d problems)\n", problems == 0 ? "passed" : "FAILED", problems);
      return problems == 0 ? 0 : 1;
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "paper_study: %s\n", e.what());
    return 2;
  }
}
