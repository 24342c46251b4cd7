// benchmarks/precision_study.cpp: how accurate the float kernels are (docs/robustness.md,
// "Float precision").
//
//   precision_study [--quick] [--out DIR]
//
// For each law, the float kernel is compared with the same law evaluated in long double on the
// same float inputs and parameters (every parameter is exactly representable in float, so the
// comparison measures the kernel's rounding only). The overlap range δ/δ_eq = 1e-12 … 1e6 is cut
// into 10 bins per decade, 64 random float overlaps per bin (fixed seed); per bin the largest
// error is reported in units of float's epsilon (2^-23),
//   relative to the terms:  |N_f − N| / (eps · S),  S the sum of the magnitudes of the terms of the
//                           defining formula (JKR k δ + sqrt(4 N_c k δ); Hertz k δ^{3/2} + N_c;
//                           hysteretic k'δ + k'δ_0 + N_c, and also the physical scale k δ + N_c),
//   relative to the force:  |N_f − N| / (eps · |N|).
// The hysteretic law is measured on its unloading line, where δ − δ_0 cancels: a fresh contact
// loaded to δ_max (the x axis, in units of N_c/k_n) and unloaded to the middle of its unloading
// segment, δ = δ_max − ½ min(δ_max, N_c/(k'_n − k_n)); float and long double each follow the path
// with their own history.
// Parameters: JKR k = 2^17 m g/d, N_c = 100 m g; Hertz k = 2^20, N_c = 64; hysteretic
// k = 2e5, k'/k = 3 and 1000, N_c = 100 (all exact in float).
// Variants (local copies of the kernels, to measure what a reformulation would buy):
//   header      the library's kernel, as shipped
//   fma         JKR: N = kδ · fma(k, δ, −4N_c)/(kδ + sqrt(4N_c k) sqrt δ) where kδ > N_c (no
//               cancellation at δ_eq: the zero of the numerator is exact), the header's form below;
//               Hertz: N = fma(kδ, s, −N_c) + (e_p s + kδ r/(2s)) with e_p = fma(k, δ, −kδ) and
//               r = fma(−s, s, δ) the exact errors of the product and of s = sqrt δ;
//               hysteretic: the history as the turning point (δ_r, N_r) instead of δ_0,
//               N = clamp(fma(k', δ − δ_r, N_r), kδ − N_c, kδ)
//   double      the header's formula with double intermediates, rounded to float once
// Output: tables on stdout; DIR/robustness_float_error.csv (default DIR "."), plotted by
// docs/plots/robustness_float_error.gp. --quick: 2 bins per decade, 8 overlaps per bin.
// Compiler flags matter: with FMA contraction (-march=native and GCC's default -ffp-contract=fast)
// the header's kernels change; the numbers in docs/robustness.md are for x86-64 without FMA.
#include <cohesive/dmt_hertz.hpp>
#include <cohesive/dmt_hooke_hysteretic.hpp>
#include <cohesive/jkr_hooke.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <functional>
#include <random>
#include <string>
#include <vector>

