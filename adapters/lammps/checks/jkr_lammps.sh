#!/usr/bin/env bash
# Check (a'') of docs/lammps.md: the library's full JKR law (jkr.hpp) against Debian's LAMMPS
# `pair_style granular ... jkr ... damping viscoelastic`.
#
# 1. The force along a prescribed approach and retraction (jkr_path.in, every step, 30000
#    rows), recomputed by jkr_reference from the positions and velocities LAMMPS printed, with
#    the history carried along: the two are the same closed forms, so they may differ by the
#    rounding of LAMMPS's direct Cardano expression for a(δ), whose terms cancel near first
#    touch; allowed 1e-10 of the pull-off force F_c, and no row where one law acts and the
#    other does not (the contact forms at δ > 0 and breaks at δ = −δ_c in both).
# 2. The critical sticking velocity of a head-on collision (jkr_collision.in), bisected over
#    LAMMPS runs at dt = 1e-7, 5e-8 and 2.5e-8 s, damped (η_n0 = 5e7) and undamped, against
#    critical_velocity. LAMMPS's error is the time step's: the contact forms at the first step
#    with δ > 0 and breaks at the first step with δ < −δ_c, each event misplaced by up to
#    (speed there) dt ≤ v dt, which misplaces up to F_c v dt of work per event (|N| ≤ F_c
#    near both events); with two events that moves v_c by |Δv_c|/v_c ≤ 2 F_c dt / (m_eff v_c)
#    (from ½ m_eff v_c² = the work dissipated). That bound (≈ 5e-4 at dt = 1e-7, damped) is the
#    tolerance at each dt. The velocity-Verlet error, O(dt²), is far smaller. Near v_c the
#    pair creeps up to −δ_c, so whether a step crosses it is decided by the discretisation and
#    LAMMPS's outcome is not monotonic in v inside that band: the bisection lands somewhere in
#    it, which is why the undamped LAMMPS value need not move with dt. Control: γ read as the work of adhesion (halved) must move v_c by
#    more than 100 times the bound at the finest step.
# Usage: jkr_lammps.sh LMP JKR_REFERENCE WORKDIR
set -euo pipefail
lmp=$1; ref=$2; work=$3
here=$(cd "$(dirname "$0")" && pwd)
cd "$work"
material=(1e7 0.3 0.05)   # E nu gamma, as in the decks
R=0.001; rho=2500

"$lmp" -in "$here/jkr_path.in" -var out jkr_path.txt -log none -screen none
read -r rows worst mismatches fc < <("$ref" path jkr_path.txt "${material[@]}" 5e7 $R $rho)
echo "force along the path: $rows rows, max |d N|/F_c = $worst, engagement mismatches $mismatches (F_c = $fc N)"
ok=$(awk -v n="$rows" -v w="$worst" -v m="$mismatches" 'BEGIN { print (n >= 30000 && w <= 1e-10 && m == 0) ? 1 : 0 }')

# bisect ETA DT GAMMA LO HI: the LAMMPS v_c (14 halvings of [LO, HI]: 1e-5 of v_c wide).
bisect() {
  local eta=$1 dt=$2 gam=$3 lo=$4 hi=$5 k mid f dv
  for ((k = 0; k < 14; k++)); do
    mid=$(awk -v a="$lo" -v b="$hi" 'BEGIN { printf "%.15g", 0.5 * (a + b) }')
    read -r f dv < <("$lmp" -in "$here/jkr_collision.in" -var v "$mid" -var dt "$dt" -var eta "$eta" \
                       -var gam "$gam" -log none -echo none | awk '/^RESULT/ { print $2, $3 }')
    if awk -v f="$f" -v dv="$dv" 'BEGIN { exit !(f == 0 && dv > 0) }'; then hi=$mid; else lo=$mid; fi
  done
  awk -v a="$lo" -v b="$hi" 'BEGIN { printf "%.10e", 0.5 * (a + b) }'
}

m_eff=$(awk -v R=$R -v rho=$rho 'BEGIN { print 0.5 * 4 * atan2(0, -1) / 3 * R * R * R * rho }')
for eta in 5e7 0; do
  read -r ours err < <("$ref" vc "${material[@]}" "$eta" $R $rho)
  lo=$(awk -v v="$ours" 'BEGIN { print 0.9 * v }'); hi=$(awk -v v="$ours" 'BEGIN { print 1.1 * v }')
  echo "eta_n0 = $eta: library v_c = $ours m/s (error estimate $err)"
  for dt in 1e-7 5e-8 2.5e-8; do
    theirs=$(bisect "$eta" "$dt" 0.05 "$lo" "$hi")
    line=$(awk -v a="$theirs" -v b="$ours" -v dt="$dt" -v fc="$fc" -v m="$m_eff" \
      'BEGIN { d = (a - b) / b; bound = 2 * fc * dt / (m * b); if (d < 0) d = -d;
               printf "%.3e %.3e %d", d, bound, (d <= bound) }')
    read -r dev bound pass <<< "$line"
    echo "  LAMMPS dt = $dt: v_c = $theirs m/s, |relative difference| = $dev, bound $bound"
    [ "$pass" = 1 ] || ok=0
  done
done
read -r control _ < <("$ref" vc 1e7 0.3 0.025 5e7 $R $rho)
theirs=$(bisect 5e7 2.5e-8 0.05 0.015 0.022)
line=$(awk -v a="$theirs" -v c="$control" -v fc="$fc" -v m="$m_eff" \
  'BEGIN { d = (c - a) / a; if (d < 0) d = -d; bound = 2 * fc * 2.5e-8 / (m * a);
           printf "%.3e %d", d, (d > 100 * bound) }')
read -r dev pass <<< "$line"
echo "control (gamma halved in the library): v_c = $control m/s, relative difference $dev"
[ "$pass" = 1 ] || ok=0
[ "$ok" = 1 ] && echo PASS || { echo FAIL; exit 1; }
