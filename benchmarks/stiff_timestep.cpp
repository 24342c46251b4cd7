// benchmarks/stiff_timestep.cpp: the explicit time step in the stiff corner (docs/robustness.md,
// "Time-step safety"): large k_n with small N_c and tiny quality factors, against each law's
// recommended_time_step.
//
//   stiff_timestep [--quick] [--out DIR]
//
// A head-on collision of two identical particles (mass m, m_eff = m/2) integrated by velocity
// Verlet in the kick-drift-kick form of LAMMPS's fix nve, damping evaluated at the half-step
// velocity (as benchmarks/timestep_study.cpp):
//     u_{n+1/2} = u_n + (dt/2) a_n,  δ_{n+1} = δ_n + dt u_{n+1/2},
//     a_{n+1} = −N(δ_{n+1}, u_{n+1/2}, m_eff, h)/m_eff,  u_{n+1} = u_{n+1/2} + (dt/2) a_{n+1},
// from δ = 0, u = v. Separated: the first step with δ ≤ 0 (rebound speed −u there). Stuck: the
// energy ½ m_eff u² − W(δ, h) (W = law.separation_work, the exact solver's capture criterion)
// stays negative for 20 elastic half periods without a separation. Blown up: a non-finite state, or |u| > 2 v + v_well (more
// kinetic energy than the impact and the well together can give), or δ beyond 10× the undamped
// maximum overlap.
// The exact outcome is cohesive::collide at tolerance 1e-11. For each case dt = f × dt_rec with
// dt_rec = law.recommended_time_step(m, v) and f = 2^-2 … 2^12; reported per case:
//   f_1%      the largest f on the ladder up to which (every smaller f too) the outcome is right
//             and the restitution within 1% (0.01 absolute for e < 1%)
//   f_wrong   the smallest f at which the outcome (stuck/separated) is wrong
//   f_blow    the smallest f at which the integration blows up
// Units: m = 1, g = 1, d = 1 (weight scale m g = 1, velocity scale sqrt(g d) = 1).
// Output: the table on stdout and DIR/robustness_stiff_timestep.csv (one row per case and f).
// --quick: the stiffest case of each law only, f = 2^-2 … 2^6.
#include <cohesive/collision.hpp>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

namespace {

constexpr double m = 1.0, m_eff = 0.5;
const double pi = std::acos(-1.0);

struct verlet_result {
  bool stuck = false, blown = false;
  double restitution = 0;
  unsigned long steps = 0;
};

template <class Law>
verlet_result verlet(const Law& law, double v, double dt, double t_el, double delta_bound,
                     double u_bound) {
  typename Law::history_type h{};
  double x = 0, u = v, a = 0, t = 0, t_capture = -1;
  verlet_result out;
  const double window = 20 * t_el;
  const unsigned long max_steps = 50000000UL;
  for (unsigned long n = 1; n <= max_steps; ++n) {
    const double u_half = u + 0.5 * dt * a;
    x += dt * u_half;
    a = -law.force(x, u_half, m_eff, h) / m_eff;
    u = u_half + 0.5 * dt * a;
    t += dt;
    out.steps = n;
    if (!std::isfinite(x) || !std::isfinite(u) || std::fabs(u) > u_bound || x > delta_bound) {
      out.blown = true;
      return out;
    }
    if (!(x > 0)) {
      out.restitution = -u / v;
      return out;
    }
    // Captured: the energy ½ m_eff u² − W(δ, h) is negative (W the work still needed to
    // separate, the exact solver's criterion) and stays so for 20 t_el without a separation.
    const double energy = 0.5 * m_eff * u * u - law.separation_work(x, h);
    if (energy < 0) {
      if (t_capture < 0) t_capture = t;
      if (t - t_capture > window) {
        out.stuck = true;
        return out;
      }
    } else {
      t_capture = -1;
    }
  }
  out.stuck = true;
  return out;
}

struct case_spec {
  std::string law;
  double k, ratio, nc, q, v;
};

struct row {
  case_spec c;
  double f, dt, e_exact, e_verlet;
  bool stuck_exact, stuck_verlet, blown;
};

struct summary {
  case_spec c;
  double dt_rec_over_tel, dt_rec_over_damp;  // dt_rec / t_el and γ_rate dt_rec
  const char* active;
  double e_exact;
  bool stuck_exact;
  double f_ok, f_wrong, f_blow;
};

template <class Law>
summary study(const case_spec& c, const Law& law, double t_el, double gamma_rate,
              const std::vector<double>& ladder, std::vector<row>& rows) {
  cohesive::collision_options o;
  o.tolerance = 1e-11;
  const cohesive::collision_outcome exact = cohesive::collide(law, m, c.v, o);
  const double dt_rec = law.recommended_time_step(m, c.v);
  const double delta_bound = 10 * law.max_overlap(m, c.v);
  const double u_bound = 2 * c.v + std::sqrt(2 * law.well_depth() / m_eff);
  summary s{c, dt_rec / t_el, gamma_rate * dt_rec,
            gamma_rate * dt_rec >= 0.1 * (1 - 1e-12) ? "damping" : "elastic", exact.restitution,
            exact.stuck, 0, std::numeric_limits<double>::infinity(),
            std::numeric_limits<double>::infinity()};
  bool all_ok = true;
  for (const double f : ladder) {
    const verlet_result r = verlet(law, c.v, f * dt_rec, t_el, delta_bound, u_bound);
    rows.push_back({c, f, f * dt_rec, exact.restitution, r.restitution, exact.stuck, r.stuck, r.blown});
    const bool wrong = !r.blown && r.stuck != exact.stuck;
    // 1% of e, or 0.01 absolute when e < 0.01.
    const double tolerance = exact.restitution < 0.01 ? 0.01 : 0.01 * exact.restitution;
    const bool ok = !r.blown && !wrong &&
                    (exact.stuck || std::fabs(r.restitution - exact.restitution) <= tolerance);
    if (r.blown && !std::isfinite(s.f_blow)) s.f_blow = f;
    if (wrong && !std::isfinite(s.f_wrong)) s.f_wrong = f;
    if (ok && all_ok) s.f_ok = f;
    all_ok = all_ok && ok;
  }
  return s;
}

double t_el_linear(double k) { return pi * std::sqrt(m_eff / k); }

}  // namespace

