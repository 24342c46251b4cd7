// benchmarks/bench_peer_lanes.cpp: the peer codes' laws in SIMD lanes (batch.hpp) against the
// same kernels called contact by contact, in the same binary, float and double.
//
// Cases: the full JKR law, Luding's law, Hooke + reversible and irreversible adhesion, Hertz +
// the sjkr lens cohesion, Hooke + a liquid bridge (Willett; Rabinovich, whose sines run lane by
// lane), each as `batch_force` over n contacts (structure of arrays; a history object per
// contact) against the scalar loop `f[i] = law.force(δ[i], δ̇[i], m[i], h[i])` on the same
// arrays; and a whole Hertz + Mindlin contact (3D) as `batch_evaluate` against the loop of
// `contact::evaluate`. n = 4096 (in cache) and 10⁶ (main memory). Overlaps uniform over each
// law's landmarks (the range and the held region beyond contact included, so that lanes mix
// states), two overlap arrays alternating from pass to pass (two time steps), fixed seeds.
//
// The two variants of a case run alternately inside every iteration, each timed with the
// thread's CPU clock over blocks of ≥ 2^18 contact evaluations: they see the same machine load,
// so their ratio is robust on a shared machine. Counters: scalar_ns and batch_ns per contact,
// speedup = scalar/batch. Run with --benchmark_repetitions and read the medians
// (docs/performance.md, "The peer codes' laws in lanes").
#include <cohesive/adhesive.hpp>
#include <cohesive/batch.hpp>
#include <cohesive/contact.hpp>
#include <cohesive/dmt_hertz.hpp>
#include <cohesive/jkr.hpp>
#include <cohesive/jkr_hooke.hpp>
#include <cohesive/liquid_bridge.hpp>
#include <cohesive/luding.hpp>
#include <cohesive/mindlin.hpp>

#include <benchmark/benchmark.h>

#include "paired_timing.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <random>
#include <string>
#include <type_traits>
#include <vector>

namespace {

/// The arrays of n contacts of a normal law: two overlap arrays (two steps), rates, masses,
/// forces, and a history array per variant.
template <class Law>
struct normal_data {
  using S = typename Law::scalar_type;
  using H = typename Law::history_type;
  std::vector<S> overlap[2], rate, mass, force;
  std::vector<H> history[2];
  normal_data(std::size_t n, double lo, double hi, double scale, double rate_scale,
              std::uint32_t seed)
      : rate(n), mass(n), force(n) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(lo, hi), w(-1, 1), m(0.25, 0.5);
    for (auto& d : overlap) {
      d.resize(n);
      for (auto& x : d) x = static_cast<S>(u(rng) * scale);
    }
    for (std::size_t i = 0; i < n; ++i) {
      rate[i] = static_cast<S>(w(rng) * rate_scale);
      mass[i] = static_cast<S>(m(rng));
    }
    history[0].assign(n, H{});
    history[1].assign(n, H{});
  }
};

template <class Law>
void scalar_pass(const Law& shared, normal_data<Law>& c, std::size_t step) {
  const Law law = shared;  // (a local copy, as the batch drivers take)
  const auto* d = c.overlap[step & 1u].data();
  const auto* v = c.rate.data();
  const auto* m = c.mass.data();
  auto* f = c.force.data();
  auto* h = c.history[0].data();
  const std::size_t n = c.force.size();
  for (std::size_t i = 0; i < n; ++i) f[i] = law.force(d[i], v[i], m[i], h[i]);
  benchmark::DoNotOptimize(f);
  benchmark::ClobberMemory();
}

template <class Law>
void batch_pass(const Law& law, normal_data<Law>& c, std::size_t step) {
  auto* f = c.force.data();
  cohesive::batch_force(law, c.force.size(), c.overlap[step & 1u].data(), c.rate.data(),
                        c.mass.data(), c.history[1].data(), f);
  benchmark::DoNotOptimize(f);
  benchmark::ClobberMemory();
}

