#!/bin/sh
# Before/after timings of bench_matrix for two revisions of the library, in one interleaved run:
# builds bench_matrix at each revision (git worktrees, Release, the same flags), then runs the
# two binaries in turn, ROUNDS times each, alternating, with the same filter, and prints per
# row and variant the ratio of the medians (after/before) and its spread over the rounds, then
# for the AFTER build the ratio library/hand of each row (and the other hand-written variants).
#
#   benchmarks/compare_revisions.sh BEFORE AFTER [build_root]
#
# BEFORE and AFTER are git revisions (AFTER may be "worktree": the working tree as it is).
# Environment: FILTER (a --benchmark_filter regex, default "law/|contact/"), ROUNDS (default 5),
# CXXFLAGS_EXTRA (added to both builds, e.g. -march=native).
# The machine is shared and noisy: quote the ratios, not the times.
set -eu
src=$(cd "$(dirname "$0")/.." && pwd)
before=$1
after=$2
root=${3:-$PWD/build-compare}
filter=${FILTER:-"law/|contact/"}
rounds=${ROUNDS:-5}
mkdir -p "$root"
build() {  # build REVISION NAME
  tree="$root/src-$2"
  if [ "$1" = worktree ]; then
    tree=$src
  elif [ ! -d "$tree" ]; then
    git -C "$src" worktree add --detach "$tree" "$1" >/dev/null
  fi
  cmake -S "$tree" -B "$root/$2" -DCMAKE_BUILD_TYPE=Release -DCOHESIVE_BUILD_TESTS=OFF \
    -DCOHESIVE_BUILD_EXAMPLES=OFF -DCOHESIVE_BUILD_LAMMPS=OFF -DCOHESIVE_INSTALL=OFF \
    -DCMAKE_CXX_FLAGS="${CXXFLAGS_EXTRA:-}" >/dev/null
  cmake --build "$root/$2" -j2 --target bench_matrix >/dev/null
}
build "$before" before
build "$after" after
i=0
while [ "$i" -lt "$rounds" ]; do
  for side in before after; do
    "$root/$side/benchmarks/bench_matrix" --benchmark_filter="$filter" \
      --benchmark_out="$root/$side-$i.json" --benchmark_out_format=json >/dev/null
  done
  i=$((i + 1))
done
python3 - "$root" "$rounds" <<'EOF'
import json, statistics, sys
root, rounds = sys.argv[1], int(sys.argv[2])
def load(side):
    runs = []
    for i in range(rounds):
        with open(f"{root}/{side}-{i}.json") as f:
            runs.append({b["name"]: b for b in json.load(f)["benchmarks"]})
    return runs
before, after = load("before"), load("after")
print("| row | variant | before ns | after ns | after/before (median) | range over rounds |")
print("|---|---|---|---|---|---|")
for name in before[0]:
    if name not in after[0]:
        continue
    for key in sorted(k for k in before[0][name] if k.endswith("_ns")):
        if key not in after[0][name]:
            continue
        b = [r[name][key] for r in before]
        a = [r[name][key] for r in after]
        ratios = [x / y for x, y in zip(a, b)]
        print(f"| {name} | {key[:-3]} | {statistics.median(b):.3f} | {statistics.median(a):.3f} | "
              f"{statistics.median(ratios):.3f} | {min(ratios):.2f}–{max(ratios):.2f} |")
print()
print("AFTER: the library against the hand-written variants, medians over the rounds")
print("| row | library/hand | range | library ns | hand ns | batch ns | hand_clamp ns | hand_textbook ns |")
print("|---|---|---|---|---|---|---|---|")
for name in after[0]:
    row = after[0][name]
    if "hand_ns" not in row or "library_ns" not in row:
        continue
    r = [x[name]["library_ns"] / x[name]["hand_ns"] for x in after]
    med = lambda k: statistics.median(x[name][k] for x in after) if k in row else float("nan")
    print(f"| {name} | {statistics.median(r):.3f} | {min(r):.2f}–{max(r):.2f} | "
          f"{med('library_ns'):.3f} | {med('hand_ns'):.3f} | {med('batch_ns'):.3f} | "
          f"{med('hand_clamp_ns'):.3f} | {med('hand_textbook_ns'):.3f} |")
EOF
