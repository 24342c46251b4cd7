// examples/laws_table.cpp: the derived quantities of the three normal laws for the paper's
// typical parameters, and the CSV files behind docs/models.md.
//
//   laws_table [output_directory]      (default ".")
//
// Units: d = 1 (particle diameter), m = 1 (mass of ONE particle), g = 1. Forces are then in
// mg, lengths in d, times in sqrt(d/g), velocities in sqrt(gd), energies in mgd. Two identical
// particles collide, so m_eff = m/2 (docs/conventions.md).
//
// Parameters (docs/models.md, the table at the top; SI Figs. S5 and S6):
//   Hookean-JKR             k_n = 2e5 mg/d,        N_c = 100 mg, Q = 10
//   Hertzian-DMT            k_n = 1e6 mg/d^{3/2},  N_c = 100 mg, Q = 10
//   hysteretic Hookean-DMT  k_n = 2e5 mg/d, k'_n = 2 k_n, N_c = 100 mg, Q = 0.94
//
// Files written:
//   fig_s1_jkr_hooke.csv             Fig. S1 analogue: k_n δ, −sqrt(4 N_c k_n δ), total; / N_c
//   fig_s1_dmt_hertz.csv             Fig. S1: k_n δ^{3/2}, −N_c, total; / N_c, against δ/δ_eq
//   fig_s1_dmt_hooke_hysteretic.csv  the three lines of Fig. S2 and one clipped unloading curve
//   hysteretic_loop.csv              a quasi-static path through Fig. S2's points A…J and on to
//                                    separation: δ, N, branch, segment, point letter
#include <cohesive/dmt_hertz.hpp>
#include <cohesive/dmt_hooke_hysteretic.hpp>
#include <cohesive/jkr_hooke.hpp>

#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace {

namespace fs = std::filesystem;
using cohesive::dmt_hertz;
using cohesive::dmt_hooke_hysteretic;
using cohesive::hysteretic_branch;
using cohesive::jkr_hooke;

// ---- units and parameters -----------------------------------------------------------------
constexpr double diameter = 1.0;       // d
constexpr double particle_mass = 1.0;  // m, one particle
constexpr double gravity = 1.0;        // g
constexpr double mg = particle_mass * gravity;
constexpr double effective_mass = particle_mass / 2;  // two identical particles
const double reference_velocity = std::sqrt(gravity * diameter);  // sqrt(gd)

constexpr double jkr_stiffness = 2e5 * mg / diameter;
constexpr double jkr_adhesion = 100 * mg;
constexpr double jkr_q = 10;

const double hertz_stiffness = 1e6 * mg / std::pow(diameter, 1.5);
constexpr double hertz_adhesion = 100 * mg;
constexpr double hertz_q = 10;

constexpr double hyst_stiffness = 2e5 * mg / diameter;
constexpr double hyst_unloading_stiffness = 2 * hyst_stiffness;
constexpr double hyst_adhesion = 100 * mg;
constexpr double hyst_q = 0.94;

constexpr double not_applicable = std::numeric_limits<double>::quiet_NaN();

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

void print_rule() {
  std::printf("%s\n", std::string(112, '-').c_str());
}

void print_value(double v) {
  if (std::isnan(v))
    std::printf(" %15s", "n/a");
  else
    std::printf(" %15.6g", v);
}

void print_row(const char* name, const char* unit, double jkr, double hertz, double hyst) {
  std::printf("%-48s %-16s", name, unit);
  print_value(jkr);
  print_value(hertz);
  print_value(hyst);
  std::printf("\n");
}

const char* branch_name(hysteretic_branch b) {
  switch (b) {
    case hysteretic_branch::loading: return "loading";
    case hysteretic_branch::unloading: return "unloading";
    case hysteretic_branch::adhesive: return "adhesive";
  }
  return "?";
}

