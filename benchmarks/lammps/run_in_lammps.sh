#!/usr/bin/env bash
# The library's DMT style against LAMMPS's in the same LAMMPS process (docs/performance.md,
# "Inside LAMMPS"), in one command:
#   benchmarks/lammps/run_in_lammps.sh BUILD_DIR [repeats [steps]]
# BUILD_DIR/adapters/lammps/lmp_cohesive runs same_process.in: yardstick.in (8788 spheres, 52728
# contacts, newton on) with `pair_style granular dmt ... linear_history` and then with
# cohesive/dmt_hertz (tangential spring with history), in one process, `timer full`; twice per
# repeat: a deck whose contacts slide (yardstick.in's spins), one whose contacts stick
# (temp 1e-9, spin 0), and the sliding deck with diameters uniform in 0.99-1 (poly: each contact
# its own R*, every lattice neighbour still touching). The library's batch kernel is the one the CPU runs best (pair_kernels.hpp),
# and again capped at avx2 and at sse2, and with the kernels off (none: the scalar loop)
# (COHESIVE_LAMMPS_ISA), each cap in its own process with its own LAMMPS run. Printed: per deck and kernel the medians over the repeats of LAMMPS's and the
# library's Pair time per contact per step (CPU time: wall time x %CPU, robust to a shared
# machine) and their ratio, the median of the per-process ratios.
set -euo pipefail
build=$(cd "${1:?usage: run_in_lammps.sh BUILD_DIR [repeats [steps]]}" && pwd)
repeats=${2:-5}
steps=${3:-1000}
here=$(cd "$(dirname "$0")" && pwd)
ours=$build/adapters/lammps/lmp_cohesive
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
decks="slide:0.001:0.05:0 stick:1e-9:0:0 poly:0.001:0.05:0.01"
isas="auto avx2 sse2 none"
for r in $(seq "$repeats"); do
  for d in $decks; do
    IFS=: read -r name temp spin poly <<< "$d"
    for isa in $isas; do
      log=$name.$isa.$r.log
      if [ "$isa" = auto ]; then unset COHESIVE_LAMMPS_ISA; else export COHESIVE_LAMMPS_ISA=$isa; fi
      "$ours" -in "$here/same_process.in" -var here "$here" -var models dmt_history cohesive_dmt_hertz \
        -var newton on -var timer full -var steps "$steps" -var temp "$temp" -var spin "$spin" -var poly "$poly" \
        -log "$log" -screen none
      unset COHESIVE_LAMMPS_ISA
      # per run: Pair wall x %CPU / (steps x contacts); the contacts of the run's last thermo line
      awk -v deck=$name -v isa=$isa '
        /^ +[0-9]+ +[-0-9.e+]+ +[0-9.]+ *$/ { contacts = $3 }
        BEGIN { kernel = "scalar" }
        /batch kernel/ { kernel = $5 }
        /^Loop time/ { steps = $9 }
        /^Pair +\|/ { t[++n] = $5 * $11 / 100 / (steps * contacts) * 1e9 }
        END { printf "%s %s %s %.3f %.3f\n", deck, isa, kernel, t[1], t[2] }' "$log" >> results.txt
    done
  done
done
echo "# same LAMMPS process, newton on, $repeats repeats x $steps steps (medians); ns per contact per step (CPU time)"
printf "%-6s %-8s %9s %9s %7s\n" deck kernel LAMMPS library ratio
for d in $decks; do
  name=${d%%:*}
  for isa in $isas; do
    awk -v deck=$name -v isa=$isa 'function med(a, n,   i, j, t) { for (i = 1; i <= n; i++) for (j = i + 1; j <= n; j++)
                 if (a[j] < a[i]) { t = a[i]; a[i] = a[j]; a[j] = t }
                 return n % 2 ? a[(n + 1) / 2] : (a[n / 2] + a[n / 2 + 1]) / 2 }
      $1 == deck && $2 == isa { l[++n] = $4; o[n] = $5; q[n] = $4 / $5; k = $3 }
      END { printf "%-6s %-8s %9.2f %9.2f %7.2f\n", deck, k, med(l, n), med(o, n), med(q, n) }' results.txt
  done
done
