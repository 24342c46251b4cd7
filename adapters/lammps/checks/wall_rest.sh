#!/usr/bin/env bash
# Check (W2) of docs/lammps.md: a grain released with a small overlap on a flat wall, no gravity
# (wall_rest.in), comes to rest at the law's equilibrium overlap with R_eff = R (the wall's
# limit R_j -> infinity) and the wall of the grain's own material:
#   dmt_hertz  delta_eq = (N_c/k_n)^(2/3), k_n = (4/3) E/(2(1 - nu^2)) sqrt(R), N_c = 4 pi gamma R
#              (dmt_hertz.hpp, SI 1)
#   jkr_hooke  delta_eq = 4 N_c/k_n (jkr_hooke.hpp, main text of Mandal et al. 2020)
# Tolerance: at rest the dashpot vanishes and velocity Verlet's fixed point is the root of the
# elastic force, except that the position stops moving once |v| dt < ulp(z)/2 (z ~ 1 mm: ulp
# 2.2e-19 m, |v| < 1.1e-13 m/s), where the dashpot c |v| can hold an elastic force of up to
# c ulp(z)/(2 dt): the overlap is then off by at most c ulp(z)/(2 dt k_eff), with k_eff = dN/d delta
# at delta_eq: 1.1e-11 delta_eq for dmt_hertz (c = eta_n0 m sqrt(R delta_eq) = 0.092 kg/s,
# k_eff = 484 N/m), 4.6e-12 for jkr_hooke (c = m gamma_n = 0.052 kg/s, k_eff = k_n/2). Allowed:
# 1e-10 delta_eq, and a speed below 1e-12 m/s. The conventions a wall could be given instead
# move delta_eq by 16 to 37% (the equilibria printed below as controls: LAMMPS 2022's wall modulus
# E/(2(1 - nu)), a rigid wall E/(1 - nu^2), and R_eff = R/2, a grain on a grain).
# Then every law of laws.hpp on a wall (wall_laws.in: one grain, d = 1, m = 1, released near its
# rest overlap with a small sliding velocity and spin, friction on, 4000 steps): the run ends, the
# samples are finite, the grain stays held by the wall (one acting contact at every sample) and
# ends with an overlap in (0, 0.05 d). A smoke test of the generic construction from all_laws,
# not of the laws' values (the pair styles' checks do that).
# Usage: wall_rest.sh LMP_COHESIVE WORKDIR
set -euo pipefail
ours=$1; work=$2
deck=$(cd "$(dirname "$0")" && pwd)/wall_rest.in
cd "$work"
status=0
for law in dmt_hertz jkr_hooke; do
  "$ours" -in "$deck" -var law $law -var out rest_$law.txt -log none -screen none
  read -r _ overlap speed contacts < <(grep RESULT rest_$law.txt)
  if [ $law = dmt_hertz ]; then
    # E = 1e7 Pa, nu = 0.3, gamma = 0.05 J/m^2, R = 1 mm
    expected=$(awk 'BEGIN { pi = atan2(0, -1); R = 1e-3; nc = 4 * pi * 0.05 * R
      e_eff = 1e7 / (2 * (1 - 0.09)); k = 4 / 3 * e_eff * sqrt(R)
      printf "%.17g", exp(2 / 3 * log(nc / k)) }')
    controls=$(awk 'BEGIN { pi = atan2(0, -1); R = 1e-3; nc = 4 * pi * 0.05 * R
      k1 = 4 / 3 * 1e7 / (2 * 0.7) * sqrt(R); k2 = 4 / 3 * 1e7 / 0.91 * sqrt(R)
      k3 = 4 / 3 * 1e7 / (2 * 0.91) * sqrt(R / 2)
      printf "E/(2(1-nu)) %.6e, rigid %.6e, R/2 %.6e", exp(2 / 3 * log(nc / k1)),
             exp(2 / 3 * log(nc / k2)), exp(2 / 3 * log(nc / 2 / k3)) }')
  else
    # kn = 1257 N/m, Nc = 6.283e-4 N
    expected=$(awk 'BEGIN { printf "%.17g", 4 * 6.283e-4 / 1257.0 }')
    controls="none (the Hookean law does not depend on R_eff or a modulus)"
  fi
  read -r rel v < <(awk -v o="$overlap" -v x="$expected" -v s="$speed" -v c="$contacts" \
    'BEGIN { r = (o - x) / x; if (r < 0) r = -r
             printf "%.3e %s\n", r, (r <= 1e-10 && s <= 1e-12 && c == 1) ? "ok" : "FAIL" }')
  [ "$v" = ok ] || status=1
  echo "$law: overlap $overlap, delta_eq $expected, |relative difference| $rel, speed $speed m/s: $v"
  echo "  other conventions' delta_eq: $controls"
done

# law | normal parameters (d = 1, m = 1; styles_smoke.sh's) | initial overlap
laws=(
  "jkr_hooke|1.0e5 10.0 20.0|4e-4"
  "dmt_hertz|1.0e5 1000.0 0.3 1.0|2e-3"
  "dmt_hooke_hysteretic|1.0e5 5.0e5 10.0 20.0|1e-4"
  "jkr|1.0e5 400.0 0.3 20.0|1e-2"
  "luding|1.0e5 5.0e5 1.0e5 0.02 20.0|2e-2"
  "hertz_sjkr|1.0e5 1000.0 0.3 1000.0|2e-3"
  "hertz_sjkr2|1.0e5 1000.0 0.3 1000.0|7e-3"
  "hooke_reversible_adhesion|1.0e5 20.0 10.0 1.0e4|1e-4"
  "hooke_irreversible_adhesion|1.0e5 20.0 10.0 1.0e4|1e-4"
  "hooke_liquid_bridge|1.0e5 20.0 1.0e-3 1.0 0.2 0.0 0.0|3e-5"
  "hertz_liquid_bridge|1.0e5 1000.0 0.3 1.0e-3 1.0 0.2 1.0e-3 1.0e-4|2e-3"
)
laws_deck=$(dirname "$deck")/wall_laws.in
for entry in "${laws[@]}"; do
  IFS='|' read -r law coeffs overlap <<< "$entry"
  if ! "$ours" -in "$laws_deck" -var law "$law" -var coeffs "$coeffs" -var overlap "$overlap"          -var out "laws_$law.txt" -log "laws_$law.log" -screen none; then
    echo "wall with $law: the run failed (laws_$law.log): FAIL"; status=1; continue
  fi
  read -r n held final v < <(awk '!/^#/ { n++; for (k = 2; k <= 5; k++) if ($k != $k + 0) bad++
                                          if ($2 == 1) held++; o = $5 }
    END { printf "%d %d %s %s\n", n, held, o, (n == 9 && bad + 0 == 0 && held == 9 && o > 0 && o < 0.05) ? "ok" : "FAIL" }' "laws_$law.txt")
  [ "$v" = ok ] || status=1
  printf "wall with %-28s %d/%d samples held, final overlap %s d: %s\n" "$law:" "$held" "$n" "$final" "$v"
done
[ "$status" = 0 ] && echo PASS || echo FAIL
exit "$status"
