#!/usr/bin/env bash
# Check (a') of docs/lammps.md: the tangential spring with history inside LAMMPS. The oblique
# collision of oblique.in with LAMMPS's granular hooke + linear_history and with
# cohesive/jkr_hooke (N_c = 0). Without rotation, damping and adhesion the two tangential models
# are the same algorithm (rotate the spring into the tangent plane, add v_t dt, F = -k_t xi, cap
# at mu k_n delta and shorten the spring to the cap), except that LAMMPS skips the rotation while
# the spring's normal part is below 1e-10 of the Coulomb force (its EPSILON): at most 1e-10 of
# the tangential force per step, so at most ~1e-10 of the exchanged momentum over the contact. Allowed: 1e-9 of
# v0 in velocity and of R in the lateral separation. Control: with mu = 100 (the contact never
# slides) the outcome must differ by more than 1e-3 v0, so the check sees the slider.
# Usage: oblique_collision.sh LMP LMP_COHESIVE WORKDIR
set -euo pipefail
lmp=$1; ours=$2; work=$3
deck=$(cd "$(dirname "$0")" && pwd)/oblique.in
cd "$work"
"$lmp"  -in "$deck" -var model lammps   -var out oblique_lammps.txt   -log none -screen none
"$ours" -in "$deck" -var model cohesive -var out oblique_cohesive.txt -log none -screen none
"$ours" -in "$deck" -var model cohesive -var mu 100.0 -var out oblique_stuck.txt -log none -screen none
compare() {  # samples, max |d dy|/R, max |d v|/v0 over both components
  paste "$1" "$2" | awk '!/^#/ { d = $2 - $6; if (d < 0) d = -d; if (d / 0.001 > s) s = d / 0.001;
      for (k = 3; k <= 4; k++) { w = $k - $(k + 4); if (w < 0) w = -w; if (w / 0.05 > v) v = w / 0.05 }
      n++ } END { printf "%d %.3e %.3e\n", n, s, v }'
}
read -r n ds dv < <(compare oblique_lammps.txt oblique_cohesive.txt)
read -r nc cs cv < <(compare oblique_lammps.txt oblique_stuck.txt)
echo "LAMMPS hooke + linear_history vs cohesive/jkr_hooke: $n samples, max |d dy|/R = $ds, max |d v|/v0 = $dv"
echo "control (mu = 100, never slides): max |d v|/v0 = $cv"
ok=$(awk -v n="$n" -v s="$ds" -v v="$dv" -v c="$cv" 'BEGIN { print (n >= 600 && s <= 1e-9 && v <= 1e-9 && c > 1e-3) ? 1 : 0 }')
[ "$ok" = 1 ] && echo PASS || { echo FAIL; exit 1; }
