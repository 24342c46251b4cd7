// examples/binary_collision.cpp: head-on collisions of two identical cohesive grains (SI 9):
// the critical sticking velocity v_c, the critical energy E_c and G(Q), and what happens at impact
// speeds around v_c, for the paper's typical parameters.
//
//   binary_collision [output_directory] [--thresholds]      (default directory ".")
//
// Units: d = 1 (particle diameter), m = 1 (mass of ONE particle), g = 1: forces in mg, lengths in
// d, times in sqrt(d/g), velocities in sqrt(gd), energies in mgd. m_eff = m/2.
//
// Parameters (Mandal, Nicolas & Pouliquen, PNAS 117 (2020), SI Figs. S5 and S6):
//   Hookean-JKR             k_n = 2e5 mg/d,        N_c = 100 mg, Q = 10 and Q = 0.94
//   Hertzian-DMT            k_n = 1e6 mg/d^{3/2},  N_c = 100 mg, Q = 10
//   hysteretic Hookean-DMT  k_n = 2e5 mg/d, k'_n = 2 k_n, N_c = 100 mg, Q = 0.94
//
// G(Q) = E_c/(N_c δ_eq) with E_c = ½ m v_c², m ONE particle's mass, as the paper writes it
// (SI Eq. 8); G_jkr = 2 F1², G_dmt = F2²/2, G_hyst = F_h²/2 with δ_eq read as N_c/k_n
// (collision.hpp). In terms of the reduced mass E_c = m_eff v_c².
//
// Files written to the output directory:
//   collision_G.csv         G(Q) on 30 log-spaced Q in [0.4, 1e3] for the Hookean-JKR law, the
//                           Hertzian-DMT law and the hysteretic law at k'_n/k_n = 1.5, 2, 3
//                           (inf: always sticks; 0: never sticks), with F and the error estimate
//   collision_outcomes.csv  the outcome tables printed below
// With --thresholds, also the study of the always-stick / never-stick thresholds in Q
// (docs/collision.md, "Thresholds in Q"), printed and written to collision_thresholds.csv.
#include <cohesive/collision.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using cohesive::collision_options;
using cohesive::critical_velocity_options;
using cohesive::critical_velocity_result;
using cohesive::dmt_hertz;
using cohesive::dmt_hooke_hysteretic;
using cohesive::jkr_hooke;
using cohesive::sticking_regime;

constexpr double particle_mass = 1.0;  // m, one particle (d = m = g = 1)
const double inf = std::numeric_limits<double>::infinity();

const char* regime_name(sticking_regime r) {
  switch (r) {
    case sticking_regime::threshold: return "threshold";
    case sticking_regime::always_sticks: return "always sticks";
    case sticking_regime::never_sticks: return "never sticks";
  }
  return "?";
}

// δ_eq as G uses it: the law's equilibrium overlap; N_c/k_n for the hysteretic law.
double reference_overlap(const jkr_hooke<double>& l) { return l.equilibrium_overlap(); }
double reference_overlap(const dmt_hertz<double>& l) { return l.equilibrium_overlap(); }
double reference_overlap(const dmt_hooke_hysteretic<double>& l) {
  return l.equilibrium_overlap();  // N_c / k_n
}

struct outcome_row {
  std::string case_name;
  double ratio, v;
  cohesive::collision_outcome o;
};