namespace {

using ld = long double;
const ld eps = static_cast<ld>(std::numeric_limits<float>::epsilon());

ld L(float x) { return static_cast<ld>(x); }

// ---- the laws' parameters (exact in float) ------------------------------------------------------
const float jkr_k = 131072.f, jkr_nc = 100.f;  // k = 2^17 m g/d, N_c = 100 m g
const float hertz_k = 1048576.f, hertz_nc = 64.f;
const float hyst_k = 200000.f, hyst_nc = 100.f;  // k'/k = 3 and 1000 (not powers of 2)

// ---- JKR variants ----------------------------------------------------------------------------------
float jkr_fma(float k, float nc, float root, float d) {
  const float kd = k * d;
  if (!(kd > nc)) {
    const float s = std::sqrt(d);
    return s * (k * s - root);
  }
  const float s = std::sqrt(d);
  return kd * (std::fma(k, d, -4.f * nc) / (kd + root * s));
}
float jkr_double(float k, float nc, float d) {
  const double s = std::sqrt(static_cast<double>(d));
  const double root = 2 * std::sqrt(static_cast<double>(nc)) * std::sqrt(static_cast<double>(k));
  return static_cast<float>(s * (static_cast<double>(k) * s - root));
}
ld jkr_ref(float k, float nc, float d) { return L(k) * L(d) - 2 * std::sqrt(L(nc) * L(k) * L(d)); }
ld jkr_terms(float k, float nc, float d) { return L(k) * L(d) + 2 * std::sqrt(L(nc) * L(k) * L(d)); }

// ---- Hertz variants --------------------------------------------------------------------------------
float hertz_fma(float k, float nc, float d) {
  const float p = k * d;
  const float ep = std::fma(k, d, -p);      // k d − p exactly
  const float s = std::sqrt(d);
  const float r = std::fma(-s, s, d);       // d − s² exactly; sqrt(d) ≈ s + r/(2s)
  return std::fma(p, s, -nc) + (ep * s + p * (r / (2.f * s)));
}
float hertz_double(float k, float nc, float d) {
  const double dd = static_cast<double>(d);
  return static_cast<float>(static_cast<double>(k) * dd * std::sqrt(dd) - static_cast<double>(nc));
}
ld hertz_ref(float k, float nc, float d) { return L(k) * L(d) * std::sqrt(L(d)) - L(nc); }
ld hertz_terms(float k, float nc, float d) { return L(k) * L(d) * std::sqrt(L(d)) + L(nc); }

// ---- hysteretic variants: one unloading path -----------------------------------------------------
struct hyst_point {
  float d;        // where the force is measured
  float n_float;  // the variant's force
  ld n_ref;       // long double reference along the same path
  ld terms;       // k'δ + k'δ_0 + N_c (reference history)
  ld physical;    // kδ + N_c
};

// Reference: the clip law in long double with its own history.
struct hyst_ref_law {
  ld k, kp, nc, d0 = 0;
  ld step(ld d) {
    const ld loading = k * d, adhesive = loading - nc, unloading = kp * (d - d0);
    const ld slope = (kp - k) / kp;
    if (unloading >= loading) d0 = slope * d;
    else if (unloading <= adhesive) d0 = slope * d + nc / kp;
    return std::min(std::max(unloading, adhesive), loading);
  }
};

// Turning-point history (δ_r, N_r): the line through the last point where a bound was active.
struct hyst_turning_law {
  float k, kp, nc, dr = 0, nr = 0;
  float step(float d) {
    const float loading = k * d, adhesive = loading - nc;
    const float unloading = std::fma(kp, d - dr, nr);
    if (unloading >= loading) {
      dr = d;
      nr = loading;
    } else if (unloading <= adhesive) {
      dr = d;
      nr = adhesive;
    }
    return std::min(std::max(unloading, adhesive), loading);
  }
};

// The header's δ_0 history kept in double for a float kernel.
struct hyst_double_law {
  float k, kp, nc;
  double d0 = 0;
  float step(float d) {
    const double loading = double(k) * double(d), adhesive = loading - double(nc);
    const double unloading = double(kp) * (double(d) - d0);
    const double slope = (double(kp) - double(k)) / double(kp);
    if (unloading >= loading) d0 = slope * double(d);
    else if (unloading <= adhesive) d0 = slope * double(d) + double(nc) / double(kp);
    return static_cast<float>(std::min(std::max(unloading, adhesive), loading));
  }
};

template <class Step>
hyst_point hyst_path(float k, float kp, float nc, float d_max, Step&& variant_step) {
  hyst_ref_law ref{L(k), L(kp), L(nc)};
  const ld gap = L(kp) - L(k);
  const float d = static_cast<float>(L(d_max) - 0.5L * std::min(L(d_max), L(nc) / gap));
  (void)ref.step(L(d_max));
  (void)variant_step(d_max);
  hyst_point p{};
  p.d = d;
  p.n_ref = ref.step(L(d));
  p.n_float = variant_step(d);
  p.terms = L(kp) * (L(d) + std::fabs(ref.d0)) + L(nc);
  p.physical = L(k) * L(d) + L(nc);
  return p;
}

// ---- the study --------------------------------------------------------------------------------------
struct bin_result {
  ld x = 0;            // bin centre, δ/δ_eq (or δ_max/(N_c/k))
  ld terms = 0;        // max error / (eps × terms)
  ld force = 0;        // max error / (eps × |N|)
  ld physical = 0;     // hysteretic only: max error / (eps × (kδ + N_c))
};

struct series {
  std::string law, variant;
  std::vector<bin_result> bins;
};

template <class Sample>
series run(const std::string& law, const std::string& variant, int per_decade, int per_bin,
           Sample&& sample) {
  series s{law, variant, {}};
  std::mt19937_64 rng(20261213);
  std::uniform_real_distribution<double> u(0, 1);
  const int decades = 18;  // 1e-12 … 1e6
  for (int b = 0; b < decades * per_decade; ++b) {
    const ld lo = -12 + ld(b) / per_decade, hi = -12 + ld(b + 1) / per_decade;
    bin_result r;
    r.x = std::pow(10.0L, 0.5L * (lo + hi));
    for (int i = 0; i < per_bin; ++i) {
      const ld x = std::pow(10.0L, lo + (hi - lo) * static_cast<ld>(u(rng)));
      ld err = 0, terms = 0, n = 0, physical = 0;
      sample(x, err, terms, n, physical);
      r.terms = std::max(r.terms, err / (eps * terms));
      if (n != 0) r.force = std::max(r.force, err / (eps * std::fabs(n)));
      if (physical > 0) r.physical = std::max(r.physical, err / (eps * physical));
    }
    s.bins.push_back(r);
  }
  return s;
}

ld worst(const series& s, ld bin_result::*field, ld x_lo = 0, ld x_hi = 1e300L) {
  ld w = 0;
  for (const bin_result& b : s.bins)
    if (b.x >= x_lo && b.x <= x_hi) w = std::max(w, b.*field);
  return w;
}

}  // namespace

