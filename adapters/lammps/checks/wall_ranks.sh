#!/usr/bin/env bash
# Check (W3) of docs/lammps.md: the grain-wall histories of fix cohesive/wall travel with their
# atoms. wall_slide.in throws four grains along a wiggling wall; each slides, spins up and rolls
# with its tangential spring loaded, and crosses x = 0, the boundary between two ranks. Compared,
# every 500 steps, positions (scaled by R), velocities (by 0.05 m/s) and spins (by 50 rad/s):
#   - 1 rank against 2 ranks (the histories migrate with their atoms, and are re-ordered by
#     atom sorting every 100 steps);
#   - a run split into two run commands on 1 rank against 2 ranks that write a restart file at
#     the split, which 1 rank reads and continues (wall_slide_continue.in: the histories and the
#     wiggle's time origin come from the file).
# Tolerance: no pair style acts, so each grain's motion depends on its own atom data and its two
# history slots alone: the compared runs perform the same floating-point operations in the same
# order and must agree bit for bit; 1e-12 is allowed. A run whose histories are lost where it
# splits (the control: the wall fix re-created between the two runs) must differ by more than
# 1e-3; a time origin of the wiggle not restored from the restart file would make the wall jump
# by up to 0.2 um at the split, 10% of the overlap.
# Usage: wall_ranks.sh MPIRUN LMP_COHESIVE WORKDIR
set -euo pipefail
mpirun=$1; ours=$2; work=$3
here=$(cd "$(dirname "$0")" && pwd)
deck=$here/wall_slide.in
cd "$work"
mpi=("$mpirun" --oversubscribe)
[ "$(id -u)" = 0 ] && mpi+=(--allow-run-as-root)

"$ours" -in "$deck" -var out slide_1.dump -log none -screen none
"${mpi[@]}" -np 2 "$ours" -in "$deck" -var out slide_2.dump -log none -screen none
"$ours" -in "$deck" -var split yes -var out slide_split.dump -log none -screen none
"$ours" -in "$deck" -var split yes -var reset yes -var out slide_reset.dump -log none -screen none
"${mpi[@]}" -np 2 "$ours" -in "$deck" -var restart yes -var file slide.restart -var out slide_first.dump \
  -log none -screen none
"$ours" -in "$here/wall_slide_continue.in" -var restart slide.restart \
  -var out slide_continued.dump -log none -screen none

# Rows "step id x y z vx vy vz wx wy wz" of the dumps given, each (step, id) once.
rows() {
  awk '/^ITEM: TIMESTEP/ { getline; step = $1; next }
       NF == 10 && $1 ~ /^[0-9]+$/ { if (!seen[step " " $1]++) print step, $0 }' "$@"
}
# Rows compared, the largest scaled difference.
compare() {
  paste <(rows $1) <(rows $2) |
    awk '{ if ($1 != $12 || $2 != $13) bad++
           for (k = 3; k <= 11; k++) { s = k <= 5 ? 1e-3 : (k <= 8 ? 0.05 : 50.0)
             d = ($k - $(k + 11)) / s; if (d < 0) d = -d; if (d > m) m = d }
           n++ }
         END { printf "%d %d %.3e\n", n, bad + 0, m }'
}
# The steps (every 500) at which each grain is first seen on the other side of x = 0.
crossings() {
  rows "$1" | awk '{ s = ($3 > 0); if ($1 == 0) first[$2] = s; else if (!(($2) in at) && s != first[$2]) at[$2] = $1 }
                   END { for (i = 1; i <= 4; i++) printf "%s%s", (i > 1 ? " " : ""), (i in at ? at[i] : "never") }'
}
echo "grains 1-4 cross x = 0 by steps: $(crossings slide_1.dump)"
status=0
verdict() { awk -v n="$1" -v b="$2" -v d="$3" -v want="$4" 'BEGIN { print (n == want && b == 0 && d <= 1e-12) ? "ok" : "FAIL" }'; }
read -r n bad d < <(compare slide_1.dump slide_2.dump)
v=$(verdict "$n" "$bad" "$d" 84); [ "$v" = ok ] || status=1
echo "1 rank vs 2 ranks: $n rows, max scaled difference $d: $v"
read -r n bad d < <(compare slide_split.dump <(cat slide_first.dump slide_continued.dump))
v=$(verdict "$n" "$bad" "$d" 84); [ "$v" = ok ] || status=1
echo "split run on 1 rank vs 2 ranks + restart file + 1 rank: $n rows, max scaled difference $d: $v"
read -r n bad d < <(compare slide_split.dump slide_reset.dump)
v=$(awk -v d="$d" 'BEGIN { print (d > 1e-3) ? "ok" : "FAIL" }'); [ "$v" = ok ] || status=1
echo "control, histories lost at the split: max scaled difference $d (must exceed 1e-3): $v"
[ "$status" = 0 ] && echo PASS || echo FAIL
exit "$status"
