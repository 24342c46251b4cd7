#!/usr/bin/env bash
# The test suite: installs the Debian packages it needs when missing, configures with warnings
# as errors, builds everything (tests, examples, benchmarks, so that none can rot) and runs
# ctest. From the repository root:
#
#   bash scripts/run_tests.sh                      # g++, C++17, build-tests/
#   bash scripts/run_tests.sh --compiler clang++ --sanitize --std 20 --build-dir build-asan
#
# Options:
#   --compiler CXX     C++ compiler (default: $CXX, else g++)
#   --std N            C++ standard: 17 (default) or 20; strict ISO, no GNU extensions
#   --sanitize         AddressSanitizer + UndefinedBehaviorSanitizer, no recovery
#   --build-dir DIR    build directory (default: build-tests, or build-asan with --sanitize)
#   --build-type T     CMAKE_BUILD_TYPE (default: Release, with assertions kept: -O2, or
#                      -O1 -g1 with --sanitize; no -DNDEBUG, so Eigen's checks stay on)
#   --no-install       do not install missing packages
#   -- ARGS...         further arguments for the cmake configure step
# Environment: JOBS (default 2) for the build and ctest; CXXFLAGS, kept and extended.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/.." && pwd)"
# shellcheck source=lib.sh
source "$here/lib.sh"

# usage: print this file's header comment (from line 2 to the first line that is not a
# comment), without the leading "# ".
usage() {
  sed -n '2,${/^#/!q;s/^# \{0,1\}//;p;}' "$here/$(basename "${BASH_SOURCE[0]}")"
}

compiler="${CXX:-g++}"
std=17
sanitize=0
build_dir=""
build_type=Release
install=1
extra=()
while [ $# -gt 0 ]; do
  case "$1" in
    --compiler) compiler="$2"; shift 2 ;;
    --std) std="$2"; shift 2 ;;
    --sanitize) sanitize=1; shift ;;
    --build-dir) build_dir="$2"; shift 2 ;;
    --build-type) build_type="$2"; shift 2 ;;
    --no-install) install=0; shift ;;
    --) shift; extra=("$@"); break ;;
    -h|--help) usage; exit 0 ;;
    *) echo "run_tests.sh: unknown option $1 (try --help)" >&2; exit 2 ;;
  esac
done
case "$std" in 17|20) ;; *) echo "run_tests.sh: --std must be 17 or 20" >&2; exit 2 ;; esac
if [ -z "$build_dir" ]; then
  if [ "$sanitize" = 1 ]; then build_dir=build-asan; else build_dir=build-tests; fi
fi
case "$build_dir" in /*) ;; *) build_dir="$root/$build_dir" ;; esac

if [ "$install" = 1 ]; then
  packages=(cmake make g++ libeigen3-dev libgsl-dev catch2 libbenchmark-dev)
  # The LAMMPS pair styles (adapters/lammps, docs/lammps.md) and their MPI checks.
  [ "$sanitize" = 1 ] || packages+=(lammps liblammps-dev libfmt-dev openmpi-bin libopenmpi-dev)
  # The Python module, cohesive-calc and their pytest checks (python/, docs/python.md); not in a
  # sanitizer build, where CMake leaves them off.
  [ "$sanitize" = 1 ] || packages+=(pybind11-dev python3-dev python3-numpy python3-pytest
                                    python3-matplotlib)
  case "$(basename "$compiler")" in
    clang++*) packages+=(clang)
              [ "$sanitize" = 1 ] && packages+=(libclang-rt-14-dev) ;;
  esac
  ensure_packages "${packages[@]}"
fi
if ! command -v "$compiler" >/dev/null 2>&1; then
  echo "run_tests.sh: compiler $compiler not found" >&2
  exit 1
fi

flags="${CXXFLAGS:-}"
if [ "$sanitize" = 1 ]; then
  flags="${flags:+$flags }-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer"
  export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=0:strict_string_checks=1}"
  export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
fi

# Release flags without -DNDEBUG (assertions on) and without full debug info, which costs more
# build time than anything else here on the Eigen-heavy tests.
type_flags=()
release_flags=""
if [ "$build_type" = Release ]; then
  if [ "$sanitize" = 1 ]; then release_flags="-O1 -g1"; else release_flags="-O2"; fi
  type_flags=(-DCMAKE_CXX_FLAGS_RELEASE="$release_flags")
fi

# The interpreter of the Python module (lib.sh, python_with_numpy).
python_args=()
if [ "$sanitize" = 0 ]; then
  python="$(python_with_numpy)"
  [ -z "$python" ] || python_args=(-DPython3_EXECUTABLE="$python")
fi

echo "== cohesive tests: $compiler, C++$std, flags '${flags}', $build_type${release_flags:+ ($release_flags)}, in $build_dir"
start=$(date +%s)
cmake -S "$root" -B "$build_dir" \
  -DCMAKE_BUILD_TYPE="$build_type" \
  -DCMAKE_CXX_COMPILER="$compiler" \
  -DCMAKE_CXX_STANDARD="$std" -DCMAKE_CXX_STANDARD_REQUIRED=ON -DCMAKE_CXX_EXTENSIONS=OFF \
  -DCMAKE_CXX_FLAGS="$flags" "${type_flags[@]}" \
  -DCOHESIVE_WARNINGS_AS_ERRORS=ON \
  -DCOHESIVE_BUILD_TESTS=ON -DCOHESIVE_BUILD_EXAMPLES=ON -DCOHESIVE_BUILD_BENCHMARKS=ON \
  "${python_args[@]}" "${extra[@]}"
# Keep going past a target that fails to build, and run what was built, so that one run
# reports every failure; the script still fails if anything failed.
keep_going=()
case "$(sed -n 's/^CMAKE_GENERATOR:INTERNAL=//p' "$build_dir/CMakeCache.txt")" in
  "Unix Makefiles") keep_going=(-- -k) ;;
  Ninja) keep_going=(-- -k 0) ;;
esac
build_ok=1
cmake --build "$build_dir" --parallel "${JOBS:-2}" "${keep_going[@]}" || build_ok=0
tests_ok=1
ctest --test-dir "$build_dir" --output-on-failure --parallel "${JOBS:-2}" || tests_ok=0
if [ "$build_ok" = 0 ] || [ "$tests_ok" = 0 ]; then
  [ "$build_ok" = 0 ] && echo "== cohesive tests: the BUILD FAILED (see the errors above)" >&2
  [ "$tests_ok" = 0 ] && echo "== cohesive tests: some tests FAILED or were not built" >&2
  exit 1
fi
suffix=""
[ "$sanitize" = 1 ] && suffix=", ASan+UBSan"
echo "== cohesive tests passed in $(( $(date +%s) - start )) s ($compiler, C++$std$suffix)"
