// benchmarks/work_precision.cpp: error in the critical sticking velocity v_c against CPU time,
// for every GSL stepper collision.hpp offers, over a ladder of integration tolerances.
//
//   work_precision [--quick] [--out DIR] [--repeats N] [--budget SECONDS]
//
// For each law (Hookean-JKR; Hertzian-DMT; hysteretic Hookean-DMT with k'_n/k_n = 2) and each
// quality factor Q, critical_velocity is run with every stepper at integration tolerances
// 1e-4 … 1e-12 (critical_velocity_options::integration_tolerance) and a root-search tolerance
// 100× finer (relative_tolerance = max(1e-12, 0.01 × tolerance)), so that the error measured is
// the integration's, not the bracket's. The error is |v_c − v_ref| / v_ref against a reference
// that starts from critical_velocity (rk8pd, integration tolerance 1e-13, relative_tolerance
// 1e-12) and refines it by bisection on collide's outcome at tolerance 1e-13 (see
// bisect_reference: this works around a misreported capture near the Hertzian v_c); the same
// bisection with rkck bounds the reference's own error, printed with it. CPU time (this thread's
// CLOCK_THREAD_CPUTIME_ID) is the median of `repeats` runs. A stepper's ladder stops after the
// first tolerance whose single run exceeds `budget` seconds (later, tighter tolerances would only
// be slower) or that fails (collision_error, e.g. more than max_steps steps; status "failed") or
// is refused (invalid_parameter: a stepper the law does not accept; status "refused").
//
// Natural units: m = 1 (one particle), k_n = 1; N_c = 1/4 for the Hookean-JKR law (δ_eq = 1),
// N_c = 1 for the others; v_c is then F1(Q), F2(Q), F_h(Q, 2) of collision.hpp.
//
// Output: the table on stdout and DIR/collision_work_precision.csv (default DIR "."); the plot
// is docs/plots/collision_work_precision.gp. --quick (for CI): Q = 10, rk8pd and bsimp,
// tolerances 1e-6 and 1e-10, one repeat (about a second).
#include <cohesive/collision.hpp>

#include <time.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using cohesive::critical_velocity_options;
using cohesive::critical_velocity_result;
using cohesive::ode_stepper;

double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

double median(std::vector<double> x) {
  std::sort(x.begin(), x.end());
  const std::size_t n = x.size();
  return n % 2 ? x[n / 2] : 0.5 * (x[n / 2 - 1] + x[n / 2]);
}

const char* regime_name(cohesive::sticking_regime r) {
  switch (r) {
    case cohesive::sticking_regime::threshold: return "threshold";
    case cohesive::sticking_regime::always_sticks: return "always_sticks";
    case cohesive::sticking_regime::never_sticks: return "never_sticks";
  }
  return "?";
}

// One of the three laws in natural units, for a given Q.
enum class law_kind { jkr, dmt, hysteretic };

const char* law_name(law_kind k) {
  switch (k) {
    case law_kind::jkr: return "jkr_hooke";
    case law_kind::dmt: return "dmt_hertz";
    case law_kind::hysteretic: return "hysteretic_r2";
  }
  return "?";
}

// The reference: bisection in log v on the outcome of collide (rk8pd, tolerance 1e-13) to 1e-13
// relative, started from critical_velocity's answer. A "captured" outcome whose escape energy is
// >= 0 is read as separated: near v_c the barely separating Hertzian pair can step over δ = 0 and
// back (the law's continuation −N_c beyond contact pulls it in), and collide then reports a
// turning point outside the contact as a capture with E = 0 (a capture proper has E < 0).
template <class Law>
double bisect_reference(const Law& law, double guess, ode_stepper st) {
  cohesive::collision_options co;
  co.tolerance = 1e-13;
  co.stepper = st;
  co.stop_when_captured = false;
  auto separates = [&](double v) {
    const cohesive::collision_outcome o = cohesive::collide(law, 1.0, v, co);
    return !o.stuck || o.escape_energy >= 0;
  };
  double lo = guess * 0.9, hi = guess * 1.1;
  while (separates(lo)) lo *= 0.9;
  while (!separates(hi)) hi *= 1.1;
  while (hi / lo - 1 > 1e-13) {
    const double mid = std::sqrt(lo * hi);
    (separates(mid) ? hi : lo) = mid;
  }
  return std::sqrt(lo * hi);
}

double reference(law_kind k, double q, double guess, ode_stepper st) {
  switch (k) {
    case law_kind::jkr:
      return bisect_reference(cohesive::jkr_hooke<double>::from_quality_factor(1.0, 0.25, q, 1.0),
                              guess, st);
    case law_kind::dmt:
      return bisect_reference(cohesive::dmt_hertz<double>::from_quality_factor(1.0, 1.0, q, 1.0),
                              guess, st);
    case law_kind::hysteretic:
      return bisect_reference(
          cohesive::dmt_hooke_hysteretic<double>::from_quality_factor(1.0, 2.0, 1.0, q, 1.0),
          guess, st);
  }
  return 0;
}

