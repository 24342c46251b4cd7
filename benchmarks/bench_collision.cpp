// benchmarks/bench_collision.cpp: the cost of critical_velocity to 1e-8 relative (Google
// Benchmark), for Q in {1, 10, 100} and each law, against the target of under 5 ms for Q <= 100
// on one core (docs/performance.md, "The critical sticking velocity").
//
//   bench_collision --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//
// (repetitions and aggregates are also set per benchmark below, so a bare run reports the median
// of 5). Default options: relative_tolerance 1e-8, integration_tolerance 1e-3 × that = 1e-11,
// stepper automatic, scan [1e-4, 1e4] natural velocities at 3 points per decade. Natural units
// (m = k_n = 1; N_c = 1/4 for the Hookean-JKR law, 1 otherwise; k'_n = 2 k_n); v_c scales, so the
// cost does not depend on the dimensional parameters. The Hertzian-DMT law at Q = 1 sticks at
// every speed (Q < Q* ≈ 1.0202): its time is that of the scan alone. Counters: collisions
// integrated per call, v_c in natural velocities. Single-threaded.
#include <cohesive/collision.hpp>

#include <benchmark/benchmark.h>

#include <cmath>

namespace {

using cohesive::critical_velocity_options;

template <class Law>
void run(benchmark::State& state, const Law& law) {
  critical_velocity_options o;
  o.relative_tolerance = 1e-8;
  cohesive::critical_velocity_result r;
  for (auto _ : state) {
    r = cohesive::critical_velocity(law, 1.0, o);
    benchmark::DoNotOptimize(r.value);
  }
  state.counters["collisions"] = static_cast<double>(r.collisions);
  state.counters["v_c"] = r.value;
}

void BM_critical_velocity_jkr_hooke(benchmark::State& state) {
  const double q = static_cast<double>(state.range(0));
  run(state, cohesive::jkr_hooke<double>::from_quality_factor(1.0, 0.25, q, 1.0));
}

void BM_critical_velocity_dmt_hertz(benchmark::State& state) {
  const double q = static_cast<double>(state.range(0));
  run(state, cohesive::dmt_hertz<double>::from_quality_factor(1.0, 1.0, q, 1.0));
}

void BM_critical_velocity_hysteretic(benchmark::State& state) {
  const double q = static_cast<double>(state.range(0));
  run(state, cohesive::dmt_hooke_hysteretic<double>::from_quality_factor(1.0, 2.0, 1.0, q, 1.0));
}

#define COHESIVE_COLLISION_BENCH(fn)                                                   \
  BENCHMARK(fn)->ArgName("Q")->Arg(1)->Arg(10)->Arg(100)->Unit(benchmark::kMillisecond) \
      ->Repetitions(5)->ReportAggregatesOnly(true)

COHESIVE_COLLISION_BENCH(BM_critical_velocity_jkr_hooke);
COHESIVE_COLLISION_BENCH(BM_critical_velocity_dmt_hertz);
COHESIVE_COLLISION_BENCH(BM_critical_velocity_hysteretic);

}  // namespace

BENCHMARK_MAIN();
