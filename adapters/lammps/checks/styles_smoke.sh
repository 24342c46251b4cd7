#!/usr/bin/env bash
# Check (h) of docs/lammps.md: every registered cohesive/* pair style, and every alias, runs
# styles_smoke.in (a cube of 8 grains whose 12 edges are contacts, two atom types so that 4 of
# the contacts are mixed pairs) on 1 rank and on 2 ranks (newton off, and newton on), and
#   - the run ends, with finite contact counts, energies, forces and radius of gyration;
#   - the cluster stays bound: all 12 contacts act at every sample, and the radius of gyration
#     ends within 1% of its start (every law here is adhesive; the spacing is each law's rest
#     overlap, roughly, and the kinetic energy 1e-4 per grain, far below each bond's well);
#   - the final positions on 2 ranks agree with 1 rank to 1e-9 d: the runs differ only in the
#     order in which pair forces are summed, a rounding difference (~1e-15 d measured) that a
#     small damped cluster does not amplify, so a history lost or mis-reversed across ranks
#     (a jkr or bridge flag, Luding's delta_max, the tail's touched flag) shows far above it;
#   - the same cube flying apart (-var scene escape, 10 per axis outwards, on 1 and 2 ranks):
#     at the end no pair acts and the pair energy and every force are exactly 0 (each law lets
#     go, beyond contact where it holds there: jkr at -delta_c, the tails at -f0/ka, the
#     bridges at their rupture distance, all within the cutoff the pair style asked for).
# Then the syntax checks: cohesive/jkr given the former (Hookean-JKR) parameter list stops with
# the error naming cohesive/jkr_hooke; an alias warns that it is deprecated; a wrong parameter
# stops with an error naming the field (luding: k2 < k1, "unloading_stiffness").
# Usage: styles_smoke.sh MPIRUN LMP_COHESIVE WORKDIR
set -euo pipefail
mpirun=$1; ours=$2; work=$3
deck=$(cd "$(dirname "$0")" && pwd)/styles_smoke.in
cd "$work"
mpi=("$mpirun" --oversubscribe)
[ "$(id -u)" = 0 ] && mpi+=(--allow-run-as-root)

# style | type-1 coefficients | type-2 coefficients | cube edge (1 - the law's rest overlap, roughly)
styles=(
  "cohesive/jkr_hooke|1.0e5 10.0 20.0|1.1e5 10.0 20.0|0.9996"
  "cohesive/dmt_hertz|1.0e5 1000.0 0.3 1.0|1.1e5 1000.0 0.3 1.0|0.998"
  "cohesive/dmt|1.0e5 1000.0 0.3 1.0|1.1e5 1000.0 0.3 1.0|0.998"
  "cohesive/dmt_hooke_hysteretic|1.0e5 5.0e5 10.0 20.0|1.1e5 5.0e5 10.0 20.0|0.9999"
  "cohesive/hysteretic|1.0e5 5.0e5 10.0 20.0|1.1e5 5.0e5 10.0 20.0|0.9999"
  "cohesive/jkr|1.0e5 400.0 0.3 20.0|1.1e5 400.0 0.3 20.0|0.99"
  "cohesive/luding|1.0e5 5.0e5 1.0e5 0.02 20.0|1.1e5 5.0e5 1.0e5 0.02 20.0|0.99"
  "cohesive/hertz_sjkr|1.0e5 1000.0 0.3 1000.0|1.1e5 1000.0 0.3 1000.0|0.998"
  "cohesive/hertz_sjkr2|1.0e5 1000.0 0.3 1000.0|1.1e5 1000.0 0.3 1000.0|0.993"
  "cohesive/hooke_reversible_adhesion|1.0e5 20.0 10.0 1.0e4|1.1e5 20.0 10.0 1.0e4|0.9999"
  "cohesive/hooke_irreversible_adhesion|1.0e5 20.0 10.0 1.0e4|1.1e5 20.0 10.0 1.0e4|0.9999"
  "cohesive/hooke_liquid_bridge|1.0e5 20.0 1.0e-3 1.0 0.2 0.0 0.0|1.1e5 20.0 1.0e-3 1.0 0.2 0.0 0.0|0.99997"
  "cohesive/hertz_liquid_bridge|1.0e5 1000.0 0.3 1.0e-3 1.0 0.2 1.0e-3 1.0e-4|1.1e5 1000.0 0.3 1.0e-3 1.0 0.2 1.0e-3 1.0e-4|0.998"
)

# The samples of one run: "rows finite all_bound rg_drift fmax pe_end".
summary() {
  awk '!/^#/ { n++; for (k = 2; k <= 6; k++) if ($k != $k + 0 || $k == "nan" || $k == "inf" || $k == "-inf") bad++;
               if ($2 != 12) unbound++; if (n == 1) rg0 = $6; rg = $6; if ($5 > f) f = $5; pe = $3 }
       END { d = (rg - rg0) / rg0; if (d < 0) d = -d;
             printf "%d %d %d %.3e %.4g %.6g\n", n, bad + 0 == 0, unbound + 0 == 0, d, f, pe }' "$1"
}
# Largest |dx| of the final positions of two runs, in diameters.
positions() {
  paste <(awk 'f { print } /^ITEM: ATOMS/ { f = 1 }' "$1") <(awk 'f { print } /^ITEM: ATOMS/ { f = 1 }' "$2") |
    awk '{ if ($1 != $8) bad++; for (k = 2; k <= 4; k++) { d = $k - $(k + 7); if (d < 0) d = -d; if (d > m) m = d } n++ }
         END { printf "%.3e\n", (n == 8 && bad + 0 == 0) ? m : 1 }'
}