template <class Law>
void report(const char* title, const Law& law, double dimensionless_g,
            std::vector<outcome_row>& rows) {
  critical_velocity_options opt;  // relative 1e-8 (the default)
  const critical_velocity_result r = cohesive::critical_velocity(law, particle_mass, opt);
  const double vc = r.value;
  const double ec = 0.5 * particle_mass * vc * vc;
  const double dref = reference_overlap(law);
  const double g = ec / (law.adhesion() * dref);
  std::printf("\n== %s\n", title);
  std::printf("   Q = %.6g, delta_eq = %.6g d, natural velocity = %.6g sqrt(gd)\n",
              law.quality_factor(particle_mass), dref, r.natural_velocity);
  std::printf("   v_c = %.10g sqrt(gd)  (+- %.2g, %s, %lu collisions; %.6g natural velocities)\n",
              vc, r.error_estimate, regime_name(r.regime), r.collisions, vc / r.natural_velocity);
  if (std::isfinite(r.upper_value))
    std::printf("   sticks again above %.10g sqrt(gd)\n", r.upper_value);
  std::printf("   E_c = 1/2 m v_c^2 = %.8g mgd,  G(Q) = E_c/(N_c delta_eq) = %.8g  "
              "(dimensionless function: %.8g)\n",
              ec, g, dimensionless_g);
  if (!(vc > 0) || !std::isfinite(vc)) return;
  std::printf("   %9s %13s %6s %12s %14s %14s %10s\n", "v/v_c", "v [sqrt(gd)]", "stuck",
              "restitution", "contact time", "max overlap", "/delta_eq");
  for (double ratio : {0.5, 0.7, 0.9, 0.95, 0.99, 1.01, 1.05, 1.1, 1.5, 2.0}) {
    const double v = ratio * vc;
    collision_options co;
    co.tolerance = 1e-11;
    co.stop_when_captured = false;  // integrate to the receding turning point: the true max overlap
    const cohesive::collision_outcome o = cohesive::collide(law, particle_mass, v, co);
    std::printf("   %9.3g %13.6g %6s %12.6f %14.6g %14.6g %10.5g\n", ratio, v, o.stuck ? "yes" : "no",
                o.restitution, o.contact_time, o.max_overlap, o.max_overlap / dref);
    rows.push_back(outcome_row{title, ratio, v, o});
  }
}

// ---- G(Q) ----------------------------------------------------------------------------------------
void write_g_csv(const fs::path& path) {
  std::FILE* f = std::fopen(path.string().c_str(), "w");
  if (!f) throw std::runtime_error("cannot write " + path.string());
  std::fprintf(f, "Q,G_jkr,G_dmt,G_hyst_1.5,G_hyst_2,G_hyst_3,F1,F2,Fh_1.5,Fh_2,Fh_3,"
                  "relerr_F1,relerr_F2,relerr_Fh_1.5,relerr_Fh_2,relerr_Fh_3\n");
  const int n = 30;
  for (int i = 0; i < n; ++i) {
    const double q = 0.4 * std::pow(1e3 / 0.4, double(i) / double(n - 1));
    critical_velocity_options o;  // relative 1e-8, default scan [1e-4, 1e4] natural velocities
    const critical_velocity_result rj = cohesive::critical_velocity(
        jkr_hooke<double>::from_quality_factor(1.0, 0.25, q, 1.0), 1.0, o);
    const critical_velocity_result rd = cohesive::critical_velocity(
        dmt_hertz<double>::from_quality_factor(1.0, 1.0, q, 1.0), 1.0, o);
    critical_velocity_result rh[3];
    const double ratios[3] = {1.5, 2.0, 3.0};
    for (int k = 0; k < 3; ++k)
      rh[k] = cohesive::critical_velocity(
          dmt_hooke_hysteretic<double>::from_quality_factor(1.0, ratios[k], 1.0, q, 1.0), 1.0, o);
    auto rel = [](const critical_velocity_result& r) {
      return (r.value > 0 && std::isfinite(r.value)) ? r.error_estimate / r.value : 0.0;
    };
    std::fprintf(f, "%.6g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,"
                    "%.2e,%.2e,%.2e,%.2e,%.2e\n",
                 q, 2 * rj.value * rj.value, 0.5 * rd.value * rd.value,
                 0.5 * rh[0].value * rh[0].value, 0.5 * rh[1].value * rh[1].value,
                 0.5 * rh[2].value * rh[2].value, rj.value, rd.value, rh[0].value, rh[1].value,
                 rh[2].value, rel(rj), rel(rd), rel(rh[0]), rel(rh[1]), rel(rh[2]));
  }
  std::fclose(f);
}

// ---- thresholds in Q --------------------------------------------------------------------------
struct threshold_row {
  std::string law;
  double ratio;   // k'_n/k_n (hysteretic), 0 otherwise
  double q;
  double distance;  // Q − Q*
  double vc;
  std::string regime;
  double rel_error;   // the solver's estimate
  double cross_check;  // relative difference to rkck at tolerance 1e-13
};