/// `scalar` and `batch` alternately (paired_timing.hpp); counters per contact and their ratio.
template <class Scalar, class Batch>
void paired(benchmark::State& state, std::size_t n, Scalar&& scalar, Batch&& batch) {
  const paired_timing::times t = paired_timing::alternate(state, n, scalar, batch);
  state.counters["scalar_ns"] = 1e9 * t.first / t.evaluations;
  state.counters["batch_ns"] = 1e9 * t.second / t.evaluations;
  state.counters["speedup"] = t.first / t.second;
  state.SetItemsProcessed(static_cast<std::int64_t>(2 * t.evaluations));
}

template <class Law>
void normal_case(benchmark::State& state, Law law, double lo, double hi, double scale,
                 double rate_scale) {
  static_assert(cohesive::detail::lane_law<Law>, "the case must run in lanes");
  const std::size_t n = static_cast<std::size_t>(state.range(0));
  normal_data<Law> c(n, lo, hi, scale, rate_scale, 0x5eedu);
  paired(
      state, n, [&](std::size_t step) { scalar_pass(law, c, step); },
      [&](std::size_t step) { batch_pass(law, c, step); });
}

/// A whole 3D contact<dmt_hertz, mindlin>: batch_evaluate against the contact::evaluate loop.
template <class S>
void mindlin_case(benchmark::State& state) {
  using tangential = cohesive::mindlin<S, 3>;
  using C = cohesive::contact<cohesive::dmt_hertz<S>, tangential>;
  static_assert(cohesive::detail::lane_contact<C>, "the case must run in lanes");
  typename tangential::params p{};
  p.shear_modulus = S(4e5);
  p.damping = S(2);
  p.friction = S(0.5);
  const C c(cohesive::dmt_hertz<S>(S(1e6), S(100), S(3)), tangential(p));
  const std::size_t n = static_cast<std::size_t>(state.range(0));
  std::mt19937 rng(0x5eedu);
  std::uniform_real_distribution<double> u(-0.3, 1.0), w(-1, 1);
  std::vector<S> nrm[3], vt[3], d[2], dd(n), arm(n, S(0.5)), me(n), re(n, S(0.25));
  for (auto& x : nrm) x.resize(n);
  for (auto& x : vt) x.resize(n);
  for (auto& x : d) {
    x.resize(n);
    for (auto& y : x) y = static_cast<S>(0.004 * u(rng));
  }
  for (std::size_t i = 0; i < n; ++i) {
    const double a = w(rng), b = w(rng), z = 2 + w(rng), len = std::sqrt(a * a + b * b + z * z);
    nrm[0][i] = static_cast<S>(a / len);
    nrm[1][i] = static_cast<S>(b / len);
    nrm[2][i] = static_cast<S>(z / len);
    for (auto& x : vt) x[i] = static_cast<S>(0.1 * w(rng));
    dd[i] = static_cast<S>(w(rng));
    me[i] = static_cast<S>(0.25 + 0.25 * (w(rng) + 1) / 2);
  }
  std::vector<S> hn(n), hs[3], hr(n, S(0)), out[3], ti[3], tj[3], fn(n);
  for (auto& x : hs) x.assign(n, S(0));
  for (auto& x : out) x.resize(n);
  for (auto& x : ti) x.resize(n);
  for (auto& x : tj) x.resize(n);
  std::vector<typename C::history_type> objects(n);
  const S dt = S(1e-4);
  const auto geometry = [&](std::size_t step) {
    cohesive::batch_geometry<S, 3> g{};
    for (int k = 0; k < 3; ++k) {
      g.normal[k] = nrm[k].data();
      g.tangential_velocity[k] = vt[k].data();
    }
    g.overlap = d[step & 1u].data();
    g.overlap_rate = dd.data();
    g.arm_i = g.arm_j = arm.data();
    g.effective_mass = me.data();
    g.effective_radius = re.data();
    return g;
  };
  const cohesive::batch_contact_result<S, 3> result{{out[0].data(), out[1].data(), out[2].data()},
                                                    {ti[0].data(), ti[1].data(), ti[2].data()},
                                                    {tj[0].data(), tj[1].data(), tj[2].data()},
                                                    fn.data()};
  const auto scalar = [&](std::size_t step) {
    const C local = c;
    const S* ov = d[step & 1u].data();
    for (std::size_t i = 0; i < n; ++i) {
      cohesive::contact_geometry<S, 3> g{};
      g.normal = cohesive::vector_t<S, 3>(nrm[0][i], nrm[1][i], nrm[2][i]);
      g.tangential_velocity = cohesive::vector_t<S, 3>(vt[0][i], vt[1][i], vt[2][i]);
      g.relative_rotation = cohesive::vector_t<S, 3>::Zero();
      g.overlap = ov[i];
      g.overlap_rate = dd[i];
      g.arm_i = g.arm_j = arm[i];
      g.effective_mass = me[i];
      g.effective_radius = re[i];
      const auto r = local.evaluate(g, dt, objects[i]);
      for (int k = 0; k < 3; ++k) out[k][i] = r.force[k];
      fn[i] = r.normal_force;
    }
    benchmark::ClobberMemory();
  };
  const auto batch = [&](std::size_t step) {
    const cohesive::batch_contact_history<S, 3> h{hn.data(),
                                                  {hs[0].data(), hs[1].data(), hs[2].data()},
                                                  hr.data()};
    cohesive::batch_evaluate(c, n, geometry(step), dt, h, result);
    benchmark::ClobberMemory();
  };
  paired(state, n, scalar, batch);
}

