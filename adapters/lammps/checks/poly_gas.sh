#!/usr/bin/env bash
# Check (c) of docs/lammps.md: a polydisperse cohesive gas (poly_gas.in: one atom type,
# diameters 0.8-1.2 d) with LAMMPS's `pair_style granular` dmt + damping viscoelastic and with
# cohesive/dmt_hertz, each on 1 and on 2 ranks, with newton off and with newton on: the unwrapped
# positions after 20000 steps must agree between the two styles, at the same rank count and
# newton setting, to 1e-9 d. The same for a bidisperse gas of two types (d = 0.8 and 1.2 mm,
# -var sizes two), whose contacts go through the pair style's batch kernel type pair by type
# pair (pair_kernels.hpp; the uniform gas takes the scalar loop): the kernel adds the forces of
# one type pair after another, not in LAMMPS's order, so these runs differ from LAMMPS's by
# rounding from the first step; measured 9e-11 d after 20000 steps, still inside 1e-9 d. And the
# bidisperse gas under `pair_style hybrid cohesive/dmt_hertz granular` (cohesive/dmt_hertz for
# the pairs of type 1, granular dmt for the others), on 1 and 2 ranks, newton on, against
# granular dmt alone: if the sub-style did not act, the pairs of type 1 would feel no force and
# the grains would move by O(d).
#
# Why the same rank count and setting: the gas is chaotic. LAMMPS's own 1-rank and 2-rank runs, which sum the
# pair forces in different orders, end a whole diameter apart (printed below as the control):
# rounding differences of 1e-16 grow to O(d) in 20000 steps. The two styles agree far below that
# because they evaluate the same algebra on the same neighbour list in the same order, and
# differ in the last bits of a few terms only. A wrong R_eff (a per-type radius for a
# polydisperse type) moves the grains by O(d).
# Usage: poly_gas.sh LMP LMP_COHESIVE MPIRUN WORKDIR
set -euo pipefail
lmp=$1; ours=$2; mpirun=$3; work=$4
deck=$(cd "$(dirname "$0")" && pwd)/poly_gas.in
cd "$work"
mpi=("$mpirun" --oversubscribe)
[ "$(id -u)" = 0 ] && mpi+=(--allow-run-as-root)
for sizes in uniform two; do
  for newton in off on; do
    run=${sizes}_$newton
    "$lmp"  -in "$deck" -var model lammps   -var sizes $sizes -var newton $newton \
      -var out gas_lammps_${run}_1.txt -log none -screen none
    "$ours" -in "$deck" -var model cohesive -var sizes $sizes -var newton $newton \
      -var out gas_cohesive_${run}_1.txt -log none -screen gas_$run.screen
    "${mpi[@]}" -np 2 "$lmp"  -in "$deck" -var model lammps   -var sizes $sizes -var newton $newton \
      -var out gas_lammps_${run}_2.txt -log none -screen none
    "${mpi[@]}" -np 2 "$ours" -in "$deck" -var model cohesive -var sizes $sizes -var newton $newton \
      -var out gas_cohesive_${run}_2.txt -log none -screen none
  done
done

for ranks in 1 2; do
  "${mpi[@]}" -np $ranks "$ours" -in "$deck" -var model hybrid -var sizes two -var newton on \
    -var out gas_hybrid_$ranks.txt -log none -screen none
done

# Largest |Δx| over the three unwrapped coordinates of every grain, in diameters (d = 2 mm).
compare() {
  paste <(sed -n '/^ITEM: ATOMS/,$p' "$1" | tail -n +2) <(sed -n '/^ITEM: ATOMS/,$p' "$2" | tail -n +2) |
    awk '{ if ($1 != $5) bad++; for (k = 2; k <= 4; k++) { d = $k - $(k + 4); if (d < 0) d = -d; if (d > m) m = d } n++ }
         END { printf "%d %d %.3e\n", n, bad + 0, m / 0.002 }'
}
contacts=$(awk '/^ +[0-9]+ +[-0-9.e+]+ +[0-9]+ *$/ { printf "%s%d", sep, $3 / 2; sep = " " }' gas_uniform_off.screen)
echo "contacts every 2000 steps (cohesive/dmt_hertz, 1 rank): $contacts"
status=0
for sizes in uniform two; do
  for newton in off on; do
    for ranks in 1 2; do
      run=${sizes}_$newton
      read -r n bad dx < <(compare "gas_lammps_${run}_$ranks.txt" "gas_cohesive_${run}_$ranks.txt")
      verdict=ok
      if [ "$n" -ne 512 ] || [ "$bad" -ne 0 ] || ! awk -v d="$dx" 'BEGIN { exit !(d <= 1e-9) }'; then
        verdict=FAIL; status=1
      fi
      echo "granular dmt vs cohesive/dmt_hertz, $sizes sizes, newton $newton, $ranks rank(s): $n grains, max |dx|/d = $dx: $verdict"
    done
  done
done
for ranks in 1 2; do
  read -r n bad dx < <(compare "gas_lammps_two_on_$ranks.txt" "gas_hybrid_$ranks.txt")
  verdict=ok
  if [ "$n" -ne 512 ] || [ "$bad" -ne 0 ] || ! awk -v d="$dx" 'BEGIN { exit !(d <= 1e-9) }'; then
    verdict=FAIL; status=1
  fi
  echo "granular dmt vs hybrid cohesive/dmt_hertz (type 1) + granular, newton on, $ranks rank(s): $n grains, max |dx|/d = $dx: $verdict"
done
read -r n bad dx < <(compare gas_lammps_uniform_off_1.txt gas_lammps_uniform_off_2.txt)
echo "control, granular dmt on 1 vs 2 ranks: max |dx|/d = $dx (chaos: no agreement expected)"
[ "$status" -eq 0 ] && echo PASS
exit "$status"