template <class Law>
critical_velocity_result solve_tight(const Law& law, double scan_max, cohesive::ode_stepper st,
                                     double tol, int ppd = 3) {
  critical_velocity_options o;
  o.relative_tolerance = 1e-9;
  o.integration_tolerance = tol;
  o.scan_max = scan_max;
  o.stepper = st;
  o.points_per_decade = ppd;
  return cohesive::critical_velocity(law, particle_mass, o);
}

// Solver failures met in the study (collision_error: more than max_steps steps), listed at the end.
std::vector<std::string> failures;

// v_c with rk8pd at tolerance 1e-12, cross-checked with rkck at 1e-13. A solve that throws
// collision_error is listed in `failures` and replaced: the primary by rkck at 1e-12, the check by
// rk8pd at 1e-13 (NaN if that fails too).
template <class Law>
threshold_row threshold_point(const char* name, double ratio, double q, double qstar,
                              const Law& law, double scan_max) {
  using cohesive::ode_stepper;
  auto attempt = [&](ode_stepper st, double tol, critical_velocity_result& out) {
    try {
      out = solve_tight(law, scan_max, st, tol);
      return true;
    } catch (const cohesive::collision_error& e) {
      char buf[256];
      std::snprintf(buf, sizeof buf, "%s r=%g Q=%.9g %s tol %.0e: %s", name, ratio, q,
                    cohesive::stepper_name(st), tol, e.what());
      failures.emplace_back(buf);
      return false;
    }
  };
  critical_velocity_result a, b;
  std::string note;
  if (!attempt(ode_stepper::rk8pd, 1e-12, a)) {
    note = "(rkck)";
    if (!attempt(ode_stepper::rkck, 1e-12, a))
      return threshold_row{name, ratio, q, q - qstar, std::numeric_limits<double>::quiet_NaN(),
                           "failed", 0.0, std::numeric_limits<double>::quiet_NaN()};
  }
  const bool checked = attempt(ode_stepper::rkck, 1e-13, b) || attempt(ode_stepper::rk8pd, 1e-13, b);
  const bool finite = a.value > 0 && std::isfinite(a.value);
  double cross = std::numeric_limits<double>::quiet_NaN();
  if (checked) cross = finite ? std::fabs(b.value / a.value - 1) : (a.regime == b.regime ? 0 : 1);
  return threshold_row{name, ratio, q, q - qstar, a.value, regime_name(a.regime) + note,
                       finite ? a.error_estimate / a.value : 0.0, cross};
}

// Least squares y = a + b x; returns {a, b, max |residual|}.
struct line_fit { double a, b, max_residual; };
line_fit fit_line(const std::vector<double>& x, const std::vector<double>& y) {
  const double n = static_cast<double>(x.size());
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sx += x[i]; sy += y[i]; sxx += x[i] * x[i]; sxy += x[i] * y[i];
  }
  const double b = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  const double a = (sy - b * sx) / n;
  double r = 0;
  for (std::size_t i = 0; i < x.size(); ++i) r = std::max(r, std::fabs(a + b * x[i] - y[i]));
  return {a, b, r};
}

// The escape energy at a large impact speed (in natural units of the Hertzian law, k_n = N_c =
// m = 1): its sign decides the large-velocity outcome; it converges as v grows (the memory of the
// impact speed is lost in the overdamped creep back to δ ~ δ_eq).
double dmt_asymptotic_escape_energy(double q, double v, cohesive::ode_stepper st, double tol) {
  collision_options co;
  co.tolerance = tol;
  co.stepper = st;
  co.stop_when_captured = false;
  const auto law = dmt_hertz<double>::from_quality_factor(1.0, 1.0, q, 1.0);
  try {
    return cohesive::collide(law, 1.0, v, co).escape_energy;
  } catch (const cohesive::collision_error&) {
    co.tolerance = 10 * tol;  // stalled at this tolerance (see the failures list)
    return cohesive::collide(law, 1.0, v, co).escape_energy;
  }
}

double dmt_threshold(double v, cohesive::ode_stepper st, double tol) {
  double a = 1.0, b = 1.05;
  for (int i = 0; i < 50; ++i) {
    const double c = 0.5 * (a + b);
    (dmt_asymptotic_escape_energy(c, v, st, tol) < 0 ? a : b) = c;
  }
  return 0.5 * (a + b);
}

