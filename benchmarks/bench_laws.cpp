// benchmarks/bench_laws.cpp: each normal law's kernel against a hand-written function of the
// same formula, in the same binary, in double and float.
//
// Each benchmark evaluates the normal force (damping included) of n contacts stored as
// structure-of-arrays: overlap, overlap rate and effective mass in, force out; the hysteretic
// law also reads and writes one history value per contact. Two overlap arrays alternate from
// one iteration to the next, as if the contacts moved between two time steps, so the
// hysteretic contacts keep changing branch. Overlaps are uniform in (0, 2 δ_eq) (Hysteretic:
// (0, 4 N_c/k_n), which visits all three lines), rates uniform in ±δ_eq ω, effective masses
// uniform in [m/4, m/2]. Parameters: those of examples/laws_table.cpp (d = m = g = 1).
//
// The hand-written functions are what a host code would write without the library: the
// formula in its textbook form, with the contract's "0 out of contact" test, parameters as
// plain locals. Items per second = contacts per second.
//
// Three kinds of benchmark per law, scalar and size (10^6 contacts, and 4096 that stay in
// cache): `library` and `hand` time one kernel each (Google Benchmark's CPU time); `paired`
// runs both alternately inside every iteration and times each with the thread's CPU clock,
// giving the ratio library/hand under the same machine load (counters library_ns,
// reference_ns, ratio). For the hysteretic law `hand_clamp` and `paired_clamp` compare with a
// branch-free form of the same law. See docs/performance.md.
#include <cohesive/dmt_hertz.hpp>
#include <cohesive/dmt_hooke_hysteretic.hpp>
#include <cohesive/jkr_hooke.hpp>

#include <benchmark/benchmark.h>

#include "paired_timing.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace {

constexpr double particle_mass = 1.0;  // m, one particle (d = m = g = 1)

// ---- the laws' parameters (examples/laws_table.cpp) ---------------------------------------
template <class S>
cohesive::jkr_hooke<S> make_jkr() {
  return cohesive::jkr_hooke<S>::from_quality_factor(S(2e5), S(100), S(10), S(particle_mass));
}
template <class S>
cohesive::dmt_hertz<S> make_hertz() {
  return cohesive::dmt_hertz<S>::from_quality_factor(S(1e6), S(100), S(10), S(particle_mass));
}
template <class S>
cohesive::dmt_hooke_hysteretic<S> make_hyst() {
  return cohesive::dmt_hooke_hysteretic<S>::from_quality_factor(S(2e5), S(4e5), S(100), S(0.94),
                                                               S(particle_mass));
}

// ---- kernels: the library, and by hand ------------------------------------------------------
template <class S>
struct jkr_library {
  using history = void;  // stateless
  cohesive::jkr_hooke<S> law = make_jkr<S>();
  S operator()(S d, S v, S m) const noexcept { return law.force(d, v, m); }
};

template <class S>
struct jkr_hand {
  using history = void;  // stateless
  S k = make_jkr<S>().stiffness(), nc = make_jkr<S>().adhesion(), g = make_jkr<S>().damping();
  S operator()(S d, S v, S m) const noexcept {
    if (!(d > S(0))) return S(0);
    return k * d - std::sqrt(S(4) * nc * k * d) + m * g * v;
  }
};

template <class S>
struct hertz_library {
  using history = void;  // stateless
  cohesive::dmt_hertz<S> law = make_hertz<S>();
  S operator()(S d, S v, S m) const noexcept { return law.force(d, v, m); }
};

template <class S>
struct hertz_hand {
  using history = void;  // stateless
  S k = make_hertz<S>().stiffness(), nc = make_hertz<S>().adhesion(),
    g = make_hertz<S>().damping();
  S operator()(S d, S v, S m) const noexcept {
    if (!(d > S(0))) return S(0);
    const S s = std::sqrt(d);
    return k * d * s - nc + m * g * s * v;
  }
};

