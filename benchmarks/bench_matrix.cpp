// benchmarks/bench_matrix.cpp: the kernel benchmark matrix, its baselines and its ceilings, in
// one binary (docs/performance.md, "The matrix").
//
// Cases: each normal law alone (Hookean-JKR, Hertzian-DMT, hysteretic Hookean-DMT) and the
// Hookean-JKR law in three compositions (normal only; normal + Cundall–Strack tangential;
// normal + tangential + rolling (+ twisting in 3D)), in float and double, 2D and 3D, over n
// contacts stored as structure-of-arrays whose footprint fits L1, L2, L3 or only main memory.
//
// Variants of a case, all reading and writing the very same arrays (the same bytes per contact):
//   hand      a plain function of the same formula, written as a host code would without the
//             library (plain scalars, no Eigen), same convention and same slip rule;
//   bare      (normal-only compositions) the law's `force` alone, what a normal-only contact
//             must cost no more than;
//   library   the library's scalar kernel in a loop: law.force, or contact<...>::evaluate;
//   virtual   runtime dispatch shaped like LAMMPS's modular granular model (src/GRANULAR/
//             granular_model.cpp): a GranularModel whose sub-models (normal, damping,
//             tangential, rolling, twisting) are objects called through virtual functions for
//             every contact, reading and writing the per-contact state kept as the model's
//             members (gm->delta, Fncrit, ...), chosen at run time;
//   batch     batch.hpp: batch_force, or batch_evaluate (normal + tangential).
// All variants of a case run in turn, round after round (the order rotated), each timed with the
// thread's CPU clock over blocks of >= 2^16 contact evaluations and >= 2^20 in all per
// repetition: they see the same machine load, so their ratios are robust on a shared machine. Counters: `<variant>_ns`
// per contact; the summary (summarize.py) takes medians over repetitions of each variant and of
// each ratio.
//
// Ceilings, for the roofline: `ceiling/copy` (a stream copy, a[i] = b[i], of the same
// footprints; bytes = read + written) and `ceiling/fma` (independent packet FMAs in registers,
// Eigen's pmadd: the peak arithmetic rate of the build's instruction set). Each case reports
// the bytes and flops per contact its arrays and formula need (counted by hand, a square root
// or a division as one flop); summarize.py divides by the ceilings of the same run.
//
// Data: overlaps uniform in (0, 2 δ_eq) (hysteretic: (0, 4 N_c/k_n)), two overlap arrays and two
// tangential-velocity arrays alternating from one pass to the next (two time steps), so that
// hysteretic contacts change branch and springs stick or slip; normals random unit vectors,
// v_t in the tangent plane with speeds up to 2 μ F_n,crit/(m γ_t) (a part slips), rotation rates
// random. Fixed seeds. Parameters: those of examples/laws_table.cpp (d = m = g = 1).
#include <cohesive/batch.hpp>
#include <cohesive/contact.hpp>
#include <cohesive/rolling.hpp>
#include <cohesive/tangential.hpp>
#include <cohesive/twisting.hpp>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <ctime>
#include <functional>
#include <memory>
#include <random>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace {

// ---- machine: cache footprints ----------------------------------------------------------------
// Footprints of one variant's arrays: well inside L1d (48 KiB here), L2 (1 MiB), L3 (32 MiB per
// CCD), and far beyond it.
struct level {
  const char* name;
  std::size_t bytes;
};
constexpr level levels[] = {{"L1", std::size_t(24) << 10},
                            {"L2", std::size_t(512) << 10},
                            {"L3", std::size_t(8) << 20},
                            {"mem", std::size_t(256) << 20}};

/// log2 of the contact evaluations per variant: >= 2^block_log2 per timed block, >= 2^total_log2
/// per repetition. `--quick` (the test suite's smoke run) lowers both.
int block_log2 = 16, total_log2 = 20;