// Never-stick threshold of the hysteretic law for k'_n/k_n = r < 2: at small impact speeds the law
// is piecewise linear and scale-free (loading k_n, unloading k'_n through δ_0 = (1 − 1/r) δ_max),
// and the pair separates iff the unloading oscillation about δ_0 (amplitude δ_max/r, damping ratio
// ζ' = 1/(2Q sqrt(2r))) overshoots δ_0: exp(−π ζ'/sqrt(1 − ζ'²)) > r − 1. Hence
// Q_n(r) = sqrt(π² + L²)/(2 sqrt(2r) L), L = −ln(r − 1). Above Q_n the pair never sticks.
double hysteretic_never_stick_q(double r) {
  if (r >= 2) return inf;
  const double pi = std::acos(-1.0);
  const double L = -std::log(r - 1);
  return std::sqrt(pi * pi + L * L) / (2 * std::sqrt(2 * r) * L);
}

double hysteretic_low_speed_margin(double q, double r, double v) {
  collision_options co;
  co.tolerance = 1e-12;
  co.stop_when_captured = false;
  const auto law = dmt_hooke_hysteretic<double>::from_quality_factor(1.0, r, 1.0, q, 1.0);
  try {
    return cohesive::collide(law, 1.0, v, co).escape_energy;
  } catch (const cohesive::collision_error&) {
    co.stepper = cohesive::ode_stepper::rkck;  // rk8pd stalled (see the failures list)
    return cohesive::collide(law, 1.0, v, co).escape_energy;
  }
}

