#!/usr/bin/env bash
# The LAMMPS yardstick (docs/lammps.md, "Speed"; docs/performance.md, "Against LAMMPS"), in one
# command:
#   benchmarks/lammps/run_yardstick.sh BUILD_DIR [repeats [NATIVE_BUILD_DIR]]
# 1. Debian's lmp runs yardstick.in (8788 spheres, 52728 contacts, 2000 steps, newton on: LAMMPS's
#    fastest setting) for granular hooke, hooke + linear_history, dmt, dmt + linear_history, with
#    `timer full`; its Pair time per contact per step is read from the log.
# 2. BUILD_DIR/benchmarks/lammps/yardstick_driver times the library's kernels on the same
#    contacts (the state yardstick.in dumps), 200 steps x 5 repeats per model.
# Further rows compare LAMMPS's models with tangential history with the same contacts through
# batch.hpp: batch_evaluate (`/soa`: scalar geometry into arrays, the contact in lanes, forces
# scattered) and batch_evaluate_pairs (`/pairs`: geometry and contact in lanes from the pair list
# and the atom arrays). With NATIVE_BUILD_DIR (a build with -DCOHESIVE_NATIVE=ON, -march=native)
# its driver runs too, interleaved, and the `/pairs` rows are repeated for it.
# Steps 1-2 are repeated (default 3 times, interleaved); printed are the medians over the repeats
# and the ratios LAMMPS / library, of CPU time (wall time x LAMMPS's %CPU for LAMMPS, the thread's
# CPU time for the driver; robust to a shared machine) and of wall time.
set -euo pipefail
build=$(cd "${1:?usage: run_yardstick.sh BUILD_DIR [repeats]}" && pwd)
repeats=${2:-3}
native=""
if [ -n "${3:-}" ]; then native=$(cd "$3" && pwd)/benchmarks/lammps/yardstick_driver; fi
here=$(cd "$(dirname "$0")" && pwd)
driver=$build/benchmarks/lammps/yardstick_driver
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
lmp -in "$here/yardstick.in" -var dump 1 -log none -screen none
sed 's/^run             ${steps}/timer full\nrun             ${steps}/' "$here/yardstick.in" > timed.in

models="hooke hooke_history dmt dmt_history"
for r in $(seq "$repeats"); do
  for m in $models; do
    lmp -in timed.in -var model $m -var newton on -log $m.$r.log -screen none
    # Pair | min | avg | max | %varavg | %CPU | %total ; contacts from the last thermo line
    awk -v m=$m '/^Pair +\|/ { wall = $5; cpu = $11 }
                 /^Loop time/ { steps = $9 }
                 /^ +[0-9]+ +[-0-9.e+]+ +[0-9]+ *$/ { contacts = $3 }
                 END { per = 1e9 / (steps * contacts); printf "%s %.3f %.3f %d\n", m, wall * cpu / 100 * per, wall * per, contacts }' \
      $m.$r.log >> lammps.txt
  done
  "$driver" yardstick.dump 200 5 | grep -v '^#' >> library.txt
  if [ -n "$native" ]; then
    "$native" yardstick.dump 200 5 | grep -v '^#' | sed 's/^\([^ ]*\)/\1\/native/' >> library.txt
  fi
done

echo "# LAMMPS yardstick: $(awk '/^Created [0-9]+ atoms/ {print $2}' hooke.1.log) spheres, $(awk 'NR==1{print $4}' lammps.txt) contacts, $repeats repeats (medians)"
echo "# ns per contact per step: CPU time | wall time"
printf "%-44s %9s %9s %7s | %9s %9s %7s\n" model LAMMPS library ratio LAMMPS library ratio
rows="hooke:hooke hooke_history:hooke_history dmt:dmt dmt_history:dmt_history
      dmt_history:dmt_history/soa hooke_history:hooke_history/pairs dmt_history:dmt_history/pairs"
if [ -n "$native" ]; then
  rows="$rows hooke_history:hooke_history/native hooke_history:hooke_history/pairs/native
        dmt_history:dmt_history/native dmt_history:dmt_history/pairs/native"
fi
for pair in $rows; do
  m=${pair%%:*}; ours=${pair#*:}
  awk -v m=$m -v o=$ours -v label="$([ "$m" = "$ours" ] && echo "$m" || echo "$m vs $ours")" 'function med(a, n,   i, j, t) { for (i = 1; i <= n; i++) for (j = i + 1; j <= n; j++)
                 if (a[j] < a[i]) { t = a[i]; a[i] = a[j]; a[j] = t }
                 return n % 2 ? a[(n + 1) / 2] : (a[n / 2] + a[n / 2 + 1]) / 2 }
               FILENAME == "lammps.txt" && $1 == m { lc[++nl] = $2; lw[nl] = $3 }
               FILENAME == "library.txt" && $1 == o { oc[++no] = $2; ow[no] = $3 }
               END { a = med(lc, nl); b = med(oc, no); c = med(lw, nl); d = med(ow, no);
                     printf "%-44s %9.2f %9.2f %7.2f | %9.2f %9.2f %7.2f\n", label, a, b, a / b, c, d, c / d }' \
    lammps.txt library.txt
done
echo "# library only (diagnostics, docs/lammps.md):"
diagnostics="dmt_history/soa_kernel dmt_batch hooke/plain dmt_history/1div dmt_history/pairs_gather dmt_history/pairs_contact"
if [ -n "$native" ]; then diagnostics="$diagnostics dmt_history/soa_kernel/native hooke/plain/native dmt_history/pairs_gather/native dmt_history/pairs_contact/native"; fi
for m in $diagnostics; do
  awk -v m=$m '$1 == m { c[++n] = $2; w[n] = $3 }
               END { for (i = 1; i <= n; i++) for (j = i + 1; j <= n; j++) if (c[j] < c[i]) { t = c[i]; c[i] = c[j]; c[j] = t }
                     for (i = 1; i <= n; i++) for (j = i + 1; j <= n; j++) if (w[j] < w[i]) { t = w[i]; w[i] = w[j]; w[j] = t }
                     k = int((n + 1) / 2); printf "%-44s %9s %9.2f %7s | %9s %9.2f\n", m, "", c[k], "", "", w[k] }' library.txt
done
