#!/bin/sh
# Builds bench_laws and bench_matrix in up to three configurations and runs each with
# repetitions, then prints the Markdown tables of docs/performance.md.
#
#   benchmarks/run_benchmarks.sh [build_root]      (default: ./build-bench)
#
# Environment: BENCHES (default "bench_laws bench_matrix"), REPS (bench_laws repetitions,
# default 10), MIN_TIME (seconds per repetition, default 0.3), MATRIX_REPS (default 5),
# CONFIGS (default "default native native-no-math-errno").
# bench_matrix keeps every repetition in its JSON (summarize.py takes the medians and the
# paired ratios) and writes the plot's data to $build_root/perf_matrix.csv.
# Configurations:
#   default               Release (-O3 -DNDEBUG), no target flags: baseline x86-64 (SSE2)
#   native                Release + COHESIVE_NATIVE=ON (-march=native)
#   avx2                  Release + -march=haswell: AVX2 and FMA, no AVX-512 (Eigen packets of
#                         4 doubles, 8 floats), an "AVX2 machine" on any x86-64 that has them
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
benches=${BENCHES:-"bench_laws bench_matrix"}
matrix_reps=${MATRIX_REPS:-5}
mkdir -p "$root"
results=""
matrix_results=""
for config in $configs; do
  case $config in
    default) extra="" ;;
    native) extra="-DCOHESIVE_NATIVE=ON" ;;
    avx2) extra="-DCMAKE_CXX_FLAGS=-march=haswell" ;;
    native-no-math-errno) extra="-DCOHESIVE_NATIVE=ON -DCMAKE_CXX_FLAGS=-fno-math-errno" ;;
    *) echo "unknown configuration $config" >&2; exit 2 ;;
  esac
  # shellcheck disable=SC2086
  cmake -S "$src" -B "$root/$config" -DCMAKE_BUILD_TYPE=Release -DCOHESIVE_BUILD_TESTS=OFF \
    -DCOHESIVE_BUILD_EXAMPLES=OFF -DCOHESIVE_INSTALL=OFF -DCOHESIVE_WARNINGS_AS_ERRORS=ON \
    -DCMAKE_EXPORT_COMPILE_COMMANDS=ON $extra >/dev/null
  # shellcheck disable=SC2086
  cmake --build "$root/$config" -j2 --target $benches
  case " $benches " in *" bench_laws "*)
    "$root/$config/benchmarks/bench_laws" \
      --benchmark_repetitions="$reps" --benchmark_report_aggregates_only=true \
      --benchmark_enable_random_interleaving=true --benchmark_min_time="$min_time" \
      --benchmark_out="$root/$config.json" --benchmark_out_format=json
    results="$results $root/$config.json" ;;
  esac
  case " $benches " in *" bench_matrix "*)
    "$root/$config/benchmarks/bench_matrix" \
      --benchmark_repetitions="$matrix_reps" --benchmark_enable_random_interleaving=true \
      --benchmark_out="$root/matrix-$config.json" --benchmark_out_format=json >/dev/null
    matrix_results="$matrix_results $root/matrix-$config.json" ;;
  esac
done
# shellcheck disable=SC2086
[ -z "$results" ] || python3 "$src/benchmarks/summarize.py" $results
# shellcheck disable=SC2086
[ -z "$matrix_results" ] ||
  python3 "$src/benchmarks/summarize.py" --csv "$root/perf_matrix.csv" $matrix_results