status=0
for entry in "${styles[@]}"; do
  IFS='|' read -r style c1 c2 spacing <<< "$entry"
  tag=${style#cohesive/}
  run() {  # ranks newton label
    "${mpi[@]}" -np "$1" "$ours" -in "$deck" -var style "$style" -var coeffs "$c1" -var coeffs2 "$c2" \
      -var spacing "$spacing" -var newton "$2" -var out "smoke_${tag}_$3.txt" \
      -var final "smoke_${tag}_$3.dump" -log "smoke_${tag}_$3.log" -screen none
  }
  escape() {  # ranks label
    "${mpi[@]}" -np "$1" "$ours" -in "$deck" -var style "$style" -var coeffs "$c1" -var coeffs2 "$c2" \
      -var spacing "$spacing" -var scene escape -var out "smoke_${tag}_escape_$2.txt" \
      -var final "smoke_${tag}_escape_$2.dump" -log "smoke_${tag}_escape_$2.log" -screen none
  }
  if ! { run 1 off 1 && run 2 off 2 && run 2 on 2on && escape 1 1 && escape 2 2; }; then
    echo "$style: a run failed (smoke_${tag}_*.log)"; status=1; continue
  fi
  read -r n finite bound drift fmax pe < <(summary "smoke_${tag}_1.txt")
  worst=0; all_ok=1
  for label in 2 2on; do
    read -r n2 finite2 bound2 _ _ _ < <(summary "smoke_${tag}_$label.txt")
    dx=$(positions "smoke_${tag}_1.dump" "smoke_${tag}_$label.dump")
    worst=$(awk -v a="$worst" -v b="$dx" 'BEGIN { print (b > a) ? b : a }')
    [ "$n2" = 9 ] && [ "$finite2" = 1 ] && [ "$bound2" = 1 ] || all_ok=0
  done
  escaped=1
  for label in 1 2; do  # escaped: the last sample has no acting pair, pe 0, |F| 0
    awk '!/^#/ { last = $0; n++ } END { split(last, f); exit !(n == 9 && f[2] == 0 && f[3] == 0 && f[5] == 0) }' \
      "smoke_${tag}_escape_$label.txt" || escaped=0
  done
  verdict=$(awk -v n="$n" -v f="$finite" -v b="$bound" -v d="$drift" -v w="$worst" -v ok="$all_ok" \
    -v e="$escaped" 'BEGIN { print (n == 9 && f == 1 && b == 1 && d <= 0.01 && w <= 1e-9 && ok == 1 && e == 1) ? "ok" : "FAIL" }')
  printf "%-38s 12/12 contacts held: %s, rg drift %s, max |F| %s, pe %s, max |dx|/d 2 ranks (newton off, on) vs 1: %s, escape lets go: %s: %s\n" \
    "$style" "$([ "$bound" = 1 ] && echo yes || echo no)" "$drift" "$fmax" "$pe" "$worst" \
    "$([ "$escaped" = 1 ] && echo yes || echo no)" "$verdict"
  [ "$verdict" = ok ] || status=1
done

# expect_error STYLE COEFFS TEXT: the run must stop, its log saying TEXT.
expect_error() {
  if "$ours" -in "$deck" -var style "$1" -var coeffs "$2" -var coeffs2 "$2" -log smoke_error.log \
       -screen none; then
    echo "$1 with '$2': ran, expected an error"; status=1; return
  fi
  if grep -q "$3" smoke_error.log; then
    echo "$1 with '$2': stops with: $(grep -m1 ERROR smoke_error.log | cut -c1-160)"
  else
    echo "$1 with '$2': the error does not say '$3'"; status=1
  fi
}
expect_error cohesive/jkr "1.0e5 10.0 20.0" "is pair_style cohesive/jkr_hooke"
expect_error cohesive/luding "5.0e5 1.0e5 1.0e5 0.01 20.0" "unloading_stiffness"
expect_error cohesive/hooke_liquid_bridge "1.0e5 20.0 1.0e-3 1.0 2.0 0.0 0.0" "contact_angle"
for alias in dmt hysteretic; do
  if grep -q "pair_style cohesive/$alias is deprecated" "smoke_${alias}_1.log"; then
    echo "cohesive/$alias: warns: $(grep -m1 'is deprecated' "smoke_${alias}_1.log" | cut -c1-140)"
  else
    echo "cohesive/$alias: no deprecation warning"; status=1
  fi
done
[ $status = 0 ] && echo PASS || echo FAIL
exit $status