template <class S>
const char* scalar_name();
template <>
const char* scalar_name<double>() { return "double"; }
template <>
const char* scalar_name<float>() { return "float"; }

template <class S>
void register_all() {
  using cohesive::add_adhesion;
  const std::string s = scalar_name<S>();
  const cohesive::jkr_hooke<S> hooke(S(2e5), S(0), S(3));
  const cohesive::dmt_hertz<S> hertz(S(1e6), S(0), S(3));
  const auto bridge = [](cohesive::capillary_model model) {
    return cohesive::liquid_bridge<S>({S(1e-4), S(7.2), S(0.3), S(0.5), model});
  };
  const auto reg = [&](const std::string& name, auto fn) {
    auto* b = benchmark::RegisterBenchmark((name + "/" + s).c_str(), fn);
    b->Arg(4096)->Arg(1000000)->ArgName("contacts")->Unit(benchmark::kMicrosecond);
  };
  const cohesive::jkr<S> full(typename cohesive::jkr<S>::params{S(1.5e6), S(0.25), S(42.4), S(3)});
  const double dc = double(full.critical_overlap());
  reg("jkr", [=](benchmark::State& st) { normal_case(st, full, -1.2, 3.0, dc, dc * 100); });
  const cohesive::luding<S> lud(
      typename cohesive::luding<S>::params{S(2e5), S(1e6), S(1e5), S(0.05), S(0.25), S(3)});
  const double ds = double(lud.plastic_limit());
  reg("luding", [=](benchmark::State& st) { normal_case(st, lud, -0.3, 1.5, ds, ds * 100); });
  const auto rev = add_adhesion(hooke, cohesive::reversible_adhesion<S>(S(100), S(1e4)));
  reg("hooke+reversible", [=](benchmark::State& st) { normal_case(st, rev, -2, 2, 0.01, 1); });
  const auto irr = add_adhesion(hooke, cohesive::irreversible_adhesion<S>(S(100), S(1e4)));
  reg("hooke+irreversible", [=](benchmark::State& st) { normal_case(st, irr, -2, 2, 0.01, 1); });
  const auto lens = add_adhesion(hertz, cohesive::sjkr_cohesion<S>({S(3e3), S(0.5), S(0.5)}));
  reg("hertz+sjkr", [=](benchmark::State& st) { normal_case(st, lens, -0.5, 1.5, 0.004, 1); });
  const auto wil = add_adhesion(hooke, bridge(cohesive::capillary_model::willett));
  const double sc = double(wil.adhesion_part().rupture_distance());
  reg("hooke+bridge_willett",
      [=](benchmark::State& st) { normal_case(st, wil, -1.5, 1.0, sc, sc * 100); });
  const auto rab = add_adhesion(hooke, bridge(cohesive::capillary_model::rabinovich));
  reg("hooke+bridge_rabinovich",
      [=](benchmark::State& st) { normal_case(st, rab, -1.5, 1.0, sc, sc * 100); });
  reg("contact_hertz+mindlin", [](benchmark::State& st) { mindlin_case<S>(st); });
}

}  // namespace

int main(int argc, char** argv) {
  register_all<double>();
  register_all<float>();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