critical_velocity_result solve(law_kind k, double q, const critical_velocity_options& o) {
  switch (k) {
    case law_kind::jkr:
      return cohesive::critical_velocity(
          cohesive::jkr_hooke<double>::from_quality_factor(1.0, 0.25, q, 1.0), 1.0, o);
    case law_kind::dmt:
      return cohesive::critical_velocity(
          cohesive::dmt_hertz<double>::from_quality_factor(1.0, 1.0, q, 1.0), 1.0, o);
    case law_kind::hysteretic:
      return cohesive::critical_velocity(
          cohesive::dmt_hooke_hysteretic<double>::from_quality_factor(1.0, 2.0, 1.0, q, 1.0), 1.0,
          o);
  }
  return {};
}

struct row {
  std::string law;
  double q;
  std::string stepper;
  double tolerance;
  double relative_tolerance;
  std::string status;  // ok | failed | refused | skipped
  double value;
  double error;         // relative error against the reference
  double error_estimate;  // the solver's own estimate, relative
  double cpu_seconds;   // median
  unsigned long collisions;
};

void usage() {
  std::fprintf(stderr,
               "usage: work_precision [--quick] [--out DIR] [--repeats N] [--budget SECONDS]\n");
}

}  // namespace

int main(int argc, char** argv) {
  bool quick = false;
  std::filesystem::path out_dir = ".";
  int repeats = 3;
  double budget = 1.0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--quick") {
      quick = true;
    } else if (a == "--out" && i + 1 < argc) {
      out_dir = argv[++i];
    } else if (a == "--repeats" && i + 1 < argc) {
      repeats = std::max(1, std::atoi(argv[++i]));
    } else if (a == "--budget" && i + 1 < argc) {
      budget = std::atof(argv[++i]);
    } else {
      usage();
      return 2;
    }
  }

  std::vector<double> qs = {0.1, 1.2, 10, 100};
  std::vector<ode_stepper> steppers = {
      ode_stepper::rk2,    ode_stepper::rk4,    ode_stepper::rkf45,   ode_stepper::rkck,
      ode_stepper::rk8pd,  ode_stepper::rk1imp, ode_stepper::rk2imp,  ode_stepper::rk4imp,
      ode_stepper::bsimp,  ode_stepper::msadams, ode_stepper::msbdf,  ode_stepper::automatic};
  std::vector<double> tolerances = {1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 1e-11, 1e-12};
  if (quick) {
    qs = {10};
    steppers = {ode_stepper::rk8pd, ode_stepper::bsimp};
    tolerances = {1e-6, 1e-10};
    repeats = 1;
  }
  const std::vector<law_kind> laws = {law_kind::jkr, law_kind::dmt, law_kind::hysteretic};

  std::vector<row> rows;
  std::printf("# work-precision of critical_velocity: relative error in v_c against CPU time\n");
  std::printf("# reference: rk8pd, integration_tolerance 1e-13, relative_tolerance 1e-12; "
              "runs: relative_tolerance = max(1e-12, 0.01 x tolerance); time = median of %d\n",
              repeats);
  try {
    for (law_kind lk : laws) {
      for (double q : qs) {
        critical_velocity_options ro;
        ro.relative_tolerance = 1e-12;
        ro.integration_tolerance = 1e-13;
        ro.stepper = ode_stepper::rk8pd;
        critical_velocity_result ref = solve(lk, q, ro);
        const bool finite = ref.regime == cohesive::sticking_regime::threshold;
        const double library_ref = ref.value;
        double ref_diff = 0;
        if (finite) {
          ref.value = reference(lk, q, library_ref, ode_stepper::rk8pd);
          ref_diff = std::fabs(reference(lk, q, library_ref, ode_stepper::rkck) / ref.value - 1);
        }
        std::printf("\n## %s  Q = %g   v_ref = %.15g (%s; the same bisection with rkck differs by "
                    "%.2e; critical_velocity at the reference settings by %.2e)\n",
                    law_name(lk), q, ref.value, regime_name(ref.regime), ref_diff,
                    finite ? std::fabs(library_ref / ref.value - 1) : 0.0);
        std::printf("%-10s %8s %14s %12s %10s %11s %6s\n", "stepper", "tol", "v_c", "rel.error",
                    "estimate", "cpu[ms]", "coll.");
        for (ode_stepper st : steppers) {
          bool stop = false;
          for (double tol : tolerances) {
            row r{law_name(lk), q, cohesive::stepper_name(st), tol, std::max(1e-12, 0.01 * tol),
                  "ok", std::numeric_limits<double>::quiet_NaN(),
                  std::numeric_limits<double>::quiet_NaN(),
                  std::numeric_limits<double>::quiet_NaN(), 0.0, 0};
            if (stop) {
              r.status = "skipped";
              rows.push_back(r);
              continue;
            }
            critical_velocity_options o;
            o.integration_tolerance = tol;
            o.relative_tolerance = r.relative_tolerance;
            o.stepper = st;
            std::vector<double> times;
            critical_velocity_result res;
            try {
              for (int k = 0; k < repeats; ++k) {
                const double t0 = thread_cpu_seconds();
                res = solve(lk, q, o);
                const double t1 = thread_cpu_seconds();
                times.push_back(t1 - t0);
                if (t1 - t0 > budget) break;  // one run is enough to know it is too slow
              }
            } catch (const cohesive::collision_error& e) {
              r.status = "failed";
              rows.push_back(r);
              std::printf("%-10s %8.0e %14s   (%s)\n", r.stepper.c_str(), tol, "failed", e.what());
              stop = true;
              continue;
            } catch (const std::invalid_argument& e) {  // a stepper the law refuses
              r.status = "refused";
              rows.push_back(r);
              std::printf("%-10s %8.0e %14s   (%s)\n", r.stepper.c_str(), tol, "refused", e.what());
              stop = true;
              continue;
            }
            r.cpu_seconds = median(times);
            r.collisions = res.collisions;
            r.value = res.value;
            if (finite) {
              r.error = std::fabs(res.value - ref.value) / ref.value;
              r.error_estimate = res.error_estimate / ref.value;
            } else {
              // No finite v_c: the error is whether the regime agrees (0 or 1).
              r.error = res.regime == ref.regime ? 0.0 : 1.0;
              r.error_estimate = 0.0;
            }
            rows.push_back(r);
            std::printf("%-10s %8.0e %14.10g %12.3e %10.2e %11.4f %6lu%s\n", r.stepper.c_str(), tol,
                        r.value, r.error, r.error_estimate, 1e3 * r.cpu_seconds, r.collisions,
                        times.back() > budget ? "  (over budget: ladder stopped)" : "");
            if (times.back() > budget) stop = true;
          }
        }
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "work_precision: %s\n", e.what());
    return 1;
  }

  // Summary: for each law and Q, the cheapest run reaching each accuracy.
  std::printf("\n# cheapest stepper reaching a relative error (finite v_c only)\n");
  std::printf("%-14s %6s %10s %-10s %8s %11s\n", "law", "Q", "error<=", "stepper", "tol",
              "cpu[ms]");
  for (law_kind lk : laws) {
    for (double q : qs) {
      for (double target : {1e-4, 1e-6, 1e-8, 1e-10}) {
        const row* best = nullptr;
        for (const row& r : rows) {
          if (r.law != law_name(lk) || r.q != q || r.status != "ok" || !(r.error <= target))
            continue;
          if (!(r.value > 0) || std::isinf(r.value)) continue;
          if (!best || r.cpu_seconds < best->cpu_seconds) best = &r;
        }
        if (best)
          std::printf("%-14s %6g %10.0e %-10s %8.0e %11.4f\n", law_name(lk), q, target,
                      best->stepper.c_str(), best->tolerance, 1e3 * best->cpu_seconds);
      }
    }
  }

  // How honest is critical_velocity's error_estimate? Count the runs (finite v_c, error above the
  // reference's own uncertainty of ~1e-11) whose estimate is below the achieved error.
  std::printf("\n# error_estimate against the achieved error (finite v_c, error > 1e-10)\n");
  std::printf("%-10s %6s %10s %10s %14s\n", "stepper", "runs", "under", "under 10x", "worst ratio");
  for (ode_stepper st : steppers) {
    int runs = 0, under = 0, under10 = 0;
    double worst = 0;
    for (const row& r : rows) {
      if (r.stepper != cohesive::stepper_name(st) || r.status != "ok") continue;
      if (!(r.value > 0) || std::isinf(r.value) || !(r.error > 1e-10)) continue;
      ++runs;
      if (r.error_estimate < r.error) ++under;
      if (r.error_estimate < 0.1 * r.error) ++under10;
      worst = std::max(worst, r.error / std::max(r.error_estimate, 1e-300));
    }
    std::printf("%-10s %6d %10d %10d %14.3g\n", cohesive::stepper_name(st), runs, under, under10,
                worst);
  }

  const std::filesystem::path csv = out_dir / "collision_work_precision.csv";
  std::FILE* f = std::fopen(csv.string().c_str(), "w");
  if (!f) {
    std::fprintf(stderr, "work_precision: cannot write %s\n", csv.string().c_str());
    return 1;
  }
  std::fprintf(f, "law,Q,stepper,tolerance,relative_tolerance,status,v_c,rel_error,rel_estimate,"
                  "cpu_seconds,collisions\n");
  for (const row& r : rows)
    std::fprintf(f, "%s,%g,%s,%.0e,%.0e,%s,%.15g,%.6e,%.6e,%.6e,%lu\n", r.law.c_str(), r.q,
                 r.stepper.c_str(), r.tolerance, r.relative_tolerance, r.status.c_str(), r.value,
                 r.error, r.error_estimate, r.cpu_seconds, r.collisions);
  std::fclose(f);
  std::printf("\nwrote %s\n", csv.string().c_str());
  return 0;
}
