// benchmarks/timestep_study.cpp: how large a time step an explicit DEM integrator can take
// before it gets a cohesive binary collision wrong.
//
//   timestep_study [--quick] [--out DIR]
//
// The scheme is velocity Verlet in the kick-drift-kick form of LAMMPS's fix nve, with the
// damping evaluated at the half-step velocity (the velocity the particles carry when the force
// is computed), as most DEM codes do:
//     u_{n+1/2} = u_n + (dt/2) a_n
//     δ_{n+1}   = δ_n + dt u_{n+1/2}
//     a_{n+1}   = −N(δ_{n+1}, u_{n+1/2}, m_eff, h) / m_eff     (law.force, updating h)
//     u_{n+1}   = u_{n+1/2} + (dt/2) a_{n+1}
// with u = δ̇ (> 0 approaching), N > 0 repulsive, N = 0 and h reset for δ ≤ 0. The contact starts
// at δ_0 = 0, u_0 = v (a_0 = 0) and ends at the first step with δ ≤ 0: the rebound speed is
// −u there (= −u_{n+1/2}, no force acts outside contact), the contact time the number of steps
// times dt. The pair is called stuck when the receding half-step velocity turns round (u_{n+1/2}
// ≥ 0 after being < 0) inside the contact, the criterion the exact solver uses, unless it then
// separates within 20 t_el (a "late escape", counted; the DEM outcome wins).
//
// dt = t_el/N for N = 5 … 2000, with t_el = π sqrt(m_eff/k_max), the half period of the law's
// stiffest spring (math.hpp): k_n for the Hookean-JKR law, k'_n for the hysteretic law, and for
// the Hertzian-DMT law (3/2) k_n sqrt(δ*) at δ* = max_overlap(m, v*), v* the largest impact speed
// of the test (the characteristic velocity a DEM user would pass to recommended_time_step).
// Measured, for each law (hysteretic: k'_n/k_n = 2) and Q:
//   - restitution error |e_V/e − 1| at v = 2 v_c and 10 v_c (e from collide, tolerance 1e-12);
//   - outcome errors: impact speeds, of 24 log-spaced in [v_c/2, 2 v_c] (v_c itself excluded: the
//     nearest are 2.9% away), where Verlet's outcome differs from the exact one (v* = 2 v_c);
//   - v_c error |v_c,V/v_c − 1|, v_c,V by bisection (in log v, 40 halvings) on Verlet's outcome at
//     a fixed dt (v* = 2 v_c); v_c from critical_velocity (relative 1e-10, tolerance 1e-12);
//   - CPU time of one Verlet collision at 2 v_c (median of 5) and of the bisection.
// From it the smallest N (on the ladder, with every larger N also passing) meeting 1% and 0.1%
// in restitution and v_c, and a check of the library's recommended_time_step, min(t_el/50,
// 0.1/γ_rate), at the same v*: the errors at that dt and a verdict.
//
// Natural units as in work_precision.cpp (m = k_n = 1, δ_eq = 1 or N_c/k_n = 1).
// Output: tables on stdout, DIR/collision_timestep.csv (default DIR "."); the plot is
// docs/plots/collision_timestep.gp. --quick: Q = 10 only, N in {10, 50, 200}.
#include <cohesive/collision.hpp>

#include <time.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