// ---- the table ----------------------------------------------------------------------------
void print_table(const jkr_hooke<>& jkr, const dmt_hertz<>& hertz,
                 const dmt_hooke_hysteretic<>& hyst) {
  const double v = reference_velocity;
  std::printf(
      "Derived quantities of the three normal laws. Units: d = m = g = 1 (force mg, length d,\n"
      "time sqrt(d/g), energy mgd); m is the mass of one of two identical particles, m_eff = m/2.\n"
      "v_ref = sqrt(gd) is the impact speed used where a quantity depends on it. A unit written\n"
      "'a; b' is a for the Hookean laws and b for the Hertzian law.\n\n");
  print_rule();
  std::printf("%-48s %-16s %15s %15s %15s\n", "quantity", "unit", "Hookean-JKR", "Hertzian-DMT",
              "hyst. Hooke-DMT");
  print_rule();
  print_row("stiffness k_n", "mg/d; mg/d^1.5", jkr.stiffness(), hertz.stiffness(),
            hyst.loading_stiffness());
  print_row("unloading stiffness k'_n", "mg/d", not_applicable, not_applicable,
            hyst.unloading_stiffness());
  print_row("adhesion N_c", "mg", jkr.adhesion(), hertz.adhesion(), hyst.adhesion());
  print_row("quality factor Q (input)", "1", jkr_q, hertz_q, hyst_q);
  print_row("damping gamma_n implied by Q", "(g/d)^.5; g^.5/d", jkr.damping(), hertz.damping(),
            hyst.damping());
  print_row("quality factor Q (read back)", "1", jkr.quality_factor(particle_mass),
            hertz.quality_factor(particle_mass), hyst.quality_factor(particle_mass));
  print_rule();
  print_row("equilibrium overlap delta_eq (hyst.: N_c/k_n)", "d", jkr.equilibrium_overlap(),
            hertz.equilibrium_overlap(), hyst.equilibrium_overlap());
  print_row("pull-off force (largest tension)", "mg", jkr.pull_off_force(),
            hertz.pull_off_force(), hyst.pull_off_force());
  print_row("overlap at the pull-off force", "d", jkr.pull_off_overlap(),
            hertz.pull_off_overlap(), hyst.pull_off_overlap());
  print_row("well depth (work to separate from rest)", "mgd", jkr.well_depth(),
            hertz.well_depth(), hyst.well_depth());
  print_row("well depth / (N_c delta_eq)", "1",
            jkr.well_depth() / (jkr.adhesion() * jkr.equilibrium_overlap()),
            hertz.well_depth() / (hertz.adhesion() * hertz.equilibrium_overlap()),
            hyst.well_depth() / (hyst.adhesion() * hyst.equilibrium_overlap()));
  print_row("linearised angular frequency omega", "(g/d)^.5",
            jkr.linearised_frequency(particle_mass), hertz.linearised_frequency(particle_mass),
            hyst.linearised_frequency(particle_mass));
  print_row("restitution for N_c -> 0 (closed form)", "1",
            jkr.restitution_without_adhesion(particle_mass), not_applicable,
            hyst.restitution_without_adhesion(particle_mass));
  print_row("contact time (N_c -> 0; Hertz: N_c = 0, v_ref)", "(d/g)^.5",
            jkr.contact_time(particle_mass), hertz.contact_time(particle_mass, v),
            hyst.contact_time(particle_mass));
  print_row("max overlap, undamped impact at v_ref", "d", jkr.max_overlap(particle_mass, v),
            hertz.max_overlap(particle_mass, v), hyst.max_overlap(particle_mass, v));
  const double dt_jkr = jkr.recommended_time_step(particle_mass, v);
  const double dt_hertz = hertz.recommended_time_step(particle_mass, v);
  const double dt_hyst = hyst.recommended_time_step(particle_mass, v);
  print_row("recommended time step (at v_ref)", "(d/g)^.5", dt_jkr, dt_hertz, dt_hyst);
  print_row("recommended time step (v = 0)", "(d/g)^.5", jkr.recommended_time_step(particle_mass),
            hertz.recommended_time_step(particle_mass), hyst.recommended_time_step(particle_mass));
  print_row("contact time / time step", "1", jkr.contact_time(particle_mass) / dt_jkr,
            hertz.contact_time(particle_mass, v) / dt_hertz,
            hyst.contact_time(particle_mass) / dt_hyst);
  print_row("omega * time step", "1", jkr.linearised_frequency(particle_mass) * dt_jkr,
            hertz.linearised_frequency(particle_mass) * dt_hertz,
            hyst.linearised_frequency(particle_mass) * dt_hyst);
  print_rule();
  const double point_c = hyst.adhesion() / (hyst.unloading_stiffness() - hyst.loading_stiffness());
  print_row("point C: delta_C = N_c/(k'_n - k_n)", "d", not_applicable, not_applicable, point_c);
  for (double f : {0.5, 1.0, 2.0}) {
    char name[64];
    std::snprintf(name, sizeof name, "pull-off force after delta_max = %.1f delta_C", f);
    print_row(name, "mg", not_applicable, not_applicable, hyst.pull_off_force(f * point_c));
  }
  for (double f : {0.5, 2.0}) {
    char name[64];
    std::snprintf(name, sizeof name, "delta_min after delta_max = %.1f delta_C", f);
    print_row(name, "d", not_applicable, not_applicable, hyst.minimum_overlap(f * point_c));
  }
  print_rule();
  std::printf(
      "hysteretic law: no unique equilibrium; N_c/k_n is the rest point after deep loading, its\n"
      "omega is that of an unloading/reloading line (slope k'_n). Hertzian-DMT: no closed-form\n"
      "restitution (the dashpot grows as sqrt(delta)); its time step is taken at the deepest\n"
      "overlap of an impact at the given speed.\n\n");
}

