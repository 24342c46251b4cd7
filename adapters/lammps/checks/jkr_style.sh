#!/usr/bin/env bash
# Check (a''') of docs/lammps.md: the same two-sphere full-JKR collision (jkr_style.in) with
# LAMMPS's `pair_style granular` jkr + damping viscoelastic and with cohesive/jkr given the same
# four numbers, in two cases: a rebound (each sphere at 0.05 m/s, from a 20 um gap: the contact
# forms at touch, is held in tension below delta = 0 and breaks at -delta_c) and a capture (each
# at 0.004 m/s, 1 um gap, below the sticking velocity: the pair stays in contact, oscillating,
# for the rest of the 12000 steps); and the rebound re-neighboured at every step (the held
# contact must survive each rebuild of the list).
#
# Tolerance: both runs integrate with the same fix nve/sphere and time step, and the two forces
# are the same closed forms (E* = E/(2(1 - nu^2)), pull-off 3 pi gamma R*, a(delta) by Cardano,
# the dashpot eta_n0 m_eff a delta-dot, held to -delta_c: check (a'') found LAMMPS's jkr to be
# exactly this law, to 8.7e-12 F_c along a path), so they differ by rounding: a few ulp of F
# per step, and near first touch the cancellation in LAMMPS's Cardano expression (<= 1e-11 F_c
# for a few steps). Over the 12000 steps that moves the velocity by at most
# N eps F_max dt / m ~ 1e-16 m/s, far below the 1e-12 v0 allowed here (and the separation by
# less than that times the run's 1.2 ms). A wrong convention is far outside: the control run
# reads gamma as the work of adhesion (gamma/2 per surface) and must differ by more than 1e-4 v0.
# Not compared here, because the two codes differ there on purpose (docs/lammps.md): the lever
# arm of the contact-point velocity (LAMMPS R, cohesive R - delta/2), which a head-on collision
# without spin does not reach, and the tangential dashpot (LAMMPS's scales with eta_n0 a).
# Usage: jkr_style.sh LMP LMP_COHESIVE WORKDIR
set -euo pipefail
lmp=$1; ours=$2; work=$3
deck=$(cd "$(dirname "$0")" && pwd)/jkr_style.in
cd "$work"

# Largest differences of separation (scaled by 2R = 2 mm) and of v1 (scaled by v0).
compare() {
  paste "$1" "$2" | awk -v v0="$3" '!/^#/ { d = $2 - $6; if (d < 0) d = -d; w = $3 - $7; if (w < 0) w = -w;
      if (d / 0.002 > dx) dx = d / 0.002; if (w / v0 > dv) dv = w / v0; n++ }
    END { printf "%d %.3e %.3e\n", n, dx, dv }'
}
ok=1
for case in "rebound 0.05 2.0e-5" "capture 0.004 1.0e-6"; do
  read -r name v0 gap <<< "$case"
  "$lmp"  -in "$deck" -var model lammps   -var v0 "$v0" -var gap "$gap" -var out jkr_${name}_lammps.txt   -log none -screen none
  "$ours" -in "$deck" -var model cohesive -var v0 "$v0" -var gap "$gap" -var out jkr_${name}_cohesive.txt -log none -screen none
  read -r n dx dv < <(compare jkr_${name}_lammps.txt jkr_${name}_cohesive.txt "$v0")
  # The outcome of the LAMMPS run: restitution -v1/v0 at the end, and whether the pair still
  # touches (a force on sphere 1, or the separation below 2R + delta_c).
  read -r e touching < <(awk -v v0="$v0" '!/^#/ { v = $3; s = $2; f = $4 }
      END { printf "%.6f %d\n", -v / v0, (f != 0 || s < 0.0020004) }' jkr_${name}_lammps.txt)
  echo "$name (v0 = $v0 m/s): LAMMPS granular jkr vs cohesive/jkr: $n samples, max |d sep|/2R = $dx, max |d v1|/v0 = $dv; LAMMPS: restitution $e, in contact at the end: $touching"
  pass=$(awk -v n="$n" -v dx="$dx" -v dv="$dv" -v e="$e" -v t="$touching" -v c="$name" \
    'BEGIN { outcome = (c == "rebound") ? (t == 0 && e > 0.1 && e < 0.99) : (t == 1);
             print (n >= 240 && dx <= 1e-12 && dv <= 1e-12 && outcome) ? 1 : 0 }')
  [ "$pass" = 1 ] || ok=0
done
# The rebound again with a re-neighbouring at every step: the contact, held in tension below
# delta = 0 down to -delta_c, must survive every rebuild of the list (its history, the "held"
# flag, goes through pre_exchange and post_neighbor each time; a lost flag would let go at
# delta = 0, where a fresh JKR contact does not form): the same trajectory as LAMMPS's.
# (Tried: with the histories not restored after a rebuild the velocity differs by 9e-3 v0.)
"$ours" -in "$deck" -var model cohesive -var check no -var out jkr_rebuilt_cohesive.txt -log none -screen none
read -r nr rx rv < <(compare jkr_rebound_lammps.txt jkr_rebuilt_cohesive.txt 0.05)
echo "rebound, re-neighboured at every step: LAMMPS granular jkr vs cohesive/jkr: $nr samples, max |d sep|/2R = $rx, max |d v1|/v0 = $rv"
awk -v n="$nr" -v dx="$rx" -v dv="$rv" 'BEGIN { exit !(n >= 240 && dx <= 1e-12 && dv <= 1e-12) }' || ok=0
"$ours" -in "$deck" -var model cohesive -var gam 0.025 -var out jkr_control.txt -log none -screen none
read -r nc cx cv < <(compare jkr_rebound_lammps.txt jkr_control.txt 0.05)
echo "control (gamma read as work of adhesion): max |d sep|/2R = $cx, max |d v1|/v0 = $cv"
awk -v cv="$cv" 'BEGIN { exit !(cv > 1e-4) }' || ok=0
[ "$ok" = 1 ] && echo PASS || { echo FAIL; exit 1; }