int main(int argc, char** argv) {
  bool quick = false;
  std::string out = ".";
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--quick") == 0) quick = true;
    else if (std::strcmp(argv[i], "--out") == 0 && i + 1 < argc) out = argv[++i];
    else {
      std::fprintf(stderr, "usage: precision_study [--quick] [--out DIR]\n");
      return 2;
    }
  }
  const int per_decade = quick ? 2 : 10, per_bin = quick ? 8 : 64;
  std::vector<series> all;

  // Hookean-JKR, δ_eq = 4 N_c / k.
  const cohesive::jkr_hooke<float> jkr(jkr_k, jkr_nc);
  const float jkr_root = 2.f * std::sqrt(jkr_nc) * std::sqrt(jkr_k);
  const ld jkr_eq = 4 * L(jkr_nc) / L(jkr_k);
  auto jkr_sample = [&](const std::function<float(float)>& kernel) {
    return [&, kernel](ld x, ld& err, ld& terms, ld& n, ld&) {
      const float d = static_cast<float>(x * jkr_eq);
      n = jkr_ref(jkr_k, jkr_nc, d);
      err = std::fabs(L(kernel(d)) - n);
      terms = jkr_terms(jkr_k, jkr_nc, d);
    };
  };
  all.push_back(run("jkr_hooke", "header", per_decade, per_bin,
                    jkr_sample([&](float d) { return jkr.elastic_force(d); })));
  all.push_back(run("jkr_hooke", "fma", per_decade, per_bin,
                    jkr_sample([&](float d) { return jkr_fma(jkr_k, jkr_nc, jkr_root, d); })));
  all.push_back(run("jkr_hooke", "double", per_decade, per_bin,
                    jkr_sample([&](float d) { return jkr_double(jkr_k, jkr_nc, d); })));

  // Hertzian-DMT, δ_eq = (N_c/k)^{2/3}.
  const cohesive::dmt_hertz<float> hertz(hertz_k, hertz_nc);
  const ld hertz_eq = std::pow(L(hertz_nc) / L(hertz_k), 2.0L / 3.0L);
  auto hertz_sample = [&](const std::function<float(float)>& kernel) {
    return [&, kernel](ld x, ld& err, ld& terms, ld& n, ld&) {
      const float d = static_cast<float>(x * hertz_eq);
      n = hertz_ref(hertz_k, hertz_nc, d);
      err = std::fabs(L(kernel(d)) - n);
      terms = hertz_terms(hertz_k, hertz_nc, d);
    };
  };
  all.push_back(run("dmt_hertz", "header", per_decade, per_bin,
                    hertz_sample([&](float d) { return hertz.elastic_force(d); })));
  all.push_back(run("dmt_hertz", "fma", per_decade, per_bin,
                    hertz_sample([&](float d) { return hertz_fma(hertz_k, hertz_nc, d); })));
  all.push_back(run("dmt_hertz", "double", per_decade, per_bin,
                    hertz_sample([&](float d) { return hertz_double(hertz_k, hertz_nc, d); })));

  // Hysteretic, on its unloading line, k'/k = 3 and 1000; x = δ_max / (N_c/k). (With k'/k a
  // power of 2 every operation of the header's kernel is exact here and the error vanishes.)
  for (const float ratio : {3.f, 1000.f}) {
    const float kp = hyst_k * ratio;
    const std::string name = "dmt_hooke_hysteretic_r" + std::to_string(static_cast<int>(ratio));
    const ld scale = L(hyst_nc) / L(hyst_k);
    const cohesive::dmt_hooke_hysteretic<float> law(hyst_k, kp, hyst_nc);
    auto sample = [&](int which) {
      return [&, which](ld x, ld& err, ld& terms, ld& n, ld& physical) {
        const float d_max = static_cast<float>(x * scale);
        hyst_point p{};
        if (which == 0) {
          typename cohesive::dmt_hooke_hysteretic<float>::history_type h{};
          p = hyst_path(hyst_k, kp, hyst_nc, d_max,
                        [&](float d) { return law.force(d, 0.f, 0.f, h); });
        } else if (which == 1) {
          hyst_turning_law t{hyst_k, kp, hyst_nc};
          p = hyst_path(hyst_k, kp, hyst_nc, d_max, [&](float d) { return t.step(d); });
        } else {
          hyst_double_law t{hyst_k, kp, hyst_nc};
          p = hyst_path(hyst_k, kp, hyst_nc, d_max, [&](float d) { return t.step(d); });
        }
        n = p.n_ref;
        err = std::fabs(L(p.n_float) - p.n_ref);
        terms = p.terms;
        physical = p.physical;
      };
    };
    all.push_back(run(name, "header", per_decade, per_bin, sample(0)));
    all.push_back(run(name, "fma", per_decade, per_bin, sample(1)));
    all.push_back(run(name, "double", per_decade, per_bin, sample(2)));
  }

  // ---- output ----------------------------------------------------------------------------------
  const std::string csv = out + "/robustness_float_error.csv";
  std::FILE* f = std::fopen(csv.c_str(), "w");
  if (!f) {
    std::fprintf(stderr, "precision_study: cannot write %s\n", csv.c_str());
    return 1;
  }
  std::fprintf(f, "# float kernels against long double: largest error per bin in units of float eps\n");
  std::fprintf(f, "# law,variant,x,err_terms,err_force,err_physical\n");
  for (const series& s : all)
    for (const bin_result& b : s.bins)
      std::fprintf(f, "%s,%s,%.6Le,%.4Le,%.4Le,%.4Le\n", s.law.c_str(), s.variant.c_str(), b.x,
                   b.terms, b.force, b.physical);
  std::fclose(f);

  std::printf("# Float kernels against long double (largest error, units of float eps = 2^-23)\n");
  std::printf("# x = δ/δ_eq (hysteretic: δ_max/(N_c/k), measured on the unloading line)\n\n");
  std::printf("%-24s %-7s | %-13s %-13s %-13s | %-13s %-13s %-13s\n", "law", "variant",
              "terms x<1e-3", "terms all", "phys all", "|N| x<0.3", "|N| 0.3..3", "|N| x>3");
  for (const series& s : all) {
    std::printf("%-24s %-7s | %-13.3Lg %-13.3Lg %-13.3Lg | %-13.3Lg %-13.3Lg %-13.3Lg\n",
                s.law.c_str(), s.variant.c_str(), worst(s, &bin_result::terms, 0, 1e-3L),
                worst(s, &bin_result::terms), worst(s, &bin_result::physical),
                worst(s, &bin_result::force, 0, 0.3L), worst(s, &bin_result::force, 0.3L, 3),
                worst(s, &bin_result::force, 3));
  }
  std::printf("\nwrote %s\n", csv.c_str());
  return 0;
}