// ---- Fig. S1 curves -----------------------------------------------------------------------
constexpr int curve_points = 400;
constexpr double curve_extent = 2.0;  // δ/δ_eq from 0 to 2

/// Hookean-JKR analogue of Fig. S1: elastic k_n δ, adhesive −sqrt(4 N_c k_n δ), total; / N_c.
/// Returns the largest |total − (elastic + adhesive)| / N_c as a check of the header.
double write_jkr_curve(const jkr_hooke<>& law, const fs::path& path) {
  csv out(path);
  std::fprintf(out.file, "overlap,overlap_over_equilibrium,elastic_over_adhesion,"
                         "adhesive_over_adhesion,total_over_adhesion\n");
  const double eq = law.equilibrium_overlap(), nc = law.adhesion(), k = law.stiffness();
  double worst = 0;
  for (int i = 0; i <= curve_points; ++i) {
    const double x = curve_extent * i / curve_points;
    const double delta = x * eq;
    const double elastic = delta > 0 ? k * delta : 0.0;
    const double adhesive = delta > 0 ? -std::sqrt(4 * nc * k * delta) : 0.0;
    const double total = law.elastic_force(delta);
    worst = std::fmax(worst, std::fabs(total - (elastic + adhesive)) / nc);
    std::fprintf(out.file, "%.10g,%.10g,%.10g,%.10g,%.10g\n", delta, x, elastic / nc,
                 adhesive / nc, total / nc);
  }
  return worst;
}

/// Fig. S1 (Hertzian-DMT): elastic k_n δ^{3/2}, adhesive −N_c, total; / N_c against δ/δ_eq.
double write_hertz_curve(const dmt_hertz<>& law, const fs::path& path) {
  csv out(path);
  std::fprintf(out.file, "overlap,overlap_over_equilibrium,elastic_over_adhesion,"
                         "adhesive_over_adhesion,total_over_adhesion\n");
  const double eq = law.equilibrium_overlap(), nc = law.adhesion(), k = law.stiffness();
  double worst = 0;
  for (int i = 0; i <= curve_points; ++i) {
    const double x = curve_extent * i / curve_points;
    const double delta = x * eq;
    const double elastic = delta > 0 ? k * std::pow(delta, 1.5) : 0.0;
    const double adhesive = delta > 0 ? -nc : 0.0;
    const double total = law.elastic_force(delta);
    worst = std::fmax(worst, std::fabs(total - (elastic + adhesive)) / nc);
    std::fprintf(out.file, "%.10g,%.10g,%.10g,%.10g,%.10g\n", delta, x, elastic / nc,
                 adhesive / nc, total / nc);
  }
  return worst;
}

/// The three lines of Fig. S2 against δ/(N_c/k_n), and the law's force when unloading from
/// δ_max = 2 δ_C (history set by loading to δ_max first).
void write_hysteretic_curve(const dmt_hooke_hysteretic<>& law, const fs::path& path) {
  csv out(path);
  std::fprintf(out.file, "overlap,overlap_over_scale,loading_over_adhesion,"
                         "adhesive_over_adhesion,unloading_line_over_adhesion,"
                         "unloading_from_2_delta_c_over_adhesion\n");
  const double nc = law.adhesion(), k = law.loading_stiffness(), kp = law.unloading_stiffness();
  const double scale = nc / k;
  const double delta_max = 2 * nc / (kp - k);
  dmt_hooke_hysteretic<>::history_type h{};
  (void)law.force(delta_max, 0.0, effective_mass, h);  // load to δ_max: h holds δ_0
  const double offset = (1 - k / kp) * delta_max;
  for (int i = 0; i <= curve_points; ++i) {
    const double delta = 3.0 * scale * i / curve_points;
    const bool touching = delta > 0;
    const double unloading = delta <= delta_max ? law.elastic_force(delta, h) : k * delta;
    std::fprintf(out.file, "%.10g,%.10g,%.10g,%.10g,%.10g,%.10g\n", delta, delta / scale,
                 touching ? k * delta / nc : 0.0, touching ? (k * delta - nc) / nc : 0.0,
                 kp * (delta - offset) / nc, (touching ? unloading : 0.0) / nc);
  }
}

