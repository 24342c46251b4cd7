#!/usr/bin/env bash
# Check (r) of docs/lammps.md: pair_coeff's `rolling` and `twisting` keywords inside LAMMPS. The
# head-on collision of two spinning spheres of rolling.in with LAMMPS's granular hooke and with
# cohesive/jkr_hooke (N_c = 0), with the same keywords:
#   - rolling sds + twisting sds, springs that never slip (mu_r = mu_tw = 100);
#   - the same with mu_r = 0.02 and mu_tw = 2e-5 m, where both slip for most of the contact;
#   - twisting marshall (k_tw = k_t a^2 / 2 with the tangential spring, mu_tw = 2/3 mu_t a).
# Rolling and twisting are the same algorithm in both codes on these cases (rotate the rolling
# spring into the tangent plane, add R_eff (omega_i - omega_j) x n dt, F_r = -k_r psi - gamma_r
# v_roll, cap at mu_r F_n,crit; the twist angle likewise), except that LAMMPS skips the rotation
# while the spring's normal part is below 1e-10 of the limit (its EPSILON): allowed 1e-9 of the
# initial spin (300 rad/s) in every spin component of both spheres and 1e-9 of v0 in velocity.
# Control: without the keywords (the same deck, no rolling, no twisting) the spins differ from
# the sds run by more than 10 rad/s, so the check sees both parts.
# The spinning cluster of spin_cluster.in, whose pairs swap places in the neighbour list every
# half turn when the atoms are sorted at every step, gives the same energies sorted and unsorted,
# newton off and on, to 1e-9 of the total energy (their histories come back from the partner's
# side, reversed: with reversal signs -1 for psi and phi (tried) they differ by 3e-3).
# Also: a deck that changes the parts between two runs (their histories are dropped, with
# fix cohesive/history's warning), and pair_coeff's errors for a bad rolling stiffness and for a
# damping model the law does not have.
# Usage: rolling_twisting.sh LMP LMP_COHESIVE WORKDIR
set -euo pipefail
lmp=$1; ours=$2; work=$3
here=$(cd "$(dirname "$0")" && pwd)
deck=$here/rolling.in
mkdir -p "$work/rolling" && cd "$work/rolling"
run() {  # NAME then deck variables: the LAMMPS and the cohesive run
  local name=$1; shift
  "$lmp"  -in "$deck" -var model lammps   "$@" -var out ${name}_lammps.txt   -log none -screen none
  "$ours" -in "$deck" -var model cohesive "$@" -var out ${name}_cohesive.txt -log none -screen none
}
run sds -var parts sds
run slip -var parts sds -var mur 0.02 -var mutw 0.00002
run marshall -var parts marshall
"$ours" -in "$deck" -var model cohesive -var parts none -var out none_cohesive.txt -log none -screen none

compare() {  # samples, max |d v|/v0, max |d omega| over the 6 spin components [rad/s]
  paste "$1" "$2" | awk '!/^#/ { d = $2 - $10; if (d < 0) d = -d; if (d / 0.05 > v) v = d / 0.05;
      for (k = 3; k <= 8; k++) { w = $k - $(k + 8); if (w < 0) w = -w; if (w > s) s = w }
      n++ } END { printf "%d %.3e %.3e\n", n, v, s }'
}
status=0
for name in sds slip marshall; do
  read -r n dv dw < <(compare ${name}_lammps.txt ${name}_cohesive.txt)
  ok=$(awk -v n="$n" -v v="$dv" -v w="$dw" 'BEGIN { print (n >= 150 && v <= 1e-9 && w <= 300 * 1e-9) ? "ok" : "FAIL" }')
  echo "$name: LAMMPS granular hooke vs cohesive/jkr_hooke: $n samples, max |d v|/v0 = $dv, max |d omega| = $dw rad/s: $ok"
  [ "$ok" = ok ] || status=1
done
read -r n dv dw < <(compare sds_cohesive.txt none_cohesive.txt)
ok=$(awk -v w="$dw" 'BEGIN { print (w > 10) ? "ok" : "FAIL" }')
echo "control: sds vs no rolling and twisting: max |d omega| = $dw rad/s: $ok"
[ "$ok" = ok ] || status=1

energies() {  # largest |difference| of ke, erotate, pe over the total energy; contact mismatches
  paste "$1" "$2" | awk '!/^#/ { e = $2 + $3 + $4; if (e < 0) e = -e;
      for (k = 2; k <= 4; k++) { d = $k - $(k + 5); if (d < 0) d = -d; if (d / e > worst) worst = d / e }
      if ($5 != $10) bad++; n++ }
    END { printf "%d %.3e %d\n", n, worst, bad }'
}
for newton in off on; do
  for sort in no yes; do
    "$ours" -in "$here/spin_cluster.in" -var sort $sort -var newton $newton \
      -var out spin_${newton}_$sort.txt -log none -screen none
  done
done
for other in spin_off_yes spin_on_no spin_on_yes; do
  read -r n worst bad < <(energies spin_off_no.txt $other.txt)
  ok=$(awk -v n="$n" -v w="$worst" -v b="$bad" 'BEGIN { print (n == 11 && w <= 1e-9 && b == 0) ? "ok" : "FAIL" }')
  echo "spinning cluster, newton off unsorted vs $other: $n samples, max |d energy|/E = $worst, contact mismatches $bad: $ok"
  [ "$ok" = ok ] || status=1
done

# The parts changed between runs, in contact: the histories start afresh, with a warning.
cat > parts_change.in <<DECK
include $deck
pair_coeff * * 1000.0 0.0 0.0 tangential 0.0 0.0 0.0 rolling sds 200.0 0.002 100.0
run 1000
DECK
"$ours" -in parts_change.in -var model cohesive -var parts sds -var steps 1000 -var out change.txt \
  -log change.log -screen none
if grep -q "history width changed" change.log; then
  echo "parts changed between runs: warned"
else
  echo "parts changed between runs: no warning: FAIL"; status=1
fi
expect_error() {  # MESSAGE then pair_coeff arguments
  local message=$1; shift
  cat > bad.in <<DECK
units si
atom_style sphere
region box block 0 1 0 1 0 1
create_box 1 box
comm_modify vel yes
pair_style cohesive/jkr_hooke
pair_coeff * * $*
DECK
  if "$ours" -in bad.in -log bad.out -screen none > /dev/null 2>&1; then
    echo "pair_coeff $*: accepted: FAIL"; status=1
  elif grep -q "$message" bad.out; then
    echo "pair_coeff $*: refused ($message)"
  else
    echo "pair_coeff $*: wrong error: FAIL"; cat bad.out; status=1
  fi
}
expect_error "rolling_sds: stiffness" 1000 0 0 tangential 0 0 0 rolling sds 0 0 0.1
expect_error "damping 'tsuji' is not offered" 1000 0 0 tangential 0 0 0 damping tsuji
expect_error "is given twice" 1000 0 0 tangential 0 0 0 twisting marshall twisting marshall
[ $status = 0 ] && echo PASS || echo FAIL
exit $status