template <class S>
struct hyst_library {
  using history = typename cohesive::dmt_hooke_hysteretic<S>::history_type;
  cohesive::dmt_hooke_hysteretic<S> law = make_hyst<S>();
  S operator()(S d, S v, S m, history& h) const noexcept { return law.force(d, v, m, h); }
};

template <class S>
struct hyst_hand {
  using history = S;  // δ_0, the zero-force overlap of the present unloading/reloading line
  S k = make_hyst<S>().loading_stiffness(), kp = make_hyst<S>().unloading_stiffness(),
    nc = make_hyst<S>().adhesion(), g = make_hyst<S>().damping();
  S operator()(S d, S v, S m, S& d0) const noexcept {
    if (!(d > S(0))) {
      d0 = S(0);
      return S(0);
    }
    const S load = k * d, adhesive = k * d - nc, unload = kp * (d - d0);
    if (unload >= load)
      d0 = (S(1) - k / kp) * d;
    else if (unload <= adhesive)
      d0 = (S(1) - k / kp) * d + nc / kp;
    return std::min(std::max(unload, adhesive), load) + m * g * v;
  }
};

/// The same law in another algebraic form, for comparison only (not the library's): the
/// branch conditions k'_n (δ − δ_0) ≥ k_n δ and ≤ k_n δ − N_c are δ_0 ≤ (1 − k_n/k'_n) δ and
/// δ_0 ≥ (1 − k_n/k'_n) δ + N_c/k'_n, so the history update is a clamp of δ_0 (min/max, no
/// branch) and the force is then the unloading line through the updated δ_0 (equal to the
/// clipped force up to rounding).
template <class S>
struct hyst_hand_clamp {
  using history = S;
  S k = make_hyst<S>().loading_stiffness(), kp = make_hyst<S>().unloading_stiffness(),
    nc = make_hyst<S>().adhesion(), g = make_hyst<S>().damping();
  S operator()(S d, S v, S m, S& d0) const noexcept {
    if (!(d > S(0))) {
      d0 = S(0);
      return S(0);
    }
    const S lowest = (S(1) - k / kp) * d;  // δ_0 on the loading line
    d0 = std::min(std::max(d0, lowest), lowest + nc / kp);
    return kp * (d - d0) + m * g * v;
  }
};

// ---- contact data ---------------------------------------------------------------------------
/// The arrays of n contacts, in one 64-byte aligned arena: two overlap arrays (two time steps,
/// alternating), rates, effective masses, the forces written, and the per-contact history.
/// A law's library and hand-written benchmarks use the very same memory, and the arrays are
/// staggered by a few cache lines so that no two start at the same address modulo 4 KiB
/// (which would make the core's store-to-load disambiguation stall on false 4K aliasing).
template <class S>
class contacts {
 public:
  static constexpr std::size_t arrays = 7;  // overlap ×2, rate, mass, force, history ×2

  contacts(std::size_t n, double overlap_extent, double rate_extent, std::uint64_t seed)
      : n_(n), stride_(round_up(n * sizeof(S)) + 3 * line), arena_(arrays * stride_ + line) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t t = 0; t < 2; ++t)
        overlap(t)[i] = static_cast<S>(overlap_extent * std::max(unit(rng), 1e-6));
      rate()[i] = static_cast<S>(rate_extent * (2 * unit(rng) - 1));
      mass()[i] = static_cast<S>(particle_mass * (0.25 + 0.25 * unit(rng)));
      force()[i] = S(0);
    }
  }

  std::size_t size() const noexcept { return n_; }
  S* overlap(std::size_t t) noexcept { return slot<S>(t); }
  S* rate() noexcept { return slot<S>(2); }
  S* mass() noexcept { return slot<S>(3); }
  S* force() noexcept { return slot<S>(4); }

  /// History array `which` (0 or 1), value-initialised (fresh contacts) as objects of type H;
  /// nullptr for a stateless kernel (H = void).
  template <class H>
  void* fresh_history(std::size_t which) noexcept {
    if constexpr (std::is_void<H>::value) {
      (void)which;
      return nullptr;
    } else {
      static_assert(sizeof(H) == sizeof(S) && std::is_trivially_copyable<H>::value,
                    "one scalar of history per contact");
      H* h = slot<H>(5 + which);
      std::uninitialized_value_construct_n(h, n_);
      return h;
    }
  }

 private:
  static constexpr std::size_t line = 64;
  static std::size_t round_up(std::size_t b) noexcept { return (b + 4095) / 4096 * 4096; }
  template <class T>
  T* slot(std::size_t k) noexcept {
    unsigned char* base = arena_.data();
    const std::size_t misalign = reinterpret_cast<std::uintptr_t>(base) % line;
    base += misalign ? line - misalign : 0;
    // Array k starts 3k cache lines past a multiple of 4 KiB from the arena's start.
    return reinterpret_cast<T*>(base + k * stride_);
  }

  std::size_t n_, stride_;
  std::vector<unsigned char> arena_;
};

