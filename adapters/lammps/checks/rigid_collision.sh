#!/usr/bin/env bash
# Check (i) of docs/lammps.md: a grain against a rigid dimer (rigid_collision.in) with LAMMPS's
# `pair_style granular` dmt and with cohesive/dmt_hertz: the separation and the grain's velocity
# must agree to 1e-12 (of 2R and of v0) at every sample, as in check (a). Against a grain of a
# rigid body both styles form m_eff with the body's mass (fix rigid's masstotal, sent to the
# ghosts at every re-neighbouring); with the grain's own mass the viscoelastic damping, which is
# proportional to m_eff, would be 3/4 of LAMMPS's and the rebound would differ by far more than
# the tolerance: with that change (tried) the velocity differs by 0.11 v0.
# Usage: rigid_collision.sh LMP LMP_COHESIVE WORKDIR
set -euo pipefail
lmp=$1; ours=$2; work=$3
deck=$(cd "$(dirname "$0")" && pwd)/rigid_collision.in
cd "$work"
"$lmp"  -in "$deck" -var model lammps   -var out rigid_lammps.txt   -log none -screen none
"$ours" -in "$deck" -var model cohesive -var out rigid_cohesive.txt -log none -screen none
read -r n dx dv < <(paste rigid_lammps.txt rigid_cohesive.txt | awk '!/^#/ {
    d = $2 - $5; if (d < 0) d = -d; w = $3 - $6; if (w < 0) w = -w;
    if (d / 0.002 > dx) dx = d / 0.002; if (w / 0.05 > dv) dv = w / 0.05; n++ }
  END { printf "%d %.3e %.3e\n", n, dx, dv }')
rebound=$(awk '!/^#/ { v = $3 } END { printf "%.6f", v / 0.05 }' rigid_lammps.txt)
echo "LAMMPS granular dmt vs cohesive/dmt_hertz, grain against a rigid dimer: $n samples," \
     "max |d sep|/2R = $dx, max |d v3|/v0 = $dv; grain's velocity after: $rebound v0"
ok=$(awk -v n="$n" -v dx="$dx" -v dv="$dv" -v e="$rebound" \
  'BEGIN { print (n >= 240 && dx <= 1e-12 && dv <= 1e-12 && e > 0.1) ? 1 : 0 }')
[ "$ok" = 1 ] && echo PASS || { echo FAIL; exit 1; }