double thread_seconds() noexcept {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

template <class S>
const char* scalar_name() {
  return std::is_same<S, float>::value ? "float" : "double";
}

/// 64-byte aligned scalar arrays, staggered by cache lines (no 4K aliasing between arrays).
template <class S>
class arena {
 public:
  S* make(std::size_t n) {
    const std::size_t lines = (n * sizeof(S) + 63) / 64 + 3 + (count_ % 8);
    storage_.emplace_back(new unsigned char[lines * 64 + 64]);
    unsigned char* base = storage_.back().get();
    base += (64 - reinterpret_cast<std::uintptr_t>(base) % 64) % 64;
    base += 64 * (count_++ % 8);
    S* p = reinterpret_cast<S*>(base);
    std::fill(p, p + n, S(0));
    return p;
  }

 private:
  std::vector<std::unique_ptr<unsigned char[]>> storage_;
  std::size_t count_ = 0;
};

/// One benchmark's variants, run in turn each iteration; `<name>_ns` counters per contact.
struct variant {
  std::string name;
  std::function<void(std::size_t step)> pass;  // one pass over all contacts at time step `step`
};

/// The outputs of a pass, as doubles (to check that the variants compute the same thing).
using snapshot_fn = std::function<std::vector<double>()>;

void run_group(benchmark::State& state, std::size_t n, std::vector<variant>& variants,
               double bytes_per_contact, double flops_per_contact, const snapshot_fn& outputs) {
  const std::size_t passes = std::max<std::size_t>(1, (std::size_t(1) << block_log2) / n);
  std::vector<double> seconds(variants.size(), 0.0);
  std::vector<std::size_t> steps(variants.size(), 0);
  // A first pass of each variant from fresh histories, checked against the first variant's:
  // counter max_difference = max |out − out_first| / max |out_first| over all outputs.
  std::vector<double> first;
  double difference = 0;
  for (std::size_t k = 0; k < variants.size(); ++k) {
    variants[k].pass(steps[k]++);
    const std::vector<double> out = outputs();
    if (k == 0) {
      first = out;
      continue;
    }
    double scale = 0, worst = 0;
    for (std::size_t i = 0; i < out.size(); ++i) {
      scale = std::max(scale, std::fabs(first[i]));
      worst = std::max(worst, std::fabs(out[i] - first[i]));
    }
    difference = std::max(difference, scale > 0 ? worst / scale : worst);
  }
  state.counters["max_difference"] = difference;
  // One benchmark iteration (registered with Iterations(1): the setup above is not repeated by
  // Google Benchmark's search for an iteration count) of `rounds` rounds, each variant in turn
  // in every round (the order rotated), until each has evaluated >= 2^20 contacts.
  const std::size_t per_round = passes * n;
  const std::size_t rounds =
      std::max<std::size_t>(3, ((std::size_t(1) << total_log2) + per_round - 1) / per_round);
  for (auto _ : state) {
    for (std::size_t round = 0; round < rounds; ++round) {
      for (std::size_t j = 0; j < variants.size(); ++j) {
        const std::size_t k = (j + round) % variants.size();
        const double start = thread_seconds();
        for (std::size_t p = 0; p < passes; ++p) variants[k].pass(steps[k]++);
        seconds[k] += thread_seconds() - start;
      }
    }
  }
  const double evaluations = static_cast<double>(state.iterations()) *
                             static_cast<double>(rounds) * static_cast<double>(per_round);
  for (std::size_t k = 0; k < variants.size(); ++k)
    state.counters[variants[k].name + "_ns"] = 1e9 * seconds[k] / evaluations;
  state.counters["contacts"] = static_cast<double>(n);
  state.counters["bytes_per_contact"] = bytes_per_contact;
  state.counters["flops_per_contact"] = flops_per_contact;
  state.SetItemsProcessed(static_cast<std::int64_t>(evaluations) *
                          static_cast<std::int64_t>(variants.size()));
}

// ---- parameters (examples/laws_table.cpp) -----------------------------------------------------
template <class S>
cohesive::jkr_hooke<S> make_jkr() {
  return cohesive::jkr_hooke<S>::from_quality_factor(S(2e5), S(100), S(10), S(1));
}
template <class S>
cohesive::dmt_hertz<S> make_hertz() {
  return cohesive::dmt_hertz<S>::from_quality_factor(S(1e6), S(100), S(10), S(1));
}
template <class S>
cohesive::dmt_hooke_hysteretic<S> make_hyst() {
  return cohesive::dmt_hooke_hysteretic<S>::from_quality_factor(S(2e5), S(4e5), S(100), S(0.94),
                                                               S(1));
}

// =============================================================================================
// Runtime dispatch shaped like LAMMPS's GranularModel (src/GRANULAR/granular_model.h,
// gran_sub_mod*.h): per-contact state as members of the model, sub-models reading it through
// `gm`, one virtual call per sub-model per contact. Same physics as the library.
// =============================================================================================
namespace lammps_like {

template <class S>
class GranularModel;

template <class S>
struct GranSubMod {
  GranularModel<S>* gm = nullptr;
  virtual ~GranSubMod() = default;
};
template <class S>
struct GranSubModNormal : GranSubMod<S> {
  virtual S calculate_forces() = 0;             // elastic normal force Fne
  virtual S calculate_contact_radius() { return S(0); }
  virtual S calculate_forces_parts() { return calculate_forces(); }
};
template <class S>
struct GranSubModDamping : GranSubMod<S> {
  virtual S calculate_forces() = 0;  // Fdamp
};
template <class S>
struct GranSubModTangential : GranSubMod<S> {
  virtual void calculate_forces() = 0;  // fills gm->fs
};
template <class S>
struct GranSubModRolling : GranSubMod<S> {
  virtual void calculate_forces() = 0;  // fills gm->fr
};
template <class S>
struct GranSubModTwisting : GranSubMod<S> {
  virtual void calculate_forces() = 0;  // fills gm->magtortwist
};

template <class S>
class GranularModel {
 public:
  // per-contact state, members as in LAMMPS
  S nx[3] = {}, delta = 0, ddot = 0, vt[3] = {}, wr[3] = {}, arm_i = 0, arm_j = 0, Reff = 0,
    meff = 0, dt = 0, Fne = 0, Fdamp = 0, Fntot = 0, Fncrit = 0, fs[3] = {}, fr[3] = {},
    magtortwist = 0;
  S* history = nullptr;  // raw per-contact history, offsets fixed by the sub-models
  int dim = 3;
  S forces[3] = {}, torquesi[3] = {}, torquesj[3] = {};
  GranSubModNormal<S>* normal_model = nullptr;
  GranSubModDamping<S>* damping_model = nullptr;
  GranSubModTangential<S>* tangential_model = nullptr;
  GranSubModRolling<S>* rolling_model = nullptr;
  GranSubModTwisting<S>* twisting_model = nullptr;
  S adhesion = 0;

  bool check_contact() const noexcept { return delta > S(0); }
  void calculate_forces() {
    Fne = normal_model->calculate_forces();
    Fdamp = damping_model->calculate_forces();
    Fntot = Fne + Fdamp;
    Fncrit = std::fabs(Fne + S(2) * adhesion);  // Thornton, as LAMMPS's JKR/DMT
    for (int k = 0; k < dim; ++k) forces[k] = Fntot * nx[k];
    for (int k = 0; k < 3; ++k) torquesi[k] = torquesj[k] = S(0);
    if (tangential_model) {
      tangential_model->calculate_forces();
      for (int k = 0; k < dim; ++k) forces[k] += fs[k];
      if (dim == 3) {
        const S t[3] = {nx[1] * fs[2] - nx[2] * fs[1], nx[2] * fs[0] - nx[0] * fs[2],
                        nx[0] * fs[1] - nx[1] * fs[0]};
        for (int k = 0; k < 3; ++k) {
          torquesi[k] -= arm_i * t[k];
          torquesj[k] -= arm_j * t[k];
        }
      } else {
        const S t = nx[0] * fs[1] - nx[1] * fs[0];
        torquesi[0] -= arm_i * t;
        torquesj[0] -= arm_j * t;
      }
    }
    if (rolling_model) {
      rolling_model->calculate_forces();
      if (dim == 3) {
        const S t[3] = {nx[1] * fr[2] - nx[2] * fr[1], nx[2] * fr[0] - nx[0] * fr[2],
                        nx[0] * fr[1] - nx[1] * fr[0]};
        for (int k = 0; k < 3; ++k) {
          torquesi[k] += Reff * t[k];
          torquesj[k] -= Reff * t[k];
        }
      } else {
        const S t = Reff * (nx[0] * fr[1] - nx[1] * fr[0]);
        torquesi[0] += t;
        torquesj[0] -= t;
      }
    }
    if (twisting_model) {
      twisting_model->calculate_forces();
      for (int k = 0; k < 3; ++k) {
        torquesi[k] += magtortwist * nx[k];
        torquesj[k] -= magtortwist * nx[k];
      }
    }
  }
};

template <class S>
struct NormalJKRHooke : GranSubModNormal<S> {
  S k, root;
  NormalJKRHooke(S k_, S nc) : k(k_), root(std::sqrt(S(4) * nc * k_)) {}
  S calculate_forces() override {
    const S s = std::sqrt(this->gm->delta);
    return s * (k * s - root);
  }
};
template <class S>
struct NormalDMTHertz : GranSubModNormal<S> {
  S k, nc;
  NormalDMTHertz(S k_, S nc_) : k(k_), nc(nc_) {}
  S calculate_forces() override {
    return k * this->gm->delta * std::sqrt(this->gm->delta) - nc;
  }
};
template <class S>
struct NormalHysteretic : GranSubModNormal<S> {
  S k, kp, nc, slope, shift;
  NormalHysteretic(S k_, S kp_, S nc_)
      : k(k_), kp(kp_), nc(nc_), slope((kp_ - k_) / kp_), shift(nc_ / kp_) {}
  S calculate_forces() override {
    GranularModel<S>& m = *this->gm;
    S& d0 = m.history[0];
    const S loading = k * m.delta, unloading = kp * (m.delta - d0);
    const S on_line = slope * m.delta;
    d0 = std::min(std::max(d0, on_line), on_line + shift);
    return std::min(std::max(unloading, loading - nc), loading);
  }
};
template <class S>
struct DampingViscous : GranSubModDamping<S> {  // m_eff γ_n δ̇ (Hookean laws)
  S g;
  explicit DampingViscous(S g_) : g(g_) {}
  S calculate_forces() override { return this->gm->meff * g * this->gm->ddot; }
};
template <class S>
struct DampingHertz : GranSubModDamping<S> {  // m_eff γ_n sqrt(δ) δ̇ (SI Eq. 1)
  S g;
  explicit DampingHertz(S g_) : g(g_) {}
  S calculate_forces() override {
    return std::sqrt(this->gm->delta) * this->gm->meff * g * this->gm->ddot;
  }
};

/// The spring–dashpot–slider of tangential.hpp / rolling.hpp on raw arrays: rotate ξ into the
/// plane (length kept), ξ += v dt, F = −k ξ − c v, cap at f_max, shorten ξ to f_max/k.
template <int Dim, class S>
inline void slider(const S* n, const S* v, S k, S c, S f_max, S dt, S* xi, S* f) {
  S xn = 0, old2 = 0, new2 = 0;
  for (int j = 0; j < Dim; ++j) {
    xn += xi[j] * n[j];
    old2 += xi[j] * xi[j];
  }
  for (int j = 0; j < Dim; ++j) {
    xi[j] -= xn * n[j];
    new2 += xi[j] * xi[j];
  }
  const S scale = new2 > S(0) ? std::sqrt(old2 / new2) : S(0);
  S f2 = 0;
  for (int j = 0; j < Dim; ++j) {
    xi[j] = xi[j] * scale + v[j] * dt;
    f[j] = -k * xi[j] - c * v[j];
    f2 += f[j] * f[j];
  }
  if (f2 > f_max * f_max) {
    const S r = f_max / std::sqrt(f2);
    S xi2 = 0;
    for (int j = 0; j < Dim; ++j) {
      f[j] *= r;
      xi2 += xi[j] * xi[j];
    }
    const S spring = k * std::sqrt(xi2);
    if (spring > f_max)
      for (int j = 0; j < Dim; ++j) xi[j] *= f_max / spring;
  }
}

template <class S>
struct TangentialLinearHistory : GranSubModTangential<S> {
  S k, g, mu;
  int offset;
  TangentialLinearHistory(S k_, S g_, S mu_, int offset_) : k(k_), g(g_), mu(mu_), offset(offset_) {}
  void calculate_forces() override {
    GranularModel<S>& m = *this->gm;
    if (m.dim == 3)
      slider<3>(m.nx, m.vt, k, m.meff * g, mu * m.Fncrit, m.dt, m.history + offset, m.fs);
    else
      slider<2>(m.nx, m.vt, k, m.meff * g, mu * m.Fncrit, m.dt, m.history + offset, m.fs);
  }
};
template <class S>
struct RollingSDS : GranSubModRolling<S> {
  S k, g, mu;
  int offset;
  RollingSDS(S k_, S g_, S mu_, int offset_) : k(k_), g(g_), mu(mu_), offset(offset_) {}
  void calculate_forces() override {
    GranularModel<S>& m = *this->gm;
    S vr[3];
    if (m.dim == 3) {  // R_eff (ω_i − ω_j) × n
      vr[0] = m.Reff * (m.wr[1] * m.nx[2] - m.wr[2] * m.nx[1]);
      vr[1] = m.Reff * (m.wr[2] * m.nx[0] - m.wr[0] * m.nx[2]);
      vr[2] = m.Reff * (m.wr[0] * m.nx[1] - m.wr[1] * m.nx[0]);
    } else {
      vr[0] = -m.Reff * m.wr[0] * m.nx[1];
      vr[1] = m.Reff * m.wr[0] * m.nx[0];
    }
    if (m.dim == 3)
      slider<3>(m.nx, vr, k, g, mu * m.Fncrit, m.dt, m.history + offset, m.fr);
    else
      slider<2>(m.nx, vr, k, g, mu * m.Fncrit, m.dt, m.history + offset, m.fr);
  }
};
template <class S>
struct TwistingSDS : GranSubModTwisting<S> {
  S k, g, mu;
  int offset;
  TwistingSDS(S k_, S g_, S mu_, int offset_) : k(k_), g(g_), mu(mu_), offset(offset_) {}
  void calculate_forces() override {
    GranularModel<S>& m = *this->gm;
    const S w = m.wr[0] * m.nx[0] + m.wr[1] * m.nx[1] + m.wr[2] * m.nx[2];
    S& angle = m.history[offset];
    angle += w * m.dt;
    S t = -k * angle - g * w;
    const S limit = mu * m.Fncrit;
    if (std::fabs(t) > limit) {
      t = t > S(0) ? limit : -limit;
      const S spring = k * std::fabs(angle);
      if (spring > limit) angle *= limit / spring;
    }
    m.magtortwist = t;
  }
};

}  // namespace lammps_like

/// The sub-models are built from a run-time choice (as LAMMPS parses its pair_coeff line), so
/// the compiler cannot devirtualise the calls.
volatile int runtime_choice = 1;

// =============================================================================================
// Normal laws alone
// =============================================================================================
// hyst: contacts change line at random from one pass to the next (the worst case for a
// branch); hyst_persistent: every contact stays on its unloading/reloading line, as the contacts
// of a packing at rest do (the realistic case: a contact changes line rarely).
enum class law_id { jkr, hertz, hyst, hyst_persistent };
const char* law_name(law_id id) {
  switch (id) {
    case law_id::jkr: return "jkr_hooke";
    case law_id::hertz: return "dmt_hertz";
    case law_id::hyst: return "dmt_hooke_hysteretic";
    case law_id::hyst_persistent: break;
  }
  return "dmt_hooke_hysteretic_persistent";
}

template <class S>
struct normal_data {
  std::size_t n;
  arena<S> mem;
  S *overlap[2], *rate, *mass, *force, *d0_hand, *d0_clamp, *d0_library, *d0_virtual, *d0_batch;
  normal_data(std::size_t n_, double extent, double rate_extent, std::uint64_t seed) : n(n_) {
    overlap[0] = mem.make(n);
    overlap[1] = mem.make(n);
    rate = mem.make(n);
    mass = mem.make(n);
    force = mem.make(n);
    d0_hand = mem.make(n);
    d0_library = mem.make(n);
    d0_virtual = mem.make(n);
    d0_clamp = mem.make(n);
    d0_batch = mem.make(n);
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (std::size_t i = 0; i < n; ++i) {
      for (int t = 0; t < 2; ++t) overlap[t][i] = static_cast<S>(extent * std::max(u(rng), 1e-6));
      rate[i] = static_cast<S>(rate_extent * (2 * u(rng) - 1));
      mass[i] = static_cast<S>(0.25 + 0.25 * u(rng));
    }
  }
};

template <class S>
void bench_normal(benchmark::State& state, law_id id, std::size_t footprint) {
  const bool hyst = id == law_id::hyst || id == law_id::hyst_persistent;
  // bytes per contact of one pass: δ, δ̇, m_eff read, N written (+ δ_0 read and written)
  const double bytes = static_cast<double>(sizeof(S)) * (hyst ? 6.0 : 4.0);
  const std::size_t n = std::max<std::size_t>(64, static_cast<std::size_t>(static_cast<double>(footprint) / bytes));
  // flops per contact (a sqrt as one): JKR 1 sqrt + 6, Hertz 1 sqrt + 6, hysteretic 13 (with
  // min/max), plus the contact test
  const double flops = hyst ? 14.0 : 8.0;
  double extent = 0, rate_extent = 0;
  if (id == law_id::jkr) {
    extent = 2 * double(make_jkr<double>().equilibrium_overlap());
    rate_extent = extent / 2 * make_jkr<double>().linearised_frequency(1.0);
  } else if (id == law_id::hertz) {
    extent = 2 * double(make_hertz<double>().equilibrium_overlap());
    rate_extent = extent / 2 * make_hertz<double>().linearised_frequency(1.0);
  } else {
    extent = 4 * make_hyst<double>().adhesion() / make_hyst<double>().loading_stiffness();
    rate_extent = make_hyst<double>().equilibrium_overlap() * make_hyst<double>().linearised_frequency(1.0);
  }
  normal_data<S> c(n, extent, rate_extent, 0x5eed0000u + static_cast<std::uint64_t>(id));
  const auto jkr = make_jkr<S>();
  const auto hertz = make_hertz<S>();
  const auto hy = make_hyst<S>();
  if (id == law_id::hyst_persistent) {
    // δ in (N_c/k_n)(0.5, 1.5), on the unloading/reloading line half-way inside the band
    // (k'_n(δ − δ_0) = k_n δ − N_c/2), and the second pass a little further in: every contact
    // stays on its line (the band is N_c/(k'_n − k_n) wide in δ).
    const double k = hy.loading_stiffness(), kp = hy.unloading_stiffness(), nc = hy.adhesion();
    for (std::size_t i = 0; i < c.n; ++i) {
      const double d = nc / k * (0.5 + double(c.overlap[0][i]) / extent);
      c.overlap[0][i] = static_cast<S>(d);
      c.overlap[1][i] = static_cast<S>(d + 0.1 * nc / (kp - k));
      const S d0 = static_cast<S>(d - (k * d - nc / 2) / kp);
      for (S* h : {c.d0_hand, c.d0_clamp, c.d0_library, c.d0_virtual, c.d0_batch}) h[i] = d0;
    }
  }
  std::vector<variant> v;
  // hand-written: the textbook formulas with plain locals
  if (id == law_id::jkr) {
    // hand-written: the law's formula, N_el = 2 s (½ k_n s − sqrt(N_c k_n)) with s = sqrt(δ) (the
    // factored form that cannot overflow, jkr_hooke.hpp)
    v.push_back({"hand", [&c, k = jkr.stiffness(), r = std::sqrt(jkr.adhesion()) * std::sqrt(jkr.stiffness()),
                          g = jkr.damping()](std::size_t t) {
                   const S* d = c.overlap[t & 1u];
                   for (std::size_t i = 0; i < c.n; ++i) {
                     if (!(d[i] > S(0))) {
                       c.force[i] = S(0);
                       continue;
                     }
                     const S s = std::sqrt(d[i]);
                     c.force[i] = S(2) * (s * (k * s / S(2) - r)) + c.mass[i] * g * c.rate[i];
                   }
                   benchmark::ClobberMemory();
                 }});
    // hand-written, the textbook form k_n δ − sqrt(4 N_c k_n δ) (which overflows for large N_c k_n δ)
    v.push_back({"hand_textbook", [&c, k = jkr.stiffness(), nc = jkr.adhesion(), g = jkr.damping()](std::size_t t) {
                   const S* d = c.overlap[t & 1u];
                   for (std::size_t i = 0; i < c.n; ++i)
                     c.force[i] = d[i] > S(0) ? k * d[i] - std::sqrt(S(4) * nc * k * d[i]) + c.mass[i] * g * c.rate[i] : S(0);
                   benchmark::ClobberMemory();
                 }});
    v.push_back({"library", [&c, shared = jkr](std::size_t t) {
                   const S* d = c.overlap[t & 1u];
                   const auto law = shared;  // a local copy, as a host's loop would hold it
                   for (std::size_t i = 0; i < c.n; ++i) c.force[i] = law.force(d[i], c.rate[i], c.mass[i]);
                   benchmark::ClobberMemory();
                 }});
    v.push_back({"batch", [&c, law = jkr](std::size_t t) {
                   cohesive::batch_force(law, c.n, c.overlap[t & 1u], c.rate, c.mass, c.force);
                   benchmark::ClobberMemory();
                 }});
  } else if (id == law_id::hertz) {
    v.push_back({"hand", [&c, k = hertz.stiffness(), nc = hertz.adhesion(), g = hertz.damping()](std::size_t t) {
                   const S* d = c.overlap[t & 1u];
                   for (std::size_t i = 0; i < c.n; ++i) {
                     const S s = std::sqrt(d[i] > S(0) ? d[i] : S(0));
                     c.force[i] = d[i] > S(0) ? k * d[i] * s - nc + c.mass[i] * g * s * c.rate[i] : S(0);
                   }
                   benchmark::ClobberMemory();
                 }});
    v.push_back({"library", [&c, shared = hertz](std::size_t t) {
                   const S* d = c.overlap[t & 1u];
                   const auto law = shared;  // a local copy, as a host's loop would hold it
                   for (std::size_t i = 0; i < c.n; ++i) c.force[i] = law.force(d[i], c.rate[i], c.mass[i]);
                   benchmark::ClobberMemory();
                 }});
    v.push_back({"batch", [&c, law = hertz](std::size_t t) {
                   cohesive::batch_force(law, c.n, c.overlap[t & 1u], c.rate, c.mass, c.force);
                   benchmark::ClobberMemory();
                 }});
  } else {
    // hand-written: the law's formula (the line chosen on the forces), branching as a host
    // would write it
    v.push_back({"hand", [&c, k = hy.loading_stiffness(), kp = hy.unloading_stiffness(), nc = hy.adhesion(),
                          g = hy.damping()](std::size_t t) {
                   const S* d = c.overlap[t & 1u];
                   const S slope = (kp - k) / kp, shift = nc / kp;
                   for (std::size_t i = 0; i < c.n; ++i) {
                     if (!(d[i] > S(0))) {
                       c.d0_hand[i] = S(0);
                       c.force[i] = S(0);
                       continue;
                     }
                     const S load = k * d[i], unload = kp * (d[i] - c.d0_hand[i]), adh = load - nc;
                     S el = unload;
                     if (unload >= load) {
                       c.d0_hand[i] = slope * d[i];
                       el = load;
                     } else if (unload <= adh) {
                       c.d0_hand[i] = slope * d[i] + shift;
                       el = adh;
                     }
                     c.force[i] = el + c.mass[i] * g * c.rate[i];
                   }
                   benchmark::ClobberMemory();
                 }});
    // hand-written, branch-free: δ_0 clamped instead of the line chosen (the same in exact
    // arithmetic, not at rounding ties): what min/max cost without a choice of line
    v.push_back({"hand_clamp", [&c, k = hy.loading_stiffness(), kp = hy.unloading_stiffness(), nc = hy.adhesion(),
                                g = hy.damping()](std::size_t t) {
                   const S* d = c.overlap[t & 1u];
                   const S slope = S(1) - k / kp, shift = nc / kp;
                   for (std::size_t i = 0; i < c.n; ++i) {
                     if (!(d[i] > S(0))) {
                       c.d0_clamp[i] = S(0);
                       c.force[i] = S(0);
                       continue;
                     }
                     const S load = k * d[i], unload = kp * (d[i] - c.d0_clamp[i]);
                     c.d0_clamp[i] = std::min(std::max(c.d0_clamp[i], slope * d[i]), slope * d[i] + shift);
                     c.force[i] = std::min(std::max(unload, load - nc), load) + c.mass[i] * g * c.rate[i];
                   }
                   benchmark::ClobberMemory();
                 }});
    v.push_back({"library", [&c, shared = hy](std::size_t t) {
                   using H = typename cohesive::dmt_hooke_hysteretic<S>::history_type;
                   const S* d = c.overlap[t & 1u];
                   const auto law = shared;  // a local copy, as a host's loop would hold it
                   H* h = reinterpret_cast<H*>(c.d0_library);
                   for (std::size_t i = 0; i < c.n; ++i) c.force[i] = law.force(d[i], c.rate[i], c.mass[i], h[i]);
                   benchmark::ClobberMemory();
                 }});
    v.push_back({"batch", [&c, law = hy](std::size_t t) {
                   cohesive::batch_force(law, c.n, c.overlap[t & 1u], c.rate, c.mass, c.d0_batch, c.force);
                   benchmark::ClobberMemory();
                 }});
  }
  // runtime dispatch: normal and damping sub-models through virtual calls
  auto gm = std::make_shared<lammps_like::GranularModel<S>>();
  std::shared_ptr<lammps_like::GranSubModNormal<S>> normal;
  std::shared_ptr<lammps_like::GranSubModDamping<S>> damping;
  if (runtime_choice == 1) {
    if (id == law_id::jkr) {
      normal = std::make_shared<lammps_like::NormalJKRHooke<S>>(jkr.stiffness(), jkr.adhesion());
      damping = std::make_shared<lammps_like::DampingViscous<S>>(jkr.damping());
    } else if (id == law_id::hertz) {
      normal = std::make_shared<lammps_like::NormalDMTHertz<S>>(hertz.stiffness(), hertz.adhesion());
      damping = std::make_shared<lammps_like::DampingHertz<S>>(hertz.damping());
    } else {
      normal = std::make_shared<lammps_like::NormalHysteretic<S>>(
          hy.loading_stiffness(), hy.unloading_stiffness(), hy.adhesion());
      damping = std::make_shared<lammps_like::DampingViscous<S>>(hy.damping());
    }
  }
  normal->gm = gm.get();
  damping->gm = gm.get();
  gm->normal_model = normal.get();
  gm->damping_model = damping.get();
  v.push_back({"virtual", [&c, gm](std::size_t t) {
                 lammps_like::GranularModel<S>& m = *gm;
                 const S* d = c.overlap[t & 1u];
                 for (std::size_t i = 0; i < c.n; ++i) {
                   m.delta = d[i];
                   m.history = c.d0_virtual + i;
                   if (!m.check_contact()) {
                     c.d0_virtual[i] = S(0);
                     c.force[i] = S(0);
                     continue;
                   }
                   m.ddot = c.rate[i];
                   m.meff = c.mass[i];
                   const S fne = m.normal_model->calculate_forces();
                   c.force[i] = fne + m.damping_model->calculate_forces();
                 }
                 benchmark::ClobberMemory();
               }});
  run_group(state, n, v, bytes, flops, [&c]() { return std::vector<double>(c.force, c.force + c.n); });
}

// =============================================================================================
// Compositions of the Hookean-JKR law: normal; + tangential; + rolling (+ twisting in 3D)
// =============================================================================================
enum class parts { normal, tangential, all };
const char* parts_name(parts p) {
  return p == parts::normal ? "normal" : p == parts::tangential ? "normal+tangential"
                                                                : "normal+tangential+rolling+twisting";
}

template <class S, int Dim>
struct contact_data {
  static constexpr int A = Dim == 3 ? 3 : 1;
  std::size_t n;
  arena<S> mem;
  S *normal[Dim], *overlap[2], *rate, *vt[2][Dim], *w[A], *arm_i, *arm_j, *reff, *mass;
  S *force[Dim], *torque_i[A], *torque_j[A], *normal_force;
  S* spring[Dim];  // SoA history for the batch
  contact_data(std::size_t n_, double extent, double rate_extent, double slide, double spin,
               std::uint64_t seed)
      : n(n_) {
    for (int k = 0; k < Dim; ++k) normal[k] = mem.make(n);
    overlap[0] = mem.make(n);
    overlap[1] = mem.make(n);
    rate = mem.make(n);
    for (int t = 0; t < 2; ++t)
      for (int k = 0; k < Dim; ++k) vt[t][k] = mem.make(n);
    for (int k = 0; k < A; ++k) w[k] = mem.make(n);
    arm_i = mem.make(n);
    arm_j = mem.make(n);
    reff = mem.make(n);
    mass = mem.make(n);
    for (int k = 0; k < Dim; ++k) force[k] = mem.make(n);
    for (int k = 0; k < A; ++k) {
      torque_i[k] = mem.make(n);
      torque_j[k] = mem.make(n);
    }
    normal_force = mem.make(n);
    for (int k = 0; k < Dim; ++k) spring[k] = mem.make(n);
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::normal_distribution<double> gauss(0.0, 1.0);
    for (std::size_t i = 0; i < n; ++i) {
      double nv[3] = {gauss(rng), gauss(rng), Dim == 3 ? gauss(rng) : 0.0};
      const double len = std::sqrt(nv[0] * nv[0] + nv[1] * nv[1] + nv[2] * nv[2]) + 1e-300;
      for (int k = 0; k < Dim; ++k) normal[k][i] = static_cast<S>(nv[k] / len);
      for (int t = 0; t < 2; ++t) {
        overlap[t][i] = static_cast<S>(extent * std::max(u(rng), 1e-6));
        double v[3] = {gauss(rng), gauss(rng), Dim == 3 ? gauss(rng) : 0.0};
        double vn = 0;
        for (int k = 0; k < Dim; ++k) vn += v[k] * nv[k] / len;
        const double speed = slide * u(rng);
        for (int k = 0; k < Dim; ++k) vt[t][k][i] = static_cast<S>(speed * (v[k] - vn * nv[k] / len) / 3.0);
      }
      rate[i] = static_cast<S>(rate_extent * (2 * u(rng) - 1));
      for (int k = 0; k < A; ++k) w[k][i] = static_cast<S>(spin * (2 * u(rng) - 1));
      arm_i[i] = static_cast<S>(0.5 - 0.5 * extent);
      arm_j[i] = static_cast<S>(0.5 - 0.5 * extent);
      reff[i] = S(0.25);
      mass[i] = static_cast<S>(0.25 + 0.25 * u(rng));
    }
  }
  /// The geometry of contact i at time step t, as a host with SoA arrays gathers it.
  cohesive::contact_geometry<S, Dim> geometry(std::size_t i, std::size_t t) const noexcept {
    cohesive::contact_geometry<S, Dim> g;
    for (int k = 0; k < Dim; ++k) {
      g.normal[k] = normal[k][i];
      g.tangential_velocity[k] = vt[t & 1u][k][i];
    }
    g.overlap = overlap[t & 1u][i];
    g.overlap_rate = rate[i];
    if constexpr (Dim == 3) {
      for (int k = 0; k < 3; ++k) g.relative_rotation[k] = w[k][i];
    } else {
      g.relative_rotation = w[0][i];
    }
    g.arm_i = arm_i[i];
    g.arm_j = arm_j[i];
    g.effective_radius = reff[i];
    g.effective_mass = mass[i];
    return g;
  }
  template <bool Torques>
  void store(std::size_t i, const cohesive::contact_result<S, Dim>& r) noexcept {
    for (int k = 0; k < Dim; ++k) force[k][i] = r.force[k];
    if constexpr (Torques) {
      if constexpr (Dim == 3) {
        for (int k = 0; k < 3; ++k) {
          torque_i[k][i] = r.torque_i[k];
          torque_j[k][i] = r.torque_j[k];
        }
      } else {
        torque_i[0][i] = r.torque_i;
        torque_j[0][i] = r.torque_j;
      }
    }
    normal_force[i] = r.normal_force;
  }
};

/// The parameters of the composed parts: k_t = (2/7) k_n, γ_t = γ_n, μ = 0.5 (docs/contact.md);
/// rolling k_r = k_t, γ_r = 0.1, μ_r = 0.1; twisting k_tw = 0.01 k_t, γ_tw = 1e-3, μ_tw = 0.01.
template <class S, int Dim>
struct composition_parameters {
  cohesive::jkr_hooke<S> law = make_jkr<S>();
  S kt = S(2) / S(7) * law.stiffness(), gt = law.damping(), mu = S(0.5);
  S kr = kt, gr = S(0.1), mur = S(0.1);
  S ktw = S(0.01) * kt, gtw = S(1e-3), mutw = S(0.01);
  S dt = S(1e-4);
};

template <class S, int Dim>
struct hand_contact_history {
  S spring[Dim];
  S rolling[Dim];
  S twist;
};

template <class S, int Dim, parts P>
void bench_contact(benchmark::State& state, std::size_t footprint) {
  constexpr int A = Dim == 3 ? 3 : 1;
  constexpr bool tangential = P != parts::normal;
  constexpr bool rolling = P == parts::all;
  constexpr bool twisting = P == parts::all && Dim == 3;
  const composition_parameters<S, Dim> q;
  // bytes per contact of one pass: geometry read (n, δ, δ̇, m_eff; + v_t, a_i, a_j; + ω, R_eff),
  // results written (force, N; + torques), histories read and written
  double scalars = Dim + 3 + Dim + 1;
  if (tangential) scalars += Dim + 2 + 2 * A + 2 * Dim;
  if (rolling) scalars += A + 1 + 2 * Dim;
  if (twisting) scalars += 2;
  const double bytes = static_cast<double>(sizeof(S)) * scalars;
  // flops per contact (sqrt, division as one): normal 9; slider 14 Dim + 12; torques 4 Dim;
  // rolling its velocity (3 Dim) and torques; twisting 12
  double flops = 9 + Dim;
  if (tangential) flops += 14 * Dim + 12 + 4 * Dim;
  if (rolling) flops += 14 * Dim + 12 + 3 * Dim + 4 * Dim;
  if (twisting) flops += 12 + 6;
  const std::size_t n = std::max<std::size_t>(64, static_cast<std::size_t>(static_cast<double>(footprint) / bytes));
  const double extent = 2 * double(q.law.equilibrium_overlap());
  const double rate_extent = extent / 2 * make_jkr<double>().linearised_frequency(1.0);
  // Speeds up to 2 μ N_c / (m γ_t): the dashpot alone then exceeds the limit for a part of the
  // contacts (slip), the others stick and load their springs.
  const double slide = 2.0 * 0.5 * 2.0 * double(q.law.adhesion()) / (0.25 * double(q.gt));
  contact_data<S, Dim> c(n, extent, rate_extent, slide, slide, 0xc0ffee00u + Dim);

  using T = std::conditional_t<tangential, cohesive::cundall_strack<S, Dim>, cohesive::none>;
  using R = std::conditional_t<rolling, cohesive::rolling_sds<S, Dim>, cohesive::none>;
  using W = std::conditional_t<twisting, cohesive::twisting_sds<S>, cohesive::none>;
  using contact_type = cohesive::contact<cohesive::jkr_hooke<S>, T, R, W>;
  auto make_contact = [&q]() {
    if constexpr (P == parts::normal) {
      return contact_type(q.law);
    } else if constexpr (!rolling) {
      return contact_type(q.law, T(q.kt, q.gt, q.mu));
    } else if constexpr (!twisting) {
      return contact_type(q.law, T(q.kt, q.gt, q.mu), R(q.kr, q.gr, q.mur));
    } else {
      return contact_type(q.law, T(q.kt, q.gt, q.mu), R(q.kr, q.gr, q.mur), W(q.ktw, q.gtw, q.mutw));
    }
  };
  using H = typename contact_type::history_type;
  auto library_history = std::make_shared<std::vector<H>>(n);
  auto hand_history = std::make_shared<std::vector<hand_contact_history<S, Dim>>>(n);
  auto virtual_history = std::make_shared<std::vector<S>>(n * (2 * Dim + 1), S(0));
  std::vector<variant> v;

  // hand-written: the same formulas on plain scalars
  v.push_back({"hand", [&c, q, hand_history](std::size_t t) {
                 const S k = q.law.stiffness(), root = std::sqrt(S(4) * q.law.adhesion() * k);
                 const S g = q.law.damping(), nc = q.law.adhesion();
                 hand_contact_history<S, Dim>* hh = hand_history->data();
                 const std::size_t s = t & 1u;
                 for (std::size_t i = 0; i < c.n; ++i) {
                   const S d = c.overlap[s][i];
                   S nv[Dim], f[Dim];
                   for (int j = 0; j < Dim; ++j) nv[j] = c.normal[j][i];
                   if (!(d > S(0))) {
                     hh[i] = hand_contact_history<S, Dim>{};
                     for (int j = 0; j < Dim; ++j) c.force[j][i] = S(0);
                     c.normal_force[i] = S(0);
                     continue;
                   }
                   const S sq = std::sqrt(d);
                   const S el = sq * (k * sq - root);
                   const S total = el + c.mass[i] * g * c.rate[i];
                   for (int j = 0; j < Dim; ++j) f[j] = total * nv[j];
                   c.normal_force[i] = total;
                   if constexpr (tangential) {
                     const S fmax = std::fabs(el + S(2) * nc);
                     S vt[Dim], ft[Dim];
                     for (int j = 0; j < Dim; ++j) vt[j] = c.vt[s][j][i];
                     lammps_like::slider<Dim>(nv, vt, q.kt, c.mass[i] * q.gt, q.mu * fmax, q.dt,
                                         hh[i].spring, ft);
                     for (int j = 0; j < Dim; ++j) f[j] += ft[j];
                     S ti[contact_data<S, Dim>::A] = {}, tj[contact_data<S, Dim>::A] = {};
                     if constexpr (Dim == 3) {
                       const S x[3] = {nv[1] * ft[2] - nv[2] * ft[1], nv[2] * ft[0] - nv[0] * ft[2],
                                       nv[0] * ft[1] - nv[1] * ft[0]};
                       for (int j = 0; j < 3; ++j) {
                         ti[j] = -c.arm_i[i] * x[j];
                         tj[j] = -c.arm_j[i] * x[j];
                       }
                     } else {
                       const S x = nv[0] * ft[1] - nv[1] * ft[0];
                       ti[0] = -c.arm_i[i] * x;
                       tj[0] = -c.arm_j[i] * x;
                     }
                     if constexpr (rolling) {
                       S vr[Dim], fr[Dim];
                       const S re = c.reff[i];
                       if constexpr (Dim == 3) {
                         vr[0] = re * (c.w[1][i] * nv[2] - c.w[2][i] * nv[1]);
                         vr[1] = re * (c.w[2][i] * nv[0] - c.w[0][i] * nv[2]);
                         vr[2] = re * (c.w[0][i] * nv[1] - c.w[1][i] * nv[0]);
                       } else {
                         vr[0] = -re * c.w[0][i] * nv[1];
                         vr[1] = re * c.w[0][i] * nv[0];
                       }
                       lammps_like::slider<Dim>(nv, vr, q.kr, q.gr, q.mur * fmax, q.dt,
                                           hh[i].rolling, fr);
                       if constexpr (Dim == 3) {
                         const S x[3] = {nv[1] * fr[2] - nv[2] * fr[1], nv[2] * fr[0] - nv[0] * fr[2],
                                         nv[0] * fr[1] - nv[1] * fr[0]};
                         for (int j = 0; j < 3; ++j) {
                           ti[j] += re * x[j];
                           tj[j] -= re * x[j];
                         }
                       } else {
                         const S x = re * (nv[0] * fr[1] - nv[1] * fr[0]);
                         ti[0] += x;
                         tj[0] -= x;
                       }
                     }
                     if constexpr (twisting) {
                       const S wn = c.w[0][i] * nv[0] + c.w[1][i] * nv[1] + c.w[2][i] * nv[2];
                       S& angle = hh[i].twist;
                       angle += wn * q.dt;
                       S m = -q.ktw * angle - q.gtw * wn;
                       const S lim = q.mutw * fmax;
                       if (std::fabs(m) > lim) {
                         m = m > S(0) ? lim : -lim;
                         const S spring = q.ktw * std::fabs(angle);
                         if (spring > lim) angle *= lim / spring;
                       }
                       for (int j = 0; j < 3; ++j) {
                         ti[j] += m * nv[j];
                         tj[j] -= m * nv[j];
                       }
                     }
                     for (int j = 0; j < A; ++j) {
                       c.torque_i[j][i] = ti[j];
                       c.torque_j[j][i] = tj[j];
                     }
                   }
                   for (int j = 0; j < Dim; ++j) c.force[j][i] = f[j];
                 }
                 benchmark::ClobberMemory();
               }});
  // the library's scalar kernel in a loop
  v.push_back({"library", [&c, ct = make_contact(), dt = q.dt, library_history](std::size_t t) {
                 H* h = library_history->data();
                 for (std::size_t i = 0; i < c.n; ++i)
                   c.template store<tangential>(i, ct.evaluate(c.geometry(i, t), dt, h[i]));
                 benchmark::ClobberMemory();
               }});
  if constexpr (P == parts::normal) {
    // the bare law: what contact<law, none, none, none> must not exceed
    v.push_back({"bare", [&c, law = q.law](std::size_t t) {
                   const std::size_t s = t & 1u;
                   for (std::size_t i = 0; i < c.n; ++i) {
                     const S total = law.force(c.overlap[s][i], c.rate[i], c.mass[i]);
                     for (int j = 0; j < Dim; ++j) c.force[j][i] = total * c.normal[j][i];
                     c.normal_force[i] = total;
                   }
                   benchmark::ClobberMemory();
                 }});
  }
  if constexpr (P == parts::tangential) {
    v.push_back({"batch", [&c, ct = make_contact(), dt = q.dt](std::size_t t) {
                   const std::size_t s = t & 1u;
                   cohesive::batch_geometry<S, Dim> g{};
                   for (int k = 0; k < Dim; ++k) {
                     g.normal[k] = c.normal[k];
                     g.tangential_velocity[k] = c.vt[s][k];
                   }
                   g.overlap = c.overlap[s];
                   g.overlap_rate = c.rate;
                   g.arm_i = c.arm_i;
                   g.arm_j = c.arm_j;
                   g.effective_mass = c.mass;
                   cohesive::batch_contact_history<S, Dim> h{};
                   h.normal_history = nullptr;
                   for (int k = 0; k < Dim; ++k) h.spring[k] = c.spring[k];
                   cohesive::batch_contact_result<S, Dim> r{};
                   for (int k = 0; k < Dim; ++k) r.force[k] = c.force[k];
                   for (int k = 0; k < A; ++k) {
                     r.torque_i[k] = c.torque_i[k];
                     r.torque_j[k] = c.torque_j[k];
                   }
                   r.normal_force = c.normal_force;
                   cohesive::batch_evaluate(ct, c.n, g, dt, h, r);
                   benchmark::ClobberMemory();
                 }});
  }
  // runtime dispatch, LAMMPS-shaped
  auto gm = std::make_shared<lammps_like::GranularModel<S>>();
  auto models = std::make_shared<std::vector<std::shared_ptr<lammps_like::GranSubMod<S>>>>();
  if (runtime_choice == 1) {
    auto nm = std::make_shared<lammps_like::NormalJKRHooke<S>>(q.law.stiffness(), q.law.adhesion());
    auto dm = std::make_shared<lammps_like::DampingViscous<S>>(q.law.damping());
    gm->normal_model = nm.get();
    gm->damping_model = dm.get();
    models->push_back(nm);
    models->push_back(dm);
    if (tangential) {
      auto tm = std::make_shared<lammps_like::TangentialLinearHistory<S>>(q.kt, q.gt, q.mu, 0);
      gm->tangential_model = tm.get();
      models->push_back(tm);
    }
    if (rolling) {
      auto rm = std::make_shared<lammps_like::RollingSDS<S>>(q.kr, q.gr, q.mur, Dim);
      gm->rolling_model = rm.get();
      models->push_back(rm);
    }
    if (twisting) {
      auto wm = std::make_shared<lammps_like::TwistingSDS<S>>(q.ktw, q.gtw, q.mutw, 2 * Dim);
      gm->twisting_model = wm.get();
      models->push_back(wm);
    }
  }
  for (auto& m : *models) m->gm = gm.get();
  gm->dim = Dim;
  gm->dt = q.dt;
  gm->adhesion = q.law.adhesion();
  v.push_back({"virtual", [&c, gm, models, virtual_history](std::size_t t) {
                 lammps_like::GranularModel<S>& m = *gm;
                 const std::size_t s = t & 1u;
                 constexpr std::size_t stride = 2 * Dim + 1;
                 for (std::size_t i = 0; i < c.n; ++i) {
                   m.delta = c.overlap[s][i];
                   m.history = virtual_history->data() + stride * i;
                   if (!m.check_contact()) {
                     std::fill(m.history, m.history + stride, S(0));
                     for (int j = 0; j < Dim; ++j) c.force[j][i] = S(0);
                     c.normal_force[i] = S(0);
                     continue;
                   }
                   for (int j = 0; j < Dim; ++j) {
                     m.nx[j] = c.normal[j][i];
                     m.vt[j] = c.vt[s][j][i];
                   }
                   for (int j = 0; j < A; ++j) m.wr[j] = c.w[j][i];
                   m.ddot = c.rate[i];
                   m.meff = c.mass[i];
                   m.arm_i = c.arm_i[i];
                   m.arm_j = c.arm_j[i];
                   m.Reff = c.reff[i];
                   m.calculate_forces();
                   for (int j = 0; j < Dim; ++j) c.force[j][i] = m.forces[j];
                   if (tangential)
                     for (int j = 0; j < A; ++j) {
                       c.torque_i[j][i] = m.torquesi[j];
                       c.torque_j[j][i] = m.torquesj[j];
                     }
                   c.normal_force[i] = m.Fntot;
                 }
                 benchmark::ClobberMemory();
               }});
  run_group(state, n, v, bytes, flops, [&c]() {
    std::vector<double> out;
    for (int k = 0; k < Dim; ++k) out.insert(out.end(), c.force[k], c.force[k] + c.n);
    out.insert(out.end(), c.normal_force, c.normal_force + c.n);
    if (tangential)
      for (int k = 0; k < A; ++k) {
        out.insert(out.end(), c.torque_i[k], c.torque_i[k] + c.n);
        out.insert(out.end(), c.torque_j[k], c.torque_j[k] + c.n);
      }
    return out;
  });
}

// =============================================================================================
// Ceilings
// =============================================================================================
/// Stream copy of `footprint` bytes (half read, half written): bytes_per_second.
void ceiling_copy(benchmark::State& state, std::size_t footprint) {
  const std::size_t n = footprint / 2 / sizeof(double);
  arena<double> mem;
  double* a = mem.make(n);
  double* b = mem.make(n);
  for (std::size_t i = 0; i < n; ++i) b[i] = static_cast<double>(i);
  const std::size_t passes = std::max<std::size_t>(1, (std::size_t(1) << 20) / n);
  double seconds = 0;
  for (auto _ : state) {
    const double start = thread_seconds();
    for (std::size_t p = 0; p < passes; ++p) {
      std::copy(b, b + n, a);
      benchmark::DoNotOptimize(a);
      benchmark::ClobberMemory();
    }
    seconds += thread_seconds() - start;
  }
  const double bytes = 2.0 * static_cast<double>(n * sizeof(double)) *
                       static_cast<double>(passes) * static_cast<double>(state.iterations());
  state.counters["bytes_per_second"] = bytes / seconds;
  state.counters["footprint"] = static_cast<double>(footprint);
}

/// Independent packet FMAs (Eigen's pmadd: vfmadd with -march=native, mul + add without FMA):
/// flops_per_second of the build's widest packets.
template <class S>
void ceiling_fma(benchmark::State& state) {
  using namespace Eigen::internal;
  using info = cohesive::detail::packet_info<S>;
  using P = typename info::packet;
  constexpr int chains = 12;  // > latency × throughput of the FMA units
  P acc[chains];
  for (int k = 0; k < chains; ++k) acc[k] = pset1<P>(S(1) + S(k) * S(1e-3));
  const P x = pset1<P>(S(0.999999)), y = pset1<P>(S(1e-7));
  const std::size_t steps = std::size_t(1) << 16;
  double seconds = 0;
  for (auto _ : state) {
    const double start = thread_seconds();
    for (std::size_t s = 0; s < steps; ++s)
      for (int k = 0; k < chains; ++k) acc[k] = pmadd(acc[k], x, y);
    for (int k = 0; k < chains; ++k) benchmark::DoNotOptimize(acc[k]);
    seconds += thread_seconds() - start;
  }
  const double flops = 2.0 * static_cast<double>(info::width) * chains *
                       static_cast<double>(steps) * static_cast<double>(state.iterations());
  state.counters["flops_per_second"] = flops / seconds;
  state.counters["width"] = static_cast<double>(info::width);
}

template <class S>
void register_scalar() {
  const std::string s = scalar_name<S>();
  for (const level& l : levels) {
    const std::size_t fp = l.bytes;
    for (law_id id : {law_id::jkr, law_id::hertz, law_id::hyst, law_id::hyst_persistent})
      benchmark::RegisterBenchmark(
          ("law/" + std::string(law_name(id)) + "/" + s + "/" + l.name).c_str(),
          [id, fp](benchmark::State& st) { bench_normal<S>(st, id, fp); })
          ->Iterations(1)
          ->Unit(benchmark::kMillisecond);
    auto reg = [&](const std::string& name, void (*fn)(benchmark::State&, std::size_t)) {
      benchmark::RegisterBenchmark(("contact/" + name + "/" + s + "/" + l.name).c_str(),
                                   [fn, fp](benchmark::State& st) { fn(st, fp); })
          ->Iterations(1)
          ->Unit(benchmark::kMillisecond);
    };
    reg(std::string(parts_name(parts::normal)) + "/3D", &bench_contact<S, 3, parts::normal>);
    reg(std::string(parts_name(parts::normal)) + "/2D", &bench_contact<S, 2, parts::normal>);
    reg(std::string(parts_name(parts::tangential)) + "/3D", &bench_contact<S, 3, parts::tangential>);
    reg(std::string(parts_name(parts::tangential)) + "/2D", &bench_contact<S, 2, parts::tangential>);
    reg(std::string(parts_name(parts::all)) + "/3D", &bench_contact<S, 3, parts::all>);
    reg("normal+tangential+rolling/2D", &bench_contact<S, 2, parts::all>);
  }
  benchmark::RegisterBenchmark(("ceiling/fma/" + s).c_str(), &ceiling_fma<S>)
      ->Unit(benchmark::kMillisecond);
}

}  // namespace

