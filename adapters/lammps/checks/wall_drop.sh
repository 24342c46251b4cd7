#!/usr/bin/env bash
# Check (W1) of docs/lammps.md: a grain dropped on a flat wall (wall_drop.in: R = 1 mm, 20 um gap,
# v0 = 0.05 m/s, no gravity, Hertzian DMT with E = 1e7 Pa, nu = 0.3, gamma = 0.05 J/m^2 per
# surface, eta_n0 = 5e7 1/(s m), dt = 1e-7 s, 12000 steps) with Debian's `fix wall/gran granular
# dmt ... damping viscoelastic` and with fix cohesive/wall; gap and velocity compared every 50
# steps.
#
# The wall's modulus. fix cohesive/wall takes the wall to be of the grain's material, E_eff =
# E/(2(1 - nu^2)) (wall_fix.hpp); Debian's LAMMPS (29 Sep 2021) computes its wall modulus as
# E/(2(1 - nu)) (fix_wall_gran.cpp: Emod/(2*(1-poiss))). LAMMPS is therefore given
# E/(1 + nu), which makes its E_eff the same number; everything else (N_c = 4 pi gamma R,
# the dashpot eta_n0 m sqrt(R delta) delta-dot, m_eff = m, R_eff = R) is passed as is.
# Tolerance: the same integrator and step, and forces that are the same algebra up to the
# rounding of E/(1 + nu) and the order of the operations: a few ulp of F per step, which over the
# ~100 contact samples (5000 steps) move the velocity by ~N eps F_max dt/m ~ 1e-16 m/s. Allowed
# 1e-12 of v0 and of 2R. Controls, each of which must differ by more than 1e-4 v0: LAMMPS given E
# itself (its own 2021 wall convention, a wall softer by 1 + nu), and LAMMPS given 2E/(1 + nu)
# (a rigid wall, E_eff = E/(1 - nu^2)).
# Moving walls: (i) the grain at rest and the wall wiggling along z (wiggle z 15 um 2 ms, as fix
# wall/gran's wiggle), against LAMMPS, same tolerance; (ii) `translate 0 0 v0` with the grain at
# rest against the drop on the wall at rest: in the wall's frame the same motion, but the two
# integrate different positions z, each step rounding z by up to 1 ulp (2e-19 m): at worst
# N ulp = 2.6e-15 m over the 12000 steps, 5e-10 of the overlap of ~5 um, which moves the
# ~0.07 m/s of the rebound by ~1e-9 v0 (a random walk, sqrt(N) ulp, gives 1e-11, what is seen);
# 1e-9 of v0 and 2R is allowed there.
# Usage: wall_drop.sh LMP LMP_COHESIVE WORKDIR
set -euo pipefail
lmp=$1; ours=$2; work=$3
deck=$(cd "$(dirname "$0")" && pwd)/wall_drop.in
cd "$work"
E=1.0e7; nu=0.3
same=$(awk -v e=$E -v n=$nu 'BEGIN { printf "%.17g", e / (1 + n) }')
rigid=$(awk -v e=$E -v n=$nu 'BEGIN { printf "%.17g", 2 * e / (1 + n) }')
run_lmp()  { "$lmp"  -in "$deck" -var model lammps   -var out "$1" "${@:2}" -log none -screen none; }
run_ours() { "$ours" -in "$deck" -var model cohesive -var out "$1" "${@:2}" -log none -screen none; }
run_lmp  drop_lammps.txt -var Elmp "$same"
run_ours drop_cohesive.txt -var E $E
run_lmp  drop_lammps_own.txt -var Elmp $E
run_lmp  drop_lammps_rigid.txt -var Elmp "$rigid"
run_lmp  wiggle_lammps.txt -var Elmp "$same" -var motion wiggle -var steps 20000
run_ours wiggle_cohesive.txt -var E $E -var motion wiggle -var steps 20000
run_ours translate_cohesive.txt -var E $E -var motion translate

# Largest differences of the gap (scaled by 2R = 2 mm) and of the velocity (by v0 = 0.05 m/s).
compare() {
  paste "$1" "$2" | awk '!/^#/ { d = $2 - $5; if (d < 0) d = -d; w = $3 - $6; if (w < 0) w = -w;
                               if (d / 0.002 > dx) dx = d / 0.002; if (w / 0.05 > dv) dv = w / 0.05; n++ }
                             END { printf "%d %.3e %.3e\n", n, dx, dv }'
}
status=0
check() {  # label n dx dv samples tolerance
  local v; v=$(awk -v n="$2" -v dx="$3" -v dv="$4" -v want="$5" -v tol="$6" \
                 'BEGIN { print (n == want && dx <= tol && dv <= tol) ? "ok" : "FAIL" }')
  [ "$v" = ok ] || status=1
  echo "$1: $2 samples, max |d gap|/2R = $3, max |d v|/v0 = $4 (allowed $6): $v"
}
read -r n dx dv < <(compare drop_lammps.txt drop_cohesive.txt)
check "LAMMPS wall/gran dmt (E/(1+nu)) vs cohesive/wall" "$n" "$dx" "$dv" 241 1e-12
read -r n dx dv < <(compare wiggle_lammps.txt wiggle_cohesive.txt)
check "wiggling wall, LAMMPS vs cohesive/wall" "$n" "$dx" "$dv" 401 1e-12
read -r n dx dv < <(compare drop_cohesive.txt translate_cohesive.txt)
check "translating wall vs wall at rest, cohesive/wall" "$n" "$dx" "$dv" 241 1e-9
for control in own rigid; do
  read -r n dx dv < <(compare drop_lammps_$control.txt drop_cohesive.txt)
  v=$(awk -v dv="$dv" 'BEGIN { print (dv > 1e-4) ? "ok" : "FAIL" }'); [ "$v" = ok ] || status=1
  case $control in own) what="E itself (its own E/(2(1-nu)))";; rigid) what="2E/(1+nu) (a rigid wall)";; esac
  echo "control, LAMMPS given $what: max |d gap|/2R = $dx, max |d v|/v0 = $dv (must exceed 1e-4): $v"
done
# The drop must touch and rebound: overlapping samples, a restitution strictly between 0 and 1.
read -r touching e < <(awk '!/^#/ { if ($2 < 0) t++; v = $3 } END { printf "%d %.6f\n", t, v / 0.05 }' drop_cohesive.txt)
v=$(awk -v t="$touching" -v e="$e" 'BEGIN { print (t > 10 && e > 0.1 && e < 0.99) ? "ok" : "FAIL" }')
[ "$v" = ok ] || status=1
echo "drop: $touching samples in contact, restitution $e: $v"
[ "$status" = 0 ] && echo PASS || echo FAIL
exit "$status"