namespace {

using cohesive::collision_options;
using cohesive::critical_velocity_options;

double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

constexpr double particle_mass = 1.0;
constexpr double effective_mass = particle_mass / 2;
const double pi = std::acos(-1.0);

// ---- the laws, their t_el and the library's dt ----------------------------------------------
using jkr = cohesive::jkr_hooke<double>;
using dmt = cohesive::dmt_hertz<double>;
using hyst = cohesive::dmt_hooke_hysteretic<double>;

jkr make(const jkr*, double q) { return jkr::from_quality_factor(1.0, 0.25, q, particle_mass); }
dmt make(const dmt*, double q) { return dmt::from_quality_factor(1.0, 1.0, q, particle_mass); }
hyst make(const hyst*, double q) {
  return hyst::from_quality_factor(1.0, 2.0, 1.0, q, particle_mass);
}

const char* name(const jkr*) { return "jkr_hooke"; }
const char* name(const dmt*) { return "dmt_hertz"; }
const char* name(const hyst*) { return "hysteretic_r2"; }

double elastic_half_period(const jkr& l, double) {
  return pi * std::sqrt(effective_mass / l.max_stiffness());
}
double elastic_half_period(const hyst& l, double) {
  return pi * std::sqrt(effective_mass / l.max_stiffness());
}
double elastic_half_period(const dmt& l, double v) {
  return pi * std::sqrt(effective_mass / l.stiffness_at(l.max_overlap(particle_mass, v)));
}

// ---- velocity Verlet ---------------------------------------------------------------------------
struct verlet_outcome {
  bool stuck = false;
  bool late_escape = false;   // separated after a turning point inside the contact
  double restitution = 0;
  double contact_time = 0;
  unsigned long steps = 0;
};

template <class Law>
verlet_outcome verlet(const Law& law, double v, double dt, double late_window) {
  typename Law::history_type h{};
  double x = 0, u = v, a = 0;
  verlet_outcome out;
  bool receding = false, turned = false;
  double t_turn = 0;
  const unsigned long max_steps = 100000000UL;
  for (unsigned long n = 1; n <= max_steps; ++n) {
    const double u_half = u + 0.5 * dt * a;
    x += dt * u_half;
    const double force = law.force(x, u_half, effective_mass, h);  // 0 (and h reset) for x <= 0
    a = -force / effective_mass;
    u = u_half + 0.5 * dt * a;
    const double t = static_cast<double>(n) * dt;
    if (!(x > 0)) {
      out.stuck = false;
      out.late_escape = turned;
      out.restitution = -u / v;
      out.contact_time = t;
      out.steps = n;
      return out;
    }
    if (u_half < 0) receding = true;
    if (receding && !turned && u_half >= 0) {
      turned = true;
      t_turn = t;
    }
    if (turned && t - t_turn > late_window) {
      out.stuck = true;
      out.contact_time = std::numeric_limits<double>::infinity();
      out.steps = n;
      return out;
    }
  }
  out.stuck = true;
  out.contact_time = std::numeric_limits<double>::infinity();
  out.steps = max_steps;
  return out;
}

// v_c of the Verlet scheme at a fixed dt by bisection in log v; 0 / +inf when no switch is found
// within [v_c/1000, 1000 v_c].
template <class Law>
double verlet_critical_velocity(const Law& law, double vc_exact, double dt, double late_window,
                                unsigned long& late_escapes) {
  double lo = vc_exact / 4, hi = vc_exact * 4;
  auto stuck_at = [&](double v) {
    const verlet_outcome o = verlet(law, v, dt, late_window);
    if (o.late_escape) ++late_escapes;
    return o.stuck;
  };
  int expand = 0;
  while (!stuck_at(lo)) {
    lo /= 4;
    if (++expand > 5) return 0.0;
  }
  expand = 0;
  while (stuck_at(hi)) {
    hi *= 4;
    if (++expand > 5) return std::numeric_limits<double>::infinity();
  }
  for (int it = 0; it < 40; ++it) {
    const double mid = std::sqrt(lo * hi);
    (stuck_at(mid) ? lo : hi) = mid;
  }
  return std::sqrt(lo * hi);
}

struct measurement {
  std::string law;
  double q = 0;
  std::string kind;          // "ladder" or "library"
  double n = 0;              // t_el(v*)/dt for the v_c and outcome tests (v* = 2 v_c)
  double dt_over_tel = 0;
  double rest_err_2 = 0, rest_err_10 = 0, vc_err = 0;
  int mismatches = 0;
  unsigned long late_escapes = 0;
  double cpu_collision = 0, cpu_bisection = 0;
  double vc_verlet = 0;
};

double rel_err(double a, double b) {
  if (std::isinf(a) || std::isinf(b)) return a == b ? 0.0 : std::numeric_limits<double>::infinity();
  return std::fabs(a / b - 1);
}

template <class Law>
void study(double q, const std::vector<double>& ladder, std::vector<measurement>& rows) {
  const Law law = make(static_cast<const Law*>(nullptr), q);
  const char* lname = name(static_cast<const Law*>(nullptr));
  critical_velocity_options co;
  co.relative_tolerance = 1e-10;
  co.integration_tolerance = 1e-12;
  const double vc = cohesive::critical_velocity(law, particle_mass, co).value;
  if (!(vc > 0) || std::isinf(vc)) {
    std::printf("## %s Q = %g: no finite v_c (%g); skipped\n", lname, q, vc);
    return;
  }
  collision_options tight;
  tight.tolerance = 1e-12;
  const double v2 = 2 * vc, v10 = 10 * vc;
  const double e2 = cohesive::collide(law, particle_mass, v2, tight).restitution;
  const double e10 = cohesive::collide(law, particle_mass, v10, tight).restitution;
  const double tel_2 = elastic_half_period(law, v2), tel_10 = elastic_half_period(law, v10);
  const double late = 20 * tel_2;
  const int grid = 24;
  std::vector<double> gv(grid);
  std::vector<bool> gstuck(grid);
  for (int i = 0; i < grid; ++i) {
    const auto k = static_cast<std::size_t>(i);
    gv[k] = vc * std::pow(4.0, (double(i) + 0.5) / double(grid)) / 2;  // v_c itself excluded
    gstuck[k] = cohesive::collide(law, particle_mass, gv[k], tight).stuck;
  }
  const double dt_lib_2 = law.recommended_time_step(particle_mass, v2);
  const double dt_lib_10 = law.recommended_time_step(particle_mass, v10);
  std::printf("\n## %s  Q = %g   v_c = %.10g   e(2 v_c) = %.6g   e(10 v_c) = %.6g   "
              "t_el(2 v_c) = %.5g   library dt = t_el/%.4g\n",
              lname, q, vc, e2, e10, tel_2, tel_2 / dt_lib_2);
  std::printf("%8s %10s %11s %11s %11s %8s %6s %12s %12s\n", "N", "dt/t_el", "err e(2vc)",
              "err e(10vc)", "err v_c", "wrong/24", "late", "cpu coll[us]", "cpu v_c[ms]");

  auto measure = [&](const std::string& kind, double dt2, double dt10) {
    measurement m;
    m.law = lname;
    m.q = q;
    m.kind = kind;
    m.n = tel_2 / dt2;
    m.dt_over_tel = dt2 / tel_2;
    std::vector<double> times;
    verlet_outcome o2;
    for (int rep = 0; rep < 5; ++rep) {
      const double t0 = thread_cpu_seconds();
      o2 = verlet(law, v2, dt2, late);
      times.push_back(thread_cpu_seconds() - t0);
    }
    std::sort(times.begin(), times.end());
    const verlet_outcome o10 = verlet(law, v10, dt10, late);
    m.rest_err_2 = o2.stuck ? 1.0 : rel_err(o2.restitution, e2);
    m.rest_err_10 = o10.stuck ? 1.0 : rel_err(o10.restitution, e10);
    m.late_escapes += (o2.late_escape ? 1 : 0) + (o10.late_escape ? 1 : 0);
    for (int i = 0; i < grid; ++i) {
      const auto k = static_cast<std::size_t>(i);
      const verlet_outcome o = verlet(law, gv[k], dt2, late);
      if (o.late_escape) ++m.late_escapes;
      if (o.stuck != gstuck[k]) ++m.mismatches;
    }
    const double t2 = thread_cpu_seconds();
    m.vc_verlet = verlet_critical_velocity(law, vc, dt2, late, m.late_escapes);
    const double t3 = thread_cpu_seconds();
    m.vc_err = rel_err(m.vc_verlet, vc);
    m.cpu_collision = times[2];  // median of 5
    m.cpu_bisection = t3 - t2;
    std::printf("%8.4g %10.4g %11.3e %11.3e %11.3e %8d %6lu %12.2f %12.3f%s\n", m.n, m.dt_over_tel,
                m.rest_err_2, m.rest_err_10, m.vc_err, m.mismatches, m.late_escapes,
                1e6 * m.cpu_collision, 1e3 * m.cpu_bisection,
                kind == "library" ? "   <- recommended_time_step" : "");
    rows.push_back(m);
  };
  for (double n : ladder) measure("ladder", tel_2 / n, tel_10 / n);
  measure("library", dt_lib_2, dt_lib_10);
  // The exact solver, for the cost comparison.
  collision_options fast;
  fast.tolerance = 1e-8;
  std::vector<double> ct;
  for (int rep = 0; rep < 5; ++rep) {
    const double t0 = thread_cpu_seconds();
    (void)cohesive::collide(law, particle_mass, v2, fast);
    ct.push_back(thread_cpu_seconds() - t0);
  }
  std::sort(ct.begin(), ct.end());
  std::printf("   (collide at 2 v_c, tolerance 1e-8: %.2f us, median of 5; critical_velocity to "
              "1e-8: see bench_collision)\n",
              1e6 * ct[2]);
}

// Smallest N of the ladder such that it and every larger N meet the target.
double required_n(const std::vector<measurement>& rows, const std::string& law, double q,
                  double target) {
  double need = std::numeric_limits<double>::infinity();
  for (auto it = rows.rbegin(); it != rows.rend(); ++it) {
    if (it->law != law || it->q != q || it->kind != "ladder") continue;
    const bool ok = it->rest_err_2 <= target && it->rest_err_10 <= target && it->vc_err <= target;
    if (!ok) break;
    need = it->n;
  }
  return need;
}

}  // namespace

