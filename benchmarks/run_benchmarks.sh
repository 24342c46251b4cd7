#!/bin/sh
# Builds bench_laws in three configurations and runs each with repetitions, then prints the
# Markdown tables of docs/performance.md.
#
#   benchmarks/run_benchmarks.sh [build_root]      (default: ./build-bench)
#
# Environment: REPS (repetitions, default 10), MIN_TIME (seconds per repetition, default 0.3),
# CONFIGS (default "default native native-no-math-errno").
# Configurations:
#   default               Release (-O3 -DNDEBUG), no target flags: baseline x86-64 (SSE2)
#   native                Release + COHESIVE_NATIVE=ON (-march=native)
#   native-no-math-errno  as native, plus -fno-math-errno (lets std::sqrt vectorise)
# Library and hand-written kernels run in the same binary, in the same run, interleaved in
# random order (--benchmark_enable_random_interleaving), so their ratio is measured under the
# same machine load. Quote medians and ratios, not single absolute times.
set -eu
src=$(cd "$(dirname "$0")/.." && pwd)
root=${1:-$PWD/build-bench}
reps=${REPS:-10}
min_time=${MIN_TIME:-0.3}
configs=${CONFIGS:-"default native native-no-math-errno"}
mkdir -p "$root"
results=""
for config in $configs; do
  case $config in
    default) extra="" ;;
    native) extra="-DCOHESIVE_NATIVE=ON" ;;
    native-no-math-errno) extra="-DCOHESIVE_NATIVE=ON -DCMAKE_CXX_FLAGS=-fno-math-errno" ;;
    *) echo "unknown configuration $config" >&2; exit 2 ;;
  esac
  # shellcheck disable=SC2086
  cmake -S "$src" -B "$root/$config" -DCMAKE_BUILD_TYPE=Release -DCOHESIVE_BUILD_TESTS=OFF \
    -DCOHESIVE_BUILD_EXAMPLES=OFF -DCOHESIVE_INSTALL=OFF -DCOHESIVE_WARNINGS_AS_ERRORS=ON \
    -DCMAKE_EXPORT_COMPILE_COMMANDS=ON $extra >/dev/null
  cmake --build "$root/$config" -j2 --target bench_laws
  "$root/$config/benchmarks/bench_laws" \
    --benchmark_repetitions="$reps" --benchmark_report_aggregates_only=true \
    --benchmark_enable_random_interleaving=true --benchmark_min_time="$min_time" \
    --benchmark_out="$root/$config.json" --benchmark_out_format=json
  results="$results $root/$config.json"
done
# shellcheck disable=SC2086
python3 "$src/benchmarks/summarize.py" $results