void thresholds(const fs::path& csv_path) {
  using cohesive::ode_stepper;
  std::vector<threshold_row> rows;
  const double pi = std::acos(-1.0);

  // -- Hookean-JKR --------------------------------------------------------------------------
  const double qj = 1 / (2 * std::sqrt(2.0));
  std::printf("\n== Thresholds in Q (natural units: m = k_n = 1, N_c = 1/4 or 1)\n");
  std::printf("\n-- Hookean-JKR: Q* = 1/(2 sqrt 2) = %.12g (the linear oscillator about delta = 0, "
              "omega_0^2 = 2 k_n/m, is overdamped below)\n",
              qj);
  std::printf("   %8s %12s %16s %12s %10s %10s %12s %12s\n", "Q", "Q-Q*", "F1 = v_c", "regime",
              "est.", "rkck diff", "e_lin", "F1 * e_lin");
  std::vector<double> fx, fy;
  for (double q : {0.2, 0.3, 0.35, 0.3535, 0.37, 0.375, 0.38, 0.39, 0.40, 0.42, 0.45, 0.5, 0.6,
                   0.8, 1.0}) {
    const threshold_row t = threshold_point(
        "jkr_hooke", 0, q, qj, jkr_hooke<double>::from_quality_factor(1.0, 0.25, q, 1.0), 1e10);
    rows.push_back(t);
    const double s2 = 8 * q * q - 1;
    const double e = s2 > 0 ? std::exp(-pi / std::sqrt(s2)) : 0.0;
    std::printf("   %8.5g %12.4g %16.10g %12s %10.2e %10.2e %12.4e %12.5g\n", q, t.distance, t.vc,
                t.regime.c_str(), t.rel_error, t.cross_check, e, std::isfinite(t.vc) ? t.vc * e : inf);
    if (std::isfinite(t.vc) && q > qj && q <= 0.45) {
      fx.push_back(std::log(1 / e));
      fy.push_back(t.vc * e);
    }
  }
  const line_fit lj = fit_line(fx, fy);
  std::printf("   divergence: F1 * e_lin = %.4g + %.4g ln(1/e_lin) (Q in [0.37, 0.45], max residual "
              "%.2g), e_lin = exp(-pi/sqrt(8Q^2-1)):\n   F1 grows like exp(pi/sqrt(8Q^2-1)) "
              "(an essential singularity at Q*, not a power law)\n",
              lj.a, lj.b, lj.max_residual);

  // -- Hertzian-DMT -------------------------------------------------------------------------
  const double qd = dmt_threshold(1e4, ode_stepper::rk8pd, 1e-13);
  const double qd_b = dmt_threshold(1e5, ode_stepper::rk8pd, 1e-13);
  const double qd_c = dmt_threshold(1e4, ode_stepper::rkck, 1e-13);
  std::printf("\n-- Hertzian-DMT: Q* = %.11g from the sign of the escape energy at v = 1e4 natural "
              "velocities (rk8pd, 1e-13);\n   at v = 1e5: %.11g; rkck: %.11g\n",
              qd, qd_b, qd_c);
  std::printf("   escape energy (1/2 m_eff u^2 at separation, -W at capture) at v = 1e4, in units of "
              "N_c delta_eq: Q=1: %.8g, Q=1.05: %.8g, Q=1.2: %.8g\n",
              dmt_asymptotic_escape_energy(1.0, 1e4, ode_stepper::rk8pd, 1e-12),
              dmt_asymptotic_escape_energy(1.05, 1e4, ode_stepper::rk8pd, 1e-12),
              dmt_asymptotic_escape_energy(1.2, 1e4, ode_stepper::rk8pd, 1e-12));
  std::printf("   %12s %12s %16s %12s %10s %10s %10s\n", "Q", "Q-Q*", "F2 = v_c", "regime", "est.",
              "rkck diff", "local p");
  std::vector<double> le, lv, vcs;
  double prev_l = 0, prev_v = 0;
  for (double eps : {-1e-2, -1e-4, 1e-1, 3e-2, 1e-2, 3e-3, 1e-3, 3e-4, 1e-4, 1e-5, 1e-6}) {
    const double q = qd + eps;
    const threshold_row t = threshold_point(
        "dmt_hertz", 0, q, qd, dmt_hertz<double>::from_quality_factor(1.0, 1.0, q, 1.0), 1e5);
    rows.push_back(t);
    double p = std::numeric_limits<double>::quiet_NaN();
    if (eps > 0 && std::isfinite(t.vc)) {
      if (!le.empty()) p = -(std::log(t.vc) - prev_v) / (std::log(eps) - prev_l);
      prev_l = std::log(eps);
      prev_v = std::log(t.vc);
      le.push_back(std::log(eps));
      lv.push_back(std::log(t.vc));
      vcs.push_back(t.vc);
    }
    std::printf("   %12.9g %12.3g %16.10g %12s %10.2e %10.2e %10.3g\n", q, eps, t.vc, t.regime.c_str(),
                t.rel_error, t.cross_check, p);
  }
  // Power law over Q − Q* ≤ 1e-2 versus v_c^s linear in ln(1/(Q − Q*)).
  {
    std::vector<double> x, y;
    for (std::size_t i = 0; i < le.size(); ++i)
      if (le[i] <= std::log(1.01e-2)) { x.push_back(le[i]); y.push_back(lv[i]); }
    const line_fit pw = fit_line(x, y);
    std::printf("   power law fit over Q-Q* in [1e-6, 1e-2]: v_c = %.4g (Q-Q*)^(-%.4f), max |ln "
                "residual| %.3f (local p drifts, see column)\n",
                std::exp(pw.a), -pw.b, pw.max_residual);
    double best_s = 0, best_r = inf;
    line_fit best{};
    for (int k = 10; k <= 100; ++k) {
      const double s = 0.01 * k;
      std::vector<double> xx, yy;
      for (std::size_t i = 0; i < le.size(); ++i) {
        xx.push_back(-le[i]);
        yy.push_back(std::pow(vcs[i], s));
      }
      line_fit lf = fit_line(xx, yy);
      double rr = 0;  // relative residual in v_c
      for (std::size_t i = 0; i < xx.size(); ++i)
        rr = std::max(rr, std::fabs(std::pow(std::max(lf.a + lf.b * xx[i], 0.0), 1 / s) / vcs[i] - 1));
      if (rr < best_r) { best_r = rr; best_s = s; best = lf; }
    }
    std::printf("   logarithmic fit over Q-Q* in [1e-6, 1e-1]: v_c^%.2f = %.4g + %.4g ln(1/(Q-Q*)), "
                "max relative residual in v_c %.3g\n",
                best_s, best.a, best.b, best_r);
  }
  // Window: is the separating set one interval above Q*? Dense scan, 10 points per decade.
  std::printf("   separating set (dense scan, 10 points/decade, 1e-4 .. 1e5 natural velocities):\n");
  for (double q : {1.0, 1.01, 1.02, qd + 1e-4, qd + 1e-3, qd + 1e-2, 1.05, 1.1, 1.2, 1.5, 2.0, 5.0,
                   10.0}) {
    const auto law = dmt_hertz<double>::from_quality_factor(1.0, 1.0, q, 1.0);
    critical_velocity_result r;
    try {
      r = solve_tight(law, 1e5, ode_stepper::rk8pd, 1e-12, 10);
    } catch (const cohesive::collision_error& e) {
      failures.push_back("dense scan dmt_hertz Q=" + std::to_string(q) + ": " + e.what());
      r = solve_tight(law, 1e5, ode_stepper::rkck, 1e-12, 10);
    }
    double emax = 0, vmax = 0;
    for (int i = 0; i <= 90; ++i) {
      const double v = std::pow(10.0, -1 + i / 15.0);
      collision_options co;
      co.tolerance = 1e-12;
      const double e = cohesive::collide(law, 1.0, v, co).restitution;
      if (e > emax) { emax = e; vmax = v; }
    }
    collision_options co;
    co.tolerance = 1e-12;
    const double e_big = cohesive::collide(law, 1.0, 1e4, co).restitution;
    std::printf("     Q = %-12.9g switches %zu, v_c = %-12.6g upper = %-6g max e = %.4g at v = %.3g, "
                "e*v at v = 1e4: %.6g\n",
                q, r.thresholds.size(), r.value, r.upper_value, emax, vmax, e_big * 1e4);
  }

  // -- hysteretic -------------------------------------------------------------------------
  std::printf("\n-- hysteretic Hookean-DMT, as a function of r = k'_n/k_n (Q = sqrt(k_n/m)/gamma_n)\n");
  std::printf("   always sticks below Q* = 1/(2 sqrt 2) = %.9g for every r: at large v the pair "
              "loads along k_n and unloads along\n   the adhesive line (stiffness k_n), the same "
              "linear oscillator as the Hookean-JKR law's\n",
              qj);
  std::printf("   never sticks above Q_n(r) (r < 2 only), closed form sqrt(pi^2+L^2)/(2 sqrt(2r) L), "
              "L = -ln(r-1)\n");
  std::printf("   %6s %11s %10s %13s %13s %13s %13s %13s %12s\n", "r", "Q=0.35", "Q_n closed",
              "Q_n numeric", "F_h(0.37)", "F_h(0.4)", "F_h(Q_n-)", "F_h(0.94)", "F_h(10)");
  for (double r : {1.1, 1.25, 1.5, 1.75, 1.9, 1.95, 2.0, 2.5, 3.0, 5.0, 10.0}) {
    auto mk = [r](double q) { return dmt_hooke_hysteretic<double>::from_quality_factor(1.0, r, 1.0, q, 1.0); };
    const threshold_row below = threshold_point("hysteretic", r, 0.35, qj, mk(0.35), 1e10);
    const threshold_row a37 = threshold_point("hysteretic", r, 0.37, qj, mk(0.37), 1e10);
    const threshold_row a40 = threshold_point("hysteretic", r, 0.40, qj, mk(0.40), 1e10);
    const threshold_row a94 = threshold_point("hysteretic", r, 0.94, qj, mk(0.94), 1e6);
    const threshold_row a10 = threshold_point("hysteretic", r, 10, qj, mk(10), 1e6);
    rows.insert(rows.end(), {below, a37, a40, a94, a10});
    const double qn = hysteretic_never_stick_q(r);
    double qn_num = inf, vc_below = std::numeric_limits<double>::quiet_NaN();
    if (std::isfinite(qn)) {
      double a = 0.36, b = 1e3;  // margin < 0 (sticks) at a, > 0 at b
      for (int i = 0; i < 60; ++i) {
        const double c = std::sqrt(a * b);
        (hysteretic_low_speed_margin(c, r, 1e-3) < 0 ? a : b) = c;
      }
      qn_num = std::sqrt(a * b);
      const threshold_row jb = threshold_point("hysteretic", r, qn * (1 - 1e-4), qj,
                                               mk(qn * (1 - 1e-4)), 1e6);
      const threshold_row ja = threshold_point("hysteretic", r, qn * (1 + 1e-4), qj,
                                               mk(qn * (1 + 1e-4)), 1e6);
      rows.insert(rows.end(), {jb, ja});
      vc_below = jb.vc;
    }
    std::printf("   %6g %11s %10.6g %13.8g %13.6g %13.6g %13.6g %13.6g %12.6g\n", r,
                below.regime.c_str(), qn, qn_num, a37.vc, a40.vc, vc_below, a94.vc, a10.vc);
  }
  std::printf("   (F_h in units (N_c/k_n) sqrt(k_n/m); F_h(Q_n-) at Q = Q_n (1 - 1e-4): v_c jumps from "
              "this to 0 at Q_n)\n");

  // -- the lightly damped limit (light-damping limit of SI Eq. 6, 7): F1² Q → 80√2π/81 ≈ 4.388, F2² Q → ≈ 14.38 ----------
  std::printf("\n-- lightly damped limit: F1^2 Q -> 80 sqrt(2) pi/81 = %.5g, F2^2 Q -> 14.38\n",
              80 * std::sqrt(2.0) * pi / 81);
  for (double q : {1e2, 1e3, 1e4}) {
    const double f1 = solve_tight(jkr_hooke<double>::from_quality_factor(1.0, 0.25, q, 1.0), 1e4,
                                  ode_stepper::rk8pd, 1e-12).value;
    const double f2 = solve_tight(dmt_hertz<double>::from_quality_factor(1.0, 1.0, q, 1.0), 1e4,
                                  ode_stepper::rk8pd, 1e-12).value;
    std::printf("   Q = %-6g F1^2 Q = %.6g   F2^2 Q = %.6g\n", q, f1 * f1 * q, f2 * f2 * q);
  }

  // -- limits of the solver met on the way (docs/collision.md, "Known limits") ----------------
  // Two cases that an earlier collision.hpp got wrong; printed with a verdict so that a change
  // of the solver shows here.
  std::printf("\n-- solver checks at extreme impact speeds (tolerance 1e-12)\n");
  {
    const auto over = jkr_hooke<double>::from_quality_factor(1.0, 0.25, 0.2, 1.0);
    const critical_velocity_result r = solve_tight(over, 1e15, ode_stepper::rk8pd, 1e-12);
    std::printf("   Hookean-JKR, Q = 0.2 (overdamped: separation impossible), scan to 1e15 natural "
                "velocities: %s%s\n",
                regime_name(r.regime),
                r.regime == sticking_regime::always_sticks
                    ? "  (correct)"
                    : "  (WRONG: a spurious separation where delta_eq/L ~ 1/v falls below the "
                      "tolerance)");
    const auto law = dmt_hertz<double>::from_quality_factor(1.0, 1.0, 1.0203, 1.0);
    for (double tol : {1e-12, 1e-13}) {
      collision_options co;
      co.tolerance = tol;
      co.stop_when_captured = false;
      const cohesive::collision_outcome o = cohesive::collide(law, 1.0, 1.58489e6, co);
      std::printf("   Hertzian-DMT, Q = 1.0203, v = 1.58489e6 natural velocities, tolerance %.0e: "
                  "stuck = %d, rebound %.6g (reference: separates, 0.0551821)%s\n",
                  tol, o.stuck ? 1 : 0, o.rebound_velocity,
                  o.stuck ? "  (WRONG: a step over delta = 0 and back read as a capture)"
                          : "  (correct)");
    }
  }

  // Which stepper `automatic` ends up using: the most rk8pd steps one collision of the default
  // scan takes (the switch to msbdf comes after stiffness_step_limit = 20000).
  std::printf("\n-- stepper regime: most steps per collision over the default scan (tolerance 1e-11)\n");
  for (double q : {0.05, 0.1, 1.0, 1e4}) {
    unsigned long most[3] = {0, 0, 0};
    bool switched = false;
    for (int i = 0; i <= 24; ++i) {
      const double v = std::pow(10.0, -4 + i / 3.0);
      collision_options co;
      co.tolerance = 1e-11;
      co.stop_when_captured = false;
      const cohesive::collision_outcome o[3] = {
          cohesive::collide(jkr_hooke<double>::from_quality_factor(1.0, 0.25, q, 1.0), 1.0, v, co),
          cohesive::collide(dmt_hertz<double>::from_quality_factor(1.0, 1.0, q, 1.0), 1.0, v, co),
          cohesive::collide(dmt_hooke_hysteretic<double>::from_quality_factor(1.0, 2.0, 1.0, q, 1.0),
                            1.0, v, co)};
      for (int k = 0; k < 3; ++k) {
        most[k] = std::max(most[k], o[k].steps);
        switched = switched || o[k].switched_to_implicit;
      }
    }
    std::printf("   Q = %-6g Hookean-JKR %5lu, Hertzian-DMT %5lu, hysteretic %5lu steps; msbdf took over: %s\n",
                q, most[0], most[1], most[2], switched ? "yes" : "no");
  }

  std::printf("\n-- solver failures (collision_error) met in this study: %zu\n", failures.size());
  for (const std::string& m : failures) std::printf("   %s\n", m.c_str());

  std::FILE* f = std::fopen(csv_path.string().c_str(), "w");
  if (!f) throw std::runtime_error("cannot write " + csv_path.string());
  std::fprintf(f, "law,stiffness_ratio,Q,Q_minus_Qstar,v_c_natural,regime,rel_error_estimate,"
                  "rkck_rel_difference\n");
  for (const threshold_row& t : rows)
    std::fprintf(f, "%s,%g,%.12g,%.6g,%.12g,%s,%.3e,%.3e\n", t.law.c_str(), t.ratio, t.q,
                 t.distance, t.vc, t.regime.c_str(), t.rel_error, t.cross_check);
  std::fclose(f);
  std::printf("\nwrote %s\n", csv_path.string().c_str());
}

}  // namespace