int main(int argc, char** argv) {
  bool quick = false;
  std::string out = ".";
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--quick") == 0) quick = true;
    else if (std::strcmp(argv[i], "--out") == 0 && i + 1 < argc) out = argv[++i];
    else {
      std::fprintf(stderr, "usage: stiff_timestep [--quick] [--out DIR]\n");
      return 2;
    }
  }
  std::vector<double> ladder;
  for (int p = -2; p <= (quick ? 6 : 12); ++p) ladder.push_back(std::ldexp(1.0, p));

  std::vector<case_spec> cases;
  const std::vector<double> qs = quick ? std::vector<double>{0.05} : std::vector<double>{0.05, 0.2, 1, 10};
  const std::vector<double> ks = quick ? std::vector<double>{1e9} : std::vector<double>{2e5, 1e9};
  for (const char* law : {"jkr_hooke", "dmt_hertz", "dmt_hooke_hysteretic"})
    for (const double k : ks)
      for (const double q : qs)
        for (const double v : quick ? std::vector<double>{1.0} : std::vector<double>{1.0, 1e-3}) {
          const double nc = k > 1e6 ? 1e-3 : 100;  // the stiff corner: large k_n, small N_c
          cases.push_back({law, k, 2, nc, q, v});
          if (!quick && std::string(law) == "dmt_hooke_hysteretic" && k > 1e6 && v == 1.0)
            cases.push_back({law, k, 1e3, nc, q, v});
        }

  std::vector<row> rows;
  std::vector<summary> sums;
  for (const case_spec& c : cases) {
    if (c.law == "jkr_hooke") {
      const auto law = cohesive::jkr_hooke<double>::from_quality_factor(c.k, c.nc, c.q, m);
      sums.push_back(study(c, law, t_el_linear(c.k), law.damping(), ladder, rows));
    } else if (c.law == "dmt_hertz") {
      const auto law = cohesive::dmt_hertz<double>::from_quality_factor(c.k, c.nc, c.q, m);
      const double d = law.max_overlap(m, c.v);
      sums.push_back(study(c, law, pi * std::sqrt(m_eff / law.stiffness_at(d)),
                           law.damping() * std::sqrt(d), ladder, rows));
    } else {
      const auto law =
          cohesive::dmt_hooke_hysteretic<double>::from_quality_factor(c.k, c.ratio * c.k, c.nc, c.q, m);
      sums.push_back(study(c, law, t_el_linear(c.ratio * c.k), law.damping(), ladder, rows));
    }
  }

  const std::string csv = out + "/robustness_stiff_timestep.csv";
  if (std::FILE* f = std::fopen(csv.c_str(), "w")) {
    std::fprintf(f, "law,k,ratio,nc,q,v,f,dt,e_exact,e_verlet,stuck_exact,stuck_verlet,blown\n");
    for (const row& r : rows)
      std::fprintf(f, "%s,%g,%g,%g,%g,%g,%g,%.6e,%.8f,%.8f,%d,%d,%d\n", r.c.law.c_str(), r.c.k,
                   r.c.ratio, r.c.nc, r.c.q, r.c.v, r.f, r.dt, r.e_exact, r.e_verlet,
                   int(r.stuck_exact), int(r.stuck_verlet), int(r.blown));
    std::fclose(f);
  } else {
    std::fprintf(stderr, "stiff_timestep: cannot write %s\n", csv.c_str());
    return 1;
  }

  std::printf("# velocity Verlet in the stiff corner: dt = f × recommended_time_step(m, v)\n");
  std::printf("# f_1%%: largest f with every f' <= f right to 1%%; f_wrong: first wrong outcome; "
              "f_blow: first blow-up (\"-\": none up to 2^%d)\n\n", quick ? 6 : 12);
  std::printf("| law | k_n | k'/k | N_c | Q | v | dt_rec/t_el | γ dt_rec | bound | exact | f_1%% | f_wrong | f_blow |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const summary& s : sums) {
    char exact[32], wrong[16], blow[16];
    if (s.stuck_exact) std::snprintf(exact, sizeof exact, "stuck");
    else std::snprintf(exact, sizeof exact, "e = %.3g", s.e_exact);
    if (std::isfinite(s.f_wrong)) std::snprintf(wrong, sizeof wrong, "%g", s.f_wrong);
    else std::snprintf(wrong, sizeof wrong, "-");
    if (std::isfinite(s.f_blow)) std::snprintf(blow, sizeof blow, "%g", s.f_blow);
    else std::snprintf(blow, sizeof blow, "-");
    std::printf("| %s | %g | %s | %g | %g | %g | %.3g | %.3g | %s | %s | %g | %s | %s |\n",
                s.c.law.c_str(), s.c.k,
                s.c.law == "dmt_hooke_hysteretic" ? std::to_string(int(s.c.ratio)).c_str() : "",
                s.c.nc, s.c.q, s.c.v, s.dt_rec_over_tel, s.dt_rec_over_damp, s.active, exact,
                s.f_ok, wrong, blow);
  }
  std::printf("\nwrote %s\n", csv.c_str());
  return 0;
}
