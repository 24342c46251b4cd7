#!/usr/bin/env bash
# The main job: installs the Debian packages it needs when missing, builds the examples in
# Release and runs laws_table, which prints the derived quantities of the three normal laws for
# the paper's typical parameters and writes the force-overlap curves (Fig. S1) and the
# hysteretic loop (Fig. S2) as CSV files, then binary_collision: the critical sticking velocity,
# E_c and G(Q) for the same parameters, a table of collision outcomes around v_c, and G(Q) as CSV.
# From the repository root:
#
#   bash scripts/run_example.sh [OUTPUT_DIR]       (default: ./out)
#
# Environment: CXX (default g++), BUILD_DIR (default build-release), JOBS (default 2).
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/.." && pwd)"
# shellcheck source=lib.sh
source "$here/lib.sh"

out="${1:-./out}"
mkdir -p "$out"
out="$(cd "$out" && pwd)"  # relative to where the script was called from
build_dir="${BUILD_DIR:-build-release}"
case "$build_dir" in /*) ;; *) build_dir="$root/$build_dir" ;; esac
compiler="${CXX:-g++}"

ensure_packages cmake make g++ libeigen3-dev libgsl-dev pybind11-dev python3-dev python3-numpy \
  python3-pytest python3-matplotlib
python="$(python_with_numpy)"

cmake -S "$root" -B "$build_dir" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER="$compiler" \
  -DCOHESIVE_BUILD_EXAMPLES=ON -DCOHESIVE_BUILD_TESTS=OFF -DCOHESIVE_BUILD_BENCHMARKS=OFF \
  ${python:+-DPython3_EXECUTABLE="$python"}
targets=(laws_table binary_collision)
calc="$build_dir/python/cohesive-calc"
if grep -q '^COHESIVE_BUILD_PYTHON:BOOL=ON' "$build_dir/CMakeCache.txt"; then
  targets+=(cohesive_python)
fi
cmake --build "$build_dir" --target "${targets[@]}" --parallel "${JOBS:-2}"

for name in laws_table binary_collision; do
  exe="$build_dir/examples/$name"
  if [ ! -x "$exe" ]; then
    echo "run_example.sh: the $name executable was not found at $exe" >&2
    exit 1
  fi
  echo
  echo "==== $name"
  "$exe" "$out"
done

# The second example: the calculator (docs/python.md) on 50 µm glass beads.
if [ -x "$calc" ] && [ -e "$build_dir/python/cohesive/__init__.py" ]; then
  echo
  echo "==== cohesive-calc (50 µm glass beads, E = 60 GPa, gamma = 0.1 J/m^2, e = 0.8, 1 cm/s)"
  "$calc" --law jkr_hooke --youngs 60e9 --poisson 0.23 --gamma 0.1 --density 2500 \
    --diameter 50e-6 --restitution 0.8 --impact-speed 0.01 --pressure 1000 --csv "$out"
else
  echo "run_example.sh: the Python module was not built (pybind11 missing?): no calculator run" >&2
fi