enum class law_id { jkr, hertz, hyst };

/// The shared data of one law, scalar and size (built once, on first use; fixed seed).
template <class S>
contacts<S>& data_for(law_id id, std::size_t n) {
  static std::vector<std::pair<std::pair<law_id, std::size_t>, std::unique_ptr<contacts<S>>>>
      cache;
  for (auto& entry : cache)
    if (entry.first.first == id && entry.first.second == n) return *entry.second;
  double overlap_extent = 0, rate_extent = 0;
  switch (id) {
    case law_id::jkr: {
      const auto law = make_jkr<double>();
      overlap_extent = 2 * law.equilibrium_overlap();
      rate_extent = law.equilibrium_overlap() * law.linearised_frequency(particle_mass);
      break;
    }
    case law_id::hertz: {
      const auto law = make_hertz<double>();
      overlap_extent = 2 * law.equilibrium_overlap();
      rate_extent = law.equilibrium_overlap() * law.linearised_frequency(particle_mass);
      break;
    }
    case law_id::hyst: {
      const auto law = make_hyst<double>();
      overlap_extent = 4 * law.adhesion() / law.loading_stiffness();
      rate_extent = law.equilibrium_overlap() * law.linearised_frequency(particle_mass);
      break;
    }
  }
  cache.emplace_back(std::make_pair(id, n),
                     std::make_unique<contacts<S>>(n, overlap_extent, rate_extent,
                                                   0x5eed0000u + static_cast<std::uint64_t>(id)));
  return *cache.back().second;
}

// ---- the benchmark loops ------------------------------------------------------------------
/// One pass over all contacts at time step `step` (the overlaps alternate between two arrays).
/// The kernel is taken by value: a local copy whose address never escapes, so that the
/// compiler keeps the law's parameters in registers (docs/performance.md, "Aliasing").
template <class Kernel, class S>
void sweep(Kernel kernel, contacts<S>& c, std::size_t step, void* history) {
  const std::size_t n = c.size();
  const S* d = c.overlap(step & 1u);
  const S* v = c.rate();
  const S* m = c.mass();
  S* f = c.force();
  if constexpr (std::is_void<typename Kernel::history>::value) {
    (void)history;
    for (std::size_t i = 0; i < n; ++i) f[i] = kernel(d[i], v[i], m[i]);
  } else {
    auto* h = static_cast<typename Kernel::history*>(history);
    for (std::size_t i = 0; i < n; ++i) f[i] = kernel(d[i], v[i], m[i], h[i]);
  }
  benchmark::DoNotOptimize(f);
  benchmark::ClobberMemory();
}

/// One kernel: Google Benchmark times the passes; items = contacts evaluated.
template <class Kernel, class S>
void single(benchmark::State& state, law_id id) {
  const std::size_t n = static_cast<std::size_t>(state.range(0));
  contacts<S>& c = data_for<S>(id, n);
  void* history = c.template fresh_history<typename Kernel::history>(0);
  const Kernel kernel{};
  std::size_t step = 0;
  for (auto _ : state) sweep(kernel, c, step++, history);
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) *
                          static_cast<std::int64_t>(n));
}