int main(int argc, char** argv) {
  // `--quick`: a smoke run (tiny blocks), removed before Google Benchmark reads the arguments.
  int kept = 1;
  for (int i = 1; i < argc; ++i) {
    if (std::string(argv[i]) == "--quick") {
      block_log2 = 10;
      total_log2 = 12;
    } else {
      argv[kept++] = argv[i];
    }
  }
  argc = kept;
  for (const level& l : levels)
    benchmark::RegisterBenchmark((std::string("ceiling/copy/") + l.name).c_str(),
                                 [fp = l.bytes](benchmark::State& st) { ceiling_copy(st, fp); })
        ->Unit(benchmark::kMillisecond);
  register_scalar<double>();
  register_scalar<float>();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::AddCustomContext("cohesive", COHESIVE_VERSION_STRING);
#if defined(__clang__)
  benchmark::AddCustomContext("compiler", std::string("Clang ") + __clang_version__);
#elif defined(__GNUC__)
  benchmark::AddCustomContext("compiler", std::string("GCC ") + __VERSION__);
#endif
#if defined(EIGEN_VECTORIZE_AVX512)
  benchmark::AddCustomContext("packets", "AVX-512");
#elif defined(EIGEN_VECTORIZE_AVX)
  benchmark::AddCustomContext("packets", "AVX/AVX2");
#elif defined(EIGEN_VECTORIZE_SSE2)
  benchmark::AddCustomContext("packets", "SSE2");
#else
  benchmark::AddCustomContext("packets", "none");
#endif
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
