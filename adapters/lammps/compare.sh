#!/usr/bin/env bash
# Check (c) of docs/lammps.md: pair time per contact per step of the library's pair styles in
# lmp_cohesive against LAMMPS's own granular styles on the same deck, in one command:
#   adapters/lammps/compare.sh BUILD_DIR [repeats] [steps]
# The deck is benchmarks/lammps/yardstick.in (8788 spheres, 52728 contacts), with newton off for
# every run (the cohesive styles need it; a pair across the periodic box is then evaluated on
# both sides, as it would be across ranks): LAMMPS granular hooke + linear_history against
# cohesive/jkr_hooke with N_c = 0 (the same law), granular dmt + linear_history against
# cohesive/dmt_hertz.
# Runs are interleaved; printed are the medians over the repeats of LAMMPS's Pair time per
# contact per step, as CPU time (wall x %CPU of `timer full`) and wall time, and the ratios.
set -euo pipefail
build=$(cd "${1:?usage: compare.sh BUILD_DIR [repeats] [steps]}" && pwd)
repeats=${2:-3}
steps=${3:-2000}
deck=$(cd "$(dirname "$0")/../../benchmarks/lammps" && pwd)/yardstick.in
ours=$build/adapters/lammps/lmp_cohesive
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
sed 's/^run             ${steps}/timer full\nrun             ${steps}/' "$deck" > timed.in
pair_time() {  # model log -> "model cpu_ns wall_ns contacts"
  awk -v m=$1 '/^Pair +\|/ { wall = $5; cpu = $11 } /^Loop time/ { steps = $9 }
               /^ +[0-9]+ +[-0-9.e+]+ +[0-9]+ *$/ { contacts = $3 }
               END { per = 1e9 / (steps * contacts); printf "%s %.3f %.3f %d\n", m, wall * cpu / 100 * per, wall * per, contacts }' "$2"
}
for r in $(seq "$repeats"); do
  for m in hooke_history dmt_history; do
    lmp -in timed.in -var model $m -var newton off -var steps "$steps" -log $m.log -screen none
    pair_time $m $m.log >> times.txt
  done
  for m in cohesive_jkr_hooke cohesive_dmt_hertz; do
    "$ours" -in timed.in -var model $m -var newton off -var steps "$steps" -log $m.log -screen none
    pair_time $m $m.log >> times.txt
  done
done
median() { awk -v m=$1 -v k=$2 '$1 == m { a[++n] = $k }
  END { for (i = 1; i <= n; i++) for (j = i + 1; j <= n; j++) if (a[j] < a[i]) { t = a[i]; a[i] = a[j]; a[j] = t }
        print (n % 2 ? a[(n + 1) / 2] : (a[n / 2] + a[n / 2 + 1]) / 2) }' times.txt; }
echo "# pair time per contact per step, newton off, $(awk 'NR==1{print $4}' times.txt) contacts, $steps steps, $repeats repeats (medians)"
printf "%-36s %9s %9s %7s | %9s %9s %7s\n" "LAMMPS style vs cohesive style" "LAMMPS" "cohesive" "ratio" "LAMMPS" "cohesive" "ratio"
for pair in "hooke_history cohesive_jkr_hooke" "dmt_history cohesive_dmt_hertz"; do
  set -- $pair
  a=$(median $1 2); b=$(median $2 2); c=$(median $1 3); d=$(median $2 3)
  awk -v n="$1 vs $2" -v a=$a -v b=$b -v c=$c -v d=$d \
    'BEGIN { printf "%-36s %9.2f %9.2f %7.2f | %9.2f %9.2f %7.2f\n", n, a, b, a / b, c, d, c / d }'
done
echo "# ns: CPU | wall; ratio > 1: the cohesive style is faster"