int main(int argc, char** argv) {
  bool quick = false;
  std::filesystem::path out_dir = ".";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--quick") {
      quick = true;
    } else if (a == "--out" && i + 1 < argc) {
      out_dir = argv[++i];
    } else {
      std::fprintf(stderr, "usage: timestep_study [--quick] [--out DIR]\n");
      return 2;
    }
  }
  std::vector<double> qs = {1.2, 10, 100};
  std::vector<double> ladder = {5,   7,   10,  14,  20,  30,   50,   70,  100,
                                140, 200, 300, 500, 700, 1000, 1400, 2000};
  if (quick) {
    qs = {10};
    ladder = {10, 50, 200};
  }
  std::vector<measurement> rows;
  std::printf("# velocity Verlet (kick-drift-kick, damping at the half-step velocity) against the "
              "exact collision; dt = t_el/N\n");
  try {
    for (double q : qs) study<jkr>(q, ladder, rows);
    for (double q : qs) study<dmt>(q, ladder, rows);
    for (double q : qs) study<hyst>(q, ladder, rows);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "timestep_study: %s\n", e.what());
    return 1;
  }

  std::printf("\n# required N = t_el/dt (smallest on the ladder with all larger N passing) and the "
              "library's recommended_time_step\n");
  std::printf("%-14s %6s %10s %10s %10s %11s %11s %9s\n", "law", "Q", "N(1%)", "N(0.1%)", "N_lib",
              "lib err e", "lib err v_c", "lib ok 1%");
  bool all_ok = true;
  for (const char* law : {"jkr_hooke", "dmt_hertz", "hysteretic_r2"}) {
    double worst1 = 0, worst01 = 0;
    for (double q : qs) {
      const measurement* lib = nullptr;
      for (const measurement& m : rows)
        if (m.law == law && m.q == q && m.kind == "library") lib = &m;
      if (!lib) continue;
      const double n1 = required_n(rows, law, q, 0.01), n01 = required_n(rows, law, q, 0.001);
      worst1 = std::max(worst1, n1);
      worst01 = std::max(worst01, n01);
      const double lib_e = std::max(lib->rest_err_2, lib->rest_err_10);
      const bool ok = lib_e <= 0.01 && lib->vc_err <= 0.01;
      all_ok = all_ok && ok;
      std::printf("%-14s %6g %10.4g %10.4g %10.4g %11.3e %11.3e %9s\n", law, q, n1, n01, lib->n,
                  lib_e, lib->vc_err, ok ? "yes" : "NO");
    }
    std::printf("%-14s %6s %10.4g %10.4g   -> recommend dt <= t_el/%g for 1%%, t_el/%g for 0.1%%\n",
                law, "all", worst1, worst01, worst1, worst01);
  }
  std::printf("\nverdict: recommended_time_step (t_el/N_law, 0.1/gamma) %s restitution and v_c within "
              "1%% for every law and Q studied\n",
              all_ok ? "MEETS" : "does NOT meet");

  const std::filesystem::path csv = out_dir / "collision_timestep.csv";
  std::FILE* f = std::fopen(csv.string().c_str(), "w");
  if (!f) {
    std::fprintf(stderr, "timestep_study: cannot write %s\n", csv.string().c_str());
    return 1;
  }
  std::fprintf(f, "law,Q,kind,N,dt_over_tel,rest_err_2vc,rest_err_10vc,vc_err,vc_verlet,"
                  "wrong_outcomes_of_24,late_escapes,cpu_collision_s,cpu_bisection_s\n");
  for (const measurement& m : rows)
    std::fprintf(f, "%s,%g,%s,%.6g,%.6g,%.6e,%.6e,%.6e,%.12g,%d,%lu,%.6e,%.6e\n", m.law.c_str(),
                 m.q, m.kind.c_str(), m.n, m.dt_over_tel, m.rest_err_2, m.rest_err_10, m.vc_err,
                 m.vc_verlet, m.mismatches, m.late_escapes, m.cpu_collision, m.cpu_bisection);
  std::fclose(f);
  std::printf("wrote %s\n", csv.string().c_str());
  return 0;
}