// ---- Fig. S2 loop -------------------------------------------------------------------------
struct waypoint {
  const char* letter;
  double overlap;
  double expected_force;            // closed form, independent of the kernel
  const char* expected_branch;      // the line the point lies on ("none" out of contact)
};

/// Quasi-static (δ̇ = 0) path A B C D E F E H G I J D K L A through the points of Fig. S2,
/// every segment sampled with `steps` equal δ steps. Returns the work done on the contact,
/// ∫ N dδ, from first touch to separation (= the energy the law dissipated).
double write_hysteretic_loop(const dmt_hooke_hysteretic<>& law, const fs::path& path) {
  const double k = law.loading_stiffness(), kp = law.unloading_stiffness(), nc = law.adhesion();
  const double c = nc / (kp - k);  // δ_C: point C
  const double e = 2.0 * c;        // first δ_max (E)
  const double f = 1.6 * c;        // partial unloading (F), above δ_min(E) = E − δ_C
  const double hh = 2.8 * c;       // new δ_max (H)
  const double g = law.minimum_overlap(hh);  // G: the unloading line from H meets the adhesive
  const double i = 0.5 * c;                   // I: turning point on the adhesive line
  const double j = (1 - k / kp) * i + nc / kp;  // J: zero force on the reloading line from I
  const double d = law.reloading_overlap(i);    // D: reloading from I meets the loading line
  const double kk = 2.4 * c;                    // K: beyond D on the loading line
  const double l = law.minimum_overlap(kk);     // L: unloading from K meets the adhesive line

  const std::vector<waypoint> path_points = {
      {"A", 0.0, 0.0, "none"},
      {"B", 0.5 * c, k * 0.5 * c, "loading"},
      {"C", c, k * c, "loading"},
      {"D", d, k * d, "loading"},
      {"E", e, k * e, "loading"},
      {"F", f, kp * (f - (1 - k / kp) * e), "unloading"},
      {"E", e, k * e, "unloading|loading"},  // corner: the reloading line ends at E
      {"H", hh, k * hh, "loading"},
      {"G", g, k * g - nc, "unloading|adhesive"},  // corner: the unloading line meets the adhesive
      {"I", i, k * i - nc, "adhesive"},
      {"J", j, 0.0, "unloading"},
      {"D", d, k * d, "unloading|loading"},  // corner: the reloading line meets the loading line
      {"K", kk, k * kk, "loading"},
      {"L", l, k * l - nc, "unloading|adhesive"},  // corner
      {"A", 0.0, 0.0, "none"},  // contact lost: force 0, history erased
  };
  constexpr int steps = 100;

  csv out(path);
  std::fprintf(out.file, "step,overlap,overlap_over_delta_c,force,force_over_adhesion,"
                         "unloading_offset,branch,segment,point\n");
  dmt_hooke_hysteretic<>::history_type h{};
  int step = 0;
  double work = 0;
  double previous_overlap = 0, previous_force = 0;

  auto record = [&](double overlap, const std::string& segment, const char* letter) {
    const bool touching = overlap > 0;
    const char* branch = touching ? branch_name(law.branch(overlap, h)) : "none";
    // The force on the contact just before it breaks (the one-sided limit at δ → 0+), so that
    // the work of the last step is counted along the adhesive line.
    const double limit = law.elastic_force(std::numeric_limits<double>::min(), h);
    const double force = law.force(overlap, 0.0, effective_mass, h);
    const double integrand_end = touching ? force : limit;
    if (step > 0) work += 0.5 * (previous_force + integrand_end) * (overlap - previous_overlap);
    std::fprintf(out.file, "%d,%.10g,%.10g,%.10g,%.10g,%.10g,%s,%s,%s\n", step, overlap,
                 overlap / c, force, force / nc, h.unloading_offset, branch, segment.c_str(),
                 letter);
    previous_overlap = overlap;
    previous_force = force;
    ++step;
    return std::make_pair(force, std::string(branch));
  };

  std::printf("Hysteretic Hookean-DMT: quasi-static path through the points of Fig. S2\n"
              "(delta_C = N_c/(k'_n - k_n) = %.6g d; points K, L continue past J/D to separation)\n",
              c);
  std::printf("%-6s %-8s %14s %14s %14s  %-10s %-18s\n", "point", "segment", "delta/delta_C",
              "N/N_c", "expected", "branch", "expected");
  double worst = 0;
  int branch_mismatches = 0;
  auto report = [&](const waypoint& p, const std::string& segment,
                    const std::pair<double, std::string>& got) {
    worst = std::fmax(worst, std::fabs(got.first - p.expected_force) / nc);
    // At a corner (two lines meet) either name is right; `expected` lists both.
    const std::string expected = p.expected_branch;
    const bool ok = got.second == expected || expected.find(got.second + "|") == 0 ||
                    (expected.size() > got.second.size() &&
                     expected.compare(expected.size() - got.second.size() - 1, std::string::npos,
                                      "|" + got.second) == 0);
    if (!ok) ++branch_mismatches;
    std::printf("%-6s %-8s %14.6g %14.6g %14.6g  %-10s %-18s %s\n", p.letter, segment.c_str(),
                p.overlap / c, got.first / nc, p.expected_force / nc, got.second.c_str(),
                p.expected_branch, ok ? "ok" : "MISMATCH");
  };
  report(path_points.front(), "start", record(0.0, "start", path_points.front().letter));
  for (std::size_t n = 1; n < path_points.size(); ++n) {
    const waypoint& from = path_points[n - 1];
    const waypoint& to = path_points[n];
    const std::string segment = std::string(from.letter) + "-" + to.letter;
    for (int s = 1; s <= steps; ++s) {
      const double overlap =
          s == steps ? to.overlap : from.overlap + (to.overlap - from.overlap) * s / steps;
      const auto got = record(overlap, segment, s == steps ? to.letter : "");
      if (s == steps) report(to, segment, got);
    }
  }
  std::printf("largest |N - expected| / N_c at the points: %.3g; branch mismatches: %d\n", worst,
              branch_mismatches);
  return work;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const fs::path dir = argc > 1 ? fs::path(argv[1]) : fs::path(".");
    fs::create_directories(dir);

    const auto jkr = jkr_hooke<>::from_quality_factor(jkr_stiffness, jkr_adhesion, jkr_q,
                                                      particle_mass);
    const auto hertz = dmt_hertz<>::from_quality_factor(hertz_stiffness, hertz_adhesion, hertz_q,
                                                        particle_mass);
    const auto hyst = dmt_hooke_hysteretic<>::from_quality_factor(
        hyst_stiffness, hyst_unloading_stiffness, hyst_adhesion, hyst_q, particle_mass);

    print_table(jkr, hertz, hyst);

    const fs::path jkr_csv = dir / "fig_s1_jkr_hooke.csv";
    const fs::path hertz_csv = dir / "fig_s1_dmt_hertz.csv";
    const fs::path hyst_csv = dir / "fig_s1_dmt_hooke_hysteretic.csv";
    const fs::path loop_csv = dir / "hysteretic_loop.csv";
    const double jkr_check = write_jkr_curve(jkr, jkr_csv);
    const double hertz_check = write_hertz_curve(hertz, hertz_csv);
    write_hysteretic_curve(hyst, hyst_csv);
    const double work = write_hysteretic_loop(hyst, loop_csv);
    std::printf("energy dissipated over the path (work done on the contact, trapezoid rule): "
                "%.6g mgd = %.6g N_c^2/k_n\n\n",
                work, work / (hyst.adhesion() * hyst.adhesion() / hyst.loading_stiffness()));
    std::printf("Fig. S1 curves: largest |total - (elastic + adhesive)| / N_c: Hookean-JKR %.3g, "
                "Hertzian-DMT %.3g\n",
                jkr_check, hertz_check);

    std::printf("CSV files written:\n");
    for (const fs::path& p : {jkr_csv, hertz_csv, hyst_csv, loop_csv})
      std::printf("  %s\n", fs::absolute(p).lexically_normal().string().c_str());
    return 0;
  } catch (const std::exception& ex) {
    std::fprintf(stderr, "laws_table: %s\n", ex.what());
    return 1;
  }
}
