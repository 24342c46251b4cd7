#!/usr/bin/env bash
# Builds the libFuzzer harnesses with clang++ (AddressSanitizer + UndefinedBehaviorSanitizer,
# no recovery, -g -O1) in their own build directory and runs each for N seconds.
#
#   bash fuzz/run_fuzzers.sh [SECONDS] [NAME...]      # default 10 s each, all six harnesses
#
# Environment: CXX (default clang++), BUILD_DIR (default build-fuzz), JOBS (libFuzzer -fork
# workers per harness, default 1: in-process), FUZZ_ARGS (extra libFuzzer options), STRICT=1
# (compile with -DROBUSTNESS_STRICT: the known header limits of docs/robustness.md are not gated).
# The corpus of each harness lives in BUILD_DIR/corpus/NAME, seeded from fuzz/corpus/NAME;
# crash, timeout and leak artifacts go to BUILD_DIR/artifacts/NAME/. Exits non-zero if a harness
# fails to build or finds anything; prints the executions reached per harness.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/.." && pwd)"
seconds="${1:-10}"
shift || true
names=("$@")
[ ${#names[@]} -gt 0 ] || names=(fuzz_normal_laws fuzz_peer_laws fuzz_batch fuzz_pairs fuzz_contact fuzz_collision)
cxx="${CXX:-clang++}"
case "$(basename "$cxx")" in clang++*) ;; *) cxx=clang++ ;; esac
build="${BUILD_DIR:-$root/build-fuzz}"
case "$build" in /*) ;; *) build="$root/$build" ;; esac
mkdir -p "$build/bin"

eigen_include=""
for dir in /usr/include/eigen3 /usr/local/include/eigen3; do
  [ -f "$dir/Eigen/Core" ] && { eigen_include="$dir"; break; }
done
if [ -z "$eigen_include" ] && command -v pkg-config >/dev/null 2>&1; then
  eigen_include="$(pkg-config --variable=includedir eigen3 2>/dev/null || true)"
fi

flags=(-std=c++17 -g -O1 -fno-omit-frame-pointer
       -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all
       -Wall -Wextra -Wpedantic -Wconversion -Wshadow -Wdouble-promotion -Werror
       -I"$root/include" -I"$root/tests/support" -I"$here")
[ -n "$eigen_include" ] && flags+=(-isystem "$eigen_include")
# STRICT=1: no gates for the known header limits (tests/support/robustness_*.hpp).
[ "${STRICT:-0}" = 1 ] && flags+=(-DROBUSTNESS_STRICT)

status=0
summary=()
for name in "${names[@]}"; do
  libs=()
  [ "$name" = fuzz_collision ] && libs=(-lgsl -lgslcblas -lm)
  echo "== building $name"
  if ! "$cxx" "${flags[@]}" "$here/$name.cpp" -o "$build/bin/$name" "${libs[@]}"; then
    echo "run_fuzzers.sh: $name failed to build" >&2
    status=1
    summary+=("$name: BUILD FAILED")
    continue
  fi
  corpus="$build/corpus/$name"
  artifacts="$build/artifacts/$name"
  rm -rf "$artifacts"  # findings of an earlier run are not this run's
  mkdir -p "$corpus" "$artifacts"
  [ -d "$here/corpus/$name" ] && cp -n "$here/corpus/$name"/* "$corpus"/ 2>/dev/null || true
  log="$build/$name.log"
  echo "== running $name for ${seconds} s (log: $log)"
  parallel=()
  [ "${JOBS:-1}" -gt 1 ] && parallel=(-fork="${JOBS}")
  set +e
  # shellcheck disable=SC2086
  "$build/bin/$name" -max_total_time="$seconds" -timeout=60 -print_final_stats=1 \
      "${parallel[@]}" -artifact_prefix="$artifacts/" ${FUZZ_ARGS:-} "$corpus" >"$log" 2>&1
  rc=$?
  set -e
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | awk '{s += $1} END {print s + 0}')
  if [ "$rc" -ne 0 ] || ls "$artifacts"/* >/dev/null 2>&1; then
    status=1
    summary+=("$name: FAILED after $runs executions (exit $rc); artifacts in $artifacts")
    grep -E '\*\*\* |ERROR|runtime error|SUMMARY' "$log" | head -20 || true
  else
    summary+=("$name: $runs executions in ${seconds} s, nothing found")
  fi
done

echo
echo "== fuzzing summary"
printf '%s\n' "${summary[@]}"
exit "$status"
