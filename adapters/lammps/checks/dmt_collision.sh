#!/usr/bin/env bash
# Check (a) of docs/lammps.md: the same two-sphere DMT collision (collision.in) with LAMMPS's
# `pair_style granular` dmt + damping viscoelastic and with cohesive/dmt_hertz given the same
# numbers.
#
# Tolerance: both runs integrate with the same fix nve/sphere and time step, and the two force
# expressions are the same algebra (k_n = (4/3) E_eff sqrt(R_eff), N_c = 4 pi gamma R_eff,
# gamma_n = eta_n0 sqrt(R_eff)); they differ by rounding only, a few ulp of F per step. Over the
# N ~ 7000 contact steps that changes the velocity by at most N eps F_max dt / m ~ 1e-16 m/s, far
# below the 1e-12 v0 allowed here (and the separation by less than that times the contact time).
# A wrong convention is far outside: the control run reads gamma as the work of adhesion
# (gamma/2 per surface) and must differ by more than 1e-4 v0.
# Usage: dmt_collision.sh LMP LMP_COHESIVE WORKDIR
set -euo pipefail
lmp=$1; ours=$2; work=$3
deck=$(cd "$(dirname "$0")" && pwd)/collision.in
cd "$work"
"$lmp"  -in "$deck" -var model lammps   -var out dmt_lammps.txt   -log none -screen none
"$ours" -in "$deck" -var model cohesive -var out dmt_cohesive.txt -log none -screen none
"$ours" -in "$deck" -var model cohesive -var gam 0.025 -var out dmt_control.txt -log none -screen none

# Largest differences of separation (scaled by 2R = 2 mm) and of v1 (scaled by v0 = 0.05 m/s).
compare() {
  paste "$1" "$2" | awk '!/^#/ { d = $2 - $5; if (d < 0) d = -d; w = $3 - $6; if (w < 0) w = -w;
                               if (d / 0.002 > dx) dx = d / 0.002; if (w / 0.05 > dv) dv = w / 0.05; n++ }
                             END { printf "%d %.3e %.3e\n", n, dx, dv }'
}
read -r n dx dv < <(compare dmt_lammps.txt dmt_cohesive.txt)
read -r nc cx cv < <(compare dmt_lammps.txt dmt_control.txt)
rebound=$(awk '!/^#/ { v = $3 } END { printf "%.6f", -v / 0.05 }' dmt_lammps.txt)
echo "LAMMPS granular dmt vs cohesive/dmt_hertz: $n samples, max |d sep|/2R = $dx, max |d v1|/v0 = $dv"
echo "control (gamma read as work of adhesion): max |d sep|/2R = $cx, max |d v1|/v0 = $cv"
echo "restitution of the LAMMPS run: $rebound"
# A grain against a frozen one (fix freeze): m_eff is the moving grain's mass in both styles.
"$lmp"  -in "$deck" -var model lammps   -var frozen yes -var out frozen_lammps.txt   -log none -screen none
"$ours" -in "$deck" -var model cohesive -var frozen yes -var out frozen_cohesive.txt -log none -screen none
read -r nf fx fv < <(compare frozen_lammps.txt frozen_cohesive.txt)
frozen_rebound=$(awk '!/^#/ { v = $3 } END { printf "%.6f", -v / 0.05 }' frozen_lammps.txt)
echo "frozen partner: $nf samples, max |d sep|/2R = $fx, max |d v1|/v0 = $fv, restitution $frozen_rebound"
ok=$(awk -v n="$n" -v dx="$dx" -v dv="$dv" -v cv="$cv" -v e="$rebound" \
         -v nf="$nf" -v fx="$fx" -v fv="$fv" -v ef="$frozen_rebound" \
  'BEGIN { print (n >= 240 && dx <= 1e-12 && dv <= 1e-12 && cv > 1e-4 && e > 0.1 && e < 0.99 &&
                  nf >= 240 && fx <= 1e-12 && fv <= 1e-12 && ef > 0.1 && ef < 0.99) ? 1 : 0 }')
[ "$ok" = 1 ] && echo PASS || { echo FAIL; exit 1; }