/// Two kernels, alternating within every iteration (paired_timing.hpp): both see the same
/// machine load, so their ratio is robust on a shared machine. Counters: library_ns and
/// reference_ns per contact, ratio = library / reference.
template <class Library, class Reference, class S>
void paired(benchmark::State& state, law_id id) {
  const std::size_t n = static_cast<std::size_t>(state.range(0));
  contacts<S>& c = data_for<S>(id, n);
  void* library_history = c.template fresh_history<typename Library::history>(0);
  void* reference_history = c.template fresh_history<typename Reference::history>(1);
  const Library library{};
  const Reference reference{};
  const paired_timing::times t = paired_timing::alternate(
      state, n, [&](std::size_t step) { sweep(library, c, step, library_history); },
      [&](std::size_t step) { sweep(reference, c, step, reference_history); });
  state.counters["library_ns"] = 1e9 * t.first / t.evaluations;
  state.counters["reference_ns"] = 1e9 * t.second / t.evaluations;
  state.counters["ratio"] = t.first / t.second;
  state.SetItemsProcessed(static_cast<std::int64_t>(2 * t.evaluations));
}

template <class S>
const char* scalar_name();
template <>
const char* scalar_name<double>() { return "double"; }
template <>
const char* scalar_name<float>() { return "float"; }

constexpr std::int64_t contact_counts[] = {1000000, 4096};  // main case; in cache

template <class S>
void register_all() {
  const std::string s = scalar_name<S>();
  struct entry {
    std::string name;
    void (*fn)(benchmark::State&, law_id);
    law_id id;
  };
  const entry entries[] = {
      {"jkr_hooke/" + s + "/library", &single<jkr_library<S>, S>, law_id::jkr},
      {"jkr_hooke/" + s + "/hand", &single<jkr_hand<S>, S>, law_id::jkr},
      {"jkr_hooke/" + s + "/paired", &paired<jkr_library<S>, jkr_hand<S>, S>, law_id::jkr},
      {"dmt_hertz/" + s + "/library", &single<hertz_library<S>, S>, law_id::hertz},
      {"dmt_hertz/" + s + "/hand", &single<hertz_hand<S>, S>, law_id::hertz},
      {"dmt_hertz/" + s + "/paired", &paired<hertz_library<S>, hertz_hand<S>, S>,
       law_id::hertz},
      {"dmt_hooke_hysteretic/" + s + "/library", &single<hyst_library<S>, S>, law_id::hyst},
      {"dmt_hooke_hysteretic/" + s + "/hand", &single<hyst_hand<S>, S>, law_id::hyst},
      {"dmt_hooke_hysteretic/" + s + "/paired", &paired<hyst_library<S>, hyst_hand<S>, S>,
       law_id::hyst},
      {"dmt_hooke_hysteretic/" + s + "/hand_clamp", &single<hyst_hand_clamp<S>, S>,
       law_id::hyst},
      {"dmt_hooke_hysteretic/" + s + "/paired_clamp",
       &paired<hyst_library<S>, hyst_hand_clamp<S>, S>, law_id::hyst},
  };
  for (const entry& e : entries) {
    auto* b = benchmark::RegisterBenchmark(e.name.c_str(), e.fn, e.id);
    for (std::int64_t n : contact_counts) b->Arg(n);
    b->ArgName("contacts")->Unit(benchmark::kMillisecond);  // CPU time: robust to time-sharing
  }
}

}  // namespace

int main(int argc, char** argv) {
  register_all<double>();
  register_all<float>();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::AddCustomContext("cohesive", COHESIVE_VERSION_STRING);
#if defined(__clang__)
  benchmark::AddCustomContext("compiler", std::string("Clang ") + __clang_version__);
#elif defined(__GNUC__)
  benchmark::AddCustomContext("compiler", std::string("GCC ") + __VERSION__);
#endif
  benchmark::AddCustomContext("contacts_layout", "SoA, 64-byte aligned, arrays staggered mod 4 KiB");
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
