// benchmarks/paired_timing.hpp: two variants of a benchmark timed in alternation, so that both
// see the same machine load and their ratio is robust on a shared machine (bench_laws,
// bench_peer_lanes; docs/performance.md).
#pragma once

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstddef>
#include <ctime>

namespace paired_timing {

/// CPU time of the calling thread, in seconds.
inline double thread_seconds() noexcept {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

/// The two variants' total CPU times and the contact evaluations each made.
struct times {
  double first = 0, second = 0, evaluations = 0;
};

/// Runs `first(step)` and `second(step)` (one pass over n contacts each, at time step `step`)
/// alternately within every iteration of `state`, the order swapped from one iteration to the
/// next, each timed on its own with the thread's CPU clock over blocks of >= 2^18 evaluations.
template <class First, class Second>
times alternate(benchmark::State& state, std::size_t n, First&& first, Second&& second) {
  const std::size_t passes = std::max<std::size_t>(1, (std::size_t(1) << 18) / n);
  times t;
  std::size_t step_first = 0, step_second = 0;
  bool first_leads = true;
  const auto run = [&](auto& variant, std::size_t& step, double& total) {
    const double start = thread_seconds();
    for (std::size_t p = 0; p < passes; ++p) variant(step++);
    total += thread_seconds() - start;
  };
  for (auto _ : state) {
    if (first_leads) {
      run(first, step_first, t.first);
      run(second, step_second, t.second);
    } else {
      run(second, step_second, t.second);
      run(first, step_first, t.first);
    }
    first_leads = !first_leads;
  }
  t.evaluations = static_cast<double>(state.iterations()) * static_cast<double>(passes) *
                  static_cast<double>(n);
  return t;
}

}  // namespace paired_timing
