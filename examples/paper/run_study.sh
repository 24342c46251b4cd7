#!/usr/bin/env bash
# Reruns the effective-adhesion study of docs/paper.md: builds paper_study (Release), runs the
# documented incline flows (one process, niced), analyses them, draws the figures and rewrites
# docs/paper.md's generated block, docs/img/paper_*.png and docs/data/paper/. From the
# repository root:
#
#   bash examples/paper/run_study.sh            the whole study (about 22 min of CPU, one core)
#   bash examples/paper/run_study.sh --quick    the plumbing only (under a minute; docs untouched)
#   bash examples/paper/run_study.sh --reuse    keep the runs already in OUT, redo the rest
#   bash examples/paper/run_study.sh --law jkr  one law's set only (jkr: 8 min, dmt: 14 min)
#
# Environment: BUILD_DIR (default build-paper), OUT (default out/paper, out/paper-quick),
# CXX (default g++), PYTHON (default: the first python3 that imports matplotlib).
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
quick=0
law=all  # the documented study: both laws' sets (docs/paper.md)
args=()
while [ $# -gt 0 ]; do
  case "$1" in
    --quick) quick=1; law=all; args+=(--quick) ;;
    --reuse) args+=(--reuse) ;;
    --law) law="$2"; shift ;;
    -h|--help) sed -n '2,14p' "$0"; exit 0 ;;
    *) echo "run_study.sh: unknown option $1" >&2; exit 2 ;;
  esac
  shift
done
args+=(--law "$law")
build_dir="${BUILD_DIR:-build-paper}"
case "$build_dir" in /*) ;; *) build_dir="$root/$build_dir" ;; esac
if [ "$quick" = 1 ]; then out="${OUT:-$root/out/paper-quick}"; else out="${OUT:-$root/out/paper}"; fi
python="${PYTHON:-}"
if [ -z "$python" ]; then
  for py in python3 /usr/bin/python3; do
    if command -v "$py" >/dev/null 2>&1 && "$py" -c 'import matplotlib' >/dev/null 2>&1; then
      python="$(command -v "$py")"; break
    fi
  done
fi

cmake -S "$root" -B "$build_dir" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER="${CXX:-g++}" \
  -DCOHESIVE_BUILD_EXAMPLES=ON -DCOHESIVE_BUILD_TESTS=OFF -DCOHESIVE_BUILD_BENCHMARKS=OFF \
  -DCOHESIVE_BUILD_PYTHON=OFF -DCOHESIVE_BUILD_LAMMPS=OFF >/dev/null
cmake --build "$build_dir" --target paper_study --parallel "${JOBS:-2}"

mkdir -p "$out"
start=$(date +%s)
nice -n 10 "$build_dir/examples/paper/paper_study" "${args[@]}" --check "$out" | tee "$out/study.log"
echo "# paper_study: $(( $(date +%s) - start )) s of wall time; results in $out"

if [ -z "$python" ]; then
  echo "run_study.sh: no python3 with matplotlib; figures not drawn" >&2
  exit 0
fi
if [ "$quick" = 1 ]; then
  "$python" "$root/examples/paper/plot_study.py" "$out"          # figures into OUT only
else
  "$python" "$root/examples/paper/plot_study.py" "$out" --docs "$root/docs"
fi