int main(int argc, char** argv) {
  fs::path dir = ".";
  bool want_thresholds = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--thresholds") want_thresholds = true;
    else dir = a;
  }
  try {
    if (!fs::is_directory(dir)) throw std::runtime_error("not a directory: " + dir.string());
    std::vector<outcome_row> rows;
    const auto jkr10 = jkr_hooke<double>::from_quality_factor(2e5, 100, 10, particle_mass);
    const auto jkr094 = jkr_hooke<double>::from_quality_factor(2e5, 100, 0.94, particle_mass);
    const auto dmt10 = dmt_hertz<double>::from_quality_factor(1e6, 100, 10, particle_mass);
    const auto hyst094 =
        dmt_hooke_hysteretic<double>::from_quality_factor(2e5, 4e5, 100, 0.94, particle_mass);
    report("Hookean-JKR, k_n = 2e5 mg/d, N_c = 100 mg, Q = 10", jkr10,
           cohesive::critical_energy_G_jkr(10), rows);
    report("Hookean-JKR, k_n = 2e5 mg/d, N_c = 100 mg, Q = 0.94", jkr094,
           cohesive::critical_energy_G_jkr(0.94), rows);
    report("Hertzian-DMT, k_n = 1e6 mg/d^1.5, N_c = 100 mg, Q = 10", dmt10,
           cohesive::critical_energy_G_dmt(10), rows);
    report("hysteretic Hookean-DMT, k_n = 2e5 mg/d, k'_n = 2 k_n, N_c = 100 mg, Q = 0.94", hyst094,
           cohesive::critical_energy_G_hysteretic(0.94, 2.0), rows);

    const fs::path out = dir / "collision_outcomes.csv";
    std::FILE* f = std::fopen(out.string().c_str(), "w");
    if (!f) throw std::runtime_error("cannot write " + out.string());
    std::fprintf(f, "case,v_over_vc,v,stuck,restitution,contact_time,max_overlap\n");
    for (const outcome_row& r : rows)
      std::fprintf(f, "\"%s\",%g,%.10g,%d,%.10g,%.10g,%.10g\n", r.case_name.c_str(), r.ratio, r.v,
                   r.o.stuck ? 1 : 0, r.o.restitution, r.o.contact_time, r.o.max_overlap);
    std::fclose(f);
    write_g_csv(dir / "collision_G.csv");
    std::printf("\nwrote %s and %s\n", out.string().c_str(), (dir / "collision_G.csv").string().c_str());
    if (want_thresholds) thresholds(dir / "collision_thresholds.csv");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "binary_collision: %s\n", e.what());
    return 1;
  }
  return 0;
}
